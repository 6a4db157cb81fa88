"""Fixed-margin figures and the one-draw save (stmid.plot.figure).

Truths: the margins are set in inches, so the axes' positions in inches are
known in closed form; a constrained-layout figure saved by ``save_figure``
must give the same pixels as matplotlib's own ``savefig`` (which lays it
out by drawing twice).
"""

from __future__ import annotations

import io

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.image import imread  # noqa: E402

from stmid.io.figure import save_figure  # noqa: E402
from stmid.plot.figure import Margins, fixed_margins, log_frequency_axis, new_figure  # noqa: E402


def _extent_in(ax, fig):
    """(left, bottom, right, top) of an axes in inches from the figure's lower left."""
    w, h = fig.get_size_inches()
    b = ax.get_position()
    return b.x0 * w, b.y0 * h, b.x1 * w, b.y1 * h


@pytest.mark.parametrize("suptitle", [False, True])
def test_fixed_margins_place_axes_in_inches(suptitle):
    m = Margins(left_in=0.9, right_in=0.3, bottom_in=0.6, top_in=0.25, hgap_in=0.4, wgap_in=1.1, title_in=0.35)
    fig = new_figure(8.0, 6.0)
    axs = fig.subplots(3, 2)
    if suptitle:
        fig.suptitle("title")
    fixed_margins(fig, m)
    top = 6.0 - m.top_in - (m.title_in if suptitle else 0.0)
    row_h = (top - m.bottom_in - 2 * m.hgap_in) / 3
    col_w = (8.0 - m.left_in - m.right_in - m.wgap_in) / 2
    for r in range(3):
        for c in range(2):
            want = (
                m.left_in + c * (col_w + m.wgap_in),
                top - (r + 1) * row_h - r * m.hgap_in,
                m.left_in + c * (col_w + m.wgap_in) + col_w,
                top - r * (row_h + m.hgap_in),
            )
            np.testing.assert_allclose(_extent_in(axs[r, c], fig), want, rtol=0, atol=1e-12)


def test_margins_that_leave_no_room_are_refused():
    fig = new_figure(2.0, 2.0)
    fig.subplots(1, 1)
    with pytest.raises(ValueError, match="no room"):
        fixed_margins(fig, Margins(left_in=1.5, right_in=0.6))


def test_log_frequency_axis_minor_ticks_at_2_and_5():
    fig = new_figure(4.0, 3.0)
    ax = fig.subplots(1, 1)
    log_frequency_axis(ax)
    ax.set_xlim(10.0, 1e4)
    minor = ax.xaxis.get_minorticklocs()
    minor = minor[(minor >= 10.0) & (minor <= 1e4)]
    np.testing.assert_allclose(minor, [20, 50, 200, 500, 2000, 5000], rtol=1e-12, atol=0)
    assert ax.get_xscale() == "log"


def _constrained_figure():
    fig = Figure(figsize=(5, 4), layout="constrained")
    ax = fig.subplots(2, 1)
    for i, a in enumerate(ax):
        a.plot(np.arange(10.0), np.arange(10.0) ** (i + 1))
        a.set_ylabel(f"y{i} (long label)")
    fig.suptitle("constrained")
    return fig


def test_save_figure_of_a_constrained_figure_matches_savefig():
    ref, ours = io.BytesIO(), io.BytesIO()
    _constrained_figure().savefig(ref, dpi=60, format="png")
    fig = _constrained_figure()
    engine = fig.get_layout_engine()
    save_figure(fig, ours, dpi=60, format="png")
    ref.seek(0)
    ours.seek(0)
    np.testing.assert_array_equal(imread(ours), imread(ref))
    assert fig.get_layout_engine() is engine


def _draws_during(save, fig):
    """How many times ``fig`` is drawn while ``save(fig)`` runs."""
    count = [0]
    draw = fig.draw

    def counting(renderer):
        count[0] += 1
        return draw(renderer)

    fig.draw = counting
    save(fig)
    return count[0]


def test_one_draw_per_save():
    def plain(f):
        f.savefig(io.BytesIO(), dpi=40, format="png")

    def ours(f):
        save_figure(f, io.BytesIO(), dpi=40, format="png")

    assert _draws_during(plain, _constrained_figure()) == 2  # matplotlib lays out by drawing
    assert _draws_during(ours, _constrained_figure()) == 1
    fixed = new_figure(4.0, 3.0)
    fixed.subplots(2, 1)
    assert _draws_during(ours, fixed_margins(fixed)) == 1


def _outside_canvas(fig) -> list[str]:
    """What of ``fig`` is drawn outside the canvas or overlaps: every text and
    legend must lie inside, and no two axes (tick labels and titles included)
    may overlap. Extents from a real Agg render; an empty list means none."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    r = canvas.get_renderer()
    w, h = canvas.get_width_height()
    boxes = [ax.get_tightbbox(r) for ax in fig.axes]
    texts = [t for t in fig.texts if t.get_text()] + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    bad = [f"{bb} outside {w}x{h}" for bb in boxes + [t.get_window_extent(r) for t in texts]
           if not (bb.x0 >= -0.5 and bb.y0 >= -0.5 and bb.x1 <= w + 0.5 and bb.y1 <= h + 0.5)]
    for i in range(len(fig.axes)):
        for j in range(i + 1, len(fig.axes)):
            # tight boxes of neighbours may touch at the shared edge, not overlap
            ov = min(boxes[i].x1, boxes[j].x1) - max(boxes[i].x0, boxes[j].x0)
            ov_y = min(boxes[i].y1, boxes[j].y1) - max(boxes[i].y0, boxes[j].y0)
            if ov > 1.0 and ov_y > 1.0:
                bad.append(f"axes {i} and {j} overlap")
    return bad


def test_stmid_figures_fit_their_canvas():
    # the fixed margins of the Bode, fit-style and PI-map figures leave room for
    # every label, title and outside legend (truth: the rendered extents)
    from stmid.pimap import ki_crit_vs_dc_gain, pi_map, wc_grid
    from stmid.plot.bode import BODE_MARGINS, bode_axes, plot_bode
    from stmid.plot.pimap import plot_ki_crit, plot_pi_map
    from stmid.reference import pyadkin

    model = pyadkin()
    fr = model.response(np.geomspace(10.0, 2e4, 300))
    fig = new_figure(12, 7)
    for col in range(2):
        axes = bode_axes(fig, col, 2)
        plot_bode(axes, fr, label="G")
        axes[0].set_title("a title")
        axes[0].legend()
    fig.suptitle("a suptitle")
    assert _outside_canvas(fixed_margins(fig, BODE_MARGINS)) == []
    m = pi_map(model, wc_rad_s=wc_grid(1e3, 1e6, 15), dc_gain_db=[53.1, 56.9, 59.1])
    assert _outside_canvas(plot_pi_map(m)) == []
    assert _outside_canvas(plot_pi_map(m, index=1, mark=(1.0, 1e4))) == []
    assert _outside_canvas(plot_ki_crit(ki_crit_vs_dc_gain(model, wc_rad_s=1e4, dc_gain_db=np.linspace(50, 60, 4)))) == []


def test_division_figure_fits_its_canvas():
    from pathlib import Path

    from stmid.io.campaign import load_campaign
    from stmid.plot.bode import plot_division

    camp = load_campaign(Path(__file__).resolve().parents[1] / "data" / "pyadkin")
    fig = plot_division(camp.plant(), camp.controller(), title="Joint input-output division: data/pyadkin")
    assert _outside_canvas(fig) == []
    # a deep campaign folder: the title keeps the path's end (it ran off both sides)
    from stmid.plot.figure import short_path

    deep = "/tmp/walk/" + "a_very_long_directory_name_for_testing_titles/" * 3 + "campaign_2024_12_18_tip_after_crash"
    title = f"Joint input-output division: {short_path(deep)}"
    assert title.endswith("…/campaign_2024_12_18_tip_after_crash") and len(short_path(deep)) <= 70
    assert _outside_canvas(plot_division(camp.plant(), camp.controller(), title=title)) == []
    worst = f"Joint input-output division: {short_path('x' * 500)}"  # no separator: the last 69 characters
    assert short_path("x" * 500) == "…" + "x" * 69
    assert _outside_canvas(plot_division(camp.plant(), camp.controller(), title=worst)) == []
    assert short_path("data/pyadkin") == "data/pyadkin"
    win = "C:\\Users\\lab\\measurements\\2026\\" + "a_long_campaign_folder_name\\" * 2 + "tip_after_crash"
    assert short_path(win).startswith("…\\") and short_path(win).endswith("\\tip_after_crash")


def test_the_canvas_check_sees_clipped_labels():
    fig = new_figure(4.0, 3.0)
    ax = fig.subplots(1, 1)
    ax.set_ylabel("a label that needs room")
    assert _outside_canvas(fixed_margins(fig, Margins(left_in=0.05)))


def _labels(ax, which):
    """The non-empty tick labels of the x axis, as drawn."""
    ax.figure.canvas.draw()
    ticks = ax.xaxis.get_minorticklabels() if which == "minor" else ax.xaxis.get_majorticklabels()
    lo, hi = sorted(ax.get_xlim())
    return [t.get_text() for t in ticks if t.get_text() and lo <= t.get_position()[0] <= hi]


def test_log_frequency_labels_are_plain_si_text():
    # decades over several decades, minor ticks unlabelled; SI prefixes, no mathtext
    fig = new_figure(6.0, 3.0)
    ax = fig.subplots()
    log_frequency_axis(ax)
    ax.plot([10.0, 20e3], [0.0, 1.0])
    ax.set_xlim(10.0, 20e3)
    assert _labels(ax, "major") == ["10", "100", "1k", "10k"]
    assert _labels(ax, "minor") == []
    # less than a decade (1-5 GHz): the ticks at 2 and 5 are labelled too
    fig = new_figure(6.0, 3.0)
    ax = fig.subplots()
    log_frequency_axis(ax)
    ax.plot([1e9, 5e9], [0.0, 1.0])
    ax.set_xlim(1e9, 5e9)
    assert _labels(ax, "major") == ["1G"]
    assert _labels(ax, "minor") == ["2G", "5G"]


@pytest.mark.parametrize(("lo", "hi"), [
    (-0.2, 0.8),  # the 64 x 64 litho-lines scan's topography
    (180.0, 440.0),  # its C~
    (-0.09, 0.05),  # a tip-change scan's topography: 5-character ticks
    (-1234.0, 1766.0), (-2e4, 8e4),  # a user's .npz surface, a large C~
    (-0.001, -0.001), (-123456.789, -123456.789),  # constant images: 9- and 11-character ticks
    (1e-5, 3e-5), (1000.001, 1000.002),  # ticks with a scale factor or an offset above the bar
])
def test_scan_images_fit_their_canvas(lo, hi):
    # `stmid scan`'s images (fixed margins, the colour bar measured and pulled in):
    # every label inside the canvas, nothing overlapping (title, image, bar, offset
    # text; rendered extents), and the bar's labels end the stated 0.05 in inside
    from types import SimpleNamespace

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from stmid.plot.scan import IMAGE_LABELS, plot_scan_image

    img = lo + (hi - lo) * np.linspace(0.0, 1.0, 64 * 64).reshape(64, 64)
    result = SimpleNamespace(images={key: img for key in IMAGE_LABELS}, width_nm=20.0, selftune=True)
    for key in IMAGE_LABELS:
        fig = plot_scan_image(result, key)
        assert _outside_canvas(fig) == [], key
        gap_px = fig.bbox.width - fig.axes[1].get_tightbbox(FigureCanvasAgg(fig).get_renderer()).x1
        assert gap_px >= 0.05 * fig.dpi - 0.5, key


def test_scan_image_of_few_lines_has_whole_line_ticks():
    """Four lines gave ticks at -0.5, 0, 0.5, ... ("line index" 0.5)."""
    from types import SimpleNamespace

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from stmid.plot.scan import IMAGE_LABELS, plot_scan_image

    img = np.arange(4 * 16, dtype=float).reshape(4, 16)
    result = SimpleNamespace(images={key: img for key in IMAGE_LABELS}, width_nm=20.0, selftune=False)
    fig = plot_scan_image(result, "topography_a")
    FigureCanvasAgg(fig).draw()
    ticks = [t for t in fig.axes[0].get_yticks() if -0.5 <= t <= 3.5]
    assert ticks and all(float(t).is_integer() for t in ticks)


def test_pulling_in_keeps_the_canvas_and_a_figure_that_fits():
    from matplotlib.figure import Figure

    from stmid.plot.figure import pull_in_right_edge

    fig = Figure(figsize=(4.0, 3.0))
    canvas = fig.canvas
    ax = fig.add_subplot()
    ax.set_ylabel("y")
    right = fig.subplotpars.right
    assert pull_in_right_edge(fig, ax) is fig and fig.canvas is canvas
    assert fig.subplotpars.right == right  # nothing stuck out: nothing moved


def test_dither_figure_fits_its_canvas_with_small_amplitudes():
    """RW of 1e-4 V (a 0.1 mV dither): its 7-character ticks (0.00010) ran past
    the left margin, clipping the axis label; with the offset notation they
    are short and nothing leaves the canvas."""
    from stmid.lbh.estimate import estimate_dither
    from stmid.plot.lbh import plot_dither_estimate

    fs, f_d = 50_000.0, 1000.0
    t = np.arange(int(0.5 * fs)) / fs
    w = 1e-4 * np.sin(2 * np.pi * f_d * t)
    y = -2.0 + 700.0 * w
    fig = plot_dither_estimate(estimate_dither(t, y, w, fs_hz=fs, dither_hz=f_d), title="rec.csv: dither 1000 Hz")
    assert _outside_canvas(fig) == []
    rw = fig.axes[1]  # (drawn by _outside_canvas)
    labels = [t.get_text().replace("$\\mathdefault{", "").replace("}$", "") for t in rw.get_yticklabels()]
    labels = [x for x in labels if x]
    assert rw.get_ylabel() == "RW (V)" and labels and max(len(x) for x in labels) <= 5  # "-0.2", "1.0"
    assert "10^{" in rw.yaxis.get_offset_text().get_text()
