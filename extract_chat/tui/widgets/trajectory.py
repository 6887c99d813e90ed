"""Two views of the trajectory: from above (right/forward) and from the side (forward/up).

Positions are world coordinates; the person thinks in the scene's frame, so each view
projects onto `frame.direction(...)` unit vectors rather than raw x/y/z (in the demo
scene "right" is world -y). The projected series are kept on the widget (`series`) so
a test can check what is drawn without reading the braille characters.

Layout is decided at render time, when the plot's size in cells is known, by pure
functions a test can call without Textual: `equal_limits` (the same metres per unit of
screen length on both axes, a cell being about twice as tall as wide), `nice_ticks`
(our own tick labels, so their width - and with it the canvas width - is known) and
`place_label` / `place_labels` (a label sits beside its marker, moves left or to a
neighbouring row rather than run off the canvas or over another label, and is shortened
with an ellipsis when it cannot fit). Plotext's own legend would be drawn inside the
canvas over the data, so the legend is the view's border title instead; the axis titles
go where a reader looks for them: the vertical one above its axis, top left, the
horizontal one at the right end of its axis, bottom right.

Colours: initial grey, previous orange, current green; objects are cyan points.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
from textual.containers import Horizontal
from textual.widgets import Static

VIEWS = {"top": ("right", "forward"), "side": ("forward", "up")}
TITLES = {"top": "from above", "side": "from the side"}
COLOURS = {"initial": "gray", "previous": "orange", "current": "green"}
LEGEND_NAMES = {"initial": "grey", "previous": "orange", "current": "green"}
LEGEND_STYLES = {"initial": "grey", "previous": "orange", "current": "green"}
OBJECT_COLOUR = "cyan"
START_COLOUR = "white"
TABLE_COLOUR = "gray"

CELL_ASPECT = 2.0
"""Height of a terminal cell over its width (roughly; fonts differ)."""
MARGIN_FRACTION = 0.08
"""Empty space around the data, as a fraction of its larger span."""
MIN_SPAN_M = 0.05
"""The smallest range an axis shows [m], so a still or flat path is not magnified."""
MAX_LABEL_CELLS = 14
ELLIPSIS = "…"
EMPTY_PLOT_TEXT = "(the plots are drawn once the scene is loaded)"

# Rows and columns plotext spends outside the canvas with our settings: the title row,
# the two frame lines, the x tick labels and the bottom row for the x axis title; the
# y axis line and the right frame line besides the y tick labels.
ROWS_OUTSIDE_CANVAS = 5
COLUMNS_OUTSIDE_CANVAS = 2

Limits = tuple[float, float]
Cell = tuple[int, int]  # (column from the left, row from the bottom), 0-based


def project(positions: np.ndarray, frame, axes: tuple[str, str]) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) world positions -> the two coordinates along the frame's named directions."""
    pts = np.asarray(positions, dtype=float).reshape(-1, 3)
    a, b = (np.asarray(frame.direction(name), dtype=float) for name in axes)
    return pts @ a, pts @ b


# --- layout: pure functions of numbers and cell counts ----------------------------------


def equal_limits(
    xs: Iterable[float],
    ys: Iterable[float],
    width_cells: int,
    height_cells: int,
    cell_aspect: float = CELL_ASPECT,
    margin_fraction: float = MARGIN_FRACTION,
    min_span_m: float = MIN_SPAN_M,
) -> tuple[Limits, Limits]:
    """Limits that hold every point with a margin and give both axes one scale.

    One scale means the same metres per unit of screen length: a row, `cell_aspect`
    times taller than a column is wide, spans `cell_aspect` times the metres. The axis
    with room to spare is widened about its centre.
    """
    xs, ys = np.asarray(list(xs), dtype=float), np.asarray(list(ys), dtype=float)
    if xs.size == 0 or ys.size == 0:
        return (-min_span_m / 2, min_span_m / 2), (-min_span_m / 2, min_span_m / 2)
    x_lo, x_hi, y_lo, y_hi = xs.min(), xs.max(), ys.min(), ys.max()
    margin = margin_fraction * max(x_hi - x_lo, y_hi - y_lo, min_span_m)
    x_span = max(x_hi - x_lo + 2 * margin, min_span_m)
    y_span = max(y_hi - y_lo + 2 * margin, min_span_m)
    width, height = max(width_cells, 1), max(height_cells, 1) * cell_aspect
    m_per_unit = max(x_span / width, y_span / height)
    x_span, y_span = m_per_unit * width, m_per_unit * height
    x_mid, y_mid = (x_lo + x_hi) / 2, (y_lo + y_hi) / 2
    return (x_mid - x_span / 2, x_mid + x_span / 2), (y_mid - y_span / 2, y_mid + y_span / 2)


def nice_ticks(lo: float, hi: float, max_ticks: int) -> tuple[list[float], list[str]]:
    """Round tick values (1, 2 or 5 times a power of ten apart) inside [lo, hi], and labels."""
    max_ticks = max(max_ticks, 2)
    span = hi - lo
    if not (span > 0 and math.isfinite(span)):
        return [lo], [f"{lo:.2f}"]
    raw = span / (max_ticks - 1)
    power = 10 ** math.floor(math.log10(raw))
    steps = [m * power for m in (0.1, 0.2, 0.5, 1, 2, 5, 10)]
    step = next(st for st in steps if st >= raw)

    def values_for(step: float) -> list[float]:
        first, last = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
        return [k * step for k in range(first, last + 1)]

    values = values_for(step)
    while len(values) < 2 and step > steps[0]:  # a round step that left one tick: finer
        step = max(st for st in steps if st < step)
        values = values_for(step)
    decimals = max(0, -math.floor(math.log10(step) + 1e-9))
    labels = [f"{v:.{decimals}f}" for v in values]
    labels = ["0" if set(lab) <= set("-0.") else lab for lab in labels]  # no "-0.00"
    return values, labels


def to_cell(
    x: float, y: float, xlim: Limits, ylim: Limits, width_cells: int, height_cells: int
) -> Cell:
    """The canvas cell plotext draws a point in (it rounds onto W-1 by H-1 intervals)."""
    col = round((x - xlim[0]) / (xlim[1] - xlim[0]) * (width_cells - 1))
    row = round((y - ylim[0]) / (ylim[1] - ylim[0]) * (height_cells - 1))
    return col, row


def from_cell(
    cell: Cell, xlim: Limits, ylim: Limits, width_cells: int, height_cells: int
) -> tuple[float, float]:
    """The data coordinates plotext maps onto a cell's centre (inverse of `to_cell`)."""
    col, row = cell
    x = xlim[0] + col / max(width_cells - 1, 1) * (xlim[1] - xlim[0])
    y = ylim[0] + row / max(height_cells - 1, 1) * (ylim[1] - ylim[0])
    return x, y


def shorten(text: str, max_cells: int) -> str:
    """`text` cut to `max_cells` characters, the last one an ellipsis when it was cut."""
    if max_cells <= 0:
        return ""
    return text if len(text) <= max_cells else text[: max_cells - 1].rstrip() + ELLIPSIS


def place_label(
    x: float,
    y: float,
    text: str,
    xlim: Limits,
    ylim: Limits,
    width_cells: int,
    height_cells: int | None = None,
    taken: frozenset[Cell] | set[Cell] = frozenset(),
) -> tuple[float, float, str]:
    """Where to write `text` (left-aligned) for a marker at (x, y), and the text to write.

    Tries, in order: right of the marker, left of it, then the rows below and above
    (right, left, or starting at the marker), and keeps the first spot that lies wholly
    inside the canvas and neither covers nor touches a `taken` cell. When none does, the label is pushed
    inside the canvas at the marker's row. Text longer than `MAX_LABEL_CELLS` or the
    canvas is shortened with an ellipsis.
    """
    height_cells = width_cells if height_cells is None else height_cells
    text = shorten(text, min(MAX_LABEL_CELLS, width_cells))
    n = len(text)
    col, row = to_cell(x, y, xlim, ylim, width_cells, height_cells)
    col = min(max(col, 0), width_cells - 1)
    row = min(max(row, 0), height_cells - 1)

    def fits(start: int, r: int) -> bool:
        if start < 0 or start + n > width_cells or not 0 <= r < height_cells:
            return False
        # one clear cell either side, so two labels never run together (own marker aside)
        return not any(
            (c, r) in taken and (c, r) != (col, row) for c in range(start - 1, start + n + 1)
        )

    candidates = [(col + 1, row), (col - n, row)]
    for dr in (-1, 1, -2, 2):
        candidates += [(col + 1, row + dr), (col - n, row + dr), (col - n // 2, row + dr)]
    start, r = next(
        (c for c in candidates if fits(*c)),
        (min(max(col + 1, 0), width_cells - n), row),
    )
    lx, ly = from_cell((start, r), xlim, ylim, width_cells, height_cells)
    return lx, ly, text


def place_labels(
    labels: Sequence[tuple[str, float, float]],
    xlim: Limits,
    ylim: Limits,
    width_cells: int,
    height_cells: int,
    markers: Iterable[tuple[float, float]] = (),
) -> list[tuple[str, float, float]]:
    """Place labels one after another; each avoids the markers and the labels before it."""
    taken = {to_cell(x, y, xlim, ylim, width_cells, height_cells) for x, y in markers}
    placed = []
    for text, x, y in labels:
        lx, ly, shown = place_label(x, y, text, xlim, ylim, width_cells, height_cells, taken)
        col, row = to_cell(lx, ly, xlim, ylim, width_cells, height_cells)
        taken.update((c, row) for c in range(col, col + len(shown)))
        placed.append((shown, lx, ly))
    return placed


def title_line(axis_title: str, view_title: str, width_cells: int) -> str:
    """The top row: the vertical axis's title at the left, the view's name near the middle
    (or just after the axis title when the row is narrow); the axis title alone if both
    do not fit."""
    gap = max(2, (width_cells - len(view_title)) // 2 - len(axis_title))
    line = axis_title + " " * gap + view_title
    return line if len(line) <= width_cells else axis_title


def legend_markup(keys: Iterable[str]) -> str:
    """'initial (grey) · previous (orange) · current (green)' for the series shown."""
    keys = set(keys)
    return " · ".join(
        f"[{LEGEND_STYLES[k]}]{k}[/] ({LEGEND_NAMES[k]})"
        for k in ("initial", "previous", "current")
        if k in keys
    )


# --- widgets -------------------------------------------------------------------------


def bowl_section(objects, frame, task_params) -> tuple[float, float, float, float] | None:
    """The feeding bowl as seen from the side, from the task's facts; None without them."""
    name, bottom = task_params.get("bowl"), task_params.get("bowl_bottom_z")
    bowl = next((o for o in objects if o.name == name), None)
    if bowl is None or bottom is None:
        return None
    xs, ys = project(bowl.position, frame, VIEWS["side"])
    rim = float(task_params.get("food_surface_z", ys[0]))
    return float(xs[0]), bowl.size_radius_m, float(bottom), max(rim, float(bottom))


class TrajectoryView(Horizontal):
    """The two plots side by side, the legend in the border; `update_from(session)` redraws."""

    DEFAULT_CSS = """
    TrajectoryView {
        height: 1fr;
        border: round $secondary 50%;
        border-title-align: left;
    }
    TrajectoryView > .plot-placeholder {
        width: 1fr;
        height: 1fr;
        text-style: dim;
    }
    """

    def compose(self):
        # placeholders until there is a path: the plots (plotext) are imported then
        yield Static(EMPTY_PLOT_TEXT, id="plot-top-placeholder", classes="plot-placeholder")
        yield Static(EMPTY_PLOT_TEXT, id="plot-side-placeholder", classes="plot-placeholder")

    def update_from(self, session) -> None:
        from extract_chat.tui.widgets.trajectory_plot import TrajectoryPlot

        prev = session.previous
        cur, first = session.current, session.initial
        paths = {  # a snapshot is drawn once, in its most recent role
            "initial": first.trajectory.positions
            if first is not cur and first is not prev
            else None,
            "previous": prev.trajectory.positions if prev is not None and prev is not cur else None,
            "current": cur.trajectory.positions,
        }
        scene = session.scene
        plots = list(self.query(TrajectoryPlot))
        if not plots:  # the first path: the plots replace the placeholders
            plots = [TrajectoryPlot("top", id="plot-top"), TrajectoryPlot("side", id="plot-side")]
            self.query(".plot-placeholder").remove()
            self.mount(*plots)
        for plot in plots:
            plot.show(scene.frame, paths, scene.objects, scene.table_z, scene.task_params)
        self.border_title = legend_markup(k for k, p in paths.items() if p is not None)


def __getattr__(name: str):
    """`TrajectoryPlot` from here too (it lives in `trajectory_plot`, imported on use)."""
    if name == "TrajectoryPlot":
        from extract_chat.tui.widgets.trajectory_plot import TrajectoryPlot

        return TrajectoryPlot
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
