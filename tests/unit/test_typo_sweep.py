"""Every one-slip typo of a direction word, in a plain request: never the other way, never another change.

Why: issue 14 asks for tolerance of misspelt direction words without turning them into others. Round 19 swept every
slip a hand makes on fifteen direction words (two letters swapped, one left out, one doubled, one key's neighbour
struck: 673 lines) in plain requests. On main one went wrong: "lsower please" was read as "lower" (the first letter
kept), though it is as near "slower" (the first two letters swapped); two readings of two axes now ask. The sweep stays
as a test over the real model: a slip that is read as another change fails it; a few may ask ("let", "loser" are words).
"""

from __future__ import annotations

from tests.conftest import sweep_verdict

KEYBOARD = ("qwertyuiop", "asdfghjkl", "zxcvbnm")
WORDS = {"higher": ("go {} please", "z_cart_increase"), "lower": ("a bit {} please", "z_cart_decrease"),
         "left": ("move it {} a bit", "y_cart_decrease"), "right": ("move it {} a bit", "y_cart_increase"),
         "faster": ("{} please", "speed_increase"), "slower": ("{} please", "speed_decrease"),
         "quicker": ("a bit {}", "speed_increase"), "closer": ("{} to the cup", "obj_distance_decrease:cup"),
         "further": ("{} from the cup", "obj_distance_increase:cup"), "forward": ("move it {} a bit", "x_cart_increase"),
         "backward": ("move it {} a bit", "x_cart_decrease"), "upwards": ("move it {} a bit", "z_cart_increase"),
         "downwards": ("move it {} a bit", "z_cart_decrease"),
         "nearer": ("get {} to the bowl", "obj_distance_decrease:bowl"),
         "away": ("move {} from the bowl", "obj_distance_increase:bowl")}


def _neighbours(c: str) -> set[str]:
    for r, row in enumerate(KEYBOARD):
        if c in row:
            i = row.index(c)
            return {KEYBOARD[rr][j] for rr in (r - 1, r, r + 1) if 0 <= rr < 3
                    for j in (i - 1, i, i + 1) if 0 <= j < len(KEYBOARD[rr])} - {c}
    return set()


def _slips(word: str) -> set[str]:
    out = {word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)}
    out |= {word[:i] + word[i + 1:] for i in range(1, len(word))}
    out |= {word[:i] + word[i] + word[i:] for i in range(len(word))}
    out |= {word[:i] + c + word[i + 1:] for i in range(1, len(word)) for c in _neighbours(word[i])}
    return out - {word}


def test_a_one_slip_typo_is_read_as_its_word_or_asked(matcher, demo):
    lines = [(frame.format(slip), expected) for word, (frame, expected) in WORDS.items() for slip in sorted(_slips(word))]
    results = matcher.match_many([line for line, _ in lines], demo)
    wrong, asked = sweep_verdict(lines, results)
    assert not wrong, wrong
    assert asked < len(lines) // 20, asked
