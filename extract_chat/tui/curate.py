"""Review curation proposals full-screen: `make_curation_app(plan, matchers).run()`.

Why it is built this way:
- The proposals, the failures they come from and their effect are computed before the
  app opens (`extract_chat.commands.curate.curate`); the app only takes decisions,
  held in a headless `Review`, and rematches when the wording changes.
- Rematching runs `curation.evaluate` (the model encodes the new phrase) in a thread
  worker that posts `EffectChecked`; one lock keeps those runs one at a time, since
  the encoder's cache is shared. Until an edited phrase is re-checked the detail says
  "edited: effect not re-checked".
- Nothing is written until the person answers y to "Write N phrases?", and then only
  through `curation.apply` (`add_phrase`: locked, atomic). Escape and ctrl+q leave
  with nothing written; the app returns the lines written, or None when cancelled.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

from rich.text import Text
from textual import on, work
from textual.app import App
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.widgets import Footer, Input, OptionList, Static

from extract_chat.errors import ExtractChatError, UserInputError
from extract_chat.tui.curation_state import ACCEPT, SKIP, Review
from extract_chat.tui.screens.confirm_write import ConfirmWrite
from extract_chat.tui.widgets.line_input import LineInput
from extract_chat.tui.widgets.proposal_detail import ProposalDetail, effect_lines

MARKS = {None: " ", ACCEPT: "+", SKIP: "-"}


@dataclass
class EffectChecked(Message, bubble=False):
    """A rematch finished: `index` is the edited proposal, or None for the final choice."""

    index: int | None
    phrases: tuple[str, ...]
    """The wording that was checked (a stale result is dropped)."""
    effect: object | None
    """The `curation.Effect`, or None when the rematch failed (see `error`)."""
    error: str | None = None


@dataclass
class EditRefused(Message, bubble=False):
    """An edited phrase broke the template's rule; the editor stays open."""

    index: int
    text: str
    why: str


@dataclass
class PhrasesWritten(Message, bubble=False):
    """The accepted phrases were written into the templates."""

    lines: list[str]


class CurationApp(App[list[str] | None]):
    TITLE = "extract-chat curate"
    CSS_PATH = "app.tcss"
    BINDINGS = [
        Binding("a", "decide('accept')", "Accept", id="curate.accept"),
        Binding("e", "edit", "Edit", id="curate.edit"),
        Binding("s", "decide('skip')", "Skip", id="curate.skip"),
        Binding("w", "finish", "Write accepted", id="curate.write"),
        Binding("escape", "cancel", "Cancel (writes nothing)", id="curate.cancel"),
        Binding("ctrl+q", "quit_review", "Quit (writes nothing)", priority=True, id="curate.quit"),
    ]
    AUTO_FOCUS = "#proposals"

    def __init__(self, plan, matchers: dict, *, task_override: str | None = None) -> None:
        super().__init__()
        self.plan = plan
        self.matchers = matchers
        self.task_override = task_override
        self.review = Review(
            plan.proposals, lambda p: matchers[p.task].pack.get(p.template).scene_specific
        )
        self._fixed = set(plan.effect.fixed)
        self._effect_lock = threading.Lock()
        self._checking: set[int] = set()

    # --- layout ------------------------------------------------------------------------

    def compose(self):
        yield Static(self._head(), id="curate-head")
        with Horizontal(id="curate-body"):
            yield OptionList(*(self._prompt(i) for i in range(len(self.review))), id="proposals")
            with Vertical(id="curate-side"):
                yield ProposalDetail(id="proposal-detail")
                yield LineInput(placeholder="phrase ({obj} for the object)", id="phrase-edit")
        yield Footer()

    def _head(self) -> Text:
        plan = self.plan
        text = Text(
            f"{len(plan.logs)} session(s), {len(plan.failures)} turn(s) that went wrong, "
            f"{len(plan.proposals)} proposal(s)"
        )
        if plan.unproposed:
            text.append(f", {len(plan.unproposed)} failure(s) not proposed")
        if plan.proposals:
            text.append(f". All together they would {plan.effect.summary()}.")
        return text

    def _prompt(self, index: int) -> Text:
        p = self.review.proposals[index]
        text = Text(f"{MARKS[self.review.decisions[index]]} ")
        text.append(p.phrase, style="bold")
        text.append(f"  {p.template}")
        if self.review.edited(index):
            text.append("  (edited)", style="italic")
        return text

    def on_mount(self) -> None:
        if len(self.review):
            self.query_one(OptionList).highlighted = 0
        self._show(0)

    @property
    def current(self) -> int:
        highlighted = self.query_one(OptionList).highlighted
        return 0 if highlighted is None else highlighted

    def _show(self, index: int) -> None:
        detail = self.query_one(ProposalDetail)
        if not len(self.review):
            detail.update("Nothing to propose. Escape leaves.")
            return
        review = self.review
        p = review.proposals[index]
        if not review.edited(index):
            title = f"With all {len(review)} proposal(s) added as proposed:"
            lines = effect_lines(p, self._fixed, self.plan.effect.changed)
        elif index in review.rechecked:
            effect = review.rechecked[index]
            title = "Edited; re-checked on its own:"
            lines = effect_lines(p, set(effect.fixed), effect.changed)
        else:
            title = "edited: effect not re-checked"
            lines = ["checking..." if index in self._checking else "the rematch did not finish"]
        detail.show(
            p,
            number=index + 1,
            total=len(review),
            decision=review.decisions[index],
            original_phrase=review.original[index].phrase if review.edited(index) else None,
            effect_title=title,
            effect=lines,
        )

    def _refresh_row(self, index: int) -> None:
        self.query_one(OptionList).replace_option_prompt_at_index(index, self._prompt(index))
        if index == self.current:
            self._show(index)

    @on(OptionList.OptionHighlighted, "#proposals")
    def _highlighted(self, event: OptionList.OptionHighlighted) -> None:
        self._show(event.option_index)

    # --- decisions ---------------------------------------------------------------------

    @property
    def editing(self) -> bool:
        return self.query_one("#curate-side").has_class("editing")

    def action_decide(self, decision: str) -> None:
        if not len(self.review) or self.editing:
            return
        index = self.current
        self.review.decide(index, ACCEPT if decision == "accept" else SKIP)
        self._refresh_row(index)
        nxt = self.review.next_undecided(index)
        if nxt is not None:
            self.query_one(OptionList).highlighted = nxt
        elif self.review.chosen():
            self.action_finish()
        else:
            self.notify("Nothing accepted. Escape leaves without writing.")

    def action_edit(self) -> None:
        if not len(self.review):
            return
        editor = self.query_one("#phrase-edit", Input)
        editor.value = self.review.proposals[self.current].phrase
        self.query_one("#curate-side").add_class("editing")
        editor.focus()

    def _close_editor(self) -> None:
        self.query_one("#curate-side").remove_class("editing")
        self.query_one(OptionList).focus()

    @on(Input.Submitted, "#phrase-edit")
    def _edited(self, event: Input.Submitted) -> None:
        index = self.current
        try:
            new = self.review.edit(index, event.value)
        except UserInputError as err:
            if not event.input.value:  # the box emptied at Enter: give the text back to fix
                event.input.value = event.value
                event.input.cursor_position = len(event.value)
            self.post_message(EditRefused(index, event.value, str(err)))
            self.notify(str(err), title="Not a phrase of this feature", severity="error")
            return
        self._close_editor()
        if self.review.edited(index):
            self._checking.add(index)
            self.check_effect(index, [new])
        self._refresh_row(index)

    def action_finish(self) -> None:
        chosen = self.review.chosen()
        if not chosen:
            self.notify("Nothing accepted yet: accept a proposal (a) first.", severity="warning")
            return
        self.notify(f"Checking what {len(chosen)} phrase(s) would do...")
        self.check_effect(None, chosen)

    @work(thread=True, group="curate-effect")
    def check_effect(self, index: int | None, proposals: list) -> None:
        """Rematch every recorded turn with `proposals` added (off the UI thread)."""
        from extract_chat.recording import curation

        phrases = tuple(p.phrase for p in proposals)
        try:
            with self._effect_lock:
                effect = curation.evaluate(
                    self.plan.logs,
                    self.plan.failures,
                    proposals,
                    self.matchers,
                    task_override=self.task_override,
                )
        except ExtractChatError as err:
            self.post_message(EffectChecked(index, phrases, None, str(err)))
            return
        self.post_message(EffectChecked(index, phrases, effect))

    @on(EffectChecked)
    def _effect_checked(self, event: EffectChecked) -> None:
        if event.index is not None:
            self._checking.discard(event.index)
            if event.effect is not None:
                self.review.record_effect(event.index, event.phrases[0], event.effect)
            else:
                self.notify(f"Could not re-check the edit: {event.error}", severity="warning")
            self._refresh_row(event.index)
            return
        chosen = self.review.chosen()
        if tuple(p.phrase for p in chosen) != event.phrases or isinstance(
            self.screen, ConfirmWrite
        ):
            return  # the choice changed while it was checked; the newer check will answer
        self.push_screen(ConfirmWrite(chosen, event.effect, event.error), self._confirmed)

    def _confirmed(self, write: bool | None) -> None:
        if not write:
            return
        from extract_chat.recording import curation

        try:
            lines = curation.apply(self.review.chosen(), self.matchers)
        except ExtractChatError as err:
            self.notify(str(err), title="Nothing more written", severity="error")
            return
        self.post_message(PhrasesWritten(lines))
        self.exit(lines)

    # --- leaving -----------------------------------------------------------------------

    def action_cancel(self) -> None:
        """Escape: close the editor if open (keeping the old wording), else leave."""
        if self.editing:
            self._close_editor()
            return
        self.exit(None)

    def action_quit_review(self) -> None:
        self.exit(None)


def make_curation_app(plan, matchers: dict, *, task_override: str | None = None) -> CurationApp:
    """The review of `plan` (from `commands.curate.curate`); `matchers`: task -> today's Matcher."""
    return CurationApp(plan, matchers, task_override=task_override)
