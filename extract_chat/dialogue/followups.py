"""Reading a line against the conversation: follow-ups, undo in words, acknowledgements.

People talk to the assistant as to a person: after "go up" they say "more", "too much",
"the other way", "same for the bowl", "no, left", "undo that", "thanks". None of these
means anything alone, and read as a fresh correction they are refused or, worse,
applied as some unrelated feature ("too much" scored highest on "move slower"). So
before a line is matched it is read here, against the change currently in effect.

How: each kind of follow-up is a *cue* (a short phrase: "more", "too much", "opposite",
"same for") and a small vocabulary of words that may stand around it ("a bit", "please",
"no", "that"). A line is a follow-up only when a cue is present and every other word
belongs to that vocabulary, so "more to the left" or "go further away from the bowl"
(which carry their own meaning) fall through to the matcher untouched. Intensity and
amounts come from `language.intensity.parse_modifiers`, never parsed here, and an amount
is read for the feature it goes to and the scene's units the way the matcher reads a
fresh line (`resolve_amount`): "another 2 cm", "0.05 more" on a LaTTe file, "2 more"
asks "2 what?" on a metric scene, "2 cm less" takes 2 cm back, "no, 4 cm" sets the amount
of the change in effect, "another 20%" repeats a speed change, "the other way, 3 cm"; after
a minimum distance a length is about the target ("5 cm more": at least 5 cm more). A repeat
without an amount repeats the amount of the change ("again" after "go up 3 cm" is 3 cm more,
"a bit more" half of it); fillers stand around an amount ("another 2 cm of that", "do that
again but 1 cm", "same thing, 2 cm"); "double that" replaces the change by twice it, "half
as much again" adds half on top; "less, only 1 cm" sets the amount; "reverse it, 2 cm" is the
other way; "that's the wrong way: left 3 cm" replaces the change. A line whose amount no
follow-up can use ("make it take 5 seconds less") is not one: it goes to the matcher,
which asks about it, rather than being read as "less" with the amount dropped.

A replacement ("no, I meant sideways") whose new words need a question asks it, and
the answer replaces the change in effect instead of going on top (`Clarify.replaces`).

Also here: lines that name a change but no direction ("adjust it", "change the distance
to the bowl", "the apple") and lines that name a direction of distance but no object
("move closer"): the session asks which way / which object instead of guessing.

Everything is pure: the session owns the history and turns a `Resolution` into a move.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from extract_chat.dialogue.way_words import WAY_WORDS, names_change
from extract_chat.features.model import Feature
from extract_chat.language.discourse import strip_discourse
from extract_chat.language.hawaii_pidgin import read_hawaii_pidgin
from extract_chat.language.intensity import (
    W_SMALL,
    length_unit,
    parse_modifiers,
    reword_amount_on_a_quantity,
    reword_clause_hedges,
    reword_clearance,
    reword_heard_numbers,
    with_unit,
)
from extract_chat.language.matcher import FeatureMatch, MatchResult, resolve_amount
from extract_chat.language.particles import drop_particles
from extract_chat.language.patterns import compiled
from extract_chat.language.polarity import (
    DISTANCE,
    LATERAL,
    SPEED,
    VERTICAL,
    mask_objects,
    named_objects,
    read_polarity,
)
from extract_chat.language.questions import describe
from extract_chat.language.unsupported import absent_objects

TAKE_BACK_FACTOR = 0.5
"""A take-back ("too much") reapplies the last change at this fraction of its weight."""


@dataclass(frozen=True)
class Change:
    """What the history entry at the cursor did, and which turn did it."""

    turn_index: int
    utterance: str
    matches: tuple[FeatureMatch, ...]


@dataclass(frozen=True)
class Resolution:
    """What a line means in context.

    action: apply (on top of the current trajectory) | replace (instead of the last
    change: one history entry) | undo | redo | reset | ack | nothing (a follow-up with
    no change to refer to, or one whose amount cannot be done: `explanation` says why)
    | ask_amount (its amount needs a unit or cannot be used as said: `explanation` is
    the question, `reason` the matcher's "amount_unit" / "amount") | ask (a replacement
    whose new words need a question: the match asks it, the answer replaces the change)
    | ask_way | ask_object."""

    action: str
    category: str
    matches: tuple[FeatureMatch, ...] = ()
    resolved_from: int | None = None
    explanation: str = ""
    options: tuple[Feature, ...] = ()
    reason: str = ""


_FILLER = {"please", "pls", "plz", "ok", "okay", "so", "um", "uh", "hmm", "well", "just", "now", "then", "oh", "ah",
           "yeah",
           # interjections before a follow-up: "woah too much" asked slower / faster / back
           "woah", "whoa", "wow", "oops", "yikes", "oof", "jeez", "gosh", "erm", "er", "hm", "eek", "argh",
           # round 9: "and 1 cm less room" (asked which object), "whoah too far, 2 cm back the other way"
           "and", "whoah"}
_INTENSITY_WORDS = {"a", "bit", "little", "tiny", "wee", "tad", "touch", "slightly", "lot", "much", "way", "lots",
                    "very", "really", "somewhat", "some", "far", "bunch", "smidge", "notch", "hair",
                    # typed as in a chat: "lil more", "abit less"
                    "lil", "abit", "lttle"}


def without_surrounding_words(text: str) -> str:
    """The line without the words around its request: "hey, more", "the other way, thanks"
    (`strip_discourse`), "one more centimetre lah" (`drop_particles`), "brah, anodda 1 cm" (`hawaii_pidgin`, round
    19). One place for both readers of a follow-up (`normalise`, `_followup_and_more`), which had each spelt it out."""
    return strip_discourse(drop_particles(read_hawaii_pidgin(text)[0])[0])[0]


def normalise(text: str) -> str:
    """Lower case without punctuation; a point or comma inside a number stays ("0.05 more").
    The words around the line go first (`without_surrounding_words`), and "nah" / "nope" are "no"."""
    text = reword_clause_hedges(without_surrounding_words(text).lower().replace("\u2019", "'"))
    text = re.sub(r"^\s*(?:nah|nope|naw|nay)\b", "no", text)
    # praise before a follow-up: "good, a bit more", "perfect, now the other way" (praise alone is an ack)
    text = re.sub(r"^\s*(?:(?:good|great|perfect|nice|lovely|cool|brilliant|excellent|awesome|better|sweet)\s*[,.!]+\s*)+"
                  r"(?=[a-z])", "", text)
    # "can you do it again?", "could you undo that please": the request inside the question
    text = re.sub(r"^\s*(?:(?:can|could|would|will)\s+(?:you|u)|(?:can|could)\s+we)\s+(?:please\s+|pls\s+)?", "", text)
    text = re.sub(r"(?!(?<=\d)[.,](?=\d))[,.!?;:()\"]+", " ", text)
    return " ".join(text.split())


def _words(text: str) -> list[str]:
    return text.split()


def _only(text: str, allowed: set[str]) -> bool:
    return all(w in allowed or w in _FILLER for w in _words(text))


def _without_amount(text: str) -> str:
    """The text without the length or number parse_modifiers found ("5 cm more" -> "more")."""
    for words in parse_modifiers(text).words:
        m = parse_modifiers(words)
        if m.amount_m is not None or m.number is not None:
            text = text.replace(normalise(words), " ")
    return " ".join(text.split())


def _without_modifiers(text: str) -> str:
    """The text without any amount or intensity words ("loads more" -> "more"), for
    checking what else a line says; the cue itself is looked for before this."""
    for words in parse_modifiers(text).words:
        text = text.replace(normalise(words), " ")
    return " ".join(text.split())


# --- undo, redo, reset in words ------------------------------------------------------

_THAT = r"(?:\s+(?:that|it|this|the\s+last(?:\s+(?:change|one|step|move|bit))?|my\s+last(?:\s+change)?|last\s+change))?"
_RESET = re.compile(
    r"^(?:(?:let's|let\s+us|can\s+we|we)\s+)?(?:start|begin)(?:\s+(?:it|all))?\s+(?:over|again|afresh|from\s+scratch"
    r"|from\s+the\s+(?:start|beginning))$"
    r"|^(?:reset|restart)(?:\s+(?:it|that|everything|all|the\s+(?:path|motion|trajectory)))?$"
    r"|^(?:(?:go|get|take\s+it|put\s+it|bring\s+it)\s+)?back\s+to\s+(?:the\s+)?(?:original|start|beginning|initial)"
    r"(?:\s+(?:path|motion|trajectory|one|version))?$"
    r"|^(?:restore|use)\s+the\s+original(?:\s+(?:path|motion|trajectory|one))?$"
    r"|^(?:from\s+scratch|undo\s+(?:everything|all(?:\s+of\s+it|\s+changes)?)|scrap\s+(?:everything|it\s+all|all\s+of\s+it))$"
)
_UNDO = re.compile(
    rf"^(?:undo|revert|scrap|remove|drop|delete|cancel){_THAT}$"
    r"|^take\s+(?:that|it|this)(?:\s+one)?\s+back$"
    r"|^(?:forget|ignore)\s+(?:that|the\s+last(?:\s+(?:one|change))?)$"
    r"|^(?:scratch|strike)\s+that(?:\s+(?:one|last\s+one))?$"
    # "put it back how it was", "back to the way it was before", "make it like it was": the change in effect
    # undone (with several changes, the last one: the reply says which, and undo again goes further)
    r"|^(?:(?:go|put\s+it|set\s+it|change\s+it|take\s+it|bring\s+it|make\s+it|turn\s+it)\s+)?back\s+(?:to\s+)?"
    r"(?:how|the\s+way|like|as|what)\s+(?:it|that)\s+was(?:\s+before)?$"
    r"|^(?:(?:make|put|set|leave)\s+(?:it|that)\s+)?(?:like|as|the\s+way|how)\s+(?:it|that)\s+was(?:\s+before)?$"
    r"|^(?:(?:go|put\s+it|set\s+it)\s+)?back\s+to\s+(?:before|the\s+(?:last|previous)\s+(?:one|version|path))$"
)
_NEVER_MIND = re.compile(r"^(?:never\s*mind|forget\s+it|no\s+worries|don'?t\s+worry(?:\s+about\s+it)?|"
                         r"leave\s+it(?:\s+(?:like\s+that|as\s+it\s+is))?|it'?s\s+fine\s+as\s+it\s+is)(?:\s+then)?$")
"""Nothing to do, said as dropping a thought: no move (they were refused as "not something I
can do"); `undo` is the way to take a change back."""
_REDO = re.compile(rf"^(?:redo|re-?apply|re-?do){_THAT}$|^(?:bring|put)\s+(?:that|it)\s+back\s+again$")


def history_word(text: str) -> str | None:
    """"undo" | "redo" | "reset" for a line that asks for one in words; None otherwise.

    "go back" is not here: it is a phrase of moving back."""
    core = " ".join(w for w in _words(normalise(text)) if w not in _FILLER)
    if _RESET.match(core):
        return "reset"
    if _UNDO.match(core):
        return "undo"
    if _REDO.match(core):
        return "redo"
    return None


# --- acknowledgements ---------------------------------------------------------------

_ACK_CORE = {"thanks", "thank", "thx", "thnx", "thanx", "ty", "tysm", "cheers", "ta", "perfect", "great", "good", "nice", "lovely", "fine", "excellent",
             # "ok thats plenty", "thanks that fixed it", "that did the trick", "sorted" were refused
             "plenty", "fixed", "sorted", "solved", "trick", "ideal", "magic",
             "cool", "brilliant", "awesome", "wonderful", "exactly", "enough", "better", "works", "worked", "done",
             "ok", "okay", "alright", "yes", "yep", "spot", "super", "fantastic", "sweet", "neat", "right",
             # typed as in a chat: "ya", "k thx", "kk", "yup", "ta very much"
             "ya", "yah", "yeah", "yup", "yh", "k", "kk", "okey", "thnks", "thankyou", "tq", "gr8", "gd", "gud"}
_ACK_WORDS = _ACK_CORE | {"that", "that's", "thats", "it", "is", "it's", "its", "looks", "look", "you", "very", "much", "so",
                          "all", "really", "pretty", "quite", "that'll", "do", "will", "the", "one", "on", "like",
                          "this", "wow", "now", "job", "a", "lot", "just", "what", "i", "wanted", "want", "for",
                          "be", "fine", "way", "seems", "seem", "well", "thx", "ty", "there", "go", "nailed",
                          "did", "has", "got", "problem", "issue"}
_ACK_RIGHT = re.compile(r"\b(?:looks|look|that's|thats|that\s+is|all|seems|it's|just)\s+right\b"
                        r"|^(?:that's|thats|that\s+is)\s+it$|\bspot\s+on\b|\bthere\s+you\s+go\b|\bnailed\s+it\b")


_STOP_THERE = re.compile(r"^(?:(?:ok|okay|k|yes|yeah|ya|good|great|perfect|right|nice|fine)\s+)*(?:you\s+can\s+)?"
                         r"stop\s+(?:it\s+|right\s+)?(?:there|here|now)(?:\s+(?:thanks|thank\s+you|thx|ty|please|pls|"
                         r"that'?s\s+(?:good|enough|fine|it)))*$")
"""After a change: "ok stop there", "stop there thanks": no more of it (refused as a pause of the motion)."""

_KEEP_IT_UP = re.compile(r"^(?:(?:great|good|nice|ok|okay)\W+)*keep\s+(?:it|that)\s+up(?:\W+(?:the\s+good\s+work|great|good|"
                         r"nice|thanks))*\W*$|^keep\s+up\s+the\s+good\s+work\W*$")
"""Praise, not a height: "keep it up" after "go up" moved the arm up again."""


_ENOUGH_ACK = re.compile(r"^(?:(?:ok|okay|k|yes|yeah|ya|yep|good|great|right|hmm+|alright)\s+)*"
                         r"(?:(?:that'?s|thats|that\s+is|it'?s|its|it\s+is)\s+)?(?:(?:close|near|far|high|low|fast|quick|"
                         r"slow|good|big|small|much)\s+)?enough(?:\s+(?:now|then|thanks|thank\s+you|thx|ty|cheers|for\s+now))*$")
""""that's close enough", "far enough now", "ok good enough": stop there (it was refused as out of
scope). A line with "not" never matches: "not close enough" is more of the change."""


_LEAVE_IT = re.compile(
    r"^(?:(?:ok|okay|k|yes|yeah|ya|good|great|perfect|nice|fine|lovely|right|thanks|brilliant|cool|alright)\s+)*"
    r"(?:(?:you\s+can\s+|just\s+|please\s+)?stop\s+(?:there\s+|now\s+)?)?(?:(?:you\s+can\s+|just\s+|please\s+)?"
    r"(?:leave|keep)\s+(?:it|that|this)\s+(?:there|here|like\s+(?:that|this)|as\s+it\s+is|as\s+is|at\s+that|where\s+it\s+is)"
    r"|(?:that'?s|thats|that\s+is|it'?s|its|it\s+is)\s+(?:close|near|far|high|low|fast|quick|slow|good|big|small)\s+enough)"
    r"(?:\s+(?:now|then|thanks|thank\s+you|thx|ty|cheers|please|pls))*$")
""""perfect leave it there", "stop thats close enough", "keep it like that": the motion stays as it
is. "leave it there" was refused as putting an object down, "stop thats close enough" asked which
object to get closer to."""


def is_acknowledgement(text: str) -> bool:
    """"thanks", "perfect", "that's good", "looks right", "that's enough": nothing to do.

    "right" alone is a direction (it answers "left or right?"), so it only counts after
    "looks"/"that's"/"all"."""
    norm = normalise(text)
    words = _words(norm)
    if _KEEP_IT_UP.match(norm) or _STOP_THERE.match(norm) or _ENOUGH_ACK.match(norm) or _LEAVE_IT.match(norm):
        return True
    if not words or not _only(norm, _ACK_WORDS):
        return False
    core = [w for w in words if w in _ACK_CORE and w != "right"]
    return bool(core) or bool(_ACK_RIGHT.search(norm))


# --- follow-ups of the last change ------------------------------------------------------

_REPEAT_CUE = re.compile(
    r"\b(?:more|again|keep\s+(?:it\s+|on\s+)?going|carry\s+on|continue|further\s+still|farther\s+still|even\s+further|"
    r"even\s+farther|once\s+more|one\s+more\s+time|another\s+(?:one|time|bit)|same\s+again|repeat|same\s+thing|"
    r"the\s+same|another)\b")
_REPEAT_WORDS = _INTENSITY_WORDS | {
                                    # a yes before the repeat: "yep same again, that amount" was out of scope
                                    "yes", "yep", "yup", "yeah", "ya", "yea", "sure",
                                    "more", "again", "keep", "going", "carry", "on", "continue", "further", "farther",
                                    "still", "even", "once", "one", "time", "another", "same", "do", "it", "that",
                                    "the", "repeat", "and", "yet", "go", "please", "this", "thing", "times", "extra",
                                    "an", "additional", "by", "move", "push", "take",
                                    # "more from it" after "keep away from the bowl" (a named object is a swap)
                                    "from",
                                    # fillers around an amount: "another 2 cm of that", "do that again but 1 cm",
                                    # "again, only 1 cm this time", "repeat it with 3 cm", "1 cm more on top"
                                    "of", "but", "with", "only", "top", "amount", "distance", "as", "before", "plus",
                                    "give", "now", "last", "final", "too",
                                    # the way of the change in effect: "one more inch that way", "2 cm more in the
                                    # same direction" (asked right / faster / slower)
                                    "way", "direction", "in",
                                    # the place of the change in effect: "even more there" after "slow down
                                    # around the apple" was refused
                                    "there", "here",
                                    # a hedge flips nothing: "maybe a bit more" was refused (normalise says
                                    # "about" for maybe / perhaps)
                                    "maybe", "perhaps", "possibly", "probably", "about"}

_TAKE_BACK_CUE = re.compile(
    r"\b(?:too\s+(?:much|far|many|big|strong|hard)|less|not\s+(?:quite\s+)?(?:that|so|as|this)\s+(?:much|far)|"
    r"ease\s+(?:off|up)|tone\s+it\s+down|dial\s+it\s+back|overd(?:id|one)|overshot|overshoot|halve|"
    r"half\s+(?:that|as\s+much|of\s+that)|take\s+(?:some|a\s+bit|a\s+little)(?:\s+of\s+it)?\s+back)\b")
_TAKE_BACK_WORDS = _INTENSITY_WORDS | {"too", "much", "far", "many", "big", "strong", "hard", "less", "not", "that", "so",
                                       "as", "this", "ease", "off", "up", "tone", "it", "down", "dial", "back",
                                       "overdid", "overdone", "overshot", "overshoot", "halve", "half", "of", "take",
                                       "that's", "thats", "was", "is", "it's", "i", "you", "went", "go", "gone",
                                       "moved", "maybe", "make", "try", "bit", "now", "change", "step",
                                       "no", "by", "the", "one", "need", "little", "than", "before", "quite",
                                       # "too far, knock a centimetre off that" (refused as touching)
                                       "knock", "shave", "trim"}
_MOVE_BACK = re.compile(r"\b(?:move|go|bring\s+it|take\s+it|come|put\s+it|step)\s+(?:it\s+)?back\b"
                        r"(?!\s+(?:up|down|left|right|in|out|over|off|away|towards?|to|closer|nearer|the\s+other))")
"""A verb of moving with "back" and no other way after it ("too much, move back 1 cm")."""
_OVERSHOOT = re.compile(r"\b(?:too\s+(?:much|far|big)|overd(?:id|one)|overshot|overshoot)\b")
"""A take-back that says the change went past where it should ("too far", "overshot"): a length with
it is how far back from where the path is now ("too far, 1 cm the other way", "too much, knock a
centimetre off that"), on top, by the opposite of the change."""

_PERCENT_MORE = re.compile(
    r"(?:(?:and|please|then|so|ok|okay|just|now|yet|go)\s+)*"
    r"(?P<lead>(?:(?:a\s+)?(?:bit|little|tad|touch|lot)\s+|even\s+|much\s+|way\s+|some\s+)?"
    r"(?P<way>more|faster|quicker|slower)(?:\s+(?:still|please|again|yet))*\s+)?"
    r"(?P<cue>another|a\s+further|an\s+extra|further|more|"
    r"again)?\s*(?:by\s+)?(?P<p>\d+(?:[.,]\d+)?)\s*(?:%|percent|per\s+cent)(?:\s+(?P<cue2>more|again|further|extra))?"
    r"(?:\s+(?:on\s+top(?:\s+of\s+(?:that|it))?|please|again|still|too|as\s+well|then))*")
"""A speed follow-up in per cent: "another 20%", "20% more", "a further 10 percent", and after words
of more of it ("bit more, another 25%", "slower still, another 10%": out of scope); a way word
there must agree with the change in effect ("faster, another 10%" after a slowdown is a fresh line)."""


_SET_LEAD = r"(?:no|nope|actually|make\s+(?:it|that|this)|rather|instead|just|only|sorry|i\s+meant|wait|oops|ok|so)"
_FACTOR_NUMBER = r"\d+(?:[.,]\d+)?|two|three|four|five|ten"
_SPEED_FOLLOW = re.compile(
    rf"^(?:(?P<set>(?:{_SET_LEAD}\s+)+)|(?P<more>(?:and\s+)?(?:another|a\s+further|again|then)\s+))?(?:by\s+)?"
    rf"(?:(?P<p>\d+(?:[.,]\d+)?)\s*(?:%|percent|per\s+cent)|x\s*(?P<a>{_FACTOR_NUMBER})|(?P<b>{_FACTOR_NUMBER})\s*(?:x|times)|"
    # round 18 (val18): "twice again" after "twice as fast" (refused as out of scope)
    r"(?P<b2>twice|thrice))"
    r"(?P<tail>(?:\s+(?:instead|rather|then|please|again|more|over|as\s+much))*)$")
"""A speed follow-up that sets or repeats a factor: "no, 10%", "make it 40% instead", "no,
three times", "another 1.5x", "x2 again". Per cent on its own and "another 20%" are
`_PERCENT_MORE`'s."""
_FACTOR_WORDS = {"two": 2.0, "three": 3.0, "four": 4.0, "five": 5.0, "ten": 10.0, "twice": 2.0, "thrice": 3.0}


def _speed_follow(norm: str, text: str, last: Change) -> Resolution | None:
    """`_SPEED_FOLLOW` after a change of speed only: the factor instead of the change (a set
    word: one history step) or on top ("another", "again"), the way the change went."""
    hit = _SPEED_FOLLOW.fullmatch(norm)
    if hit is None or not last.matches or any(m.feature.template.deformation != "speed" for m in last.matches):
        return None
    again = bool(hit.group("more")) or bool(re.search(r"\b(?:again|more|over)\b", hit.group("tail")))
    if not hit.group("set") and not again:
        return None
    if hit.group("p") is not None:
        if hit.group("set") is None:
            return None  # "another 20%": `_PERCENT_MORE`
        p = float(hit.group("p").replace(",", ".")) / 100
        factors = [1 + p if _speed_sign(m) > 0 else 1 - p for m in last.matches]
        words = f"{hit.group('p')}%"
    else:
        raw = (hit.group("a") or hit.group("b") or hit.group("b2")).replace(",", ".")
        n = _FACTOR_WORDS.get(raw) or float(raw)
        factors = [n if _speed_sign(m) > 0 else 1 / n for m in last.matches]
        words = f"x{n:g}"
    if any(f <= 0 for f in factors):
        return None
    matches = tuple(replace(m, factor=f, amount=None, min_distance=None, intensity=1.0, text=text, amount_words=words,
                            amount_note="") for m, f in zip(last.matches, factors, strict=True))
    if hit.group("set") and not hit.group("more"):
        return Resolution("replace", "re_amount", matches, last.turn_index,
                          f"{text!r} sets the amount: {_say(matches)} by {words} instead (turn {last.turn_index + 1})")
    return Resolution("apply", "repeat", matches, last.turn_index,
                      f"{text!r} repeats: {_say(matches)} by {words} (turn {last.turn_index + 1})")


def _speed_sign(m: FeatureMatch) -> int:
    return 1 if float(m.feature.template.params.get("sign", 1)) >= 0 else -1


_RE_AMOUNT_CUE = re.compile(r"\b(?:no|nope|actually|instead|rather|make\s+(?:it|that|this)|meant|mean|only|"
                            r"just|sorry|oops|wait|i\s+said|should\s+be|(?:would|will)\s+do|is\s+enough|"
                            r"is\s+plenty|suffices?|in\s+(?:total|all)|altogether|all\s+together|overall|a\s+total\s+of)\b")
_RE_AMOUNT_WORDS = {"no", "nope", "actually", "instead", "rather", "make", "it", "that", "this", "i", "meant", "mean",
                    "only", "just", "sorry", "oops", "wait", "please", "do", "try", "let's", "lets", "say", "by",
                    "of", "the", "a", "an", "then", "one", "change", "amount", "distance", "hmm", "well",
                    "said", "should", "be", "would", "will", "is", "enough", "plenty", "suffice", "suffices",
                    "have", "been", "it's", "its", "was", "in", "total", "all", "altogether", "together", "overall"}
"""A line that is an amount and these words only ("no, 4 cm", "make it 4 cm instead", "6 cm
in total": the change in effect by this amount, from where it started)."""
_SET_CUE = re.compile(r"\b(?:only|instead|rather|make\s+(?:it|that|this)|should\s+be|(?:would|will)\s+do|"
                     r"is\s+enough|is\s+plenty|suffices?)\b")
_SET_AFTER_LESS_WORDS = {"less", "too", "much", "far", "enough", "big", "is", "was", "that's", "thats", "it's",
                         "fewer", "smaller", "bit", "little", "way", "overdid", "overdone", "overshot"}
""""less, only 1 cm", "too much, only 3 cm", "that's too far, make it 2 cm": the amount is set
(the change by 1 cm instead), not taken back by it, when a set word ("only", "instead",
"make it") stands with the amount and the amount is not itself "1 cm less"."""

SMALL_REPEAT_FRACTION = 0.5
""""a bit more" after a change with an amount ("go up 3 cm"): this part of that amount again."""

_SCALE_CUE = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just|yes|only)\s+)*(?P<make>(?:make|do)\s+(?:it|that|this)\s+|do\s+|go\s+)?"
    r"(?P<k>double|twice|triple|three\s+times|half|(?P<frac>(?:a|one)\s+(?:third|quarter)|two\s+thirds)"
    r"|(?P<n>\d+(?:[.,]\d+)?)\s*(?:x|times)|x\s*(?P<n2>\d+(?:[.,]\d+)?))"
    r"(?P<what>\s+(?:of\s+)?(?:that|it|this|the\s+(?:amount|distance|change))|\s+as\s+much|\s+that\s+much|\s+as\s+far)?"
    r"(?:\s+(?:please|instead))?$"
    r"|^(?:(?:ok|okay|so|please|now|then|and|just)\s+)*cut\s+(?:it|that|this)\s+in\s+(?P<cut>half)$")
"""A change made k times as big ("double that", "twice as much", "make it half", "1.5 times
that", "cut it in half", "go twice as far"): the change in effect is replaced by k times it
(one history step)."""
_SCALE_K = {"double": 2.0, "twice": 2.0, "triple": 3.0, "three times": 3.0, "half": 0.5}
_FRACTION_K = {"a third": 1 / 3, "one third": 1 / 3, "a quarter": 0.25, "one quarter": 0.25, "two thirds": 2 / 3}
"""Fractions a change can be scaled by ("make it a third", "only a quarter of that")."""


def _scale_k(hit: re.Match, last: Change) -> float | None:
    """The k of a `_SCALE_CUE` line, or None when it is not one here: a number or "half"
    needs a "that" / "as much" or "make it" ("half" alone, "3 times" alone say too little),
    and "as far" only goes on a move or a step away ("twice as far" after "closer to the
    bowl" could mean further from it)."""
    if hit.group("cut"):
        return 0.5
    word = " ".join(hit.group("k").split())
    what = (hit.group("what") or "").strip()
    number = hit.group("n") or hit.group("n2")
    if (number or word == "half" or word in _FRACTION_K) and not (what or hit.group("make")):
        return None
    if what == "as far" and not all(_goes_on(m) for m in last.matches):
        return None
    k = float(number.replace(",", ".")) if number else _FRACTION_K.get(word) or _SCALE_K[word]
    return k if k > 0 else None
_BARE_PART = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|well|hmm)\s+)*(?P<k>half|(?:a|one)\s+(?:third|quarter)|two\s+thirds"
    r"|(?P<n>0?[.,]\d+)\s*(?:x|times))(?:\s+of)?\s+(?:that|this)(?:\s+much)?(?:\s+please)?$")
""""half that", "a third of that": a part of the change in effect, said without whether it
is on top ("half that again": 6 cm down after 4 cm) or instead of it ("make it half": 2 cm
down in all, so 2 cm back up). Our data authors read it both ways (set 4: on top; the
first dev set: instead), and the two readings move opposite ways, so it is asked about
(`_ask_part`); "make it half", "only half that", "half that again" say which."""
AMBIGUOUS_FOLLOWUP = "followup_amount_ambiguous"
"""The reason of a follow-up whose amount reads two ways (on top of the change in effect
or instead of it); the question says both and what to say for each."""


def _part_k(hit: re.Match) -> float | None:
    if hit.group("n"):
        k = float(hit.group("n").replace(",", "."))
        return k if 0 < k < 1 else None
    word = " ".join(hit.group("k").split())
    return 0.5 if word == "half" else _FRACTION_K[word]


def _part_words(k: float) -> str:
    return {0.5: "half", 0.25: "a quarter"}.get(k) or ("a third" if abs(k - 1 / 3) < 1e-9 else
                                                        "two thirds" if abs(k - 2 / 3) < 1e-9 else f"{k:g} times")


def _ask_part(text: str, last: Change, k: float) -> Resolution:
    """"half that": both readings, with what to say for each (see `_BARE_PART`): our own data
    authors read it both ways after a length (set 4: half again on top; the first dev set: the
    change made half as big), and the two move opposite ways from where the arm is, so it asks
    (round 12 tried "instead" and went back: when unsure, ask). A minimum distance is a target,
    so only "instead" reads: that one is applied. A change with no amount at all asks what
    half of it means."""
    on_top = _scale_change(text, last, k, on_top=True)
    instead = _scale_change(text, last, k, on_top=False)
    if on_top.action != "apply":
        return instead
    n, part = last.turn_index + 1, _part_words(k)
    cue = "half that again" if k == 0.5 else f"{part} of that again"
    if not any(m.amount is not None or m.factor is not None or m.min_distance is not None for m in last.matches):
        return Resolution("ask_amount", "scale", resolved_from=last.turn_index, reason=AMBIGUOUS_FOLLOWUP,
                          explanation=f"{text!r}: turn {n}'s change ({_say(last.matches)}) had no amount, so "
                                      f"{part} of it is not clear. Say how much (e.g. '2 cm'), or 'make it {part}' "
                                      f"for {part} of that change instead of it")
    return Resolution("ask_amount", "scale", resolved_from=last.turn_index, reason=AMBIGUOUS_FOLLOWUP,
                      explanation=f"{text!r} could mean {part} of turn {n}'s change again, on top of it "
                                  f"({_say_amounts(on_top.matches)} more), or turn {n}'s change made {part} as big "
                                  f"({_say_amounts(instead.matches)} instead of {_say_amounts(last.matches)}, which "
                                  f"takes part of it back). Say '{cue}' or 'make it {part}'")


_HALF_AGAIN = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just)\s+)*(?:(?P<k>half|(?:a|one)\s+(?:third|quarter)|two\s+thirds)\s+"
    r"(?:as\s+much\s+|that\s+|of\s+that\s+)?(?:again|more)|another\s+(?P<k2>half|third|quarter)(?:\s+of\s+(?:that|it))?"
    r"|half\s+as\s+much\s+(?:again|more))(?:\s+please)?$")
""""half as much again", "another half", "a third of that again": that part of the change
in effect, on top."""


def _again_k(hit: re.Match) -> float:
    word = " ".join((hit.group("k") or hit.group("k2") or "half").split())
    return 0.5 if word == "half" else _FRACTION_K.get(word) or _FRACTION_K["a " + word]
_PART_WORD = (r"(?:half|(?:a|one)\s+(?:third|quarter|fifth|tenth)|two\s+thirds|three\s+quarters"
              r"|\d{1,2}\s*(?:%|percent|per\s+cent))")
_PART_WORD_RE = re.compile(r"\b(?P<part>half|(?:a|one)\s+(?:third|quarter|fifth|tenth)|two\s+thirds|three\s+quarters"
                           r"|(?P<pc>\d{1,2})\s*(?:%|percent|per\s+cent))")
_PART_OF = r"(?:\s+of)?(?:\s+(?:that|it|this|the\s+(?:last\s+)?(?:change|step|move|one)|my\s+last\s+(?:change|one)))?"
_UNDO_PART = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just|hmm|actually|no|maybe|can\s+you|could\s+you|woah|whoa|oops)\s+)*"
    # the complaint before it may name the change's own way: "too fast, go half way back" after
    # "twice as fast" slowed it AND moved the arm back 10.5 cm
    r"(?:(?:that'?s\s+|thats\s+|it'?s\s+|its\s+|way\s+|now\s+)?too\s+[a-z]+\s+(?:now\s+)?|overdid\s+it\s+|overshot\s+)?"
    r"(?:(?:go|come|move|bring\s+it|take\s+it|put\s+it)\s+)?(?:(?:half\s*way|half\s+the\s+way)\s+back|back\s+half\s*way)"
    r"(?:\s+(?:please|again|then))*$|"
    # between the motion before the last change and after it: "somewhere in between", "meet in the middle"
    r"^(?:(?:ok|okay|so|please|now|then|and|just|hmm|maybe|try|let's|lets|go)\s+)*"
    r"(?P<between>(?:somewhere\s+)?in\s+between(?:\s+the\s+two)?|half\s*way\s+between(?:\s+(?:the\s+two|them|those))?"
    r"|meet\s+(?:me\s+)?in\s+the\s+middle|split\s+the\s+difference)(?:\s+(?:please|then|maybe))*$|"
    r"^(?:(?:ok|okay|so|please|now|then|and|just|hmm|actually|no|maybe|can\s+you|could\s+you)\s+)*"
    rf"(?:(?:undo|revert|reverse|cancel|remove|drop|take\s+back|back\s+out|roll\s+back|give\s+back)\s+{_PART_WORD}{_PART_OF}"
    rf"|take\s+{_PART_WORD}{_PART_OF}\s+back|(?:undo|take\s+back|revert)\s+(?:that|it|this)\s+by\s+{_PART_WORD})"
    r"(?:\s+(?:please|again))*$")
"""A part of the change in effect taken back: "undo half of that", "take back a third of it",
"take half of it back", "roll back 50% of that", "(too much,) go halfway back". "take back half
of it" and "too much, go halfway back" moved the arm BACK ("back" read as a direction): the
words name a part of the last change, never a way. The
change is made (1 - part) as big, one history entry instead of it."""
_PARTS_K = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fifth": 0.2, "tenth": 0.1, "two thirds": 2 / 3,
            "three quarters": 0.75}


def _undo_part_k(line: re.Match) -> float | None:
    """The part of the change a `_UNDO_PART` line takes back (0 < part < 1), or None."""
    if "between" in line.re.groupindex and line.group("between"):
        return 0.5
    hit = _PART_WORD_RE.search(line.group(0))
    if hit is None:
        return None
    if hit.group("pc"):
        part = float(hit.group("pc")) / 100
    else:
        word = " ".join(hit.group("part").split())
        part = _PARTS_K.get(word) or _PARTS_K.get(word.split()[-1])
    return part if part is not None and 0 < part < 1 else None


_THE_CHANGE = r"(?:that|it|this|the\s+(?:last\s+)?(?:change|amount|distance|move|step|one|shift))"
_ARITHMETIC = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just|hmm|actually|maybe|can\s+you|could\s+you|let's|lets)\s+)*"
    r"(?P<verb>reduce|decrease|cut|shorten|trim|take\s+off|knock\s+off|shave\s+off|subtract|take\s+away|remove|"
    r"add|increase|extend|lengthen|tack\s+on|put\s+on)"
    rf"(?:\s+{_THE_CHANGE})?(?:\s+by)?\s+(?P<amount>.+?)"
    rf"(?:\s+(?:to|from|off|onto|on|of)\s+{_THE_CHANGE})?(?:\s+(?:more|please))*$")
"""Arithmetic on the change in effect: "reduce that by 1 cm", "take 1 cm off it", "add 1 cm to
that", "increase it by 5 mm" (they were out of scope): read as "1 cm less" / "1 cm more"."""
_TAKE_AMOUNT_OFF = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just|hmm|actually|maybe|can\s+you|could\s+you|let's|lets)\s+)*"
    rf"(?:take|knock|shave|trim)\s+(?P<amount>.+?)\s+off(?:\s+(?:of\s+)?{_THE_CHANGE})?(?:\s+please)?$")
""""take 1 cm off it", "knock a centimetre off that": that much less."""
_REDUCE_PART = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just|hmm|actually|maybe|can\s+you|could\s+you)\s+)*"
    rf"(?:reduce|cut|decrease|shrink|shorten|trim)\s+{_THE_CHANGE}\s+by\s+{_PART_WORD}(?:\s+please)?$")
""""reduce it by half", "cut that by a third" after a move: the change made (1 - part) as big.
After a speed change it is left to the matcher (halving the speed and halving the change
differ), which asks."""
_LESS_VERBS = ("reduce", "decrease", "cut", "shorten", "trim", "take off", "knock off", "shave off", "subtract",
               "take away", "remove")


_NOT_ENOUGH = re.compile(
    r"^(?:(?:hmm+|hm+|still|no|ok|okay|so|but|its|it's|it\s+is|thats|that's|that\s+is|that\s+was|still)\s+)*"
    r"(?:still\s+)?not\s+(?:quite\s+|really\s+)?(?:(?P<adj>[a-z]+)\s+)?enough(?:\s+(?:yet|still|though))?$")
_ENOUGH_AS = {None: "more", "far": "further", "high": "higher", "low": "lower", "fast": "faster", "quick": "faster",
              "slow": "slower", "close": "closer", "near": "closer", "much": "more", "big": "more"}
_SAME_BUT = re.compile(
    r"^(?:(?:ok|okay|so|now|and|then)\s+)*(?:do\s+)?(?:the\s+)?(?:same(?:\s+(?:again|thing))?|again|that\s+again)"
    r"\s+(?:but|only|just)\s+(?P<k>bigger|larger|more|further|farther|stronger|harder|smaller|less|"
    r"not\s+as\s+(?:much|far)|gentler|softer)(?:\s+(?:this\s+time|please))*$")


_ROOM = re.compile(r"\s*\b(?:of\s+)?(?:(?:breathing|elbow|wiggle)\s+)?(?:room|space|clearance|berth|margin|gap|leeway)\b")
"""Room said of the change in effect ("2 more cm of room then", "1 cm more clearance please")."""
_THOSE = re.compile(r"\b(?P<n>\d+(?:[.,]\d+)?|two|three|four|five|six|seven|eight|nine|ten|(?:a|another)\s+couple)"
                    r"(?P<more>\s+(?:more|extra))?\s+of\s+(?:those|these|them)\b")
""""another 2 of those", "3 more of them": a count of the unit of the change in effect (plural:
"one more of those" is the change once more, a repeat)."""


def _room_or_those(norm: str, last: Change, object_names: Sequence[str]) -> str | None:
    """The follow-up a line means when it says room or "of those" (None when it says neither):
    - after a change away from one object (or a minimum distance from it), room is that change:
      "2 more cm of room then" is "2 more cm then", "less room" is "less" (it was refused, or asked
      which object, though the last turn named one). After a change closer, room is the other way,
      which is left to be asked;
    - "another 2 of those" after "4 cm to the right" is "another 2 cm" (the last change's unit; with
      none, `read_followup` asks)."""
    out = norm
    if _ROOM.search(out) and len({m.feature.object.name for m in last.matches if m.feature.object}) == 1 \
            and all(_goes_on(m) and m.feature.template.deformation == "object_distance" for m in last.matches) \
            and not named_objects(out, object_names):
        out = " ".join(_ROOM.sub(" ", out).split())
    hit = _THOSE.search(out)
    unit = unit_of_change(last) if hit is not None else None
    if hit is not None and unit is not None:
        n = hit.group("n")
        out = f"{out[:hit.start()]}{n}{' of' if 'couple' in n else ''} {unit}{hit.group('more') or ''}{out[hit.end():]}"
    return out if out != norm and out else None


def _said_plainly(norm: str) -> str | None:
    """The follow-up a roundabout one means: "not enough" / "hmm, still not enough" is "more",
    "not far enough" "further" (and "not high enough" "higher": a fresh line when it is not
    the last change's way); "the same again but bigger" "a lot more", "again but smaller"
    "a bit more". They were refused as out of scope or as a "same again" of nothing."""
    hit = _NOT_ENOUGH.fullmatch(norm)
    if hit is not None:
        return _ENOUGH_AS.get(hit.group("adj"))
    hit = _SAME_BUT.fullmatch(norm)
    if hit is not None:
        k = " ".join(hit.group("k").split())
        return "a bit more" if k in ("smaller", "less", "not as much", "not as far", "gentler", "softer") else "a lot more"
    return None


_MORE_IN_AMOUNT = re.compile(r"\b(?:more|extra)\b")
_SHORT_LEAD = re.compile(
    r"^(?P<lead>(?:(?:still|yeah|hmm+|ok|okay|but|it's|its|it\s+is|that's|thats|that\s+is|is|too|way|a\s+bit|bit|quite|"
    r"pretty|so|really|very|a\s+little)\s+)*(?:(?P<enough>not\s+(?:quite\s+)?(?:enough|far\s+enough|there\s+yet))|"
    r"(?:tight|cramped|snug|squeezed|close|near))\s+)(?P<rest>\S.*)$")
"""A lead that says the change in effect fell short, then the follow-up ("still tight, give it 2
extra cm" was refused as out of scope): read without the lead when the rest repeats the change;
"tight" / "close" only after a change away from an object (after "closer to the cup", "too close"
is the other way)."""


_BACK_UP = re.compile(r"^(?:(?:ok|okay|now|then|and|so|no|hmm+|um)\s+)*(?:(?:go|come|move)\s+)?back\s+up"
                      r"(?:\s+(?:a\s+(?:bit|little|touch|tad|smidge|lot)|slightly|some|please|again|"
                      # with an amount: "back up by 1 inch" after "down by 1 inch" moved BACK 2.5 cm
                      r"(?:by\s+)?(?:an?|one|\d+(?:\.\d+)?)\s*(?:cm|mm|m|in|inch(?:es)?|centimet(?:er|re)s?|"
                      r"millimet(?:er|re)s?|met(?:er|re)s?)))*$")


def back_up_is_unclear(text: str, last: Change | None) -> bool:
    """"back up (a bit)" right after a move down: a return upwards or a move back (reversing),
    which is how "back up" alone reads (the tuning data's reading). Asked, not guessed: moving
    back when the person wanted the height back is a wrong way."""
    if last is None or not _BACK_UP.fullmatch(normalise(text)):
        return False
    return any(m.feature.template.deformation == "cartesian" and m.feature.template.params.get("direction") == "down"
               for m in last.matches)


def _arithmetic(norm: str, mods) -> str | None:
    """The follow-up an `_ARITHMETIC` line means ("1 cm less"), or None: its one amount is a
    length or a bare number, and nothing else stands in the line."""
    hit = _ARITHMETIC.fullmatch(norm)
    off = _TAKE_AMOUNT_OFF.fullmatch(norm) if hit is None else None
    if (hit is None and off is None) or mods.count != 1 or (mods.amount_m is None and mods.number is None) \
            or mods.at_least:
        return None
    amount = (hit or off).group("amount").strip()
    if normalise(mods.words[0]) != amount:
        return None
    less = off is not None or " ".join(hit.group("verb").split()) in _LESS_VERBS
    return f"{amount} {'less' if less else 'more'}"


_SPEED_SCALE_AGAIN = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just|yes|now)\s+)*(?:(?:let's|lets)\s+)?"
    r"(?P<k>halve|double|triple|quarter)\s+(?:it|that|this|(?:the|its|your)\s+(?:speed|pace|velocity|tempo))"
    r"(?:\s+(?:again|once\s+more|one\s+more\s+time|a\s+second\s+time))+(?:\s+please)?$")
"""A speed scaled again: "halve it again" after "slow down to half speed" is x0.5 more (it was
refused as out of scope), "double it again" after "twice as fast" x2 more. "Again" says the last
change was such a scaling, so the way must agree with the change in effect, else it is asked."""
_SPEED_SCALE_K = {"halve": 0.5, "double": 2.0, "triple": 3.0, "quarter": 0.25}


def _speed_scale_again(text: str, hit: re.Match, last: Change | None) -> Resolution:
    """`_SPEED_SCALE_AGAIN`: the factor on top of a change of speed whose way it agrees with."""
    k = _SPEED_SCALE_K[hit.group("k")]
    if last is None:
        return Resolution("nothing", "scale", explanation="there is no change to repeat yet")
    speeds = [m for m in last.matches if m.feature.template.deformation == "speed"]
    if not speeds or len(speeds) != len(last.matches) or any((_speed_sign(m) > 0) != (k > 1) for m in speeds):
        return Resolution("ask_amount", "scale", resolved_from=last.turn_index, reason="amount",
                          explanation=f"{text!r} after {_say(last.matches)} (turn {last.turn_index + 1}) is not clear: "
                                      f"say the speed, e.g. '{'twice as fast' if k > 1 else 'half the speed'}', "
                                      "or a distance, e.g. '2 cm more'")
    words = f"x{k:g}"
    matches = tuple(replace(m, factor=k, amount=None, min_distance=None, intensity=1.0, text=text, amount_words=words,
                            amount_note="") for m in speeds)
    return Resolution("apply", "repeat", matches, last.turn_index,
                      f"{text!r} repeats: {_say(matches)} by {words} (turn {last.turn_index + 1})")


_SPEED_SCALED = re.compile(
    r"^(?P<lead>(?:[\w']+\s+){0,6}?)(?:(?P<verb>halve|double|triple|quarter)\s+(?:it|that|this|(?:the|its|it's|your)\s+"
    r"(?:speed|pace|velocity|tempo))|(?P<k>twice|double|half|three\s+times)\s+(?:of\s+)?(?:that|this)(?:\s+(?:speed|pace))?"
    r"|(?P<cut>cut)\s+(?:it|that|this|the\s+speed)\s+in\s+half)(?P<tail>(?:\s+(?:now|then|please|again|instead|ok))*)$")
"""A factor of the speed the motion has now, after a change of speed: "too quick now, halve it"
(after "twice as fast"), "ok now twice that" (after half speed: back to the speed before), "even
slower, half of that", "way too fast, cut it in half". Set 8's and set 9's authors read them all
as a factor of the speed now ("halve it" went slower x0.67, "twice that" was asked); the way
words before it must agree with the factor (`_SPEED_LEAD_DOWN`, `_SPEED_LEAD_UP`), else it is asked."""
_SPEED_LEAD_WORDS = _FILLER | _INTENSITY_WORDS | {
    "too", "fast", "quick", "speedy", "slow", "faster", "quicker", "slower", "still", "even", "it's", "its", "it", "is",
    "that's", "thats", "that", "right", "yet", "more", "again", "this", "now", "way", "ok", "hmm", "no", "nope", "actually",
    "let's", "lets", "please", "just", "go", "and", "getting", "got", "looks", "feels", "seems"}
_SPEED_LEAD_DOWN = re.compile(r"\btoo\s+(?:fast|quick|speedy)\b|\b(?:slower|even\s+slower)\b")
_SPEED_LEAD_UP = re.compile(r"\btoo\s+slow\b|\b(?:faster|quicker)\b")
_SPEED_SCALED_K = {"halve": 0.5, "half": 0.5, "cut": 0.5, "double": 2.0, "twice": 2.0, "triple": 3.0,
                   "three times": 3.0, "quarter": 0.25}


def _speed_scaled(text: str, norm: str, last: Change, by_id: dict[str, Feature]) -> Resolution | None:
    """`_SPEED_SCALED` after a change of speed only: the factor on the speed now, the way the factor
    goes (the opposite feature when it undoes the change: "twice that" after half speed is faster x2)."""
    hit = _SPEED_SCALED.fullmatch(norm)
    if hit is None or not last.matches or any(m.feature.template.deformation != "speed" for m in last.matches):
        return None
    lead = hit.group("lead").strip()
    evidence = read_polarity(lead, ()) if lead and not _only(lead, _SPEED_LEAD_WORDS) else {}
    if lead and not _only(lead, _SPEED_LEAD_WORDS) and (set(evidence) != {SPEED} or not evidence[SPEED].sign):
        return None  # a lead that is no complaint of the speed ("ugh it's crawling" is: the speed lexicon)
    word = " ".join((hit.group("verb") or hit.group("k") or hit.group("cut")).split())
    k = _SPEED_SCALED_K[word]
    down, up = bool(_SPEED_LEAD_DOWN.search(lead)), bool(_SPEED_LEAD_UP.search(lead))
    if evidence:
        down, up = down or evidence[SPEED].sign < 0, up or evidence[SPEED].sign > 0
    if (down and up) or (down and k > 1) or (up and k < 1):
        way = "slower" if down else "faster"
        return Resolution("ask_amount", "scale", resolved_from=last.turn_index, reason="amount",
                          explanation=f"{text!r} says {way} but x{k:g} of the speed now is "
                                      f"{'faster' if k > 1 else 'slower'}: say e.g. 'half the speed' or 'twice as fast'")
    now = re.search(r"\bnow\b", lead) is not None or re.search(r"\b(?:speed|pace|velocity|tempo)\b", hit.group(0)) is not None
    if not (down or up or now):
        # "half that", "double it" after half speed: the change twice over (x0.25) or twice the speed now (x2)?
        # (opposite ways), "double that" after x1.5 (x3 or x2.25?): it stays asked (`_BARE_PART`,
        # `_scale_change`); "now", "the speed" or a way word says the speed now
        return None
    out = []
    for m in last.matches:
        feature = m.feature
        if (k > 1) != (_speed_sign(m) > 0):
            feature = by_id.get(m.feature.opposite_id or "")
            if feature is None:
                return None
        out.append(replace(m, feature=feature, phrase=feature.phrases[0], factor=k, amount=None,
                           min_distance=None, intensity=1.0, text=text, amount_words=f"x{k:g} of the speed now",
                           amount_note=""))
    matches = tuple(out)
    return Resolution("apply", "scale", matches, last.turn_index,
                      f"{text!r} is a factor of the speed it has now (after turn {last.turn_index + 1}'s "
                      f"{_say_amounts(last.matches)}): {_say(matches)} x{k:g}")


_SCALED_AGAIN = re.compile(
    r"^(?:(?:ok|okay|so|please|now|then|and|just)\s+)*(?:(?:(?:the\s+)?same\s+(?:again|thing)|again|(?:do\s+)?(?:it|that|this)"
    r"\s+again|once\s+more|repeat\s+(?:it|that|this))[\s,]+(?:but\s+)?(?:make\s+it\s+)?"
    r"(?P<k>twice|double|three\s+times|triple|half)(?:\s+(?:as\s+(?:much|far)|that|the\s+amount|it))?"
    r"|(?P<k2>twice|double|three\s+times|triple)\s+(?:that|it|this|the\s+amount|as\s+much)(?:\s+much)?"
    r"\s+(?:again|more|on\s+top))(?:\s+please)?$")
""""same again but twice as much", "do it again, half as far": the change k times, on top; amounts11:
"that again but double", "twice that again", "double it again" (they were refused as no motion)."""

_OPPOSITE_CUE = re.compile(
    r"\b(?:opposite|other\s+(?:way|direction|side)|wrong\s+(?:way|direction)|reverse\s+direction|the\s+reverse|"
    r"(?:that'?s|thats|it'?s|its|that\s+is|you\s+went|you\s+did\s+it)\s+(?:all\s+|completely\s+|totally\s+)?"
    r"(?:backwards?|back\s+to\s+front))\b")
_OPPOSITE_WORDS = {"no", "nope", "the", "please", "go", "do", "it", "that", "way", "actually", "i", "meant", "mean",
                   "sorry", "in", "direction", "opposite", "other", "wrong", "round", "around", "reverse", "side",
                   "you", "went", "move", "instead", "one", "try", "should", "be", "oops", "not", "it's", "its",
                   "was", "is", "wanted", "want", "to", "of", "that's", "thats", "a", "bit", "little", "exact",
                   "backwards", "backward", "back", "front", "all", "completely", "totally", "did",
                   # typed as in a chat: "u went the wrong way", "ur going the wrong way lol"
                   "u", "ur", "going", "gone", "lol", "haha", "pls", "plz", "again", "dude", "mate"}

_MISTAKE_CUE = re.compile(r"\b(?:no|nope|nah|wrong|oops|sorry|meant|mean|instead|rather|should|wanted|actually|"
                         r"make\s+it|not\s+that)\b")
"""Words that make "the other way, 3 cm" a correction of a mistake: instead of the change
in effect ("no, the other way, 3 cm", "wrong way, 3 cm")."""


def _ask_other_way(text: str, last: Change, matches: tuple[FeatureMatch, ...], words: str) -> Resolution:
    """"the other way, 3 cm" after "move right 2 cm", with no word of a mistake: 3 cm left
    from where the path is now (set 4's reading: 1 cm left of the start) or 3 cm left
    instead of the 2 cm right (the first dev set's: 5 cm from now). Both go the same way
    but by different amounts, and our data authors read it both ways, so it is asked."""
    n, said = last.turn_index + 1, _say(matches)
    return Resolution("ask_amount", "opposite", resolved_from=last.turn_index, reason=AMBIGUOUS_FOLLOWUP,
                      explanation=f"{text!r} could mean {said} by {words} from where the path is now (on top of "
                                  f"turn {n}'s {_say_amounts(last.matches)}) or {said} by {words} instead of turn "
                                  f"{n}'s change. Say '{said} {words}' for the first or 'no, the other way, {words}' "
                                  "for the second")


_REVERSE_BY = re.compile(r"^(?:(?:no|ok|so|now|please)\s+)*reverse\s+(?:it|that|this)\b")
""""reverse it, 2 cm": the other way by an amount; alone, "reverse it" may mean running the
path backwards (unsupported), so it counts only with a length."""

_OTHER_OBJECT_CUE = re.compile(
    # "now the bowl", "the bowl now" after "closer to the cup" were refused as picking up the bowl
    r"\b(?:same|too|also|as\s+well|likewise|similarly|do\s+(?:that|this|it)|and|(?:what|how)\s+about|now)\b")
_OTHER_OBJECT_WORDS = {"same", "for", "with", "the", "and", "too", "also", "as", "well", "likewise", "similarly",
                       "do", "that", "this", "it", "near", "from", "around", "by", "past", "to", "of", "please",
                       "again", "what", "about", "how", "one", "a", "an", "there", "at", "next", "thing", "go", "now"}

_REPLACE_START = re.compile(r"^\s*(?:(?:no|nope|nah|sorry|oops|actually|wait|hmm|(?:that's\s+|that\s+is\s+)?"
                            r"(?:the\s+)?wrong\s+(?:way|direction)|(?:that'?s|thats|it'?s|that\s+is)\s+(?:all\s+)?"
                            r"(?:backwards?|back\s+to\s+front)|(?:the\s+|that'?s\s+the\s+)?wrong\s+(?:one|object|thing))\s*)+"
                            # typed without the comma before another object: "actually the bowl", "no the water jug"
                            r"(?:[,.!;:\-]+\s*|(?<=[a-z])\s+(?=(?:(?:from|to|near|by|round|around)\s+)?the\s+[a-z])|(?<=[a-z])\s+(?:like|i\s+said|just)\s+(?=[a-z])"
                            # and before a way: "hmm no actually right" after "left" went LEFT ("no right" read
                            # as "not right"); after "actually", "sorry", "oops" any way, after a bare "no" only a
                            # side or up/down ("no closer to the cup", "no faster" may be limits: `_NO_COMPARATIVE`);
                            # never before "than" ("no closer than 5 cm") and never after "wait" ("wait up")
                            r"|(?:(?<=actually)|(?<=sorry)|(?<=oops))\s+"
                            r"(?=(?:left|right|up|down|higher|lower|faster|quicker|slower|closer|nearer|further|farther|"
                            r"forwards?|backwards?|back|away)\b(?!.*\bthan\b))"
                            r"|(?:(?<=\bno)|(?<=\bnope)|(?<=\bnah))\s+(?=(?:left|right|up|down|forwards?|backwards?)\b"
                            r"(?!.*\bthan\b)))",
                            re.IGNORECASE)
# "hmm, ..." / "actually, ..." change the mind only about the same thing: "go left" "hmm,
# faster" adds speed (it used to replace the move left with it); "hmm, right" is the other way
_WANTED_INSTEAD = re.compile(r"^\s*(?:i\s+(?:wanted|meant|said|asked\s+for|want)|what\s+i\s+(?:wanted|meant)\s+(?:was|is))\b",
                             re.IGNORECASE)
"""After "that's the wrong way": what was wanted instead of the change, not something to add to its opposite."""
_WEAK_START = re.compile(r"^\s*(?:sorry|oops|actually|wait|hmm)\b", re.IGNORECASE)
_STRONG_CUE = re.compile(r"\b(?:no|nope|nah|instead|rather|i\s+meant|i\s+mean|i\s+wanted|i\s+said)\b", re.IGNORECASE)
_REPLACE_MEANT = re.compile(r"\b(?:i\s+meant|i\s+mean|i\s+wanted|i\s+said|i\s+told\s+you|i\s+asked\s+for)\b\s*(?:to\s+)?",
                            re.IGNORECASE)
_INSIST = re.compile(r"^(?:(?:no|ok|well|but|look)[\s,]+)*i\s+(?:said|told\s+you|asked\s+for|wanted)\b", re.IGNORECASE)
""""i said slower" right after "slower": the same change insisted on (more of it)."""
_REPLACE_INSTEAD = re.compile(r"\s*\b(?:instead|rather)\b\s*", re.IGNORECASE)
_REPLACE_LEAD = re.compile(r"^(?:(?:no|nope|nah|sorry|actually|oops|wait|oh|hmm+|um+|well)\b[\s,.!]*)+", re.IGNORECASE)
"""The discourse words left before a replacement's new words, all of them: "actually no go down
instead" kept "no go down", read as "don't go down" (= up, the change in effect), and asked."""


def replacement_text(text: str) -> str | None:
    """The new correction in "no, left" / "I meant higher" / "go up instead"; None when
    the line does not replace the last change."""
    rest, hit = text, False
    for pattern in (_REPLACE_START, _REPLACE_MEANT, _REPLACE_INSTEAD):
        new = pattern.sub(" ", rest)
        hit |= new != rest
        rest = new
    if not hit:
        return None
    rest = _REPLACE_LEAD.sub("", " ".join(rest.split())).strip(" ,.")
    return rest or None


def _scaled(m: FeatureMatch, factor: float) -> FeatureMatch:
    """`m` `factor` times as big: its amount, its weight, or for a speed factor the factor
    to that power ("too much" after x0.7 is x0.84: half the change, on a log scale, since a
    factor's weight does nothing)."""
    if m.factor is not None:
        return replace(m, factor=m.factor ** factor, amount_words=_scaled_words(m, factor))
    if m.amount is not None:
        return replace(m, amount=m.amount * factor)
    return replace(m, intensity=m.intensity * factor)


def _target_problem(text: str, last: Change, what: str) -> Resolution | None:
    """A take-back or "the other way" of a minimum distance without a length: what target
    it means is not said (a weight does not change a target), so it is asked about."""
    if not any(m.min_distance is not None for m in last.matches):
        return None
    return Resolution("nothing", what, resolved_from=last.turn_index,
                      explanation=f"{text!r} of a minimum distance does not say the new distance; say it, e.g. "
                                  "'at least 10 cm' or '3 cm less'")


class AmountProblem(Exception):
    """A follow-up's amount that cannot be used for the change it refers to."""

    def __init__(self, reason: str, question: str):
        super().__init__(question)
        self.reason, self.question = reason, question


def _with_words(m: FeatureMatch, text: str, *, keep_when_plain: bool, scene=None,
                object_names: Sequence[str] = ()) -> FeatureMatch:
    """The feature again, as much as the new words say ("a bit more" small, "5 cm more",
    "0.05 more" on a LaTTe file): the amount is read for this feature and scene the way
    the matcher reads a fresh line (`resolve_amount`); raises `AmountProblem` when it
    cannot be used as said (a bare number on a metric scene, a length for speed)."""
    mods = parse_modifiers(text, object_names)
    if mods.count:
        if scene is None:  # no scene to read the units of: a length is metres
            how, problem = ({"amount": mods.amount_m}, None) if mods.amount_m is not None else ({}, None)
        else:
            how, problem = resolve_amount(mods, m.feature, scene)
        if problem is not None:
            raise AmountProblem(*problem)
        if how:
            fields = {"amount": None, "factor": None, "min_distance": None, **how}
            return replace(m, intensity=1.0, text=text, amount_words=", ".join(mods.words[: mods.count]),
                           amount_note="; ".join(mods.notes), **fields)
    if keep_when_plain and not mods.words:
        return replace(m, text=text)
    return replace(m, intensity=mods.intensity, amount=None, text=text, amount_words="", amount_note="")


CARRY_RATIO = (0.2, 3.0)
"""A bare count after a change in a unit takes that unit when it is this many times the change's own
number at most / at least ("another 2" after "up 2 cm", "2 more" after 5 cm): "20 more" after 5 cm
(20 mm? 20 cm?) is asked, offering the unit."""


def _like_the_last(number: float, unit: str, last: Change) -> bool:
    """Whether `number` in `unit` is of the size of the change in effect (`CARRY_RATIO`)."""
    scale = parse_modifiers(f"1 {unit}").amount_m
    said = [abs(m.amount) / scale for m in last.matches if m.amount is not None and scale]
    low, high = CARRY_RATIO
    return bool(said) and all(low <= number / s <= high for s in said if s > 0)


def unit_of_change(change: Change | None) -> str | None:
    """The unit of length the change in effect was said in ("go up 5 cm": "cm"), or None:
    what "2 more" most likely means, offered as the answer to "2 what?" (never assumed:
    on a metric scene a bare number is asked about, issue 15)."""
    if change is None:
        return None
    units = {u for m in change.matches if (u := length_unit(m.amount_words or ""))}
    return units.pop() if len(units) == 1 else None


def _as_target(last: FeatureMatch, new: FeatureMatch, *, add: bool) -> FeatureMatch:
    """After a minimum distance ("keep at least 15 cm from the bowl"), a follow-up's length
    is about that target: "5 cm more" is at least 20 cm, "no, 18 cm" at least 18 cm (not a
    push of 18 cm further)."""
    if last.min_distance is None or new.amount is None or new.min_distance is not None:
        return new
    target = abs(new.amount) + (last.min_distance if add else 0.0)
    return replace(new, amount=None, min_distance=target)


def _say(matches: Sequence[FeatureMatch]) -> str:
    return " then ".join(describe(m.feature) for m in matches)


def _say_amounts(matches: Sequence[FeatureMatch]) -> str:
    """Each change with the words of its amount ("move up by 2 cm then move left by 3 cm")."""
    def how(m: FeatureMatch) -> str:
        if m.factor is not None:
            return f" (x{m.factor:.2f})"
        if not m.amount_words or m.min_distance is not None:
            return ""
        return f" {m.amount_words}" if m.amount_words.startswith("by ") else f" by {m.amount_words}"

    return " then ".join(describe(m.feature) + how(m) for m in matches)


def describe_change(change: Change) -> str:
    """What a change in effect did, in words ("move up then move left")."""
    return _say(change.matches)


def read_followup(text: str, last: Change | None, features: Sequence[Feature], object_names: Sequence[str],
                  scene=None) -> Resolution | None:
    """What `text` means as a follow-up of `last` (the change in effect), or None when
    it is not one (then it is matched as a correction of its own). `scene` gives the
    units a follow-up's amount is read in ("0.05 more" is scene units on a LaTTe file;
    "2 more" asks for the unit on a metric scene)."""
    norm = normalise(text)
    if not norm:
        return None
    word = history_word(text)
    if word is not None:
        return Resolution(word, word)
    if is_acknowledgement(text):
        return Resolution("ack", "ack")
    if _NEVER_MIND.match(" ".join(w for w in _words(norm) if w not in _FILLER)):
        return Resolution("ack", "never_mind")
    by_id = {f.id: f for f in features}
    quoted = repr(text)

    bare = _without_amount(norm)
    core = _without_modifiers(norm)
    mods = parse_modifiers(norm, object_names)
    # a length or a bare number can say how much more or less; any other amount ("5 seconds
    # less", "twice as fast again") is not something "more"/"less" of the last change can
    # use, so the line is read as a correction of its own (which asks about it)
    speed = _speed_follow(norm, text, last) if last is not None else None
    if speed is not None:
        return speed
    percent = _PERCENT_MORE.fullmatch(norm)
    own_way = bool(percent and percent.group("way") in ("faster", "quicker", "slower"))
    if own_way and (
            last is None or any(m.feature.template.deformation != "speed"
                                or (_speed_sign(m) > 0) != (percent.group("way") != "slower") for m in last.matches)):
        percent = None  # "faster, another 10%" after a slowdown: the line says its own way (the matcher's)
    percent = percent if percent and (percent.group("cue") or percent.group("cue2") or percent.group("lead")
                                      or re.search(r"\bon\s+top\b", norm)) else None
    if percent and last is not None and all(m.feature.template.deformation == "speed" for m in last.matches):
        # "another 20%" after "20% slower": the speed change again, by that many per cent
        p = float(percent.group("p").replace(",", ".")) / 100
        matches = tuple(replace(m, factor=1 + p if _speed_sign(m) > 0 else 1 - p, amount=None, intensity=1.0,
                                text=text, amount_words=f"{percent.group('p')}%", amount_note="")
                        for m in last.matches)
        if all(0 < m.factor for m in matches):
            return Resolution("apply", "repeat", matches, last.turn_index,
                              f"{quoted} repeats: {_say(matches)} by {percent.group('p')}% (turn {last.turn_index + 1})")
    fresh_way = own_way and (last is None or not any(m.feature.template.deformation == "speed" for m in last.matches))
    if (percent is not None or _PERCENT_MORE.fullmatch(norm)) and not fresh_way:
        # "20%" alone, or "another 20%" after a change that is not a speed: per cent of
        # what, and which way, is not said; asked, never guessed ("slower by 10%" with no
        # speed change before says both: the matcher's; it was asked as a session's first line)
        words = _PERCENT_MORE.fullmatch(norm).group("p") + "%"
        return Resolution("ask_amount", "percent", resolved_from=last.turn_index if last is not None else None,
                          explanation=f"'{words}' of what, and which way? Say e.g. '{words} faster' or "
                                      f"'{words} slower' for the speed, or a distance, e.g. '5 cm lower'",
                          reason="amount_no_direction")
    those = _THOSE.search(norm) if last is not None else None
    if those is not None and unit_of_change(last) is None:
        n = those.group("n")
        return Resolution("ask_amount", "repeat", resolved_from=last.turn_index, reason="amount_unit",
                          explanation=f"'{n} of those': {n} of what? Turn {last.turn_index + 1} said no unit I can "
                                      f"count in; say it, e.g. '{n} cm more'")
    length = mods.count == 1 and (mods.amount_m is not None or mods.number is not None) and not mods.at_least
    if last is not None and length and _OVERSHOOT.search(norm) and _MOVE_BACK.search(norm) \
            and _only(_without_modifiers(norm), _TAKE_BACK_WORDS | {"move", "bring", "it", "take"}):
        # "too much, move back 1 cm" after a move down: back the way it came, or backwards? It did both
        # (half the move down taken back, then 1 cm back). Only a move forward settles it.
        if all(m.feature.template.deformation == "cartesian" and m.feature.template.params.get("direction") == "forward"
               and m.factor is None and m.min_distance is None for m in last.matches):
            back = _back_from_here(text, last, by_id, scene, object_names)
            if back is not None:
                return back
        return Resolution("ask_amount", "take_back", resolved_from=last.turn_index, reason=AMBIGUOUS_FOLLOWUP,
                          explanation=f"{quoted} after {_say_amounts(last.matches)} could mean back the way it came "
                                      f"(the other way of turn {last.turn_index + 1}) or backwards, away from the "
                                      f"front; say e.g. 'too far, {mods.words[0]} the other way' or "
                                      f"'move back {mods.words[0]} as well'")
    said_as = (_arithmetic(norm, mods) or _said_plainly(norm) or _room_or_those(norm, last, object_names)
               if last is not None else None)
    if said_as is not None:  # "reduce that by 1 cm" is "1 cm less"
        res = read_followup(said_as, last, features, object_names, scene)
        if res is not None:
            return replace(res, explanation=f"{quoted} read as {said_as!r}: {res.explanation}")
    short = _SHORT_LEAD.match(norm) if last is not None else None
    if short is not None and (short.group("enough") or all(
            m.feature.template.deformation == "object_distance" and _goes_on(m) for m in last.matches)):
        # "still tight, give it 2 extra cm", "not enough, 3 more cm": the lead says the change fell short
        res = read_followup(short.group("rest"), last, features, object_names, scene)
        if res is not None and res.category == "repeat" and res.action in ("apply", "ask_amount"):
            return replace(res, explanation=f"{quoted}: {short.group('lead').strip()!r} says turn "
                                            f"{last.turn_index + 1}'s change fell short; {res.explanation}")
    bare_less = _BARE_LESS.fullmatch(norm) if last is not None and getattr(scene, "units", None) == "m" else None
    unit = unit_of_change(last) if bare_less is not None else None
    if unit is not None and _like_the_last(float(bare_less.group("n").replace(",", ".")), unit, last):
        # "1 less" after "2 more cm": 1 cm less (it asked down / closer / left); the unit of the change
        # it takes from, as "another 2" carries it
        said = f"{bare_less.group('n')} {unit} less"
        res = read_followup(said, last, features, object_names, scene)
        if res is not None:
            return replace(res, explanation=f"{res.explanation} ('{bare_less.group('n')}' in {unit}, the unit of "
                                            f"turn {last.turn_index + 1})")
    if last is not None and _ONLY_A_BIT.fullmatch(norm):
        small = _only_a_bit(text, last)
        if small is not None:
            return small
    undo_part = _UNDO_PART.fullmatch(norm)
    if undo_part is None and last is not None and not all(m.feature.template.deformation == "speed"
                                                           for m in last.matches):
        undo_part = _REDUCE_PART.fullmatch(norm)
    k = None if undo_part is None else _undo_part_k(undo_part)
    if k is not None:  # "undo half of that": the change made (1 - part) as big, instead of it
        if last is None:
            return Resolution("nothing", "take_back", explanation="there is no change to take back yet")
        if any(m.min_distance is not None for m in last.matches):
            return Resolution("nothing", "take_back", resolved_from=last.turn_index,
                              explanation=f"{quoted} of a minimum distance is not clear; say the distance, "
                                          "e.g. 'at least 10 cm'")
        return _scale_change(text, last, 1 - k, on_top=False)
    speed_again = _SPEED_SCALE_AGAIN.fullmatch(norm)
    if speed_again and last is not None and _SCALED_AGAIN.fullmatch(norm) and not any(
            m.feature.template.deformation == "speed" for m in last.matches):
        speed_again = None  # amounts11: "double that again" after "lift it 2 cm": twice that on top (`_SCALED_AGAIN`)
    if speed_again:
        return _speed_scale_again(text, speed_again, last)
    scaled = _speed_scaled(text, norm, last, by_id) if last is not None else None
    if scaled is not None:
        return scaled
    again = _SCALED_AGAIN.fullmatch(norm)
    if again:
        if last is None:
            return Resolution("nothing", "scale", explanation="there is no change to repeat yet")
        k = {"twice": 2.0, "double": 2.0, "three times": 3.0, "triple": 3.0, "half": 0.5}[
            " ".join((again["k"] or again["k2"]).split())]
        return _scale_change(text, last, k, on_top=True)
    part = _BARE_PART.fullmatch(norm)
    k = None if part is None else _part_k(part)
    if k is not None:
        if last is None:
            return Resolution("nothing", "scale", explanation="there is no change to scale yet")
        return _ask_part(text, last, k)
    scale = _SCALE_CUE.fullmatch(norm)
    half_again = _HALF_AGAIN.fullmatch(norm)
    if half_again:
        if last is None:
            return Resolution("nothing", "scale", explanation="there is no change to scale yet")
        return _scale_change(text, last, _again_k(half_again), on_top=True)
    k = None if scale is None or last is None else _scale_k(scale, last)
    if k is not None:
        return _scale_change(text, last, k, on_top=False)
    if scale is not None and last is None:
        return Resolution("nothing", "scale", explanation="there is no change to scale yet")
    length = mods.count == 1 and (mods.amount_m is not None or mods.number is not None) and not mods.at_least
    usable = mods.count == 0 or length
    if (length and last is not None and len(last.matches) == 1 and _goes_on(last.matches[0])
            and last.matches[0].feature.template.deformation == "object_distance" and _AT_LEAST.search(core)
            and _only(core, _RE_AMOUNT_WORDS | _AT_LEAST_WORDS)):
        return _at_least(text, last, scene, object_names)
    if (length and last is not None and _SET_CUE.search(core) and _only(core, _RE_AMOUNT_WORDS | _SET_AFTER_LESS_WORDS)
            and not re.search(re.escape(normalise(mods.words[0])) + r"\s+(?:less|more|fewer)\b", norm)):
        # "less, only 1 cm", "too much, only 3 cm": the change by this amount instead
        return _re_amount(text, last, scene, object_names)
    # on the line as typed: "no, lower" (a comma) is a replacement, "no lower" is not clear
    no_more = _NO_COMPARATIVE.fullmatch(" ".join(text.lower().split()).strip(" .!?")) if last is not None else None
    if no_more is not None:
        way = no_more.group("way")
        return Resolution("nothing", "replace", resolved_from=last.turn_index,
                          explanation=f"{text!r} could mean {way} instead of {_say(last.matches)} (turn "
                                      f"{last.turn_index + 1}), or no {way} than it is now; say 'no, {way}' for the "
                                      "first, 'stop there' to keep it as it is")
    only = _only_part(text, norm, last) if last is not None and len(last.matches) > 1 else None
    if only is not None:
        return only
    if last is not None and _not_that_way_of(norm, last):  # "not that close" after "closer to the bowl"
        return _take_back_some(text, last)
    if usable and _TAKE_BACK_CUE.search(bare) and _only(core, _TAKE_BACK_WORDS):
        if last is None:
            return Resolution("nothing", "take_back", explanation="there is no change to take back yet")
        if length:
            if _OVERSHOOT.search(bare):
                back = _back_from_here(text, last, by_id, scene, object_names)
                if back is not None:
                    return back
            return _take_back_by(text, last, by_id, scene, object_names)
        return _take_back_some(text, last)
    opposite = _OPPOSITE_CUE.search(norm) or (length and _REVERSE_BY.search(norm))
    overshot = bool(length and _OVERSHOOT.search(bare))
    if usable and opposite and _only(bare if length else norm, _OPPOSITE_WORDS | {"by", "reverse", "it", "that"}
                                     | (_TAKE_BACK_WORDS if overshot else set())):
        if overshot and last is not None:  # "bit too far, 1 cm the other way": back from where it is now
            back = _back_from_here(text, last, by_id, scene, object_names)
            if back is not None:
                return back
        if last is None:
            return Resolution("nothing", "opposite", explanation="there is no change to reverse yet")
        problem = None if length else _target_problem(text, last, "opposite")
        if problem is not None:
            return problem
        flipped = []
        for m in last.matches:
            if m.factor is not None and not length:  # the other way of x0.5 is x2, not "faster x0.5"
                m = replace(m, factor=1 / m.factor)
            opposite = by_id.get(m.feature.opposite_id or "")
            if opposite is None:
                return Resolution("nothing", "opposite", resolved_from=last.turn_index,
                                  explanation=f"{describe(m.feature)} has no opposite I know")
            other = replace(m, feature=opposite, phrase=opposite.phrases[0], text=text)
            if length:  # "the other way, 2 cm": the opposite by this amount
                try:
                    other = _with_words(other, text, keep_when_plain=False, scene=scene, object_names=object_names)
                except AmountProblem as problem:
                    return Resolution("ask_amount", "opposite", resolved_from=last.turn_index,
                                      explanation=problem.question, reason=problem.reason)
            flipped.append(other)
        matches = tuple(flipped)
        if length and not _MISTAKE_CUE.search(norm) and any(m.amount is not None for m in last.matches):
            return _ask_other_way(text, last, matches, mods.words[0])
        return Resolution("replace", "opposite", matches, last.turn_index,
                          f"{quoted} is the other way: {_say(matches)} instead of {_say(last.matches)} "
                          f"(turn {last.turn_index + 1})")
    another = any(w.lower().startswith("another ") for w in mods.words)  # "another centimetre"
    more_inside = any(_MORE_IN_AMOUNT.search(w) for w in mods.words[: mods.count])  # "one more inch that way"
    further = last is not None and _FURTHER.search(bare) is not None and all(_goes_on(m) for m in last.matches)
    closer = last is not None and _CLOSER.search(bare) is not None and all(_comes_closer(m) for m in last.matches)
    if usable and (_REPEAT_CUE.search(bare) or mods.repeat or another or further or closer or more_inside) \
            and _only(core, _REPEAT_WORDS | ({"closer", "nearer", "less", "far"} if closer else set())
                      | ({"less", "close", "near"} if further else set())):
        if last is None:
            return Resolution("nothing", "repeat", explanation="there is no change to repeat yet")
        if not mods.count and any(m.min_distance is not None for m in last.matches):
            return Resolution("nothing", "repeat", resolved_from=last.turn_index,
                              explanation=f"{quoted} after a minimum distance does not say how far; say e.g. "
                                          "'2 cm more' or 'at least 15 cm'")
        said, carried = text, ""
        unit = unit_of_change(last) if (mods.count == 1 and mods.number is not None and mods.amount_m is None
                                        and scene is not None and getattr(scene, "units", None) == "m") else None
        if unit is not None and _like_the_last(mods.number, unit, last) and with_unit(text, unit) is not None:
            # "another 2" after "move up 2 cm": 2 cm more (it asked "2 what?"); the unit of the change it repeats
            said = with_unit(text, unit)
            carried = f" ('{mods.words[0]}' in {unit}, the unit of turn {last.turn_index + 1})"
        try:
            matches = tuple(_as_target(m, _again(m, said, scene, object_names), add=True) for m in last.matches)
        except AmountProblem as problem:
            return Resolution("ask_amount", "repeat", resolved_from=last.turn_index, explanation=problem.question,
                              reason=problem.reason)
        return Resolution("apply", "repeat", matches, last.turn_index,
                          f"{quoted} repeats: {_say_amounts(matches)} (turn {last.turn_index + 1}){carried}")
    if (length and last is not None and _BY_ONLY.fullmatch(core)
            and all(m.amount is None and m.factor is None and m.min_distance is None for m in last.matches)):
        # "by 10 cm" after "keep away from the cup": how much of that change (it was refused)
        return _re_amount(text, last, scene, object_names)
    if length and last is not None and not _words(core):
        return Resolution("nothing", "bare_amount", resolved_from=last.turn_index,
                          explanation=f"{mods.words[0]!r} alone could be that much more or that much instead of "
                                      f"turn {last.turn_index + 1}'s {_say(last.matches)}; say '{mods.words[0]} more' or "
                                      f"'no, {mods.words[0]}'")
    if length and last is not None and _RE_AMOUNT_CUE.search(core) and _only(core, _RE_AMOUNT_WORDS):
        # "no, 4 cm", "make it 4 cm instead", "I meant 1 cm": the same change, by this amount
        return _re_amount(text, last, scene, object_names)
    swapped = _not_this_but_that(text, norm, last, by_id, object_names, scene) if last is not None else None
    if swapped is not None:
        return swapped
    if last is None or not _OTHER_OBJECT_CUE.search(norm):
        return None  # (checked first: finding the named objects is most of this function's time)
    named = named_objects(norm, object_names)
    if named and (usable or not mods.count):
        rest = _without_names(bare if length else norm, named)
        if _only(rest, _OTHER_OBJECT_WORDS | _INTENSITY_WORDS | {"but", "by", "only"}):
            try:
                matches = _for_objects(last.matches, named, by_id, text, scene)
            except AmountProblem as problem:
                return Resolution("ask_amount", "other_object", resolved_from=last.turn_index,
                                  explanation=problem.question, reason=problem.reason)
            if matches:
                return Resolution("apply", "other_object", matches, last.turn_index,
                                  f"{quoted} does the same for {' and '.join('the ' + n for n in named)}: "
                                  f"{_say(matches)} (as turn {last.turn_index + 1})")
    return None


_NOT_THIS_BUT = re.compile(r"^(?:(?:no|nope|nah|sorry|oops|wait|actually)\s+)*not\s+(?:the\s+)?(?P<was>.+?)\s+"
                           r"(?:but\s+|i\s+meant\s+|rather\s+)?(?P<now>the\s+.+?)(?:\s+(?:please|instead))*$")


def _not_this_but_that(text: str, norm: str, last: Change, by_id: dict[str, Feature], object_names: Sequence[str],
                       scene) -> Resolution | None:
    """"not the bowl, the cup" after "further from the bowl": the same change for the cup,
    instead of the bowl's (it asked which change for the bowl). Only when the first object
    is the one the change was about and the second is one other scene object."""
    hit = _NOT_THIS_BUT.match(norm)
    if hit is None:
        return None
    was, now = named_objects(hit.group("was"), object_names), named_objects(hit.group("now"), object_names)
    about = {m.feature.object.name for m in last.matches if m.feature.object is not None}
    if len(was) != 1 or len(now) != 1 or was[0] not in about or now[0] in about \
            or _words(_without_names(hit.group("now"), now)):
        return None
    matches = _for_objects(last.matches, now, by_id, text, scene)
    if not matches:
        return None
    return Resolution("replace", "other_object", matches, last.turn_index,
                      f"{text!r} replaces turn {last.turn_index + 1}'s {_say(last.matches)} with {_say(matches)}")


_ONLY_A_BIT = re.compile(r"(?:(?:just|only|but|ok|okay|and|no|um|well)\s+)*(?:a\s+(?:tad|bit|little(?:\s+bit)?|touch|smidge|"
                         r"smidgen|hair|wee\s+bit|tiny\s+bit)|slightly|marginally|a\s+fraction)"
                         r"(?:\s+(?:please|pls|though|only|then|mind))*")
"""A size alone right after a change said without one: "speed it up" then "a tad" is one request
in two messages (it was refused); never more than the change it qualifies."""
def _only_a_bit(text: str, last: Change) -> Resolution | None:
    """The change in effect at the weight of "a bit", instead of it; None when it had an amount
    of its own (then a size alone is not clear and is left to the matcher)."""
    if any(m.amount is not None or m.factor is not None or m.min_distance is not None for m in last.matches):
        return None
    if all(m.intensity <= W_SMALL for m in last.matches):
        return Resolution("nothing", "scale", resolved_from=last.turn_index,
                          explanation=f"turn {last.turn_index + 1}'s change ({_say(last.matches)}) is a small one "
                                      "already; say 'less' for smaller or 'more' for more of it")
    matches = tuple(replace(m, intensity=min(m.intensity, W_SMALL), text=text) for m in last.matches)
    return Resolution("replace", "scale", matches, last.turn_index,
                      f"{text!r} makes turn {last.turn_index + 1}'s change a small one: {_say(matches)} (a bit) instead")


_BY_ONLY = re.compile(r"(?:(?:ok|okay|so|and|just|no)\s+)*by(?:\s+(?:about|roughly|around))?(?:\s+(?:please|pls|then))*")
_BARE_LESS = re.compile(r"(?P<n>\d+(?:[.,]\d+)?)\s+(?:less|fewer)(?:\s+(?:please|pls|then|now))*")


_NO_COMPARATIVE = re.compile(r"^(?:(?:hmm+|oh|ok|um)\s+)*(?:no|nope|nah)\s+(?P<way>faster|quicker|slower|closer|nearer|"
                             r"further|farther|higher|lower)(?:\s+(?:there|here|near\s+(?:it|there)|by\s+it))?"
                             r"(?:\s+(?:please|pls|thanks))*$")
""""no faster" (no comma) after a change: "no, faster" (instead) or "no faster than now" (a limit)?
After "slow down" it went SLOWER (the negation's reading), and "no faster there" after "slower
near the jug" slowed it there again. Asked, never guessed."""
_ONLY_PART = re.compile(
    r"^(?:(?:no|nope|sorry|actually|oh|ok|hmm+|wait)\s+)*(?:i\s+meant\s+)?(?:only|just)\s+(?:do\s+)?(?:the\s+)?"
    r"(?P<what>[a-z]+(?:\s+[a-z]+)?)(?:\s+(?:part|bit|one|change|half))?(?:\s+(?:then|please|pls|thanks))*$")
"""After a compound change: "only the lower part", "just the cup one": that part alone, instead of
the whole (it was read as a fresh "lower" on top of the compound's own move down). The stricter
`undo_talk.read_keep_only` ("only the cup one" with several changes in effect) is read first."""


def _only_part(text: str, norm: str, last: Change) -> Resolution | None:
    """The one part of a compound change in effect that "only the X part" names, instead of the
    whole; None when the line is no such request or names no single part (then it is read as
    any other line)."""
    hit = _ONLY_PART.fullmatch(norm)
    if hit is None:
        return None
    words = [w for w in hit.group("what").split() if w not in ("part", "bit", "one", "change", "half")]
    if not words:
        return None
    word = words[0] if words[0] in WAY_WORDS else words[-1]
    named = [m for m in last.matches if names_change(word, [describe(m.feature)])]
    if len(named) != 1:
        return None
    return Resolution("replace", "only_part", (named[0],), last.turn_index,
                      f"{text!r} keeps only {_say(named)} of turn {last.turn_index + 1}'s {_say(last.matches)}")


def _take_back_some(text: str, last: Change) -> Resolution:
    """"too much", "not that close": the change in effect at half its size, instead of it."""
    problem = _target_problem(text, last, "take_back")
    if problem is not None:
        return problem
    matches = tuple(_scaled(m, TAKE_BACK_FACTOR) for m in last.matches)
    how = "".join(f" (x{m.factor:.2f})" for m in matches[:1] if m.factor is not None) or " at half the weight"
    return Resolution("replace", "take_back", matches, last.turn_index,
                      f"{text!r} takes some back: {_say(matches)}{how} (turn {last.turn_index + 1})")


_NOT_THAT_ADJ = re.compile(
    r"^(?:(?:ok|okay|so|hmm+|hm|um|oh|but|no|woah|whoa|oops|well|just|now)\s+)*(?:(?:maybe|perhaps)\s+)?"
    r"not\s+(?:quite\s+|really\s+)?(?:that|so|as|this|too)\s+(?P<adj>close|near|high|low|fast|quick|slow|"
    r"far\s+(?:left|right|forward|back|up|down)|left|right)(?:\s+(?:please|pls|then|now|though|maybe|this\s+time))*$")
"""The state the last change made, wanted less of: "not that close" right after "closer to the
bowl" (refused as out of scope), "not so high" after "higher" (it moved down by a whole step,
undoing the change): some of that change taken back. The adjective must be the way the last
change went; otherwise the line is read on its own ("not that slow" after "further from the cup")."""
_ADJ_WAY = {"close": ("obj_distance_decrease",), "near": ("obj_distance_decrease",), "high": ("z_cart_increase",),
            "low": ("z_cart_decrease",), "fast": ("speed_increase", "obj_speed_increase"),
            "quick": ("speed_increase", "obj_speed_increase"), "slow": ("speed_decrease", "obj_speed_decrease")}


def _not_that_way_of(norm: str, last: Change) -> bool:
    """Is `norm` a `_NOT_THAT_ADJ` line whose adjective is the way every part of `last` went?"""
    hit = _NOT_THAT_ADJ.fullmatch(norm)
    if hit is None or not last.matches:
        return False
    adj = hit.group("adj").split()[-1]
    ways = _ADJ_WAY.get(adj)
    if ways is None:  # "not that far left": the side of a cartesian move
        side = {"left": "y_cart_decrease", "right": "y_cart_increase", "forward": "x_cart_increase",
                "back": "x_cart_decrease", "up": "z_cart_increase", "down": "z_cart_decrease"}.get(adj)
        ways = (side,) if side else ()
    return all(m.feature.id.split(":")[0] in ways for m in last.matches)


_FURTHER = re.compile(r"\b(?:further|farther|less\s+(?:close|near))\b")
_CLOSER = re.compile(r"\b(?:closer|nearer|less\s+far)\b")
"""More of a distance change in its own words; "a bit less close" after "that's too close" (read
further from the apple) asked which object."""
_AT_LEAST = re.compile(r"\b(?:at\s+least|a\s+minimum\s+of|minimum|min)\b")
_AT_LEAST_WORDS = {"at", "least", "minimum", "min", "then", "of", "okay", "ok", "so"}


def _comes_closer(m: FeatureMatch) -> bool:
    """Whether "1 cm closer" / "closer still" after `m` is more of it: `m` comes closer to an object."""
    return m.feature.template.deformation == "object_distance" and float(m.feature.template.params.get("sign", 1)) < 0


def _at_least(text: str, last: Change, scene, object_names: Sequence[str]) -> Resolution:
    """"at least 14 cm then" after a change away from one object: that change as a
    minimum distance instead (one history step)."""
    m = last.matches[0]
    try:
        new = _with_words(m, text, keep_when_plain=False, scene=scene, object_names=object_names)
    except AmountProblem as problem:
        return Resolution("ask_amount", "re_amount", resolved_from=last.turn_index, explanation=problem.question,
                          reason=problem.reason)
    target = replace(new, amount=None, factor=None, min_distance=abs(new.amount))
    return Resolution("replace", "re_amount", (target,), last.turn_index,
                      f"{text!r} sets the minimum distance: {_say(last.matches)} at least {new.amount_words} "
                      f"instead (turn {last.turn_index + 1})")


def _goes_on(m: FeatureMatch) -> bool:
    """Whether "a little further" after `m` can only mean more of it: a move along an axis
    or away from an object (after "closer to the bowl" it could mean further from it)."""
    kind = m.feature.template.deformation
    return kind == "cartesian" or (kind == "object_distance" and float(m.feature.template.params.get("sign", 1)) > 0)


def like_last(matches: Sequence[FeatureMatch], last: Change | None) -> tuple[tuple[FeatureMatch, ...], str]:
    """A fresh line without an amount that names the change in effect again ("higher
    still", "a bit lower", "even faster" after "go up 2 cm", "20% faster"): as much as
    that change, `SMALL_REPEAT_FRACTION` of it for a small word, 1.5 times for a large
    one, so the person's own scale is kept (the plain step, 7 cm, is more than the 2 cm
    they chose). Returns the matches and how they were read ("" when unchanged)."""
    if last is None:
        return tuple(matches), ""
    before = {m.feature.id: m for m in last.matches}
    out, said = [], []
    for m in matches:
        prev = before.get(m.feature.id)
        plain = m.amount is None and m.factor is None and m.min_distance is None and not m.amount_words
        if prev is None or not plain or prev.min_distance is not None or (prev.amount is None and prev.factor is None):
            out.append(m)
            continue
        k = SMALL_REPEAT_FRACTION if m.intensity < 1 else m.intensity
        if prev.factor is not None:
            out.append(replace(m, factor=prev.factor ** k, intensity=1.0, amount_words=_scaled_words(prev, k)))
        else:
            out.append(replace(m, amount=prev.amount * k, intensity=1.0, amount_words=_scaled_words(prev, k)))
        said.append(out[-1])
    if not said:
        return tuple(matches), ""
    return tuple(out), f"keeps the scale of turn {last.turn_index + 1}'s change: {_say_amounts(said)}"


_THERE = re.compile(r"\b(?:(?:over|around|round|right)\s+)?there\b(?!\s*(?:is|are|was|were|'s|'re|isn'?t|aren'?t|"
                    r"wasn'?t|weren'?t|will|would|should|must|might|may|can|could|has|have|had)\b)"
                    r"|\b(?:in|at|around|on)\s+that\s+(?:spot|part|bit|area|stretch|section|point|place)\b")
"""A place said as "there" ("slower still there", "20% slower there too"), not "there is"."""


def speed_there(text: str, matches: Sequence[FeatureMatch], last: Change | None, features: Sequence[Feature],
                object_names: Sequence[str]) -> tuple[tuple[FeatureMatch, ...], str]:
    """A change of the whole motion's speed said "there" ("and a bit slower still there, 20% less"
    after "half speed near the apple"), in a line that names no object: the speed near the one
    object of the change in effect (it slowed the whole motion down). With no such object, or
    several, the matches stay as they are. Returns the matches and how they were read."""
    if last is None or not _THERE.search(normalise(text)) or named_objects(normalise(text), object_names):
        return tuple(matches), ""
    speeds = [m for m in matches if m.feature.template.deformation == "speed" and m.feature.object is None]
    places = {m.feature.object.ref: m.feature.object for m in last.matches if m.feature.object is not None}
    if not speeds or len(places) != 1:
        return tuple(matches), ""
    place = next(iter(places.values()))
    local = {1 if float(f.template.params.get("sign", 1)) >= 0 else -1: f for f in features
             if f.template.deformation == "speed" and f.object is not None and f.object.ref == place.ref}
    out = []
    for m in matches:
        f = local.get(_speed_sign(m)) if m in speeds else None
        out.append(m if f is None else replace(m, feature=f, phrase=f.phrases[0]))
    if out == list(matches):
        return tuple(matches), ""
    return tuple(out), f"'there' is near the {place.name}, as in turn {last.turn_index + 1}"


_SAME_AMOUNT = re.compile(
    r"\b(?:(?:the\s+)?same(?:\s+(?:amount|distance|again))?(?!\s+(?:way|direction|side|place|path|speed|for))|"
    r"as\s+much|just\s+as\s+far|as\s+far\s+again)\b")
_LENGTH_KINDS = ("cartesian", "object_distance")


def without_same_amount(text: str, last: Change | None) -> str | None:
    """The line without its "by the same amount" (for matching the direction alone: "now
    right by the same amount" reads as no motion to the matcher), when the change in effect
    has an amount to carry over; None otherwise."""
    if last is None or not any(m.amount is not None or m.factor is not None for m in last.matches):
        return None
    norm = normalise(text)
    rest = re.sub(r"\b(?:by\s+)?" + _SAME_AMOUNT.pattern.removeprefix(r"\b"), " ", norm)
    rest = " ".join(rest.split())
    return rest if rest and rest != norm else None


def same_amount(text: str, matches: Sequence[FeatureMatch], last: Change | None
                ) -> tuple[tuple[FeatureMatch, ...], str, str]:
    """"the same but to the left", "now right by the same amount", "and as much up" after
    "go up 3 cm": the new change by the change in effect's amount (of a compound, its one
    part that can carry it: a length to a length, a factor to a speed). Returns the
    matches, how they were read ("" when unchanged), and a question when the amount cannot
    carry over or which one is meant is not clear ("the same but faster" after "go up 3 cm")."""
    if last is None or not _SAME_AMOUNT.search(normalise(text)):
        return tuple(matches), "", ""
    if not any(p.amount is not None or p.factor is not None for p in last.matches):
        return tuple(matches), "", ""  # after a plain change "the same" is the plain step
    ids = {p.feature.id for p in last.matches}
    out, said = [], []
    for m in matches:
        plain = m.amount is None and m.factor is None and m.min_distance is None and not m.amount_words
        if not plain or m.feature.id in ids:
            out.append(m)
            continue
        kind = m.feature.template.deformation
        fits = [p for p in last.matches if p.min_distance is None and (
            (p.factor is None and p.amount is not None and kind in _LENGTH_KINDS
             and p.feature.template.deformation in _LENGTH_KINDS)
            or (p.factor is not None and kind == "speed" and p.feature.template.deformation == "speed"))]
        if len({(None if p.amount is None else round(abs(p.amount), 9), p.factor) for p in fits}) != 1:
            one = len(last.matches) == 1
            which = ("cannot take it" if one else "cannot take any of them") if not fits \
                else "could take more than one of them"
            return tuple(matches), "", (f"{text!r} asks for the amount of turn {last.turn_index + 1} "
                                        f"({_say_amounts(last.matches)}), and {describe(m.feature)} {which}; "
                                        "say how much, e.g. 'twice as fast' or '3 cm to the left'")
        prev = fits[0]
        if prev.factor is None:
            out.append(replace(m, amount=abs(prev.amount), intensity=1.0, amount_words=prev.amount_words))
        else:  # the same change of speed the other way: the reciprocal factor ("20% faster", "the same but slower")
            same_way = _speed_sign(prev) == _speed_sign(m)
            factor = prev.factor if same_way else 1 / prev.factor
            out.append(replace(m, factor=factor, intensity=1.0,
                               amount_words=prev.amount_words if same_way else f"x{factor:.2f}"))
        said.append(out[-1])
    if not said:
        return tuple(matches), "", ""
    return tuple(out), f"by the amount of turn {last.turn_index + 1}'s change: {_say_amounts(said)}", ""


def _re_amount(text: str, last: Change, scene, object_names: Sequence[str]) -> Resolution:
    """"no, 4 cm", "make it 4 cm instead", "less, only 1 cm": the change in effect, by this
    amount instead (one history step)."""
    words = parse_modifiers(text, object_names).words[0]
    if len(last.matches) != 1:
        return Resolution("nothing", "re_amount", resolved_from=last.turn_index,
                          explanation=f"turn {last.turn_index + 1} made {len(last.matches)} changes; say which one "
                                      f"should be {words!r}, e.g. 'up {words}'")
    try:
        matches = (_as_target(last.matches[0], _with_words(last.matches[0], text, keep_when_plain=False,
                                                           scene=scene, object_names=object_names), add=False),)
    except AmountProblem as problem:
        return Resolution("ask_amount", "re_amount", resolved_from=last.turn_index,
                          explanation=problem.question, reason=problem.reason)
    how = "at least" if matches[0].min_distance is not None else "by"
    return Resolution("replace", "re_amount", matches, last.turn_index,
                      f"{text!r} sets the amount: {_say(matches)} {how} {matches[0].amount_words} instead "
                      f"(turn {last.turn_index + 1})")


def _again(m: FeatureMatch, text: str, scene, object_names: Sequence[str]) -> FeatureMatch:
    """The change `m` again for a repeat ("again", "2 cm more of that", "a bit more"): the
    line's own amount when it has one; else `m`'s amount again ("again" after "go up 3 cm"
    is 3 cm more, not the plain step), a part of it for a small word ("a bit more":
    `SMALL_REPEAT_FRACTION`), 1.5 times it for a large one ("a lot more")."""
    new = _with_words(m, text, keep_when_plain=False, scene=scene, object_names=object_names)
    if parse_modifiers(text, object_names).count:
        return new
    k = SMALL_REPEAT_FRACTION if new.intensity < 1 else new.intensity
    if m.factor is not None:  # "again" after x0.75 is x0.75 again; "a bit more" x0.87
        return replace(new, intensity=1.0, factor=m.factor ** k, amount_words=_scaled_words(m, k))
    if m.amount is None:  # a minimum distance is kept as it was, and so are its words
        return replace(new, amount_words=m.amount_words) if m.min_distance is not None else new
    return replace(new, intensity=1.0, amount=m.amount * k, amount_words=_scaled_words(m, k), amount_note="")


def _scaled_words(m: FeatureMatch, k: float) -> str:
    if k == 1:
        return m.amount_words
    words = m.amount_words.removeprefix("by ") or "the amount"
    return f"{_part_words(k)} of {words}" if _is_fraction(k) else f"{k:g} times {words}"


def _is_fraction(k: float) -> bool:
    return any(abs(k - f) < 1e-9 for f in (0.5, *_FRACTION_K.values()))


def _scale_change(text: str, last: Change, k: float, *, on_top: bool) -> Resolution:
    """"double that" (k=2, instead of the change), "half as much again" (k=0.5, on top):
    the change in effect k times as big: its amount, its minimum distance (a target, so
    only replaced), or its weight. On top, a speed factor goes to that power, as "a bit
    more" does ("again but half as much" after x1.2 is x1.1 more), and so does a smaller
    one instead of it ("half that"); "double" a x1.5 could be x3 or x2.25, so that is asked
    about."""
    out = []
    for m in last.matches:
        if m.factor is not None and on_top and abs(m.factor - k) < 1e-9:
            # round 19 (val19): "half that again" after half the speed is the same halving again (x0.5), as every
            # writer of our data reads it ("even slower, half again", "slow it down by half again"), not x0.71
            out.append(replace(m, factor=k, text=text, amount_words=f"x{k:g} again"))
            continue
        if m.factor is not None and (on_top or k < 1):  # "half that" of x0.8 is x0.89, as "too much" is
            out.append(replace(m, factor=m.factor ** k, text=text, amount_words=_scaled_words(m, k)))
            continue
        if m.factor is not None:  # "ok now twice that" after half speed: twice the slow-down, or twice the speed?
            times = "twice" if k == 2 else f"{k:g} times"
            return Resolution("nothing", "scale", resolved_from=last.turn_index,
                              explanation=f"{text!r} after {_say_amounts(last.matches)} could mean that change "
                                          f"{times} over (x{m.factor ** k:.2f} of the speed before it: say 'again') "
                                          f"or {times} the speed it has now (say '{times} as fast')")
        if m.min_distance is not None:
            if on_top:
                return Resolution("nothing", "scale", resolved_from=last.turn_index,
                                  explanation=f"{text!r} of a minimum distance is not clear; say the distance, "
                                              "e.g. 'at least 20 cm'")
            out.append(replace(m, min_distance=m.min_distance * k, text=text,
                               amount_words=_scaled_words(m, k)))
        elif m.amount is not None:
            out.append(replace(m, amount=m.amount * k, text=text, amount_words=_scaled_words(m, k), amount_note=""))
        else:
            out.append(replace(m, intensity=m.intensity * k, text=text))
    matches = tuple(out)
    if on_top:
        part = f"{_part_words(k)} of" if _is_fraction(k) else f"{k:g} times"
        return Resolution("apply", "scale", matches, last.turn_index,
                          f"{text!r} adds {part} turn {last.turn_index + 1}'s change: {_say_amounts(matches)}")
    return Resolution("replace", "scale", matches, last.turn_index,
                      f"{text!r} makes turn {last.turn_index + 1}'s change {_part_words(k) if _is_fraction(k) else f'{k:g} times'} as big: "
                      f"{_say_amounts(matches)} "
                      "instead")


def _back_from_here(text: str, last: Change, by_id: dict[str, Feature], scene, object_names: Sequence[str]
                    ) -> Resolution | None:
    """"too far, 1 cm the other way" / "too much, knock a centimetre off that" after a move or a
    change of distance (`_OVERSHOOT`): the opposite of each change by the line's length, on top of
    where the path is now (set 7's and set 8's authors read it so; for a move the path is the one
    "the rest instead" gave). None for a speed or a minimum distance (a factor taken back, a target
    lowered: `_take_back_by` reads those), or a change with no opposite."""
    if any(m.factor is not None or m.min_distance is not None
           or m.feature.template.deformation not in ("cartesian", "object_distance") for m in last.matches):
        return None
    out = []
    for m in last.matches:
        opposite = by_id.get(m.feature.opposite_id or "")
        if opposite is None:
            return None
        other = replace(m, feature=opposite, phrase=opposite.phrases[0], text=text)
        try:
            other = _with_words(other, text, keep_when_plain=False, scene=scene, object_names=object_names)
        except AmountProblem as problem:
            return Resolution("ask_amount", "take_back", resolved_from=last.turn_index, explanation=problem.question,
                              reason=problem.reason)
        if other.amount is None:
            return None
        out.append(other)
    matches = tuple(out)
    return Resolution("apply", "take_back", matches, last.turn_index,
                      f"{text!r} went too far: {_say_amounts(matches)} back from where it is now "
                      f"(turn {last.turn_index + 1} went past it)")


def _take_back_by(text: str, last: Change, by_id: dict[str, Feature], scene, object_names: Sequence[str]
                  ) -> Resolution:
    """"2 cm less" after a change: that much less of it. A change with an amount of its
    own ("go 5 cm lower") is replaced by the difference (3 cm lower, one history entry);
    one without ("go lower") gets the other way by the amount on top."""
    quoted = repr(text)
    out: list[FeatureMatch] = []
    replaced = []
    for m in last.matches:
        try:
            less = _with_words(m, text, keep_when_plain=False, scene=scene, object_names=object_names)
        except AmountProblem as problem:
            return Resolution("ask_amount", "take_back", resolved_from=last.turn_index, explanation=problem.question,
                              reason=problem.reason)
        if less.amount is None:
            return Resolution("nothing", "take_back", resolved_from=last.turn_index,
                              explanation=f"{text!r} is not an amount {describe(m.feature)} can take back")
        if m.min_distance is not None and m.factor is None:
            # "5 cm less" after "keep at least 15 cm from the bowl": the target is lower (at
            # least 10 cm), not a push of 5 cm towards the bowl on top of the 15 cm
            target = m.min_distance - abs(less.amount)
            if target <= 1e-9:
                return Resolution("nothing", "take_back", resolved_from=last.turn_index,
                                  explanation=f"{less.amount_words!r} is all of the minimum distance of "
                                              f"{describe(m.feature)} ({m.min_distance * 100:.1f} cm) or more; "
                                              "say 'undo' to take it back")
            out.append(replace(less, amount=None, min_distance=target))
            replaced.append(True)
            continue
        if m.amount is not None and m.factor is None and m.min_distance is None:
            rest = abs(m.amount) - abs(less.amount)
            if rest <= 1e-9:
                return Resolution("nothing", "take_back", resolved_from=last.turn_index,
                                  explanation=f"{less.amount_words!r} is all of {describe(m.feature)} by "
                                              f"{m.amount_words or m.amount} or more; say 'undo' to take it back")
            out.append(replace(less, amount=rest if m.amount > 0 else -rest))
            replaced.append(True)
            continue
        opposite = by_id.get(m.feature.opposite_id or "")
        if opposite is None:
            return Resolution("nothing", "take_back", resolved_from=last.turn_index,
                              explanation=f"{describe(m.feature)} has no opposite to take {less.amount_words!r} back with")
        out.append(replace(less, feature=opposite, phrase=opposite.phrases[0]))
        replaced.append(False)
    matches = tuple(out)
    if all(replaced) and all(m.min_distance is not None for m in matches):
        targets = ", ".join(f"{describe(m.feature)}: at least {m.min_distance * 100:.1f} cm" for m in matches)
        return Resolution("replace", "take_back", matches, last.turn_index,
                          f"{quoted} lowers the minimum distance by {matches[0].amount_words}: {targets} "
                          f"instead (turn {last.turn_index + 1})")
    if all(replaced):
        return Resolution("replace", "take_back", matches, last.turn_index,
                          f"{quoted} takes {matches[0].amount_words} back: {_say(matches)} by the rest "
                          f"instead (turn {last.turn_index + 1})")
    if any(replaced):  # a compound with and without amounts: not one history step either way
        return Resolution("nothing", "take_back", resolved_from=last.turn_index,
                          explanation=f"{quoted} would take back parts of turn {last.turn_index + 1} in different ways; "
                                      "say which change, e.g. '1 cm less up'")
    return Resolution("apply", "take_back", matches, last.turn_index,
                      f"{quoted} takes {matches[0].amount_words} back: {_say(matches)} by it (turn {last.turn_index + 1})")


_WRAP_HEAD = re.compile(r"^\s*(?:(?:ok|okay|now|and|so)[\s,]+)*(?:make\s+(?:it|that)|let'?s\s+(?:do|say|go)|do|go)\s+(?=\S)",
                        re.IGNORECASE)
_WRAP_TAIL = re.compile(r"\s+than\s+(?:that|this|before|last\s+time|now|the\s+last\s+one)\s*[.!]*\s*$", re.IGNORECASE)


def _unwrapped(text: str) -> str:
    """"make it 5 cm more" -> "5 cm more", "1 cm more than that" -> "1 cm more": a follow-up
    said inside a frame (both were refused as not something it can do)."""
    return _WRAP_TAIL.sub("", _WRAP_HEAD.sub("", text)).strip()


_MORE_FROM = re.compile(
    r"^(?:(?:and|ok|okay|now|then|also|but)\s+)*(?:(?:a\s+)?(?:bit|little|tad|touch|lot|fair\s+bit)\s+|even\s+|much\s+|way\s+)?"
    r"(?:more|further|farther)\s+(?:away\s+)?from\s+(?:the\s+|that\s+)?(?P<obj>[a-z][a-z ]*?)"
    r"(?:\s+(?:please|pls|then|too|as\s+well|still))*$")
""""more from the jug" after a change that keeps away from it (alone or in a compound): more of
that part (it asked closer / further / faster near the jug)."""


def _more_from_named(text: str, last: Change | None, object_names: Sequence[str]) -> Resolution | None:
    if last is None:
        return None
    hit = _MORE_FROM.match(normalise(text))
    if hit is None:
        return None
    name = next((n for n in object_names if n.lower() == hit.group("obj") or n.lower().endswith(" " + hit.group("obj"))), None)
    part = [m for m in last.matches if m.feature.object is not None and m.feature.object.name == name
            and m.feature.template.deformation == "object_distance" and "increase" in m.feature.id]
    if name is None or len(part) != 1:
        return None
    small = re.match(r"^(?:(?:and|ok|okay|now|then|also|but)\s+)*(?:a\s+)?(?:bit|little|tad|touch)\b", hit.group(0))
    matches = (_scaled(part[0], SMALL_REPEAT_FRACTION) if small else part[0],)
    return Resolution("apply", "repeat", matches, last.turn_index,
                      f"{text!r} repeats the {name} part of turn {last.turn_index + 1}: {_say(matches)}")


def resolve(text: str, last: Change | None, features: Sequence[Feature], object_names: Sequence[str],
            match: Callable[[str], MatchResult], scene=None) -> tuple[Resolution, MatchResult | None] | None:
    """`read_followup`, then a replacement ("no, left", "I meant the bowl"): the new words
    are matched with `match` and replace the change in effect only when they act.

    Returns the resolution and the match of the replacing words (None otherwise), or None
    when the line is not a follow-up. The session and `replay --rematch` both call this,
    so a recorded follow-up is re-resolved in its context, not matched alone."""
    res = _more_from_named(text, last, object_names)
    if res is not None:
        return res, None
    res = read_followup(text, last, features, object_names, scene)
    if res is None and last is not None and _unwrapped(text) != text:
        res = read_followup(_unwrapped(text), last, features, object_names, scene)
    if res is not None:
        return res, None
    joined = _followup_and_more(text, last, features, object_names, match, scene)
    if joined is not None:
        return joined, None
    rest = replacement_text(text) if last is not None else None
    if rest is None:
        return None
    swap = object_swap(rest, last, features, object_names)
    result = None
    if not swap:
        result = match(rest)
        if result.needs_clarification and not result.out_of_scope and result.reason != "unsupported":
            # "no, 3" (3 what?), "no, I meant the cup" (which way?): ask; the answer replaces
            return Resolution("ask", "replace", resolved_from=last.turn_index,
                              explanation=f"{text!r} replaces {_say(last.matches)} (turn {last.turn_index + 1})"), result
        if result.needs_clarification or result.out_of_scope or not result.features:
            return None
    matches = tuple(swap or result.features)
    if not swap and _only_a_weak_cue(text) and not _same_axis(last.matches, matches):
        return None  # "go left" "actually, faster": speed as well, a fresh correction
    if not swap and [m.feature.id for m in matches] == [m.feature.id for m in last.matches] and _MORE_OF_IT.search(rest):
        # "go left" "no, further left": not enough of the same change, so more of it (a
        # replacement by the same change would leave the motion as it was)
        why = f"{text!r} asks for more of {_say(last.matches)} (turn {last.turn_index + 1}): {_say(matches)} again"
        return Resolution("apply", "repeat", matches, last.turn_index, why), result
    if (not swap and [m.feature.id for m in matches] == [m.feature.id for m in last.matches]
            and all(m.amount is None and m.factor is None and abs(m.intensity - o.intensity) < 1e-9
                    for m, o in zip(matches, last.matches, strict=True))):
        if _INSIST.search(text):
            # "slower" "i said slower": insisting on the change in effect, not enough of it yet (it asked)
            why = f"{text!r} insists on {_say(last.matches)} (turn {last.turn_index + 1}): {_say(matches)} again"
            return Resolution("apply", "repeat", matches, last.turn_index, why), result
        # "higher" "no higher": the change in effect said again, as strong, after a no: "no more of it"
        # or "no, (more) of it"? Asked ("no like way up" says a lot more: replaced by the bigger one) (it replaced the change by itself, moving nothing, and said it had applied it)
        return Resolution("nothing", "replace", resolved_from=last.turn_index,
                          explanation=f"{text!r} names the change in effect ({_say(last.matches)}, turn "
                                      f"{last.turn_index + 1}); say 'more' for more of it, 'stop there' to keep it as "
                                      "it is, or 'undo'"), result
    matches, kept = _keep_amount_the_other_way(matches, last)
    why = f"{text!r} replaces {_say(last.matches)} (turn {last.turn_index + 1}) with {_say(matches)}{kept}"
    return Resolution("replace", "replace", matches, last.turn_index, why), result


def _keep_amount_the_other_way(matches: tuple[FeatureMatch, ...], last: Change) -> tuple[tuple[FeatureMatch, ...], str]:
    """"left 5 cm" then "sorry, I meant right": right by the same 5 cm (it moved the default
    7 cm). Only for one change replaced by its own opposite with no amount of its own: the
    person corrected the way, not the size. Returns the matches and the words that say so."""
    if len(matches) != 1 or len(last.matches) != 1:
        return matches, ""
    new, old = matches[0], last.matches[0]
    if (old.amount is None or new.amount is not None or new.factor is not None or new.min_distance is not None
            or old.feature.opposite_id != new.feature.id):
        return matches, ""
    said = old.amount_words or ""
    return (replace(new, amount=old.amount, amount_words=old.amount_words),), (
        f", by the same amount{f' ({said})' if said else ''}")


_MORE_OF_IT = re.compile(r"\b(?:more|further|farther|even|still|extra|another)\b", re.IGNORECASE)
"""A replacement that says "more" of the change it replaces ("no, further left")."""


def _only_a_weak_cue(text: str) -> bool:
    """"actually, ..." / "wait, ..." / "sorry, ..." without "no", "instead" or "I meant":
    a change of mind only when it is about the same thing as the change in effect."""
    return bool(_WEAK_START.match(text)) and not _STRONG_CUE.search(text)


def _same_axis(before: Sequence[FeatureMatch], after: Sequence[FeatureMatch]) -> bool:
    """Do the new matches change what the old ones changed (the same feature or its
    opposite: "go left" "actually, right" is the other way, "actually, faster" is not)?"""
    touched = {i for m in before for i in (m.feature.id, m.feature.opposite_id) if i}
    return any(m.feature.id in touched for m in after)


def _followup_and_more(text: str, last: Change | None, features: Sequence[Feature], object_names: Sequence[str],
                       match: Callable[[str], MatchResult], scene=None) -> Resolution | None:
    """"again, and 20% slower", "the other way and twice as slow", "1 cm more, then 2 cm to
    the right": a follow-up of the change in effect, then fresh changes, all in one step
    (the follow-up's: on top, or instead of the change in effect). Read whole, the matcher
    kept only the fresh part and dropped the follow-up: half the request. A fresh part that
    does not act makes the whole line a question, never half of it."""
    if last is None or re.search(r"\bbut\b", text, re.IGNORECASE):
        return None  # "the same but to the left": one change said differently, not a sequence (`same_amount`)
    from extract_chat.language.compound import split_clauses

    # the words around the request first: "too much, bring it back up 1 cm, boy" was cut into three parts (round 13)
    text = without_surrounding_words(text)

    parts = split_clauses(text)
    for cut in range(1, len(parts)):
        head = ", ".join(parts[:cut])
        first = read_followup(head, last, features, object_names, scene)
        if first is not None and first.reason == AMBIGUOUS_FOLLOWUP:
            return first  # "half that and 3 cm forward": asked whole, never the fresh part alone
        if first is None or first.action not in ("apply", "replace"):
            continue
        if _WANTED_INSTEAD.match(parts[cut]):
            return None  # "that's the wrong way, I wanted closer to the cup": the rest replaces the change
        results = [match(p) for p in parts[cut:]]
        if any(read_followup(p, last, features, object_names, scene) is not None for p in parts[cut:]):
            return None  # "again and again": not a fresh change after the follow-up
        if len(parts) - cut == 1 and _closing_address(parts[-1], results[-1], object_names):
            # round 23 (val23): "1 cm more, prithee", "another 2 cm, sha": a word of address or courtesy closing the
            # follow-up, in no language the readers know, asked "'sha' is not clear on its own"
            first = replace(first, explanation=f"{first.explanation} ({parts[-1].strip()!r} read as a word of address)")
            return first
        unclear = next((p for p, r in zip(parts[cut:], results, strict=True)
                        if r.needs_clarification or r.out_of_scope or not r.features), None)
        if unclear is not None:
            return Resolution("nothing", "followup_and_more", resolved_from=last.turn_index,
                              explanation=f"{head!r} is a follow-up of turn {last.turn_index + 1}, but {unclear!r} is not "
                                          "clear on its own; say the two in separate lines")
        fresh = tuple(m for r in results for m in r.features)
        said = {m.feature.id for m in first.matches} | {m.feature.opposite_id for m in first.matches}
        if any(m.feature.id in said for m in fresh):
            return None  # "wrong way, make it 2 cm left": the rest says the follow-up again, in words
        matches = first.matches + fresh
        return Resolution(first.action, "followup_and_more", matches, last.turn_index,
                          f"{first.explanation}, then {_say_amounts(fresh)}")
    return None


_NOT_AN_ADDRESS = re.compile(r"\b(?:no|not|nope|nah|never|don'?t|stop|wait|hold|cancel|undo|back|again|other|instead|"
                             r"less|more|too|same|that|this|it|then|and|but|or|with|without|near|around|past|by)\b", re.IGNORECASE)
"""Words that make a closing part more than a word of address: a turn of mind, a stop, a reference or a place."""


def _closing_address(part: str, result: MatchResult, object_names: Sequence[str]) -> bool:
    """Whether the part closing a follow-up is only a word of address or courtesy ("prithee", "bey", "hi"): at most two
    words, which the matcher reads as no motion at all (out of scope: no direction word, no object, nothing it cannot
    do) and none of which turns, stops or places the change (`_NOT_AN_ADDRESS`)."""
    words = part.strip(" ,.!?;:").split()
    return (0 < len(words) <= 2 and result.out_of_scope and not result.unsupported and not result.features
            and not result.offer and not named_objects(part, object_names) and not read_polarity(part, object_names)
            and not _NOT_AN_ADDRESS.search(part) and not re.search(r"\d", part))


def object_swap(text: str, last: Change | None, features: Sequence[Feature], object_names: Sequence[str]
                ) -> tuple[FeatureMatch, ...]:
    """"no, I meant the bowl" after a change about the cup: the same change for the bowl."""
    if last is None:
        return ()
    norm = normalise(text)
    named = named_objects(norm, object_names)
    if not named or _words(_without_names(norm, named)):
        return ()
    return _for_objects(last.matches, named, {f.id: f for f in features}, text)


def _without_names(norm: str, names: Sequence[str]) -> str:
    out = norm
    for name in sorted(names, key=len, reverse=True):
        words = [w for w in name.lower().split() if w not in ("the", "a", "an")]
        out = compiled(r"\b(?:the\s+|a\s+|an\s+)?(?:" + r"\s+".join(map(re.escape, words)) + r")s?\b").sub(" ", out)
        out = compiled(r"\b(?:the\s+|a\s+|an\s+)?" + re.escape(words[-1]) + r"s?\b").sub(" ", out)
    return " ".join(w for w in out.split() if w not in ("the", "a", "an"))


def _for_objects(matches: Sequence[FeatureMatch], names: Sequence[str], by_id: dict[str, Feature], text: str,
                 scene=None) -> tuple[FeatureMatch, ...]:
    out = []
    for m in matches:
        if m.feature.object is None:
            continue
        for name in names:
            f = by_id.get(f"{m.feature.template.id}:{name}")
            if f is not None:  # after a minimum distance, a length is the other object's target too
                out.append(_as_target(m, _with_words(replace(m, feature=f, phrase=f.phrases[0]), text,
                                                     keep_when_plain=True, scene=scene, object_names=names), add=False))
    return tuple(out)


# --- no direction, no object ----------------------------------------------------------

_VAGUE_CUE = re.compile(
    r"\b(?:chang(?:e|es|ed|ing)|adjust\w*|tweak\w*|fix(?:es|ed|ing)?|alter\w*|modif\w*|different(?:ly)?|"
    r"shift(?:s|ed|ing)?|somewhere\s+else|elsewhere|sideways|something\s+about|wrong|not\s+right|isn't\s+right|"
    r"move\s+it|move\s+the\s+(?:arm|path)|nudge\w*|rework|redo\s+the)\b")
_QUANTITY = re.compile(r"\bhow\s+(?:fast|quickly|slowly|high|low|far|close|near)\b")
_AXIS_WORDS = (
    (VERTICAL, re.compile(r"\b(?:height|altitude|elevation|level)\b")),
    (LATERAL, re.compile(r"\b(?:sideways|side\s+to\s+side|laterally)\b")),
    (SPEED, re.compile(r"\b(?:speed|pace|velocity|tempo|how\s+(?:fast|quickly|slowly))\b")),
    (DISTANCE, re.compile(r"\b(?:distance|gap|clearance|space|room)\b")),
)


_LOCATIVE = {"near", "around", "by", "past", "beside", "at", "close", "nearby"}
"""Direction words that also say *where* ("change the path near the bowl")."""


def read_strong_direction(text: str, object_names: Sequence[str], *, locative: bool = True) -> bool:
    """Whether any direction word that is not a weak one ("to", "at") speaks;
    `locative=False` ignores the words that may only say where."""
    norm = _QUANTITY.sub(" ", normalise(text))
    evidence = read_polarity(norm, object_names)
    # "move it!" alone is the hurry idiom (polarity reads it as faster); "move it a bit" /
    # "move it sideways" is a move that names no way, so that reading does not count there
    more_than_idiom = not _only(re.sub(r"\bmove it\b", " ", norm), _FILLER | {"now", "quick", "quickly"})
    return any(not h.weak and (locative or h.words not in _LOCATIVE) and not (h.words == "move it" and more_than_idiom)
               for e in evidence.values() for h in e.hits)


def vague_axis(text: str) -> str | None:
    norm = normalise(text)
    return next((axis for axis, pattern in _AXIS_WORDS if pattern.search(norm)), None)


def names_change_without_direction(text: str, object_names: Sequence[str]) -> bool:
    """"adjust it", "change the distance to the bowl", "the apple": a change, no way.
    Read as the matcher reads it ("give the jug 10 cm of room" is a minimum distance, "take an
    inch off the height" a move down)."""
    norm = normalise(reword_amount_on_a_quantity(reword_clearance(text)))
    named = named_objects(norm, object_names)
    if named and not _words(_without_names(norm, named)):
        return True  # only an object
    cue = bool(_VAGUE_CUE.search(norm) or vague_axis(norm))
    if not cue:
        return False
    mods = parse_modifiers(norm, object_names)
    if mods.factor is not None or mods.implied:
        return False  # "half the speed", "twice as fast": the amount's words give the way
    # read without the amounts, as the matcher does: "shift it right by 2 cm" is "right",
    # not the idiom "right by (the cup)", which names no way
    return not read_strong_direction(mods.residual if mods.count else norm, object_names, locative=False)


_GENERIC = {"it", "this", "that", "the", "path", "motion", "trajectory", "arm", "movement", "move", "moves", "its",
            "how", "goes", "robot", "somehow", "route", "whole", "thing", "something", "do", "about", "can", "you",
            "could", "would", "i", "want", "to", "like", "need", "needs", "should", "be", "is", "go", "else",
            "somewhere", "make", "get", "try", "bit"} | _INTENSITY_WORDS


def is_generic_change(text: str) -> bool:
    """"change it a little", "adjust the path": a change of *the motion* in general, so in
    scope even though it reads like nothing in particular."""
    norm = normalise(text)
    rest = _VAGUE_CUE.sub(" ", norm)
    return bool(_VAGUE_CUE.search(norm)) and _only(rest, _GENERIC)


_REFERRING = re.compile(r"\b(?:it|its|them|that|this|those|these|one|ones|there)\b")
"""Words that refer to an object without naming it: not a line without an object."""


def distance_without_object(text: str, object_names: Sequence[str]) -> int:
    """+1 / -1 for a line that says further / closer but names no scene object; else 0.

    Distance words only count next to an object (`polarity`), so the line is read as
    if it ended with one, after the amount readers' rewording ("knock a centimetre off the
    height" is a move down, not a knock)."""
    norm = normalise(reword_amount_on_a_quantity(reword_heard_numbers(text)))  # "go up to inches": 2 inches
    if not object_names or named_objects(norm, object_names) or _REFERRING.search(norm):
        return 0  # "further from it", "the red one": the object is referred to (`language.references`)
    if absent_objects(mask_objects(norm, object_names), object_names):
        # round 16: "get a bit closer to the bowel" after a change at the bowl was read "closer to the bowl to the
        # bowel" and applied: the line names a thing, one the scope reader answers for (a slip towards it asks)
        return 0
    mods = parse_modifiers(norm, object_names)
    if mods.factor is not None or any(axis == SPEED for axis, _ in mods.implied):
        return 0  # "knock off 25% of the speed": a speed factor (the "off" asked "relative to which object?")
    probe = f"{norm} {object_names[0]}"
    evidence = read_polarity(probe, object_names)
    if set(evidence) != {DISTANCE}:
        return 0
    ev = evidence[DISTANCE]
    if ev.sign == 0 or all(h.weak for h in ev.hits):
        return 0
    return ev.sign


_LAST_DISTANCE_WORD = re.compile(r"\b(?:away|further|farther|closer|nearer|close|near|clear|back\s+off|room|space|"
                                 r"clearance|berth)\b(?!.*\b(?:away|further|farther|closer|nearer|close|near|clear|room|"
                                 r"space|clearance|berth)\b)", re.IGNORECASE)
"""The last distance word of a line ("still too close", "not that close", "more room": the state
and room words as well, which asked "relative to which object?" right after a change of distance
to the bowl)."""


def with_last_object(text: str, last: Change | None, object_names: Sequence[str], *,
                     replacing: bool = False) -> str | None:
    """"another couple of cm away" after "3 cm further from the cup": the line with the object of
    the change in effect put after its distance word ("... away from the cup"), when that change
    is a change of distance to one object only (it asked "relative to which object?" although the
    last turn said it); None otherwise (then it is asked, as before), and for "further" the other way
    of that change ("a little further" after "3 cm closer to the bowl": more of it, or away?) unless
    `replacing`: the words replace the change ("sorry, further": away from the bowl)."""
    if last is None or not last.matches:
        return None
    if any(m.feature.template.deformation != "object_distance" or m.feature.object is None for m in last.matches):
        return None
    objects = {m.feature.object.name for m in last.matches}
    sign = distance_without_object(text, object_names)
    hit = _LAST_DISTANCE_WORD.search(text)
    if len(objects) != 1 or not sign or hit is None:
        return None
    ways = {1 if "increase" in m.feature.id else -1 for m in last.matches}
    if ways != {sign} and re.match(r"f[au]rther", hit.group(0), re.IGNORECASE) and not replacing:
        return None  # "a little further" after "3 cm closer to the bowl": more of it, or away? asked
    # ("as close as you can" after "closer to the jug" is a want: asked which object)
    if hit.group(0).lower() in ("close", "near") and not re.search(r"\b(?:too|as)\s+$", text[:hit.start()], re.IGNORECASE):
        return None  # a bare state word reads one way only after "too" ("still a bit close to the bowl" went closer)
    name = objects.pop()
    return f"{text[:hit.end()]} {'from' if sign > 0 else 'to'} the {name}{text[hit.end():]}"


def may_lack_direction(text: str, object_names: Sequence[str]) -> bool:
    """Cheap, before any matching: could the line be missing a direction or an object?"""
    return bool(distance_without_object(text, object_names) or names_change_without_direction(text, object_names))
