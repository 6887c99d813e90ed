"""Issue 14 and 15, twenty-second round: the learned reader's disagreement as a reason to ask, and mends found on
round 22's validation set (`notes/val22.md`), tested on fresh wordings.

The disagreement gate (`second_reading.disagreement`) is tested as a function on given readings, both ways at each of
its edges, and through the matcher on tuning lines where it fires with the shipped reader (the rules alone still act
on them: the gate is what asks). Each mend is written here in words that are in no data file
(`test_fresh_lines_are_in_no_data_file`), with the nearby line it must leave as it was; every mended line was checked
on main before the mend (a8274da: the comment says how it read there).
"""

from __future__ import annotations

import pytest

from extract_chat.language.learned_reader import Reading
from extract_chat.language.second_reading import DISAGREE_FLOOR, disagreement
from tests.conftest import check_line, tuning_utterances

PASSIVE = "it is proposed that the path be brought nearer to the bowl"


@pytest.mark.parametrize(("label", "p", "rules", "line", "verdict"), [
    ("obj_distance_decrease", 0.9, "obj_distance_increase", PASSIVE, "other_way"),
    ("obj_distance_decrease", DISAGREE_FLOOR - 0.01, "obj_distance_increase", PASSIVE, None),   # not sure enough
    ("obj_distance_increase", 0.95, "obj_distance_increase", PASSIVE, None),                  # they agree
    ("z_cart_increase", 0.95, "obj_distance_increase", PASSIVE, None),                        # another axis: not against
    ("MULTI", 0.95, "obj_distance_increase", PASSIVE, None),
    ("NO_clarify", 0.9, "x_cart_decrease", "13:30 tea, back in ten", "no_change"),
    ("NO_unsupp", 0.85, "speed_increase", "tidy up the bench", "no_change"),
    ("NO_clarify", 0.9, "obj_distance_increase", "never this near the jug, ta", None),   # a turning word: no evidence
    # a word that turns a direction: the reader's n-grams cannot read it
    ("obj_distance_decrease", 0.99, "obj_distance_increase", "don't get any nearer to the jug", None),
    ("y_cart_increase", 0.94, "y_cart_decrease", "less to the right, thanks", None),
    # the change remedies the line's own complaint
    ("speed_decrease", 0.9, "speed_increase", "it's too slow round the bowl, increase speed", None),
    ("y_cart_decrease", 0.9, "y_cart_increase", "it sits too far to the left", None),
    ("y_cart_increase", 0.9, "y_cart_decrease", "you overshot to the right", None),
    ("y_cart_increase", 0.9, "y_cart_decrease", "move it over to the left side", "other_way"),   # no complaint
])
def test_the_reader_disagrees_only_when_sure_and_nothing_turns_the_way(label, p, rules, line, verdict):
    assert disagreement(Reading(label, p, ()), rules, line) == verdict


@pytest.mark.parametrize("line", [
    "hold your horses, i'm reading the manual",             # scope_report14 must-not: the rules went SLOWER
    "the bride was late, so the photos were all rushed",    # scope_report18 must-not: the rules went FASTER
])
def test_where_the_reader_reads_no_change_it_asks_and_offers_the_rules_change(matcher, demo, manipulation_pack,
                                                                              real_encoder, line):
    from extract_chat.language.matcher import Matcher

    rules_alone = Matcher(real_encoder, manipulation_pack, second_reader=False).match(line, demo)
    assert rules_alone.features and not rules_alone.needs_clarification   # what the gate stands in front of
    r = matcher.match(line, demo)
    assert r.needs_clarification and not r.features
    assert [f.feature.id for f in r.offer] == [f.feature.id for f in rules_alone.features]
    assert "do that?" in r.question
    assert any(n.startswith("second reading: the rules read") and "asking, nothing applied" in n for n in r.notes)


def test_where_the_reader_reads_the_other_way_it_asks_which(matcher, demo):
    """The rules' act built by hand (today's rules read this line right): the real reader, which reads "nearer" here,
    turns the act "further from the bowl" into a question of the two ways, with nothing offered."""
    from extract_chat.language.matcher import Candidate, FeatureMatch, MatchResult

    features = matcher.index(demo).features
    further = next(f for f in features if f.id == "obj_distance_increase:bowl")
    acted = MatchResult(PASSIVE, (FeatureMatch(further, 1.0, PASSIVE),), tuple(Candidate(f, 0.5, f.id) for f in features))
    r = matcher._reader_disagrees(PASSIVE, PASSIVE, acted, demo)
    assert r.needs_clarification and r.reason == "opposites" and not r.offer and not r.features
    assert r.options == ("obj_distance_increase:bowl", "obj_distance_decrease:bowl")
    assert "1) keep further away from the bowl, 2) get closer to the bowl" in r.question, r.question
    nearer = next(f for f in features if f.id == "obj_distance_decrease:bowl")
    agreed = MatchResult(PASSIVE, (FeatureMatch(nearer, 1.0, PASSIVE),), acted.candidates)
    assert matcher._reader_disagrees(PASSIVE, PASSIVE, agreed, demo) is agreed


DEMO = [
    # a stammer is the word said once (`discourse._drop_stammers`)
    ("h-h-higher and b-back a bit", ["z_cart_increase", "x_cart_decrease"]),   # main asked (val22's went one way only)
    ("s-s-slower please", ["speed_decrease"]),                                  # as before
    ("that's a no-no, go left", ["y_cart_decrease"]),                           # as before: "no-no" kept
    # verse with its breaks marked (`language.line_breaks`)
    ("a short verse for you / this arm will not go up / lower it, softly", ["z_cart_decrease"]),   # main asked
    ("soft spring morning / it hangs too high today / bring it down gently", ["z_cart_decrease"]),  # as before
    # a question answered "no" by its asker (`repairs`)
    ("go up? no, down a bit", ["z_cart_decrease"]),                             # main asked
    ("quicker? nope, slower", ["speed_decrease"]),                              # main asked
    ("is it too low? no, it's fine", None),                                     # as before
    # a doubled negative (`dialect_words`), a comparative never reached (`denied_state`)
    ("it don't get no quicker than a slug, hurry it up", ["speed_increase"]),   # main refused a limit
    ("it won't come any nearer to the bowl, bring it in", ["obj_distance_decrease:bowl"]),  # main went FURTHER
    ("don't go no faster", ["speed_decrease"]),                                 # as "don't go any faster" reads on main
    # a place said of an object is no side of its own
    ("the bowl's on the left, keep further from it", ["obj_distance_increase:bowl"]),  # main asked
    ("the bowl is too far to the left, go right", ["y_cart_increase"]),         # as before
    # a distance "on the low side"; a statistician's mean; "here till ..." a wait
    ("the clearance to the apple is on the low side, widen it", ["obj_distance_increase:apple"]),  # main went UP
    ("the pace is well under the average, quicker please", ["speed_increase"]),  # main refused an absent 'average'
    ("at this rate we'll be here until midnight", ["speed_increase"]),          # main refused a condition
    # fixed expressions
    ("everything is right as rain now", None),                                  # main went LEFT
    ("closer to the cup, eyes down everyone", ["obj_distance_decrease:cup"]),   # main also DOWN
    # speed words of val22's languages
    ("cian cianin past the apple please", ["obj_speed_decrease:apple"]),        # main asked
]


@pytest.mark.parametrize(("line", "expected"), DEMO)
def test_round_22_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in DEMO if line.lower() in said]


@pytest.mark.parametrize(("line", "read"), [
    ("low sun / the arm dozes / wake up", "low sun. the arm dozes. wake up"),
    ("up/down is fine", None),
    ("left / right", "left. right"),
])
def test_a_marked_line_break_ends_a_sentence(line, read):
    from extract_chat.language.line_breaks import read_line_breaks

    out, note = read_line_breaks(line)
    assert (out if note else None) == read


def test_a_stammer_is_read_and_said():
    from extract_chat.language.discourse import join_word_compounds

    out, note = join_word_compounds("f-f-further from the cup")
    assert out == "further from the cup" and "stammered" in note
    assert join_word_compounds("a so-so pace")[0] == "a so-so pace"


@pytest.mark.parametrize(("line", "feature", "factor"), [
    ("the pace is far too low, double it", "speed_increase", 2.0),    # main: faster by the usual step, factor dropped
    ("way too slow, so triple it", "speed_increase", 3.0),            # main: the same
    ("much too quick, halve it", "speed_decrease", 0.5),              # main: the same
    ("far too slow, halve the time", "speed_increase", 2.0),          # main: the same
    ("please double the cycle time", "speed_decrease", 0.5),          # main: the same
])
def test_a_factor_said_on_it_or_on_the_time_is_the_speeds(matcher, demo, line, feature, factor):
    r = matcher.match(line, demo)
    assert not r.needs_clarification and [(f.feature.id, f.factor) for f in r.features] == [(feature, factor)], r.explain()


def test_a_factor_against_the_complaint_is_not_taken_for_the_speeds(matcher, demo):
    r = matcher.match("much too quick, double it", demo)
    assert not any(f.factor == 2.0 for f in r.features), r.explain()



# After set 22's measurement (set 22 then tuning data): mends of its misses, in fresh words
AFTER_SET_22_DEMO = [
    ("nearly on the brisk side, I'd say", ["speed_decrease"]),              # main asked (set 22's went FASTER)
    ("I'd say it's a little on the hasty side", ["speed_decrease"]),        # as before
    ("it's rather on the sluggish side", ["speed_increase"]),              # as before
    ("it's on the fast side", ["speed_decrease"]),                          # as before
    ("it may be a touch fast", ["speed_decrease"]),                         # main went FASTER
    ("it might be a tad close to the bowl", ["obj_distance_increase:bowl"]),  # main went CLOSER
    ("it could be a bit closer to the bowl", ["obj_distance_decrease:bowl"]),  # as before: a wish
    ("a trifle lower, please", ["z_cart_decrease"]),                        # as before
]
AFTER_SET_22_FEEDING = [
    ("bring the spoon lower and turn it side on", None),                    # main lowered it: half done
    ("bring the spoon lower", ["z_cart_decrease"]),                         # as before
]


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_22_DEMO)
def test_after_set_22_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_22_FEEDING)
def test_after_set_22_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


def test_after_set_22_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in [*AFTER_SET_22_DEMO, *AFTER_SET_22_FEEDING] if line.lower() in said]


@pytest.mark.parametrize("line", [
    "much too slow now, 2 times that",    # main went SLOWER (the bare multiple read against the complaint)
    "it's too slow, 1.5 times",           # main went SLOWER
])
def test_a_bare_multiple_read_against_its_complaint_asks_because_the_reader_disagrees(matcher, demo, line):
    r = matcher.match(line, demo)
    assert r.needs_clarification and not r.features and r.reason == "opposites", r.explain()
    assert set(r.options) == {"speed_decrease", "speed_increase"}
    assert any(n.startswith("second reading: the rules read 'move slower'") for n in r.notes), r.notes


def test_a_factor_after_a_comparative_never_reached_is_the_speeds(matcher, demo):
    r = matcher.match("it won't go any quicker, so triple it", demo)   # (the factor was dropped without a word)
    assert not r.needs_clarification and [(f.feature.id, f.factor) for f in r.features] == [("speed_increase", 3.0)], \
        r.explain()
