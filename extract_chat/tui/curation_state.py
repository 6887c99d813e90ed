"""The decisions of a curation review, kept apart from any widget.

Why a plain object: the Textual review (`extract_chat.tui.curate`) and the line prompt
behind `extract-chat curate --plain` take the same decisions under the same rule for
an edited phrase. Holding them here lets the line prompt use the rule without importing
Textual, and lets tests check it without a pilot. Nothing here writes: `chosen()` is
what the caller writes at the very end, so a cancelled review leaves the templates
as they were.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from extract_chat.errors import UserInputError
from extract_chat.recording.curation import Effect, Proposal

ACCEPT = "accept"
SKIP = "skip"


def edited_proposal(proposal: Proposal, text: str, scene_specific: bool) -> Proposal:
    """`proposal` with the person's wording (whitespace collapsed).

    A scene-specific feature's phrase must keep `{obj}`, or the phrase would name one
    object's words for every object; a feature about the whole path must not have it,
    since there is no object to put in. Raises UserInputError saying which.
    """
    phrase = " ".join(text.split())
    if not phrase:
        raise UserInputError("the phrase is empty; type the words, or press escape to keep it")
    if scene_specific and "{obj}" not in phrase:
        raise UserInputError(
            f"a phrase of {proposal.template} needs {{obj}} where the object's name goes, "
            f"e.g. {proposal.phrase!r}"
        )
    if not scene_specific and "{obj}" in phrase:
        raise UserInputError(
            f"a phrase of {proposal.template} must not contain {{obj}}: it is about the whole path"
        )
    return Proposal(
        proposal.task, proposal.template, proposal.feature, phrase, list(proposal.failures)
    )


class Review:
    """Per proposal: its current wording, accept / skip / undecided, and a re-checked effect.

    `scene_specific(proposal)` says whether the proposal's template is scene-specific
    (the caller knows the loaded packs; this module loads nothing).
    """

    def __init__(self, proposals: Sequence[Proposal], scene_specific: Callable[[Proposal], bool]):
        self.original = list(proposals)
        self.proposals = list(proposals)
        self.decisions: list[str | None] = [None] * len(self.proposals)
        self.rechecked: dict[int, Effect] = {}
        """The effect of an edited proposal alone, once computed for its current wording."""
        self._scene_specific = scene_specific

    def __len__(self) -> int:
        return len(self.proposals)

    def edit(self, index: int, text: str) -> Proposal:
        """Reword proposal `index` (its decision is kept); raises UserInputError if refused."""
        original = self.original[index]
        new = edited_proposal(original, text, self._scene_specific(original))
        if new.phrase != self.proposals[index].phrase:
            self.rechecked.pop(index, None)  # the old wording's effect says nothing of this one
        self.proposals[index] = new
        return new

    def edited(self, index: int) -> bool:
        return self.proposals[index].phrase != self.original[index].phrase

    def decide(self, index: int, decision: str) -> None:
        if decision not in (ACCEPT, SKIP):
            raise ValueError(f"decision must be {ACCEPT!r} or {SKIP!r}, got {decision!r}")
        self.decisions[index] = decision

    def record_effect(self, index: int, phrase: str, effect: Effect) -> bool:
        """Keep a re-checked effect if it is for the current wording (a later edit wins)."""
        if self.proposals[index].phrase != phrase:
            return False
        self.rechecked[index] = effect
        return True

    def next_undecided(self, after: int) -> int | None:
        """The first undecided proposal after `after`, wrapping round; None when all are decided."""
        n = len(self.proposals)
        for step in range(1, n + 1):
            i = (after + step) % n
            if self.decisions[i] is None:
                return i
        return None

    def chosen(self) -> list[Proposal]:
        """The accepted proposals in their current wording (undecided ones are not written)."""
        return [p for p, d in zip(self.proposals, self.decisions, strict=True) if d == ACCEPT]
