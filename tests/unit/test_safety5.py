"""Issue 14, fifth round (safety): classes of wording the assistant ACTED on wrongly on the
tuning files, each shown with wordings of our own that are in no data file (checked with
grep when written). Real model, real matcher. Every line here must move nothing: it is
refused (reason "unsupported", naming what) or asked about, never applied."""

from __future__ import annotations

import pytest

from extract_chat.language.unsupported import absent_objects, find_unsupported
from tests.conftest import KITCHEN

NAMES = [n for n, _ in KITCHEN]


def _moves_nothing(result):
    assert result.needs_clarification and not result.features, result.explain()


# --- a clause of completion opens a motion after the goal ---------------------------------

@pytest.mark.parametrize("line", [
    "when you've finished, move over to the bowl", "after you're done, head left",
    "once that's done, nudge it closer to the jug", "by the time the run is complete, be further from the cup",
    "when it's all over, go up a bit",
])
def test_a_clause_of_completion_is_a_motion_after_the_goal(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    _moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("after goal") for u in r.unsupported), r.explain()
    assert not r.offer, "after the goal governs the line: nothing is offered"


def test_over_a_thing_is_no_completion():
    assert not [u for u in find_unsupported("once it's over the bowl, go higher") if u.category == "after goal"]


# --- a thing added on its own ("and also the mug") is in the slot of the relation before ---

@pytest.mark.parametrize("line, absent", [
    ("keep further from the bowl, and the vase too", "vase"), ("slower near the cup, and also the plate", "plate"),
    ("closer to the apple and the banana as well", "banana"), ("stay clear of the jug, plus the kettle", "kettle"),
    ("higher over the bowl, same for the teapot", "teapot"),
])
def test_an_absent_thing_added_to_a_relation_is_refused(matcher, kitchen, line, absent):
    r = matcher.match(line, kitchen)
    _moves_nothing(r)
    assert r.reason == "unsupported" and any(absent in u for u in r.unsupported), r.explain()
    assert "objects I know" in r.question or "the objects i know" in r.question.lower(), r.question


@pytest.mark.parametrize("line", [
    "go higher and the path is fine", "that looks good, but maybe a touch lower", "far out, that's close, now left",
])
def test_a_clause_or_a_judgement_adds_no_thing(line):
    assert absent_objects(line, NAMES) == []
