"""Single lines from the lead's fresh probes of 2026-12-16 (`notes/probes8/fresh13.tsv`, 40 everyday
lines written before any fix: 32 right on the first run, one of them the WRONG way).

A plain adjective judged with no subject, as typed in a chat, is a complaint: "feels rushed",
"seems a bit quick", "kinda hasty", "a bit rushed" went FASTER and "feels slow" SLOWER (the frame
needed "it" before the verb). The comparatives stay requests ("a bit faster"), and so does a verb
before the adjective ("go a bit slow", "keep it pretty low"). The first list was seen failing; the
second was written after the change and run once on it. Real model, the shipped pack."""

from __future__ import annotations

import pytest

from tests.conftest import acts, module_strings, tuning_utterances

JUDGED = [
    ("feels rushed", ["speed_decrease"]),
    ("looks rushed", ["speed_decrease"]),
    ("a bit rushed", ["speed_decrease"]),
    ("feels slow", ["speed_increase"]),
    ("kinda hasty", ["speed_decrease"]),
    ("seems a bit quick", ["speed_decrease"]),
    # written after the change, run once on it
    ("seems kinda rushed", ["speed_decrease"]),
    ("looks a tad high", ["z_cart_decrease"]),
    ("feels a lil fast", ["speed_decrease"]),
    ("a bit hasty tbh", ["speed_decrease"]),
    ("seems too close to the cup", ["obj_distance_increase:cup"]),
    ("looks like its going slow", ["speed_increase"]),
]
REQUESTS = [
    ("go a bit slow", ["speed_decrease"]),
    ("keep it pretty low", ["z_cart_decrease"]),
    ("a bit faster", ["speed_increase"]),
    ("a little higher", ["z_cart_increase"]),
]


# after the final run of set 8 (now tuning data): "... make the arm go a little bit lower than it is
# now ..." went HIGHER: the chat reader took "the arm go" for a learner's "the arm goes" (a description),
# though "make" before the article takes the bare verb. Fixed after the measurement; these are new wordings.
CAUSATIVE = [
    ("have the arm go a touch lower", ["z_cart_decrease"]),
    ("let the arm move a bit higher", ["z_cart_increase"]),
    ("make the robot go slower", ["speed_decrease"]),
    ("the robot go very fast", ["speed_decrease"]),  # a learner's description still
]


@pytest.mark.parametrize("line, expected", JUDGED + REQUESTS + CAUSATIVE)
def test_a_judged_adjective_without_a_subject_is_a_complaint(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


def test_no_line_is_tuning_data():
    assert not module_strings(__file__) & tuning_utterances()
