"""Issue 14, ninth round (pace9): clear in-scope SPEED lines that the policy asked about.

Each class is tested with wordings written for this round that are in no data file (each was
seen failing before its fix, on main 9705a4d), plus lines of the same shape that must still ask
or act on something else. Real model, real matcher, the shipped `language/speed_idioms.txt`."""

from __future__ import annotations

import pytest

from extract_chat.language.intensity import parse_modifiers
from extract_chat.language.local_speed import read_speed_stretch
from tests.conftest import acts, module_strings, moves_nothing, tuning_utterances


def _one(matcher, line, scene):
    return matcher.match(line, scene)


# --- a number in the speaker's story is no amount -------------------------------------------------
# "honestly it crawls, i have 200 orders to pick before lunch" asked for an amount; "quicker, i have a
# demo in ten" too; "it's zipping about like it's had ten espressos" too


@pytest.mark.parametrize("line, expected", [
    ("it's so slow, i've got 40 trays to load before noon", ["speed_increase"]),
    ("painfully slow and we have 3 more batches today", ["speed_increase"]),
    ("hurry up, my bus is in 15", ["speed_increase"]),
    ("faster please, i've got 12 patients to see", ["speed_increase"]),
    ("hurry, i've got 6 more boxes to pack", ["speed_increase"]),
    ("it's dawdling, i've a train at 5", ["speed_increase"]),  # an event's time
    ("ugh it's so slow and i've got 80 samples to run", ["speed_increase"]),  # a count, no resampling
    ("come on, quicker, the guests arrive in 20", ["speed_increase"]),
])
def test_a_count_or_a_time_in_a_story_is_no_amount(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


@pytest.mark.parametrize("line, count", [
    ("i have 200 orders to pick", 0),
    ("my bus is in 15", 0),
    ("it has had ten espressos", 0),
    # amounts stay amounts: a unit, a step, a factor, a percentage, a chat word after a bare number
    ("go up 2 notches", 1),
    ("back 5 pls", 1),
    ("up 5 towards the cup", 1),
    ("3 times faster", 1),
    ("slower by 20 percent", 1),
    ("lower 2 inches", 1),
    ("up 3 cm, i've got 2 guys watching", 1),
    ("down 2 mils", 1),  # a length by a nickname: asked about, never dropped
])
def test_what_counts_as_an_amount(line, count):
    assert parse_modifiers(line).count == count


# --- a speed said of getting somewhere is the speed near it --------------------------------------
# "way too slow getting to his mouth, he's hungry" also moved the path CLOSER to the mouth; "it takes
# ages getting past the jug" too


@pytest.mark.parametrize("line, expected", [
    ("far too slow reaching the bowl, we're in a hurry", ["obj_speed_increase:bowl"]),
    ("it takes forever getting to the cup", ["obj_speed_increase:cup"]),
    ("it's painfully slow getting near the apple", ["obj_speed_increase:apple"]),
    ("it's way too quick going past the bowl", ["obj_speed_decrease:bowl"]),
    ("it rushes coming up to the cup", ["obj_speed_decrease:cup"]),
    ("it's too fast heading towards the apple", ["obj_speed_decrease:apple"]),
    ("slow as anything getting to the jug", ["obj_speed_increase:water jug"]),
    # no stretch: a time word before the participle ("before reaching") keeps its own reading
    ("slow down before reaching the cup", ["obj_speed_decrease:cup"]),
])
def test_a_stretch_said_by_getting_somewhere_is_where_the_speed_changes(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


def test_the_stretch_in_the_feeding_scene(matcher, feeding):
    acts(_one(matcher, "it zooms reaching her mouth", feeding), ["obj_speed_decrease:mouth"])


@pytest.mark.parametrize("line", [
    "it's slow, getting close to the cup",  # a comma: a second part of its own
    "keep going past the cup",  # the participle is the verb's object
    "slow down before reaching the cup",  # a time word before it
    "go up, getting nearer the cup",  # no speed word in the clause
])
def test_what_is_no_stretch(line):
    assert read_speed_stretch(line, ["cup"]) == (line, None)


# --- sarcasm with a feat marker ------------------------------------------------------------------
# "amazing how it can be this slow and still technically be moving" went SLOWER


@pytest.mark.parametrize("line", [
    "wow, so impressive how slow it manages to be",
    "incredible how it somehow manages to move this slowly",
    "amazing how it can be so slow and technically still count as moving",
    "wow, impressive how it somehow manages to be this slow",  # was taken for praise only
])
def test_a_liked_failing_said_as_a_feat_is_a_complaint(matcher, demo, line):
    acts(_one(matcher, line, demo), ["speed_increase"])


@pytest.mark.parametrize("line", [
    "i love how slowly it moves",  # may be sincere: asks
    "i love how it zooms",  # it went slower
    "it's slow as a snail, perfect",  # praise closing a speed idiom: approval or sarcasm
    "incredible how it can move this slowly",  # no feat marker
])
def test_liking_the_speed_without_a_marker_still_asks(matcher, demo, line):
    moves_nothing(_one(matcher, line, demo))


# --- manner verbs of the arm, by class -----------------------------------------------------------
# "it kind of lumbers, could use some urgency", "it drags past the pepper grinder like it's asleep",
# "its whipping round so quick it makes me jumpy" asked


@pytest.mark.parametrize("line, expected", [
    ("honestly it just trundles along", ["speed_increase"]),
    ("the arm sort of saunters past the bowl", ["obj_speed_increase:bowl"]),
    ("the arm kinda shuffles past the apple", ["obj_speed_increase:apple"]),
    ("it meanders about like it has nowhere to be", ["speed_increase"]),
    ("it whizzes round like a maniac", ["speed_decrease"]),
    ("it's tearing round like a lunatic", ["speed_decrease"]),
    ("the robot careers past the apple", ["obj_speed_decrease:apple"]),
    ("it scurries about, makes me nervous", ["speed_decrease"]),
    ("it really does crawl", ["speed_increase"]),
    # a second fresh list (run once before these were fixed): a verb and a sedation not in the classes yet, a
    # simile claimed after its verb, an emphatic "does" before a plain verb
    ("it bumbles about like it's had a sleeping pill", ["speed_increase"]),
    ("it's barrelling about like it's in a race", ["speed_decrease"]),
    ("it truly does plod", ["speed_increase"]),
])
def test_a_manner_verb_of_the_arm_says_the_speed(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


@pytest.mark.parametrize("line, expected", [
    ("it's flying much too high over everything", ["z_cart_decrease"]),  # flying over: a height
    ("it's dragging on the table", ["z_cart_increase"]),
    ("the arm is dragging along far too low", ["z_cart_increase"]),
])
def test_a_manner_verb_before_a_way_is_how_it_goes_over(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


@pytest.mark.parametrize("line", [
    "it never rushes",  # a negated description: no way
    "it drags the cup along",  # a thing it acts on
    "it zips up nicely",
    "it used to crawl but now it's fine",
    "it used to zoom about but it's fine now",  # a habit of the past before an idiom (went slower on 62ca100)
])
def test_a_manner_verb_that_says_no_speed_change_moves_nothing(matcher, demo, line):
    result = _one(matcher, line, demo)
    assert not any("speed" in f.feature.id for f in result.features), result.explain()


# --- the same verbs negated as orders ------------------------------------------------------------
# "quit hurrying so much" and "no need to rush it, we've got all afternoon" asked; "can it rush a bit less
# around the apple" asked "opposites"


@pytest.mark.parametrize("line, expected", [
    ("stop dashing about", ["speed_decrease"]),
    ("please don't race past the cup", ["obj_speed_decrease:cup"]),
    ("there's no need to hurry so much", ["speed_decrease"]),
    ("you don't have to rush, take your time", ["speed_decrease"]),
    ("no need to zoom, we're not late", ["speed_decrease"]),
    ("i'd rather it didn't race about so", ["speed_decrease"]),
    ("stop dawdling", ["speed_increase"]),
    ("quit dithering near the bowl", ["obj_speed_increase:bowl"]),
    ("don't dawdle near the bowl", ["obj_speed_increase:bowl"]),
    ("could it zoom a bit less", ["speed_decrease"]),
    ("could it crawl a bit less", ["speed_increase"]),
    ("could it hurry a bit less near the bowl", ["obj_speed_decrease:bowl"]),
])
def test_a_negated_manner_verb_is_the_other_way(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- similes and pictures ------------------------------------------------------------------------
# "it is as slow as a wet week", "bit too zoomy for my liking tbh" were out of scope; "it's zipping about
# like it's had ten espressos" asked for an amount


@pytest.mark.parametrize("line, expected", [
    ("it's slow as treacle", ["speed_increase"]),
    ("its as slow as a month of sundays", ["speed_increase"]),
    ("it's slow as molasses today", ["speed_increase"]),
    ("it goes like a snail", ["speed_increase"]),
    ("it goes like a bat out of hell", ["speed_decrease"]),
    ("it races around like it drank five coffees", ["speed_decrease"]),
    ("it belts along like it's being chased", ["speed_decrease"]),
    ("it's like it's had a dozen red bulls", ["speed_decrease"]),
    ("it plods along like it's half asleep", ["speed_increase"]),
    ("it trudges past the cup like it's tired", ["obj_speed_increase:cup"]),
    ("it's pottering about like it's got all day", ["speed_increase"]),
    ("far too sleepy for my liking", ["speed_increase"]),
    ("way too leisurely for a warehouse", ["speed_increase"]),
    ("a touch too whizzy for me", ["speed_decrease"]),
    ("a bit too turbo for me", ["speed_decrease"]),
    ("a bit too whizzy near the jug", ["obj_speed_decrease:water jug"]),
    ("it could do with a bit more oomph", ["speed_increase"]),
    ("could use a bit more get-up-and-go", ["speed_increase"]),
])
def test_similes_and_pictures_of_speed(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


def test_fast_said_as_a_simile_with_praise_still_asks(matcher, demo):
    moves_nothing(_one(matcher, "fast as lightning, brilliant", demo))


# --- an emphatic "does" and the old register -----------------------------------------------------
# "Dear me, it does go rather quickly. Could it be gentler?" asked


@pytest.mark.parametrize("line, expected", [
    ("Goodness, it does move rather slowly. Might it be a touch brisker?", ["speed_increase"]),
    ("Good heavens, it does rush about. Could it be calmer?", ["speed_decrease"]),
    ("It does seem to dawdle rather. Might it hurry?", ["speed_increase"]),
    ("Oh my, it is rather hasty. Could it go more gently?", ["speed_decrease"]),
])
def test_an_emphatic_does_is_a_description(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- a speed complaint and another complaint -----------------------------------------------------
# "it crawls and its too close to the apple" asked: the manner verb alone was a part under the floor


@pytest.mark.parametrize("line, expected", [
    ("it dawdles and it's too close to the bowl", ["speed_increase", "obj_distance_increase:bowl"]),
    ("it rushes and it's too close to the jug", ["speed_decrease", "obj_distance_increase:water jug"]),
    ("it plods, and it's too near the apple", ["speed_increase", "obj_distance_increase:apple"]),
])
def test_a_manner_verb_and_a_distance_complaint(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- a judgement of the speed beside a request the other way --------------------------------------
# "to slow, hurry up", "downright slow, speed it up" asked "opposites"; "mum finds it a bit brisk, could it be
# gentler" asked (the judgement was a part under the similarity floor)


@pytest.mark.parametrize("line, expected", [
    ("dad finds it a bit fast, could it go easier", ["speed_decrease"]),
    ("downright sluggish, hurry it up", ["speed_increase"]),
    ("the whole motion is hasty, slow it down", ["speed_decrease"]),
    ("honestly glacial, faster", ["speed_increase"]),
    ("fast walk? more like a sprint, slower please", ["speed_decrease"]),
    ("so slow, speed up please", ["speed_increase"]),
    ("horribly slow, get a move on", ["speed_increase"]),  # any -ly degree word
])
def test_a_judgement_is_the_problem_the_request_answers(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- "left" as what remains ----------------------------------------------------------------------
# "its slow as anything and i've got 200 picks left" asked about the left


@pytest.mark.parametrize("line, expected", [
    ("it's crawling and we've got 50 boxes left", ["speed_increase"]),
    ("hurry, not much time left", ["speed_increase"]),
    ("so slow, i have three trays left to load", ["speed_increase"]),
    ("move 2 cm left", ["y_cart_decrease"]),
    ("go a bit more left", ["y_cart_decrease"]),
    ("a few more cm left", ["y_cart_decrease"]),
])
def test_left_as_what_remains_is_no_side(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- speech reported from someone else -----------------------------------------------------------
# "the pharmacist says it moves too quickly overall" asked: "pharmacist" was read as the pill organiser


PHARMACY = (("pill organiser", (0.4, 0.05, 0.03)), ("pulse oximeter", (0.5, -0.18, 0.05)),
            ("rapid test kit", (0.58, 0.22, 0.02)))


@pytest.mark.parametrize("line, expected", [
    ("the pharmacist thinks it's a bit rapid", ["speed_decrease"]),
    ("my colleague reckons it goes too fast", ["speed_decrease"]),
    ("the nurse says it's far too slow", ["speed_increase"]),
])
def test_reported_speech_reads_as_its_content(matcher, line, expected):
    from tests.conftest import line_scene

    acts(_one(matcher, line, line_scene(PHARMACY)), expected)


@pytest.mark.parametrize("line, expected", [
    ("the carer said it comes too close to the bowl", ["obj_distance_increase:bowl"]),
    ("my colleague thinks it's a bit too quick near the cup", ["obj_speed_decrease:cup"]),
    ("the chef reckons it's far too slow", ["speed_increase"]),
])
def test_reported_speech_in_the_demo_scene(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


def test_reported_praise_moves_nothing(matcher, demo):
    moves_nothing(_one(matcher, "the nurse says it's fine", demo))


# --- a simile of timidity after a verb of slowness is its manner, no distance ----------------------
# "it creeps past the cup like it's scared of it, speed up there" also moved CLOSER to the cup


@pytest.mark.parametrize("line, expected", [
    ("it tiptoes around the bowl like it's nervous, go faster there", ["obj_speed_increase:bowl"]),
    ("it inches past the bowl like it's afraid of it", ["obj_speed_increase:bowl"]),
    # no verb of slowness: the fear is of coming near, a distance
    ("it swerves round the cup like it's scared of it", ["obj_distance_decrease:cup"]),
])
def test_a_timid_simile(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- "easy" at a place is a manner ---------------------------------------------------------------
# "faster overall, but easy near the bowl" asked: "easy near the bowl" named an object and no way


@pytest.mark.parametrize("line, expected", [
    ("faster in general, but easy past the jug", ["speed_increase", "obj_speed_decrease:water jug"]),
    ("nice and easy near the apple", ["obj_speed_decrease:apple"]),
])
def test_easy_at_a_place(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


# --- the speaker's own time and the speaker's own speed -------------------------------------------
# "no need to rush it, we've got all afternoon" asked (read as the arm taking all afternoon: faster); "as a
# slowpoke myself I get it, but go faster" and "I'm on a fast, so no snacks; make it run slower" asked "opposites"


@pytest.mark.parametrize("line, expected", [
    ("there's no hurry, i've got all morning", ["speed_decrease"]),
    ("take it slow, we have all the time in the world", ["speed_decrease"]),
    ("relax, there's plenty of time", ["speed_decrease"]),
    ("it's like it has all day", ["speed_increase"]),  # the arm's time: too slow
    ("i'm a slow eater, so slower please", ["speed_decrease"]),
    ("being a bit of a slowcoach myself i sympathise, but speed up", ["speed_increase"]),
    ("i'm quick at this, so go faster", ["speed_increase"]),
])
def test_the_speakers_own_time_and_speed(matcher, demo, line, expected):
    acts(_one(matcher, line, demo), expected)


@pytest.mark.parametrize("line", ["im so slow today lol", "being slow near the cup is good"])
def test_the_speakers_own_slowness_moves_nothing(matcher, demo, line):
    moves_nothing(_one(matcher, line, demo))


def test_a_count_asked_for_is_no_story(matcher, demo):
    """A count after an order ("do 3 circles") is what is asked for: the shape stays refused."""
    result = _one(matcher, "do 3 circles around the bowl", demo)
    assert result.reason == "unsupported" and not result.features, result.explain()


def test_a_story_of_waiting_things_is_no_pause(matcher, demo):
    acts(_one(matcher, "it's crawling and there are 300 parcels waiting", demo), ["speed_increase"])


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
