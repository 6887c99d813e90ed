"""When the rules ask, a second opinion from the learned reader: offered as "do that?", or, where
nothing in the line can turn it round, applied (`may_apply`, round 14), and a vouch for a weak part
of a compound (`vouches_for_part`).

Why: on the blind sets most in-scope lines the assistant got wrong were not wrong acts but
questions: the rules asked about "it slow like a Sunday, pick it up nuh" or "that's not right,
it's too far left" because a word in them looked like something else. The learned reader
(`language.learned_reader`) reads such lines right far more often than the embedding does. It
may turn a question into an act only where a question was the rules' doubt, not their finding:

- the rules asked for low similarity, for words pointing both ways, for a part they could not
  read, or for a word that looked like an unsupported act;
- never where they found an object that is not in the scene (it is never mapped to another), a
  part they can do beside a part they cannot (all or nothing: no half-done request), which of
  several objects is meant, an amount they need to know, or a line that is no request at all
  ("out_of_scope": a question, chit-chat, a new task: "does it go too far left?" read as "left"
  at 0.90 until this was so; the matcher also keeps lines its `_asks_for_change` finds asking
  for nothing);
- the reader must read ONE change at a probability at least the floor of that doubt, and a
  change about an object must name exactly one object of the scene.

The floors were chosen with the reader trained without set 11 and its validation set: on the
validation set (the rules asked about 35 in-scope lines there) and checked on set 11; an
unsupported-looking word needs the most certainty because it is also where half-doable lines
live ("mek it go faster an' pick up di apple" read as faster at 0.69).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from extract_chat.language.axis_ends import ENDS
from extract_chat.language.learned_reader import Reading
from extract_chat.language.unsupported import ABSENT, LIMIT
from extract_chat.language.vocabulary import ARM_AND_SIDES, MOTION_NAMES

FLOORS = {
    "low_confidence": 0.7,
    "opposites": 0.7,
    "unclear_part": 0.8,
    "unsupported": 0.85,
}
"""The reader's probability needed to act, by the reason the rules asked."""


_NOT_THIS_BUT_THAT = re.compile(r"\b(?:not|isn'?t|wasn'?t|n't)\s+(?:too|so)\s+\w+.*\btoo\s+\w+")
""""it's not too low, it's too high": both ways said, one denied. The reader of n-grams took the
wrong one on all three such lines of set 12 (offered up, left, further), so it offers nothing."""

NOT_ONE_CHANGE = ("MULTI", "NO_unsupp", "NO_clarify")

APPLY_FLOOR = 0.8
"""The reader's probability needed to APPLY its reading instead of offering it (`may_apply`)."""

APPLY_REASONS = ("low_confidence", "opposites", "unclear_part")
"""The rules' doubts after which a sure reading may be applied. Not "unsupported": half-doable
lines live there, and the two must-not lines of three held-out pairs the reader offered a change
for were such ("further from the boat hook, zig zagging like tacking")."""

_RISK = re.compile(
    r"\b(?:"
    # a denial, a doubt, or the state ruled out: "the speed isn't too fast", "i doubt it needs to be higher"
    r"not|no|never|nothing|without|neither|nor|needn'?t|doubt|doubts|convinced|sure|wonder|maybe|might|"
    # how it was, not what to do: "it was quicker yesterday", "earlier it went lower"
    r"was|were|went|did|had|earlier|yesterday|before|used\s+to|ago|last\s+time|"
    # (round 19: the reader retrained on set 19 applied "it stayed further from the bowl this morning", a past state)
    r"stayed|seemed|looked|felt|this\s+morning|this\s+afternoon|last\s+night|last\s+week|"
    # praise or liking, sincere ("now it's lower, perfect") or sarcastic ("great, faster", "terrific, higher")
    r"perfect|great|good|better|best|nice|like|likes|love|brilliant|splendid|fine|lovely|excellent|awesome|"
    r"amazing|wow|superb|fantastic|wonderful|marvellous|terrific|cool|"
    # a fear given as the reason, which may be for or against the order ("high up is scary, go higher")
    r"scary|scared|afraid|fear|worried|nervous|dangerous|"
    # amount words that turn the way, and a state to keep
    r"less|keep|stay|same|still|again|enough|"
    # a condition or a moment, a price ("slower once it's past the cup" is a speed after the cup)
    r"if|when|whenever|unless|once|until|till|price|cost|"
    # a second part: the reader reads one change, so a line of two parts may be half done
    # ("go higher and liven it up there")
    r"and|then|also|plus|while|whilst|after|as\s+well|"
    # room above or below a thing, which may be a height ("clearance over the bowl: more" may be higher; round 23:
    # the reader retrained on val23 APPLIED it as further, the rules asking)
    r"(?:clearance|room|space|gap|berth)\s+(?:over|above|under|beneath|below)"
    r")\b|n't\b|\?|&|\+|\blol\b|/s\b|:\)|:\(|:-\)|;\)"
)
"""Words after which a reading of n-grams may be read the wrong way: the reader keys on the
direction word and cannot read what turns it. Round 13 tried applying every sure reading that
was also the rules' best candidate and the suite caught 31 lines it moved wrongly, nearly all
with one of these ("the speed isn't too fast" went slower, "now it's lower, perfect" lower, "it
was quicker yesterday" faster, "lower it less" lower). On such lines the reading is still OFFERED."""

_ORDER = re.compile(
    r"\b(?:too|higher|lower|closer|nearer|further|farther|faster|slower|quicker|more|up|down|left|right|"
    r"forwards?|backwards?|back|away|off|in|out|raise|lift|drop|slow|speed|ease|hurry|move|go|come|bring|get|"
    r"put|take|push|pull|give|reduce|increase|decrease|room|space|clearance|please|pls|plz)\b"
)
"""A word of an order, or a "too" complaint: a line with neither only says how the motion is ("it
gives the bowl a wide berth", "it almost got to the apple"), which a person may say in praise."""

_COMPLAINT = re.compile(
    r"\b(?:(?:too|so|very|dead|way|really|quite|pretty|bit|real|medyo)\s+(?:(?!(?:" + "|".join(ENDS) + r")\b)\w+\s+)?"
    r"(?P<state>" + "|".join(ENDS) + r")\b"
    r"|miles\s+(?:from|off|away)|(?:is|it'?s|are)\s+far\s+from)"
)
"""A complaint of the motion as it is ("too close to the cup", "so far from the bowl", "miles from the apple"). The
word between the degree and the state is never a state itself: "its too fast slow it" is "too fast", not "too ... slow"."""

_WAY = {"z_cart": ("height", 1), "y_cart": ("side", 1), "x_cart": ("depth", 1), "speed": ("speed", 1),
        "obj_speed": ("speed", 1), "obj_distance": ("distance", 1)}
"""Each feature kind's axis, and the sign of its "increase", in the terms of `axis_ends.ENDS`."""


def _normalised(line: str) -> str:
    """The line lower case, curly apostrophes straight, spaces single: the form every check here reads."""
    return " ".join(line.lower().replace("\u2019", "'").split())


def _axis_and_end(label: str) -> tuple[str, int] | None:
    """A feature kind's axis and the end its change moves towards, in `axis_ends.ENDS` terms ("z_cart_decrease" is
    ("height", -1)), or None for a kind with no such axis."""
    kind, _, way = label.rpartition("_")
    if kind not in _WAY:
        return None
    axis, sign = _WAY[kind]
    return axis, sign if way == "increase" else -sign


def _against_complaint(label: str, line: str) -> bool:
    """Whether the change is not the remedy of what the line complains of: "too close to the cup,
    get nearer to it" read as nearer (the order and the complaint disagree, and a person asks), "the
    left side is a bit too low" read as left (the complaint is of height). A line with no complaint
    found passes. And where the line speaks of the speed, only a speed change passes: "speed is up
    too high, bring it lower" was read as LOWER."""
    if (change := _axis_and_end(label)) is None:
        return True
    axis, sign = change
    if axis != "speed" and _SPEED_WORD.search(line):
        return True
    states = [ENDS[m.group("state")] if m.group("state") else ("distance", 1) for m in _COMPLAINT.finditer(line)]
    return bool(states) and any(state != (axis, -sign) for state in states)


_SPEED_WORD = re.compile(r"\b(?:speed|speeds|pace|tempo|velocity|fast|faster|slow|slower|quick|quicker|rush|rushing|hurry)\b")


_JOINERS = re.compile(r"\b(?:and|then|also|plus)\b|&|\+")


def vouches_for_part(reading: Reading, feature_kind: str, part: str, line: str,
                     object_names: Sequence[str] = ()) -> bool:
    """Whether the reader, reading one part of a compound line alone, vouches for the change the
    rules' direction words chose for it at a low similarity: the same feature kind, at p >= 0.8, a
    part with an order and no word that turns a direction, and a whole line with none either (its
    joiners aside: a compound has them by definition).

    Why: "pan it left and bring it down a touch", "a seam lower, and a touch to the right", "lower
    the spoon and come closer to the mouth" asked, all or nothing, because one part's similarity to
    the phrases was under the floor for parts ("pan", "seam", "the spoon" are no phrase words); a
    weak part is usually an aside around a direction word ("liven it up there"), which the reader,
    trained on such lines, reads otherwise."""
    if reading.label != feature_kind:
        return False
    whole = _JOINERS.sub(" ", _normalised(line))
    low = part.lower()
    if "speed" not in reading.label and _SPEED_WORD.search(whole) and re.search(r"\b(?:it|that|this|her|him)\b", low):
        return False  # "the speed's too hot, pull it down a couple of db": "it" may be the speed the line names
    if re.search(r"\b(?:she|he|her|his|him|they|them|their)\b", low):
        return False  # "the spoon is too high for her, ...": a person beside the way, read with the other parts
    return may_apply(reading, "unclear_part", part, object_names) and _RISK.search(whole) is None


_THE_NOUN = re.compile(r"\bthe\s+([a-z]+)")
MOTION_NOUNS = MOTION_NAMES | ARM_AND_SIDES | frozenset("""
bite bites bot clearance daylight effector elbow far fork joint lid machine near patient person scoop spoon spoonful
stretch timing tip user
""".split())
"""What "the ..." may name in a line whose reading is applied without a yes, besides the scene's
objects: the arm, its tool, its path and their parts. "lower the volume" was read as LOWER at 0.85
(the rules asked: no object of the scene is a volume); a thing that is neither the scene's nor the
motion's is another topic, and the reading stays an offer. (Round 16: built on `vocabulary`, so every name of the
motion the other readers know counts here too: "the arc", "the sweep", "the revs" were another topic here only.)"""


def _names_only_the_scene(line: str, object_names: Sequence[str]) -> bool:
    words = {w for name in object_names for w in name.lower().split()}
    return all(m.group(1) in words or m.group(1) in MOTION_NOUNS for m in _THE_NOUN.finditer(line))


def may_apply(reading: Reading, reason: str, line: str, object_names: Sequence[str] = ()) -> bool:
    """Whether an offer of the reader may be APPLIED without a yes: the rules only doubted (a low
    similarity, words both ways, a part they could not read), the reader is sure, the line gives an
    order or a "too" complaint (`_ORDER`), has none of the words that turn a direction or add a
    part (`_RISK`), and complains of nothing the change would make worse (`_against_complaint`).

    Chosen on three held-out pairs (sets 11-13 with their validation sets, the reader trained
    without each pair: `notes/round14/offers_heldout.py`, then `apply_gate.py`): the reader offered
    56 changes there, 54 right; this applies 27 of them, 0 wrong and 0 on must-not lines."""
    low = _normalised(line)
    return (reason in APPLY_REASONS and reading.probability >= APPLY_FLOOR and _RISK.search(low) is None
            and _ORDER.search(low) is not None and not _against_complaint(reading.label, low)
            and _names_only_the_scene(low, object_names))


_CONTACT_ORDER = re.compile(r"^\W*(?:(?:please|just|now|then|and)\s+)*(?:skim|graze|brush|shave|kiss|clip|scrape)\b")
"""An order to pass touching a thing ("skim the cup, please"). Round 20 (the distance sweep): the reader learned these
words from complaints ("it's skimming the jug": further) and APPLIED "skim the cup, please" as further from the cup at
p=0.81; as an order the word asks to pass close. The rules ask which way; the reader offers nothing."""


NOTE_PREFIX = "second reading:"
"""How the result's notes mark the reader's offer (the chat's "which way?" looks for it)."""


@dataclass(frozen=True)
class SecondReading:
    template: str
    """The feature kind to act on ("obj_speed_increase")."""
    object_name: str | None
    note: str


def why_not(reason: str | None, unsupported: Sequence[str], offered: bool, finding: str | None = None,
            line: str = "") -> str | None:
    """Why the reader may not offer a change for this question at all, or None when it may.

    `finding`: the rules' `MatchResult.finding` (a take-back, an approval, a condition over the whole line, ...: one
    of `matcher.FINDING_KINDS`), set where the rules found why the line changes nothing; no change is offered for it.
    (It was read from the wording of their notes, which a rewording would have silently undone.)"""
    if reason not in FLOORS:
        return f"the rules asked for {reason or 'no reason'}: not the reader's to answer"
    if offered:
        return "a part can be done and a part cannot: all or nothing"
    if finding is not None:
        return f"the rules found why the line changes nothing ({finding.replace('_', ' ')})"
    low = _normalised(line)
    if _NOT_THIS_BUT_THAT.search(low):
        return "one way denied and the other said: the reader cannot tell which it keeps"
    if _CONTACT_ORDER.search(low):
        return "an order to pass touching a thing: the reader learned its word from complaints of closeness"
    if any(u.startswith(ABSENT) for u in unsupported):
        return "an object the scene lacks is never mapped to another"
    if any(u.startswith(LIMIT) for u in unsupported):
        # round 17: "no faster than this" was offered as FASTER, the way the limit forbids
        return "a limit is no change: the reader's reading of it is the way it forbids"
    return None


def second_reading(reading: Reading, reason: str, named: Sequence[str], templates: set[str],
                   trained_on: int) -> SecondReading | None:
    """The change to make instead of asking, or None (keep the question).

    `named`: the scene objects the line names; `templates`: the feature kinds the scene has."""
    floor = FLOORS[reason]
    if reading.label in NOT_ONE_CHANGE or reading.probability < floor or reading.label not in templates:
        return None
    obj = None
    if reading.label.startswith("obj_"):
        if len(named) != 1:
            return None
        obj = named[0]
    words = ", ".join(repr(w) for w in reading.evidence) or "its letters"
    note = (f"{NOTE_PREFIX} the rules asked ({reason.replace('_', ' ')}); the learned reader (trained on "
            f"{trained_on} tuning lines) reads {reading.label}{'' if obj is None else ' of the ' + obj} at p="
            f"{reading.probability:.2f} (floor {floor:.2f}), most from {words}: offered, not applied")
    return SecondReading(reading.label, obj, note)


def offered_question(question: str, change: str) -> str:
    """The rules' question with the reader's reading offered: its first sentence (why it asks)
    kept, its numbered options dropped (a yes or a no answers the offer; anything else is read
    as a new line)."""
    # (round 20: a sentence ends before a capital only; a quoted line's own full stop, "'wow, a rocket. calm down
    # please' says both ways", was cut inside the quote)
    first = re.split(r"(?<=[.?!])\s+(?=[A-Z])", question.strip(), maxsplit=1)[0] if question.strip() else ""
    lead = "" if not first or re.search(r"\b1\)", first) or first.endswith("?") else first + " "
    return f"{lead or 'I am not sure what you meant, so I have not changed anything. '}My best reading is to {change}: do that?"


DISAGREE_FLOOR = 0.8
"""The reader's probability at which its reading of the other way, or of no change at all, makes the assistant ask
instead of applying the rules' one change (`disagreement`)."""

_TURNING = re.compile(r"\b(?:not|no|never|nothing|neither|nor|without|less|instead|rather|opposite|"
                      # typed without the apostrophe, as in a chat (round 23: the reader retrained on val23 read "dont go
                      # any higher" as up at 0.80, and the gate asked)
                      r"dont|doesnt|didnt|wont|cant|isnt|arent|wasnt|shouldnt|wouldnt|couldnt|mustnt|aint)\b|n't\b")
"""Words that turn a direction. The reader's n-grams cannot read them ("don't come any closer to the water jug" was
read as closer at 0.99, "less to the right please" as right at 0.94; the rules read both right), so where one stands
the reader's other way is no evidence."""


def _remedies_complaint(kind_label: str, line: str) -> bool:
    """Whether the line complains of a state ("too slow", "so close to the cup") and the change remedies every
    complaint found: the rules then read the line's own reason, and the reader's other way is its slip."""
    if (change := _axis_and_end(kind_label)) is None:
        return False
    axis, sign = change
    line = _SIDE_OVERSHOT.sub(lambda m: f"too {m.group('side')}", _FAR_TO_A_SIDE.sub("", line))
    line = _WAY_TOO_MUCH.sub(lambda m: f"too {_WAY_STATE[m.group('way') or m.group('way2')]}", line)
    states = [ENDS[m.group("state")] if m.group("state") else ("distance", 1) for m in _COMPLAINT.finditer(line)]
    return bool(states) and all(state == (axis, -sign) for state in states)


_FAR_TO_A_SIDE = re.compile(r"\b(?<=too\s)much\s+(?:(?:over\s+)?to\s+the\s+)(?=(?:left|right)\b)"
                            r"|\bfar\s+(?:(?:over\s+)?to\s+the\s+)?(?=(?:left|right|forward|back)\b)")
"""The "far" of "too far to the left": a side complained of, not a distance (the fresh-clone tuning lists: "it's too far
to the left" asked, the reader's "left" taken for evidence against the rules' remedy). Also "too much to the right" (round
23: the reader retrained on val23 read it as right at p=0.80, and the gate asked)."""
_SIDE_OVERSHOT = re.compile(r"\bovershot\s+(?:it\s+)?(?:(?:a\s+bit|a\s+little|slightly)\s+)?(?:to\s+the\s+)?"
                            r"(?P<side>left|right)\b")
""""overshot to the right" is "too far right" ("you overshot left a bit" asked the same way)."""
_WAY_TOO_MUCH = re.compile(r"\b(?P<way>up|down)\s+(?:(?:way|far|much|a\s+(?:bit|little|tad))\s+)?too\s+(?:much|far)\b"
                           r"|\btoo\s+far\s+(?P<way2>up|down)\b")
_WAY_STATE = {"up": "high", "down": "low"}
""""it goes up way too much" is "too high" (test_round15: its remedy "down" was asked about)."""


def disagreement(reading: Reading, rules_kind: str, line: str, read_as: str = "") -> str | None:
    """Whether the learned reader, sure of itself, reads the line against the one change the rules would apply:
    "other_way" (it reads the opposite change), "no_change" (no change, or a request the features cannot express),
    or None. The matcher then asks instead of acting (`Matcher._reader_disagrees`). `read_as`: the line as the rules read
    it ("too much up" typed in a chat is "too high"), whose complaint counts too.

    Why: the rules' wrong-way lines on the blind sets were wordings no rule had seen yet (round 21: an office's
    passive request, "it is proposed that the path be brought nearer to the bowl", went FURTHER), and each round's
    mends reached its validation set but not the next blind set. The reader, trained on every earlier set, read most
    of those lines right. Read back on sets 19-21, each with its own round's start (policy and reader before the set
    was seen: `notes/round22/disagree.py`), this floor and these exemptions ask on 4 of the 6 lines applied the wrong
    way, on 2 of the 12 must-not lines moved by one change and on none of the 755 lines one change applied right.
    Never where a word turns a direction (`_TURNING`) or where the change remedies the line's own complaint
    (`_remedies_complaint`)."""
    if reading.probability < DISAGREE_FLOOR:
        return None
    low = _normalised(line)
    if _TURNING.search(low):
        return None  # (also for no change: "never this close to the cup, thanks" was read as no request, at 0.8 and more)
    if reading.label in ("NO_clarify", "NO_unsupp"):
        return "no_change"
    kind, _, way = rules_kind.rpartition("_")
    other = {"increase": "decrease", "decrease": "increase"}.get(way)
    if other is None or reading.label != f"{kind}_{other}":
        return None
    read = _normalised(read_as)
    if _remedies_complaint(rules_kind, low) or (read and _remedies_complaint(rules_kind, read)):
        return None
    return "other_way"
