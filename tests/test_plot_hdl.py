"""The HDL figure (stmid.plot.hdl): labelled panels, the truth markers and the gain-factor floor."""

import math
from dataclasses import replace

import numpy as np

from stmid.plot.hdl import plot_hdl_run
from stmid.reference import pyadkin
from stmid.sim.hdl import HDL_TUNING, HdlSettings, hdl_loop, simulate_hdl


def test_hdl_figure_labels_and_floor():
    # PI designed at 6 eV, written at 4 eV: the floor line sits at sqrt(6/4)
    loop = hdl_loop(pyadkin(), design_phi_ev=6.0)
    s = HdlSettings(tuning=replace(HDL_TUNING, enabled=True))
    run = simulate_hdl(loop, duration_s=5 * s.dimer_time_s, settings=s, seed=1)
    fig = plot_hdl_run(run)
    top, mid, bottom = fig.axes
    assert (top.get_ylabel(), mid.get_ylabel(), bottom.get_ylabel()) == ("ln V", "factor (1)", "command (mV)")
    assert bottom.get_xlabel() == "Time (ms)"
    marks = [ln for ln in top.get_lines() if ln.get_marker() == "v"][0]
    np.testing.assert_allclose(marks.get_xdata(), run.depassivation_times_s(0) * 1e3, rtol=1e-12)
    floor = [ln for ln in mid.get_lines() if "floor" in ln.get_label()][0]
    np.testing.assert_allclose(floor.get_ydata(), [math.sqrt(1.5)] * 2, rtol=1e-12)
