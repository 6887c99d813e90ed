"""Two views of the trajectory: from above (right/forward) and from the side (forward/up).

Positions are world coordinates; the person thinks in the scene's frame, so each view
projects onto `frame.direction(...)` unit vectors rather than raw x/y/z (in the demo
scene "right" is world -y). The projected series are kept on the widget (`series`) so
a test can check what is drawn without reading the braille characters.

Colours: initial grey, previous orange, current green; objects are labelled points.
"""

from __future__ import annotations

import numpy as np
from textual.containers import Horizontal
from textual_plotext import PlotextPlot

VIEWS = {"top": ("right", "forward"), "side": ("forward", "up")}
TITLES = {"top": "from above (right / forward)", "side": "from the side (forward / up)"}
COLOURS = {"initial": "gray", "previous": "orange", "current": "green"}


def project(positions: np.ndarray, frame, axes: tuple[str, str]) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) world positions -> the two coordinates along the frame's named directions."""
    pts = np.asarray(positions, dtype=float).reshape(-1, 3)
    a, b = (np.asarray(frame.direction(name), dtype=float) for name in axes)
    return pts @ a, pts @ b


class TrajectoryPlot(PlotextPlot):
    """One projection; `show(...)` replaces what it draws."""

    def __init__(self, view: str, **kwargs) -> None:
        super().__init__(**kwargs)
        self.view = view
        self.axes = VIEWS[view]
        self.series: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self.labels: dict[str, tuple[float, float]] = {}
        self._draw()

    def show(self, frame, paths: dict[str, np.ndarray | None], objects) -> None:
        """paths: initial/previous/current positions (None = don't draw that one)."""
        self.series = {k: project(p, frame, self.axes) for k, p in paths.items() if p is not None}
        self.labels = {}
        for obj in objects:
            xs, ys = project(obj.position, frame, self.axes)
            self.labels[obj.name] = (float(xs[0]), float(ys[0]))
        self._draw()
        self.refresh()

    def _draw(self) -> None:
        plt = self.plt
        plt.clear_figure()
        plt.title(TITLES[self.view])
        plt.xlabel(self.axes[0])
        plt.ylabel(self.axes[1])
        for key in ("initial", "previous", "current"):  # current drawn last, on top
            if key in self.series:
                xs, ys = self.series[key]
                plt.plot(xs.tolist(), ys.tolist(), color=COLOURS[key], marker="braille", label=key)
        if self.labels:
            xs = [p[0] for p in self.labels.values()]
            ys = [p[1] for p in self.labels.values()]
            plt.scatter(xs, ys, marker="o", color="cyan")
            for name, (x, y) in self.labels.items():
                plt.text(name, x, y, color="cyan")


class TrajectoryView(Horizontal):
    """The two plots side by side; `update_from(session)` redraws both."""

    DEFAULT_CSS = """
    TrajectoryView { height: 1fr; }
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
        for plot in self.query(TrajectoryPlot):
            plot.show(session.scene.frame, paths, session.scene.objects)
