"""robocalc.plotting and the terminal renderer (robocalc.cli.textplot): what is drawn is the data
computed, the files are valid images of the expected size, and braille dots land where they should."""

import struct
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from robocalc import plotting
from robocalc.cli import textplot
from robocalc.core.trajectory import Segment, Trajectory


def _two_segments():
    """q = 10 + 5t² on [0, 2], then 30 + 20τ − 5τ² on [2, 4] (q̇ continuous, q̈ jumps 10 → −10)."""
    return Trajectory([Segment(0.0, 2.0, np.array([10.0, 0.0, 5.0])),
                       Segment(2.0, 4.0, np.array([30.0, 20.0, -5.0]))])


def _png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_figure_holds_the_computed_samples_and_the_via_points():
    tr = _two_segments()
    fig = plotting.joint_trajectory_figure([tr], ["θ1"], limits={"dq": 25, "ddq": 12}, title="two")
    assert [p.ylabel for p in fig.panels] == ["θ1", "θ̇1", "θ̈1"]
    for order, p in enumerate(fig.panels):
        s = p.series[0]
        # each segment sampled with its own polynomial, both ends: the values are the segment's
        first = s.x <= 2.0
        first[np.flatnonzero(s.x == 2.0)[-1]] = False          # the second copy of t = 2 is segment 2's
        assert np.allclose(s.y[first], tr.segments[0].value(s.x[first], order))
        assert np.allclose(s.y[~first], tr.segments[1].value(s.x[~first], order))
        assert p.vlines == [2.0]
    assert fig.panels[0].markers == [(0.0, 10.0), (2.0, 30.0), (4.0, 50.0)]
    assert fig.panels[1].bands == [(-25.0, 25.0)] and fig.panels[2].bands == [(-12.0, 12.0)]
    assert fig.panels[0].bands == []
    # the jump of q̈ at the via point is drawn as a step: both values at t = 2
    s = fig.panels[2].series[0]
    assert set(np.round(s.y[s.x == 2.0], 12)) == {10.0, -10.0}


def test_matplotlib_axes_draw_exactly_the_figure_data():
    pytest.importorskip("matplotlib")
    tr = _two_segments()
    fig = plotting.joint_trajectory_figure([tr, tr], ["q1", "q2"], limits={"dq": 25})
    mfig = plotting.draw(fig)
    try:
        axes = mfig.axes
        assert len(axes) == 3
        for ax, panel in zip(axes, fig.panels):
            curves = [ln for ln in ax.lines if ln.get_label() in ("q1", "q2")]
            assert len(curves) == 2
            for ln, s in zip(curves, panel.series):
                x, y = ln.get_data()
                assert np.array_equal(np.asarray(x), s.x) and np.array_equal(np.asarray(y), s.y)
        assert [t.get_text() for t in axes[0].get_legend().get_texts()] == ["q1", "q2"]
        knots = [ln for ln in axes[0].lines if ln.get_label() == "_knots"][0]
        kx, ky = knots.get_data()
        assert list(zip(map(float, kx), map(float, ky))) == fig.panels[0].markers
        assert len(axes[1].patches) == 1                   # the shaded ±q̇ limit band
    finally:
        import matplotlib.pyplot as plt

        plt.close(mfig)


def test_png_has_the_figure_size_and_svg_is_xml_with_a_size(tmp_path):
    pytest.importorskip("matplotlib")
    tr = _two_segments()
    png = plotting.plot_joint_trajectories(str(tmp_path / "t.png"), [tr], ["q"])
    assert _png_size(tmp_path / "t.png") == (700, 700) and png == str(tmp_path / "t.png")
    svg = plotting.plot_joint_trajectories(str(tmp_path / "t.svg"), [tr], ["q"])
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg") and root.get("width").endswith("pt") and root.get("height").endswith("pt")
    assert float(root.get("width")[:-2]) == pytest.approx(7 * 72)


def test_workspace_figure_planar_and_spatial():
    pts = np.random.default_rng(0).normal(size=(3, 50))
    fig = plotting.workspace_figure(pts, planar=True, annulus=(0.5, 2.0))
    assert len(fig.panels) == 1 and [s.label for s in fig.panels[0].series] == ["tip", "r = 0.5", "r = 2"]
    assert np.array_equal(fig.panels[0].series[0].x, pts[0])
    circle = fig.panels[0].series[2]
    assert np.allclose(np.hypot(circle.x, circle.y), 2.0)
    fig = plotting.workspace_figure(pts)
    assert [p.title for p in fig.panels] == ["x–y", "x–z", "3-D"]
    assert np.array_equal(fig.panels[1].series[0].y, pts[2]) and np.array_equal(fig.panels[2].series[0].z, pts[2])
    big = plotting.workspace_figure(np.zeros((3, 30)), max_points=10)
    assert big.panels[0].series[0].x.size == 10


def test_wrong_suffix_is_refused_before_matplotlib():
    from robocalc.errors import InputError

    with pytest.raises(InputError, match=".png or .svg"):
        plotting.plot_joint_trajectories("x.pdf", [_two_segments()], ["q"])


# ---------------------------------------------------------------- the terminal renderer

def test_braille_encoding_round_trips():
    for bits in (0, 1, 0x47, 0xB8, 0xFF):
        dots = textplot.dots_of(textplot.braille(bits))
        assert sum(textplot._BITS[d] for d in dots) == bits
    assert textplot.dots_of("⣿") == set(textplot._BITS) and textplot.dots_of("a") == set()


def _decoded(rows):
    """Every dot (column, row) of rendered braille rows."""
    out = set()
    for cy, row in enumerate(rows):
        for cx, ch in enumerate(row):
            out |= {(2 * cx + dx, 4 * cy + dy) for dx, dy in textplot.dots_of(ch)}
    return out


def test_a_line_is_drawn_dot_to_dot_on_the_diagonal():
    cv = textplot.Canvas(10, 5, (0, 1), (0, 1))          # 20 × 20 dots
    cv.line([0, 1], [0, 1])
    dots = _decoded(cv.rows())
    assert (0, 19) in dots and (19, 0) in dots and len(dots) == 20
    assert all(c + r == 19 for c, r in dots)


def test_points_outside_the_window_and_nan_are_left_out():
    cv = textplot.Canvas(4, 2, (0, 1), (0, 1))
    cv.points([0.5, 2.0, float("nan")], [0.5, 0.5, 0.5])
    assert len(_decoded(cv.rows())) == 1


def test_a_knot_is_a_dotted_vertical_under_the_curve():
    cv = textplot.Canvas(10, 2, (0, 1), (0, 1))
    cv.vline(0.5)
    col = cv.dot(0.5, 0)[0]
    assert {c for c, _ in cv.dots} == {col} and len(cv.dots) == 4        # every second of 8 rows
    cv.line([0, 1], [0.5, 0.5], series=0)
    assert textplot.GUIDE in cv.dots.values() and 0 in cv.dots.values()


def test_rendered_panel_puts_the_samples_where_the_data_say():
    tr = _two_segments()
    fig = plotting.joint_trajectory_figure([tr], ["q"])
    lines = textplot.render_panel(fig.panels[0], width=40, height=8)
    rows = [ln.split("┤" if "┤" in ln else "│", 1)[1] for ln in lines[:8]]
    dots = _decoded(rows)
    # q(0) = 10 is the bottom-left dot, q(4) = 50 the top-right one
    assert (0, 31) in dots and (79, 0) in dots
    assert lines[0].lstrip().startswith("50") and lines[7].lstrip().startswith("10")
    assert lines[-1].rstrip().endswith("4 t")


def test_colour_marks_each_series_and_the_legend():
    tr = _two_segments()
    fig = plotting.joint_trajectory_figure([tr, tr], ["q1", "q2"])
    text = "\n".join(textplot.render_figure(fig, colour=True))
    assert "\033[34m" in text and "q1" in text.splitlines()[-1] and "q2" in text.splitlines()[-1]
    plain = "\n".join(textplot.render_figure(fig))
    assert "\033[" not in plain


from hypothesis import given, strategies as st  # noqa: E402


@given(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_a_segment_is_an_unbroken_run_of_dots_between_its_ends(x0, y0, x1, y1):
    cv = textplot.Canvas(12, 4, (0, 1), (0, 1))
    cv.line([x0, x1], [y0, y1])
    dots = set(cv.dots)
    a, b = cv.dot(x0, y0), cv.dot(x1, y1)
    assert a in dots and b in dots
    # 8-connected: every dot but the ends has a neighbour on each side along the walk
    walk = textplot._bresenham(a, b)
    assert set(walk) == dots
    assert all(max(abs(p[0] - q[0]), abs(p[1] - q[1])) == 1 for p, q in zip(walk, walk[1:]))


def test_limits_are_dotted_lines_in_the_terminal_too():
    tr = _two_segments()
    fig = plotting.joint_trajectory_figure([tr], ["q"], limits={"dq": 25})
    panel = fig.panels[1]
    xr = (0.0, 4.0)
    lines = textplot.render_panel(panel, width=40, height=8, xlim=xr)
    # the window takes in the band ±25: its top and bottom labels are the limits
    assert lines[0].lstrip().startswith("25") and lines[7].lstrip().startswith("-25")
    top = lines[0].split("┤", 1)[1]
    assert sum(1 for ch in top if textplot.dots_of(ch)) >= 40 // 3      # the dotted +25 line
