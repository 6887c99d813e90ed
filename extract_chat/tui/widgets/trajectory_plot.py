"""The plot widget of `trajectory`: one projection drawn with plotext.

A module of its own so that plotext (through textual-plotext) is imported when the
session has a path to draw, not for the TUI's first frame: `TrajectoryView` shows
placeholders until then (issue 19). The layout helpers it uses live in `trajectory`.
"""

from __future__ import annotations

import numpy as np
from rich.text import Text
from textual_plotext import PlotextPlot

from extract_chat.tui.widgets.trajectory import (
    COLOURS,
    COLUMNS_OUTSIDE_CANVAS,
    EMPTY_PLOT_TEXT,
    OBJECT_COLOUR,
    ROWS_OUTSIDE_CANVAS,
    START_COLOUR,
    TABLE_COLOUR,
    TITLES,
    VIEWS,
    bowl_section,
    equal_limits,
    nice_ticks,
    place_labels,
    project,
    title_line,
)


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
        self.bowl = bowl_section(objects, frame, task_params or {}) if side else None
        self.refresh()

    EMPTY_TEXT = EMPTY_PLOT_TEXT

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
