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
from rich.text import Text
from textual.containers import Horizontal
from textual_plotext import PlotextPlot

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


class TrajectoryPlot(PlotextPlot):
    """One projection; `show(...)` replaces what it draws, `render` lays it out."""

    def __init__(self, view: str, **kwargs) -> None:
        super().__init__(**kwargs)
        self.view = view
        self.axes = VIEWS[view]
        self.series: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self.labels: dict[str, tuple[float, float]] = {}
        """Object name -> its projected position."""
        self.table_height: float | None = None
        """The table's height along up, drawn as a line in the side view (None: none)."""
        self.bowl: tuple[float, float, float, float] | None = None
        """Feeding, side view: (centre, half width, bottom, rim) of the bowl's section [m]."""
        self.placed: list[tuple[str, float, float]] = []
        """The texts written on the last render and where (left end, data coordinates)."""

    def show(
        self, frame, paths: dict[str, np.ndarray | None], objects, table_z=None, task_params=None
    ) -> None:
        """paths: initial/previous/current positions (None = don't draw that one)."""
        self.series = {k: project(p, frame, self.axes) for k, p in paths.items() if p is not None}
        self.labels = {}
        for obj in objects:
            xs, ys = project(obj.position, frame, self.axes)
            # one of several cups is written "cup on the left", not a second "cup"
            text = obj.name if obj.ref == obj.name else obj.readable.removeprefix("the ")
            self.labels[text] = (float(xs[0]), float(ys[0]))
        side = self.view == "side"
        self.table_height = float(table_z) if side and table_z is not None else None
        self.bowl = _bowl_section(objects, frame, task_params or {}) if side else None
        self.refresh()

    EMPTY_TEXT = "(the plots are drawn once the scene is loaded)"

    def render(self):
        if not self.series:  # before the session: no plot to build (a faster first frame)
            return Text(self.EMPTY_TEXT, style="dim")
        theme = self._get_plotext_theme_name(self.app.theme)
        return Text.from_ansi(self.build_text(self.size.width, self.size.height, theme))

    def build_text(self, width: int, height: int, theme: str | None = None) -> str:
        """Lay out and draw at `width` x `height` cells; the plot's text with ANSI colours.

        Does what `PlotextPlot.render` does (both size calls, see textual-plotext issue
        5), after the layout, which needs the size first; a test calls it without an app.
        """
        self._draw(width, height)
        self.plt.plotsize(width, height)
        self.plt._set_size(width, height)
        if theme is not None:
            self.plt.theme(theme)
        return self.plt.build()

    def _draw(self, width: int, height: int) -> None:
        plt = self.plt
        plt.clear_figure()
        x_name, y_name = self.axes
        plt.title(title_line(f"↑ {y_name} [m]", TITLES[self.view], width))
        # any upper x label left-aligns the title; a blank braille cell, as plotext strips spaces
        plt.xlabel("\u2800", xside="upper")
        plt.ylabel(f"{x_name} [m] →", yside="right")  # bottom right, at the end of the x axis
        points = [(x, y) for xs, ys in self.series.values() for x, y in zip(xs, ys, strict=True)]
        points += list(self.labels.values())
        if self.table_height is not None:
            points.append((points[0][0] if points else 0.0, self.table_height))
        if self.bowl is not None:
            mid, half, bottom, rim = self.bowl
            points += [(mid - half, bottom), (mid + half, rim)]
        if not points:
            return
        xs, ys = zip(*points, strict=True)
        canvas_h = max(height - ROWS_OUTSIDE_CANVAS, 1)
        tick_w = 5  # first guess at the y tick labels' width; refined once they are known
        for _ in range(2):
            canvas_w = max(width - tick_w - COLUMNS_OUTSIDE_CANVAS, 1)
            xlim, ylim = equal_limits(xs, ys, canvas_w, canvas_h)
            y_ticks, y_labels = nice_ticks(*ylim, max_ticks=max(canvas_h // 3, 2))
            tick_w = max(len(s) for s in y_labels)
        canvas_w = max(width - tick_w - COLUMNS_OUTSIDE_CANVAS, 1)
        x_ticks, x_labels = nice_ticks(*xlim, max_ticks=max(canvas_w // 6, 2))
        plt.xlim(*xlim)
        plt.ylim(*ylim)
        plt.xticks(x_ticks, x_labels)
        plt.yticks(y_ticks, [s.rjust(tick_w) for s in y_labels])

        if self.table_height is not None:
            plt.hline(self.table_height, color=TABLE_COLOUR)
        if self.bowl is not None:
            mid, half, bottom, rim = self.bowl
            plt.plot(
                [mid - half, mid - half, mid + half, mid + half],
                [rim, bottom, bottom, rim],
                color=OBJECT_COLOUR,
                marker="braille",
            )
        for key in ("initial", "previous", "current"):  # current drawn last, on top
            if key in self.series:
                sx, sy = self.series[key]
                plt.plot(sx.tolist(), sy.tolist(), color=COLOURS[key], marker="braille")

        markers = list(self.labels.values())
        texts = [(name, x, y) for name, (x, y) in self.labels.items()]
        start = self._start()
        if start is not None:
            markers.append(start)
            texts.insert(0, ("start", *start))
        if self.table_height is not None:  # the table label goes at the left end of its line
            texts.append(("table", xlim[0], self.table_height))
        if markers:
            mx, my = zip(*self.labels.values(), strict=True) if self.labels else ((), ())
            if mx:
                plt.scatter(list(mx), list(my), marker="o", color=OBJECT_COLOUR)
            if start is not None:
                plt.scatter([start[0]], [start[1]], marker="●", color=START_COLOUR)
        self.placed = place_labels(texts, xlim, ylim, canvas_w, canvas_h, markers)
        for text, x, y in self.placed:
            colour = (
                START_COLOUR
                if text == "start"
                else TABLE_COLOUR
                if text == "table"
                else OBJECT_COLOUR
            )
            plt.text(text, x, y, color=colour, alignment="left")

    def _start(self) -> tuple[float, float] | None:
        """Where the path begins (every version of it starts at the same waypoint)."""
        for key in ("current", "previous", "initial"):
            if key in self.series and len(self.series[key][0]):
                xs, ys = self.series[key]
                return float(xs[0]), float(ys[0])
        return None


def _bowl_section(objects, frame, task_params) -> tuple[float, float, float, float] | None:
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
    """

    def compose(self):
        yield TrajectoryPlot("top", id="plot-top")
        yield TrajectoryPlot("side", id="plot-side")

    def update_from(self, session) -> None:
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
        for plot in self.query(TrajectoryPlot):
            plot.show(scene.frame, paths, scene.objects, scene.table_z, scene.task_params)
        self.border_title = legend_markup(k for k, p in paths.items() if p is not None)
