"""Intensity words and explicit amounts: how much, separate from which feature.

LaTTe's grammar uses w = 0.7 for "a bit"/"a little", 1.5 for "much"/"a lot"/"very" and
1.0 otherwise; we add "slightly", "way", "a tiny bit", ... An explicit amount sets the
magnitude instead. Amounts come in these kinds, and every number in a correction must be
one of them, so none is silently lost (`Modifiers.count`, `Modifiers.unknown`):

- a length with a unit ("5 cm lower", "two inches back", "half an inch", "twenty-five
  millimetres", "2,5 cm": a decimal comma), in metres; "about 3 cm" is used as said and
  "2-3 cm" as its middle, "a couple of cm" as 2 cm, each with a `note` saying so;
- a bare number ("up 0.2"): scene units on LaTTe files, whose units are normalised; on
  metric scenes the matcher asks for the unit;
- a speed factor, new speed / old speed ("half the speed" 0.5, "twice as fast" 2,
  "three times slower" 1/3, "slow down by half" 0.5, "20% faster" 1.2, "by a factor of
  2" with a way, "a third slower" 2/3, "at 50% speed" 0.5, "three times the speed" 3);
- a minimum distance ("at least 20 cm from the vase", "keep 15 cm away from X", "never
  closer than 10 cm to X", "don't come within 10 cm of X"): a target for the closest
  approach, not a change ("move 4 cm away from X", without keep/stay/at least, is a change);
- a number with a unit we cannot use ("90 degrees", "2 kg", "3 seconds", "10 cm/s"), or
  words that give no number ("a few cm") or a bound no feature keeps ("within 10 cm of
  X"): asked about (`unknown`, `unclear`).

A factor and a minimum distance also say which way ("half as fast" is slower even though
it says "fast"; "at least ... from" is further even though "at" reads as closer), so they
come with `implied` direction evidence ("a distance of 0.1 more from X" too), and every
amount is left out of the `residual` text, which is what the direction lexicon should read
("right by 0.1" is "right", not the idiom "right by the cup").

Two intensity words need care because they also carry meaning: "far" is an intensity
only before a comparative or a direction ("far higher", "far away"); in "too far from the
cup" it is the correction itself and must reach the embedding. "much" after "so"/"too"
is a complaint ("stop rising so much"), not a request for a big change. A small word wins
over a large one that merely strengthens it ("very slightly" is small).

`strip_modifiers` removes these words before the utterance is embedded: template
phrases carry no intensities or numbers, and "drive a lot closer to X" embeds nearer
"closer to X" without them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import lru_cache

from extract_chat.language.patterns import compiled, guarded
from extract_chat.language.polarity import DISTANCE, SPEED, read_polarity
from extract_chat.language.speed_talk import speed_idiom_spans

W_SMALL, W_PLAIN, W_LARGE = 0.7, 1.0, 1.5

_SMALL = (r"(?:just\s+)?a\s+(?:(?:little|tiny|teeny|teensy|wee|weeny|itsy|very)[\s-]+)*bit|"
          r"(?:just\s+)?the\s+(?:very\s+)?(?:tiniest|littlest|smallest|slightest)[\s-]+(?:little\s+)?bit|a\s+little|slightly|a\s+tad|somewhat|a\s+touch|"
          r"marginally|a\s+(?:smidge(?:n|on)?|hair|whisker|skosh|titch|trifle|shade(?=\s+(?:\w+er|too|close|near|far|high|low|"
          r"fast|quick|slow|more|less)\b)|fraction(?!\s+of))|barely")
"""Small amounts, said loosely: "a bit", "the tiniest bit", "a teeny bit", "a smidgen", "a
whisker", "a fraction" (not "a fraction of the speed"), "a trifle", "a shade" before a degree (round 22, set 22: "a
shade close to the water jug" went CLOSER)."""
_LARGE = (r"a\s+lot|(?<!so\s)(?<!too\s)much|very|way|far(?=\s+(?:more|less|too|away|\w+er)\b)|lots|really|"
          r"significantly|a\s+great\s+deal|considerably|heaps|loads|tons|hugely|substantially")
_SMALL_RE = re.compile(rf"\b(?:{_SMALL})\b", re.IGNORECASE)
_LARGE_RE = re.compile(rf"\b(?:{_LARGE})\b", re.IGNORECASE)

_UNITS_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
                "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen")
_TENS_WORDS = ("twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety")
_UNDER_HUNDRED = (rf"(?:(?:{'|'.join(_TENS_WORDS)})(?:[\s-]+(?:{'|'.join(_UNITS_WORDS[1:10])}))?"
                  rf"|{'|'.join(sorted(_UNITS_WORDS[1:], key=len, reverse=True))})")
_CARDINAL = (rf"(?:a|one|two|three|four|five|six|seven|eight|nine)\s+hundred(?:\s+(?:and\s+)?{_UNDER_HUNDRED}\b)?|"
             r"(?:a|one)\s+(?:hundred|thousand|million|billion|trillion|zillion|gazillion|bazillion)|"
             rf"(?:{'|'.join(_TENS_WORDS)})(?:[\s-]+(?:{'|'.join(_UNITS_WORDS[1:10])}))?"
             rf"|(?:{'|'.join(sorted(_UNITS_WORDS, key=len, reverse=True))})")
"""A number in words, nought to ninety-nine ("five", "twenty-five", "thirty two"), and "a hundred" (a thousand, a
million ...: round 13, "make it a million times faster" was plain "faster", its amount dropped), and the hundreds
("one hundred and thirty": round 18, val18, "at least one hundred and thirty mm from the jug" asked)."""
_LARGE_WORDS = {"hundred": 100.0, "thousand": 1e3, "million": 1e6, "billion": 1e9, "trillion": 1e12, "zillion": 1e12,
                "gazillion": 1e12, "bazillion": 1e12}
_VULGAR = {"½": 0.5, "¼": 0.25, "¾": 0.75, "⅓": 1 / 3, "⅔": 2 / 3, "⅛": 0.125}
_DIGITS = (r"\d+\s+\d+/\d+(?![\d/])|\d*[½¼¾⅓⅔⅛]|"
           r"\d{1,3}(?:,\d{3})+(?![\d,])|\d+,\d{1,2}(?![\d,])|\d+/\d+|\d+(?:\.\d+)?|\.\d+")
"""Digits: "1 1/2" and "1½" (a whole and a fraction), "1,000" (thousands), "2,5" (a
decimal comma: one or two digits after it), "1/2" (a fraction), "2.5", ".5"."""
_HALF = r"(?:\s+and\s+a\s+half)"
_DIGIT_WORD = r"(?:zero|oh|nought|one|two|three|four|five|six|seven|eight|nine)"
_NOT_AFTER_POINT = "".join(rf"(?<!\b{w}\s)" for w in ("the", "that", "this", "a", "one", "some", "any", "each", "what",
                                                           "no", "which", "every", "my", "your", "its", "to", "at"))
_POINT = (rf"(?:(?:{_CARDINAL}|nought|oh)\s+point(?:\s+{_DIGIT_WORD})+"
          rf"|{_NOT_AFTER_POINT}\bpoint(?:\s+{_DIGIT_WORD})+)")
"""A decimal in words: "zero point one", "two point five", "point one" (not "at that
point one more")."""
_PARTS = {"tenth": 0.1, "tenths": 0.1, "hundredth": 0.01, "hundredths": 0.01, "fifth": 0.2, "fifths": 0.2,
          "quarter": 0.25, "quarters": 0.25, "third": 1 / 3, "thirds": 1 / 3, "eighth": 0.125, "eighths": 0.125,
          "sixteenth": 0.0625, "sixteenths": 0.0625}
_PART = rf"(?:(?:{_CARDINAL}|an?|a\s+couple\s+of)[\s-]+(?:{'|'.join(sorted(_PARTS, key=len, reverse=True))})\b)"
"""A fraction in words: "two tenths", "a quarter" (a speed factor when it says which way
first: "a third slower")."""
_NUMERAL = rf"(?:{_POINT}|{_PART}|(?:{_DIGITS}|{_CARDINAL}){_HALF}?)"
_WORDS = (rf"{_PART}\s+of\s+(?:an?\s+)?|\d+/\d+\s+(?:of\s+)?an?\s+|{_NUMERAL}|half\s+(?:an?\s+)?|(?:a\s+)?quarter\s+(?:of\s+)?(?:an?\s+)?|"
          r"(?:a|another)\s+couple(?:\s+(?:more|extra))?(?:\s+of)?|(?:(?:just\s+)?(?:a|an|one))\s+(?:single|whole|full)\s+|"
          r"(?:an?|one)\s+(?:additional|extra|further|last|final)\s+|another|an?")
"""What may stand before a unit: a number, "half a(n)", "a quarter of a(n)", "a couple
of" (read as 2, and said so), "a"/"an"/"another" (one: "an inch", "another centimetre")."""
_BARE_WORDS_RE = rf"(?!one\b(?!\s+(?:and\s+a\s+half|point|tenths?|quarters?|thirds?|fifths?|hundredths?)\b)){_NUMERAL}"
"""What counts as a number on its own ("go up two", "up 0.2"); "a", "one" alone do not
("the other one", "one more time")."""
_UNITS_M = {
    "mm": 0.001, "mms": 0.001, "millimeter": 0.001, "millimetre": 0.001, "millimeters": 0.001, "millimetres": 0.001,
    "cm": 0.01, "cms": 0.01, "centimeter": 0.01, "centimetre": 0.01, "centimeters": 0.01, "centimetres": 0.01,
    "m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0,
    "inch": 0.0254, "inches": 0.0254, '"': 0.0254,
    "foot": 0.3048, "feet": 0.3048, "ft": 0.3048,
}
_OTHER_UNITS = (r"degrees?|deg|°|radians?|rad|kg|kilos?|kilograms?|grams?|g|lbs?|pounds?|seconds?|secs?|s|"
                r"minutes?|mins?|ms|milliseconds?|hz|newtons?|n|steps?|points?|waypoints?")
_UNIT = "|".join(sorted((re.escape(u) for u in _UNITS_M if u != '"'), key=len, reverse=True))
_UNIT_RE = rf"(?:(?:{_UNIT})\b|\")"

_APPROX = r"(?:about|around|roughly|approximately|approx\.?|some|circa|~|more\s+or\s+less|or\s+so)"
_RANGE_RE = re.compile(
    rf"(?<![\w.])(?:between\s+(?P<lo>{_NUMERAL})\s*(?:{_UNIT_RE})?\s+and\s+(?P<hi>{_NUMERAL})"
    rf"|(?P<lo2>{_NUMERAL})\s*(?:{_UNIT_RE})?\s*(?:-|–|to|or)\s*(?P<hi2>{_NUMERAL}))\s*-?\s*(?P<unit>{_UNIT_RE})",
    re.IGNORECASE)
"""A range of lengths ("2-3 cm", "2 to 3 cm", "between 2 and 3 cm"): read as its middle."""
_VAGUE_RE = re.compile(rf"(?<![\w.])(?P<num>a\s+few|several|a\s+number\s+of|some|a\s+handful\s+of)\s+(?P<unit>{_UNIT_RE})",
                       re.IGNORECASE)
_SPEED_UNIT_RE = re.compile(
    rf"(?<![\w.])(?P<num>{_NUMERAL}|an?)\s*-?\s*(?P<unit>{_UNIT_RE})\s*(?:/\s*s(?:ec)?\b|per\s+sec(?:ond)?\b|an?\s+sec(?:ond)?\b)",
    re.IGNORECASE)
_IN_PHRASE = (r"(?:the|a|an|this|that|these|those|my|your|his|her|its|our|their|front|between|each|every|all|"
              r"one|two|three|four|five|order|case|total|line|place|half|fact|general|particular|which|what|some|any|"
              r"it|there|here|steps?|stages?|parts?|goes|go|turn|turns|time|seconds?|secs?|a\s+row|mind|\d)")
"""Words "in" takes as a preposition ("2 in the middle", "3 in total", "2 in steps")."""
_INCH_RE = re.compile(rf"(?<![\w.])(?P<num>{_DIGITS})(?:in\b|\s*in(?=\s*(?:[.,;!?]|$)|\s+(?!{_IN_PHRASE}\b)[a-z]))",
                      re.IGNORECASE)
"""Inches as "in": glued to the number ("2in"), or where "in" does not start a phrase: at the end,
before punctuation or any word a preposition "in" does not take ("up 2 in", "2 in higher", "back
2.5 in please": it asked "2.5 what?"; not "2 in the middle", "3 in total")."""
_UNIT_GAP = r"(?:(?<=[^a-z])\s*-?\s*|\s+-?\s*|\s*-\s*)"
"""Between a number and its unit: none after a digit ("5cm"), a space or a hyphen after a word
("five cm", "an inch"): "I am too low" is no metre ("a" + "m")."""
_LENGTH_RE = re.compile(rf"(?<![\w.])(?P<num>{_WORDS}){_UNIT_GAP}(?:(?P<more>more|extra)\s+)?"
                        rf"(?P<unit>{_UNIT_RE})"
                        rf"(?P<half>{_HALF})?", re.IGNORECASE)
"""A length: "5 cm", "five centimetres", "half an inch", "an inch and a half", and in a
follow-up "2 more cm"."""


def length_unit(words: str) -> str | None:
    """The unit a length is said in ("5 cm": "cm", "five centimetres": "centimetres"), or None."""
    m = _LENGTH_RE.search(words)
    return m.group("unit").lower() if m else None
_OTHER_RE = re.compile(rf"(?<![\w.])(?P<num>{_NUMERAL})\s*-?\s*(?P<unit>(?:{_OTHER_UNITS})\b|°)(?!\s+{_DIGIT_WORD}\b)",
                       re.IGNORECASE)
_SCENE_UNITS_RE = re.compile(rf"(?<![\w.])(?P<num>{_NUMERAL})\s*(?:scene\s+|normali[sz]ed\s+)?units?\b", re.IGNORECASE)
"""A number in "units" ("raise the path 0.15 units"): the scene's own units, a bare number
(it was asked about as a unit no feature uses; on a metric scene a bare number asks which unit)."""
_BARE_RE = re.compile(rf"(?<![\w.])(?P<num>{_BARE_WORDS_RE})(?![\w.]*\d)\b", re.IGNORECASE)

_FAST = r"fast(?:er)?|quick(?:er|ly)?|speedy|speedier|rapid(?:ly)?"
_SLOW = r"slow(?:er|ly)?"
_TIMES = rf"(?P<n>{_NUMERAL})\s*(?:x|times)"
_RELATIVE_DISTANCE_RE = re.compile(
    r"\b(?:(?:twice|thrice|half|(?:\d+(?:\.\d+)?|two|three|four|five|ten)\s*(?:x|times))\s+as\s+(?:far|close|near|high|low)|"
    r"(?:double|halve|triple|half)\s+(?:the\s+)?(?:distance|gap|clearance|height))\b", re.I)
"""A factor of a distance or height ("twice as far from the cup", "halve the distance"):
asked about, since the features change a distance by an amount."""
_SPEED_NOUN = r"(?:speed|pace|velocity|tempo|revs|rpm|bpm)"  # round 15: "double the bpm" was refused
_OWNER = (r"(?:(?:the|its|it'?s|your|his|her|their|our|my|this|that|overall|current|normal|original|usual|present|"
          r"(?:the\s+)?(?:robot|arm|gripper|motion|movement)s?|(?:the\s+)?[a-z]+'s)\s+)*")
"""Whose speed, said before the noun ("double its speed", "halve the robot's pace", "triple your
current speed"): one group for every speed-noun pattern ("double its speed" was asked "which
way?" and "double its pace" refused, since only "the" was allowed there)."""
_SPEED_NP = rf"{_OWNER}{_SPEED_NOUN}"
_FRACTIONS = {"half": 0.5, "a half": 0.5, "one half": 0.5, "a third": 1 / 3, "one third": 1 / 3, "a quarter": 0.25,
              "one quarter": 0.25, "quarter": 0.25, "a fifth": 0.2, "a tenth": 0.1, "two thirds": 2 / 3,
              "three quarters": 0.75, "three-quarters": 0.75, "three quarter": 0.75, "three-quarter": 0.75}
_FRACTION = "|".join(sorted((re.escape(k).replace(r"\ ", r"\s+") for k in _FRACTIONS), key=len, reverse=True))
_FRACTION = rf"{_FRACTION}|(?:{_CARDINAL})\s+(?:{'|'.join(sorted(_PARTS, key=len, reverse=True))})\b|(?<![\d.])[1-9]/[1-9]\d?(?![\d/])"
"""A fraction: the named ones, any count of parts ("four fifths", "three tenths"), whose
value `_fraction` reads (they were asked about: "'four fifths' doesn't say how much"), and one in
digits ("at 3/4 speed", "2/3 of the speed": asked which way, the digits read as a bare number)."""


def _fraction(raw: str) -> float:
    said = " ".join(raw.lower().split())
    return _FRACTIONS[said] if said in _FRACTIONS else _number(said)
_NOT_BEFORE_A_PART = ("the", "first", "second", "third", "last", "top", "bottom", "other", "back", "front", "lower",
                      "upper", "this", "that", "its", "my", "your", "and", "an", "a", "one", "by", "in", "of", "into",
                      "latter", "former", "each", "either", "next", "final")
_NOT_A_CHANGE_NOUN = r"(?!\s*(?:increase|boost|gain|reduction|decrease|drop|cut|change|up|down)\b)"
_TOO_BY_HALF = "".join(rf"(?<!\btoo\s{w}\s)" for w in ("slow", "fast", "quick", "high", "low", "close", "near", "far",
                                                              "slowly", "quickly", "clever", "cautious", "careful"))
"""safety10: "too slow by half" is the idiom of a degree (far too slow), no half."""
_PART_OFF_VERB = (r"take[sn]?|taking|took|knock(?:s|ed|ing)?|shave[sd]?|shaving|trim(?:s|med|ming)?|cut(?:s|ting)?|"
                  r"chop(?:s|ped|ping)?|lop(?:s|ped)?|shed(?:s|ding)?|remove[sd]?|removing|lose|loses|losing|lost|"
                  r"drop(?:s|ped|ping)?|strip(?:s|ped|ping)?|slash(?:es|ed|ing)?|sacrifice[sd]?|give\s+up|dock(?:s|ed)?")
"""Verbs of taking a part away ("lose a third of the speed": x2/3, not x1/3)."""
_FACTOR_PATTERNS: list[tuple[re.Pattern, object]] = [
    (re.compile(rf"\b(?:twice|double)\s+(?:as\s+)?(?:{_FAST})(?:\s+as\s+(?:now|before|that))?\b"
                rf"|\b(?:twice|double)\s+{_SPEED_NP}\b", re.I), 2.0),
    (re.compile(rf"\b(?:triple|treble|thrice)\s+{_SPEED_NP}\b|\bthrice\s+as\s+(?:{_FAST})\b", re.I), 3.0),
    (re.compile(rf"\b(?:twice|double)\s+as\s+(?:{_SLOW})\b", re.I), 0.5),
    (re.compile(rf"\bhalve\s+{_SPEED_NP}\b", re.I), 0.5),
    # round 22 (val22): the time itself halved or doubled ("too slow, halve the time" went faster by the usual step)
    (re.compile(r"\bhalve\s+(?:the\s+|its\s+)?(?:time|duration|run\s*time|cycle\s*time)\b", re.I), 2.0),
    (re.compile(r"\bdouble\s+(?:the\s+|its\s+)?(?:time|duration|run\s*time|cycle\s*time)\b", re.I), 0.5),
    # "cut the speed in half" (the factor was dropped: a plain slower x0.67 was applied)
    (re.compile(rf"\b(?:cut|drop|reduce|bring|take|knock|slash)\s+{_SPEED_NP}\s+"
                rf"(?:down\s+)?(?:in|by)\s+(?:a\s+)?half\b", re.I), 0.5),
    (re.compile(rf"\bhalf\s+again\s+as\s+(?:{_FAST})\b", re.I), 1.5),
    (re.compile(rf"\bhalf\s+(?:{_SPEED_NP}|as\s+(?:{_FAST}))\b", re.I), 0.5),
    # "a third as fast", "two thirds as quick": the new speed as a fraction of the old
    (re.compile(rf"\b(?P<frac>{_FRACTION})\s+as\s+(?:{_FAST})\b", re.I), "fraction_of"),
    # "take twice as long", "in half the time", "three times the time": a factor of the
    # duration, so the speed changes by its inverse
    # (after a word of taking time: "half the time it hits the cup" is how often)
    (re.compile(rf"\b(?:take[sn]?|taking|took|last(?:s|ing)?|in|within)\s+(?:(?:about|roughly|only|just)\s+)?"
                rf"(?P<n>twice|double|triple|thrice|half|{_FRACTION}|{_NUMERAL}\s*(?:x|times))\s+"
                r"(?:as\s+long|(?:of\s+)?the\s+(?:time|duration))\b", re.I), "duration"),
    # "take 50% longer", "30% less time", "finish 20% sooner": the duration changes by that many per
    # cent, so the speed by its inverse (it asked which way)
    (re.compile(rf"\b(?:take[sn]?|taking|took|last(?:s|ing)?)\s+(?:(?:about|roughly|only|just)\s+)?"
                rf"(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)\s+(?P<way>longer)\b", re.I),
     "duration_percent"),
    (re.compile(rf"(?<![\w.])(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)\s+"
                r"(?P<way>more\s+time|less\s+time|sooner|earlier)\b", re.I), "duration_percent"),
    # amounts11: a part taken off the speed ("a quarter off the speed", "20% off the pace", "lose a third of the
    # speed", "shave 10 percent off its speed"): slower by that part; "of" needs the verb of taking ("a third of
    # the speed" alone is the new speed, below)
    (re.compile(rf"\b(?:(?P<verb>{_PART_OFF_VERB})\s+(?:off\s+|away\s+)?(?:(?:about|around|roughly|some|maybe|like|just|only)\s+)?)?"
                rf"(?:(?P<frac>{_FRACTION})|(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b))\s+"
                rf"(?P<prep>off|of)\s+(?:of\s+)?{_SPEED_NP}\b{_NOT_A_CHANGE_NOUN}", re.I), "part_off"),
    # "at a quarter of the speed", "three-quarter speed": the new speed as a fraction of the old
    (re.compile(rf"\b(?P<frac>{_FRACTION})\s+(?:of\s+)?"
                rf"{_SPEED_NP}\b{_NOT_A_CHANGE_NOUN}", re.I), "fraction_of"),
    # "a third slower", "a quarter faster": the speed changes by that fraction
    (re.compile(rf"\b(?P<frac>{_FRACTION})\s+(?P<dir>{_FAST}|{_SLOW})\b", re.I), "fraction"),
    (re.compile(rf"(?<![\w.]){_TIMES}\s+(?:as\s+)?(?P<dir>{_FAST}|{_SLOW})\b", re.I), "times"),
    # "three times the speed", "at 2x speed": the new speed in multiples of the old
    (re.compile(rf"(?<![\w.]){_TIMES}\s+{_SPEED_NP}\b{_NOT_A_CHANGE_NOUN}",
                re.I), "times_of"),
    (re.compile(rf"\b(?:by\s+)?a\s+factor\s+of\s+(?P<n>{_NUMERAL}|{_FRACTION})\b", re.I), "factor_of"),
    # "at 50% speed", "80 percent of the current speed": the new speed in per cent of the old
    (re.compile(rf"(?<![\w.])(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)\s+(?:of\s+)?"
                rf"{_SPEED_NP}\b{_NOT_A_CHANGE_NOUN}", re.I),
     "percent_of"),
    # "slow down to 80%", "at 150%": the new speed, when the line is about speed
    (re.compile(rf"\b(?:to|at)\s+(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)"
                rf"(?!\s*(?:faster|slower|quicker|more|less)\b)", re.I), "percent_to"),
    # "x2 faster", "×3 slower"
    (re.compile(rf"(?<![\w.])[x×]\s*(?P<n>{_DIGITS})\s+(?:as\s+)?(?P<dir>{_FAST}|{_SLOW})\b", re.I), "times"),
    (re.compile(rf"(?<![\w.])(?P<n>{_DIGITS})\s*×\s*(?:as\s+)?(?P<dir>{_FAST}|{_SLOW})\b", re.I), "times"),
    # "speed it up 1.5x", "slow down x2", "2 times slower" said before: a factor on its
    # own takes its way from the line's speed words (none or both: asked about)
    (re.compile(rf"(?<![\w.])(?P<n>{_DIGITS})\s*[x×](?![\w.])", re.I), "times_bare"),
    (re.compile(rf"(?<![\w.])[x×]\s*(?P<n>{_DIGITS})(?![\w.%])", re.I), "times_bare"),
    (re.compile(rf"(?<![\w.])(?P<n>{_DIGITS})\s+times\b(?!\s+(?:as|the|its)\b)", re.I), "times_bare"),
    # mend12: a part added, said with a verb of adding and no noun ("too slow, add 10%", "bit sluggish, add
    # another 15%"): asked "I can't use '10%'"; the rest of the line must be about speed and say faster
    # (`_factor_value`), else the plain reader below asks as before ("too fast, add 10%": which?)
    (re.compile(rf"\b(?:add(?:s|ed|ing)?|plus|tack\s+on|throw\s+in|bump\s+it(?:\s+up)?(?:\s+by)?)\s+"
                rf"(?:(?:another|an?\s+extra|extra|an\s+additional|about|around|roughly|maybe|like|just|only|some|say)\s+)*"
                rf"(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)(?:\s+(?:more|extra))?"
                rf"(?!\s*(?:to|of|off|on|from|onto|in|for)\b)(?!\s+(?:{_FAST}|{_SLOW})\b)", re.I), "percent_add"),
    # (and "10% off" in a line about speed, "a touch slower, 10% off": taken off the speed, slower)
    (re.compile(rf"(?<![\w.])(?:by\s+)?(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)"
                rf"(?:\s+(?P<dir>{_FAST}|{_SLOW})|(?P<off>\s+off\b(?!\s+(?:of\s+)?(?:the|its|it|this|that|your|my|our|his|her)\b)))?",
                re.I), "percent"),
    # "slow down by half", "speed up by a third": the speed changes by that fraction
    # (safety10: not the idiom "too slow by half", far too slow: it went SLOWER by half)
    (re.compile(rf"{_TOO_BY_HALF}\bby\s+(?:a\s+|one\s+)?(?P<part>half|third|quarter|fifth|tenth)\b(?!\s+(?:an?|of)\b|\s*-?\s*{_UNIT_RE})",
                re.I), "half"),  # not "by a quarter inch" (a length)
    # "slower near the bowl, about half": a part of the speed said alone at the end of its part, after
    # a part about speed (the default x0.67 was applied and the half dropped)
    # (not a part of something: "in the second half", "the top half", "and a half", "in half")
    (re.compile(r"(?=(?:a\s+|one\s+)?(?:half|third|quarter|fifth|tenth)\b)(?<![\w'])" + "".join(rf"(?<!\b{w}\s)" for w in _NOT_BEFORE_A_PART)
                + r"(?:(?:a|one)\s+)?(?P<part>half|third|quarter|fifth|tenth)\b(?=\s*(?:[,.;!?]|$))", re.I), "part_alone"),
]
"""Speed factors, most specific first (a span taken by one is not read again)."""
_SLOWER_WORDS = re.compile(r"\b(?:slow(?:er|ly|ing|s|ed)?|reduc(?:e|es|ed|ing)|cut(?:ting)?|decreas(?:e|es|ed|ing)|lower|"
                           r"drop|less|decelerat(?:e|es|ed|ing)|"
                           # verbs of taking some off ("trim the pace by about 10%": asked which way)
                           r"trim(?:s|med|ming)?|shav(?:e|es|ed|ing)|lessen(?:s|ed|ing)?|shrink(?:s|ing)?|"
                           r"diminish(?:es|ed|ing)?|knock(?:s|ed|ing)?|chop(?:s|ped|ping)?|lop(?:s|ped)?|"
                           r"(?:scale|dial|tone|turn|bring|wind|throttle)(?:s|d|ed|ing)?\s+(?:it\s+|the\s+speed\s+)?(?:back|down))\b",
                           re.I)
_FASTER_WORDS = re.compile(rf"\b(?:{_FAST}|speed(?:ing)?\s+(?:it\s+|things\s+|this\s+)?up|increas(?:e|es|ed|ing)|raise|"
                           r"more|boost(?:ing)?|accelerat(?:e|es|ed|ing)|quicken(?:ing)?|hurry|"
                           r"bump(?:s|ed|ing)?|add(?:s|ed|ing)?|"
                           r"(?:crank|ramp|turn|dial|wind)(?:s|ed|ing)?\s+(?:it\s+|the\s+speed\s+)?up)\b", re.I)
_SLOW_WAY = re.compile(r"\b(?:slow(?:er|ly|ing|s|ed)?|decelerat(?:e|es|ed|ing))\b", re.I)
_FAST_WAY = re.compile(rf"\b(?:{_FAST}|speed(?:ing)?\s+(?:it\s+|things\s+|this\s+)?up|accelerat(?:e|es|ed|ing)|"
                       r"quicken(?:ing)?|hurry)\b", re.I)
"""The speed words that say a way by themselves; "more", "less", "cut", "raise" only when
these are silent or say both."""
_LESS_SLOW = re.compile(r"\b(?:less|not\s+(?:as|so)|no\s+longer\s+(?:as|so)?)\s+slow(?:ly)?\b", re.I)
_LESS_FAST = re.compile(rf"\b(?:less|not\s+(?:as|so)|no\s+longer\s+(?:as|so)?)\s+(?:{_FAST})\b", re.I)
_SPEED_CONTEXT = re.compile(rf"\b(?:speed|pace|velocity|{_FAST}|slow(?:er|ly|ing|s|ed)?|slow\s+down|speed\s+up|"
                            r"accelerat\w*|decelerat\w*)\b", re.I)

_GOOD = r"(?:\s+(?:a\s+)?(?:good|full|solid|safe|clear|generous))"
"""Words that stress a minimum without changing it ("stay a good 20 cm away", "give the
bowl a full 10 cm")."""
_STAY = (r"(?:keep(?:s|ing)?|stay(?:s|ing)?|remain(?:s|ing)?|be(?:ing)?|hold(?:s|ing)?|maintain(?:s|ing)?|"
         r"leav(?:e|es|ing))(?:\s+(?:it|yourself|the\s+(?:arm|gripper|path|robot|hand)))?")
_NEVER = (r"(?:never|not|no|don'?t|doesn'?t|do\s+not|does\s+not|shouldn'?t|should\s+not|mustn'?t|must\s+not|"
          r"won'?t|will\s+not|can'?t|cannot|can\s+not|mayn'?t|isn'?t|aren'?t|mustnt|shouldnt|dont|doesnt|wont|cant)")
_APPROACH_VERB = (r"(?:(?:ever\s+)?(?:get(?:s|ting)?|got|come(?:s)?|coming|came|go(?:es)?|going|went|move(?:s|d)?|moving|"
                  r"be|being|is|are|pass(?:es|ed)?|passing|stray(?:s|ed)?|drift(?:s|ed)?|wander(?:s|ed)?)\s+)")
"""A negation and a verb of approach before "closer than" / "within" ("never gets closer than",
"shouldn't come within": they were read as a maximum, or not at all, and asked)."""
_MIN_BEFORE = re.compile(
    r"(?:at\s+(?:the\s+)?(?:very\s+)?least|at\s+(?:a\s+)?minimum|no\s+less\s+than|not\s+less\s+than|a\s+minimum\s+of|"
    r"minimum(?:\s+of)?|>=|≥|"
    # a negated "less than" / "under" ("never less than 165 mm from the cup", "not under 15 cm"):
    # a minimum, where "less than 10 cm from" alone is a maximum
    rf"{_NEVER}\s+(?:ever\s+)?{_APPROACH_VERB}?(?:any\s+)?(?:less\s+than|under|below|fewer\s+than)|"
    r"(?:a\s+)?min(?:imum|\.)?\s+(?:distance|clearance|gap|separation)\s+(?:of\s+)?|"
    rf"{_NEVER}\s+(?:ever\s+)?{_APPROACH_VERB}?(?:any\s+)?(?:closer|nearer)\s+than|"
    rf"{_NEVER}\s+(?:ever\s+)?{_APPROACH_VERB}?within|"
    rf"{_STAY}\s+(?:more|further|farther)\s+than|{_STAY}\s+over|"
    rf"{_STAY}\s+(?:an?\s+)?(?:distance|clearance|gap|separation)\s+of|{_STAY}\s+an?|{_STAY})"
    rf"(?:\s+{_APPROX})?{_GOOD}?\s*$", re.I)
"""The words before a minimum distance ("at least", "keep", "never closer than", "don't
come within", "a minimum clearance of", "stay a good")."""
_MIN_AFTER = re.compile(
    r"^\s*(?P<bound>(?:or\s+(?:more|further|farther|greater|over)|at\s+(?:the\s+)?(?:very\s+)?least|"
    r"at\s+(?:a\s+|the\s+)?minimum|minimum|min\.?)\s*,?\s+)?"
    r"(?:(?:away|clear)\s+|(?:of\s+)?(?:distance|clearance|gap|space|room|separation|margin|buffer)\s+)?"
    r"(?:from|of|to|between|around|off(?:\s+of)?)\b", re.I)
"""After a minimum's amount: what it is kept from ("from", "off": "keep at least 6 inches off the
jug" was read as a change 15 cm CLOSER), with the bound itself when it is said after the amount
("five inches or more from the jug", "16 cm minimum distance to the bowl", "15 cm min from the
cup", "a good 16 cm at least from the cup": asked which way, or moved 15 cm further as a change):
that bound alone makes the amount a minimum."""
_CHANGE_WORDS = re.compile(r"\b(?:more|less|further|farther|closer|nearer|extra)\b", re.I)

_REPEAT = re.compile(
    r"^(?:(?:and|please|ok|okay|so|just|now|then|go|move|push|take|give|yet|do|it|that|same|again,?|by)\s+)*"
    r"(?:another|more|again,?|extra|further|a\s+further|an\s+extra|additional|an\s+additional|"
    r"(?:(?:a|one|the)\s+)?(?:last|final))?(?:\s+by)?"
    r"\s*(?:<n>)\s*(?:more|again|extra|further)?"
    r"(?:\s+(?:please|again|more|too|then|of\s+(?:that|it|this)|on\s+top(?:\s+of\s+(?:that|it|this))?|this\s+time))*$", re.I)
"""A line that is an amount and words of repeating only ("another 2 cm", "and one final centimetre",
"just one more cm of that": it set the amount to 1 cm, less than before)."""


@dataclass(frozen=True)
class Quantity:
    """One amount found in the text: what kind, its value, and where it is."""

    kind: str
    """length | number | factor | unknown (a unit no feature uses) | unclear (words that
    give no number, or a bound we cannot keep: asked about, `note` says why)"""
    value: float
    words: str
    span: tuple[int, int]
    at_least: bool = False
    """A minimum distance ("at least 20 cm from"); the span then covers its words."""
    note: str = ""
    """How the words were read when that is not plain ("'about 3 cm' is approximate:
    used 3 cm"), or, for `unclear`, the question to ask."""
    distance_side: int = 0
    """+1 / -1 when the words around the amount say more / less distance ("a distance of
    0.1 more from X"); the span then covers them."""


@dataclass(frozen=True)
class Modifiers:
    intensity: float = W_PLAIN
    amount_m: float | None = None
    """A length with a unit, in metres (a change, or the minimum when `at_least`)."""
    words: tuple[str, ...] = ()
    """The words that set intensity or amount, as typed (for explanations)."""
    number: float | None = None
    """A bare number without a unit (a change, or the minimum when `at_least`)."""
    factor: float | None = None
    """A speed factor: new speed / old speed."""
    at_least: bool = False
    unknown: str | None = None
    """The words of an amount whose unit no feature uses ("90 degrees")."""
    count: int = 0
    """How many amounts the text holds; more than one for one feature is asked about."""
    repeat: bool = False
    """The text is an amount and "more"/"another"/"again" only ("5 cm more"): a follow-up
    that repeats the previous correction by this amount."""
    implied: tuple[tuple[str, int], ...] = ()
    """Direction evidence (axis, side) the amount's words carry ("half as fast": slower)."""
    residual: str = ""
    """The text without its amounts (a factor leaves "speed", a minimum distance "away
    from"), for the direction lexicon: "right by 0.1" reads as "right", not the idiom
    "right by (the cup)"."""
    notes: tuple[str, ...] = ()
    """How amounts were read when that is not plain (approximate, a range, "a couple")."""
    unclear: str | None = None
    """The question to ask about an amount that gives no number ("a few cm") or a bound
    no feature keeps ("within 10 cm of the cup")."""

    @property
    def has_amount(self) -> bool:
        return self.count > 0


_WORD_VALUES = ({w: i for i, w in enumerate(_UNITS_WORDS)} | {w: 20 + 10 * i for i, w in enumerate(_TENS_WORDS)}
                | {"oh": 0, "nought": 0})


def _number(raw: str) -> float:
    """The value of a number as typed: digits (with a decimal or thousands comma, or a
    fraction), words ("twenty-five"), "... and a half", "half a", "a quarter of an",
    "a couple of", "a"/"an"."""
    raw = " ".join(raw.lower().replace("-", " ").split())
    if re.match(r"\d+/\d+ ", raw):  # "3/4 of an" (inch), "1/2 a" (cm): the fraction
        raw = re.sub(r"\s+(?:of\s+)?an?$", "", raw)
    if any(w in _PARTS for w in raw.split()):  # "three quarters of an" (inch) is three quarters
        raw = re.sub(r"\s+of(?:\s+an?)?$", "", raw)
    if (large := re.fullmatch(r"(?:a|one) ([a-z]+)", raw)) and large.group(1) in _LARGE_WORDS:
        return _LARGE_WORDS[large.group(1)]
    if (hundreds := re.fullmatch(r"([a-z]+) hundred(?: (?:and )?([a-z ]+))?", raw)) and (
            hundreds.group(1) in ("a", "one") or _WORD_VALUES.get(hundreds.group(1), 0) > 0):
        rest = hundreds.group(2)
        if rest is None or all(w in _WORD_VALUES for w in rest.split()):
            return 100.0 * (1 if hundreds.group(1) in ("a", "one") else _WORD_VALUES[hundreds.group(1)]) + float(
                sum(_WORD_VALUES[w] for w in (rest or "").split()))
    words = raw.split()
    if len(words) == 4 and words[:3] == ["a", "couple", "of"] and words[3] in _PARTS:  # "a couple of tenths"
        return 2 * _PARTS[words[3]]
    if len(words) == 2 and words[1] in _PARTS:  # "two tenths", "a quarter"
        count = 1.0 if words[0] in ("a", "an") else float(_WORD_VALUES.get(words[0], 0))
        return count * _PARTS[words[1]]
    if " point " in f" {raw} ":  # "zero point one", "point one"
        whole, _, digits = f" {raw}".partition(" point ")
        whole = whole.strip() or "nought"
        head = 0.0 if whole in ("oh", "nought") else float(sum(_WORD_VALUES[w] for w in whole.split()))
        tail = "".join(str(_WORD_VALUES.get(w, 0)) for w in digits.split())
        return head + float(f"0.{tail}")
    half = 0.0
    if raw.endswith(" and a half"):
        raw, half = raw[: -len(" and a half")], 0.5
    if raw in ("a", "an", "another") or re.fullmatch(r"(?:a|an|one|just\s+one|just\s+a)\s+(?:single|whole|full)", raw) \
            or re.fullmatch(r"(?:an?|one)\s+(?:additional|extra|further|last|final)", raw):
        return 1.0  # "an inch", "a single centimetre", "one whole inch"
    if raw[-1:] in _VULGAR:  # "1½"
        return float(raw[:-1] or 0) + _VULGAR[raw[-1]]
    if re.fullmatch(r"\d+ \d+/\d+", raw):  # "1 1/2"
        whole, frac = raw.split(" ")
        top, bottom = frac.split("/")
        return float(whole) + float(top) / float(bottom) if float(bottom) else float("nan")
    if raw == "half" or raw.startswith("half "):
        return 0.5
    if "quarter" in raw:
        return 0.25
    if raw.startswith(("a couple", "another couple")):
        return 2.0
    words = raw.split()
    if words and all(w in _WORD_VALUES for w in words):
        return float(sum(_WORD_VALUES[w] for w in words)) + half
    if re.fullmatch(r"\d+/\d+", raw):
        top, bottom = raw.split("/")
        return float(top) / float(bottom) + half if float(bottom) else float("nan")
    if re.fullmatch(r"\d{1,3}(?:,\d{3})+", raw):
        return float(raw.replace(",", "")) + half
    return float(raw.replace(",", ".")) + half


def _free(taken: list[bool], span: tuple[int, int]) -> bool:
    return not any(taken[span[0]:span[1]])


def _take(taken: list[bool], span: tuple[int, int]) -> None:
    for i in range(*span):
        taken[i] = True


_CLAUSE_CUT = re.compile(r"[,;]|\b(?:and|then|but|while|plus)\b", re.I)


def _clause(text: str, span: tuple[int, int]) -> str:
    """The part of a compound a factor stands in: its way comes from that part's speed
    words ("go lower and speed it up 1.5x": "lower" is the other part's)."""
    cuts = [m for m in _CLAUSE_CUT.finditer(text)]
    start = max((c.end() for c in cuts if c.end() <= span[0]), default=0)
    end = min((c.start() for c in cuts if c.start() >= span[1]), default=len(text))
    return text[start:end]


_AMOUNT_ONLY_WORDS = re.compile(r"^(?:\s|\b(?:more|less|extra|still|again|even|please|on|top|of|that|this|it|a|bit|"
                                r"little|and|another|further|by|than|now|then|yet|or|so|"
                                # hedges before an amount added to a speed change ("a hair slower, like 10%",
                                # "quicker, something like 20 percent": asked "can't use '10%'")
                                r"maybe|perhaps|say|let'?s|like|something|about|around|roughly|approximately|"
                                r"probably|i'?d|i|guess|think|reckon|call|ish|thanks|mate)\b|[-:]|\.\.\.)*$", re.I)


def _speed_line_for(text: str, clause: str, m: re.Match) -> str | None:
    """The whole line, as the clause of an amount that stands alone in its part ("a bit
    faster still, 20% more": it was asked about, since "20% more" names no speed), when every
    other part of the line is about speed (by the amount reader's speed words or the direction
    lexicon: "a touch snappier, maybe 15%") and its own part says nothing but the amount,
    "more"/"less"/"still" and hedges; else None (then it is asked about: "go left, 20% more")."""
    own = clause.replace(m.group(0), " ")
    if not _AMOUNT_ONLY_WORDS.match(own):
        return None
    others = [c for c in _CLAUSE_CUT.split(text.replace(clause, " ", 1)) if c.strip(" .!?")]
    if not others or not all(_SPEED_CONTEXT.search(c) or SPEED in read_polarity(c) for c in others):
        return None
    return text


_TOO_FAST = re.compile(rf"\btoo\s+(?:(?:damn|darn|bloody|much|very)\s+)?(?:{_FAST})\b", re.I)
_TOO_SLOW = re.compile(rf"\btoo\s+(?:(?:damn|darn|bloody|much|very)\s+)?(?:{_SLOW})\b", re.I)


def _speed_words_way(clause: str) -> bool | None:
    """Slower (True) or faster (False) by the amount reader's own speed words, None when
    they are silent or say both."""
    # "10% less slow" is faster, "20% less fast" slower (the "less" and the speed word
    # read apart said slower, and both ways: the wrong way, or a question)
    less_slow = bool(_LESS_SLOW.search(clause))
    less_fast = bool(_LESS_FAST.search(clause))
    rest = _LESS_FAST.sub(" ", _LESS_SLOW.sub(" ", clause))
    # a word of speed itself says the way over "more"/"less"/"cut" ("slow it by half once
    # more" was asked about: "more" read as faster)
    down = less_fast or bool(_SLOW_WAY.search(rest))
    up = less_slow or bool(_FAST_WAY.search(rest))
    if down == up:
        down = less_fast or bool(_SLOWER_WORDS.search(rest))
        up = less_slow or bool(_FASTER_WORDS.search(rest))
    return None if down == up else down


def _lexicon_way(clause: str, comparative: bool) -> bool | None:
    """Slower / faster by the direction lexicon's reading of the speed axis, for the speed
    words the amount reader does not list ("25% snappier", "pick up the pace by 30%", "ease
    off the speed, say 20 percent", "dial the speed back by 25%": asked "can't use '25%'").
    Strong hits only, all one way. An idiom read whole (`fixed`) after "N% more / less"
    (`comparative`) leaves it None, and the amount is asked about: the lexicon reads
    "sluggish" as a complaint (faster), so "10% more sluggish" would go the wrong way, unless the
    idiom read holds the comparative ("more sluggish")."""
    evidence = read_polarity(clause).get(SPEED)
    if evidence is None or evidence.sign == 0 or not evidence.hits:
        return None
    # (an idiom that holds the comparative itself, "more leisurely" / "less sluggish", is the
    # comparative's own reading: "20% more leisurely" is 20% slower)
    if any(h.weak or h.side != evidence.sign
           or (h.fixed and comparative and not re.match(r"(?:more|less)\b", h.words, re.I)) for h in evidence.hits):
        return None
    return evidence.sign < 0


_COMPARATIVE_AFTER = re.compile(r"\s*(?:more|less)\b", re.I)


def _way_of_clause(text: str, m: re.Match) -> bool | None:
    """Which way a factor without its own way word goes (slower: True): the speed words of
    its own part of a compound ("go lower and speed it up 1.5x"), else, when its part is
    only the amount and hedges ("a hair slower, like 10%"), those of the whole line when
    every other part is about speed; the amount reader's own speed words first, then the
    direction lexicon's (`_lexicon_way`). None: asked about."""
    clause = _clause(text, m.span())
    blanked = text[:m.start()] + " " * (m.end() - m.start()) + text[m.end():]
    own = _clause(blanked, m.span())
    for where in (clause, _speed_line_for(text, clause, m)):
        if where is None:
            continue
        if _SPEED_CONTEXT.search(where):
            way = _speed_words_way(where)
            if way is not None:
                return way
        way = _lexicon_way(own if where is clause else blanked, bool(_COMPARATIVE_AFTER.match(text, m.end())))
        if way is not None:
            return way
    return None


def _way_before(text: str, start: int) -> bool | None:
    """Slower (True) / faster (False) by the speed words just before `start`: its own part when that
    says a speed ("slower about half"), else the part before it ("slower near the bowl, about half");
    None when neither is about speed or they say both (the amount is then left to be asked about)."""
    cuts = [c for c in _CLAUSE_CUT.finditer(text, 0, start)]
    own_start = cuts[-1].end() if cuts else 0
    own = text[own_start:start]
    for where in (own, text[cuts[-2].end() if len(cuts) > 1 else 0:cuts[-1].start()] if cuts else ""):
        if not where.strip():
            continue
        if _SPEED_CONTEXT.search(where):
            return _speed_words_way(where)
        way = _lexicon_way(where, False)
        if way is not None or where is own and _AMOUNT_ONLY_WORDS.match(where) is None:
            return way
    return None


def _factor_value(kind: object, m: re.Match, text: str) -> float | None:
    """new speed / old speed for a factor pattern's match; None when the words do not
    say which way (then the amount is asked about)."""
    if isinstance(kind, float):
        return kind
    if kind == "duration":
        raw = " ".join(m.group("n").lower().split())
        n = {"twice": 2.0, "double": 2.0, "triple": 3.0, "thrice": 3.0}.get(raw) or _FRACTIONS.get(raw)
        if n is None:
            n = _number(re.sub(r"\s*(?:x|times)$", "", raw))
        return 1.0 / n if n > 0 and n != 1 else None
    if kind == "duration_percent":
        p = _number(m.group("n")) / 100.0
        longer = m.group("way").lower().split()[0] in ("longer", "more")
        if p <= 0 or (not longer and p >= 1):
            return None
        return 1.0 / (1.0 + p) if longer else 1.0 / (1.0 - p)
    if kind == "percent_to":
        n = _number(m.group("n"))
        return n / 100.0 if n > 0 and _SPEED_CONTEXT.search(text) else None
    if kind in ("times", "times_of", "fraction_of", "percent_of"):
        if kind == "fraction_of":
            return _fraction(m.group("frac"))
        n = _number(m.group("n"))
        if kind == "percent_of":
            return n / 100.0 if n > 0 else None
        if n <= 0:
            return None
        if kind == "times_of":
            return n
        return n if re.match(_FAST, m.group("dir"), re.I) else 1.0 / n
    if kind == "percent_add":
        # only faster: the other parts of the line say the speed is to go up ("too slow", "sluggish"); a
        # part added to a slow-down, or to nothing said, is left to be asked about
        rest = text[:m.start()] + " " * (m.end() - m.start()) + text[m.end():]
        evidence = read_polarity(rest, ())
        p = _number(m.group("n")) / 100.0
        return 1.0 + p if set(evidence) == {SPEED} and evidence[SPEED].sign > 0 and 0 < p else None
    if kind == "part_off":
        if m.group("prep").lower() == "of" and not m.group("verb"):
            return None  # (the pattern needs the verb for "of"; kept for safety)
        p = _fraction(m.group("frac")) if m.group("frac") else _number(m.group("n")) / 100.0
        return 1.0 - p if 0 < p < 1 else None
    if kind == "fraction":
        p = _fraction(m.group("frac"))
        return 1.0 + p if re.match(_FAST, m.group("dir"), re.I) else 1.0 - p
    if kind == "part_alone":
        slower = _way_before(text, m.start())
        if slower is None:
            return None
        p = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fifth": 0.2, "tenth": 0.1}[m.group("part").lower()]
        return 1.0 - p if slower else 1.0 + p
    direction = m.groupdict().get("dir")
    slower = bool(re.match(_SLOW, direction, re.I)) if direction else None
    if kind == "percent" and m.group("off"):
        kind = "percent_off"
    if slower is None and kind != "percent_off":
        slower = _way_of_clause(text, m)
        if slower is None:
            return None
    if kind == "half":
        p = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fifth": 0.2, "tenth": 0.1}[m.group("part").lower()]
        return 1.0 - p if slower else 1.0 + p
    if kind in ("factor_of", "times_bare"):
        raw = " ".join(m.group("n").lower().split())
        n = _fraction(raw)
        if n <= 0 or n == 1:
            return None
        n = max(n, 1 / n)  # "slower by a factor of 2" and "of 0.5" both halve ("slow down 0.5x" too)
        return 1.0 / n if slower else n
    p = _number(m.group("n")) / 100.0
    if kind == "percent_off":
        # a part taken off the speed: slower, unless the line's speed words say faster (then asked)
        # amounts11: a complaint says the other way ("too fast now, take 25% off" is slower: it was asked);
        # only here, where the part is taken off (the "N% too slow" readers take the complaint as said)
        if not _SPEED_CONTEXT.search(text) or _speed_words_way(_TOO_SLOW.sub(" faster ", _TOO_FAST.sub(" slower ", text))) is False:
            return None
        slower = True
    if slower and p >= 1:
        return None  # "100% slower" is standing still
    return 1.0 - p if slower else 1.0 + p


def _mask(text: str, object_names) -> str:
    """The text with object names blanked (same length), so "cup 2" or "three-toed sloth"
    holds no amount."""
    folded = text.casefold()
    for name in sorted(object_names, key=len, reverse=True):
        if name.strip() and name.casefold() in folded:  # most names are not in the line
            text = compiled(re.escape(name), re.IGNORECASE).sub(lambda m: " " * len(m.group(0)), text)
    return text


def _show(value: float, unit: str) -> str:
    return f"{value:.4g} {unit}".strip()


def find_quantities(text: str, object_names=()) -> list[Quantity]:
    """Every amount in the text, in reading order (see the module docstring); numbers
    inside object names ("cup 2") are not amounts."""
    if not _AMOUNT_CUE.search(text) and not _THING_MEASURE_RE.search(text) and not _BARE_THING_RE.search(text):
        return []  # no digit, number word, factor word, unit or thing's size: no amount (most lines)
    return list(_find_quantities(text, tuple(object_names)))


_AMOUNT_CUE = re.compile(
    rf"\d|[{''.join(_VULGAR)}]|\b(?:{'|'.join((*_UNITS_WORDS, *_TENS_WORDS, *_PARTS))}|hundred|thousand|million|billion|trillion|zillion|gazillion|bazillion|point|"
    r"half|halve|twice|double|triple|treble|thrice|factor)"
    rf"|(?:an?|another|couple|of|more|extra|single|whole|full|additional|further|few|several|some)\s*-?\s*{_UNIT_RE}"
    r"|centim|millim|inch|\bcms?\b",  # a unit alone (`_LONE_UNIT_RE`: its number was lost, or heard as "to")
    re.IGNORECASE)
"""What every amount holds somewhere (a cheap check before the ~35 amount patterns): a digit
or a fraction sign, a number word ("five", "point", "a quarter"), a word of a factor ("half",
"twice", "triple", "a factor of"), or a unit after a word that stands for a number ("an inch",
"a few mm", "a couple of cm", "another cm"). Same flags as the patterns, so a letter matches
here whenever it matches there. tests/unit/test_speed7.py holds every tuning line to it. A new
amount pattern that needs none of these must be added here (as `_THING_MEASURE_RE` is beside it)."""


_HEDGE = (r"(?:about|around|roughly|approximately|approx\.?|circa|some|something\s+like|like|say|maybe|perhaps|"
          r"nearly|almost|more\s+or\s+less|give\s+or\s+take)")
_HEDGE_CUE = re.compile(r"\b(?:about|around|roughly|approx|circa|some|like|say|maybe|perhaps|nearly|almost|or\s+(?:less|take))",
                        re.IGNORECASE)
_HEDGE_BEFORE_PART_RE = re.compile(
    rf"\b{_HEDGE}\s+(?=(?:{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)|(?:an?\s+|one\s+)?"
    rf"(?:half|third|quarter|fifth|tenth)\b|(?:{_FRACTION})\b)", re.IGNORECASE)
"""A hedge before a part of the speed ("slower by about a tenth", "knock about 20% off", "like
10%"): the factor patterns read the amount as if it were not there (it asked "'about a tenth'
doesn't say how much"), and the factor's note says it was approximate, as "about 3 cm" does."""
_ISH_RE = re.compile(rf"(?:\d|\b(?:{_UNIT}))(?P<ish>\s*-?\s*ish)\b", re.IGNORECASE)
"""An approximate amount said with "-ish" ("10-ish cm", "4ish cm", "5 cm-ish"): it asked "10
what?" or "can't use '4ish'". The suffix is blanked (same length) so the number reads as
itself, and the amount's note says it was approximate, as "about 10 cm" does."""
_MIL_RE = re.compile(rf"(?<![\w.])(?:{_DIGITS}|{_CARDINAL})(?:\s*-?\s*)(?P<mil>mils?|mill)\b", re.IGNORECASE)
"""Millimetres said as "mil" ("scooch it right by twenty mil", "up 15 mils"): it asked "20 what?".
Only after a number ("thanks a mil" is no length); the word is read as "mm" (same length) and the
amount's note says so."""
_OR_MORE_RE = re.compile(rf"(?<![\w.])(?P<lo>{_WORDS})\s*-?\s*(?P<unit>{_UNIT_RE})\s+or\s+(?P<hi>{_NUMERAL})\b"
                         rf"(?!\s*(?:{_UNIT_RE}|[.,]\d|more|less|so)\b)", re.IGNORECASE)
"""A range with its unit after the first number ("an inch or two", "a centimetre or two", "5 cm
or 6"): it asked "I read 2 amounts". Read as its middle, as "2-3 cm" is, and said so."""


_STEP_NOUNS = (r"notch(?:es)?|steps?|clicks?|ticks?|bits?|increments?|units?|levels?|spots?|places?|positions?|pegs?|"
               r"marks?|grades?|settings?|stages?|gears?|nudges?|tads?|touches|hairs?|fingers?|widths?|lengths?|"
               r"hands?|thumbs?|rungs?|squares?|tiles?|blocks?|slots?|lines?|times|percent|pcs?|lots?|sizes?|speeds?|"
               r"paces?|rates?|shades?|bars?|dots?|pixels?|px|turns?|revolutions?|rotations?|loops?|passes|cycles?|"
               r"halves|ways?|fold|sides?|directions?|axes|degrees?|waypoints?|points?|seconds?|secs?|minutes?|mins?|"
               r"hours?|hrs?|ms|milliseconds?|kilos?|grams?|pounds?|lbs|newtons?|radians?|"
               # words of a chat or of a way that end in s: "forward 5 pls", "up 5 towards the cup"
               r"pls|plz|please|thanks|thx|tks|cheers|yes|is|as|us|its|was|has|his|this|does|thus|plus|less|unless|"
               r"across|towards|upwards|downwards|sideways|backwards|forwards|afterwards|always|perhaps|besides|"
               r"whereas|yours|ours|theirs|hers|els|ish|cms|mms|ins|metres|meters|inches|feet|yards?|miles?|kms?|"
               # a length by a nickname or a size ("down 2 mils", "3 thous", "two paces"): an amount it asks about
               r"mils?|thous?|microns?|klicks?|paces|strides|spans|handspans|hairs|whiskers|smidges|smidgens|"
               r"pips|pts|degs|revs|rpms?|percents|pcts?|mms?|cms?|ccs?|fingerwidths|widths|sizes|shades|bars|ticks")
_COUNTED = (rf"(?:{_NUMERAL})\s+(?:(?:more|less|fewer|extra|other|odd|whole|big|small|new|different|separate|full|hungry|"
            rf"grumpy|angry|waiting)\s+)?(?!(?:{_UNIT}|{'|'.join(_PARTS)}|{_STEP_NOUNS})\b)"
            r"(?:[a-z]{2,}s|people|men|women|children|staff|folk)\b")
_COUNT_RE = re.compile(
    r"(?<![\w.])(?:(?:have|has|had|'ve|'d|got|gotten|there(?:\s+(?:are|is|were|'re)|\s*'s)|drank|drunk|downed|necked|with|"
    r"pick|picking|load|loading|pack|packing|serve|serving|feed|feeding|see|seeing|process|"
    r"processing|sort|sorting|ship|finish|get\s+through)\s+(?:(?:another|only|about|around|over|nearly|"
    rf"almost|like|at\s+least|a\s+good)\s+)?{_COUNTED}|"
    rf"(?<![\w.]){_COUNTED}(?=\s+(?:to\s+[a-z]+|left|waiting|today|tonight|before|still|queued|queuing|stacked|"
    r"piling|in\s+the\s+queue|on\s+the\s+(?:list|board|way)|due)\b))", re.IGNORECASE)
"""pace9: a count of things in the speaker's story ("i have 200 orders to pick", "it's had ten espressos", "3 more
batches today", "12 patients waiting"): how many things there are, never how far or how fast, so no amount. Only
after a verb of having or doing or before a word of a to-do list ("to pick", "left", "waiting"): a bare "down 2
mils" is a length said by a nickname, and asks. A count of steps or units ("two notches", "3 times") is none."""
_EVENT_TIME_RE = re.compile(
    rf"(?<=[a-z])\s+in\s+(?:{_NUMERAL})(?=\s*(?:[,;.!?]|$|\s+(?:and|so|but|or|mins?|minutes?|hours?|hrs?)\b))|"
    rf"\b(?:at|by|before|until|till|for|after)\s+(?:{_NUMERAL})\s*(?:o'?clock|am|pm|a\.m\.|p\.m\.)|"
    r"\b\d{1,2}:\d{2}\s*(?:am|pm)?|"
    # round 13 (its validation set): the hour said alone, "sorry its 4am, its too fast" asked what '4am' measures
    r"(?<![\w.])\d{1,2}\s*(?:am|pm|a\.m\.|p\.m\.|o'?clock)(?!\w)|"
    rf"\b(?:train|bus|flight|plane|ferry|meeting|appointment|class|lecture|lesson|demo|shift|call|interview|match|game|"
    rf"dinner|lunch|date|delivery|pickup|pick-up|inspection|visit|tour|show|service|round|handover)\s+"
    rf"(?:(?:is|leaves|goes|starts|begins|ends|finishes|arrives|due|booked|coming|'s)\s+)*(?:at|in|by|for)\s+(?:{_NUMERAL})\b",
    re.IGNORECASE)
"""pace9: when something else happens ("i have a demo in ten", "my bus is in 15", "lunch at 12 o'clock"):
a time in the speaker's story, no amount ("in ten" with no unit at a clause end is ten minutes away; "it's 3am": an hour)."""


_ORDINAL_RE = re.compile(r"(?<![\w.])\d+(?:st|nd|rd|th)\b", re.IGNORECASE)
"""An ordinal in digits ("for the 3rd time", "5th go"): which one, never how far or how fast."""


_CARDINAL_CUE = re.compile(r"one|two|thr|four|five|six|seven|eight|nine|ten|eleven|twel|twen|thirt|fort|fift|hundred",
                           re.IGNORECASE)
"""Letters one of which a number in words holds: the cheap test before the story patterns."""


_HAD = re.compile(r"(?:have|has|had|'ve|'d|got|gotten|there(?:\s+(?:are|is|were|'re)|\s*'s)|drank|drunk|downed|necked|with)\s",
                  re.IGNORECASE)


def story_spans(low: str, had_only: bool = False) -> list[tuple[int, int]]:
    """Where a count of things or an event's time stands in `low` (`_COUNT_RE`, `_EVENT_TIME_RE`). `had_only`: for
    the scope check, only counts of what someone has ("i've got 80 samples to run" asks for no resampling, while
    "do 5 circles round the jug" is a shape asked for and stays refused) and event times."""
    if not (any(c.isdigit() for c in low) or _CARDINAL_CUE.search(low)):
        return []
    counts = [m for m in _COUNT_RE.finditer(low) if not had_only or _HAD.match(m.group(0))]
    return [m.span() for m in (*counts, *_EVENT_TIME_RE.finditer(low), *_NAMED_NUMBER_RE.finditer(low))]


_NAMED_NUMBER_RE = re.compile(
    r"(?<![\w.])(?![xyz]-?\d)[a-z]{1,3}-?\d+\b(?!\s*(?:mm|cm|m|in|inch|inches|%))|"
    r"(?<![\w.])\d+\s*%\s*(?:left|remaining|battery|charge|charged)\b|\b(?:battery|charge|phone)\s+(?:is\s+)?(?:at|on)\s+\d+\s*%",
    re.IGNORECASE)
"""Round 17 (set 17, after its measurement): a number that is part of a name ("like a grockle on the A30", "the M25")
or a phone's charge ("2% left. closer to mouth"): no amount of the change (each asked "how much?"). Not an axis
and its number ("x2", "z-5"): a factor or a move said in notation."""


_SLOT_BEFORE = re.compile(
    r"(?:\b(?:up|down|left|right|forwards?|backwards?|back|high|higher|low|lower|close|closer|near|nearer|far|further|"
    r"farther|away|fast|faster|slow|slower|quick|quicker|sideways|upwards?|downwards?|in|out|over|by|of|another|extra|"
    r"additional|plus|more|than|least|most|but|instead|raise|lift|drop|sink|move|go|shift|slide|nudge|bump|scoot|bring|"
    r"take|push|pull|speed|pace|quicken|slow|tuck|get|keep|stay|sit|it|(?:raise|lift|lower|drop|move|bring|take|push|pull|shift|nudge|bump|put|slide|sink|tuck|get|ease)\s+(?:her|him)|them|that|this|everything|reduce|increase|"
    r"decrease|cut|add|knock|trim|boost|come|head|step|dip|edge|opposite|reverse|way|again|same)"
    r"|[(=~+-])\s*(?:(?:about|around|roughly|approximately|approx\.?|some|like|maybe|perhaps|say|just|another|"
    r"a\s+further|an?\s+extra|a)\s+)*$", re.IGNORECASE)
"""scope10: the words before a number that make it an amount: a way or a verb of moving ("up 2", "lower it 3"), "by",
"another", "than" ..., with hedges between ("left about 0.1"); round 16: the arm called "her" ("raise her 1 b'y" moved
7 cm, its "1" not read)."""
_CLAUSE_START = re.compile(r"(?:^|[,;:]|\b(?:and|then|or|now|so|no|yes|ok|okay|make\s+it|make\s+that|call\s+it)\b)\s*"
                           r"(?:(?:about|around|roughly|approximately|approx\.?|some|like|maybe|perhaps|say|just|only|"
                           r"another|a\s+further|an?\s+extra|a)\s+)*$", re.IGNORECASE)
_SLOT_AFTER = re.compile(
    r"\s*(?:(?:more|less|extra|further|farther|closer|nearer|higher|lower|up|down|left|right|forwards?|back(?:wards?)?|away|off|"
    r"clear|faster|slower|quicker|speedier|sideways|upwards?|downwards?|times|x|to\s+the|towards?|in\b|out\b|over\b|ish|"
    r"shift|change|step|nudge|bump|drop|rise|raise|lift|notch(?:es)?|of\s+(?:that|those|it|these|this|the\s+speed|"
    r"the\s+pace))\b|-)", re.IGNORECASE)
"""After a number: a way, a comparative, "more" or "less" ("0.05 closer", "2 more", "a 0.3 shift to the right";
round 16: "slower, 0.05 less speed" dropped its amount while "0.1 more speed" kept it)."""
_CLAUSE_END = re.compile(r"\s*(?:(?:or\s+so|please|pls|thanks|thank\s+you|cheers|then|instead|too|again|ok|okay|yeah|"
                         r"would\s+you|will\s+you|if\s+you\s+can|maybe|perhaps|i\s+think|i\s+guess)\b\s*,?\s*)*"
                         r"(?:[,.;!?)]|$)", re.IGNORECASE)


def in_amount_slot(text: str, start: int, end: int) -> bool:
    """scope10: whether a number with no unit of length (a bare one, or in seconds, degrees ...) stands where an amount
    stands: after a way, a verb of moving or "by" ("up 2", "lower it 3", "by 0.1"), before a way or "more" ("0.05
    closer", "2 more"), or alone as its clause ("a bit higher, 0.2", "make it 0.05 instead"). Elsewhere it counts
    something in the speaker's story ("we're three deep at the counter", "he's only two", "it's got two speeds", "at
    like 10 fps", "took like 30 seconds last time"): no amount to ask about."""
    before = text[:start]
    if _SLOT_BEFORE.search(before) or _SLOT_AFTER.match(text, end) or _RUNS_AFTER.match(text, end):
        return True
    return bool(_CLAUSE_START.search(before) and _CLAUSE_END.match(text, end))


_RUNS_AFTER = re.compile(r"\s+(?:[a-z]+\s+)?(?:passes|runs|laps|cycles|rounds|repeats|reps|goes|tries)\b", re.IGNORECASE)
"""A count of runs of the motion ("two slow passes please"): no story, so still asked about (the lead, merge review:
scope10's slot reader read it as no amount, and the line went slower: half of a line words10's test asks about)."""


_ROAD_NAME_RE = re.compile(r"\b(?:(?:I|A|M|B|N|E|US|SR)-?\d{1,3}|(?i:route|highway|hwy|interstate)\s+\d{1,3})\b(?![.,]\d)")
"""A road's name ("I-94", "the M25", "route 66", "the A1"): its number counts no amount."""


@lru_cache(maxsize=4096)
def _find_quantities(text: str, object_names: tuple[str, ...]) -> tuple[Quantity, ...]:
    """`find_quantities`, remembered (Quantity is frozen): one line is read for amounts
    several times (the scope check, the modifiers, the compound parts)."""
    said = text
    text = _HYPHENATED_FACTOR.sub(lambda m: m.group(1) + " ", _mask(text, object_names))  # same length
    mils = [m.span("mil") for m in _MIL_RE.finditer(text)] if "mil" in text.lower() else []
    for start, end in mils:  # "20 mil" reads as "20 mm"
        text = text[:start] + "mm".ljust(end - start) + text[end:]
    ish = [m.span("ish") for m in _ISH_RE.finditer(text)]
    for start, end in ish:
        text = text[:start] + " " * (end - start) + text[end:]
    taken = [False] * len(text)
    for span in speed_idiom_spans(text.lower()):
        _take(taken, span)  # "I've aged ten years waiting", "she's 94": words of a speed story, no amount
    for span in story_spans(text):
        _take(taken, span)  # a count of things or a time in a story, no amount (`_COUNT_RE`)
    for m in _ORDINAL_RE.finditer(text):
        _take(taken, m.span())  # round 16: "for the 3rd time, lower" asked what '3rd' measures
    for m in _ROAD_NAME_RE.finditer(text):
        _take(taken, m.span())  # round 19 (set 19): "slower than I-94 in construction season" read "94 in" as inches
    found: list[Quantity] = []

    def add(q: Quantity) -> None:
        if ish:
            q = _ish(q, ish, said)
        mil = next(((a, b) for a, b in mils if q.span[0] <= a < q.span[1]), None) if q.kind == "length" else None
        if mil is not None and not q.note:
            span = (q.span[0], max(q.span[1], mil[1]))
            words = " ".join(said[span[0]:span[1]].split())
            q = replace(q, words=words, span=span,
                        note=f"'{words}' read as {_show(q.value * 1000, 'mm')} ('mil' is a millimetre)")
        _take(taken, q.span)
        found.append(q)

    for m in _PART_OF_THAT_RE.finditer(text):  # "even slower, half of that": a part of what?
        words = " ".join(m.group(0).split())
        add(Quantity("unclear", float("nan"), words, m.span(),
                     note=f"'{words}' could mean that part of the last change, on top of it or instead of it, or of "
                          "the motion itself: say how much, e.g. '2 cm lower', 'half the speed' or '10% slower'."))
    thing_measures = [*_THING_MEASURE_RE.finditer(text), *_BARE_THING_RE.finditer(text)]
    for m in sorted(thing_measures, key=lambda m: m.start()):  # "a finger's width": how many cm is that?
        if _free(taken, m.span()):
            words = " ".join(m.group(0).split())
            add(Quantity("unclear", float("nan"), words, m.span(),
                         note=f"{THING_MEASURE_NOTE} '{words}'? Say it in cm, mm or inches, e.g. '2 cm'."))
    hedges = [m.span() for m in _HEDGE_BEFORE_PART_RE.finditer(text)] if _HEDGE_CUE.search(text) else []
    factor_text = text
    for start, end in hedges:  # "by about a tenth", "like 10%": the factor patterns read past the hedge
        factor_text = factor_text[:start] + " " * (end - start) + factor_text[end:]
    for pattern, kind in _FACTOR_PATTERNS:
        for m in pattern.finditer(factor_text):
            if not _free(taken, m.span()):
                continue
            value = _factor_value(kind, m, factor_text)
            if value is None:
                if kind in ("percent", "half", "factor_of", "percent_of", "percent_to") or (
                        kind == "part_alone" and m.group("part").lower() == "half"):
                    # "by 20%" not of speed, "up 2 cm, half": of what? ("down a tenth" is a number: 0.1)
                    add(Quantity("unknown", 0.5 if kind == "half" else float("nan"), m.group(0).strip(), m.span()))
                continue
            span, note = m.span(), ""
            complaint = _COMPLAINT_AFTER.match(text, m.end())
            if complaint is not None and _free(taken, complaint.span()):
                # "50% too slow", "twice as fast as it should": how far the motion is off, so the
                # change is the other way (it went slower x0.5 and faster x2)
                value = 2.0 - value if kind in _BY_PARTS else 1.0 / value
                span = (m.start(), complaint.end())
                said = " ".join(text[span[0]:span[1]].split())
                note = f"'{said}' says how far off it is: read as x{value:.2f}"
                if value <= 0:
                    continue
            hedge = next((h for h in hedges if span[0] <= h[0] < span[1] or (h[1] <= span[0]
                                                                           and not text[h[1]:span[0]].strip())), None)
            if hedge is not None:
                span = (min(span[0], hedge[0]), span[1])
                note = note or f"'{' '.join(text[span[0]:span[1]].split())}' is approximate: used it as said"
            add(Quantity("factor", value, text[span[0]:span[1]].strip(), span, note=note))
    for m in _RELATIVE_DISTANCE_RE.finditer(text):  # "twice as far from the cup": a factor of a distance
        if _free(taken, m.span()):
            words = m.group(0).strip()
            add(Quantity("unclear", float("nan"), words, m.span(),
                         note=f"I can change a distance by an amount, not by a factor ('{words}'): say how much, "
                              "e.g. '5 cm further from the cup'."))
    for m in _SPEED_UNIT_RE.finditer(text):  # "10 cm/s": a speed, which features only change by factors
        if _free(taken, m.span()):
            add(Quantity("unknown", float("nan"), m.group(0).strip(), m.span()))
    for m in _VAGUE_RE.finditer(text):
        if _free(taken, m.span()):
            unit = m.group("unit")
            add(Quantity("unclear", float("nan"), m.group(0).strip(), m.span(),
                         note=f"'{m.group(0).strip()}' is not a number: how many {unit}, e.g. '3 {unit}'?"))
    for m in _RANGE_RE.finditer(text):
        if not _free(taken, m.span()):
            continue
        lo, hi = (m.group("lo"), m.group("hi")) if m.group("lo") else (m.group("lo2"), m.group("hi2"))
        if re.fullmatch(_CARDINAL, f"{lo}-{hi}", re.IGNORECASE):
            continue  # "twenty-five mm" is one number
        unit = m.group("unit").lower()
        middle = (_number(lo) + _number(hi)) / 2
        words = m.group(0).strip()
        add(Quantity("length", middle * _UNITS_M[unit], words, m.span(),
                     note=f"'{words}' is a range: used the middle, {_show(middle, unit)}"))
    for m in _OR_MORE_RE.finditer(text):
        if not _free(taken, m.span()):
            continue
        lo, hi = _number(m.group("lo")), _number(m.group("hi"))
        if not 0 < lo < hi:
            continue
        unit = m.group("unit").lower()
        words = " ".join(m.group(0).split())
        middle = (lo + hi) / 2
        add(Quantity("length", middle * _UNITS_M[unit], words, m.span(),
                     note=f"'{words}' is a range: used the middle, {_show(middle, unit)}"))
    for m in _INCH_RE.finditer(text):
        if _free(taken, m.span()):
            value = _number(m.group("num"))
            add(Quantity("length", value * _UNITS_M["inch"], m.group(0).strip(), m.span(),
                         note=_reading(m.group(0), value, "in")))
    for m in _LENGTH_RE.finditer(text):
        if not _free(taken, m.span()):
            continue
        unit = m.group("unit").lower()
        value = _number(m.group("num")) + (0.5 if m.group("half") else 0.0)
        times = _TIMES_AFTER.match(text, m.end())
        if times is not None and _free(taken, times.span()):  # "2 cm twice" is 4 cm, said so
            said = " ".join(times.group("k").lower().split())
            k = _REPEAT_COUNT.get(said) or float(said.split()[0])
            words = text[m.start():times.end()].strip()
            add(Quantity("length", k * value * _UNITS_M[unit], words, (m.start(), times.end()),
                         note=f"'{words}' read as {_show(k * value, unit)}"))
            continue
        add(Quantity("length", value * _UNITS_M[unit], m.group(0).strip(), m.span(), note=_reading(m.group(0), value, unit)))
    if _LONE_UNIT_CUE.search(text) and not _ABOUT_UNITS.search(text):
        for m in _LONE_UNIT_RE.finditer(text):
            if not _free(taken, m.span()) or _DIGIT_WORD_BEFORE.search(text, 0, m.start()):
                continue  # ("go up 5b cm": the "5b" is the amount, asked about below)
            unit = m.group("unit")
            if m.group("two"):  # "lift it to centimetres": dictation's "two centimetres"
                words = " ".join(m.group(0).split())
                add(Quantity("length", 2 * _UNITS_M[unit.lower()], words, m.span(),
                             note=f"'{words}' read as {_show(2, unit)} ('{m.group('two')}' heard for 'two': say the "
                                  "number if not)"))
            else:
                span = (m.start("unit"), m.end())
                many = unit if unit.lower().endswith(("s", "cm")) else unit + ("es" if unit.lower() == "inch" else "s")
                add(Quantity("unclear", float("nan"), unit, span,
                             note=f"How many {many}? '{unit}' came with no number: say it, e.g. '2 {many}'."))
    for regex, kind in ((_SCENE_UNITS_RE, "number"), (_OTHER_RE, "unknown"), (_BARE_RE, "number")):
        for m in regex.finditer(text):
            if not _free(taken, m.span()):
                continue
            if regex is not _SCENE_UNITS_RE and not in_amount_slot(text, m.start(), m.end()):
                _take(taken, m.span())  # "he's only two", "it's got two speeds", "at like 10 fps": no amount
                continue
            value = _number(m.group("num"))
            add(Quantity(kind, value, m.group(0).strip(), m.span(),
                         note=_reading(m.group(0), value, "") if kind == "number" else ""))
    for m in re.finditer(r"[\w.,/%°\"-]*\d[\w.,/%°\"-]*", text):  # any digit left over ("2in", "5ish")
        start, end = m.span()
        while start < end and text[start] in ".,-/":
            start += 1
        while end > start and text[end - 1] in ".,-/":
            end -= 1
        if end > start and _free(taken, (start, end)):
            add(Quantity("unknown", float("nan"), text[start:end], (start, end)))
    found.sort(key=lambda q: q.span)
    found = _carry_unit(_complained_then_ordered(_restated(found, text), text), text)
    roled = (_approximate(_with_role(q, text), text) for q in found)
    return tuple(q for q in roled if q.kind != "state")  # how it is now, the reason for an order (`_STATE_BEFORE`)


_LONE_UNIT_CUE = re.compile(r"centim|millim|inch|\bcms?\b", re.I)
_LONE_UNIT_RE = re.compile(
    r"(?<![\w.])(?<!\bin\s)(?<!\bper\s)(?<!\bof\s)(?<!\bthe\s)(?<!\bwhat\s)(?<!\bwhich\s)(?<!\binto\s)(?<!\bor\s)"
    r"(?<!\band\s)(?<!\bfew\s)(?<!\bmany\s)(?<!\bsome\s)(?:(?P<two>to|too|tu)\s+)?"
    r"(?P<unit>centimet(?:er|re)s?|millimet(?:er|re)s?|inches|cms?)\b"
    r"(?=\s*(?:[,.;:!?)]|$|(?:please|pls|thanks|then|and|but|now|ok|okay)\b))", re.I)
"""A length unit with no number ("shift right centimetres"; "lift it to centimetres", dictation's
"two"): the amount was lost (the usual step, 7 cm, was applied for it: an amount silently
dropped); "to"/"too" before it is read as two, said so; any other is asked how many. Only at the
end of a clause ("inch back a bit", "it inches along": the verb), never "inch" alone. Not after
"in", "per", "of" ("in cm please", "per cm", "a couple of inches" has its own reader), nor in
a line about units ("show it in inches", "convert to cm"). "mm" alone is a murmur, not a unit."""
_DIGIT_WORD_BEFORE = re.compile(r"\d\S*\s*$")
_ABOUT_UNITS = re.compile(r"\b(?:units?|convert|switch|display|show|report|measure[sd]?|tell|say|answer|metric|"
                          r"imperial|precision|accuracy|resolution|steps?|increments?)\b", re.I)


def _ish(q: Quantity, ish: list[tuple[int, int]], said: str) -> Quantity:
    """`q` with an "-ish" suffix inside or right after it: approximate, said so (`_ISH_RE`)."""
    for start, end in ish:
        if q.span[0] <= start <= q.span[1] and q.kind in ("length", "number"):
            span = (q.span[0], max(q.span[1], end))
            words = " ".join(said[span[0]:span[1]].split())
            return replace(q, words=words, span=span, note=q.note or f"'{words}' is approximate: used it as said")
    return q


_RESTATE_MARK = (r"(?:call\s+it|(?:let'?s|lets|i'?d)\s+say|say|like|more\s+like|maybe|perhaps|so|i\.?e\.?|"
                 r"exactly|precisely|make\s+(?:it|that)|about|roughly|around|approximately)")
_RESTATE_GAP = re.compile(rf"^\s*(?:[,;:(]|-+|\.\.\.)\s*(?:(?:or|well|actually|i\s+mean)\s*,?\s*)?(?P<mark>{_RESTATE_MARK}\s*,?\s*)?$"
                          rf"|^\s+(?:or\s+)?(?P<mark2>{_RESTATE_MARK})\s*,?\s*$", re.IGNORECASE)
_STRONG_RESTATE = re.compile(r"call\s+it|make\s+(?:it|that)|exactly|precisely|i\.?e\.?", re.IGNORECASE)
"""The words that restate even an exact amount ("left 3 cm, make it 4 cm"); "say" / "like" / "maybe"
restate only a vague one ("up 2 cm, maybe 3 cm left too" is two)."""
_RESTATE_END = re.compile(r"\s*(?:(?:or\s+so|please|pls|ok|okay|yeah|maybe|perhaps|i\s+think|i\s+guess|instead|thanks|"
                          r"ish)\b\s*)*(?:[,.;!?)]|$|\b(?:and|then|but)\b)", re.IGNORECASE)
"""A restated amount ends its clause: in "a couple of cm up, say 3 cm left" the 3 cm is a change of its own."""
_VAGUE_FIRST = re.compile(r"^(?:a\s+couple|another\s+couple|a\s+few|several|some|a\s+handful|a\s+number)\b", re.IGNORECASE)
_UNIT_OF_VAGUE = re.compile(rf"(?P<unit>{_UNIT_RE})\s*$", re.IGNORECASE)


_TOO_AFTER = re.compile(r"\s+(?:too|out|off)\b", re.IGNORECASE)


def _complained_then_ordered(found: list[Quantity], text: str) -> list[Quantity]:
    """Round 15 (set 14, tuning): one length said first of the fault, then of the remedy ("the line is offset 12 mm
    too far left, correct it right by 12 mm"): one amount, the remedy's. It asked "I read 2 amounts but only one
    change". Only two lengths of the same value, the first followed by "too" (or "out", "off": what is wrong)."""
    if len(found) != 2 or any(q.kind != "length" or q.at_least for q in found):
        return found
    first, second = found
    if abs(first.value - second.value) > 1e-9 or not _TOO_AFTER.match(text, first.span[1]):
        return found
    return [second]


def _restated(found: list[Quantity], text: str) -> list[Quantity]:
    """One amount said twice, the second time exactly ("up a couple of centimetres, call it 2",
    "a few mm, say 5", "a couple of inches, let's say 2"): the exact one, in the first one's unit
    when it has none, over both spans, said so. It asked "I read 2 amounts but only one change"
    (or "'a few mm' is not a number"). Only a vague amount ("a couple of", "a few", "some") or one
    with a word of restating between them ("call it", "say", "like", "make it") is restated:
    "2 cm up, 3 cm left" stays two amounts."""
    if len(found) < 2:
        return found
    out = [found[0]]
    for q in found[1:]:
        first = out[-1]
        gap = _RESTATE_GAP.match(text[first.span[1]:q.span[0]])
        unit = _UNIT_OF_VAGUE.search(first.words)
        vague = bool(_VAGUE_FIRST.match(first.words))
        mark = (gap.group("mark") or gap.group("mark2") or "") if gap is not None else ""
        strong = bool(_STRONG_RESTATE.search(mark))
        if (gap is None or unit is None or first.at_least or q.at_least or first.kind not in ("length", "unclear")
                or q.kind not in ("length", "number") or not (vague or strong) or not _RESTATE_END.match(text, q.span[1])
                or (first.kind == "unclear" and not vague)):
            out.append(q)
            continue
        name = unit.group("unit").lower()
        scale = _UNITS_M.get(name, 0.0254 if name == '"' else None)
        if scale is None:
            out.append(q)
            continue
        value = q.value if q.kind == "length" else q.value * scale
        shown = q.words if q.kind == "length" else f"{q.words} {name}"
        span = (first.span[0], q.span[1])
        words = " ".join(text[span[0]:span[1]].split())
        out[-1] = replace(q, kind="length", value=value, words=words, span=span,
                          note=f"'{words}' is one amount said again exactly: used {shown}")
    return out


_UNIT_IN_RE = re.compile(rf"(?<![a-z])(?P<unit>{_UNIT_RE})\s*$", re.IGNORECASE)
_NOT_A_LENGTH_AFTER = re.compile(r"\s*(?:x\b|times\b|%|percent\b|per\s+cent\b|of\b|in\s+(?:the|a)\b)", re.I)


def _carry_unit(found: list[Quantity], text: str) -> list[Quantity]:
    """Bare numbers in a line whose lengths all share one unit take that unit ("3 cm up and 3
    more to the right": it asked "3 what?"), each with a note; with no unit, or two ("2 cm
    and 3 inches"), they stay bare (asked on a metric scene, scene units on LaTTe)."""
    numbers = [i for i, q in enumerate(found) if q.kind == "number" and not re.search(r"units?$", q.words, re.I)
               and not _NOT_A_LENGTH_AFTER.match(text, q.span[1])]
    if not numbers:
        return found
    units = set()
    for q in found:
        if q.kind == "length":
            hit = _UNIT_IN_RE.search(q.words.replace(" more ", " ").replace(" extra ", " "))
            units.add(None if hit is None else hit.group("unit").lower())
    scales = {None if u is None else _UNITS_M.get(u, 0.0254 if u == '"' else None) for u in units}
    if len(units) == 0 or len(scales) != 1 or None in scales:
        return found
    unit, scale = sorted(u for u in units if u)[0], scales.pop()
    out = list(found)
    for i in numbers:
        q = out[i]
        out[i] = replace(q, kind="length", value=q.value * scale,
                         note=f"'{q.words}' read as {_show(q.value, unit)}, {_CARRIED}")
    return out


_COMPLAINT_AFTER = re.compile(
    rf"\s*(?:too\s+(?:{_FAST}|{_SLOW})\b"
    r"|(?:as|than)\s+(?:it\s+|you\s+|the\s+(?:arm|robot)\s+)?(?:should(?:\s+be)?|needs?\s+to(?:\s+be)?|"
    r"ought\s+to(?:\s+be)?|has\s+to(?:\s+be)?|must(?:\s+be)?)\b"
    r"|than\s+(?:is\s+)?(?:needed|necessary|wanted|required|i\s+(?:want|wanted|like|need|asked\s+for))\b"
    r"|as\s+i\s+(?:want|wanted|like|need|asked\s+for)\b)", re.I)
"""After a factor, words that make it how far the motion is off, not the change wanted: "50%
too slow" (faster x1.5), "twice as fast as it should" (slower x0.5)."""
_BY_PARTS = ("percent", "half", "fraction")
"""Factor patterns that change the speed by a part of it (1 + p or 1 - p): "the other way" is
2 - value for them, 1 / value for the multiples."""


_REPEAT_COUNT = {"twice": 2.0, "thrice": 3.0, "two times": 2.0, "three times": 3.0, "four times": 4.0}
_TIMES_AFTER = re.compile(r"\s+(?:over\s+)?(?P<k>twice|thrice|(?:two|three|four|[2-9])\s+times)\b"
                          r"(?!\s+(?:as|faster|slower|quicker|the|more|less|that|further|higher|lower)\b)", re.I)
"""A count after a length ("2 cm twice", "1 cm three times"): the length that many times."""
_PART_OF_THAT_RE = re.compile(
    rf"(?<![\w.])(?:by\s+)?(?:half|{_FRACTION}|(?:{_DIGITS})\s*(?:%|percent\b|per\s+cent\b))\s+(?:of\s+)?"
    r"(?:that|it|this|the\s+last(?:\s+(?:one|change|step|move))?)\b(?!\s*(?:much|far|long|fast|slow|quick)\b)", re.I)
"""A part of a referent ("half of that", "a third of it", "20% of that") in a line the follow-up reader
does not take whole: it has no value alone ("even slower, half of that" kept turn 1's x0.8 and dropped
the half; "slower by half of that" too), so it is asked about."""
THING_MEASURE_NOTE = "How much is"
"""The start of the note (and question) for a length said by a thing's size; the dialogue
keeps that question open so the answer ("4 cm") completes the line."""
_THING_MEASURE_RE = re.compile(
    r"(?<![\w.])(?:(?:an?|one|two|three|four|half\s+an?|a\s+couple\s+of|a\s+few|(?:about|around|roughly)\s+an?)\s+"
    r"(?!(?:hair|whisker|gnat|smidge)\b)[a-z]+(?:'s|s'|\u2019s)\s+(?:width|breadth|length|thickness|depth|height)s?"
    r"|the\s+(?:width|breadth|length|thickness|size)\s+of\s+(?:an?|one|two|my|your|his|her|a\s+couple\s+of)\s+"
    r"(?!(?:hair|whisker)\b)[a-z]+"
    r"|(?:an?|one|two|three|four|half\s+an?|a\s+couple\s+of|a\s+few|(?:about|around|roughly)\s+an?)\s+"
    r"(?:hand|finger|thumb|palm|fist|pinky|knuckle)s?[\s-]*(?:spans?|widths?|breadths?|lengths?))\b", re.I)
"""A length said by a thing's size ("a finger's width lower", "left a thumb's width", "a pencil's
width closer to the cup", "the width of a finger"): the plain step was applied and the amount
dropped; no unit is said, so it is asked about ("a hair's breadth" is a small word)."""
_MEASURE_COUNT = r"(?:an?|one|two|three|four|half\s+an?|a\s+couple\s+of|a\s+few|a\s+single)"
_MEASURE_THING = (r"(?:(?:little|index|middle|whole)\s+)?(?:finger\s*tip|fingertip|finger|thumb|knuckle|hand|palm|fist|pinky|"
                  r"ruler|pencil|pen|coin|credit\s+card|matchbox)")
_MEASURE_WAY_AFTER = (r"(?:away|off|clear|lower|higher|further|farther|closer|nearer|more|less|up|down|left|right|"
                      r"forwards?|backwards?|back|to\s+the|from|of\s+(?:space|room|clearance|gap))\b")
_MEASURE_BEFORE = "|".join(rf"(?<=\b{w}\s)" for w in (
    "by", "up", "down", "left", "right", "forward", "back", "lower", "higher", "it", "about", "around", "roughly",
    "maybe", "like", "just", "only", "another", "say"))
_BARE_THING_RE = re.compile(
    rf"(?:{_MEASURE_BEFORE}|^)(?:{_MEASURE_COUNT})\s+{_MEASURE_THING}(?:e?s)?(?:'s\s+worth|\s+worth)?"
    rf"(?=\s*(?:[,.;!?]|$)|\s+(?:and|then|but|please|or|more|{_MEASURE_WAY_AFTER}))"
    rf"|(?<![\w.]){_MEASURE_COUNT}\s+{_MEASURE_THING}(?:e?s)?(?:'s\s+worth|\s+worth)?(?=\s+{_MEASURE_WAY_AFTER})", re.I)
"""amounts11: a length said by a thing alone ("lower it by about a thumb", "up a couple of fingers",
"stay a hand away from the jug", "a fingertip lower", "left by a knuckle"): the plain 7 cm step was
applied and the amount dropped. A thing counts as a measure only in an amount's place (after a
direction or "by", before a way word or at the end of its part), so "give me a hand" or "the hand
is too low" say no amount. The issue's units are mm, cm, m and inches: these are asked about, as
`_THING_MEASURE_RE`."""
_HYPHENATED_FACTOR = re.compile(r"\b(half|and|a|one|two|three|quarter)-(?=(?:and|a|half|speed|pace|times?)\b)", re.I)
"""Hyphens inside factor words ("half-speed", "one-and-a-half times"): read as spaces."""


def _reading(words: str, value: float, unit: str) -> str:
    """How a number was read when that is not plain: "a couple of cm" as 2 cm, "2,5 cm"
    (a decimal comma) as 2.5 cm, "1,000 mm" as 1000 mm."""
    words = words.strip()
    if re.match(r"a\s+couple", words, re.I):
        return f"'{words}' read as {_show(value, unit)}"
    if "," in words:
        return f"'{words}' read as {_show(value, unit)}" + (" (a decimal comma)" if value % 1 else "")
    return ""


_CLAUSE_HEDGE = re.compile(r"(?:^|[,;:(-])\s*(?P<hedge>(?:let'?s|lets|i'?d)\s+say|say|like|more\s+like|maybe|perhaps|"
                           r"call\s+it|something\s+like)\s*,?\s*$", re.IGNORECASE)
"""A hedge that opens a clause before its amount ("bit more, say 2 cm", "more, like 3 cm", "a little
more, maybe 1 cm"): approximate, as "about 2 cm" is (the follow-up reader took "say" for a word
of its own and asked). Not inside a clause: "I'd like 2 cm more" has no hedge."""


_CLAUSE_HEDGE_BEFORE_NUMBER = re.compile(
    r"(?P<lead>(?:^|[,;:(-])\s*)(?:(?:let'?s|lets|i'?d)\s+say|say|like|more\s+like|maybe|perhaps|call\s+it|"
    rf"something\s+like)\s*,?\s*(?=(?:{_DIGITS}|{_CARDINAL}|an?|half)\b|\.\d)", re.IGNORECASE)


def reword_clause_hedges(text: str) -> str:
    """`_CLAUSE_HEDGE` said as "about" ("bit more, say 2 cm" -> "bit more, about 2 cm"), for
    readers that drop the punctuation that marks the clause (the follow-ups')."""
    return _CLAUSE_HEDGE_BEFORE_NUMBER.sub(lambda m: f"{m.group('lead')}about ", text)


def _approximate(q: Quantity, text: str) -> Quantity:
    """"about 3 cm", "roughly 0.1", "3 cm or so": used as said, and the note says so."""
    if q.kind not in ("length", "number") or q.note:
        return q
    before, after = text[: q.span[0]], text[q.span[1]:]
    head = re.search(rf"(?<![\w]){_APPROX}\s*$", before, re.I)
    clause = _CLAUSE_HEDGE.search(before) if head is None else None
    tail = re.match(r"\s*or\s+so\b", after, re.I)
    if head is None and clause is None and tail is None:
        return q
    if q.at_least:
        return replace(q, note=f"'{q.words}' is approximate: used it as said")
    start = head.start() if head else clause.start("hedge") if clause else q.span[0]
    end = q.span[1] + (tail.end() if tail else 0)
    words = text[start:end].strip()
    shown = text[q.span[0]:end].strip() if clause else words  # "move up by 2 cm", not "by say 2 cm"
    return replace(q, words=shown, span=(start, end), note=f"'{words}' is approximate: used it as said")


_MAX_BEFORE = re.compile(
    r"(?:within|inside|no\s+(?:further|farther|more)\s+than|not\s+(?:any\s+)?(?:further|farther|more)\s+than|"
    r"at\s+most|at\s+a\s+maximum\s+of|a\s+maximum\s+of|max(?:imum)?(?:\s+of)?|less\s+than|under|(?<!no\s)(?<!not\s)"
    r"(?<!never\s)(?:closer|nearer)\s+than)\s*$", re.I)
"""A bound the features cannot keep: "within 10 cm of the cup" is a maximum distance."""
_HEIGHT_AFTER = re.compile(r"^\s*(?:high\b|tall\b|(?:above|below|over|under|beneath|underneath|off)\s+(?:the\s+)?"
                           r"(?:table|floor|ground|surface|tabletop|table\s+top)\b)", re.I)
_HEIGHT_BEFORE = re.compile(r"\b(?:(?:a|the)\s+)?(?:height|altitude|elevation)\s+(?:of\s+)?$", re.I)
"""A height, not a change ("stay at least 10 cm above the table", "at a height of 20 cm"):
asked about, since the features move the path by an amount."""
_STATE_BEFORE = re.compile(r"(?:^|[,;.!?]\s*)(?:it'?s|it\s+is|its|it\s+was|she'?s|he'?s|the\s+[a-z]+(?:'s|\s+is))\s+"
                           r"(?:(?:only|just|barely|hardly|nobbut|not\s+even|less\s+than|about|maybe|like|so)\s+)*$", re.I)
_ORDER_AFTER = re.compile(r"[,;.!?]\s*(?:(?:so|and|please|pls|just|now)\s+)*(?:lift|raise|bring|take|move|go|get|put|lower|"
                          r"drop)\b", re.I)
"""Round 16 (val16): a height said as how it is now ("it's only 2 cm off the table"), before an order of its own
("..., lift it up"): no amount of the change (`_find_quantities` leaves it out; the order takes its usual step)."""
_DISTANCE_NOUN = r"(?:distance|gap|clearance|space|room|margin|separation)"
_MORE_AFTER = re.compile(rf"^\s*(?P<side>more|extra|bigger|larger|greater|less|smaller)\b(?:\s+{_DISTANCE_NOUN}\b)?", re.I)
_MORE_FROM_AFTER = re.compile(r"^\s*(?P<more>more|extra)\s+(?:away\s+)?(?P<way>from|towards?)\b", re.I)
"""A length then "more from" / "more towards" an object: a change of distance with its side."""
_AWAY_AFTER = re.compile(r"^\s*(?:away\s+)?(?P<way>from|towards?)\b", re.I)
_MORE_INSIDE = re.compile(r"^(?:\S+\s+)+(?:more|extra)\s+\S+$|^(?:an?|one)\s+(?:additional|extra|further)\s", re.I)
"""The same with "more" inside the length ("2 more cm from it", "an extra inch from the jug")."""
_NOUN_BEFORE = re.compile(rf"\b(?:an?\s+)?{_DISTANCE_NOUN}\s+(?:of\s+)?$", re.I)
_EXACT_DISTANCE_BEFORE = re.compile(
    rf"\b(?:the\s+|a\s+|your\s+|its\s+)?{_DISTANCE_NOUN}\s+(?:to|from|with|around|of|off)\s+(?:(?!\b(?:by|and|then|but)\b)"
    r"[\w'-]+\s+){1,4}?(?:at|to|is|'s|be|equal\s+to|(?:should|must|shall|has\s+to|needs?\s+to|ought\s+to)\s+"
    r"(?:be|stay|remain)(?:\s+at)?|stays?(?:\s+at)?|remains?(?:\s+at)?)\s+(?:(?:exactly|precisely|just)\s+)?$", re.I)
"""An exact distance from an object ("keep the distance to the apple at 15 cm", "set the gap from the
bowl to 14 cm"): no feature sets a distance to a value (it moved 15 cm further, as a change), so it is
asked about; with a bound it is a minimum (`_NOUN_FIRST_RE`)."""


_CONSTANCY = re.compile(r"\b(?:always|at\s+all\s+times|(?:the|for\s+the)\s+(?:whole|entire)\s+(?:time|way|path|motion|run)|"
                        r"all\s+the\s+(?:time|way)|throughout|constantly|continuously|all\s+along|the\s+whole\s+way)\b", re.I)
_MOVE_BEFORE = re.compile(r"\b(?:move|go|push|shift|get|come|bring|put|take|nudge|step|drift|pull|slide|back|set|"
                          r"moving|going|pushing|shifting)\b", re.I)
"""A distance kept all the time ("six inches clear of the jug at all times", "always 18 cm clear of
the apple": a push of that much) is a minimum, as "keep" makes it, and so is "D clear of X" (a
state, as "stay clear of"); not after a verb of moving in its part ("move 5 cm away from the bowl
the whole way", "move 5 cm clear of the bowl" are changes)."""


_BOUND_NOUN_AFTER = re.compile(
    r"^\s*(?:(?:minimum|min\b\.?|at\s+(?:the\s+)?(?:very\s+)?least)\s+(?:of\s+)?(?:distance|gap|clearance|space|room|margin|"
    r"separation|buffer)\b|(?:clear|away)\s*,?\s+(?:minimum|min\b\.?|at\s+(?:the\s+)?(?:very\s+)?least|at\s+(?:a\s+)?minimum)\b)"
    r"(?!\s+(?:from|to|of|off|around|round|between|with|near|by)\b)", re.I)
"""A bound and a noun of room after the amount, with no object after them ("apple: 22 cm minimum
gap", "cup 12cm min clearance", "for the jug, 20 cm minimum distance", "the bowl: keep 12 cm clear
minimum"): a minimum distance from
the object the line names elsewhere (it asked which way)."""


_KEPT_BEFORE = re.compile(rf"\b{_STAY}\s+(?:(?:at\s+(?:the\s+)?(?:very\s+)?least|a\s+good|a\s+full|a\s+safe)\s+)?$", re.I)
_FROM_AFTER = re.compile(r"^\s*(?:(?:away|clear|back)\s+)?(?:from|of|off)\b", re.I)


def _kept_from(q: Quantity, text: str) -> Quantity:
    """A length with no number kept from a thing ("keep a few inches from the cup", "stay a hand
    away from the jug") says the way (further) though not how much: amounts11, it was asked which
    way first, and only then how many, so the way rides with the amount (`implied`) and the one
    question left is how much."""
    if not (_KEPT_BEFORE.search(text[: q.span[0]]) and _FROM_AFTER.match(text[q.span[1]:])):
        return q
    return replace(q, distance_side=1)


_KEEP_CUE = re.compile(r"\b(?:keep(?:s|ing)?|stay(?:s|ing)?|remain(?:s|ing)?|hold(?:s|ing)?|maintain(?:s|ing)?|"
                       r"leav(?:e|es|ing)|give(?:s)?|clear)\b", re.I)
_OBJECT_PLACE = re.compile(r"\b(?:clear\s+of|away\s+from|from|off(?:\s+of)?)\s+(?:the|that|this|your|my|its)?\s*\S*", re.I)
_TRAILING_BOUND = re.compile(r"^\s*,?\s*(?:at\s+(?:the\s+)?(?:very\s+)?least|at\s+(?:a\s+|the\s+)?minimum|minimum|min\b\.?|"
                             r"or\s+(?:more|further|farther|over))", re.I)
_TOPIC_BEFORE = re.compile(r"\s*(?:(?:for|as\s+for|regarding)\s+)?(?:the|that|this|your)?\s{3,}[:\-\u2013]\s*"
                           r"(?:(?:keep|stay|leave|give\s+it)\s+)?", re.I)
"""A scene object said first as the topic (its name blanked by `_mask`), then the amount: "the jug: 15 cm
at the very least"."""
_PART_CUT = re.compile(r"[;.!?]|\b(?:and|then|but|while|plus)\b", re.I)


def _object_first_minimum(before: str, after: str) -> tuple[int, int] | None:
    """(start in `before`, end in `after`) of the words of a minimum distance said object first ("from the
    apple keep 12 cm at least", "stay clear of the bowl by at least 14 cm", "the jug: keep 15 cm
    off it minimum"), else None. amounts11: the minimum patterns read the object after the amount
    only, so these were a 14 cm push (or an absent "apple keep"). A bound must be said (before or
    after the amount) and a word of keeping, in the same part of the line, with no change word
    ("further from the cup, 2 cm at least" is a change) and no object after the amount."""
    if _TOPIC_BEFORE.fullmatch(before) and _TRAILING_BOUND.match(after) and not _CHANGE_WORDS.search(after):
        return len(before), _TRAILING_BOUND.match(after).end()  # "the water jug: 15 cm at the very least"
    cuts = list(_PART_CUT.finditer(before))
    part_start = cuts[-1].end() if cuts else 0
    part = before[part_start:]
    place = _OBJECT_PLACE.search(part)
    if place is None or not _KEEP_CUE.search(part) or _CHANGE_WORDS.search(part) or _CHANGE_WORDS.search(after):
        return None
    head = _MIN_BEFORE.search(part, place.end())
    trailing = _TRAILING_BOUND.match(after)
    if trailing is None and (head is None or not re.search(r"\b(?:least|minimum|less\s+than|min)\b", head.group(0), re.I)):
        return None  # "from the bowl keep 3 cm" alone: a bound is not said
    rest = after[trailing.end():] if trailing else after
    if _MIN_AFTER.match(rest) or _CHANGE_WORDS.match(rest.lstrip()):
        return None
    # the span leaves the object's name out (the feature reads it): "keep 12 cm at least", "by at least 14 cm"
    start = part_start + (head.start() if head is not None else len(part))
    return start, trailing.end() if trailing else 0


def _with_role(q: Quantity, text: str) -> Quantity:
    """A length or number is a minimum distance when its words say so, a maximum (asked
    about) when they say that, and a change of distance with its side when a distance
    word and "more"/"less" stand around it ("a distance of 0.1 more from X")."""
    if q.kind == "unclear":
        return _kept_from(q, text)
    if q.kind not in ("length", "number"):
        return q
    before, after = text[: q.span[0]], text[q.span[1]:]
    noun, more = _NOUN_BEFORE.search(before), _MORE_AFTER.match(after)
    if noun is not None and more is not None:
        side = -1 if more.group("side").lower() in ("less", "smaller") else 1
        start, end = noun.start(), q.span[1] + more.end()
        return replace(q, words=text[start:end].strip(), span=(start, end), distance_side=side)
    more_from = _MORE_FROM_AFTER.match(after)
    if more_from is not None:  # "2 cm more from it": further from it (it asked which way)
        side = 1 if more_from.group("way").lower() == "from" else -1
        end = q.span[1] + more_from.end("more")
        return replace(q, words=text[q.span[0]:end].strip(), span=(q.span[0], end), distance_side=side)
    away = _AWAY_AFTER.match(after)
    if away is not None and _MORE_INSIDE.search(q.words):  # "2 more centimetres from it", "one more cm from it"
        return replace(q, distance_side=1 if away.group("way").lower() == "from" else -1)
    height = _HEIGHT_AFTER.match(after)
    if height is not None or _HEIGHT_BEFORE.search(before):
        end = q.span[1] + (height.end() if height is not None else 0)
        words = text[q.span[0]:end].strip()
        if height is not None and _STATE_BEFORE.search(before) and _ORDER_AFTER.search(text, end):
            # round 16 (val16): "it's nobbut an inch off the table, lift it up": how high it is now, the reason
            return Quantity("state", q.value, words, (q.span[0], end))
        return Quantity("unclear", q.value, words, (q.span[0], end),
                        note=f"I can move the path up or down by an amount, not to a height ('{words}'). "
                             "Say how much higher or lower instead, e.g. 'go up 5 cm'.")
    exact = _EXACT_DISTANCE_BEFORE.search(before)
    if exact is not None and not _MIN_BEFORE.search(before):  # (the span stays the amount's: the object is in it)
        return Quantity("unclear", q.value, q.words, q.span,
                        note=f"I can't set a distance to exactly {q.words}, but I can keep the path at least "
                             f"{q.words} from the object, or move it closer or further by an amount: say e.g. "
                             f"'at least {q.words} from the cup' or '2 cm closer to the cup'.")
    tail = _MIN_AFTER.match(after)
    if tail is None and (first := _object_first_minimum(before, after)) is not None:
        start, end = first[0], q.span[1] + first[1]  # "from the apple keep 12 cm at least"
        return Quantity(q.kind, q.value, text[start:end].strip(), (start, end), at_least=True, note=q.note)
    if tail is None:
        bound = _BOUND_NOUN_AFTER.match(after)
        if bound is None:
            return q
        end = q.span[1] + bound.end()  # "apple: 22 cm minimum gap": a minimum from the object the line names
        return Quantity(q.kind, q.value, text[q.span[0]:end].strip(), (q.span[0], end), at_least=True, note=q.note)
    head = _MIN_BEFORE.search(before)
    if head is None and tail.group("bound"):  # "15 cm or more from X", "16 cm minimum distance to X"
        head = re.search(r"$", before)
    if head is None and (_CONSTANCY.search(_clause(text, q.span)) or re.match(r"\s*clear\b", after, re.I)) \
            and not _MOVE_BEFORE.search(_clause(text, (q.span[0], q.span[0]))):
        head = re.search(r"$", before)  # "six inches clear of the jug at all times": a bound kept all the way
    if head is None:  # "move 4 cm away from X" is a change; "keep 4 cm away from X" a minimum
        maximum = _MAX_BEFORE.search(before)
        if maximum is None:
            return q
        words = text[maximum.start(): q.span[1] + tail.end()].strip()
        return Quantity("unclear", q.value, words, (maximum.start(), q.span[1] + tail.end()),
                        note=f"I can keep the path at least some distance from an object, but not within a "
                             f"distance of it ('{words}'). Say how much closer instead, e.g. 'get 5 cm closer'.")
    if _CHANGE_WORDS.search(re.sub(r"\bor\s+(?:more|further|farther)\b", " ", after[: tail.end()])):
        return q
    start = head.start()
    end = q.span[1] + tail.end()
    return Quantity(q.kind, q.value, text[start:end].strip(), (start, end), at_least=True, note=q.note)


def parse_modifiers(text: str, object_names=()) -> Modifiers:
    """The intensity and the amount a line says (`Modifiers`), remembered per line and
    names: one line is read ten times over (the scope check, each compound part, the
    follow-ups), and `Modifiers` is frozen."""
    return _parse_modifiers(text, tuple(object_names))


@lru_cache(maxsize=4096)
def _parse_modifiers(text: str, object_names: tuple[str, ...]) -> Modifiers:
    words: list[str] = []
    quantities = find_quantities(text, object_names)
    intensity = W_PLAIN
    small, large = _SMALL_RE.search(text), _LARGE_RE.search(text)
    if small:
        intensity = W_SMALL
        words.append(small.group(0))
    elif large:
        intensity = W_LARGE
        words.append(large.group(0))
    kinds = ("length", "number", "factor", "unknown", "unclear")
    first = {k: next((q for q in quantities if q.kind == k), None) for k in kinds}
    at_least = any(q.at_least for q in quantities)
    implied: list[tuple[str, int]] = []
    residual = text
    for q in sorted(quantities, key=lambda q: q.span, reverse=True):
        start, end = q.span
        if q.kind == "factor":
            implied.append((SPEED, 1 if q.value > 1 else -1))
            keep = " speed "
        elif q.at_least:
            implied.append((DISTANCE, 1))
            keep = " away from "
        elif q.distance_side:
            implied.append((DISTANCE, q.distance_side))
            keep = " further " if q.distance_side > 0 else " closer "
        elif q.kind in ("length", "number"):
            by = re.search(r"\bby\s*$", residual[:start], re.I)  # "right by 0.1" is "right"
            start = by.start() if by else start
            keep = " "
        else:
            continue
        residual = residual[:start] + keep + residual[end:]
    repeat = False
    if len(quantities) == 1 and quantities[0].kind in ("length", "number") and not quantities[0].at_least:
        q = quantities[0]
        more = " more " if (re.search(r"\b(?:more|extra)\s+\S+$", q.words, re.I)  # "2 more cm"
                            or re.match(r"(?:an?|one)\s+(?:additional|extra|further|last|final)\s", q.words, re.I)) else " "
        skeleton = " ".join((text[: q.span[0]] + " <n>" + more + text[q.span[1]:]).split()).strip(" .!")
        repeat = bool(_REPEAT.match(skeleton)) and bool(re.search(r"\b(?:more|another|again|extra|further|additional|last|final)\b",
                                                                      skeleton, re.I))
    words[:0] = [q.words for q in quantities]
    return Modifiers(
        intensity=intensity,
        amount_m=first["length"].value if first["length"] else None,
        words=tuple(words),
        number=first["number"].value if first["number"] else None,
        factor=first["factor"].value if first["factor"] else None,
        at_least=at_least,
        unknown=first["unknown"].words if first["unknown"] else None,
        count=len(quantities),
        repeat=repeat,
        implied=tuple(implied),
        residual=" ".join(residual.split()),
        notes=tuple(q.note for q in quantities if q.note and q.kind != "unclear"),
        unclear=first["unclear"].note if first["unclear"] else None,
    )


def strip_modifiers(text: str, object_names=()) -> str:
    """The utterance without intensity words and numbers (what gets embedded).

    A factor keeps its direction word ("three times slower" -> "slower"), a minimum
    distance becomes "away from"."""
    out = text
    for q in sorted(find_quantities(text, object_names), key=lambda q: q.span, reverse=True):
        if q.kind == "factor":
            keep = "faster" if q.value > 1 else "slower"
        elif q.at_least:
            keep = "away from"
        else:
            keep = ""
        out = out[: q.span[0]] + f" {keep} " + out[q.span[1]:]
    out = re.sub(r"\bby\s*$|\bby\s+(?=[,.;]|$)", " ", out)
    out = _SMALL_RE.sub(" ", out)
    out = _LARGE_RE.sub(" ", out)
    out = " ".join(out.split())
    return out or text.strip()


def with_unit(text: str, unit: str) -> str | None:
    """The text with `unit` put after each of its bare numbers ("go up 2", "cm" -> "go up
    2 cm"; "up 2 and left 3" -> "up 2 cm and left 3 cm": one answer for the line); None
    when the text has no bare number or `unit` is not a length unit."""
    unit = " ".join(unit.lower().strip(" .!").split())
    unit = re.sub(r"^(?:in\s+)?(?:the\s+)?", "", unit)
    if unit not in _UNITS_M:
        return None
    ends = []
    for q in find_quantities(text):
        if q.kind == "number":
            m = _BARE_RE.search(text, q.span[0])
            if m is None:
                return None
            ends.append(m.end())
    if not ends:
        return None
    for end in sorted(ends, reverse=True):
        text = text[:end] + f" {unit}" + text[end:]
    return text


UNIT_WORDS = tuple(u for u in _UNITS_M if u != '"')


_SELF = r"(?:it|you|yourself|the\s+(?:arm|gripper|robot|hand|path|tool|end[\s-]+effector))"
_BETWEEN_SELF_RE = re.compile(rf"\bbetween\s+{_SELF}\s+and\s+(?=\S)", re.I)
_BETWEEN_SELF_AFTER_RE = re.compile(rf"\bbetween\s+(?P<obj>(?:(?!\band\b)[\w'-]+\s+){{1,4}}?)and\s+{_SELF}\b", re.I)
_BOUND_AFTER = r"(?P<after>\s*,?\s+(?:minimum|min\b\.?|at\s+(?:the\s+)?(?:very\s+)?least|at\s+(?:a\s+)?minimum|or\s+more)\b)?"
"""A bound said after the amount ("give the apple 22 cm minimum", "the bowl needs 18 cm at least")."""
_GIVE_ROOM_RE = re.compile(
    rf"\b(?:give|allow|leave)\s+(?P<obj>(?:(?!\b(?:{_NUMERAL}|at|a)\b)[\w'-]+\s+){{1,4}}?)(?P<least>(?:at\s+least|no\s+less\s+than|not\s+less\s+than|never\s+less\s+than|a\s+minimum\s+of|"
    r"at\s+(?:a\s+)?minimum|minimum(?:\s+of)?)\s+)?(?:an?\s+(?=\d))?"
    rf"(?P<good>(?:a\s+)?(?:good|full|solid|safe|clear|generous)\s+)?(?P<amount>(?:{_NUMERAL})\s*-?\s*"
    rf"(?:{_UNIT_RE})){_BOUND_AFTER}(?:\s+(?:of\s+)?(?P<noun>room|space|clearance|berth|margin|distance|buffer)\b"
    # no noun: only after "at least" or "a good" or before "minimum" (the conditionals), and at the end of a clause
    # (round 14: an emoji may close the clause, "give the water jug 17 cm at least 🙏")
    r"|(?(least)|(?(good)|(?(after)|(?!))))(?=\s*(?:[,.;!?]|$|[^\w\s]|\s+(?:and|then|but|please|too|at\s+all\s+times|always)\b)))",
    re.I)
""""give the jug 10 cm of room"; without the noun only with "at least" or "a good" ("give the
bowl at least 15 cm", "give the cup a good 10 cm") or a bound after it ("give the apple 22 cm
minimum", "allow the jug 20 cm, minimum"), where nothing else can be meant; "allow" and "leave"
as "give"."""
_SELF_WORDS = r"(?:it|you|yourself|the\s+(?:arm|gripper|robot|hand|path|tool|motion|movement|end[\s-]+effector))"
_OBJECT_NEEDS_RE = re.compile(
    rf"\b(?P<obj>(?:the|that|this|my|your|her|his|our)\s+(?!(?:arm|gripper|robot|hand|path|tool|motion|movement|end)\b)"
    r"[\w'-]+(?:\s+(?!(?:needs?|wants?|should|must|gets?|deserves?|requires?)\b)[\w'-]+)?)\s+"
    r"(?:needs?|wants?|should\s+(?:get|have)|must\s+(?:get|have)|gets?|deserves?|requires?|has\s+to\s+(?:get|have))\s+"
    rf"(?P<least>(?:at\s+least|no\s+less\s+than|a\s+minimum\s+of|minimum(?:\s+of)?)\s+)?"
    rf"(?:(?:a\s+)?(?:good|full|solid|safe|clear|generous)\s+)?(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE})){_BOUND_AFTER}"
    r"(?:\s+(?:of\s+)?(?P<noun>room|space|clearance|berth|margin|distance|buffer)\b)?", re.I)
""""the bowl needs 18 cm minimum", "the cup should get at least 20 cm of room": a minimum distance
said of the object; only with a bound or a noun of room (`_object_needs`), never of the arm itself."""


_OBJECT_NEEDS_NOUN_OF_RE = re.compile(
    rf"\b(?P<obj>(?:the|that|this|my|your|her|his|our)\s+(?!(?:arm|gripper|robot|hand|path|tool|motion|movement|end)\b)"
    r"[\w'-]+(?:\s+(?!(?:needs?|wants?|should|must|gets?|deserves?|requires?)\b)[\w'-]+)?)\s+"
    r"(?:needs?|wants?|should\s+(?:get|have)|must\s+(?:get|have)|gets?|deserves?|requires?|has\s+to\s+(?:get|have))\s+"
    r"(?:an?\s+)?(?:minimum|min\b\.?|minimal|least)\s+(?:clearance|distance|gap|margin|berth|buffer|separation|room|space)\s+"
    rf"of\s+(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))", re.I)
""""the water jug needs a minimum clearance of 140 mm": the noun of room before the amount (round 14's report set,
after its measurement: it asked which way)."""


_NEEDS_CUE = re.compile(r"\b(?:needs?|wants?|should|must|gets?|deserves?|requires?|has)\b", re.I)


def _object_needs(m: re.Match) -> str:
    if not (m.group("least") or m.group("after") or m.group("noun")):
        return m.group(0)
    return f"keep at least {m.group('amount')} from {m.group('obj')}"
_GIVE_NOUN_OF_RE = re.compile(
    rf"\bgive\s+(?P<obj>(?:(?!\b(?:{_NUMERAL}|at|a|an)\b)[\w'-]+\s+){{1,4}}?)an?\s+(?:(?:wide|good|safe|clear|"
    rf"generous|full)\s+)?(?:berth|margin|clearance|gap|buffer)\s+of\s+(?:at\s+least\s+)?"
    rf"(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))", re.I)
""""give the jug a berth of 10 cm", "give the bowl a margin of at least 12 cm": a minimum distance
(as "give the jug a 10 cm berth", which `_GIVE_ROOM_RE` reads)."""
_TRAILING_AT_LEAST_RE = re.compile(
    rf"(?<![\w.])(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))(?P<rest>\s+(?:away\s+|clear\s+|(?:of\s+)?(?:clearance|"
    r"room|space|gap|margin|distance|separation|buffer)\s+)?from\s+"
    r"(?:(?!\b(?:and|then|but)\b)[^,;])*?)\s*,?\s+(?:at\s+(?:the\s+)?(?:least|minimum|very\s+least)|minimum)\b", re.I)

_KEEP_OBJECT_AWAY_RE = re.compile(
    rf"\b(?P<verb>keep|hold)\s+(?!{_SELF}\b)(?P<obj>(?:(?!\b(?:at|{_NUMERAL})\b)[\w'-]+\s+){{1,4}}?)(?:at\s+least\s+)?"
    rf"(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))\s+(?:away|clear|off)\b(?!\s+from\b)", re.I)
""""keep the bowl (at least) 15 cm away": the object first, as "keep 15 cm away from the bowl"."""
_CLEARANCE_AROUND_RE = re.compile(
    rf"(?<![\w.])(?:an?\s+)?(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))\s+(?:of\s+)?"
    r"(?P<noun>clearance|room|space|margin|gap|berth)\s+(?:around|from|to|near|by|round|off)\s+", re.I)
""""15 cm clearance around the bowl", "a 14 cm margin from the jug": a minimum distance. (Round 20, val20: a berth
"off" the thing, the helm's word: "keep a 15 cm berth off the water jug" moved 15 cm further.)"""
_TO_SPARE_RE = re.compile(
    rf"\b(?P<verb>pass(?:es|ing)?|go(?:es|ing)?\s+(?:past|by|around|round)|get\s+past|clear(?:s|ing)?|skirt(?:s|ing)?)\s+"
    rf"(?P<obj>(?:(?!\bwith\b)[\w'-]+\s+){{1,4}}?)with\s+(?:at\s+least\s+)?(?:(?:a\s+)?(?:good|full|solid)\s+)?"
    rf"(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))\s+(?:to\s+spare|of\s+(?:room|space|clearance|margin|distance))\b",
    re.I)
""""pass the bowl with 15 cm to spare": a minimum distance (it moved 15 cm closer: "pass ...
bowl" reads as closer, and the amount went with it)."""
_FROM_THEN_AT_LEAST_RE = re.compile(
    rf"\bfrom\s+(?P<obj>(?:(?!\b(?:and|then|but)\b)[\w'-]+\s*){{1,4}}?)\s*,?\s+(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))"
    r"\s+(?:at\s+(?:the\s+)?(?:least|minimum|very\s+least)|minimum)\b", re.I)
""""keep your distance from the bowl, 15 cm at least": the amount after the object."""
_AMOUNT_MINIMUM_FROM_RE = re.compile(
    rf"(?<![\w.])(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))\s+(?:at\s+(?:the\s+)?)?minimum\s+(?=(?:away\s+)?from\b)",
    re.I)
""""15 cm minimum from the bowl": at least 15 cm from the bowl."""

_FROM_THEN_AT_LEAST_RE, _AMOUNT_MINIMUM_FROM_RE, _TRAILING_AT_LEAST_RE, _CLEARANCE_AROUND_RE = map(guarded, (
    _FROM_THEN_AT_LEAST_RE, _AMOUNT_MINIMUM_FROM_RE, _TRAILING_AT_LEAST_RE, _CLEARANCE_AROUND_RE))
"""Every line is reworded, and few hold a clearance said this way: the patterns that cost most
to scan first check for the words they need ("least", "minimum", "room": `patterns.guarded`)."""


_MORE_OF = r"(?:extra|additional|another|further|added|more)"
_EXTRA_ROOM_RE = re.compile(
    rf"\b(?:(?P<verb>give|allow|leave|add|adds|adding|(?:throw|chuck|put|stick|add)\s+in)\s+(?P<obj>(?:(?!\b(?:{_NUMERAL}|an?|at|some|{_MORE_OF})\b)"
    rf"[\w'-]+\s+){{1,4}}?)?)?(?:(?P<art>an?|some)\s+)?(?:(?P<more>{_MORE_OF})\s+)?(?:(?P<num>{_WORDS}){_UNIT_GAP}|(?<=\s))"
    rf"(?:(?P<more2>more|extra)\s+)?(?P<unit>{_UNIT_RE})\s+(?:(?P<more3>more|extra)\s+)?(?:of\s+)?"
    r"(?:(?:breathing|elbow|wiggle|head)\s+)?(?P<noun>room|space|clearance|gap|margin|berth|buffer|distance|separation)\b"
    r"(?:\s+(?P<prep>around|round|from|to|near|by|between|with|off)\b)?", re.I)
"""Room said as MORE of it: "give the apple an extra 3 cm of space", "an additional 5 cm of clearance
from the bowl", "add 3 cm of space around the jug", "leave another 2 cm of room around the apple": a
change of distance (further by that much), not a minimum; read as "3 cm further from the apple" (the
clearance readers below took it for "at least 3 cm", which the path already kept: nothing moved, an
amount silently dropped). Without a word of more (or "add") it is left to them ("give the cup 10 cm
of room" is a minimum)."""


_EXTRA_ROOM_RE = guarded(_EXTRA_ROOM_RE)


def _extra_room(m: re.Match) -> str:
    more = m.group("more") or m.group("more2") or m.group("more3")
    verb = " ".join((m.group("verb") or "").lower().split())
    if verb.endswith(" in"):
        verb = "add"  # "throw in an extra 2 cm of clearance" (it was refused as throwing)
    if not more and not verb.startswith("add"):
        return m.group(0)
    num = m.group("num") or ("1" if (m.group("art") or "").lower() in ("a", "an") and m.group("more") else None)
    if num is None:
        return m.group(0)  # "some extra cm of room": how many is asked
    amount = f"{num.strip()} {m.group('unit')}"
    obj = (m.group("obj") or "").strip()
    if obj.lower() in ("it", "yourself", "me", "us", "them"):
        obj = "it" if obj.lower() == "it" else ""
    lead = "move " if verb else ""
    if obj and not verb.startswith("add"):
        return f"{lead}{amount} further from {obj}" + (f" {m.group('prep')}" if m.group("prep") else "")
    if m.group("prep"):
        return f"{lead}{amount} further from"
    return f"{lead}{amount} further" + (f" from {obj}" if obj else "")


_TARGET_LINK = (r"(?:,|:|-|at|to|of|is|'s|be|equal\s+to|(?:should|must|shall|has\s+to|needs?\s+to|ought\s+to)\s+"
                r"(?:be|stay|remain)(?:\s+at)?|stays?(?:\s+at)?|remains?(?:\s+at)?)")
_MIN_WORDS = (r"at\s+(?:the\s+)?(?:very\s+)?least|no\s+less\s+than|not\s+less\s+than|never\s+(?:less\s+than|under|below)|"
              r"a\s+minimum\s+of|at\s+(?:a\s+)?minimum|minimum(?:\s+of)?")
_NOUN_FIRST_RE = re.compile(
    rf"\b(?:(?:the|a|your|its|my)\s+)?(?P<min>min(?:imum|\.)?\s+)?(?:distance|clearance|gap|separation|margin|space|room)\s+"
    rf"(?:to|from|with|around|of|off)\s+(?P<obj>(?:(?!\b(?:at|to|of|is|be|should|must|shall|has|needs?|ought|stays?|"
    rf"remains?|equal|and|then|but)\b)[\w'-]+\s*){{1,4}}?)\s*{_TARGET_LINK}\s+(?P<before>(?:{_MIN_WORDS})\s+)?"
    rf"(?P<amount>(?:{_NUMERAL})\s*-?\s*(?:{_UNIT_RE}))(?P<after>\s+(?:minimum|min\b\.?|or\s+(?:more|greater|further)|"
    r"at\s+(?:the\s+)?(?:very\s+)?least))?", re.I)
""""keep the clearance to the apple at 15 cm minimum", "the distance to the cup should be at least 15
cm", "the min gap from the bowl is 14 cm": the distance named first, then its object and a bound:
a minimum (the first moved 15 cm further, as a change; the second asked which way). Without a bound
("keep the distance to the apple at 15 cm") it is an exact distance, which `_with_role` asks about."""


def _noun_first_minimum(m: re.Match) -> str:
    if not (m.group("min") or m.group("before") or m.group("after")):
        return m.group(0)
    return f"at least {m.group('amount')} from {m.group('obj').strip()}"


def reword_clearance(text: str) -> str:
    """A minimum distance said the other way round, in the words the amount reader and
    the templates know: "between it and the jug" (either order) is "from the jug", "give
    the jug 10 cm of room" is "keep at least 10 cm from the jug", "10 cm away from the jug
    at least" is "at least 10 cm away from the jug". Why here: without it the "and" of
    "between it and X" cuts the line in two and "the jug" alone is refused as unclear.
    Also "keep the bowl 15 cm away" and "15 cm clearance around the bowl"."""
    out = _BETWEEN_SELF_RE.sub("from ", text)
    out = _BETWEEN_SELF_AFTER_RE.sub(lambda m: f"from {m.group('obj').strip()}", out)
    out = _EXTRA_ROOM_RE.sub(_extra_room, out)
    out = _GIVE_NOUN_OF_RE.sub(lambda m: f"keep at least {m.group('amount')} from {m.group('obj').strip()}", out)
    out = _GIVE_ROOM_RE.sub(lambda m: f"keep at least {m.group('amount')} from {m.group('obj').strip()}", out)
    if _NEEDS_CUE.search(out) and _AMOUNT_CUE.search(out):
        out = _OBJECT_NEEDS_NOUN_OF_RE.sub(lambda m: f"keep at least {m.group('amount')} from {m.group('obj')}", out)
        out = _OBJECT_NEEDS_RE.sub(_object_needs, out)
    out = _TO_SPARE_RE.sub(lambda m: f"keep at least {m.group('amount')} from {m.group('obj').strip()}", out)
    out = _FROM_THEN_AT_LEAST_RE.sub(lambda m: f"at least {m.group('amount')} from {m.group('obj').strip()}", out)
    out = _AMOUNT_MINIMUM_FROM_RE.sub(lambda m: f"at least {m.group('amount')} ", out)
    out = _TRAILING_AT_LEAST_RE.sub(lambda m: f"at least {m.group('amount')}{m.group('rest')}", out)
    out = _KEEP_OBJECT_AWAY_RE.sub(lambda m: f"{m.group('verb')} at least {m.group('amount')} from {m.group('obj').strip()}",
                                   out)
    out = _NOUN_FIRST_RE.sub(_noun_first_minimum, out)
    return _CLEARANCE_AROUND_RE.sub(lambda m: f"keep at least {m.group('amount')} from ", out)


_TAKE_OFF_VERB = (r"(?:take[sn]?|taking|took|knock(?:s|ed|ing)?|shave[sd]?|shaving|trim(?:s|med|ming)?|cut(?:s|ting)?|"
                  r"chop(?:s|ped|ping)?|lop(?:s|ped)?|shed|remove[sd]?|removing|subtract(?:s|ed|ing)?|lose|losing)")
_ADD_VERB = r"(?:add(?:s|ed|ing)?|put(?:s|ting)?|stick|tack|throw)"
_STRESS = r"(?:(?:a\s+)?(?:good|full|solid|whole|decent)\s+)"
_LENGTH_AMOUNT = rf"(?:{_STRESS}?(?:(?:{_WORDS}){_UNIT_GAP})?(?:{_UNIT_RE}))"
_PART_AMOUNT = rf"(?:(?:{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)|{_FRACTION}|half)"
_NOUN_OWNER = r"(?:(?:the|its|it'?s|your|this|that|our|my|overall|current|whole)\s+)*"
_ON_A_QUANTITY_RE = re.compile(
    rf"\b(?:(?P<off>{_TAKE_OFF_VERB})|(?P<on>{_ADD_VERB}))\s+(?:(?:another|an\s+extra|a\s+further)\s+(?=\d))?"
    rf"(?P<hedge>{_HEDGE}\s+)?(?P<amount>{_LENGTH_AMOUNT}|{_PART_AMOUNT}|(?P<bare>{_DIGITS}))\s+(?(off)(?:off(?:\s+of)?|from)|(?:onto|to|on))\s+{_NOUN_OWNER}"
    r"(?P<noun>height|elevation|altitude|(?:speed|pace|velocity|tempo)|(?:time|duration|run\s*time|cycle\s+time)|"
    r"(?:distance|gap|clearance|space|room|margin|separation))\b(?:\s+(?:to|from|between|with|around|of)\b)?", re.I)
"""An amount taken off or added to a quantity of the motion: "take a good inch off the height"
(asked which way), "knock 20% off the speed", "take a third off the speed" (read as "a third
cm": the unit of the line's other length), "add 2 cm to the gap to the cup", "shave 10% off
the time"; a hedge before the amount stays with it ("knock about 20% off its speed": about 20%
slower), and a bare number is a change in scene units ("take 0.05 off the speed": slower by 0.05,
LaTTe's speed change; on a metric scene the unit is asked as for "slower by 0.05")."""


_SPEED_TARGET = (rf"(?:(?:an?|one)\s+)?(?:{_FRACTION}|\d+(?:\.\d+)?\s*(?:%|percent\b|per\s+cent\b))\s+(?:of\s+)?"
                 r"(?:(?:the|its|it'?s|your|normal|full|usual|current)\s+)*(?:speed|pace|tempo|velocity)\b")
_VERB_TO_A_SPEED_RE = re.compile(
    r"\b(?:(?P<down>drop|lower|dial|knock|ease|wind|throttle)|(?P<up>raise|push|crank|bump)|(?P<either>bring|take|turn|put|set))"
    r"(?:\s+(?:it|things|this|that|everything))?(?:\s+(?P<way>down|back|up))?\s+to\s+(?=" + _SPEED_TARGET + ")", re.I)
"""A verb of height said of a speed it goes to: "drop to half speed", "lower it to half speed",
"bring it down to 60% speed" (refused: it also named vertical; "drop it down" was refused as
letting go of an object): the verb is the speed's, read as "slow down to" ("speed up to" with
"up", "raise", "push", "crank", "bump")."""


def reword_verb_to_a_speed(text: str) -> str:
    """`_VERB_TO_A_SPEED_RE`: "lower it to half speed" as "slow down to half speed"."""
    if " to " not in text.lower():
        return text

    def said(m: re.Match) -> str:
        way = (m.group("way") or "").lower()
        if way in ("down", "back") or (m.group("down") and way != "up"):
            return "slow down to "
        if way == "up" or m.group("up"):
            return "speed up to "
        return "go to "  # "bring it to 150% speed": the target says which way
    return _VERB_TO_A_SPEED_RE.sub(said, text)


def reword_amount_on_a_quantity(text: str) -> str:
    """`_ON_A_QUANTITY_RE` said as a change the readers know: "take a good inch off the height"
    as "lower by an inch", "add 20% to the speed" as "20% faster", "take 2 cm off the gap to the
    cup" as "2 cm closer to the cup", "shave 10% off the time" as "10% less time". A length
    said of the speed or a per cent of the height keeps its words and is asked about (the
    reword stays out of it)."""
    text = reword_verb_to_a_speed(text)

    def said(m: re.Match) -> str:
        off = m.group("off") is not None
        noun = m.group("noun").lower()
        amount = re.sub(rf"^{_STRESS}", lambda g: "a " if g.group(0).lower().startswith("a") else "", m.group("amount"),
                        flags=re.I)
        amount = re.sub(r"^a(?=\s+[aeiou])", "an", amount, flags=re.I)
        amount = f"{m.group('hedge') or ''}{amount}"
        length = re.search(rf"(?:{_UNIT_RE})$", amount, re.I) is not None
        bare = m.group("bare") is not None
        timing = noun.split()[0] in ("time", "duration", "run", "runtime", "cycle")
        if bare and timing:
            return m.group(0)  # "take 2 off the time": 2 what? asked about as said
        if noun in ("height", "elevation", "altitude"):
            return m.group(0) if not (length or bare) else f"{'lower' if off else 'raise it'} by {amount}"
        if noun.split()[0] in ("speed", "pace", "velocity", "tempo") and bare:
            return f"{'slower' if off else 'faster'} by {amount}"
        if not bare and length == (noun.split()[0] in ("speed", "pace", "velocity", "tempo") or timing):
            return m.group(0)  # "take 2 cm off the speed", "add 20% to the gap": asked about as said
        if noun.split()[0] in ("speed", "pace", "velocity", "tempo"):
            return f"{amount} {'slower' if off else 'faster'}"
        if not length and not bare:
            return f"{amount} {'less' if off else 'more'} time"
        rel = m.group(0).rstrip().rsplit(None, 1)[-1].lower()
        prep = rel in ("to", "from", "between", "with", "around", "of")
        return f"{amount} {'closer' if off else 'further'}" + ((" to" if off else " from") if prep else "")
    return _ON_A_QUANTITY_RE.sub(said, text)


_SAME_AGAIN_RE = re.compile(
    r"(?P<cut>,|;|\band\b|\bthen\b|\bplus\b)\s+(?:then\s+)?(?:by\s+)?(?P<same>the\s+same(?:\s+(?:amount|distance|again))?"
    r"|as\s+much(?:\s+again)?|that\s+much(?:\s+again)?)(?=\s+(?:to\s+the\s+|towards?\s+|further\s+|closer\s+)?[a-z])",
    re.IGNORECASE)


def reword_same_amount(text: str) -> str:
    """"up 2 cm and the same to the left" as "up 2 cm and 2 cm to the left": a later part
    that says "the same" / "as much" takes the one length said before it in the line (it was
    refused as unclear: "the same to the left" refers to nothing alone). With no length
    before, or more than one, the line is left as it is (and asked about)."""
    hit = _SAME_AGAIN_RE.search(text)
    if hit is None:
        return text
    before = [q for q in find_quantities(text[: hit.start()]) if q.kind in ("length", "number")]
    if len(before) != 1 or before[0].at_least:
        return text
    amount = before[0].words
    return text[: hit.start("same")] + amount + text[hit.end("same"):]


_TOPIC_RE = re.compile(r"^\s*(?:(?:as\s+)?for|with|regarding|re|about)?\s*(?P<topic>(?:the|that|this|your|my)\s+)?"
                       r"(?P<name>[\w' -]+?)\s*,\s+(?=\S)", re.I)


def reword_topic(text: str, object_names=()) -> str:
    """"for the jug, 20 cm minimum distance" / "the apple, 25 cm minimum clearance" as "the jug: ...":
    a scene object said first as the topic, then an amount (cut at the comma, "for the jug" alone was
    refused as a part it could not read, and the amount with it). Only when the topic is a name and
    nothing else, and the rest holds an amount."""
    if "," not in text or not object_names:
        return text
    m = _TOPIC_RE.match(text)
    if m is None or not _AMOUNT_CUE.search(text[m.end():]):
        return text
    name = m.group("name").strip().lower()
    if not any(name == n.lower() or name == n.lower().split()[-1] for n in object_names):
        return text
    return f"{(m.group('topic') or '')}{m.group('name').strip()}: {text[m.end():]}"


def reword_heard_numbers(text: str) -> str:
    """"go up to inches" as "go up 2 inches": a unit with "to"/"too" before it and no number is
    dictation's "two" (`_LONE_UNIT_RE`); written out so that no reader takes "up to" for an
    approach ("go up to inches" asked which object to get closer to)."""
    if not _LONE_UNIT_CUE.search(text) or _ABOUT_UNITS.search(text):
        return text
    return _LONE_UNIT_RE.sub(lambda m: f"2 {m.group('unit')}" if m.group("two") else m.group(0), text)


_CARRIED = "the unit said in the same line"


def reword_carried_units(text: str) -> str:
    """The line with the unit written after each bare number that takes the line's one unit
    (`_carry_unit`): "3 cm up and 3 more to the right" as "... 3 cm more to the right", so
    each part of a compound reads its amount whole (the part alone asked "3 what?")."""
    carried = [q for q in find_quantities(text) if q.kind == "length" and q.note.endswith(_CARRIED)]
    for q in sorted(carried, key=lambda q: q.span, reverse=True):
        unit = re.search(rf"read as \S+ (?P<unit>\S+), {_CARRIED}$", q.note)
        number = _BARE_RE.match(text, q.span[0])
        if unit is None or number is None:
            return text
        text = text[:number.end()] + f" {unit.group('unit')}" + text[number.end():]
    return text

