"""Why the last turn did what it did: the chosen feature(s), the phrase, the score, and
the runners-up in a small table.

Filled from a turn record (the engine's, or one read back from a recording): it covers
answers to a question too, where the engine applies a feature without a fresh match.
`feature_ids` and `candidate_rows` keep the shown values as data for tests.
A run's report is longer than the panel's height: the panel scrolls (mouse wheel,
scrollbar) rather than clipping the last lines, and never takes the prompt's keyboard.
"""

from __future__ import annotations

from rich.text import Text
from textual.containers import VerticalScroll
from textual.widgets import DataTable, Static

TOP_CANDIDATES = 5


class ExplanationPanel(VerticalScroll, can_focus=False):
    DEFAULT_CSS = """
    ExplanationPanel { height: auto; }
    ExplanationPanel > DataTable { height: auto; max-height: 8; }
    """

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.feature_ids: list[str] = []
        self.candidate_rows: list[tuple[str, float, str]] = []
        self.report_lines: list[str] = []
        self.resolution: str | None = None
        """How a follow-up was read ("'more' repeats: move up (turn 3)"), else None."""

    def compose(self):
        yield Static("No turn yet.", id="explain-summary")
        table = DataTable(id="explain-table", show_cursor=False, zebra_stripes=True)
        table.can_focus = False  # the prompt keeps the keyboard
        yield table

    def on_mount(self) -> None:
        self.query_one(DataTable).add_columns("feature", "score", "closest phrase")

    def show_reply(self, reply) -> None:
        """The engine's reply: everything needed is in its turn record (a run: its report)."""
        run = getattr(reply, "run", None)
        if run is not None:
            self.show_run(run.lines())
            return
        self.show_turn(reply.turn or {}, kind=reply.kind)

    def show_run(self, lines: list[str]) -> None:
        """A run's full report, one fact per line (live, or a recorded run's `lines`)."""
        self.feature_ids, self.candidate_rows = [], []
        self.report_lines = list(lines)
        self.query_one("#explain-summary", Static).update(Text("\n".join(lines)))
        self.query_one(DataTable).clear()

    def show_turn(self, turn: dict, kind: str = "") -> None:
        """A turn record (live, or read back from a recording for replay)."""
        features = turn.get("features") or []
        candidates = turn.get("candidates") or []
        self.feature_ids = [f["id"] for f in features]
        self.report_lines = []
        summary = Text()
        if features:
            for i, f in enumerate(features):
                how = (
                    f"amount {f['amount']:g}"
                    if f.get("amount") is not None
                    else f"intensity {f.get('intensity', 1):g}"
                )
                summary.append("\n" if i else "")
                summary.append(f["id"], style="bold")
                summary.append(
                    f"  matched {f.get('phrase')!r} at {f.get('confidence', 0):.2f} ({how})"
                )
        elif candidates:
            best = candidates[0]
            summary.append(
                f"nothing applied ({turn.get('reason') or turn.get('decision') or kind})"
            )
            summary.append(f"; best {best['id']} at {best['score']:.2f}")
        else:
            summary.append(f"{turn.get('kind', 'command')}: {turn.get('decision', kind)}")
        self.resolution = turn.get("explanation")
        if self.resolution:
            summary.append(f"\nfollow-up: {self.resolution}")
        if turn.get("effect"):
            summary.append(f"\neffect: {turn['effect']}")
        self.query_one("#explain-summary", Static).update(summary)
        table = self.query_one(DataTable)
        table.clear()
        rows = [
            (c["id"], float(c["score"]), c.get("phrase") or "") for c in candidates[:TOP_CANDIDATES]
        ]
        self.candidate_rows = rows
        for fid, score, phrase in rows:
            table.add_row(fid, f"{score:.2f}", phrase)
