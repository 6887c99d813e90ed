"""Plain requests inside the words people put round them: never the other way, never another change.

Why: round 18 swept openers ("so", "wait", "like", "right,") and closings ("yeah", "asap", "as well", "then") round
eighteen plain requests and found "so lower it" going UP (read as "so low it ..."), "more to the right now" read as
"right now" (at once), "move it back then" as "back then" (a time), and "closer to the cup yeah" refused for an
absent "cup yeah". The sweep stays as a test over the real model: a frame that flips or replaces a plain request
fails it. Asking is allowed (some frames are ambiguous: "right, faster" may be "right" the side).
"""

from __future__ import annotations

from tests.conftest import sweep_verdict

OPENERS = ("", "so ", "ok so ", "and so ", "well ", "right so ", "then ", "now ", "alright ", "yeah ", "hmm ", "um ",
           "like ", "also ", "just ", "please ", "can you ", "could you ", "maybe ", "i think ", "so yeah ", "ok then ",
           "and then ", "but ", "oh and ", "hey ", "wait ", "actually ", "honestly ", "mate ", "right, ", "so, ", "ok, ",
           "no, ", "sorry, ", "well, ")
CLOSINGS = (" then", " now", " please", " thanks", " mate", " ok", " yeah", " innit", " eh", " though", " too",
            " again", " as well", " already", " then please", ", cheers", ", right?", " lol", " pls", " asap", " quickly",
            " if you can", " if possible", " for me")
REQUESTS = {
    "lower it": "z_cart_decrease", "go higher": "z_cart_increase", "go left": "y_cart_decrease",
    "go right a bit": "y_cart_increase", "faster": "speed_increase", "slower please": "speed_decrease",
    "closer to the cup": "obj_distance_decrease:cup", "further from the bowl": "obj_distance_increase:bowl",
    "move it back": "x_cart_decrease", "forward a bit": "x_cart_increase", "raise it": "z_cart_increase",
    "drop it a bit": "z_cart_decrease", "speed up": "speed_increase", "slow down": "speed_decrease",
    "lift it up": "z_cart_increase", "bring it down": "z_cart_decrease", "a little lower": "z_cart_decrease",
    "more to the right": "y_cart_increase",
}


def _lines() -> list[tuple[str, str]]:
    return ([(o + r, e) for o in OPENERS for r, e in REQUESTS.items()]
            + [(r + c, e) for r, e in REQUESTS.items() for c in CLOSINGS])


def test_a_frame_round_a_plain_request_never_flips_or_replaces_it(matcher, demo):
    lines = _lines()
    results = matcher.match_many([line for line, _ in lines], demo)
    wrong, asked = sweep_verdict(lines, results)
    assert not wrong, wrong
    assert asked < len(lines) // 20, asked   # a frame that makes every line ask is no fix either
