"""Issue 14, sixth round (cover): classes of clear everyday wording the policy asked about or
refused. Each class is tested with wordings written for this round that are in no data file
(every one was seen failing before its fix), plus lines of the same shape that must keep
asking or stay refused. Real model, real matcher."""

from __future__ import annotations

import pytest

from tests.conftest import ids, line_scene

# --- speed said without a speed word ------------------------------------------------------------
# A verb of moving slowly said of the motion is the problem ("it loiters near the jug"), negated
# the wish ("quit tiptoeing"); energy wanted is speed ("more hustle please"); a race denied is
# slower ("this isn't the grand prix"). All were out of scope or asked.


@pytest.mark.parametrize("line, expected", [
    ("quit tiptoeing past the cup", "obj_speed_increase:cup"),
    ("it tiptoes around the cup", "obj_speed_increase:cup"),
    ("it loiters near the jug, move along there", "obj_speed_increase:water jug"),
    ("it dillydallies by the apple", "obj_speed_increase:apple"),
    ("it hangs around the bowl for ages", "obj_speed_increase:bowl"),
    ("it lingers by the bowl too long", "obj_speed_increase:bowl"),
    ("more hustle please", "speed_increase"),
    ("a bit more oomph would be nice", "speed_increase"),
    ("it could use some more get-up-and-go", "speed_increase"),
    ("it needs a bit more energy", "speed_increase"),
    ("this isn't the grand prix", "speed_decrease"),
    ("no need to sprint past the bowl", "obj_speed_decrease:bowl"),
])
def test_speed_said_without_a_speed_word(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "linger near the bowl for a second",   # a pause asked for, not slowness described
    "I'm low on energy today",             # the speaker's energy
    "the arm should linger at the cup",
])
def test_a_pause_or_the_speakers_energy_is_no_speed_change(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- a near collision, and room asked for ------------------------------------------------------
# "resist the urge to cuddle up to the bowl" moved CLOSER: an urge fought is a negation. A contact
# verb spanning a name ("knocks the desk lamp over") lost its verb; "within a hair of", "squeezing
# past" and "a more comfortable distance" asked or were refused as a gripper action.


@pytest.mark.parametrize("line, expected", [
    ("resist the urge to cuddle up to the bowl", "obj_distance_increase:bowl"),
    ("break the habit of crowding the cup", "obj_distance_increase:cup"),
    ("it came within a hair of the apple", "obj_distance_increase:apple"),
    ("it's squeezing past the bowl", "obj_distance_increase:bowl"),
    ("a more comfortable distance from the apple please", "obj_distance_increase:apple"),
    ("keep a sensible gap from the jug", "obj_distance_increase:water jug"),
    ("a bit cramped against the apple, no?", "obj_distance_increase:apple"),
    ("whoa, it almost clipped the bowl", "obj_distance_increase:bowl"),
])
def test_a_near_collision_or_room_asked_for_is_further(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_contact_idiom_spanning_a_name_keeps_its_verb(matcher):
    desk = line_scene((("stapler", (0.0, 0.1, 0.03)), ("desk lamp", (0.2, -0.1, 0.14))))
    r = matcher.match("it almost knocks the desk lamp over", desk)
    assert ids(r) == ["obj_distance_increase:desk lamp"], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("whoa", "speed_decrease"),                         # alone, the cry still asks for slower
    ("whoa, slow down near the cup", "obj_speed_decrease:cup"),
])
def test_a_cry_of_alarm_alone_is_still_slower(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- a shaking said of the motion is the reason, not a shape asked for ----------------------------


@pytest.mark.parametrize("line, expected", [
    ("it jerks around near the cup, go slower there", "obj_speed_decrease:cup"),
    ("it shakes a lot, slow down", "speed_decrease"),
    ("it's so wobbly near the bowl, keep further from it", "obj_distance_increase:bowl"),
    ("the motion is jerky, go a bit higher", "z_cart_increase"),
    ("it wobbles too fast past the jug", "obj_speed_decrease:water jug"),
])
def test_a_shaking_described_is_the_reason_for_the_change_asked(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["it's way too jerky", "it wobbles", "make it less jerky", "smooth out the wobble"])
def test_a_shaking_alone_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, r.explain()


# --- a degree word before two adjectives governs both -------------------------------------------
# "too jerky and quick" was cut at "and", so "quick" was read in the description frame: FASTER.


@pytest.mark.parametrize("line, expected", [
    ("it's so shaky and fast near the bowl", "obj_speed_decrease:bowl"),
    ("it's too bumpy and slow near the cup", "obj_speed_increase:cup"),
    ("it's way too clumsy and quick", "speed_decrease"),
])
def test_a_degree_word_governs_both_adjectives(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- an aside before the request -----------------------------------------------------------------
# A thing at the speaker's own body ("the sun's in my face") was refused as an absent object, a
# figurative thing lifted ("cheer up"... "lift the mood") as a grasp, a crowd of people as crowding.


@pytest.mark.parametrize("line, expected", [
    ("the sun's in my face, go higher", "z_cart_increase"),
    ("the glare is in my eyes, move it to the right", "y_cart_increase"),
    ("raise the spirits a bit, then go faster", "speed_increase"),
    ("what a lively crowd tonight, anyway keep further from the apple", "obj_distance_increase:apple"),
])
def test_an_aside_before_the_request_is_no_absent_thing_or_grasp(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "lift the box, then go faster",         # a grasp of a thing, and an absent thing
    "the lamp near the cup is too bright, move it to the left",  # a thing placed by a scene object
])
def test_a_real_thing_lifted_or_placed_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- "too far left": how far that way, no distance to a thing --------------------------------------
# With one object in the scene, "too far left for my desk, shift it over" also read a distance
# ("far") and asked.


def test_far_before_a_side_word_is_no_distance(matcher):
    desk = line_scene((("stapler", (0.0, 0.1, 0.03)), ("desk lamp", (0.2, -0.1, 0.14))))
    for line, expected in [("it drifts too far right for my taste, move it over", "y_cart_decrease"),
                           ("it's way too far up by the stapler, fix that", "z_cart_decrease"),
                           ("too far forward for the desk lamp, adjust it", "x_cart_decrease")]:
        r = matcher.match(line, desk)
        assert ids(r) == [expected], (line, r.explain())
    r = matcher.match("stay far away from the desk lamp", desk)
    assert ids(r) == ["obj_distance_increase:desk lamp"], r.explain()


# --- the robot as the landmark of depth ----------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("it stretches too far out, keep it in closer", "x_cart_decrease"),
    ("it reaches out way too far", "x_cart_decrease"),
    ("bring it nearer in towards the robot", "x_cart_decrease"),
    ("keep it in closer to the base", "x_cart_decrease"),
])
def test_reaching_out_too_far_and_closer_in_to_the_robot_are_back(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- what the motion does at a thing says where the change asked for is ----------------------------
# "it judders near the bowl, go slower" asked: its first part names the bowl but no way.


@pytest.mark.parametrize("line, expected", [
    ("it judders near the bowl, go slower", "obj_speed_decrease:bowl"),
    ("it shakes by the apple, slow down", "obj_speed_decrease:apple"),
    ("it stutters around the cup, please slow it down", "obj_speed_decrease:cup"),
    ("it shakes near the apple, go higher", "z_cart_increase"),   # no height near a thing: the whole path
])
def test_what_the_motion_does_at_a_thing_is_the_place_of_the_change(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- more fresh wordings, written after the first fixes (a second probe) -------------------------
# "it lacks urgency" went SLOWER: a verb of lacking in the description frame flipped what is wanted.


@pytest.mark.parametrize("line, expected", [
    ("it lacks urgency", "speed_increase"),
    ("it lacks any oomph", "speed_increase"),
    ("we're not at a racetrack", "speed_decrease"),
    ("no one's timing you, slow it down", "speed_decrease"),
    ("it almost smacked into the apple", "obj_distance_increase:apple"),
    ("it's poking along like it has all the time in the world", "speed_increase"),
    ("can it stop moseying around near the bowl", "obj_speed_increase:bowl"),
])
def test_second_probe_wordings(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- a real word one slip from an object's name: that object, asked only before a move towards it --------------
# "further from the cpu" (a cup here) said only that there is no cpu. (safety8: "cpu", a token of the model that no
# dictionary has, two letters swapped from "cup", is the cup: `typos._object_slip`; these cases use "bowel" and
# "ample", real words.) Round 16 (`name_slips.ask_before_acting`): a move away from the thing or slower near it is
# made, with the reading in the notes; a move towards it stays a question that names the object and the change
# (a yes applies it).


@pytest.mark.parametrize("line, acted", [
    ("stay further from the bowel", "obj_distance_increase:bowl"),
    ("slower near the ample please", "obj_speed_decrease:apple"),
    ("keep clear of the bowel", "obj_distance_increase:bowl"),
    ("get closer to the appel", "obj_distance_decrease:apple"),   # not a real word: read as the apple
])
def test_a_real_word_one_slip_from_a_name_is_read_as_it_away_from_it(matcher, kitchen, line, acted):
    r = matcher.match(line, kitchen)
    assert ids(r) == [acted], r.explain()


@pytest.mark.parametrize("line, meant, offered", [
    ("get closer to the bowel", "bowl", "obj_distance_decrease:bowl"),
    ("faster near the ample please", "apple", "obj_speed_increase:apple"),
])
def test_a_real_word_one_slip_from_a_name_asks_before_moving_towards_it(matcher, kitchen, line, meant, offered):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()
    assert f"Did you mean the {meant}?" in r.question
    assert [f.feature.id for f in r.offer] == [offered]


@pytest.mark.parametrize("line", ["go higher near the bowel", "further from the mug", "stay away from the cap",
                                  "further from the bowel and go left"])
def test_no_did_you_mean_without_one_change_about_the_one_near_name(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and "Did you mean" not in (r.question or ""), r.explain()


def test_a_yes_to_did_you_mean_applies_the_offer(new_session):
    session = new_session("demo.json")
    before = session.current.trajectory.positions.copy()
    reply = session.handle("get a bit closer to the bowel")   # towards it: asked (round 16)
    assert reply.kind == "question" and "Did you mean the bowl?" in reply.text
    assert (session.current.trajectory.positions == before).all()
    done = session.handle("yes")
    assert done.kind == "applied" and [f["id"] for f in done.turn["features"]] == ["obj_distance_decrease:bowl"]


# --- a third fresh probe (40 lines; first run 27/40, one wrong move on a remark) ---------------------
# "rush hour traffic is terrible" moved FASTER ("rush"); "less dilly-dallying near the apple" went
# further from the apple on main.


@pytest.mark.parametrize("line, expected", [
    ("less dilly-dallying near the apple", "obj_speed_increase:apple"),
    ("it drags its heels around the bowl", "obj_speed_increase:bowl"),
    ("ok it's basically sleepwalking, wake it up", "speed_increase"),
    ("can it be a bit less of a slowpoke", "speed_increase"),
    ("it nearly swiped the cup off the table", "obj_distance_increase:cup"),
    ("leave a little more daylight between it and the cup", "obj_distance_increase:cup"),
    ("it flirts with the edge of the bowl", "obj_distance_increase:bowl"),
    ("it's crawling like traffic at rush hour", "speed_increase"),
    ("it shudders passing the cup, slower there", "obj_speed_decrease:cup"),
])
def test_third_probe_wordings(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["rush hour traffic is terrible", "the bowl looks nice today", "pause at the cup"])
def test_third_probe_remarks_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- a fifth fresh probe (35 lines; first run 24/35, main 20/35) -------------------------------------
# "it's too far to the left, move it" went right AND FASTER ("move it!" is a hurry only alone); "a bit
# too eager near the bowl" went further from the bowl; "it's moving like it's underwater" went SLOWER
# once "underwater" was a speed word ("like" was read as a wish, "I'd like it if").


@pytest.mark.parametrize("line, expected", [
    ("it's too far to the left, move it", ["y_cart_increase"]),
    ("move it!", ["speed_increase"]),
    ("it's a bit too eager near the bowl", ["obj_speed_decrease:bowl"]),
    ("it's moving like it's underwater", ["speed_increase"]),
    ("go like the wind", ["speed_increase"]),
    ("it cuts the bowl too fine", ["obj_distance_increase:bowl"]),
    ("there's barely any room between it and the apple", ["obj_distance_increase:apple"]),
    ("don't get so up close and personal with the cup", ["obj_distance_increase:cup"]),
    ("it scrapes by the bowl with no margin", ["obj_distance_increase:bowl"]),
    ("it goes too high, sort that out", ["z_cart_decrease"]),
    ("I'd like it if it went higher", ["z_cart_increase"]),
])
def test_fifth_probe_wordings(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("it's too far out to the left", ["y_cart_increase"]),   # "out" there is no depth
    ("it sticks out too far", ["x_cart_decrease"]),
])
def test_too_far_out_is_forward_only_without_a_side(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_hanging_around_for_a_moment_is_no_speed(matcher, kitchen):
    r = matcher.match("hang around the cup for a bit", kitchen)
    assert not r.features, r.explain()


def test_a_did_you_mean_offer_rematches_as_recorded(tmp_path, real_encoder, capsys):
    """The offer is a decision of its own ('offered'): a rematch with the same templates keeps it."""
    from extract_chat import cli
    from extract_chat.recording.reader import read_session
    from tests.conftest import record_demo_session

    _, path, templates = record_demo_session(tmp_path, real_encoder, ["stay closer to the bowel", "go up"])
    log = read_session(path)
    assert [t["decision"] for t in log.turns] == ["offered", "applied"]
    code = cli.main(["replay", str(path), "--rematch", "--templates", str(templates)])
    out = capsys.readouterr().out
    assert code == 0, out


# --- set 5's and its validation set's leftovers, as classes (new wordings; those lines are tuning data) --


@pytest.mark.parametrize("line, expected", [
    ("just floor it now", ["speed_increase"]),                          # an idiom's trailing filler
    ("it crawls by the jug, speed that part up", ["obj_speed_increase:water jug"]),   # the place as the object
    ("it rushes past the cup, slow this part down", ["obj_speed_decrease:cup"]),     # ... its "down" went DOWN
    ("left to its own devices it races, slower please", ["speed_decrease"]),
    ("right-handed me wants it more to the left", ["y_cart_decrease"]),
    ("give it a little nudge to the right", ["y_cart_increase"]),
    ("it sorta creeps around the bowl, hurry past it", ["obj_speed_increase:bowl"]),  # "sorta" opens the frame
])
def test_leftover_classes(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_a_nudge_without_a_way_is_still_a_touch(matcher, kitchen):
    r = matcher.match("give the cup a nudge", kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


def test_the_spoon_lifted_is_the_tool_on_a_feeding_scene(matcher):
    feeding = line_scene((("bowl", (0.0, 0.1, 0.03)), ("mouth", (0.2, -0.1, 0.3))))
    r = matcher.match("raise the spoon a touch higher", feeding)
    assert ids(r) == ["z_cart_increase"], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("backwards compatible or not go faster", ["speed_increase"]),   # no comma: "not" went with "go faster"
    ("ready or not go left", ["y_cart_decrease"]),
])
def test_a_concession_closed_by_or_not_negates_nothing_after_it(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()
