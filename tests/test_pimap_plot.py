"""PI-map plots draw the computed curves on labelled log axes (Figs. 3.9-3.11)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from stmid.pimap import ki_crit_vs_dc_gain, pi_map, wc_grid
from stmid.plot.pimap import plot_ki_crit, plot_pi_map
from stmid.reference import pyadkin


@pytest.fixture(scope="module")
def family():
    return pi_map(pyadkin(), wc_rad_s=wc_grid(1e3, 1e6, 25), dc_gain_db=[53.1, 59.1])


def test_single_map_plot(family):
    fig = plot_pi_map(family, index=0)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert "(1/s)" in ax.get_xlabel() and "(rad/s)" in ax.get_ylabel()
    title = ax.get_title()
    for text in ("53.1 dB", "200 Hz", "ringing 5 dB", "0.5 x ki_ring(5 dB)"):
        assert text in title
    c = family.maps[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    np.testing.assert_array_equal(lines["stability $k_{i,stab}$"].get_xdata(), c.ki_stability)
    np.testing.assert_array_equal(lines["ringing 5 dB"].get_xdata(), c.ki_ringing)
    np.testing.assert_array_equal(lines["bandwidth 200 Hz"].get_xdata(), c.ki_bandwidth)
    np.testing.assert_array_equal(lines["bandwidth 200 Hz"].get_ydata(), family.wc_rad_s)
    # The shaded polygon lies inside [ki_bandwidth, min(ki_stability, ki_ringing)].
    poly = [p for p in ax.collections if p.get_label() == "admissible region"][0]
    verts = np.concatenate([path.vertices for path in poly.get_paths()])
    up = np.interp(np.log(verts[:, 1]), np.log(family.wc_rad_s), family.upper(0))
    lo = np.interp(np.log(verts[:, 1]), np.log(family.wc_rad_s), family.lower(0))
    assert np.all(verts[:, 0] <= up * (1 + 1e-9)) and np.all(verts[:, 0] >= lo * (1 - 1e-9))
    assert {t.get_text() for t in ax.get_legend().get_texts()} >= {"admissible region", "ringing 5 dB"}


def test_family_overlay_and_ki_crit(family):
    fig = plot_pi_map(family)
    ax = fig.axes[0]
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert "stability $k_{i,stab}$ (53.1 dB)" in labels and "stability $k_{i,stab}$ (59.1 dB)" in labels
    assert any(p.get_label() == "robust admissible region" for p in ax.collections)
    kc = ki_crit_vs_dc_gain(pyadkin(), dc_gain_db=np.arange(44.0, 61.0, 4.0))
    fig2 = plot_ki_crit(kc)
    ax2 = fig2.axes[0]
    np.testing.assert_array_equal(ax2.get_lines()[0].get_ydata(), kc.ki_ringing)
    assert "dB" in ax2.get_xlabel() and "(1/s)" in ax2.get_ylabel()
    # Fig. 3.11: ki_crit * C is constant (1/C scaling), a straight line of slope -1/20 per dB.
    c = 10 ** (kc.dc_gain_db / 20)
    np.testing.assert_allclose(kc.ki_ringing * c, kc.ki_ringing[0] * c[0], rtol=1e-9)


def test_unknown_stability_rows_are_shown_hatched():
    # a measured FRD ending before the crossing: the unknown wc rows are drawn
    # as their own labelled band spanning the ki axis
    import warnings

    import numpy as np

    from stmid.pimap import pi_map, wc_grid
    from stmid.plot.pimap import plot_pi_map
    from stmid.reference import pyadkin

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pm = pi_map(pyadkin().response(np.geomspace(1.0, 2000.0, 400)), wc_rad_s=wc_grid(1e3, 1e5, 5), bandwidth_hz=50.0)
    ax = plot_pi_map(pm).axes[0]
    # truth: the rows whose loop (1/s + 1/wc) G keeps its phase above -180 deg up to the
    # data's 2 kHz edge have no crossing in the data (the PI's zero at wc takes the
    # integrator's lag away from the low-wc rows)
    s = 2j * np.pi * np.geomspace(1.0, 2000.0, 4000)
    g = pyadkin().evaluate_s(s)
    unknown = np.array([np.unwrap(np.angle((1 / s + 1 / wc) * g)).min() > -np.pi for wc in pm.wc_rad_s])
    assert unknown.any() and not unknown.all()
    np.testing.assert_array_equal(np.isnan(pm.maps[0].ki_stability), unknown)
    band = next(c for c in ax.collections if "unknown" in c.get_label())
    y = np.concatenate([path.vertices[:, 1] for path in band.get_paths()])
    rows = pm.wc_rad_s[unknown]
    assert np.all(np.diff(np.flatnonzero(unknown)) == 1)  # one run of rows: one band
    np.testing.assert_allclose([y.min(), y.max()], [rows.min(), rows.max()], rtol=1e-12)


def test_many_maps_compact_legend_distinct_colours_and_fit_the_canvas():
    """Twelve maps (4 resonance variants x 3 gains, as ``--resonance-spread``
    draws them): the legend names the 4 curve kinds once and each map once,
    no colour repeats, and nothing leaves the canvas (the 48-entry legend ran
    off the bottom, and the 8 colours came round again)."""
    from dataclasses import replace

    from matplotlib.colors import to_rgba
    from test_plot_figure import _outside_canvas

    from stmid.pimap import PIMap

    base = pi_map(pyadkin(), wc_rad_s=wc_grid(1e3, 1e6, 9), dc_gain_db=[48.0, 54.0, 60.0])
    maps = [replace(c, plant=f"G x{k}") for k in (0.9, 0.967, 1.03, 1.1) for c in base.maps]
    many = PIMap(**{**{f: getattr(base, f) for f in base.__dataclass_fields__}, "maps": tuple(maps)})
    fig = plot_pi_map(many)
    ax = fig.axes[0]
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts[:4] == ["stability $k_{i,stab}$", "ringing 5 dB", "bandwidth 200 Hz", "conventional (0.5 x ring 5 dB)"]
    assert texts[4:16] == [f"G x{k}, {g:.1f} dB" for k in (0.9, 0.967, 1.03, 1.1) for g in (48.0, 54.0, 60.0)]
    assert texts[16:] == ["robust admissible region"]
    stab = [ln for ln in ax.get_lines() if ln.get_label().startswith("stability")]
    assert len(stab) == 12 and len({to_rgba(ln.get_color()) for ln in stab}) == 12
    assert _outside_canvas(fig) == []
    # the title pairs each plant with its own gains
    assert ax.get_title().startswith("G x0.9: C = 48.0, 54.0, 60.0 dB; G x0.967: C = 48.0, 54.0, 60.0 dB;")


def test_title_pairs_each_plant_with_its_gain():
    """Two plants: "pyadkin: C = 56.9 dB; lyding: C = 46.6 dB" in map order (the
    plant names were sorted and the gains not, so lyding was given 56.9 dB)."""
    from stmid.pimap import PIMap
    from stmid.reference import lyding

    a = pi_map(pyadkin(), wc_rad_s=wc_grid(1e3, 1e5, 5))
    b = pi_map(lyding(), wc_rad_s=wc_grid(1e3, 1e5, 5))
    both = PIMap(**{**{f: getattr(a, f) for f in a.__dataclass_fields__}, "maps": a.maps + b.maps})
    title = plot_pi_map(both).axes[0].get_title().splitlines()[0]
    assert title == f"{a.maps[0].plant}: C = {a.maps[0].dc_gain_db:.1f} dB; {b.maps[0].plant}: C = {b.maps[0].dc_gain_db:.1f} dB"
    assert a.maps[0].plant != b.maps[0].plant and a.maps[0].dc_gain_db > b.maps[0].dc_gain_db
