"""Issue 14 item 4, eleventh round (words11): real words autocorrect puts in for a direction word, "to" for "too"
once a slip is mended, a key held too long, two slips in an object's name; and the near misses that must stay.

Each class was first measured on fresh lines of our own before the fix (notes/lanes11/words11/, first runs kept);
the lines below are fresh too and in no data file (`test_no_line_is_tuning_data`). Real model, real matcher, the
shipped manipulation pack; the demo scene (cup, bowl, water jug, apple) and small scenes of our own."""

from __future__ import annotations

import pytest

from tests.conftest import judged, line_scene, module_strings, moves_nothing, tuning_utterances

STUDIO = (("easel", (0.45, 0.1, 0.08)), ("paint tray", (0.35, -0.15, 0.03)), ("jar of brushes", (0.55, -0.05, 0.06)))
CAMP = (("esky", (0.48, 0.1, 0.1)), ("tent peg", (0.35, -0.05, 0.03)), ("lantern", (0.56, -0.2, 0.1)))


@pytest.fixture(scope="module")
def studio():
    return line_scene(STUDIO)


@pytest.fixture(scope="module")
def camp():
    return line_scene(CAMP)


# --- a real word autocorrect put in for a comparative, after a small amount --------------------------------------
# "go a bit lover" was refused as out of scope. After "a bit", "a tad", "slightly" only a comparative fits.

COMPARATIVE_SLOTS = [
    ("ease it a tad lover now", ["z_cart_decrease"]),
    ("slightly lover than that", ["z_cart_decrease"]),
    ("a smidge lover and then done", ["z_cart_decrease"]),
    ("come a touch closet to the easel", ["obj_distance_decrease:easel"]),
    ("a tiny bit father from the paint tray please", ["obj_distance_increase:paint tray"]),
    ("take it a hair slowed please", ["speed_decrease"]),
]


@pytest.mark.parametrize("line, expected", COMPARATIVE_SLOTS)
def test_an_autocorrected_comparative_after_a_small_amount_is_the_comparative(matcher, studio, line, expected):
    judged(matcher.match(line, studio), expected)


# --- a side typed with the key beside one letter ("tight": t beside r) in a side slot ------------------------------

@pytest.mark.parametrize("line, expected", [
    ("shift over to the tight a touch", ["y_cart_increase"]),
    ("nudge towards the tight slightly", ["y_cart_increase"]),
])
def test_a_neighbouring_key_side_in_a_side_slot_is_the_side(matcher, studio, line, expected):
    judged(matcher.match(line, studio), expected)


def test_autocorrect_swearing_is_an_intensifier(matcher, studio):
    judged(matcher.match("slow down ducking robot", studio), ["speed_decrease"])


# --- "to" for "too" when the degree word was itself misspelt: it went the WRONG way ------------------------------
# "to hgih" was read "to high" and went UP; "to fats" went FASTER.

@pytest.mark.parametrize("line, expected", [
    ("to hgih over here", ["z_cart_decrease"]),
    ("to fsat, honestly", ["speed_decrease"]),
    ("to lwo", ["z_cart_increase"]),
    ("to slwo by the easel", ["obj_speed_increase:easel"]),
    ("still to loow", ["z_cart_increase"]),
    # (written after the fix, from the second fresh list's wrong moves: an interjection before "to", "slowe")
    ("wow to fsat", ["speed_decrease"]),
    ("dude to slwo by the easel", ["obj_speed_increase:easel"]),
    ("to slowe near the paint tray", ["obj_speed_increase:paint tray"]),
])
def test_to_before_a_mended_degree_word_is_too(matcher, studio, line, expected):
    judged(matcher.match(line, studio), expected)


# --- a key held too long, and two slips in a name ----------------------------------------------------------------

@pytest.mark.parametrize("typed, meant", [
    ("closer to the easell", "closer to the easel"),
    ("nearer the easseel", "nearer the easel"),         # a held key twice
    ("away from the lanterrn", "away from the lantern"),
    ("keep off the eskie", "keep off the esky"),        # two edits, and the name's first letters
    ("slower by the lanturn", "slower by the lantern"),
    ("further from the tent pegg", "further from the tent peg"),
    ("nearer the paiint tray", "nearer the paint tray"),
    ("keep off the eassel", "keep off the easel"),
])
def test_slips_in_a_name_are_the_name(typed, meant):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed, [n for n, _ in STUDIO + CAMP])[0] == meant


@pytest.mark.parametrize("line", ["sorry to slow you down", "well to close in on it", "ok to slow down"])
def test_to_before_a_verb_stays_to(line):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(line, [n for n, _ in STUDIO])[0] == line


def test_a_rare_spelling_held_long_is_still_the_name(matcher, demo):
    judged(matcher.match("stay further from the appppel", demo), ["obj_distance_increase:apple"])


def test_a_foreign_spelling_beside_the_rest_of_a_name_is_the_name():
    from extract_chat.language.typos import correct_typos

    names = ["music stand", "metronome"]
    assert correct_typos("closer to the musik stand", names)[0] == "closer to the music stand"
    assert correct_typos("the musik is loud", names)[0] == "the musik is loud"


def test_a_held_key_in_a_name_is_the_name_and_not_a_shorter_word(matcher, demo):
    judged(matcher.match("a bit nearer the apppple", demo), ["obj_distance_decrease:apple"])


def test_an_esky_spelt_eskie_is_acted_on(matcher, camp):
    judged(matcher.match("further from the eskie please", camp), ["obj_distance_increase:esky"])


# --- near misses: real words stay themselves ----------------------------------------------------------------------

NEAR_MISSES = [
    "my lover is waiting", "a tight corner", "my father made the easel", "the closet door squeaks",
    "a little closet", "it uses too much power", "a bit fatter", "to the light please", "over to the lift",
    "stop ducking under the lantern", "by the way, lover", "a bit of a tower", "to the night", "the lover of art",
    "to too many people", "to slow down is fine", "a bit of power", "my little lover",
]


@pytest.mark.parametrize("line", NEAR_MISSES)
def test_near_miss_real_words_are_never_turned_into_direction_words(line):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(line, [n for n, _ in STUDIO]) == (line, ())


@pytest.mark.parametrize("line", ["my lover is waiting", "the closet door squeaks", "my father made the easel",
                                  "a tight corner"])
def test_near_miss_lines_move_nothing(matcher, camp, line):
    moves_nothing(matcher.match(line, camp))


def test_a_name_word_is_never_read_as_a_comparative():
    from extract_chat.language.typos import correct_typos

    assert correct_typos("a bit closet please", ["closet", "chair"]) == ("a bit closet please", ())


def test_no_line_is_tuning_data():
    said = tuning_utterances()
    assert not {s for s in module_strings(__file__) if s in said}
