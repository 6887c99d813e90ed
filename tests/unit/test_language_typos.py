"""Typos (issue 14): misspelt direction words and object names are read as meant, with
RapidFuzz; real words near a direction word stay themselves."""

from __future__ import annotations

import pytest

from extract_chat.language.polarity import SINGLE_WORDS, read_polarity
from extract_chat.language.typos import NEAR_MISS_WORDS, correct_typos, is_real_word

KITCHEN = ["cup", "bowl", "water jug", "apple"]


@pytest.mark.parametrize("typed, meant", [
    ("go hihger", "go higher"), ("a bit lowr", "a bit lower"), ("move to the rigth", "move to the right"),
    ("to the lfet", "to the left"), ("go fowrard", "go forward"), ("slwoer please", "slower please"),
    ("stay awya from the cup", "stay away from the cup"), ("go uup", "go up"),
    ("keep away from the bwol", "keep away from the bowl"), ("closer to the aplpe", "closer to the apple"),
    ("further from the watr jug", "further from the water jug"),
])
def test_one_slip_is_read_as_meant(typed, meant):
    fixed, fixes = correct_typos(typed, KITCHEN)
    assert fixed == meant
    assert fixes and all(f.typed != f.meant for f in fixes)


NEAR_MISSES = sorted(NEAR_MISS_WORDS)


@pytest.mark.parametrize("word", NEAR_MISSES)
def test_near_miss_real_words_stay_themselves(word):
    """"lift" is not "left", "light" is not "right", "slot" is not "slow"."""
    assert is_real_word(word)
    fixed, fixes = correct_typos(f"the {word} please", KITCHEN)
    assert fixed == f"the {word} please" and not fixes


@pytest.mark.parametrize("line, not_axis", [
    ("lift it a bit", "lateral"), ("the light is off", "lateral"), ("slot it in", "speed"),
    ("the flower is pretty", "vertical"), ("a vast space", "speed"), ("the loft is cold", "lateral"),
    ("mow the lawn", "vertical"), ("lol", "vertical"), ("the hack worked", "depth"),
])
def test_near_misses_never_become_direction_words(line, not_axis):
    fixed, _ = correct_typos(line, KITCHEN)
    assert not_axis not in read_polarity(fixed, KITCHEN)


def test_a_word_of_the_vocabulary_is_never_changed():
    """The guard is the model's own vocabulary: "rite", "hire" and "father" are words."""
    for word in ("rite", "hire", "father", "closet", "might", "slight"):
        assert correct_typos(f"go {word}", KITCHEN)[0] == f"go {word}"


@pytest.mark.parametrize("word, meaning", sorted(SINGLE_WORDS.items()))
def test_every_typo_target_reads_as_its_meaning(word, meaning):
    """The targets typos correct towards are read by the lexicon as they are listed."""
    axis, side = meaning
    text = f"go {word} from the cup" if axis == "distance" else f"go {word}"
    if word == "speed":
        text = "speed up"
    ev = read_polarity(text, ["cup"])
    assert axis in ev and ev[axis].sign == side, (word, ev)
