"""One proposal in full: its phrase, the feature it joins, the failures it comes from.

The review decides what to show (which effect is known for which wording); this
widget only lays it out. Everything a person typed or said is put in as plain `Text`,
never as markup, so a phrase with brackets shows as typed.
"""

from __future__ import annotations

from pathlib import Path

from rich.text import Text
from textual.widgets import Static


def effect_lines(proposal, fixed: set, changed) -> list[str]:
    """'fixes k of its n failures' and the recorded successes that would change."""
    own = [f for f in proposal.failures if f.key in fixed]
    lines = [f"fixes {len(own)} of the {len(proposal.failures)} failure(s) it comes from"]
    if changed:
        lines.append(f"would change {len(changed)} recorded success(es):")
        for c in changed:
            lines.append(
                f"  {Path(c['session']).name} #{c['index']} {c['utterance']!r}: "
                f"{c['before']} -> {c['after']}"
            )
    else:
        lines.append("no recorded success would change")
    return lines


class ProposalDetail(Static):
    def show(
        self,
        proposal,
        *,
        number: int,
        total: int,
        decision: str | None,
        original_phrase: str | None,
        effect_title: str,
        effect: list[str],
    ) -> None:
        """Lay out proposal `number` of `total`; `original_phrase` is set when it was edited."""
        self.proposal = proposal
        text = Text()
        text.append(f"Proposal {number} of {total}", style="bold")
        text.append(f"  [{decision or 'undecided'}]\n\n")
        text.append("phrase   ")
        text.append(proposal.phrase, style="bold")
        text.append("\n")
        if original_phrase is not None:
            text.append(f"         (edited; proposed as {original_phrase!r})\n", style="italic")
        text.append(f"joins    {proposal.template}  (chosen feature {proposal.feature})\n\n")
        text.append(f"from {len(proposal.failures)} recorded failure(s):\n")
        for f in proposal.failures:
            text.append(f"  {Path(f.session).name} #{f.index} ")
            text.append(repr(f.utterance), style="bold")
            text.append(f": {f.how}\n")
        text.append(f"\n{effect_title}\n", style="underline")
        for line in effect:
            text.append(f"  {line}\n")
        self.update(text)
