"""Issue 14, twelfth round: the learned reader and where its second opinion may act.

Eleven rounds of rules stood at 88-89% of in-scope lines on each fresh blind set; most of the rest were questions,
not wrong acts. The reader (`language.learned_reader`: tf-idf over letter and word n-grams, logistic regression,
trained on the tuning files by `evaluation.train_reader`) is asked only where the rules asked, and acts only where
`language.second_reading` allows it. What is tested here:
- the reader is what the training command makes of the shipped data (hash, and a retrain reads the same);
- its numpy tf-idf is scikit-learn's (the two must not drift);
- the policy: which questions it may answer, the floors, and the questions it never answers (an absent object, a
  half-doable line, which of several objects, an amount, a line that asks for no change);
- in the matcher: lines the rules ask about, where it offers the right change ("my best reading is ...: do that?")
  and never applies it; in the chat a yes applies the offer and a no leaves the motion.
"""

from __future__ import annotations

import numpy as np
import pytest

from extract_chat.evaluation.train_reader import data_hash, main, train
from extract_chat.evaluation.tuning_failures import tuning_files
from extract_chat.language.learned_reader import BLOCKS, Reading, reader_text, shipped_reader
from extract_chat.language.second_reading import FLOORS, second_reading, why_not
from tests.conftest import moves_nothing

DEMO = ["cup", "bowl", "water jug", "apple"]
TEMPLATES = {"x_cart_increase", "x_cart_decrease", "y_cart_increase", "y_cart_decrease", "z_cart_increase", "z_cart_decrease",
             "speed_increase", "speed_decrease", "obj_distance_increase",
             "obj_distance_decrease", "obj_speed_increase", "obj_speed_decrease"}


@pytest.fixture(scope="module")
def reader():
    return shipped_reader()


@pytest.fixture(scope="module")
def rules_only(real_encoder, manipulation_pack):
    from extract_chat.language.matcher import Matcher

    return Matcher(real_encoder, manipulation_pack, second_reader=False)


# --- the reader is the one the data make ------------------------------------------------------------------


def test_shipped_reader_was_trained_on_the_shipped_tuning_files(reader):
    assert reader.data_hash == data_hash(tuning_files()), (
        "extract_chat/data changed since the reader was trained: run python -m extract_chat.evaluation.train_reader")
    assert reader.trained_on > 8000


def test_retraining_on_the_shipped_data_reads_as_the_shipped_reader(reader):
    again = train(tuning_files())
    lines = ["it slow like a sunday, pick it up", "that's not right, it's too far left", "give the thing more room",
             "a bit lower over the beds please", "how are you today", "pause at the thing", "higher and faster"]
    for line in lines:
        a, b = reader.read(line, []), again.read(line, [])
        assert a.label == b.label and abs(a.probability - b.probability) < 1e-3, line


def test_numpy_tfidf_is_scikit_learns(reader):
    from sklearn.feature_extraction.text import TfidfVectorizer

    texts = ["it slow like a sunday, pick it up nuh", "stay further from the thing!!", "lower lower lower", "xyzzy"]
    start = 0
    blocks = []
    for block in BLOCKS:
        size = sum(1 for t in reader.terms if t.startswith("c:" if block is BLOCKS[0] else "w:"))
        vocab = {t: i for i, t in enumerate(reader.terms[start:start + size])}
        v = TfidfVectorizer(analyzer=block, vocabulary=vocab, sublinear_tf=True)
        v.fit(["x"])  # fitting with a vocabulary given only sets it up; the idf is the shipped one
        v.idf_ = reader.idf[start:start + size]
        blocks.append((start, v))
        start += size
    for text in texts:
        dense = np.zeros(len(reader.terms))
        for offset, v in blocks:
            row = v.transform([text]).toarray()[0]
            dense[offset:offset + len(row)] = row
        idx, values = reader.vector(text)
        mine = np.zeros(len(reader.terms))
        mine[idx] = values
        assert np.allclose(mine, dense, atol=1e-6), text


def test_reader_text_masks_the_scene_objects_and_mends_typos():
    assert reader_text("further from water jug", DEMO) == "further from the thing"
    assert reader_text("go a bit hgiher please", DEMO) == "go a bit higher please"


def test_train_command_names_a_missing_output_folder_before_training(capsys, tmp_path):
    assert main(["--out", str(tmp_path / "no_such_folder" / "reader.npz")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --out: no folder") and err.count("\n") == 1


def test_train_command_names_a_missing_held_out_file(capsys):
    assert main(["--hold-out", "no_such_file.jsonl"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --hold-out") and err.count("\n") == 1


# --- the policy ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("reason", ["which_object", "several_objects", "amount", "no_features", "out_of_scope", None])
def test_questions_that_are_not_the_readers_to_answer(reason):
    assert why_not(reason, (), False) is not None


def test_an_absent_object_or_a_half_doable_line_is_never_answered():
    assert "never mapped" in why_not("unsupported", ("object not in the scene: 'monitor'",), False)
    assert "all or nothing" in why_not("unsupported", ("pause: 'pausing'",), True)
    assert why_not("unsupported", ("pause: 'stop'",), False) is None
    assert "changes nothing (undoable part)" in why_not("unclear_part", (), False, "undoable_part")
    assert why_not("low_confidence", (), False, "take_back") is not None
    assert why_not("unclear_part", (), False, None) is None  # "move up, then go the bowl": a doubt, no finding


@pytest.mark.parametrize("reason", sorted(FLOORS))
def test_the_floor_of_each_doubt(reason):
    floor = FLOORS[reason]
    assert second_reading(Reading("z_cart_decrease", floor - 0.01, ()), reason, [], TEMPLATES, 1) is None
    got = second_reading(Reading("z_cart_decrease", floor, ("lower",)), reason, [], TEMPLATES, 1)
    assert got is not None and got.template == "z_cart_decrease" and got.object_name is None
    assert "'lower'" in got.note and f"p={floor:.2f}" in got.note


def test_an_unsupported_looking_word_needs_the_most_certainty():
    assert FLOORS["unsupported"] == max(FLOORS.values())


@pytest.mark.parametrize("label", ["MULTI", "NO_unsupp", "NO_clarify", "bite_size_increase"])
def test_no_single_change_of_this_scene_no_act(label):
    assert second_reading(Reading(label, 0.99, ()), "low_confidence", ["cup"], TEMPLATES, 1) is None


def test_an_object_change_needs_exactly_one_named_object():
    reading = Reading("obj_distance_increase", 0.95, ())
    assert second_reading(reading, "opposites", [], TEMPLATES, 1) is None
    assert second_reading(reading, "opposites", ["cup", "bowl"], TEMPLATES, 1) is None
    assert second_reading(reading, "opposites", ["cup"], TEMPLATES, 1).object_name == "cup"


# --- in the matcher -----------------------------------------------------------------------------------------

# Lines the rules alone ask about (each checked below with `rules_only`), read right by the reader (offered). Written for
# this round (in no data file) as twenty lines of complaints with their remedy, sarcasm, dialect and bare nouns, and
# run once before any of this was tuned: the rules 15 of 20 right; with the reader then applied outright 18 of 20, no
# wrong act either way ("it is not too slow, it is too fast" and "it nah move quick enough, mek it hurry" asked).
ANSWERED = [
    ("oh brilliant, another snail race. not. hurry it up", ["speed_increase"]),
    ("clearance over the bowl: more", ["obj_distance_increase:bowl"]),
    ("not enough room round the cup, widen it", ["obj_distance_increase:cup"]),
]

# The reader must not answer these, whatever it reads.
STILL_ASKED = [
    "get closer to the cup holder",              # an absent object (a kind of cup) is never the cup
    "keep away from the bowl, and pause by the cup",  # half-doable: all or nothing
    "quicker past the apple then grab it",       # half-doable: the grasp
    "closer to the cup or the bowl",             # which of two objects
    "wait by the bowl for a second",             # a wait: no change of the path
    "slower near the bowl, then hand it to me",  # a next step no feature can do (unclear_part, a finding)
    "a bit higher, then do a little dance",
    "it's not too low, but it isn't too high either",
]


def _offered_by_reader(result) -> list[str]:
    return [f.feature.id for f in result.offer] if any(n.startswith("second reading:") for n in result.notes) else []


@pytest.mark.parametrize(("line", "expected"), ANSWERED)
def test_rules_ask_the_reader_offers(matcher, rules_only, demo, line, expected):
    moves_nothing(rules_only.match(line, demo))
    assert not rules_only.match(line, demo).offer
    result = matcher.match(line, demo)
    moves_nothing(result)  # offered, never applied
    assert _offered_by_reader(result) == expected, result.notes
    assert "My best reading is to " in result.question and result.question.endswith(": do that?")


@pytest.mark.parametrize("line", STILL_ASKED)
def test_questions_the_reader_never_answers(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert not _offered_by_reader(result), result.notes


SNAIL = "oh brilliant, another snail race. not. hurry it up"


def test_a_yes_applies_the_offer_and_a_no_leaves_the_motion(demo_session):
    s = demo_session
    r = s.handle(SNAIL)
    assert r.kind == "question" and r.text.endswith("My best reading is to move faster: do that?"), r.text
    assert s.cursor == 0
    r = s.handle("yes")
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == ["speed_increase"]
    assert s.handle(SNAIL).kind == "question"
    r = s.handle("no")
    assert r.kind == "info" and s.cursor == 1, r.text


def test_another_line_after_an_offer_is_read_as_a_new_line(demo_session):
    s = demo_session
    assert s.handle(SNAIL).kind == "question"
    r = s.handle("go a bit lower")
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["z_cart_decrease"], r.text


# The rules' findings (`MatchResult.finding`: a take-back, a condition over the whole line, a posture that shows the
# other way, ...): the reader reads the first four as their change (it did, before findings were kept from it, then
# read from the notes' wording), so no offer. One line or more for each kind, each site that finds one.
FINDING_LINES = [
    ("go up a bit, just kidding", "take_back"), ("raise it, never mind", "take_back"),
    ("if it comes close to the bowl, go slower", "condition"),
    ("it's too high for him, he has to duck his head", "posture"),
    ("go slower, then do a little jig", "undoable_part"),  # after 'then'
    ("a bit lower, keeping the spoon level", "undoable_part"),  # an action alongside the change
    ("it's higher over the cup now, cheers", "approval"),  # the closing word taken off first (`match_many`)
    ("well done, it's slower near the cup now", "approval"),  # `_check_acted`
    ("not too slow and not too quick please", "limits"),
    ("lsower please", "unsure_slip"),  # one slip from "slower" and from "lower" (round 20)
]


@pytest.mark.parametrize(("line", "kind"), FINDING_LINES)
def test_a_finding_of_the_rules_gets_no_offer(matcher, demo, line, kind):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert result.finding == kind, result.notes
    assert not _offered_by_reader(result), result.notes


def test_every_kind_of_finding_is_found_in_a_real_line(matcher, demo):
    from extract_chat.language.matcher import FINDING_KINDS

    assert {matcher.match(line, demo).finding for line, _ in FINDING_LINES} >= set(FINDING_KINDS)


@pytest.mark.parametrize("line", [line for line, _ in ANSWERED] + ["move up, then go the bowl"])
def test_a_doubt_is_no_finding(matcher, demo, line):
    assert matcher.match(line, demo).finding is None


# Questions and remarks the rules find are no request ("out_of_scope"), which the reader on its own reads as one
# change at a floor or above: that finding is not the reader's to overrule ("does it go too far left?" moved LEFT
# until it was so).
REMARKS = ["does it go too far left?", "the cup is closer than the bowl"]


@pytest.mark.parametrize("line", REMARKS)
def test_a_question_or_a_remark_is_not_made_a_change(matcher, rules_only, reader, demo, line):
    asked = rules_only.match(line, demo)
    reading = reader.read(line, DEMO)
    assert asked.needs_clarification and asked.reason == "out_of_scope"
    assert reading.label in TEMPLATES and reading.probability >= min(FLOORS.values())  # the reader alone would act
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert not _offered_by_reader(result)


def test_fresh_lines_are_in_no_data_file():
    from tests.conftest import tuning_utterances

    said = tuning_utterances()
    assert not [line for line in [*(a for a, _ in ANSWERED), *STILL_ASKED, *REMARKS,
                                  *(a for a, _ in FINDING_LINES)] if line in said]


def test_embedding_only_policy_has_no_second_reader(real_encoder, manipulation_pack):
    from extract_chat.language.matcher import Matcher

    assert not Matcher(real_encoder, manipulation_pack, use_words=False, second_reader=True).second_reader


def test_the_chats_which_way_lists_the_readers_change_first_and_a_yes_takes_it(demo_session):
    s = demo_session
    r = s.handle("clearance over the bowl: more")
    assert r.kind == "question" and "1) keep further away from the bowl" in r.text and "best reading" in r.text, r.text
    r = s.handle("yes")
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["obj_distance_increase:bowl"], r.text


def test_without_a_reading_the_chats_which_way_takes_no_yes(demo_session):
    s = demo_session
    r = s.handle("adjust the height")
    assert r.kind == "question" and "best reading" not in r.text, r.text
    r = s.handle("yes")
    assert r.kind == "question" and s.cursor == 0, r.text
