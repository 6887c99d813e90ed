"""The trajectory plots' layout: label placement, limits and ticks as pure functions,
then the drawn text of real plots (labels whole, inside the frame; start and table shown).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from extract_chat.formats.scene_files import load_scene
from extract_chat.tui.widgets.trajectory import (
    CELL_ASPECT,
    ELLIPSIS,
    MAX_LABEL_CELLS,
    TrajectoryPlot,
    TrajectoryView,
    equal_limits,
    legend_markup,
    nice_ticks,
    place_label,
    place_labels,
    to_cell,
)

REPO = Path(__file__).resolve().parents[2]

XLIM, YLIM = (-0.3, 0.3), (0.0, 0.4)
W, H = 36, 24


def label_cells(x, y, text, xlim=XLIM, ylim=YLIM, w=W, h=H):
    col, row = to_cell(x, y, xlim, ylim, w, h)
    return {(c, row) for c in range(col, col + len(text))}


def test_a_label_anywhere_stays_wholly_inside_the_canvas():
    rng = np.random.default_rng(7)
    names = ["cup", "water jug", "a very long object name indeed", "x"]
    for _ in range(300):
        x, y = rng.uniform(*XLIM), rng.uniform(*YLIM)
        w = int(rng.integers(4, 60))
        lx, ly, text = place_label(x, y, names[rng.integers(len(names))], XLIM, YLIM, w, H)
        col, row = to_cell(lx, ly, XLIM, YLIM, w, H)
        assert 0 <= col and col + len(text) <= w, (x, y, w, text, col)
        assert 0 <= row < H


def test_a_label_at_the_right_edge_moves_to_the_left_of_its_marker_whole():
    x, y = XLIM[1], 0.2
    lx, ly, text = place_label(x, y, "water jug", XLIM, YLIM, W, H)
    assert text == "water jug"
    col, row = to_cell(lx, ly, XLIM, YLIM, W, H)
    assert (col + len(text), row) == to_cell(x, y, XLIM, YLIM, W, H)  # ends beside the marker


def test_a_label_in_the_open_sits_right_of_its_marker():
    x, y = 0.0, 0.2
    lx, ly, text = place_label(x, y, "cup", XLIM, YLIM, W, H)
    marker_col, marker_row = to_cell(x, y, XLIM, YLIM, W, H)
    assert to_cell(lx, ly, XLIM, YLIM, W, H) == (marker_col + 1, marker_row)


def test_a_long_name_is_shortened_with_an_ellipsis():
    _, _, text = place_label(0.0, 0.2, "previous position of the water jug", XLIM, YLIM, W, H)
    assert len(text) == MAX_LABEL_CELLS and text.endswith(ELLIPSIS)
    assert text.startswith("previous")
    _, _, narrow = place_label(0.0, 0.2, "water jug", XLIM, YLIM, 6, H)
    assert len(narrow) == 6 and narrow == "water" + ELLIPSIS


def test_labels_of_clustered_objects_do_not_overlap_each_other_or_the_markers():
    points = [
        ("cup", 0.0, 0.2),
        ("bowl", 0.01, 0.2),
        ("apple", 0.0, 0.205),
        ("water jug", 0.29, 0.2),
    ]
    markers = [(x, y) for _, x, y in points]
    placed = place_labels(points, XLIM, YLIM, W, H, markers)
    marker_cells = {to_cell(x, y, XLIM, YLIM, W, H) for x, y in markers}
    seen: set = set()
    for text, x, y in placed:
        cells = label_cells(x, y, text)
        assert not cells & seen, f"{text!r} overlaps an earlier label"
        assert not cells & marker_cells, f"{text!r} covers a marker"
        seen |= cells
    assert [t for t, _, _ in placed] == ["cup", "bowl", "apple", "water jug"]


def test_equal_limits_hold_every_point_with_a_margin():
    xs, ys = [0.0, 0.3, 0.1], [0.02, 0.05, 0.35]
    xlim, ylim = equal_limits(xs, ys, 40, 20)
    assert xlim[0] < min(xs) and xlim[1] > max(xs)
    assert ylim[0] < min(ys) and ylim[1] > max(ys)


@pytest.mark.parametrize("size", [(40, 20), (20, 30), (60, 10)])
def test_equal_limits_give_both_axes_one_scale(size):
    w, h = size
    xlim, ylim = equal_limits([0.0, 0.3], [0.0, 0.1], w, h)
    x_m_per_column = (xlim[1] - xlim[0]) / w
    y_m_per_row = (ylim[1] - ylim[0]) / h
    assert y_m_per_row == pytest.approx(CELL_ASPECT * x_m_per_column)


def test_equal_limits_of_a_single_point_are_not_empty():
    xlim, ylim = equal_limits([0.1], [0.1], 30, 15)
    assert xlim[0] < 0.1 < xlim[1] and ylim[0] < 0.1 < ylim[1]


def test_nice_ticks_are_round_inside_the_range_and_labelled():
    values, labels = nice_ticks(-0.23, 0.41, max_ticks=6)
    assert values == pytest.approx([-0.2, 0.0, 0.2, 0.4])
    assert labels == ["-0.2", "0", "0.2", "0.4"]
    assert 2 <= len(nice_ticks(0.0, 0.05, 4)[0]) <= 4


def test_the_legend_names_each_colour_in_words():
    assert legend_markup(["previous", "current"]) == (
        "[orange]previous[/] (orange) · [green]current[/] (green)"
    )


# --- drawn text ----------------------------------------------------------------------


def drawn(scene_name: str, view: str, width: int, height: int, moved_up_m: float = 0.05):
    """The plain text of one view of a scene, its path and a copy moved up (as 'previous')."""
    scene = load_scene(REPO / "scenes" / scene_name)
    plot = TrajectoryPlot(view)
    pos = scene.trajectory.positions
    plot.show(
        scene.frame,
        {"previous": pos + [0, 0, moved_up_m], "current": pos},
        scene.objects,
        scene.table_z,
        scene.task_params,
    )
    text = plot.build_text(width, height, theme="clear")
    return plot, re.sub(r"\x1b\[[0-9;]*m", "", text).splitlines()


def canvas_rows(lines: list[str]) -> list[str]:
    """The rows between the plot's frame lines, without the frame and the tick labels."""
    top = next(i for i, line in enumerate(lines) if "┌" in line)
    bottom = next(i for i, line in enumerate(lines) if "└" in line)
    return [re.split(r"[│┤├]", line, maxsplit=1)[1][:-1] for line in lines[top + 1 : bottom]]


@pytest.mark.parametrize("view", ["top", "side"])
@pytest.mark.parametrize("width", [30, 38, 50])
def test_every_object_label_is_drawn_whole_inside_the_frame(view, width):
    plot, lines = drawn("demo.json", view, width, 28)
    canvas = "\n".join(canvas_rows(lines))
    for name in plot.labels:
        assert name in canvas, f"{name!r} missing or cut in:\n" + "\n".join(lines)
    assert "start" in canvas
    assert "previous" not in canvas and "current" not in canvas  # no legend over the data


def test_the_side_view_draws_the_table_and_the_axis_titles():
    _, lines = drawn("demo.json", "side", 40, 26)
    assert any("table" in row and "─" in row for row in canvas_rows(lines))
    assert lines[0].startswith("↑ up [m]")
    assert lines[-1].rstrip().endswith("forward [m] →")


def test_the_top_view_names_its_axes():
    _, lines = drawn("demo.json", "top", 40, 26)
    assert lines[0].startswith("↑ forward [m]")
    assert lines[-1].rstrip().endswith("right [m] →")


def test_the_feeding_side_view_draws_the_bowl_down_to_its_bottom():
    plot, lines = drawn("feeding.json", "side", 40, 30)
    centre, half_width, bottom, rim = plot.bowl
    scene = load_scene(REPO / "scenes" / "feeding.json")
    assert bottom == scene.task_params["bowl_bottom_z"]
    assert half_width == scene.find_object("bowl").size_radius_m
    assert "bowl" in "\n".join(canvas_rows(lines))


async def test_the_legend_in_the_border_lists_the_paths_shown(harness):
    async with harness() as h:
        view = h.app.query_one(TrajectoryView)
        assert "current" in view.border_title and "previous" not in view.border_title
        await h.say("go up")
        assert "previous" in view.border_title and "(orange)" in view.border_title
        side = h.app.query_one("#plot-side", TrajectoryPlot)
        assert side.table_height == h.session.scene.table_z
        rendered = side.render().plain
        assert "start" in rendered


@pytest.mark.parametrize("size", [(30, 20), (47, 33)])
def test_the_canvas_has_the_size_the_layout_assumes(size):
    """Label placement counts cells; plotext must give the canvas exactly those cells."""
    from extract_chat.tui.widgets.trajectory import COLUMNS_OUTSIDE_CANVAS, ROWS_OUTSIDE_CANVAS

    width, height = size
    _, lines = drawn("demo.json", "side", width, height)
    rows = canvas_rows(lines)
    assert len(lines) == height
    assert len(rows) == height - ROWS_OUTSIDE_CANVAS
    tick_width = lines[1].index("┌")
    assert {len(r) for r in rows} == {width - tick_width - COLUMNS_OUTSIDE_CANVAS}


def test_a_narrow_axis_range_still_gets_two_ticks():
    values, labels = nice_ticks(-0.33, 0.33, max_ticks=3)
    assert len(values) >= 2 and all(-0.33 <= v <= 0.33 for v in values)


def test_the_title_row_keeps_the_view_name_when_it_fits_and_the_axis_title_always():
    from extract_chat.tui.widgets.trajectory import title_line

    assert title_line("↑ forward [m]", "from above", 32).split() == [
        "↑",
        "forward",
        "[m]",
        "from",
        "above",
    ]
    assert len(title_line("↑ forward [m]", "from above", 32)) <= 32
    assert title_line("↑ forward [m]", "from above", 20) == "↑ forward [m]"


def test_two_cups_are_two_labels_each_with_its_description():
    """Same-named objects (issue 20) get one label each ("cup on the left"), not one "cup"."""
    from pathlib import Path

    from extract_chat.formats.scene_files import load_scene
    from extract_chat.tui.widgets.trajectory import TrajectoryPlot

    scene = load_scene(Path(__file__).resolve().parents[2] / "extract_chat" / "data" / "refs" / "two_cups.json")
    plot = TrajectoryPlot(view="top")
    plot.show(scene.frame, {"current": scene.trajectory.positions}, scene.objects, scene.table_z)
    assert set(plot.labels) == {"cup on the left", "cup on the right", "bowl", "water jug"}
