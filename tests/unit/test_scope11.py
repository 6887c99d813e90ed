"""Issue 14, eleventh round (scope): clear in-scope lines REFUSED, fixed by class of wording, not by line.

The classes (each first run on fresh wordings of our own on main f79a130 before its mechanism):
- an "if" that sets no rule on the path: the hearer's leave in any spelling ("if ye can", "if u dont mind"),
  an apology for the speaker's own words ("sorry if this sounds dumb"), a consequence said as a statement
  ("it rings if touched", "my boss will kill me if ...") (`language/aside_ifs.py`);
- the speaker's own words about themselves: an address before the clause ("my friend it is slow"), their
  means ("with my eyes", "with my glasses off"), their body reacting ("my head spins") (`speaker_asides.py`);
- a part of a compound said by its direction words alone ("calmer", "less rushed", "a couple of notches to
  the right"): too short to embed near a phrase, no doubt about the way (`bare_parts.py`);
- "everywhere else", "elsewhere", "for the rest of the way" beside a speed said near a scene object: the
  whole motion's other speed, as "overall" (`rest_of_way.py`); alone it stays an exception it cannot make;
- the arm's reach ("overextending", "tuck it in", "less far out", "pull it in" with no thing after): the
  depth, as "further back" / "too far forward" (`reach_talk.py`);
- "stop" in a compound noun ("a pit stop", "bus stop", "non-stop", "full stop"): no pause, unless the stop is
  made or come to ("make a pit stop at the bowl") (`stop_nouns.py`).
Each class holds lines of the same words that must stay refused or asked. No line here is in any data file.
Real model, real matcher, the shipped manipulation pack."""

from __future__ import annotations

import pytest

from tests.conftest import judged, line_scene, module_strings, moves_nothing, tuning_utterances


@pytest.fixture(scope="module")
def bakery():
    return line_scene((("flour bin", (0.0, 0.1, 0.06)), ("cake stand", (0.1, -0.08, 0.05)),
                       ("egg tray", (-0.1, -0.1, 0.02))))


@pytest.fixture(scope="module")
def lab():
    return line_scene((("beaker", (0.0, 0.1, 0.05)), ("burner", (0.1, -0.1, 0.04)),
                       ("test tube rack", (-0.1, -0.12, 0.06))))


# --- an "if" that sets no rule ----------------------------------------------------------------------------

ASIDE_IFS = [
    ("a touch higher if you're able", ["z_cart_increase"]),
    ("slower please if ya dont mind", ["speed_decrease"]),
    ("sorry if im being a pain but its too close to the apple", ["obj_distance_increase:apple"]),
    ("faster please, the kids get restless if it drags", ["speed_increase"]),
    ("keep well away from the jug, it tips over if bumped", ["obj_distance_increase:water jug"]),
    ("move it down a little, forgive me if thats a silly request", ["z_cart_decrease"]),
    ("sorry if this sounds dumb, can it go more to the left", ["y_cart_decrease"]),
    ("lower it a tad, if thats not asking too much", ["z_cart_decrease"]),
    ("further from the apple please, it bruises if you touch it", ["obj_distance_increase:apple"]),
    ("quicker, ill miss my train if this goes on", ["speed_increase"]),
    ("bit more to the right if yous can", ["y_cart_increase"]),
    ("apologies if i'm repeating myself, but it still needs to be higher", ["z_cart_increase"]),
    ("pardon me if this is obvious, it should be further left", ["y_cart_decrease"]),
]
RULES = [
    "if it gets near the cup, slow down", "slow down if the bowl is full", "it should go faster if nobody is around",
    "go higher if the jug is in the way", "she screams if it goes faster", "careful, it spills if it goes faster",
    "sorry, but only go left if the cup moves", "move closer to the cup if it is empty",
    "faster if possible but slower if the cup is full", "i want it slower if the kid is near",
]


@pytest.mark.parametrize("line, expected", ASIDE_IFS)
def test_an_aside_if_is_no_condition(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("line, expected", [
    ("give the cake stand more room, it wobbles if you knock it", ["obj_distance_increase:cake stand"]),
])
def test_a_consequence_with_a_contact_verb_is_a_reason(matcher, bakery, line, expected):
    judged(matcher.match(line, bakery), expected)


@pytest.mark.parametrize("line, expected", [
    ("stay further from the burner, the glove melts if it gets hot", ["obj_distance_increase:burner"]),
])
def test_a_consequence_in_a_lab(matcher, lab, line, expected):
    judged(matcher.match(line, lab), expected)


@pytest.mark.parametrize("line", RULES)
def test_a_rule_with_if_stays_refused(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert result.reason == "unsupported", result.explain()


def test_the_aside_reader_keeps_rules():
    from extract_chat.language.aside_ifs import aside_if_starts

    names = ("cup", "bowl", "water jug", "apple")
    assert aside_if_starts("keep off the cup, it rings if touched", names) == [27]
    assert aside_if_starts("a wee touch lower if ye can", names) == [18]
    assert aside_if_starts("if it gets near the cup, slow down", names) == []
    assert aside_if_starts("slow down if the bowl is full", names) == []
    assert aside_if_starts("it should go faster if nobody is around, and higher", names) == []


# --- the speaker's own words about themselves ---------------------------------------------------------------

SPEAKER = [
    ("it moves so fast my head spins, slower", ["speed_decrease"]),
    ("with my glasses off i can barely see it, its so quick, slow down", ["speed_decrease"]),
    ("my dear it is far too slow, speed it up", ["speed_increase"]),
    ("im getting dizzy, i cant track it with my eyes, ease off", ["speed_decrease"]),
]
STILL_ABSENT = ["keep away from my laptop", "further from the vase please", "slower near my keyboard",
                "the vase it is too close, keep away"]


@pytest.mark.parametrize("line, expected", SPEAKER)
def test_the_speaker_is_no_object(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("line", STILL_ABSENT)
def test_a_thing_the_scene_lacks_stays_refused(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert any(u.startswith("object not in the scene") for u in result.unsupported), result.explain()


def test_the_blanker_keeps_places():
    from extract_chat.language.speaker_asides import blank_speaker_asides

    assert blank_speaker_asides("further from her head towards the bowl") == "further from her head towards the bowl"
    assert blank_speaker_asides("keep away from my laptop") == "keep away from my laptop"
    assert "spins" not in blank_speaker_asides("so fast my head spins, slower")


# --- a compound part said by its direction words alone ------------------------------------------------------

BARE = [
    ("a bit higher then slow it down", ["z_cart_increase", "speed_decrease"]),
    ("calmer, and a notch higher", ["speed_decrease", "z_cart_increase"]),
    ("nudge it right then give the apple more room", ["y_cart_increase", "obj_distance_increase:apple"]),
    ("more gently overall and keep clear of the cup", ["speed_decrease", "obj_distance_increase:cup"]),
    ("come forward a bit and speed up", ["x_cart_increase", "speed_increase"]),
    ("quicker, and a smidge lower", ["speed_increase", "z_cart_decrease"]),
    ("less hurried and a bit further forward", ["speed_decrease", "x_cart_increase"]),
]
BARE_STILL_ASKED = ["go higher and liven it up there"]


@pytest.mark.parametrize("line, expected", BARE)
def test_a_bare_part_is_read_by_its_words(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("line", BARE_STILL_ASKED)
def test_an_aside_around_a_direction_word_still_asks(matcher, demo, line):
    moves_nothing(matcher.match(line, demo))


def test_bare_parts_reader():
    from extract_chat.language.bare_parts import said_by_direction_words
    from extract_chat.language.polarity import read_polarity

    assert said_by_direction_words("a couple of notches to the right", read_polarity("a couple of notches to the right"))
    assert said_by_direction_words("calmer", read_polarity("calmer"))
    assert not said_by_direction_words("tone that down", read_polarity("tone that down"))


# --- "everywhere else" beside a speed near a thing --------------------------------------------------------

REST_OF_WAY = [
    ("gentle by the cup, faster everywhere else", ["obj_speed_decrease:cup", "speed_increase"]),
    ("ease off near the apple but speed up elsewhere", ["obj_speed_decrease:apple", "speed_increase"]),
    ("faster past the bowl, slower everywhere else", ["obj_speed_increase:bowl", "speed_decrease"]),
    ("less speed near the jug, more speed elsewhere", ["obj_speed_decrease:water jug", "speed_increase"]),
    ("quicker by the apple but calmer elsewhere", ["obj_speed_increase:apple", "speed_decrease"]),
]
REST_STILL_REFUSED = ["faster everywhere else", "quicker everywhere but near the cup",
                      "higher near the cup, lower elsewhere", "go faster apart from near the apple",
                      "slower near the cup, slower everywhere else too", "stay left everywhere else"]


@pytest.mark.parametrize("line, expected", REST_OF_WAY)
def test_the_rest_of_the_way_beside_a_local_speed_is_overall(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("line, expected", [("slow near her mouth but hurry up everywhere else",
                                             ["obj_speed_decrease:mouth", "speed_increase"])])
def test_the_rest_of_the_way_when_feeding(matcher, feeding, line, expected):
    judged(matcher.match(line, feeding), expected)


@pytest.mark.parametrize("line", REST_STILL_REFUSED)
def test_an_exception_with_no_change_said_stays_refused(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert result.reason == "unsupported", result.explain()


# --- the arm's reach -------------------------------------------------------------------------------------------

REACH = [
    ("the arm is overextended, pull it in", ["x_cart_decrease"]),
    ("not so far out please", ["x_cart_decrease"]),
    ("tuck it in a little", ["x_cart_decrease"]),
    ("stop overextending the arm", ["x_cart_decrease"]),
    ("it hangs out too far, bring it in nearer", ["x_cart_decrease"]),
    ("pull the arm in towards itself a bit", ["x_cart_decrease"]),
    ("its way too far out, tuck it in", ["x_cart_decrease"]),
    ("too tucked in, extend out further", ["x_cart_increase"]),
]


@pytest.mark.parametrize("line, expected", REACH)
def test_the_reach_is_the_depth(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


def test_less_far_out_never_goes_down(matcher, demo):
    """"less far out over the table" went DOWN (the table's "over" read alone): now the depth is read too, and
    with the height the table's "over" suggests, it asks."""
    result = matcher.match("less far out over the table", demo)
    assert "z_cart_decrease" not in [f.feature.id for f in result.features], result.explain()


def test_the_reach_reader_leaves_things_alone():
    from extract_chat.language.reach_talk import read_reach_talk

    names = ("cup", "bowl", "water jug", "apple")
    for line in ("pull it in closer to the cup", "bring it in to the bowl", "tuck the apple in the bowl",
                 "bring it in nearer the cup", "put it in the bowl"):
        assert read_reach_talk(line, names) == (line, None)
    assert read_reach_talk("tuck it in a little", ("robot base",))[1] is None


# --- "stop" in a compound noun ---------------------------------------------------------------------------------

STOP_NOUNS = [
    ("it crawls like a bus between every bus stop, speed up", ["speed_increase"]),
    ("higher. full stop.", ["z_cart_increase"]),
    ("slower please, no need to go non-stop at this pace", ["speed_decrease"]),
    ("ease off, this kitchen isnt a pit-stop", ["speed_decrease"]),
    ("lower please, full stop, no arguments", ["z_cart_decrease"]),
    ("it rushes non-stop, take it slower", ["speed_decrease"]),
]
STOPS_MADE = ["make a stop at the cup", "a quick stop by the bowl", "come to a full stop at the cup",
              "make a pit stop at the bowl", "pull in for a pit stop by the apple"]


@pytest.mark.parametrize("line, expected", STOP_NOUNS)
def test_a_stop_noun_asks_no_pause(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("line", STOPS_MADE)
def test_a_stop_made_stays_a_pause(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert any(u.startswith("pause:") for u in result.unsupported), result.explain()


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
