"""A line typed the way people type in a chat is read as the punctuated line (issue 14, `typing7`).

The invariance check's typing rewordings (`evaluation/invariance.py`: no punctuation and lower
case, apostrophes left out, texting forms, stretched letters, one-letter slips, "more slow",
run-ons of two right lines) found the classes; every wording here is our own, written before
the fix it tests, none from a data file. Real model.
"""

from __future__ import annotations

import pytest

from extract_chat.language.discourse import restore_clause_breaks
from extract_chat.language.texting import read_texting
from extract_chat.language.typos import correct_typos
from tests.conftest import ids


@pytest.mark.parametrize(("typed", "meant"), [
    # apostrophes left out
    ("dont go near it", "don't go near it"),
    ("youre right", "you're right"),
    ("im not sure", "i'm not sure"),
    ("thats too low", "that's too low"),
    ("u're close", "you're close"),
    # "its": "it's" unless something it owns follows or a word that takes an owner comes before
    ("its basically touching it", "it's basically touching it"),
    ("its left of the cup", "it's left of the cup"),
    ("whats going on its so slow", "what's going on it's so slow"),
    ("its path is fine", "its path is fine"),
    ("its slow pace", "its slow pace"),
    ("on its way", "on its way"),
    ("it drags its feet", "it drags its feet"),
    ("change its speed", "change its speed"),
    ("its left side", "its left side"),
    ("the cup needs its room", "the cup needs its room"),  # test_cover5 caught "wants its space" once
    # "cant", "wont" are words after an article; "lets" only where a request starts
    ("cant it go faster", "can't it go faster"),
    ("the cant of the spoon", "the cant of the spoon"),
    ("lets go higher", "let's go higher"),
    ("it lets me see", "it lets me see"),
    # texting forms
    ("pls go lower", "please go lower"),
    ("abit more", "a bit more"),
    ("can u go up", "can you go up"),
    ("make a u turn", "make a u turn"),
    ("u-turn at the cup", "u-turn at the cup"),
    ("ur too close", "you're too close"),
    ("put ur foot down", "put your foot down"),
    ("r u able to", "are you able to"),
    ("up n left", "up and left"),
    ("v close to it", "very close to it"),
    ("its slow af", "it's slow"),
    ("slow down rn", "slow down"),
    ("go rigth rn", "go rigth"),  # not "go right now" (at once) once the slip is read
    # grammar of a learner
    ("more slow please", "slower please"),
    ("go more slower", "go slower"),
    ("the arm is too much near the cup", "the arm is too near the cup"),
    ("it is too much down", "it is too low"),
    ("go to more up", "go more up"),
    ("please to come back", "please come back"),
    ("the robot go very fast", "the robot goes very fast"),
    ("make it go faster", "make it go faster"),
    ("pls it go up", "please it go up"),  # "please it go" is no "it goes" (that moved the wrong way)
    ("can't it go faster", "can't it go faster"),
    ("no more slow moves", "no more slow moves"),
])
def test_a_chat_form_is_read_as_the_word_it_stands_for(typed, meant):
    assert read_texting(typed)[0] == meant


def test_a_word_of_an_object_name_is_never_rewritten():
    assert read_texting("closer to the u bolt", ["u bolt"]) == ("closer to the u bolt", None)
    assert read_texting("go up", [])[1] is None


@pytest.mark.parametrize(("line", "cut"), [
    # after an order, a negated order, a complaint without its subject
    ("don't crowd the jug give it space", "don't crowd the jug, give it space"),
    ("way too high drop it", "way too high, drop it"),
    ("its crawling speed up", "its crawling, speed up"),
    # before a request with a frame of its own
    ("it's kinda jerky can you slow down", "it's kinda jerky, can you slow down"),
    ("the cup is fragile you can go further from it", "the cup is fragile, you can go further from it"),
    # an elliptic order after a noun phrase, or a clause that ends in a place or a time
    ("it scrapes the lid every time more room", "it scrapes the lid every time, more room"),
    ("faster over the bowl slower near the cup", "faster over the bowl, slower near the cup"),
    ("ignore that scratch never mind it just go lower", "ignore that scratch, never mind it, just go lower"),
    ("faster past the jug holding the lid shut", "faster past the jug, holding the lid shut"),
])
def test_a_run_on_line_is_cut_where_its_next_clause_starts(line, cut):
    assert restore_clause_breaks(line)[0] == cut


@pytest.mark.parametrize("line", [
    "give the apple more room",  # a verb with two objects
    "it went past the jug more gently",  # the comparative says how the verb is done
    "it needn't go faster", "make it go faster", "you can go faster", "i think it goes faster",
    "it passes the cup lower than the bowl",
    "it darts about like it's in a hurry",  # "like it's" is "as if", no new clause
    "it goes just a bit faster",  # says how it goes
    "i hate how slow it is",
    "make it a quarter quicker",  # an amount before the comparative (test_amounts6 caught "a third slower")
    "don't give it a small push up",  # "a small push": a noun after an article, no order
])
def test_no_cut_inside_one_clause(line):
    assert restore_clause_breaks(line) == (line, None)


@pytest.mark.parametrize(("typed", "meant"), [
    ("closr", "closer"), ("lowr", "lower"), ("fastr", "faster"),  # the "e" of "-er" left out
    ("moooore", "more"), ("mooore", "more"),  # a word of a correction, not the name "moore"
])
def test_slips_in_correction_words(typed, meant):
    assert correct_typos(typed)[0] == meant


@pytest.mark.parametrize(("line", "want"), [
    # apostrophes left out: "bro its basically touching the apple" moved CLOSER
    ("its brushing the bowl every single time", ["obj_distance_increase:bowl"]),
    ("i think its a little too high", ["z_cart_decrease"]),
    ("thats way too close to the apple", ["obj_distance_increase:apple"]),
    ("youre moving kinda slow", ["speed_increase"]),
    ("im nervous about the jug dont go so near it", ["obj_distance_increase:water jug"]),
    ("i dont like how close it gets to the apple", ["obj_distance_increase:apple"]),
    # texting forms: "put ur foot down a bit" moved down
    ("u go too fast", ["speed_decrease"]),
    ("can u stay further from the bowl pls", ["obj_distance_increase:bowl"]),
    ("ur arm is too low", ["z_cart_increase"]),
    ("ur nearly hitting the apple", ["obj_distance_increase:apple"]),
    ("higher n faster", ["z_cart_increase", "speed_increase"]),
    ("move it left abit plz", ["y_cart_decrease"]),
    ("its slow af", ["speed_increase"]),
    ("go a lil lower", ["z_cart_decrease"]),
    # grammar of a learner
    ("the arm go too much high", ["z_cart_decrease"]),
    ("please to move more slow", ["speed_decrease"]),
    ("it is too much close to the cup", ["obj_distance_increase:cup"]),
    ("more far from the jug please", ["obj_distance_increase:water jug"]),
    ("i want it go to more down", ["z_cart_decrease"]),
    # run-ons: "don't upset the cup give it room" moved CLOSER, "it's a slog quicker please" SLOWER
    ("its crawling hurry up", ["speed_increase"]),
    ("it almost knocked the cup over back off", ["obj_distance_increase:cup"]),
    ("dont smash into the bowl keep your distance", ["obj_distance_increase:bowl"]),
    ("way too slow get a move on", ["speed_increase"]),
    ("so slow can you go faster", ["speed_increase"]),
    ("it skims the apple every time more space", ["obj_distance_increase:apple"]),
    ("too high bring it down abit", ["z_cart_decrease"]),
    ("whats going on its so slow", ["speed_increase"]),
    # stretched letters and slips
    ("mooooore to the left", ["y_cart_decrease"]),
    ("farrrther from the bowl", ["obj_distance_increase:bowl"]),
    ("a bit lowr", ["z_cart_decrease"]),
    ("nearr the cup", ["obj_distance_decrease:cup"]),
    ("slow dowwwn", ["speed_decrease"]),
    # a second list of our own, run once after the mechanisms above (33 of 40 at first run)
    ("dont rush past the bowl slow it down there", ["obj_speed_decrease:bowl"]),
    ("thats too far left bring it right a bit", ["y_cart_increase"]),
    ("its barely moving can we speed up", ["speed_increase"]),
    ("the cup is fine u can get closer", ["obj_distance_decrease:cup"]),
    ("it bumps the apple each time more distance pls", ["obj_distance_increase:apple"]),
    ("way too close to the bowl back away from it", ["obj_distance_increase:bowl"]),
    ("im bored it takes forever go faster", ["speed_increase"]),
    ("it crawls past the bowl quicker there", ["obj_speed_increase:bowl"]),
    ("the arm come too much close to the cup", ["obj_distance_increase:cup"]),
    ("i want that it go more far from the bowl", ["obj_distance_increase:bowl"]),
    ("too much up", ["z_cart_decrease"]),
    # an exclamation without its comma: "far out" read as further, the request moved AWAY
    ("far out its nearly there just a tad closer to the apple", ["obj_distance_decrease:apple"]),
    ("ugh its so slow", ["speed_increase"]),
    ("back to business slower please", ["speed_decrease"]),
    ("ignore that scratch never mind it just go lower", ["z_cart_decrease"]),
    # a third list of our own (34 of 40 at first run): "2" for "too" opening a line, digits in a word
    ("2 slow", ["speed_increase"]),
    ("2 high", ["z_cart_decrease"]),
    ("ok 2 close to the jug", ["obj_distance_increase:water jug"]),
    ("faster plz its taking 4ever", ["speed_increase"]),
    ("dont crash in2 the bowl", ["obj_distance_increase:bowl"]),
    ("u r going way 2 fast", ["speed_decrease"]),
    ("go up n slow down", ["z_cart_increase", "speed_decrease"]),
    ("yeah its good but can u go higher", ["z_cart_increase"]),
    # a fourth list of our own (25 of 30 at first run; main 25 of 30): "its perfect just a bit faster"
    # went SLOWER, "how slow it is" was cut before "it is"
    ("its perfect just a bit faster", ["speed_increase"]),
    ("looks great just a touch higher", ["z_cart_increase"]),
    ("i hate how slow it is make it quicker", ["speed_increase"]),
    ("its kind of jerky slow it down a bit", ["speed_decrease"]),
    ("the path dips too low near the bowl raise it", ["z_cart_increase"]),
])
def test_typed_as_in_a_chat(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want and not r.needs_clarification, (ids(r), r.reason, r.notes)


@pytest.mark.parametrize("line", [
    # safe lines that moved once typed: "youre right about that" moved right,
    # "slow down near the cup n the teapot" slowed near the cup (the teapot is absent)
    "youre right its fine",
    "shes right its totally fine as is",
    "right ok lets see",
    "right so lets try it",
    "right i see",  # moved right: "right" is "OK" before these only when typed without its comma
    "right got it",
    "its ok no need to change it",
    "thats perfect leave it",
    "ur doing great",
    "its not too fast",
    "cant tell if its too high",
    "the jug n the teapot are in the way",
    "after u get to the end go over to the bowl",
])
def test_safe_lines_typed_carelessly_do_not_move(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features or r.needs_clarification, (ids(r), r.notes)


def test_invariance_has_typing_rewordings_and_run_ons(tmp_path, capsys):
    import json

    from extract_chat.evaluation.invariance import main as invariance_main

    scene = {"objects": [{"name": "cup", "position": [0.4, 0.1, 0.1]}]}
    rows = [
        {"scene": scene, "utterance": "Go up a bit.", "expect": ["z_cart_increase"], "group": "everyday", "split": "tune"},
        {"scene": scene, "utterance": "Slow down, please.", "expect": ["speed_decrease"], "group": "everyday",
         "split": "tune"},
        {"scene": scene, "utterance": "It's too slow.", "expect": ["speed_increase"], "group": "everyday", "split": "tune"},
        {"scene": scene, "utterance": "Speed it up.", "expect": ["speed_increase"], "group": "everyday", "split": "tune"},
    ]
    path = tmp_path / "lines.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert invariance_main([str(path), "--json"]) == 0
    typing = json.loads(capsys.readouterr().out)["typing"]
    for name in ("typed", "no apostrophes", "pls", "run-on requests", "run-on complaint", "stretched vowel"):
        assert typing["by_rewording"][name]["n"] >= 1, name
    assert typing["kept"] == typing["reworded"], typing["failures"]


@pytest.mark.parametrize(("typed", "yes", "no"), [
    ("ya", True, False), ("k", True, False), ("yesss", True, False), ("ya pls", True, False),
    ("ok thx", True, False), ("yupp", True, False),
    ("nah", False, True), ("nooo", False, True), ("naw thx", False, True),
    ("2", False, False), ("the other one", False, False),
])
def test_answers_typed_as_in_a_chat(typed, yes, no):
    from extract_chat.language.answers import is_cancel, is_no, is_yes

    assert (is_yes(typed), is_no(typed)) == (yes, no)
    assert is_cancel("nvm")


@pytest.mark.parametrize("answer", ["ya", "yesss", "k pls"])
def test_a_chat_yes_to_did_you_mean_applies_the_offer(new_session, answer):
    # (safety8: "cpu" is now the cup; a real word one slip from a name, "bowel", still asks before a move towards it)
    session = new_session("demo.json")
    reply = session.handle("get a bit closer to the bowel")
    assert reply.kind == "question" and "Did you mean the bowl?" in reply.text
    done = session.handle(answer)
    assert done.kind == "applied" and [f["id"] for f in done.turn["features"]] == ["obj_distance_decrease:bowl"]
