"""Which way a correction points, read from its words: a small lexicon per opposite pair.

Why: sentence embeddings barely see direction. cos("Stay further away from X", "Stay
closer to X") is 0.97 with our model, and the paper's own failures ("Go to the upper
part" -> down, "Move to the cake" -> further) are of this kind; negations and complaints
("don't go any higher", "too close to the cup") are worse, because the embedding sees
"higher" and "close". The embedding is good at telling *which pair* (vertical, lateral,
depth, object distance, speed) and *which object*; these words are good at telling
*which side*. The matcher combines the two (see `Matcher._decide`).

How: every pattern names an axis and a side (+1: up, right, forward, further, faster).
Longer patterns claim their words first, so "speed up" is speed, not vertical, and
"back off" is distance, not depth; "closer to the table" is vertical (the table is the
support surface, not an object). A hit is flipped by a negation or a complaint before
it in the same clause ("not", "don't", "stop", "never", "no", "less", "too"): "too
high" means go lower. Distance words count only in a clause that names a scene object,
and weak words ("to", "at") only when nothing stronger speaks for that axis. An axis
whose hits disagree is *contradictory* (sign 0): the matcher asks rather than guess.

Axes are tied to templates by their deformation and parameters, not by id, so any pack
built on the same deformations (e.g. feeding's speed) gets the same reading.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace

from extract_chat.language.patterns import compiled
from extract_chat.language.politeness import POLITE_IF
from extract_chat.language.speed_talk import speed_idioms
from extract_chat.language.vocabulary import MOTION_NAMES, PICTURED_AFTER_THAN, SPEED_NOUN

VERTICAL, LATERAL, DEPTH, DISTANCE, SPEED = "vertical", "lateral", "depth", "distance", "speed"
BITE = "bite"
"""Feeding's bite size: only read where the pack has bite features, so a generic "more"
never moves a manipulation path."""

_SURFACE = (r"(?:the\s+)?(?:table(?:\s*top)?|surface|floor|ground|desk(?:\s*top)?|work\s*bench|bench(?:\s*top)?|counter(?:\s*top)?|"
            r"work\s*top|work\s+surface)")
"""The support surface, by any of its names ("the desk", "the bench", "the counter", "the worktop"): a place
under the path, never a scene object (set 7: "it sails over the bench too high" was refused, the bench
being no object of the scene)."""
_HIGH_PLACE = r"(?:the\s+)?(?:ceiling|roof|rafters|stratosphere|heavens|moon)"
"""Places high above the work ("near the ceiling"): said of the motion, too high."""

_WHY_NOT = (r"(?:why\s+(?:not|don'?t|doesn'?t|isn'?t|aren'?t|won'?t|wouldn'?t|can'?t|couldn'?t|didn'?t|"
            r"(?:is|are|does|do|did|will|would|can|could)\s+(?:it|this|that|you|we|the\s+\w+)\s+not)|"
            # asks11: the same plea without "why", the negated modal before its subject ("couldn't it go higher",
            # "can't you go a bit quicker"), or "could it not" with a small amount of a comparative ("could it not go a
            # bit quicker"); the statement form ("it couldn't go any slower") has the subject first and is no plea, and
            # a bare "could you not rush it" / "could you not go higher" is the British "please don't" (left alone)
            r"(?<!\bit\s)(?<!\byou\s)(?:(?:can'?t|couldn'?t|won'?t|wouldn'?t)\s+(?:it|you|we|the\s+(?:arm|robot|spoon|gripper))(?=\s+"
            r"(?:just\s+|maybe\s+|please\s+)?(?:go|get|move|be|come|stay|keep|try)\b)|"
            r"(?:could|can|would)\s+(?:it|you|we|the\s+(?:arm|robot|spoon|gripper))\s+not(?=\s+(?:just\s+)?(?:go|get|move|be|come|stay|keep)\s+"
            r"(?:(?:a\s+(?:bit|little|touch|tad|wee\s+bit|fair\s+bit)|any|slightly|somewhat|much|just\s+a\s+(?:bit|little|touch|tad))\s+)"
            r"(?:\w+er|more|less|further|farther)\b))|"
            # round 12: with the arm as the subject a bare comparative is the same plea ("could it not stay nearer to
            # the jug" went FURTHER); "you" stays the British "please don't", "so ..." stays negated ("could it not be
            # so quick")
            r"(?:could|can|would)\s+(?:it|the\s+(?:arm|robot|spoon|gripper))\s+not(?=\s+(?:just\s+)?"
            r"(?:go|get|move|be|come|stay|keep)\s+(?:\w+er|further|farther)\b(?!\s+than\b)))")
"""A why-question with a negation suggests what follows ("why not go higher?"), as does a negated modal question
("couldn't it go higher?", "could it not go a bit quicker?")."""
_UP_WORDS = r"(?<![\w'-]\s)up(?=\s+(?:the|its|your|this|that|our)\s)|raise[sd]?|raising|lift(?:s|ed|ing)?|higher|increase[sd]?|boost(?:s|ed)?|bump(?:s|ed)?(?:\s+up)?"
_DOWN_WORDS = r"eas(?:e|es|ed|ing)|drop(?:s|ped|ping)?|lower(?:s|ed|ing)?|reduce[sd]?|cut(?:s|ting)?|decrease[sd]?|sink|knock(?:s|ed)?\s+down"
_SPEED_NOUN = (r"(?:the\s+|its\s+|your\s+|this\s+|that\s+|a\s+|overall\s+)*"
               # round 15: a noun before it ("reduce the tool speed in the vicinity of the bowl" asked), and the revs or
               # the beat as the speed ("take the revs down a bit", "bring the bpm up": both moved the path)
               r"(?:(?:tool|arm|travel|traverse|motion|movement|approach|joint|robot|feed)\s+)?(?:speed|pace|tempo|velocity|revs|rpm|bpm)")
_ROOM_NOUN = r"(?:the\s+|its\s+|your\s+|a\s+)*(?:clearance|gap|margin|berth|offset|separation|stand-?off)"
_TO_BE = r"(?:should|must|needs?\s+to|has\s+to|have\s+to|ought\s+to|will\s+have\s+to|to)\s+be\s+(?:\w+\s+)?"
_MADE_MORE = _TO_BE + r"(?:increased|widened|enlarged|extended|raised|boosted|made\s+(?:bigger|larger|wider|greater|higher))"
_MADE_LESS = _TO_BE + r"(?:reduced|decreased|narrowed|shortened|lowered|cut|made\s+(?:smaller|narrower|tighter|lower|less))"
"""Round 15: a quantity said to be made more or less, in the passive ("the clearance to the water jug is
insufficient and must be increased", "the speed is insufficient; it should be increased": both asked)."""


def _made(noun: str, made: str) -> str:
    """The passive said of `noun`, after it or after an "it" that points back at it (`_MADE_MORE`, `_MADE_LESS`)."""
    return rf"{noun}\b(?:\s+[a-z']+){{0,7}}?\s+{made}|{noun}\b[^.!?]{{0,60}}?[,;]\s*(?:so\s+)?it\s+{made}"
_MAY = r"(?:(?:should|could|can|must|might|needs?\s+to|has\s+to|ought\s+to|to)\s+)?(?:\w+\s+)?"
"""A height word whose object is the speed ("drop the speed a little") or the room ("raise the
clearance"): the words of that noun's axis, claimed before the height words."""

_BITE_NOUN = (r"(?:bites?|spoon(?:ful)?s?|mouthfuls?|portions?|scoops?|helpings?|servings?|forkfuls?|"
              r"(?:the\s+)?(?:amount|quantity)\s+of\s+food|food)")
"""What a feeding bite is called (the spoon itself too: "the spoon is overloaded")."""
_PORTION = (r"(?:bites?|spoonfuls?|mouthfuls?|portions?|scoops?|helpings?|servings?|forkfuls?|"
            r"(?:the\s+)?(?:amount|quantity)\s+of\s+food|food)")
"""The bite without the spoon: a height verb on it is its size ("cut the portions"), while
"raise the spoon" is a height."""
_BITE_DEGREE = (r"so|really|way|a\s+bit|a\s+little|rather|quite|pretty|very|far|too|still|just|kind\s+of|sort\s+of|always|"
                r"much|even|a\s+lot|slightly|somewhat|noticeably|getting|bit")
_BITE_DESCRIBED = (rf"(?:(?:the|these|those|that|this|her|his|their|your|my|each|every|all\s+the|its)\s+)?"
                   rf"(?:{_BITE_NOUN}|(?:(?<=the\s)|(?<=that\s)|(?<=this\s))(?:last|first|next|previous)?\s*one)"
                   r"(?:\s+(?:are|is|were|was|looks?|seems?|feels?|gets?|keeps?\s+being|looked|seemed|felt|got)|'s|'re)\s+"
                   rf"(?:(?:{_BITE_DEGREE}|a\s+bit\s+on\s+the)\s+)*")
"""The bites said to be as they are ("those mouthfuls are huge", "that spoonful was way bigger than
she can manage"): the other size is wanted, unless it is a wish ("I wish the bites were bigger":
`_HYPOTHETICAL`, read in `find_hits`)."""
_BITE_DESCRIBED_RE = re.compile(_BITE_DESCRIBED)
_IF_ONLY = re.compile(r"\bif\s+only\s+$")
_ON_THE_SPOON = (r"(?:on|in|onto|into|per|from|off|of|out\s+of)\s+(?:(?:the|each|every|a|her|his|their|your|that|this)\s+)?"
                 r"(?:spoon|spoonful|bite|mouthful|scoop|forkful|fork|bowl|go|helping|serving|mouth)s?\b|(?:each|every|a|per)\s+"
                 r"(?:bite|spoonful|mouthful|scoop|forkful)\b|at\s+(?:once|a\s+time)")
"""Where a quantity of food goes: "more on the spoon", "less from the bowl", "more per spoonful"."""

_RACE = (r"(?:race|racetrack|race\s*track|grand\s+prix|formula\s+(?:one|1)|f1|rally|derby|sprint|speedway|drag\s+race|"
         r"time\s+trial|competition|contest|olympics|marathon\s+sprint)")
"""Contests of speed: said to be denied ("not a race"), the motion should go slower."""
_ENERGY = (r"(?:pep|oomph|hustle|vim|vigou?r|gusto|zing|zest|verve|get-?up-?and-?go|welly|giddy-?up|"
           r"spring\s+in\s+(?:its|your|the|his|her)\s+step)")
"""Words of liveliness that, said of the motion, mean its speed ("more pep"; "energy" only when given or
put in: "I'm low on energy" is the speaker)."""

_DEGREE_PAIR = (r"(?:too|so|way\s+too|far\s+too|overly|much\s+too)\s+(?!(?:fast|quick\w*|slow\w*|high\w*|low\w*|close\w*|near\w*|"
                r"far|tight|speedy|hasty|tall|much|many|long|little|bit)\b)[a-z]+\s+(?:and|&|but\s+also)\s+(?:too\s+)?")
"""A degree word, another adjective and "and": the degree is also the next adjective's."""

_ROOM_WORDS = r"(?:room|space|distance|clearance|gap|margin|berth|buffer|leeway|detour|daylight)"
_ROOM_WHERE = (r"(?:\s+(?:next\s+to|beside|alongside|near|by|around|round|at|close\s+to|in\s+front\s+of|on)"
               r"(?=\s+(?:the|that|this|its|my|your|his|her|it)\b))?")
"""Where the room is, after the room asked for ("more space beside the cup"): part of the room's phrase."""
_NEAR_HARM = (
    # (the first letter before the look-behinds: this runs at every position of every line)
    r"(?=[najpvw])(?<!\bi\s)(?<!\bwe\s)(?<!\bi\sjust\s)(?<!\bi'd\s)"
    r"(?:nearly|almost|practically|just\s+about|all\s+but|virtually|within\s+an\s+inch\s+of)\s+"
    # verbs of arriving, finishing, holding or a place: their stems, any ending
    r"(?!(?:reach|arriv|gett?|got|mak|made|com|came|go|went|gone|finish|stopp?|end|miss|land|pass|pick|grab|grasp|lift|"
    r"dropp?|plac|return|touching\s+distance)[a-z]*\b)"
    # and words that are no verb of doing
    r"(?!(?:do|does|did|done|put|puts|set|sets|there|every|all|always|never|no|nothing|at|to|in|on|the|a|an|as|same|perfect|"
    r"perfectly|right|ready|over|back|home|too|so|exactly|certainly|definitely|surely|twice|half|double|level|fine|good|"
    r"straight|like|it|its|there|here|up|down|off|out)\b)"
    r"[a-z]+(?:ed|s|ing|t|k)?(?=\s+(?:(?:out|over|off|into|onto|through|against|up|down|at)\s+)?"
    r"(?:the|that|this|my|your|his|her|our|their)\s)", DISTANCE, +1)
"""The words of `_IDIOMS`'s near collision (an entry of its own so its limits can be read)."""

# Everyday wording whose meaning is settled by the phrase itself: a complaint or a
# negation around it does not flip it ("we haven't got all day" wants faster, "don't bump
# the cup" and "it nearly knocked the cup over" both want further). Claimed first.
# (pattern, axis, side)
_OWNED = (r"(?:mouth|lips|face|chin|nose|cheek|plate|bowl|spoon|fork|cup|glass|hand|own)\b")
"""What "her" / "him" own after "up to": "right up to her mouth" is a place, "it's up to her" a choice."""

_PERSON_MOVES = (
    # (the first letters of the subjects before the look-behinds: this runs at every position of every line)
    r"(?=[hstiwm])(?:(?:^|(?<=[,;.!?]\s)|(?<=\band\s)|(?<=\bbut\s)|(?<=\bso\s)|(?<=\bwhen\s)|(?<=\bcause\s)|(?<=\bbecause\s))"
    r"(?:he|she|they|i|we|the\s+(?:patient|person|child|kid|baby|user|man|woman|lady|boy|girl|client|resident|operator)|"
    r"my\s+(?:mum|mom|dad|son|daughter|wife|husband|nan|gran|grandma|grandad|patient)))\s+"
    r"(?:(?:has|have|had|needs?|tries|tried|keeps?|kept|starts?|started|always|just|kind\s+of|sort\s+of|then|sometimes|"
    r"instinctively|literally|actually|basically|still|to)\s+){0,3}")
"""scope9: a person as the subject, with a few words of having to or trying to ("she has to", "he keeps"), before their
own movement (`_IDIOMS`)."""
_PERSON_PART = r"(?:(?:his|her|their|my|our)\s+(?:head|neck|body|face|chin|shoulders?|chair|seat)\s+)?(?:right\s+|all\s+the\s+way\s+)?"
_PERSON_MOVE_END = (r"\b(?!\s+(?:to|towards?|from|near|by|a\s+bit|a\s+little|lower|higher|closer|further|more)\s+(?:the|it|a)\b"
                    r"(?!\s+(?:spoon|fork)\b))")

# safety9: another topic than the arm, said with a direction word (claimed, no way; the line's other words
# still count): time ("up next is the stock take", "up until now it was fine", "back when it worked it was
# faster", "back then"), a route through a building ("down the hall second door on the left", "up the stairs",
# "the first door on the right"), a price that went up, the speaker's own state ("sorry i'm a bit slow today", "i was slow to reply"),
# cooking ("slow cook the beef"), an intransitive "step up" (do better; "it needs to step up, way too
# leisurely" also went UP; "step up the pace" and "step it up" stay a speed). Each moved the arm.
# "back then" is a time only when no order follows it ("move it further back then speed it up" did only the
# speed-up): one list of order words for both "back then" entries (the other topic here, the other senses below)
_NO_ORDER_AFTER = (r"(?!\s+(?:speed|slow|quicken|hurry|go|move|make|bring|take|raise|lower|lift|drop|push|pull|shift|get|"
                   r"come|keep|stay|nudge|ease|give|do|turn|faster|slower|quicker|up|down|left|right)\b)")
"""A negative look-ahead: no order verb or direction word follows (what makes "back then" a time)."""
ORDERED_BACK = "".join(rf"(?<!\b{w}\s)" for w in (
    "move it", "put it", "bring it", "take it", "pull it", "push it", "shift it", "ease it", "nudge it", "go", "move",
    "step", "come", "further", "farther", "bit", "more", "way", "little"))
"""round 18: an order before it makes "back then" the way and a "then" ("move it back then" asked: a time)."""

_OTHER_TOPIC = (
    # (round 19's sweep: "speed up next to the cup" is no "up next": it had no direction word and asked)
    # (round 19, set 19: "the cheese went down well at the market" went DOWN: how a thing was liked)
    r"(?:went|go|goes|going|gone)\s+down\s+(?:well|badly|a\s+treat|a\s+storm|great|fine|nicely)\b|"
    r"up\s+(?:next(?!\s+to\b)|until|till|til|to\s+now|to\s+this\s+point|to\s+then|to\s+yesterday|to\s+today)\b"
    r"|(?:^|(?<=[,;:.!?]\s))(?:(?:we'?re|we\s+are|you'?re|you\s+are|i'?m|i\s+am|they'?re|he'?s|she'?s|it'?s)\s+)?up\s+next"
    r"|" + ORDERED_BACK + r"back\s+(?:when|then" + _NO_ORDER_AFTER + r"|in\s+the\s+day|"
    r"in\s+(?:my|our|the|those)\s+\w+\s+days|in\s+(?:january|february|march|april|may|june|"
    r"july|august|september|october|november|december|spring|summer|autumn|winter|\d{4}))\b"
    r"|(?:up|down)\s+(?:the\s+|those\s+|that\s+)?(?:hall|hallway|corridor|stairs|staircase|steps|road|street|lane|aisle|"
    r"passage|passageway|ramp)\b(?:\s+(?:and\s+)?(?:it'?s\s+|its\s+)?(?:(?:the\s+)?(?:first|second|third|fourth|last|next)\s+"
    r"(?:door|room|turn|turning|exit|one)\s+)?(?:on|to)\s+(?:the|your)\s+(?:left|right))?"
    r"|(?:first|second|third|fourth|fifth|last|next|1st|2nd|3rd|4th)\s+(?:door|room|turn|turning|exit|office|house|street|road|"
    r"corridor|aisle)\s+(?:on|to)\s+(?:the|your)\s+(?:left|right)"
    r"|(?:take\s+(?:the\s+)?|(?<=\band\s))?(?:first|second|third|fourth|1st|2nd|3rd|4th)\s+(?:left|right)"
    r"(?=\s*(?:[,.;!?]|$|(?:and|then|is|after|past|into|onto|at)\b))"
    r"|(?:(?:i'?m|i\s+am|i\s+was|i'?ve\s+been|i\s+feel|i\s+felt|i'?m\s+being|i\s+was\s+being)\s+)"
    r"(?:(?:a\s+(?:bit|little|tad|touch)|so|really|very|too|kind\s+of|sort\s+of|rather|quite|pretty|being|just|always|"
    r"such\s+a)\s+)*(?:slow(?:coach|poke)?|quick|fast|behind)(?!\s+(?:near|by|past|around|round|from|than|with\s+the|"
    r"to\s+the)\b)(?:\s+(?:today|tonight|this\s+morning|this\s+afternoon|this\s+week|at\s+(?:the\s+moment|typing|"
    r"this|reading)|to\s+(?:reply|answer|respond|notice|catch\s+on))\b)?"
    # another person's state, said with what marks a person ("he's slow to warm up", "she's been down with a cold")
    r"|(?:he|she|they)(?:'s|'re|\s+is|\s+are|\s+was|\s+were|'s\s+been|\s+has\s+been|\s+have\s+been)\s+(?:(?:a\s+(?:bit|little)|so|"
    r"really|very|quite|pretty|always|just)\s+)*(?:slow|quick|fast|down|low|up|behind)\s+(?=(?:to\s+(?!the\b|her\b|his\b)[a-z]+|"
    r"with\s+(?:a|the)\s+[a-z]+|today|tonight|this\s+(?:morning|week)|at\s+[a-z]+ing)\b)"
    r"|(?:keep|keeps|kept|keeping)\s+(?:your|his|her|my|our|their)\s+(?:chin|pecker|spirits)\s+up"
    r"|down\s+to\s+(?:the|my|our|her|his|their|your|its)\s+(?:very\s+)?last\b"
    r"|slow[\s-]+(?:cook|cooks|cooking|roast|roasts|roasting|braise|braising|simmer|simmering)\b"
    # a price or an amount that went up or down ("the bus fare went up", "prices have gone down")
    r"|(?:price|prices|fare|fares|cost|costs|rent|bill|bills|temperature|temperatures|taxes|tax|sales|numbers|shares|fees?|"
    r"wages?|salary|salaries|rates?|interest|profits?|inflation)\s+(?:has\s+|have\s+|had\s+|is\s+|are\s+|keeps?\s+)?"
    r"(?:gone|went|go|goes|going|come|came|coming|shot|gone\s+way)\s+(?:up|down)\b"
    r"|step(?:s|ped|ping)?\s+up(?!\s+(?:the\s+|its\s+|your\s+)?(?:speed|pace|tempo|velocity|rate)\b)"
    # safety10: copies of files ("back up the files first" went BACK), the speaker's manner ("i'll be quick, one thing"
    # went FASTER) and the speaker's past act with its subject left out ("left a message for you" went LEFT: "left"
    # before a thing left, never before an amount or a room)
    r"|back(?:s|ed|ing)?\s+up\s+(?:the\s+|my\s+|your\s+|our\s+|all\s+(?:the\s+|my\s+)?|these\s+|those\s+|this\s+|that\s+)?"
    r"(?:files?|data|work|logs?|recordings?|settings|configs?|computer|laptop|phone|drive|disk|database|session|project|"
    r"progress|everything|photos?|pictures?|videos?|documents?|docs?)\b"
    r"|(?:i'?ll|i\s+will|i'?d|let\s+me|we'?ll|we\s+will)\s+be\s+(?:really\s+|very\s+|super\s+|real\s+|dead\s+)?"
    r"(?:quick|fast|brief|slow|speedy|rapid)\b"
    r"|(?:^|(?<=[,;:.!?]\s)|(?<=\bjust\s)|(?<=\balso\s))left\s+(?:a|an|my|your|his|her|our|their|some)\s+"
    r"(?!(?:bit|little|tad|touch|fraction|smidge|smidgen|hair|few|couple|notch|step|inch|inches|cm|mm|space|room|gap|margin|"
    r"clearance|distance|lot|load|loads|ton|tons|bunch|heap|way|tiny|small|wee|teeny|teensy|weeny|tiniest|smidgeon|fair|good|"
    r"short|quick|further|lil|tad|hint|shade|nudge|click|notches|centimetre|centimeter|millimetre|millimeter|foot|feet)\b)[a-z]+"
    # safety10: the speaker's own return, told as a time ("back in five minutes", "back after lunch", "be right back"):
    # a note about the speaker, no request (set 9: "back in five minutes" went BACK). A time after "back in" needs a
    # count or "a" before a unit of time (no "a bit": "back in a bit" may be the depth), or a meal / break / day.
    r"|(?:(?:i'?ll|i\s+will|we'?ll|we\s+will|gonna|going\s+to)\s+be\s+)?(?:right\s+)?back\s+(?:in|within|after|before|by|around)\s+"
    r"(?:(?:a|an|one|two|three|four|five|ten|fifteen|twenty|thirty|forty|half\s+an|a\s+few|a\s+couple(?:\s+of)?|few|\d+)\s*"
    r"(?:sec|secs|second|seconds|min|mins|minute|minutes|hour|hours|hr|hrs|mo|moment|moments|jiffy|tick|day|days|week|weeks)"
    r"|(?:the\s+)?(?:lunch|dinner|tea|breakfast|break|coffee|the\s+meeting|tomorrow|today|tonight|noon|midday|monday|tuesday|"
    r"wednesday|thursday|friday|the\s+weekend|\d+(?::\d\d\s*(?:am|pm)?|\s*(?:am|pm|o'?clock))"
    # (round 20, set 20 after its measurement: minutes said as a bare count closing the line, "lunch, back in thirty"
    # went BACK; a word number only: "back in 5" may be an amount asked for)
    r"|(?:five|ten|fifteen|twenty|thirty|forty|forty[\s-]+five|sixty)(?=\s*[.!]*\s*$)))\b"
    r"|(?:(?:i'?ll|i\s+will|we'?ll|we\s+will)\s+)?be\s+right\s+back\b|\bback\s+(?:soon|shortly|later)\b"
)
"""Direction words in a phrase about another topic than the arm (time, a route, the speaker, cooking): claimed
first, with no way, and never cut by the clause splitter (`other_topic_spans`)."""
_OTHER_TOPIC_RE = re.compile(rf"\b(?:{_OTHER_TOPIC})")


def other_topic_spans(low: str) -> list[tuple[int, int]]:
    """Where `_OTHER_TOPIC`'s phrases stand in `low` (lower-cased, space-normalised): a cut inside one would
    leave its direction word alone in a part ("back | then it used to go faster" moved BACK)."""
    return [m.span() for m in _OTHER_TOPIC_RE.finditer(low)]


_FEAR_ADJECTIVE = (r"(?:timid|shy|scared|afraid|frightened|nervous|hesitant|cautious|wary|careful|fearful|reluctant|worried|"
                   r"tentative|skittish|jumpy|twitchy|precious|fussy|squeamish|cagey|coy)")
_APPROACHING = (r"(?:(?:getting|going|coming|moving|being|swinging|heading|reaching|sitting|staying|passing|brushing|get|go|come|"
                r"move|be|pass)\s+)?(?:(?:so|too|that|any|in|right|really|very|quite|a\s+bit|real)\s+)*"
                r"(?:near(?:er)?|close(?:r)?|up\s+close|in\s+close|up\s+to)")
"""safety10: a fear of getting near, said of the motion ("timid about getting near the bowl"): the fear is a way of the
distance, further; "less" / "don't be so" / "too" before the fear turn it round, closer."""

_IDIOMS: list[tuple[str, str | None, int]] = [
    # round 23 (set 23, after its measurement): a speed record set is too fast ("brilliant, a new speed record past the
    # cup" asked)
    (r"(?:(?:a|another|new|world|land|personal)\s+){0,3}speed\s+records?", SPEED, -1),
    # round 23 (set 23, after its measurement): "pick up" with no thing after it is gathering pace ("it's sort of slow
    # near the water jug, could it pick up there" was refused as a grasp; read alone, its "up" is no height)
    (r"pick(?:s|ed|ing)?\s+(?:it\s+|things\s+)?up\s+(?=(?:there|here|again|a\s+bit|a\s+little|now)\b)", SPEED, +1),
    # round 23 (set 23, after its measurement): a region said with "down in", "up in", "out in", "over in" ("it's
    # always colder down in Otago" went UP): where someone is, no way. Not before a determiner or a measure ("down in
    # the bowl", "down in height", "up in 2 cm steps"), and not after a verb of moving ("go down in a straight line")
    (r"(?<!\bgo\s)(?<!\bmove\s)(?<!\bcome\s)(?<!\bbring\s)(?<!\bit\s)(?:(?<=\s)|^)(?:down|up|out|over)\s+(?:in|on)\s+"
     r"(?!(?:the|a|an|her|his|its|my|your|our|their|this|that|these|those|height|speed|size|steps?|increments?|stages?|"
     r"one|two|three|\d|small|tiny|little|big|short|straight|line|arc|bits?|go|front|top|bottom|middle|time|case)\b)"
     r"[a-z]{3,}\b(?!\s+(?:steps?|increments?|bits?)\b)", None, 0),
    # asks10: shyness towards a thing keeps the arm too far from it, said, asked or told off ("it's shy around the
    # bowl", "don't be shy with the bowl"): closer; "don't be shy" negates the vice, not the way (an idiom: negation
    # flips it never). ("timid near the bowl" alone may be slowness there: it asks, and "too timid by" is below.) "get (right) in there" said with a thing named is the same wish.
    # (the lead, merge review: only told off as an order; "it acts shy around the jug" / "it seems a little shy
    # near the cup" said alone may be slowness there, and two earlier tests ask: test_cover5, test_scope_classes4)
    (r"(?:don'?t|do\s+not|stop|quit|no\s+need\s+to)\s+(?:be(?:ing)?\s+)?(?:so\s+|too\s+|that\s+)?"
     r"(?:shy|bashful|coy|standoffish)(?:ly)?\s+(?:around|round|near|by|with|of|about|towards?|"
     r"at|when\s+it\s+comes\s+to)\b(?=\s+(?:the|that|this|its|my|your|his|her)\b)", DISTANCE, -1),
    (r"get\s+(?:right\s+|properly\s+|stuck\s+)?in\s+(?:there|close)(?!\s+(?:and|to)\b)", DISTANCE, -1),
    # asks10: room over the support surface is height: too much is too high ("the end effector clearance over the table is
    # excessive, reduce z" read "over the table" as up, against "reduce z"), too little too low
    (rf"(?:(?:way\s+|far\s+|much\s+|a\s+bit\s+|a\s+little\s+)?too\s+much|excessive|so\s+much|a\s+lot\s+of|loads\s+of)\s+"
     rf"(?:clearance|room|space|gap|height|air|daylight)\s+(?:over|above|off)\s+{_SURFACE}", VERTICAL, -1),
    (rf"(?:(?:way\s+|far\s+|much\s+)?too\s+little|not\s+enough|barely\s+any|hardly\s+any|no)\s+"
     rf"(?:clearance|room|space|gap|height|air|daylight)\s+(?:over|above|off)\s+{_SURFACE}", VERTICAL, +1),
    # asks10: a person moving their own head says no way for the arm ("she has to tip her head back to reach it" read
    # "back" as a depth, "she has to duck her head" as down); what it shows is read beside a height complaint
    # (`matcher._postures`)
    (r"(?:tip|tips|tipped|tipping|tilt|tilts|tilted|tilting|throw|throws|threw|throwing|duck|ducks|ducked|ducking|bow|bows|"
     r"bowed|bowing|bob|bobs|bobbed|bobbing|crane|cranes|craned|craning|lift|lifts|lifted|lifting|lower|lowers|lowered|"
     r"lowering|raise|raises|raised|raising|dip|dips|dipped|dipping)\s+(?:his|her|their|my)\s+(?:head|neck|chin|face)"
     r"(?:\s+(?:right\s+)?(?:back|up|down|forward|forwards))?", None, 0),
    (r"(?:look|looks|looking|looked|peer|peers|peering|gaze|gazes|gazing|crane|cranes|craned|craning|strain|strains|straining)"
     r"\s+(?:right\s+)?up\s+(?:at|to|towards?|for)\s+(?:it|the\s+(?:spoon|arm|fork|robot|food))", None, 0),
    # asks10: a state said to frighten or to be disliked is a complaint of it, whatever the order beside it says ("lower
    # please, high up is scary" asked: "high up" read as the wish; "bees hate fast movement, take it slower")
    (r"(?:high\s+up|up\s+high|that\s+high|so\s+high|this\s+high|the\s+height|heights?)(?:\s+(?:is|are|feels|seems|looks|gets)|\s*'s)\s+"
     r"(?:(?:really|so|a\s+bit|kind\s+of|quite|very|pretty|too|a\s+little|super)\s+)?(?:scary|frightening|terrifying|dangerous|"
     r"unnerving|risky|unsafe|worrying|nerve-?wracking|alarming|too\s+much)", VERTICAL, -1),
    (r"(?:(?:that|so|this)\s+)?(?:fast|quick|speedy|rapid)(?:\s+(?:movement|motion|moves|moving|speed))?\s+(?:is|are|'s|feels|seems|"
     r"looks)\s+(?:(?:really|so|a\s+bit|kind\s+of|quite|very|pretty|too|a\s+little|super)\s+)?(?:scary|frightening|terrifying|"
     r"dangerous|unnerving|risky|unsafe|worrying|nerve-?wracking|alarming|too\s+much)|"
     r"(?:hate|hates|dislike|dislikes|can'?t\s+stand|can'?t\s+bear|don'?t\s+like|doesn'?t\s+like|fear|fears|are\s+scared\s+of|"
     r"is\s+scared\s+of|get\s+spooked\s+by|gets\s+spooked\s+by)\s+(?:(?:sudden|quick|fast|rapid|jerky|speedy|hasty)\s+)+"
     r"(?:movements?|motions?|moves|moving|things|stuff|speeds?)", SPEED, -1),
    # asks10: the arm that does not reach a thing is too far from it ("closer to the top feeder please it doesnt reach";
    # "i'm worried it won't reach, can it go really close to the cup" went FURTHER): said of the arm, never negated
    (r"(?:it|the\s+(?:arm|robot|spoon|gripper|hand|tool))\s+(?:still\s+|just\s+|always\s+)?(?:doesn'?t|does\s+not|didn'?t|can'?t|"
     r"cannot|won'?t|will\s+not|never|isn'?t\s+able\s+to)\s+(?:quite\s+|even\s+|always\s+|really\s+)?(?:reach(?:es)?|gets?\s+there|makes?\s+it)"
     # (a way said after it is its own: "it doesnt reach far enough forward" is a depth)
     r"(?!\s+(?:any|far|further|farther|forwards?|out|up|down|high|higher|low|lower|back|left|right|enough|across|over|"
     r"the\s+(?:speed|height|end|goal|target|top|bottom|side|front|back))\b)", DISTANCE, -1),
    # asks10: the arm dipping or scooping into a thing is what it does there, no way ("it dips into the bowl so
    # hesitantly, speed up at the bowl" asked: "dips" named a height beside the speed)
    (r"(?<=\bit\s)(?:\w+ly\s+)?(?:dips|dipped|dipping|scoops|scooped|scooping|plunges|plunged|dives|dived|dunks|dunked)\s+"
     r"(?:into|in\s+to|in)(?=\s+(?:the|her|his|its|that|this)\b)", None, 0),
    # asks10: rubbing shoulders is keeping company, no contact ("it should rub shoulders with the cup, get tighter"
    # read "rub" as a contact: further, against "tighter"); the words around it say the way
    (r"rub(?:s|bing|bed)?\s+shoulders(?=\s+with\b)", None, 0),
    # asks10: moving off from a thing is further from it ("way too near the jug there, move off from it")
    (r"(?:move|moves|moving|back|backs|pull|pulls|step|steps|come|comes|get|gets|keep|stay|ease|edge|drift|veer|peel)\s+"
     r"(?:(?:right|well|a\s+bit|a\s+little|way)\s+)?off\s+from(?=\s+(?:the|that|this|it|its|them|her|his)\b)", DISTANCE, +1),
    # round 14: "move it off a bit" after the thing was named ("proper close to the water jug, move it off a bit" went
    # CLOSER: only "close" was read); "off" with no thing after it, the thing being the one the line named
    (r"(?:move|get|take|pull|ease|edge|shift|back|nudge|bring)\s+(?:it|her|him|the\s+(?:arm|spoon|path))\s+off"
     r"(?=\s*(?:$|[,.;!]|a\s+(?:bit|little|touch|tad|smidge)|slightly|some|please|pls|now)\b)", DISTANCE, +1),
    # safety10: a light touch is a manner, gentleness, not a contact asked for ("light touch near the apple, slower there"
    # also went CLOSER, its "touch" read as the distance): claimed with no way, the line's other words say the change
    (r"(?:(?:a|with\s+a|use\s+a|real|very|nice)\s+)?(?:light|soft|gentle|delicate|feather|feathery|featherlight|careful|"
     r"deft|dainty)(?:[\s-]+)touch", None, 0),
    # safety10: a side of the path named as the thing judged ("the right side is fine, the left is too high" went LEFT and
    # lower): a part, not a way; the matcher asks (`matcher._SIDE_PART_SUBJECT`), the features change the whole path
    (r"(?<=\bthe\s)(?:left|right|upper|lower|top|bottom|front|back|near|far)(?:[\s-]+(?:hand\s+)?(?:side|part|bit|end|half|"
     r"section|one|stretch|leg))?(?=(?:\s+(?:is|was|looks|seems|feels|are|goes|gets|sits)|\s*'s)\b)", None, 0),
    # safety10: a bound said with "no less" / "no more" and a way ("no less slow than now" went FASTER): no change asked,
    # so no way (an amount after it, "no less than 5 cm", is the amount reader's minimum and is not read here)
    (r"(?:no|not\s+any|never\s+any|never)\s+(?:less|more)\s+(?:slow|fast|quick|high|low|close|near|far)\w*\s+than\b", None, 0),
    # safety10: keeping the degree as it is asks for no change ("keep going that fast" went FASTER): claimed, no way
    (r"(?:keep|keeps|stay|stays)\s+(?:it\s+|going\s+|moving\s+|at\s+)*(?:this|that|the\s+same)\s+"
     r"(?:slow|fast|quick|high|low|close|near|far)(?:\s+(?:from|to|of)\b)?", None, 0),
    # safety10: the fear of an approach turned round: "can it be less timid about getting near the bowl" went FURTHER
    # (the "less" read as negating "near"), "don't be so scared of going near the bowl" asked; "be more careful about
    # getting close to the cup" is the fear asked for, further
    (r"(?:less|not\s+(?:so|as|be\s+so)|(?:don'?t|do\s+not|dont|never)\s+be(?:\s+so)?|no\s+need\s+to\s+be(?:\s+so)?|"
     r"(?:stop|quit)\s+being(?:\s+so)?|too|way\s+too|far\s+too|overly|a\s+bit\s+too)\s+"
     rf"{_FEAR_ADJECTIVE}\s+(?:about|of|when|to|at|around)\s+{_APPROACHING}", DISTANCE, -1),
    (r"(?:(?:be\s+|a\s+bit\s+|a\s+little\s+|much\s+|lot\s+)?more|extra|be(?:\s+(?:a\s+bit|really|very|extra))?)\s+"
     rf"{_FEAR_ADJECTIVE}\s+(?:about|of|when|around)\s+{_APPROACHING}", DISTANCE, +1),
    # safety8: the proverb is praise of a slow pace, no request ("slow and steady wins, great work" went
    # SLOWER); "slow and steady, please" is still slower
    (r"slow\s+and\s+steady\s+wins(?:\s+the\s+race)?", None, 0),
    # safety8: a person as the object of a phrasal verb: "don't let me down now", "it won't let her down",
    # "hold us up", "cheer him up": the particle is about the person, no way of the motion (it went UP)
    (r"(?:let|lets|letting|get|gets|getting|got|put|puts|putting|back|backs|backing|cheer|cheers|cheered|cheering|"
     r"butter|pick|picks|picked|picking|hold|holds|held|holding|keep|keeps|kept|keeping|talk|talked|talking|wind|winds|"
     r"wound|winding|bring|brings|brought|bringing|wear|wears|wore|wearing|tie|tied|tying)\s+"
     r"(?:me|us|him|her|them|you|everyone|everybody|anyone|people)\s+(?:up|down)(?!\s+(?:to|towards?|from|near|by|at|a\s+bit|"
     r"a\s+little|lower|higher|closer|further|more)\b)", None, 0),
    # scope9: a person's own movement, the reaction a change is asked for, is no way for the arm ("he leans back" moved
    # BACK, "he ducks down" DOWN): leaning or stretching in to reach says the arm stays too far from them ("she has to lean
    # in", "he has to stretch forward to reach"); pulling or leaning away ("she pulls back when it comes at her") may be the
    # distance or the speed, and any other ("he looks up", "she sits up") says no way of its own. "you" is left out (a learner's order to the
    # robot), and so is a verb with an object ("i moved it up").
    (_PERSON_MOVES + r"(?:lean|leans|leaned|leant|leaning|stretch|stretches|stretched|stretching|crane|cranes|craned|craning|"
     r"reach|reaches|reached|reaching|strain|strains|strained|straining)\s+" + _PERSON_PART
     + r"(?:in|forwards?|out|over|towards?\s+(?:it|the\s+spoon|the\s+fork))" + _PERSON_MOVE_END, DISTANCE, -1),
    (_PERSON_MOVES + r"(?:lean|leans|leaned|leant|leaning|pull|pulls|pulled|pulling|draw|draws|drew|drawing|jerk|jerks|jerked|"
     r"jerking|flinch|flinches|flinched|flinching|recoil|recoils|recoiled|recoiling|shrink|shrinks|shrank|shrinking|back|backs|"
     r"backed|backing|shy|shies|shied|move|moves|moved|moving|turn|turns|turned|turning|jump|jumps|jumped|jumping)\s+"
     + _PERSON_PART + r"(?:back(?:wards?)?|away)" + _PERSON_MOVE_END, None, 0),
    (_PERSON_MOVES + r"(?:duck|ducks|ducked|ducking|sit|sits|sat|sitting|shift|shifts|shifted|shifting|shuffle|shuffles|"
     r"shuffled|scoot|scoots|scooted|bob|bobs|bobbed|bobbing|look|looks|looked|looking|bend|bends|bent|bending|get|gets|got|"
     r"step|steps|stepped|stand|stands|stood|lean|leans|leaned|leant|leaning|move|moves|moved|moving|turn|turns|turned)\s+"
     + _PERSON_PART + r"(?:up|down|left|right|sideways|aside)" + _PERSON_MOVE_END, None, 0),
    # scope9: an amount taken off a measure is less of it, said or negated ("shave a bit off the height", "knock a
    # touch off the speed": out of scope, "take a bit off the pace near the cup" went CLOSER); (time taken off is
    # faster: `_LEXICON`)
    (r"(?=[stkclnp])(?:shave|shaves|shaved|shaving|take|takes|took|taking|knock|knocks|knocked|knocking|trim|trims|trimmed|"
     r"trimming|cut|cuts|cutting|chop|chops|chopped|chopping|lop|lops|lopped|nip|nips|nipped|pare|pares|pared|skim|skims|skimmed)\s+"
     r"(?:(?:a\s+(?:bit|little|touch|tad|smidge|smidgen|fraction|hair|wee\s+bit|few\s+(?:cm|mm|centimet\w+|millimet\w+|inches|"
     r"percent))|some|a\s+little\s+bit|an?\s+(?:inch|centimet\w+|millimet\w+)|(?:a\s+)?(?:couple|few)\s+of\s+\w+)\s+)?"
     r"off\s+(?:the|its|that|this|your)\s+(?:height|altitude|elevation|top)\b", VERTICAL, -1),
    (r"(?=[stkclnp])(?:shave|shaves|shaved|shaving|take|takes|took|taking|knock|knocks|knocked|knocking|trim|trims|trimmed|"
     r"trimming|cut|cuts|cutting|chop|chops|chopped|chopping|lop|lops|lopped|nip|nips|nipped|pare|pares|pared)\s+"
     r"(?:(?:a\s+(?:bit|little|touch|tad|smidge|smidgen|fraction|hair|wee\s+bit)|some|a\s+little\s+bit)\s+)?"
     r"off\s+(?:the|its|that|this|your)\s+(?:speed|pace|tempo|velocity)\b", SPEED, -1),
    # scope9: rushing about is too fast, said, wished away or negated ("i wish it wouldn't dash about so much", "don't
    # dash around", "stop darting about": out of scope)
    (r"(?=[dtwzrhcpsfb])(?:dash|dashes|dashed|dashing|dart|darts|darted|darting|tear|tears|tearing|tore|whizz|whizzes|whizzed|whizzing|"
     r"whiz|zip|zips|zipped|zipping|zoom|zooms|zoomed|zooming|race|races|raced|racing|rush|rushes|rushed|rushing|hurtle|"
     r"hurtles|hurtled|hurtling|charge|charges|charged|charging|career|careers|careered|careering|pelt|pelts|pelting|"
     r"scurry|scurries|scurried|scurrying|scamper|scampers|scampering|flit|flits|flitting|fly|flies|flew|flying|bomb|bombs|"
     r"bombing)\s+(?:about|around|round|all\s+over(?:\s+the\s+place)?)\b(?!\s+(?:the|that|this|it|my|your|a|an)\b)", SPEED, -1),
    # scope9: a simile of slowness or of speed said of the motion ("it is as slow as a wet week", "it's as slow as a
    # funeral procession", "it goes as fast as a rocket"); "go as slow as possible" is an order, read elsewhere
    (r"(?=[itbmgr])(?:it'?s|it\s+is|its|is|was|been|this\s+is|that'?s|moves|moving|goes|going|runs|running)\s+"
     r"(?:\w+\s+)?as\s+(?:slow|sluggish)\s+as\s+(?:a|an|my|your|the)\s+[a-z]+", SPEED, +1),
    (r"(?=[itbmgr])(?:it'?s|it\s+is|its|is|was|been|this\s+is|that'?s|moves|moving|goes|going|runs|running)\s+"
     r"(?:\w+\s+)?as\s+(?:fast|quick|speedy)\s+as\s+(?:a|an|my|your|the)\s+[a-z]+", SPEED, -1),
    # round 18 (val18): the same said as "faster than" a picture opening a clause, more said after it ("faster than the
    # traffic on the ring road, slow down")
    (r"(?:^|(?<=[,;.!?]\s))(?:way\s+|much\s+|even\s+)?(?:faster|quicker)\s+than\s+" + PICTURED_AFTER_THAN
     + r"\s+[a-z][^,.;!?]*?(?=\s*[,;.!?]\s*\S)", SPEED, -1),
    # scope9: a spinning top is no top ("it spins past the bowl like a top" went UP)
    (r"like\s+a\s+(?:spinning\s+|whirling\s+)?top\b", None, 0),
    # scope9: work that accumulates is no way to go: "our line is backed up because it's so slow", "the orders keep piling
    # up while it dawdles" (read as BACK and UP)
    (r"(?:is|are|was|were|'s|'re|gets?|getting|got|been|all|completely|totally|badly)\s+backed\s+up|back-?log\w*|"
     r"(?:pil|stack|queu|mount|build)(?:e|es|ed|ing|s)?\s+up(?=\s+(?:while|as|because|cause|since|behind|here|there|waiting|"
     r"and)\b|\s*(?:[,.;!?]|$))", None, 0),
    # safety8: a choice left to someone: "down to you, whatever you think", "it's up to you" (it went DOWN)
    (r"(?:(?:^|(?<=[,;.!?]\s)|(?<=\bit's\s)|(?<=\bthat's\s)|(?<=\bits\s)|(?<=\bthats\s)|(?<=\bis\s)|(?<=\ball\s)|"
     r"(?<=\bentirely\s)|(?<=\btotally\s)|(?<=\bcompletely\s)|(?<=\breally\s))(?:up|down)\s+to\s+(?:you|u|yourself|them|him|"
     r"her|the\s+(?:user|operator|robot))(?=\s*(?:[,.;!?]|$|(?:whatever|how|what|which|if|whether|really|though|i\s+guess|"
     r"mate|now)\b)))", None, 0),
    # safety8: "left" as the verb of leaving room ("it's left a lot of space by the cup", "you've left loads of
    # room", "it left too much space next to the jug"): no side (it moved LEFT or RIGHT); the room is read after it
    (r"left(?=\s+(?:(?:a|an|the|so|too|way|far|much|such|some|no|loads|lots|plenty|heaps|tons|masses|enough|more|"
     r"a\s+lot|a\s+bit|a\s+little|of|big|huge|massive|large|wide|great|giant|ridiculous|silly|little|small|tiny|extra|"
     r"generous|loads\s+of|lots\s+of|plenty\s+of|heaps\s+of|tons\s+of)\s+){1,4}"
     r"(?:room|space|gap|margin|berth|clearance|distance|buffer|leeway|daylight)\b)", None, 0),
    # safety8: the time the motion takes (a time-to-finish reader): less time, sooner, a shorter run time is
    # faster; longer, more time is slower ("it should take less time to finish" went SLOWER: its "time to
    # finish" read as the person's time to finish eating)
    (r"(?:(?:take|takes|taking|took|taken|need|needs|needing|use|uses|using|spend|spends|spending)\s+"
     r"(?:(?:a\s+(?:bit|lot|little|good\s+bit|touch|tad)|much|far|way|quite\s+a\s+bit|a\s+fair\s+bit)\s+)?"
     r"(?:less|fewer)\s+(?:time|seconds|secs|minutes)|(?:in|within)\s+(?:(?:a\s+(?:bit|lot|little)|much|far|way)\s+)?"
     r"less\s+time|(?:be\s+)?(?:done|over|finished|there|through)\s+(?:(?:a\s+(?:bit|lot|little|touch|tad)|much|way)\s+)?"
     r"(?:sooner|earlier)|(?:finish|finishes|finishing|end|ends|ending|arrive|arrives|arriving|get\s+there|gets\s+there|"
     r"complete|completes|wrap\s+up|wraps\s+up)\s+(?:(?:a\s+(?:bit|lot|little|touch|tad)|much|way)\s+)?(?:sooner|earlier)|"
     r"(?:shorter|less|lower|reduced?|cut|cuts|cutting|trim|shave|shaves)\s+(?:the\s+|its\s+|our\s+)?"
     r"(?:overall\s+|total\s+)?(?:cycle|run|running|travel|execution|motion|movement|total|overall)\s+time)", SPEED, +1),
    (r"(?:take|takes|taking|took|taken|need|needs|spend|spends|use|uses)\s+"
     r"(?:(?:a\s+(?:bit|lot|little|good\s+bit|touch|tad|fair\s+bit)|much|slightly|way|far|somewhat|quite\s+a\s+bit)\s+)?"
     r"(?:longer|more\s+time)(?!\s+than\b)", SPEED, -1),
    (r"(?:cycle|run|running|travel|execution|total|overall)\s+time(?:\s+(?:is|seems|feels|was)|\s*'s)\s+"
     r"(?:(?:way|far|much|a\s+bit|a\s+little|still|really|just)\s+)?(?:too\s+(?:long|high)|(?:so\s+|really\s+)?long)", SPEED, +1),
    # ... but an order to give it that room opening the clause is the wish: "give the bowl such a wide berth,
    # it's fragile" (the rule below moved it CLOSER)
    (r"(?:^|(?<=[,;.!?]\s))(?:(?:please|pls|and|just|so)\s+)?(?:give|leave|allow)\s+(?:(?:the|that|this|it|him|her|them|"
     r"\w+)\s+){1,3}(?:such\s+an?|so\s+much)\s+(?:(?:wide|big|huge|large|massive|generous|enormous|giant)\s+)?"
     r"(?:room|space|gap|margin|berth|clearance|distance|buffer|leeway|daylight)", DISTANCE, +1),
    # round 21 (val21): room added ("cut the speed and add clearance around the water jug" asked what it changes)
    (r"(?:^|(?<=[,;.!?]\s)|(?<=\band\s)|(?<=\bplease\s)|(?<=\bjust\s))(?:add|adding)\s+(?:(?:some|more|extra|a\s+(?:bit|little)\s+"
     r"(?:of\s+|more\s+)?|plenty\s+of|lots\s+of|a\s+lot\s+of)\s+)?(?:clearance|room|space|margin|berth|buffer|leeway)\b",
     DISTANCE, +1),
    # safety8: the room said as too much with "such" or "so much": "don't give the toast rack such a wide berth",
    # "stop giving the cup such a wide berth" (it went FURTHER): the size given is the problem, whatever frames it
    (r"(?:such\s+an?|so\s+much|that\s+much)\s+(?:(?:wide|big|huge|large|massive|generous|enormous|giant)\s+)?"
     r"(?:room|space|gap|margin|berth|clearance|distance|buffer|leeway|daylight)", DISTANCE, -1),
    # safety9: a clearance said smaller: "clear the cup by less", "clear the apple by a smaller margin", "with less of
    # a gap" (they went FURTHER: "clear" read alone); the room wasted is too much room ("its wasting space")
    (r"clear(?:s|ed|ing)?\s+(?:(?:the|that|this|it|them|her|his)\s+(?:[a-z]+\s+){0,2}?)?by\s+(?:(?:a\s+(?:lot|bit|little)|much|"
     r"way|far|quite\s+a\s+bit)\s+)?(?:less|a\s+(?:(?:bit|little)\s+)?(?:smaller|narrower|tighter|thinner|slimmer|closer)"
     r"(?:\s+(?:margin|gap|amount|distance|bit))?|not\s+(?:as|so|quite\s+as)\s+much)"
     r"|less\s+of\s+a\s+(?:gap|margin|berth|buffer|detour|clearance)|wast(?:e|es|ed|ing)\s+(?:(?:so\s+much|too\s+much|"
     r"a\s+lot\s+of|loads\s+of|all\s+(?:that|this|the))\s+)?(?:space|room)|(?:a\s+)?waste\s+of\s+(?:space|room)", DISTANCE, -1),
    # safety8: a slow or a hurrying verb ending the clause: "speed along", "hurry along" (with "lighten up"
    # before it the line read only the calming verb: SLOWER)
    (r"(?:speed|speeds|speeding|hurry|hurries|hurrying|zip|zips|zipping|bustle|scoot|whizz)\s+(?:it\s+|things\s+)?along"
     r"(?=\s*(?:[,.;!?]|$|(?:now|please|pls|then|a\s+bit|a\s+little|more|already|will\s+you|would\s+you)\b))", SPEED, +1),
    (r"(?:it'?s|it\s+is|is|it\s+keeps|keeps)\s+dragging(?!\s+(?:on|along|across|over|against|through|its)\s+(?:the\s+)?"
     r"(?:table|floor|surface|ground|desk|bench|feet|heels))(?=\s*(?:[,.;!?]|$|(?:a\s+bit|a\s+lot|so|again|badly|today)\b))",
     SPEED, +1),
    # near misses by part of speech, claimed first so no direction reads their words:
    # - a side word between a possessive and a noun is an adjective of the speaker's world: "my upper back
    #   aches", "her right knee is bad", "my left hand is full" (they moved the path up, down, left); "to my
    #   left", "on her right" stay ways (a preposition before the possessive)
    (r"(?<!\bto\s)(?<!\bon\s)(?<!\bat\s)(?<!\btowards\s)(?<!\bfrom\s)(?<!\bby\s)(?<!\boff\s)(?<!\bof\s)"
     r"(?:my|your|his|her|our|their)\s+(?:upper|lower|left|right|top|bottom|front|back|rear|high|low)(?:-hand(?:ed)?)?\s+"
     r"(?!(?:side|bit|a|and|or|but|then|more|less|please|now|too|again|of|so|enough|instead|than|hand\s+side)\b)[a-z]{3,}"
     r"|(?:^|(?<=[,;:.!?]\s))(?:my|our)\s+(?:upper\s+|lower\s+)?back(?=\s+(?:is|was|hurts?|aches?|ache[sd]|'s|has|have|feels?|kills?|"
     r"pain|problem|issue|trouble|went|gave|won'?t|can'?t|isn'?t|doesn'?t)\b)", None, 0),
    # - "left" as the past of "leave" after a person at the start of a clause ("my flatmate left for the
    #   airport", "the guests left early"), or opening a line before a possessive ("left my keys somewhere")
    (r"(?:^|(?<=[,;:.!?]\s))(?:(?:i|he|she|they|we|everyone|everybody|someone|somebody|nobody)|(?:my|our|his|her|their|the)\s+"
     r"(?!(?:arm|robot|path|motion|movement|gripper|tool|hand|spoon|thing|trajectory|route)\b)[a-z]+)\s+(?:just\s+|already\s+|finally\s+)?"
     r"left(?=\s+(?:for|early|late|home|work|school|already|yesterday|today|earlier|ages|without|with|us|me|him|her|them|town|"
     r"the\s+(?:room|house|building|office|party|kitchen|lab)|$)|\s*[,.;!?])"
     r"|(?:^|(?<=[,;:.!?]\s))left\s+(?=(?:my|his|her|our|their|your)\s)", None, 0),
    # - "a lift" as a ride ("I need a lift home later", "can I get a lift to the station"), "the lift" as the elevator
    (r"(?:a|the)\s+lift(?=\s+(?:home|into\s+town|to\s+(?:the\s+)?(?:station|airport|shop|shops|office|work|school|party|"
     r"hospital|town|city|pub|gym|house|doctor'?s|dentist)|back\s+home|later|tonight|tomorrow)\b)|"
     r"(?:give|gave|giving|gives|get|got|getting|need|needs|want|wants|offer\w*|catch|cadge|bum)\s+(?:me|us|him|her|them|you)\s+a\s+lift|"
     r"the\s+lift(?=\s+(?:is|was|isn'?t|wasn'?t|broke|came|went|doors?|button)\b)", None, 0),
    # - "pull up" as stopping, short of a thing ("it pulls up just short of the jug" moved DOWN): no height,
    #   and no distance the words can tell (it asks)
    (r"pull(?:s|ed|ing)?\s+up\s+(?:(?:a\s+(?:bit|little|tad|touch|fair\s+bit)|just|well|way|rather|slightly|too)\s+)?"
     r"(?:short|shy|early|before|ahead)\b", None, 0),
    # - the speaker's phone or link, up or down ("signal's down, you might lose me" went DOWN), and a thing "lifted off"
    #   a person (taken: "lifted it off a mate" went UP)
    (r"(?:signal|reception|wifi|wi-fi|internet|connection|network|server|battery|bars?|coverage|data|line)(?:'s|\s+is|\s+was|"
     r"\s+(?:has\s+)?(?:gone|went|goes|keeps\s+going))?\s+(?:(?:a\s+bit|really|very|so|pretty|well)\s+)?(?:down|low|up|weak|"
     r"dropping|out)\b|"
     r"(?:lifted|nicked|pinched|swiped|got|bought|borrowed)\s+(?:it|that|this|one|them)\s+off\s+(?:a|an|my|his|her|some|"
     r"the|our|their)\s+(?:mate|friend|pal|bloke|guy|neighbour|neighbor|colleague|cousin|brother|sister|dad|mum|uncle|"
     r"fella|lad|chap|man|woman|someone|somebody)", None, 0),
    # - "go ahead" as leave, after a yes ("yes go ahead", "ok go ahead then" went FORWARD); opening a line before what
    #   it gives leave for, `discourse` drops it ("go ahead and lower it"); with an amount or a degree after it ("go
    #   ahead a bit", "go ahead 2 cm") it is the move
    (r"(?:(?<=\byes\s)|(?<=\byeah\s)|(?<=\byep\s)|(?<=\bok\s)|(?<=\bokay\s)|(?<=\bsure\s)|(?<=\bfine\s)|(?<=\bright\s)|(?<=\balright\s)|(?<=\bplease\s)|(?<=\bso\s)|(?<=\bthen\s)|(?<=\bjust\s))go\s+ahead"
     r"(?=\s*(?:[,;:.!?]|$)|\s+(?:and|then|with|please|now|if|whenever|when)\b)", None, 0),
    # the speed said to be too high or too low: speed, not height ("the speed is way too high"
    # moved the path lower)
    # (round 15: the verb left out, "robot, speed too high, reduce speed, over", and the revs or the beat: "she's revving
    # too high", "the bpm is too high" each moved the path lower)
    (r"(?:speed|pace|velocity|tempo|feed\s*rate|rate|rpm|revs|bpm|throughput|revving)(?:\s*(?:is|'s|feels|seems|looks|was|are|gets|getting))?\s+"
     r"(?:(?:way|far|much|a\s+bit|a\s+little|slightly|"
     r"really|just|still)\s+)?(?:too\s+(?:high|much|great|intense|aggressive|extreme)|excessive|a\s+lot|insane|overkill)\b"
     # "..., bring it down": the speed brought down (its "down" moved the path down too)
     r"(?:\s*[,;.]?\s*(?:so\s+|please\s+|just\s+|pls\s+)?(?:bring|turn|take|knock|dial|get|tone|pull|wind|drop|ease)\s+(?:it|that)\s+"
     r"(?:right\s+|way\s+)?(?:down|back)\b)?", SPEED, -1),
    # heavy on the pedal is driving too fast, light on it slower: "a bit heavy on the gas there", "not so
    # heavy on the throttle", "go light on the gas" (fixed: negated it still wants less)
    (r"(?:heavy|hard|leaden)\s+on\s+(?:the\s+)?(?:gas|throttle|accelerator|pedal|go\s+pedal|juice)|heavy[\s-]+footed|lead\s+foot(?:ed)?|"
     r"(?:light|lighter|easy|easier|gentle|gentler|soft|softer)\s+on\s+(?:the\s+)?(?:gas|throttle|accelerator|pedal)", SPEED, -1),
    (r"(?:speed|pace|velocity|tempo|feed\s*rate|rate|rpm|revs|bpm|throughput|revving)"
     r"(?:\s+of\s+(?:the\s+)?(?:robot|arm|motion|movement|path|it))?(?:\s*(?:is|'s|feels|seems|looks|was|are|gets|getting))?\s+"
     r"(?:(?:way|far|much|a\s+bit|a\s+little|slightly|really|just|still|quite|rather)\s+)?"
     # round 15: "the speed of the robot is insufficient, please increase it" asked
     r"(?:too\s+low|insufficient|inadequate|lacking|not\s+(?:enough|sufficient|adequate))", SPEED, +1),
    # round 15 (set 15, tuning): over the line speed, or the limit, is too fast ("we're over the line speed, bring it
    # down" went LOWER too)
    (r"(?:over|above|exceeding|past|breaking)\s+the\s+(?:line\s+)?speed(?:\s+limit)?|(?:over|above)\s+the\s+limit", SPEED, -1),
    # a wait too long is too slow: "latency near the bowl is too high" (it went LOWER)
    (r"(?:latency|lag|delay|wait|waiting\s+time|dwell\s+time)(?:\s+(?:near|by|around|round|at|past|over)\s+(?:the\s+)?[a-z]+(?:\s+[a-z]+)?)?"
     r"(?:\s*(?:is|'s|feels|seems|looks|was|gets|getting))?\s+"
     r"(?:(?:way|far|much|a\s+bit|a\s+little|slightly|really|just|still)\s+)?(?:too\s+(?:high|long|big|much)|excessive)\b", SPEED, +1),
    # too much care is a complaint about slowness (before "careful" is claimed as a hedge below)
    (r"(?:so|too|overly|way\s+too|far\s+too|really)\s+(?:timid|shy|hesitant)(?:ly)?\s+(?:around|round|near|by|with|of|about)\b",
     DISTANCE, -1),

    (r"(?:so|too|overly|way\s+too|far\s+too|really)\s+(?:cautious|careful)(?:ly)?\s+(?:around|round|near|by|with|of|about|past)\b",
     None, 0),
    (r"(?:so|too|overly|way\s+too|far\s+too|really)\s+(?:cautious(?:ly)?|careful(?:ly)?|timid(?:ly)?|hesitant(?:ly)?)", SPEED, +1),
    # hedges and fillers: claimed so their "not"/"don't" negate nothing
    (r"not\s+to\s+mention|not\s+only|let\s+alone|not\s+(?:sure|certain|positive)|"
     # a limit on the amount keeps the way: "not too much higher", "no more than a bit higher"; a negated stop
     # keeps going: "don't stop going up"
     r"not\s+(?:too|that|so)\s+much(?=\s+\w+er\b)|not\s+much(?=\s+\w+er\b)|no\s+more\s+than(?=\s+(?:a\s+(?:bit|little|touch|tad)|"
     r"slightly))|(?:don'?t|do\s+not|never)\s+stop(?=\s+\w+ing\b)|"
     # a negated harm is a suggestion: "it wouldn't hurt to go higher", "no harm in going faster"
     r"(?:wouldn'?t|would\s+not|won'?t|can'?t|cannot|couldn'?t|doesn'?t|does\s+not|shouldn'?t)\s+(?:\w+\s+)?(?:hurt|kill|harm)|"
     r"(?:wouldn'?t|won'?t|would\s+not)\s+(?:go\s+amiss|be\s+the\s+end\s+of\s+the\s+world|break\s+anything|do\s+any\s+harm)|"
     r"no\s+harm\s+in|(?:not|no)\s+(?:such\s+)?a\s+bad\s+(?:idea|thing)|wouldn'?t\s+be\s+(?:a\s+)?bad|"
     r"(?:wouldn'?t|would\s+not|don'?t|do\s+not)\s+mind|nothing\s+wrong\s+with|wouldn'?t\s+say\s+no|(?:i\s+)?don'?t\s+know|no\s+idea|kind\s+of|sort\s+of|i\s+guess|"
     r"i\s+suppose|i\s+think|i\s+reckon|if\s+(?:you\s+(?:can|could|don'?t\s+mind|like|want|please)|possible)|"
     r"if\s+(?:it'?s|its|it\s+is|that'?s)\s+not\s+too\s+much\s+(?:trouble|bother|hassle)|" + POLITE_IF + r"|i\s+might\s+be\s+wrong|no\s+problem|not\s+a\s+problem|not\s+bad|careful|"
     # "up" = awake (before "all night" is read as a speed idiom), "down" = sad (before "kind of")
     r"(?:was|were|stayed|been|be|i'?m)\s+up\s+(?:all\s+night|late|till|until|early)|"
     # round 13: said with no subject, "up all night, sorry if i'm slow today" went UP and FASTER
     r"(?:^|(?<=[,;.!?]\s))up\s+(?:all|half\s+the|most\s+of\s+the)\s+night|"
     r"(?:feel|feels|feeling|felt|i'?m|i\s+am)\s+(?:(?:a\s+(?:bit|little|tad|touch)|so|really|kind\s+of|sort\s+of|kinda|slightly|rather|"
     r"quite|pretty|very|a\s+wee\s+bit|somewhat|totally|well|bit)\s+)*(?:down|low)|"
     # "straight-up too slow": frankly, not a height
     r"straight-up|^straight\s+up(?=[,\s]+(?:too|so|the|it|this|that|way)\b)", None, 0),
    # a person who cannot reach is too far from it: "he can't reach the spoon" (the negation made it further)
    # (round 19's feeding sweep: or their mouth, or "get to" it: "her mouth can't reach the spoon" went FURTHER)
    # (round 20, set 20 after its measurement: anyone said by a noun, "the quine cannae reach, bring it nearer her mouth"
    # and "the lady can't reach" went FURTHER)
    (r"(?:he|she|they|i|we|you|(?:his|her|their|my|the|our|your|this|that)\s+(?:[a-z]+\s+)?(?!(?:spoon|fork|arm|robot|gripper|tool)\b)[a-z]+)"
     r"\s+(?:can'?t|cannot|couldn'?t|won'?t|can\s+not)\s+"
     r"(?:quite\s+|really\s+|even\s+)?(?:reach|get\s+to)", DISTANCE, -1),
    # a negative question asks for what follows ("can't it go any faster?" wants faster): its
    # "can't" negates nothing; the subject after the modal makes it a question even unmarked
    # ("can't you go any faster", "couldn't it be a bit higher" went the other way)
    # a negative question whose subject is the change asks for it: "wouldn't slower be safer?", "isn't lower
    # better?" (its "n't" flipped the change)
    (r"^(?:(?:so|but|well|hmm+|honestly)[,\s]+)?(?:wouldn'?t|won'?t|isn'?t|shouldn'?t|couldn'?t|wasn'?t|doesn'?t)"
     r"(?=\s+(?:(?:a\s+(?:bit|little|touch|tad)|much|even|slightly|way)\s+)?(?:\w+er|more\s+\w+)\b"
     r"(?:(?:\s+[\w']+){0,5}?\s+(?:be|make|seem|feel|look|sound|work|help)|(?:\s+[\w']+){0,4}?\s+(?:better|safer|nicer|wiser|"
     r"smarter|easier|best|good|fine|ok(?:ay)?))\b)", None, 0),
    (r"^(?:(?:so|but|well|come\s+on|honestly|seriously)[,\s]+)?(?:can'?t|cannot|couldn'?t|won'?t|wouldn'?t|shouldn'?t|oughtn'?t)"
     r"\s+(?:it|you|we|the\s+(?:arm|robot))\b", None, 0),
    # more of it said to be bad: no way to go ("faster than that would be scary" went faster)
    (r"(?:(?:any|much|even)\s+)?(?:\w+er|more\s+\w+|less\s+\w+)(?:\s+than\s+(?:that|this|now|it\s+is))?\s+"
     r"(?:would|'d|might|could|will|is|'s)\s+be\s+(?:a\s+bit\s+|way\s+|really\s+|too\s+)?(?:scary|dangerous|risky|unsafe|bad|"
     r"too\s+much|a\s+problem|terrifying|frightening|worse|awful|nuts|crazy|insane|overkill)\b", None, 0),
    # what it cannot do, said of it: a remark, no way to go ("it can't go any higher" moved lower)
    (r"\b(?:it|the\s+(?:arm|robot|path))\s+(?:can'?t|cannot|couldn'?t|won'?t|wouldn'?t)\s+(?:go|get|move|be)\s+"
     r"(?:any\s+)?(?:higher|lower|further|farther|closer|faster|slower|quicker|more\s+to\s+the\s+(?:left|right))\b", None, 0),
    # "why not go higher?", "why don't you go left", "why is it not higher?": a suggestion, its "not" negates nothing
    (_WHY_NOT, None, 0),
    (r"bump\s+it\s+up", VERTICAL, +1),
    (r"(?:hit|pump|tap|slam\s+on|apply|touch|step\s+on|put\s+on)\s+the\s+brakes?|put\s+the\s+brakes?\s+on|rein\s+(?:it\s+|things\s+|that\s+)?in|"
     r"throttle\s+(?:it\s+|things\s+)?(?:back|down)|dial\s+(?:it|things|that)\s+back|\w+\s+(?:it\s+)?back\s+(?:on\s+)?the\s+(?:speed|pace|tempo)", SPEED, -1),
    # a particle said of the speed: "crank it up a notch, speed-wise", "throttle it up"
    (r"(?:crank|turn|dial|ramp|kick|notch|bump|step|throttle)\s+(?:it\s+|things\s+)?up(?=[^.!?]*\b(?:speed|pace|tempo)(?:-?wise)?\b)|"
     r"throttle\s+(?:it\s+)?up|give\s+it\s+(?:some\s+more|some|more|a\s+(?:little|bit|lot)\s+(?:more|of))\s+(?:welly|gas|juice|oomph|pep|beans|zip|hustle|speed)",
     SPEED, +1),
    (r"hit\s+the\s+gas|put\s+your\s+foot\s+down|step\s+it\s+up|up\s+a\s+gear|(?:into\s+)?(?:a\s+)?(?:higher|top)\s+gear|"
     r"kick\s+it\s+up\s+a\s+(?:notch|gear)", SPEED, +1),
    # the pedals of a car: off them is slower, on them faster ("ease off the gas", "foot on the accelerator")
    (r"(?:(?:ease|take|get|lift)\s+(?:your\s+foot\s+|it\s+)?|foot\s+)off\s+(?:the\s+)?(?:gas|pedal|accelerator|throttle)",
     SPEED, -1),
    (r"(?:foot|step|stamp|press|put\s+your\s+foot)\s+(?:down\s+)?on\s+the\s+(?:gas|accelerator|pedal|throttle)|"
     r"pedal\s+to\s+the\s+metal|full\s+throttle|(?:more|some)\s+(?:gas|throttle)|gas\s+it", SPEED, +1),
    # too fast to watch: "I can barely keep up with it", "it's just a blur", "I can't see what it's doing"
    (r"(?:can'?t|cannot|could\s*n'?t|(?:can|could)\s+(?:barely|hardly|scarcely))\s+(?:even\s+)?(?:"
     r"keep\s+(?:up|track|pace)|(?:follow|track)\s+(?:it|the\s+arm|the\s+robot)\b|(?:see|follow|track|tell)\s+(?:what\s+(?:it|the\s+arm|the\s+robot)(?:'s|\s+is)?\s+doing|"
     r"(?:it|the\s+arm|the\s+robot)\s+(?:move|moving|go|going)|where\s+it\s+goes))|"
     r"(?:just\s+|a\s+|such\s+a\s+|one\s+big\s+)blur(?!\s+of)|blink\s+and\s+(?:you|i)(?:'ll|\s+will|'d|\s+would)?\s+miss|"
     r"blinked\s+and\s+(?:it\s+was\s+(?:done|over|gone|past)|(?:i\s+)?missed)|over\s+before\s+(?:i|you|we)\s+(?:can|could)\s+(?:see|blink|look|follow)",
     SPEED, -1),
    # the motion said to be in no hurry is too slow: "it's in no hurry at all", "it's not in a rush", "it
    # never seems in a hurry" want faster (the speaker in no hurry, "i'm in no rush", wants slower: below)
    (r"(?:it'?s|it\s+is|it\s+was|you'?re|you\s+are|it\s+seems|it\s+looks|(?:the\s+)?(?:arm|robot)(?:'s|\s+is))\s+(?:(?:really|clearly|"
     r"obviously|certainly|just|still)\s+)?(?:in\s+no|not\s+in\s+(?:a|any)|never\s+in\s+a)\s+(?:hurry|rush)",
     SPEED, +1),
    (r"(?:i'?m|i\s+am|we'?re|we\s+are)\s+(?:(?:really|just|honestly|certainly)\s+)?(?:in\s+no|not\s+in\s+(?:a|any))\s+(?:hurry|rush)",
     SPEED, -1),
    # "in a hurry" said of the motion, or negated, wants slower ("it's in such a hurry", "be less
    # in a hurry", "I'm not in a hurry"); said of the speaker it wants faster (below)
    (r"(?:less|not|never)\s+(?:so\s+|as\s+)?in\s+(?:a|such\s+a)\s+hurry|"
     r"(?:it'?s|it\s+is|it\s+was|you'?re|you\s+are|seems|seemed|looks|looked)\s+(?:\w+\s+)?in\s+(?:a|such\s+a)\s+hurry",
     SPEED, -1),
    # the path said to touch the high places is too high ("it's practically touching the ceiling"; a near
    # collision, claimed before `_NEAR_HARM`, which made it a distance to an absent "ceiling")
    (r"(?:(?:nearly|almost|practically|basically|just\s+about|virtually)\s+)?(?:kiss|touch|scrap|brush|graz|bump|hit|skim|scuff)\w*\s+"
     rf"(?:(?:against|on|along)\s+)?{_HIGH_PLACE}", VERTICAL, -1),
    # the path said to touch the table in passing ("it's practically kissing the table", "it brushes the desk"):
    # too low; only the forms of a description, so "touch the table" as an order is not read here
    (r"(?:(?:nearly|almost|practically|basically|just\s+about|virtually)\s+)?(?:kiss(?:es|ed|ing)|touch(?:es|ed|ing)|brush(?:es|ed|ing))\s+"
     rf"(?:(?:against|on|along)\s+)?{_SURFACE}", VERTICAL, +1),
    # contact with the table is never wanted: scraping it wants higher, said or negated
    (r"(?:scrap\w*|grind\w*|graz\w*|scratch\w*|skid\w*|rub\w*|bump\w*(?:\s+into)?|hit(?:s|ting)?|knock\w*|"
     r"crash\w*(?:\s+into)?|smash\w*(?:\s+into)?)\s+(?:along\s+|on\s+|across\s+|against\s+|over\s+|into\s+)?" + _SURFACE,
     VERTICAL, +1),
    # a degree word before two adjectives governs both: "it's too jerky and quick around the centrifuge" (its
    # "and" cut the clause, so "quick" was read alone, in the description frame: FASTER)
    *[(rf"{_DEGREE_PAIR}(?:{words})", axis, side) for words, axis, side in (
        (r"fast|quick(?:ly)?|speedy|hasty|rushed|hurried|zippy|rapid", SPEED, -1),
        (r"slow(?:ly)?|sluggish|sleepy|lazy|poky", SPEED, +1),
        (r"high|tall", VERTICAL, -1),
        (r"low", VERTICAL, +1),
        (r"close|near", DISTANCE, +1),
    )],
    # round 20 (val20): a state and a speed said as how it is, no degree word: "it's shaky and hurried near the apple,
    # slow it down there" (the "and" cut off "hurried", read as an order: FASTER near the apple against SLOWER)
    (r"(?:it'?s|it\s+is|its|looks|feels|seems)\s+[a-z]+\s+(?:and|&)\s+(?:rushed|hurried|hasty|frantic)", SPEED, -1),
    # reaching out too far is too far forward, said or not: "it reaches out too far, keep it closer in to the
    # robot", "it stretches too far out"
    (r"(?:(?:reach|stretch|stick|extend|lean)(?:es|s|ed|ing)?\s+out\s+(?:(?:way|much|a\s+bit|a\s+little)\s+)?too\s+far|"
     r"(?:way\s+|much\s+|a\s+bit\s+)?too\s+far\s+out(?:\s+front|\s+forwards?)?\b(?!\s+(?:of|from|to|towards?|on|left|right|up|down|in\s+front)\b)|"
     r"over-?reach(?:es|ed|ing)?)", DEPTH, -1),
    # the motion as if it had all the time in the world is too slow ("we have all the time in the world" is
    # the speaker's, and stays unread)
    (r"(?:like|as\s+if|as\s+though)\s+(?:it|you)(?:'s|'ve|\s+has|\s+have|\s+had)?\s+(?:got\s+)?all\s+the\s+time\s+in\s+the\s+world",
     SPEED, +1),
    # round 23 (val23): "take your time" mocked by the impatience after it ("great, take your time, I've only got all
    # day" asked, the two read as opposite speeds): one idiom, the sarcasm's way
    (r"take\s+(?:your|yer|ur)\s+(?:sweet\s+)?time\b(?:\s+(?:why\s+don'?t\s+you|then|won'?t\s+you))?\s*[,.;!-]+\s*"
     r"(?:(?:i|we)(?:'ve|\s+have)?\s+(?:(?:only|not)\s+)?got\s+all\s+day|(?:i|we)\s+haven'?t\s+got\s+all\s+day|"
     r"it'?s\s+not\s+like\s+(?:i|we)\s+have\s+"
     r"(?:places|somewhere|anywhere)\s+to\s+be)", SPEED, +1),
    # speed idioms that want faster
    (r"(?:tak(?:e|es|ing)|took|taken)\s+(?:ages|forever|so\s+long|too\s+long|all\s+day|an?\s+(?:eternity|lifetime|age|century|eon|aeon)|"
     r"years|hours|centuries|eons|aeons)|(?:got|have)\s+all\s+day|"
     # (round 19, set 19: not the speaker's own work, "that felt hood took me all week" went FASTER near it)
     r"(?<!ing\s)(?<!\btook\sme\s)(?<!\btook\sus\s)(?<!\btakes\sme\s)(?<!\bspent\s)"
     r"all\s+(?:day|afternoon|morning|evening|night|week)|paint\s+dry|grass\s+grow|snail'?s?|tortoise|turtle|molasses|"
     r"glacier|glacial|sloth|get\s+the\s+lead\s+out|"
     r"slow\s+as\s+(?:molasses|a\s+snail|treacle|a\s+tortoise|a\s+turtle)|"
     # "drags on" is time, "drags on the table" is height (read below)
     rf"drag(?:s|ging|ged)?\s+(?:on(?!\s+(?:\w+\s+)?{_SURFACE})|its\s+(?:feet|heels))|get\s+a\s+(?:move|wriggle|shift|hustle|wiggle|jog|spurt)\s+on|get\s+going|chop\s+chop|move\s+it(?=\s*!)|(?:come\s+on|c'?mon|hurry(?:\s+up)?)\W+move\s+it\b|"
     # grandma as the measure of slowness ("like my granny"), not the person fed ("feed grandma slower")
     r"no\s+time\s+to\s+lose|in\s+a\s+hurry|(?:like|than)\s+(?:a\s+|my\s+|your\s+|an?\s+old\s+)?(?:grandma|granny)|"
     # round 18 (val18): a clause opening on "slower than" a picture, with more said after it ("slower than the
     # incline on a Sunday, speed it up" asked): the complaint that the request after it answers
     r"(?:^|(?<=[,;.!?]\s))(?:(?:this|that)\s+(?:thing|arm|robot|machine)\s+)?(?:way\s+|much\s+|even\s+)?slower\s+than\s+"
     + PICTURED_AFTER_THAN + r"\s+[a-z][^,.;!?]*?(?=\s*[,;.!?]\s*\S)|"
      r"on\s+the\s+(?:slow|sluggish|leisurely|unhurried|sedate|lazy)\s+side|"
    # a person kept waiting by the motion wants it faster ("she's waiting ages between bites")
     r"(?:she|he|they|i|we|you)(?:'s|'re|'m|\s+is|\s+are|\s+am|\s+was|\s+were|\s+keeps?|\s+kept|'s\s+been|'ve\s+been|"
     r"\s+has\s+been|\s+have\s+been)\s+(?:left\s+|still\s+|always\s+|just\s+)?waiting(?=\s+(?:ages|forever|so\s+long|too\s+long|"
     r"a\s+long\s+time|for\s+(?:ages|ever|each|every|the\s+next)|between|around)\b)|"
     # ("really" only after what says how it is: "it's really slow", "it moves really slowly"; "go gently past the
     # perch, really slow" is the order's degree, as "very slow" is; round 16's report set, after its measurement:
     # it also sped up)
     r"(?:painfully|agoni[sz]ingly|unbearably|ridiculously|annoyingly|so|"
     r"(?:(?<=it's\s)|(?<=its\s)|(?<=is\s)|(?<=was\s)|(?<=moves\s)|(?<=goes\s)|(?<=going\s)|(?<=moving\s)|(?<=runs\s)|"
     r"(?<=running\s)|(?<=seems\s)|(?<=looks\s)|(?<=feels\s)|(?<=proper\s))really|too|way\s+too|far\s+too)\s+"
     r"(?:slow(?:ly)?(?!\s+(?:it\s+|things\s+|(?:the|your|its)\s+(?:whole\s+thing|arm|robot|motion|movement|run|path|thing)\s+)?down\b)|sluggish)|sluggish(?!ly)|(?:it'?s|is)\s+crawling|(?:it'?s|it\s+is|you'?re|you\s+are)\s+(?:half\s+|fast\s+|falling\s+)?(?:sleeping|asleep|napping|dozing)\b|hurry\s+(?:it|things)\s+(?:up|along)|speed\s+things\s+up|"
     r"put\s+(?:some|more|a\s+bit\s+of)\s+(?:pep|speed|hustle|oomph|zip)|floor\s+it(?=\s*(?:[!.,]|$|(?:already|now|please|then|mate|buddy|pal|man|will\s+you|would\s+you)\b))|speed\s+(?:it|things)\s+along|(?:barely|hardly|scarcely)\s+(?:moving|moves|crawling|creeping|going)", SPEED, +1),
    # the speed turned like a dial, time cut off the run, a bull in a china shop, held back
    # ("could you dial the speed back a notch" moved BACK; "hold back a bit near the apple" closer)
    # "don't hold back, go faster": holding nothing back is all out
    (r"(?:don'?t|do\s+not|never|no\s+need\s+to|stop)\s+hold(?:ing)?\s+(?:it\s+|yourself\s+|things\s+)?back\b", SPEED, +1),
    (r"(?:dial|turn|wind|bring|knock|take|ease|tone|notch|crank|ramp|pull|roll)\s+(?:the\s+|its\s+|that\s+|your\s+)?"
     r"(?:speed|pace|tempo|velocity|feed\s*rate|rate)\s+(?:right\s+)?(?:back\s+down|back|down)|"
     # "back the feed rate off a touch" moved BACK
     r"back\s+(?:the\s+|its\s+|that\s+)?(?:speed|pace|tempo|velocity|feed(?:\s*rate)?|rate|throttle|gas|revs|rpms?|power|motor)"
     r"\s+(?:(?:right|a\s+(?:bit|little|touch|tad|notch))\s+)?off|"
     r"back\s+off\s+(?:on\s+)?(?:the\s+)?(?:speed|pace|throttle|gas|feed\s*rate)|hold(?:ing)?\s+(?:it\s+|yourself\s+|things\s+)?back"
     r"(?!(?:\s+(?:a|bit|little|touch|tad|slightly|way|lot|more|further|much|well|some))*\s+(?:to|towards|toward|from|of|at|off)\b)"
     r"|(?:like\s+)?a\s+bull\s+in\s+a\s+china\s+shop", SPEED, -1),
    (r"(?:dial|turn|wind|crank|ramp|kick|bump|step|notch)\s+(?:the\s+|its\s+|that\s+|your\s+)?(?:speed|pace|tempo|velocity)"
     r"\s+(?:right\s+)?up|let\s+(?:it|her|him|them)\s+rip|(?:shave|knock|cut|take|trim|chop)\s+(?:a\s+(?:few|couple\s+of)\s+|"
     r"some\s+|a\s+bit\s+of\s+|a\s+little\s+)?(?:seconds?|time|minutes?)\s+off", SPEED, +1),
    (r"(?:put|leave|get|keep)\s+(?:some|more|a\s+bit\s+of|a\s+little|a\s+lot\s+more|plenty\s+of)\s+(?:air|daylight|clearance|"
     r"breathing\s+room)\s+(?:between|from)", DISTANCE, +1),
    (r"(?:back|down)\s+(?:down\s+)?to\s+earth|(?:up\s+)?in\s+the\s+clouds", VERTICAL, -1),
    # the watcher bored, sleepy or impatient, or the motion said to be boring, wants faster ("I'm
    # nodding off here", "this is boring to watch", "I'm getting impatient"); not when the line asks
    # for something else to pass the time ("I'm bored, tell me a joke"), nor negated ("it's not boring")
    (r"(?:(?:i'?m|i\s+am|we'?re|getting|got|get|grow(?:ing)?)\s+(?:so\s+|really\s+|a\s+bit\s+|kind\s+of\s+|very\s+|quite\s+)?"
     r"(?:bored|impatient)|(?:it'?s|this\s+is|that'?s|it\s+is|so|how)\s+(?:so\s+|really\s+|pretty\s+|kind\s+of\s+)?(?:boring|tedious)|"
     r"boring\s+to\s+watch|(?:falling|fall|fell|nearly|half|almost)\s+asleep|(?:nodding|nod|nodded|dozing|doze|dozed)\s+off|"
     r"yawn(?:s|ing|ed)?|zzz+)(?![^.!?]*\b(?:joke|story|song|poem|weather|music|game|chat|talk|something\s+else)\b)", SPEED, +1),
    # over-eagerness is too much speed, said or not with a frame ("a tad overeager", "overzealous near the cup",
    # "a bit too eager near the bowl" went further from the bowl)
    (r"over-?(?:eager|zealous|keen|enthusiastic)(?:ly)?|(?:too|so|way\s+too|far\s+too)\s+(?:eager|keen|zealous|enthusiastic|impatient)(?:ly)?",
     SPEED, -1),
    # more speed idioms: "shake a leg", "look lively", "chop-chop"; and slower: "cool your jets",
    # "slow your roll", "easy, tiger", "a million miles an hour", "this pace is insane"
    (r"(?:is|was)\s+it\s+(?:even|actually)\s+moving|are\s+we\s+there\s+yet|pick(?:s|ing)?\\s+it\\s+up(?=\\s+(?:a\\s+(?:notch|bit|little|tad|touch|gear|smidge)|[^.!?]*\\b(?:pace|speed|tempo)))|pick(?:s|ing)?\s+it\s+up(?=\s+(?:a\s+(?:notch|gear)|[^.!?]*\b(?:pace|speed|tempo)))|shake\s+a\s+leg|look\s+lively|chop-chop|step\s+lively|get\s+cracking|pick\s+up\s+the\s+slack|"
     r"(?:put|get)\s+a\s+spring\s+in\s+(?:its|your)\s+step", SPEED, +1),
    (r"cool\s+your\s+jets|slow\s+your\s+roll|easy,?\s+tiger|(?:a\s+|one\s+)?(?:million|hundred|thousand)\s+miles\s+an\s+hour|"
     r"(?:pace|speed|tempo)(?:\s+(?:is|seems|feels)|\s*'s)\s+(?:\w+\s+)?(?:insane|crazy|mad|nuts|bonkers|ridiculous|frightening|scary|manic|wild)",
     SPEED, -1),
    # a race or a chase denied: the motion is told it is not competing ("you're not in a race", "this
    # isn't the grand prix", "nobody's chasing you"): slower in any frame (the negated description of
    # "you're not in a race" made it unsure, and it asked)
    (r"(?:not|\w+n't|no|never)\s+(?:(?:in|on|at|running|doing|having|entering|winning)\s+)?(?:(?:a|an|the|some|any)\s+)?"
     rf"{_RACE}|(?:nobody|no\s*one|no-one|nothing)(?:'s|\s+is)\s+(?:chasing|after|timing)\s+(?:you|it|us|the\s+arm)|"
     r"not\s+being\s+(?:chased|timed)|no\s+(?:prizes?|medals?|trophy|trophies|points)\s+for\s+(?:speed|finishing|coming|being\s+first)",
     SPEED, -1),
    # energy said lacking or wanted is speed: "it needs more pep", "more hustle please", "a bit more oomph",
    # "there's no zing to it", "put a bit more pep in its step" (no speed word: it was out of scope)
    (rf"(?:no|zero|without|lacks?|lacking|lacked|short\s+on|needs?|needed|could\s+(?:use|do\s+with)|wants?)\s+"
     rf"(?:any\s+|some\s+|real\s+|a\s+bit\s+of\s+|(?:a\s+)?(?:bit|little|lot|touch|tad)\s+more\s+|more\s+|much\s+more\s+)?{_ENERGY}|"
     rf"(?:more|some|extra|(?:a\s+)?(?:bit|little|lot|touch|tad)\s+(?:more|of)|much\s+more|plenty\s+of|added)\s+{_ENERGY}"
     r"|(?:it|the\s+(?:arm|robot|motion|movement))\s+(?:needs|could\s+use|could\s+do\s+with|lacks)\s+(?:\w+\s+){0,3}?energy"
     rf"|(?:give|put|add|inject|bring)\s+(?:it\s+)?(?:some|more|a\s+bit\s+(?:more\s+)?of|a\s+little|extra)?\s*(?:energy|{_ENERGY})",
     SPEED, +1),
    (rf"(?:less|(?:too|way\s+too|far\s+too|so)\s+much)\s+{_ENERGY}", SPEED, -1),
    # words10: speed itself said to be too much ("too much speed near the apple" moved FURTHER from it: "near" was
    # the only direction word; "to much speed" asked)
    (r"(?:too|way\s+too|far\s+too|much\s+too)\s+much\s+(?:speed|pace|haste|velocity|momentum)", SPEED, -1),
    # speed idioms that want slower
    # time for the person to chew or swallow: slower ("she needs more time to chew", "give him time to swallow")
    (r"(?:(?:more|enough|some|extra|plenty\s+of|a\s+(?:bit|little)\s+(?:more|of))\s+)?time\s+to\s+(?:chew|swallow|finish|"
     r"breathe|eat|open\s+(?:up|her\s+mouth|his\s+mouth|their\s+mouth)|get\s+ready)|(?:give|let|allow)\s+(?:her|him|them|me)\s+"
     r"(?:(?:more|some|a\s+bit\s+more|a\s+little\s+more|enough|extra)\s+)?time\b", SPEED, -1),
    (r"on\s+the\s+(?:high|tall|lofty)\s+side", VERTICAL, -1),
    (r"on\s+the\s+low\s+side", VERTICAL, +1),
    (r"on\s+the\s+(?:close|near|tight|cosy|cozy)\s+side", DISTANCE, +1),
    # (round 22, set 22 after its measurement: an understatement, "perhaps a touch on the brisk side", went FASTER)
    (r"on\s+the\s+(?:fast|quick|brisk|speedy|hasty|rapid|zippy|nippy|lively|hurried)\s+side|hold\s+your\s+horses|easy\s+does\s+it|no\s+need\s+to\s+(?:rush|hurry(?:\s+up)?|race)|what'?s\s+the\s+(?:rush|hurry)|"
     r"(?:not\s+a|less\s+of\s+a)\s+(?:rush|hurry)|take\s+(?:it|things)\s+(?:nice\s+and\s+|real\s+|really\s+|very\s+|super\s+)?easy|relax|breakneck|"
     r"(?:scary|dangerously|insanely|ridiculously|terrifyingly|too|way\s+too|far\s+too|so)\s+(?:fast|quick(?:ly)?|hasty|hastily|hurried|speedy)|"
     r"late\s+for\s+a\s+train|like\s+a\s+(?:maniac|race\s*car|rocket|bullet|madman|bat\s+out\s+of\s+hell)|"
     # round 20: a fast thing exclaimed in a sentence of its own, sarcasm ("wow, a rocket. calm down please" asked,
     # "great, a speed record. can we not?" was no request)
     r"(?:a|an|what\s+a)\s+(?:rocket|bullet|speed\s+record|race\s*car|racing\s+car|rally\s+car)(?=\s*[.!]|\s*$)|"
     r"formula\s+(?:one|1)(?:\s+over\s+here)?(?=\s*[.!])|"
     r"tone\s+(?:it\s+)?down(?:\s+the\s+(?:speed|pace))?|(?:take|knock|dial)\s+it\s+down\s+a\s+(?:notch|peg|gear)|go\s+easier|take\s+it\s+easier|easier\s+(?:on|around|by|near|past|when)|"
     r"(?:down|back)\s+a\s+gear|(?:into\s+)?(?:a\s+)?lower\s+gear|calm\s+it\s+down|steady\s+on|not\s+so\s+fast|whoa|"
     r"easy\s+there|slow\s+and\s+steady|no\s+deadline|go\s+easy|"
     # asks10: going steady is going slow and careful ("go steady when its close to the cup"); "keep it steady" may be
     # an even speed (a profile), so it is not here
     r"(?:go|going|goes|move|moving)\s+(?:nice\s+and\s+|real\s+|really\s+|very\s+)?steady|take\s+(?:it|things)\s+"
     r"(?:nice\s+and\s+|real\s+|really\s+|very\s+)?steady|steady\s+as\s+(?:she|you|it)\s+goes", SPEED, -1),
    # feeding (BITE is read only where the pack has bites): the bites described as they are want the
    # other size ("those mouthfuls are huge", "the spoon is overloaded", "the bites are tiny"); a
    # ratio of food says its way ("half as much food", "twice as much"); "not enough food" wants more
    (rf"{_BITE_DESCRIBED}(?:huge|massive|enormous|giant|gigantic|big|large|heaped|overloaded|overfilled|"
     r"overflowing|full|much|a\s+lot|too\s+much|loaded|bigger|larger|fuller|heavier|more)\b|"
     r"on\s+the\s+(?:big|large|generous|heavy|full|hefty)\s+side|over(?:load|fill|flow|stuff|pack|heap)(?:s|ed|ing)?|"
     r"(?:can'?t|cannot|unable\s+to|struggl\w*\s+to)\s+(?:chew|swallow|manage|handle|eat|take|fit)\s+(?:that|so|this)\s+much|"
     r"(?:not|\w+n't)\s+(?:\w+\s+)?(?:small|little|tiny)\s+enough|"
     rf"(?:so|that|this)\s+much(?=\s+(?:food|on|in|of|per|from)\b)|half\s+as\s+much|half\s+(?:the|a)\s+(?:{_BITE_NOUN})|"
     # a small quantity where it goes or for each bite: "just a tiny bit each time", "only a little on the spoon"
     r"(?:(?:only|just)\s+(?:a\s+)?(?:(?:tiny|little|small|wee)\s+)?|(?:a\s+)?(?:tiny|little|small|wee)\s+)(?:bit|amount|taste|dab|little)"
     rf"(?=\s+(?:of\s+(?:food|it)\s+)?(?:(?:each|every|per|at\s+a)\s+(?:time|go|bite|spoon\w*|mouthful)|{_ON_THE_SPOON}))",
     BITE, -1),
    (rf"{_BITE_DESCRIBED}(?:tiny|small|little|minuscule|measly|stingy|meagre|meager|skimpy|puny|paltry|"
     r"not\s+enough|barely\s+anything|nothing|smaller|tinier|less)\b|on\s+the\s+(?:small|little|tiny|skimpy|light|mean)\s+side|"
     r"(?:not|\w+n't)\s+(?:\w+\s+)?(?:big|large|full|generous)\s+enough|(?:twice|double|two\s+times|three\s+times|triple)\s+as\s+much|"
     rf"(?:double|triple)\s+(?:the\s+)?(?:{_BITE_NOUN})|"
     r"(?:not|n't|hardly|barely|scarcely)\s+(?:\w+\s+)?enough\s+(?:food|to\s+eat|on\s+(?:the|her|his|their|that|each|a)\s+"
     r"(?:spoon|fork)|in\s+(?:each|a|the|every)\s+(?:bite|spoonful|mouthful))|(?:too|so|very)\s+little\s+(?:food|on|in)\b",
     BITE, +1),
    # fear of a thing is keeping too far from it: "it's like it's scared of the apple"
    (r"(?:scared|afraid|frightened|terrified|wary|shy)\s+of", DISTANCE, -1),
    # crowding a thing as a person crowds a person: "breathing down the cup's neck", "all up in the
    # apple's business", "in the bowl's face", "hogging the space near the bowl" (their "down" and
    # "up" moved the path up and down); the name itself is never claimed, so the tail is a lookahead
    (r"breath(?:e|es|ed|ing)\s+down(?=\s+(?:[\w']+\s+){0,3}?(?:neck|back)\b)|"
     r"(?:all\s+)?up\s+in(?=\s+(?:[\w']+\s+){0,3}?(?:face|business|grill|space|bubble)\b)|"
     r"in(?=\s+(?:the|its|your|my)\s+\w+(?:\s+\w+)?'s\s+face\b)|(?:right\s+)?in\s+(?:its|their)\s+face|"
     r"hog(?:s|ging|ged)?\s+(?:all\s+)?(?:the\s+)?(?:space|room)|invad(?:e|es|ed|ing)(?=\s+(?:\w+\s+){0,3}?(?:space|bubble)\b)|"
     r"(?:personal|own)\s+(?:space|bubble)", DISTANCE, +1),
    # "it's nowhere near the bowl": too far from it (before "nowhere near" is claimed as "not near
    # enough", which needs no object: "nowhere near fast enough")
    # safety10: wished, it is far from it: "it needs to be nowhere near the cup", "keep it nowhere near the bowl" (went CLOSER)
    (r"(?<=\bbe\s)nowhere\s+near(?=\s+(?:the|its|my|your|that|this)\s+(?!(?:speed|pace|height|level|mark|target)\b))|"
     r"(?:keep|keeps|stay|stays|go|goes)\s+(?:it\s+|well\s+)?nowhere\s+near", DISTANCE, +1),
    (r"nowhere\s+near(?=\s+(?:the|its|my|your|that|this)\s+(?!(?:speed|pace|height|level|mark|target)\b))", DISTANCE, -1),
    # a surface cleared by a hair is too low, whatever frames it: "it barely clears the tabletop", "it only
    # just clears the table" (a thing cleared by a hair, "it barely clears the cup", may be passed over or
    # beside: it asks)
    (rf"(?:barely|hardly|scarcely|only\s+just|just\s+about|just\s+barely)\s+(?:manag(?:es|ed|ing)\s+to\s+)?clear(?:s|ed|ing)?\s+(?:of\s+)?{_SURFACE}",
     VERTICAL, +1),
    # "right up against the jug": touching it (its "right" and "up" moved the path right and up)
    (r"(?:right\s+|practically\s+|almost\s+|nearly\s+)?up\s+against", DISTANCE, +1),
    # a thing sat on: "it's practically sitting on the bowl", "it sits right on top of the apple",
    # "perched on the cup" (not the table: the path runs above it)
    (r"(?:sit(?:s|ting)?|sat|perch(?:es|ed|ing)?|rest(?:s|ed|ing)?|park(?:s|ed|ing)?|camp(?:s|ed|ing)?|squat(?:s|ted|ting)?|"
     r"sprawl(?:s|ed|ing)?|lounge[sd]?|lounging)\s+(?:(?:right|practically|almost|nearly|basically|just|pretty\s+much)\s+)*"
     r"(?:on\s+top\s+of|on|onto|atop|in)(?!\s+(?:the\s+)?(?:table|surface|floor|ground|desk|top|it|there|here|place)\b)",
     DISTANCE, +1),
    # a near collision said with any verb: "it nearly took the cup out", "it almost yeeted the cup", "it
    # practically flattened the bowl", "it's nearly scraping the paint can" (a verb list never holds them
    # all). Only the arm's near miss: not a verb of arriving or finishing ("it nearly reached the cup"
    # may be too far), not the speaker's ("I nearly knocked the cup"), and a thing right after the verb
    _NEAR_HARM,
    # too much room is a complaint whatever frames it: closer ("it gives the water jug way too much room",
    # "a ridiculously wide berth", "wasted space"); a size alone ("give it a huge berth") is the wish,
    # so only words of excess count; the room said too big or too small for a thing, and the motion
    # short of a thing ("it stops a bit short of his mouth") or a person stretching for it
    (r"(?:(?:way\s+|far\s+|much\s+|a\s+bit\s+|a\s+little\s+)?too\s+much|excessive|needless|unnecessary|pointless|wasted|"
     r"(?:ridiculously|absurdly|silly|stupidly|needlessly|excessively|unnecessarily|insanely|crazy|overly|(?:way\s+|far\s+)?too)\s+"
     r"(?:wide|big|large|huge|generous|roomy|broad|long)(?:\s+an?)?)\s+"
     rf"(?:(?:amount|bit)\s+of\s+)?{_ROOM_WORDS}", DISTANCE, -1),
    (rf"{_ROOM_WORDS}(?:\s+(?:to|from|around|round|between|near|by|with|for)\s+(?:the\s+|that\s+|this\s+)?[a-z]+(?:\s+[a-z]+)?)?"
     r"(?:\s+(?:is|seems|looks|feels|was|gets)|\s*'s)\s+(?:(?:way|far|much|a\s+bit|a\s+little|slightly|just|still|really|kind\s+of)\s+)?"
     r"(?:too\s+(?:big|wide|large|much|generous|long|great)|(?:excessive|overkill|huge|massive|enormous|ridiculous))\b", DISTANCE, -1),
    (rf"{_ROOM_WORDS}(?:\s+(?:to|from|around|round|between|near|by|with|for)\s+(?:the\s+|that\s+|this\s+)?[a-z]+(?:\s+[a-z]+)?)?"
     r"(?:\s+(?:is|seems|looks|feels|was|gets)|\s*'s)\s+(?:(?:way|far|much|a\s+bit|a\s+little|slightly|just|still|really|kind\s+of)\s+)?"
     r"(?:too\s+(?:small|tight|narrow|little|short|thin)|(?:tiny|minimal|nonexistent|non-existent))\b", DISTANCE, +1),
    # (what it does, never the order: "stop short of the mouth" is a stop, refused)
    (r"(?:stops|stopped|stopping|pulls\s+up|pulled\s+up|pulling\s+up|falls|fell|falling|comes\s+up|came\s+up|coming\s+up|"
     r"lands|landed|finish(?:es|ed)|hovers|hovered|hovering|stays|stayed|staying|is|'s|was|ends|ended|halts|halted|halting|"
     r"pauses|paused|pausing|landing|ending|finishing)\s+"
     r"(?:(?:a\s+(?:bit|little|touch|tad|fair\s+bit|good\s+bit|few\s+\w+)|just|way|well|slightly|quite\s+a\s+bit|a\s+long\s+way|"
     r"miles|still|always)\s+)?short\s+of|(?:doesn'?t|does\s+not|didn'?t|never)\s+quite\s+(?:reach|get\s+to|make\s+it\s+to)|"
     r"(?:he|she|they|i|we|you)\s+(?:has|have|had|keeps?|kept)\s+(?:got\s+)?(?:to\s+)?(?:stretch|lean(?:ing)?(?:\s+(?:in|forward|over|out)|(?!\s+(?:back|away|backwards|off|from)\b))|"
     r"crane|reach(?:ing)?\s+(?:out|forward|for\s+it))|(?:he|she|they|i|we|you)(?:'s|'re|\s+is|\s+are)\s+(?:always\s+|still\s+)?"
     r"(?:stretching|craning|leaning\s+(?:in|forward|over|out))", DISTANCE, -1),
    # contact with an object is never wanted: these always mean further
    (r"(?:cut(?:s|ting)?\s+it\s+(?:fine|close|tight|thin)|toppl(?:e|es|ed|ing)|tip(?:s|ped|ping)?\s+(?:it\s+|the\s+\w+\s+)?over|"
     r"jostl(?:e|es|ed|ing)|bang(?:s|ed|ing)?(?!\s+on\b)(?:\s+into)?|bonk(?:s|ed|ing)?|scuff(?:s|ed|ing)?|nick(?:s|ed|ing)|"
     r"ding(?:s|ed|ing)|sideswip(?:e|es|ed|ing)|bash(?:es|ing)?(?:\s+into)?|"
     r"knock(?:s|ed|ing)?(?:\s+\w+){0,3}\s+over|knock(?:s|ed|ing)?|clip(?:s|ped|ping)?|"
     # ("bump the speed", "bump up the clearance": an amount turned up, no contact)
     r"bump(?:s|ed|ing)?(?:\s+into)?(?!\s+(?:up\s+)?(?:the\s+|its\s+|your\s+|that\s+)?(?:speed|pace|tempo|velocity|clearance|gap|"
     r"margin|berth|height)\b)|"
     r"hit(?:s|ting)?|graz(?:e|es|ed|ing)|collid\w*|collisions?|crash\w*|smash\w*|near\s+miss|close\s+call|for\s+comfort|"
     # a thing said to be touched in passing, or about to be knocked flying: "the apple gets buzzed every pass",
     # "the cup gets skimmed", "the egg timer's gonna go flying" (a speed word, "flying", read alone)
     r"(?:got|get|gets|getting|was|were|been|is|being)\s+(?:\w+\s+)?(?:buzzed|skimmed|shaved|nicked|grazed|clipped|scraped|"
     r"bumped|knocked|whacked|bashed|hit)|buzz(?:es|ed|ing)?(?=\s+(?:the|that|this|my|your|his|her)\b)|"
     r"(?:go|goes|going|went|gone|(?:send(?:s|ing)?|sent|knock(?:s|ed|ing)?)\s+(?:it|\w+))\s+flying|"
     # a narrow escape: "tight squeeze near the cup", "a close shave by the bowl", "missed it by a whisker"
     r"close\s+shave|(?:tight|narrow)\s+(?:squeeze|fit|escape|spot|gap|margin)|by\s+a\s+(?:whisker|hair|hair'?s\s+breadth)|hair'?s\s+breadth|"
     # squeezed past a thing, come within a hair of it: "it's squeezing past the bowl", "within a whisker of the cup"
     # scope10: a thing passed too close, told in passing ("great job scraping past the bowl again", "it keeps shaving
     # past the jug"): said of the arm only, an order "scrape past it" is no such report
     r"(?:scraping|scrapes|scraped|shaving|shaves|shaved|brushing|brushes|skimming|skims|skimmed)\s+(?:right\s+)?(?:past|by|against|"
     r"alongside)(?=\s+(?:the|that|this|its|my|your|his|her)\b)|"
     r"swip(?:e|es|ed|ing)(?=\s+(?:the|that|this|its|my|your)\b)|flirt(?:s|ed|ing)?\s+with|squeez(?:e|es|ed|ing)\s+(?:right\s+)?(?:past|by|through|between|around|round|beside)|(?:smack|whack|thump|slam|plough|plow|clobber|wallop|thwack)(?:s|ed|ing|med|ming)?\s+(?:right\s+)?into|smacked|whacked|thumped|clobbered|walloped|within\s+(?:a|an)\s+(?:hair|whisker|hair'?s\s+breadth)\s+of|"
     r"rub(?:s|bing|bed)?(?:\s+(?:against|up\s+against|on))?|hands\s+off|(?:nearly|almost|practically|just\s+about)\s+(?:took|take|takes|taken|taking)\s+out|wide\s+berth|kiss(?:es|ed|ing)?|personal\s+space|run(?:s|ning)?\s+into|ram(?:s|med|ming)?\s+into|"
     # a contact that happened is reported, not asked for: "it touched the cup", "brushed by the arm"
     r"(?:brush|touch|scratch|bash)ed|tapped|nudged|(?:got|get|gets|getting|was|been)\s+(?:brush|touch|scratch)(?:ed|es)?|"
     # a thing said to be crowded: "the cup gets crowded", "the bowl feels cramped"
     r"(?:got|get|gets|getting|is|was|been|feels?|looks?|seems?)\s+(?:(?:feeling|looking|getting|being)\s+)?"
     r"(?:a\s+bit\s+|so\s+|too\s+|really\s+|kind\s+of\s+)?"
     r"(?:crowded|cramped|squeezed|hemmed\s+in|boxed\s+in|smothered|squashed|squished|crushed|pinched)|"
     # said without a verb too: "a bit cramped against the apple, no?" moved CLOSER (its "against")
     r"cramped|crowded|hemmed\s+in|boxed\s+in)"
     # the relation after the complaint is the complaint's ("cramped against the cup", "a tight fit near the
     # cup": their "against" and "near" made the line unsure, and it asked)
     r"(?:\s+(?:right\s+|up\s+)?(?:against|near|by|around|round|next\s+to|beside|with|at)(?=\s+(?:the|that|this|its|my|your|his|her)\b))?",
     DISTANCE, +1),
    # words made with a direction word that name no way: "left to itself it rushes", "left-handed me wants
    # it to go right", "backwards compatible or not, go faster", "a high-level view", "keep it low-key" ("bring it
    # down to earth" is lower, in the tuning data)
    (r"left\s+to\s+(?:itself|its\s+own\s+devices|(?:him|her|them|my|your|our)sel(?:f|ves))|(?:left|right)[\s-]+hand(?:ed|er)|"
     r"(?:left|right)[\s-]+wing(?:er)?|backwards?[\s-]+compatib\w*|(?:high|low)[\s-]+(?:level|key|end|tech)|up[\s-]+to[\s-]+date|"
     r"far[\s-]+(?:fetched|reaching)|forward[\s-]+thinking|back[\s-]+to[\s-]+back|close[\s-]+knit|"
     r"quick[\s-]+witted|fast[\s-]+food|slow[\s-]+cook(?:ed|er)|"
     # a concession closed by "or not" negates nothing after it: "backwards compatible or not go faster" (typed
     # without its comma) went SLOWER
     r"(?<=\w\s)or\s+not(?=\s+(?:just\s+|please\s+|now\s+)?(?:go|move|get|be|keep|stay|make|bring|speed|slow|come|head|take)\b)",
     None, 0),
    # the busy time of day is no speed: "it's crawling like traffic at rush hour"
    (r"rush[\s-]+hours?", None, 0),
    # scant room said of a thing: "there's barely any room between it and the apple", "with no margin"
    (r"(?:barely|hardly|scarcely|no|little|zero|not\s+(?:much|enough))\s+(?:any\s+)?(?:room|space|clearance|gap|margin|"
     r"daylight|leeway|buffer)(?=\s+(?:between|around|near|by|from|with|to\s+spare|at\s+all|left)\b|\s*(?:[,.!?]|$))",
     DISTANCE, +1),
    # cutting a thing fine: "it cuts the bowl too fine"
    (r"cut(?:s|ting)?\s+(?:it|things|that|the\s+[a-z]+(?:\s+[a-z]+)?)\s+(?:(?:a\s+bit|way|much|really|so|too|pretty)\s+)*"
     r"(?:fine|close|tight|thin)", DISTANCE, +1),
    # a time said too long before a place: its "too" is the time's ("it's lingering too long near the tray"
    # went FURTHER from the tray too); the place is where, and the time a speed word elsewhere
    (r"(?:too|so|way\s+too|far\s+too)\s+long(?=\s+(?:near|by|around|round|over|at|past|in|on|beside|next\s+to|close\s+to)\b)",
     None, 0),
]

_MOVING_VERBS = "|".join(rf"{v}(?:s|es|ed|d|ing)?" for v in """
move mov bring lift rais raise lower push pull shift nudg nudge bump put get set inch eas ease edge drop dropp drag dragg
hike hik hoist jack prop propp send pop popp hitch carry carri keep hold have hav tak take scoot slid slide swing float reel
steer guide sweep angle tilt pitch point bob bobb kick nose jog jogg budg budge boost tweak adjust scooch scootch shimmy shove shov heave
heav haul yank wheel roll fly sail tuck tuckk slip slipp let leav leave start end finish step stepp lead pick pack
give wrap hang show mix sum shut warm boot power load clean tidy catch fire break write note jot make own fess mess tear
screw speak wake sit stand listen grow calm slow speed hurry creep
""".split()) + "|brought|took|taken|got|gotten|kept|held|sent|swung|led|slid|flew|flown|made|left|came|went|gone|threw|ran|hung"
"""Verbs whose particle ("up", "down", "back") may be a direction, or is read by another entry
(the phrasal verbs that are no motion, the calming and speed verbs, the idioms)."""
_PRONOUN_OBJECT = r"(?:it|that|this|things|everything|them|those|these|stuff|the\s+whole\s+thing)"
_INTENSITY_VERBS = (r"(?:tone|liven|pep|perk|jazz|spice|amp|rev|juice|beef|soup|quiet(?:en)?|pipe|tune|hype|gee|buck|zhuzh|"
                    r"scale|water|dumb|play|talk|sex|glam|ratchet|dial)(?:s|es|ed|d|ing|ped|ping|ved|ving)?")
"""Verbs of more or less of something ("tone down", "liven up", "pep up", "scale back"): said
without an object, what they turn up or down is not said either."""
_UNSAID_CHANGE = (rf"(?=[a-z]+\s+{_PRONOUN_OBJECT}\s+(?:up|down|back)\b)(?!(?:{_MOVING_VERBS})\b)[a-z]+\s+{_PRONOUN_OBJECT}\s+(?:up|down|back)|"
                  rf"(?:{_INTENSITY_VERBS})\s+(?:up|down|back)")
"""A change asked for whose particle names no way of the motion (see `_LEXICON`)."""

_NOT_IN_OBJECT = r"(?!(?:and|but|then|or|so|up|down|to|too|please|now|again)\b)"
_PARTICLE_OBJECT = (
    # (round 16, set 16 after its measurement: the arm as "her", "speed 'er up" also went UP)
    rf"(?:it|that|this|things|everything|her|him|'er|(?:the|that|this|those|these|its|your|each|every)\s+(?:{_NOT_IN_OBJECT}[a-z']+\s+){{0,2}}"
    rf"{_NOT_IN_OBJECT}[a-z']+)"
    r"(?:\s+(?:near|by|past|around|round|beside|at|over|through|next\s+to|close\s+to)\s+(?:the\s+|that\s+|this\s+)?[a-z']+"
    r"(?:\s+[a-z']+)?)?")
"""The object of a separable phrasal verb, said between the verb and its particle: a pronoun or a
short noun phrase ("that bit", "the last part", "the stretch near the cup"), never a clause."""

# (pattern, axis or None for "claims the words, means nothing", side, weak)
_LEXICON: list[tuple[str, str | None, int, bool]] = [
    # feeding: the verbs of loading the spoon, before "up" is claimed as a height ("load the spoon up
    # more"); not fixed, so "don't fill the spoon so much" is negated
    (r"(?:fill|load|pile|heap|pack)(?:s|ed|ing)?\s+(?:up\s+)?(?:(?:the|her|his|their|your|that|each|every|a)\s+)?"
     r"(?:spoon\w*|fork\w*|bites?)(?:\s+(?:up|high|higher|fuller))?|(?:pile|heap|load)(?:s|ed|ing)?\s+(?:it|them)\s+(?:up|high|higher)", BITE, +1, False),
    # a height word whose object is the bite is its size: "increase the portion size", "raise the bite size",
    # "cut the portions" (before "raise" and "cut" are heights)
    (rf"(?:{_UP_WORDS})\s+(?:the\s+|her\s+|his\s+)?(?:{_PORTION})(?:\s+sizes?)?(?:\s+up)?", BITE, +1, False),
    (rf"(?:{_DOWN_WORDS})\s+(?:the\s+|her\s+|his\s+)?(?:{_PORTION})(?:\s+sizes?)?(?:\s+down)?", BITE, -1, False),
    # the particle of a speed verb with its object between: "speed that bit up", "slow the last part
    # down", "speed the stretch near the cup up" (its "up" moved the path UP as well); "slow up" is slower
    (rf"(?:speed|hurry|quicken|liven|pep|rev|perk)(?:s|ed|ing|ped|ping|ved|ving)?\s+{_PARTICLE_OBJECT}\s+up",
     SPEED, +1, False),
    (rf"(?:slow|calm)(?:s|ed|ing)?\s+{_PARTICLE_OBJECT}\s+down|slow(?:s|ed|ing)?\s+(?:{_PARTICLE_OBJECT}\s+)?up", SPEED, -1, False),
    # phrases that would otherwise be misread
    (r"(?<!\bthe\s)(?<!\bits\s)(?<!\byour\s)(?<!\bthis\s)(?<!\bthat\s)(?<!\bmy\s)(?<!\ba\s)(?<!\bthe\sbit\s)"
     r"speed(?:s|ing)?\s+(?:through|past|along|on\s+by)(?=\s+(?:there|here|it|them|the|that|this|near|by|past|around)\b)|"
     r"(?:speed(?:s|ing)?|sped)\s+(?:it\s+|things\s+|that\s+|this\s+|(?:that|this|the)\s+(?:bit|part|section|stretch|bit\s+there)\s+)?up|hurry\s+up|pick\s+up\s+(?:the\s+)?(?:pace|speed|tempo)|"
     r"pick\s+(?:the\s+)?(?:pace|speed|tempo)\s+up|step\s+on\s+it|"
     # the particle of a verb whose object is the speed says which way: "crank up the speed"
     r"(?!keep\b|keeps\b|keeping\b)\w+\s+up\s+the\s+(?:speed|pace|tempo)|(?:speed|pace|tempo)\s+up|(?<!the\s)(?<!its\s)(?<!your\s)(?<!this\s)(?<!that\s)(?<!overall\s)(?<!tool\s)(?<!arm\s)(?<!travel\s)(?<!traverse\s)(?<!motion\s)(?<!movement\s)(?<!approach\s)(?<!joint\s)(?<!robot\s)(?<!feed\s)speed(?=\s+(?:past|by|through|along|around)\s+(?:the|a|an|that|this|it|my|your)\b)",
     SPEED, +1, False),
    (r"(?:top|full|maximum|max)\s+speed(?:\s+ahead)?|flat\s+out", SPEED, +1, False),
    (r"\w+\s+down\s+the\s+(?:speed|pace|tempo)|(?:speed|pace|tempo)\s+down", SPEED, -1, False),
    # the speed as the object of a height word says the speed's way, not the arm's: "raise the
    # speed", "drop the pace", "bring the speed down", "a lower pace", "the speed should drop", "the pace has to
    # come down" (safety11: come / get / go back as the verb too)
    (rf"(?:{_UP_WORDS})\s+{_SPEED_NOUN}|\w+\s+{_SPEED_NOUN}\s+(?:(?:right|way|all\s+the\s+way)\s+)?up\b|{_SPEED_NOUN}\s+{_MAY}(?:{_UP_WORDS}|(?:go|come|get)\s+(?:back\s+)?up)",
     SPEED, +1, False),
    (rf"(?:{_DOWN_WORDS})\s+{_SPEED_NOUN}|\w+\s+{_SPEED_NOUN}\s+(?:(?:right|way|all\s+the\s+way)\s+)?down\b|{_SPEED_NOUN}\s+{_MAY}(?:{_DOWN_WORDS}|(?:go|come|get)\s+(?:back\s+)?down)",
     SPEED, -1, False),
    # and of the room kept from a thing: "raise the clearance from the cup", "drop the gap"
    (rf"(?:{_UP_WORDS})\s+{_ROOM_NOUN}", DISTANCE, +1, False),
    (rf"(?:{_DOWN_WORDS})\s+{_ROOM_NOUN}", DISTANCE, -1, False),
    # the passive, after the quantity or after an "it" that points back at it (`_MADE_MORE`)
    (_made(_ROOM_NOUN, _MADE_MORE), DISTANCE, +1, False),
    (_made(_ROOM_NOUN, _MADE_LESS), DISTANCE, -1, False),
    (_made(_SPEED_NOUN, _MADE_MORE), SPEED, +1, False),
    (_made(_SPEED_NOUN, _MADE_LESS), SPEED, -1, False),
    (r"slow(?:s|ed|ing)?\s+(?:it\s+|things\s+|everything\s+|(?:the|your|its)\s+(?:whole\s+thing|arm|robot|motion|movement|"
     r"run|path|thing|pace|speed|approach)\s+|(?:the\s+)?(?:whole|entire)\s+(?:thing|motion|movement|run)\s+|"
     # a place as the object: "slow this part down" (its "down" moved the path down too)
     r"(?:that|this|the)\s+(?:bit|part|section|stretch|corner)(?:\s+there)?\s+)?"
     r"(?:right\s+|way\s+|all\s+the\s+way\s+)?down|"
     # (round 16, the tuning files: "ease it right down" went RIGHT and DOWN as well)
     r"(?:calm|tone|wind|settle|cool)\s+(?:it\s+|things\s+)?(?:right|way|all\s+the\s+way)\s+down|calm\s+down|"
     r"ease\s+(?:it\s+)?(?:right|way|all\s+the\s+way)\s+down(?!\s+(?:to|onto|into|on|over|towards?)\b)|eas(?:e|es|ed|ing)\s+(?:right\s+)?(?:off|up)(?:\s+(?:on\s+)?the\s+speed)?|take\s+(?:it\s+slow|your\s+time)|"
     # phrasal verbs of calming whose particle is no direction
     r"let\s+up|lighten\s+up|settle\s+down|simmer\s+down|wind\s+(?:it\s+)?down|cool\s+(?:it\s+)?down|chill\s+out", SPEED, -1, False),
    (r"hold\s+up(?=\s*(?:[,.!;:-]|$))", None, 0, False),
    # a launch cheered with a laugh, not asked: "lift off! haha", "we have lift-off" ("lift off!" alone is up)
    (r"(?:we\s+have\s+)?(?:lift|blast)[\s-]?off(?=\s*[!,.]*\s*(?:haha\w*|lol|ha(?:\s+ha)*|woo+|yay|wow)\b)|"
     r"we\s+have\s+(?:lift|blast)[\s-]?off", None, 0, False),
    # "at" after a verb of looking is where the eyes go, not a distance: "take a look at the bowl"
    (r"(?:look|stare|glance|peek|peep|gaze|glare|squint)(?:s|ed|ing)?\s+(?:\w+ly\s+)?at", None, 0, False),
    # fixed pairs whose direction words name no way: "slowly but surely" (steadily), "high and low"
    # (everywhere), "up and running", "sooner or later", "far and wide", "by and large"
    (r"slow(?:ly)?\s+but\s+sure(?:ly)?|high\s+and\s+(?:low|dry|mighty)|far\s+and\s+(?:wide|near)|near\s+and\s+far|"
     r"up\s+and\s+(?:running|about|coming|at\s+(?:it|them|'em))|ups\s+and\s+downs|fast\s+(?:asleep|and\s+loose)|"
     r"down\s+and\s+out|by\s+and\s+large|sooner\s+or\s+later|back\s+to\s+front|inside\s+out|"
     # round 16 (the tuning files): a boat secured, "made fast and tied up, now go further from the foghorn" (went
     # FASTER and UP); a motion named by its gerund as the subject of a speed complaint, "lifting over the bowl is
     # too fast, slower there" (went UP)
     r"made\s+fast\b|tied\s+up\b|"
     # round 17 (val17): "fast" as "quickly becoming", "you are fast becoming my favourite machine" (went SLOWER)
     r"fast\s+(?:becoming|turning\s+into|approaching|running\s+out|disappearing|friends)\b|"
     r"^(?:the\s+)?[a-z]+ing\s+(?:[a-z]+\s+){0,4}?(?=(?:is|was|feels|seems|gets|'s)\s+(?:(?:way|far|much|a\s+bit|a\s+little|"
     r"so|just|still)\s+)*too\s+(?:fast|quick|slow|rushed|hasty|speedy|sluggish)\b)", None, 0, False),
    # "creep it back", "creep it closer": a verb of moving a little, not of speed
    (r"creep(?=\s+(?:it|them|the\s+\w+)\s+(?:back|forward|up|down|left|right|over|in|out|along|closer|nearer|further|"
     r"farther|away|towards?|a\s+(?:bit|little|touch|tad))\b)", None, 0, False),
    # "bring it back right", "bring it back across to the left", "back over to the right": a return, not depth
    # (round 19, set 19: or with its amount between, "too far, back 1 cm to the right" also went BACK)
    (r"back(?=\s+(?:(?:by\s+)?\d+(?:[.,]\d+)?\s*(?:cm|mm|m|in|inch(?:es)?|centimet(?:re|er)s?|millimet(?:re|er)s?)\s+)?"
     r"(?:(?:across|over|round|around)\s+)?(?:(?:to|towards?)\s+(?:the\s+)?)?(?:right|left)\b)", None, 0, False),
    # "it's creeping too far to the right", "it creeps over to the left": a verb of drifting, not of speed
    (r"creep(?:s|ing)?(?=\s+(?:(?:too|so|way|a\s+bit|a\s+little|further|farther|much|ever|slowly|gradually)\s+)*(?:far\s+)?"
     r"(?:(?:over|across|out|off)\s+)?(?:(?:to|towards?|into)\s+(?:the\s+|her\s+|his\s+|my\s+|your\s+|their\s+)?)?"
     r"(?:left|right|up|down|forwards?|backwards?|closer|nearer|lower|higher|sideways)\b)", None, 0, False),
    # a return to an earlier state, not a way: "then back to where it was", "put it back how it was"
    (r"back\s+(?:to\s+)?(?:where|how)\s+(?:it|you|we|things|they)\s+(?:was|were|started|began|used\s+to\s+be)|"
     r"back\s+(?:to\s+)?the\s+way\s+(?:it|things)\s+(?:was|were)|back\s+as\s+(?:it\s+was|before)|"
     r"back\s+to\s+(?:the\s+|its\s+)?(?:start|beginning|original|previous|old|initial|first|earlier)\b"
     r"(?:\s+(?:one|path|version|position|spot|place|setting|route|state|way))?", None, 0, False),
    # "right," opening a line as a word of discourse: "right, I'm off for lunch", "alright then, let's see"
    # (before a request with direction words of its own the matcher asks: `speech_acts.strip_opener`)
    (r"^(?:right|alright|all\s+right)(?:\s+then)?(?=\s*[,.!]+\s*(?:i|i'?m|i'?ll|i'?ve|i'?d|we|we'?re|we'?ll|let'?s|so|now|"
     r"that'?s|ok|okay|well|what|where|how|who|when|why|you|it'?s|this|there|thanks|cheers|good|great|next|he|he'?s|she|she'?s|"
     r"they|they'?re|my|our|his|her|their)\b)",
     None, 0, False),
    # near and far that are no place: "in the near future", "far out, ...", "so far so good", "by far"
    # "a down-to-earth request" describes (but "bring it down to earth" is lower)
    (r"down-to-earth|(?:(?<=\ba\s)|(?<=\bso\s)|(?<=\bvery\s)|(?<=\bquite\s)|(?<=\breally\s)|(?<=\bmore\s)|(?<=\bis\s)|"
     r"(?<='s\s)|^)down\s+to\s+earth(?=\s+[a-z]+(?:\s*[:,]|\s+(?:but|and)\b))|back\s+in\s+a\s+(?:sec|second|minute|moment|bit|jiffy|mo|tick|while)|"
     rf"(?:left|up)\s+(?:up\s+)?to\s+(?:me|you|us|him|her|them)\b(?!\s+{_OWNED})|"
     r"(?<=\bnowhere\s)near|far(?=\s+from\s+(?:\w+\s+)?\w+\s+enough\b)|(?:in\s+the\s+)?near\s+(?:future|term)|^far\s+out\b|far\s+out(?=\s*[,!.])|so\s+far(?=\s*(?:,|so\s+good|it'?s\b|things\b))|"
     r"by\s+far|thus\s+far|as\s+far\s+as\s+(?:i|we|you|anyone)\b|far\s+and\s+away|"
     r"far\s+from\s+(?:it|perfect|ideal|good|great|done|over|finished|bad|obvious|the\s+(?:worst|best))\b|"
     # "far" as a degree: "far too much food", "far more", "far bigger" (the word after it says which way)
     r"far(?=\s+(?:too|more|less|fewer|better|worse|bigger|smaller|larger|quicker|faster|slower|higher|lower|closer|nearer)\b)"
     r"(?!\s+(?:too\s+)?(?:much|more|less)\s+(?:distance|room|space|clearance|gap|berth)\b)",
     None, 0, False),
    # "far" before a side word is how far that way, no distance to a thing: "it goes too far left for my desk,
    # shift it over" asked (a distance to the desk lamp, the only object, was read too)
    (r"far(?=\s+(?:to\s+the\s+)?(?:left|right|forwards?|backwards?|back|up|down|ahead)\b)", None, 0, False),
    # the robot's own base is behind the path: away from it is forward, towards it back
    (r"(?:(?:further|farther)\s+(?:away\s+|out\s+)?from|away\s+from|out\s+from)\s+(?:the\s+)?(?:robot(?:'s)?\s+|arm'?s\s+)?(?:base|robot)\b",
     DEPTH, +1, False),
    (r"(?:towards?|(?:closer|nearer)(?:\s+in)?(?:\s+(?:to|towards?))?|(?:close|near)(?:\s+to)?|hug(?:s|ged|ging)?|"
     r"in\s+(?:closer\s+|nearer\s+)?(?:to|towards?)|back\s+towards?)\s+"
     r"(?:the\s+)?(?:robot(?:'s)?\s+|arm'?s\s+)?(?:base|robot)\b",
     DEPTH, -1, False),  # "hold up, ..." is "wait a second", no height
    # "back" with the thing it is back from is a distance, not a shift towards the base: "stay back
    # a little from the jug"; before "far" or "away" it only leads in to them ("hangs back too far
    # from her mouth": "too far" is the way, and "too" still flips it)
    (r"back(?:ing)?\s+(?:off|away)|(?:well\s+)?back\s+from|back(?=\s+(?:(?:a\s+(?:bit|little|tad|touch|lot)|slightly|further|"
     r"farther|well)\s+){1,2}from\b)", DISTANCE, +1, False),
    (r"back(?=\s+(?:(?:too|so|way|far|much|that|this|very|quite|rather|a\s+(?:bit|little|tad|touch|lot))\s+){0,3}(?:far|away)\b)|"
     # holding back is restraint, not a way ("don't hold back, go faster" shifted forward)
     r"(?:hold|holds|holding|held)\s+back", None, 0, False),
    # "back" as a return before a height word, not depth: "ok now back down a little" after going up,
    # "come back down a bit", "bring it back up 1 cm" (each also moved the path back); "back up" on
    # its own stays a move back (reversing), as the tuning data reads it
    # (round 20, val20: "back closer to it" returns nearer, no move back: "too much, 1 cm back closer to it" also went BACK)
    (r"back(?=\s+(?:closer|nearer)\b)|back(?=\s+down\b)|(?:it|them|come|comes|came|coming|go|goes|went|going|bring|get|move|put|take|raise|lift|"
     r"nudge|ease|float|drift|inch)\s+back(?=\s+up\b)", None, 0, False),
    (r"back(?:ing)?\s+up", DEPTH, -1, False),
    # ("right" = all the way before a word of nearness, which is left to be read: "bring it right up to her
    # mouth" is closer to the mouth; the place words below it swallows whole)
    # (round 16: "ease it right down to the table" went RIGHT as well)
    (r"right(?=\s+(?:(?:up|down)\s+(?:to|close|against|in|into|next|by|beside|near|on|onto|at|over|under|alongside)|into|onto)\b)|"
     # (round 18: not "the right" before a time or "there", a side: "more to the right now" was "right now", at once)
     r"(?<!\bthe\s)right\s+(?:now|away|there|here)|"
     # round 20 (val20): a person sat all the way back ("he's sitting right back in the chair, bring the spoon closer"
     # also went RIGHT and BACK)
     r"(?:(?<=\bsitting\s)|(?<=\bsat\s)|(?<=\bsits\s)|(?<=\bleaning\s)|(?<=\bleant\s)|(?<=\bleaned\s)|(?<=\bleans\s)|(?<=\blying\s)|(?<=\blay\s)|(?<=\bslumped\s)|(?<=\breclining\s)|(?<=\breclined\s))right(?=\s+back\b)|"
     r"right\s+(?:next\s+to|against|beside|alongside|by|above|over|before|after|past|through|across|"
     r"along|around|under|in\s+front|on\s+top|at|"
     # "right" = directly, before a place word: "right in my face", "right behind the cup", "right out over"
     r"in(?=\s+(?:the|my|your|his|her|our|their|its|front|between|there|here)\b)|inside|behind|below|beneath|underneath|"
     r"out(?=\s+(?:over|of|past|by|near|in|on|at|to|into|onto|beyond)\b)|off\s+(?:the|my|its)|close\s+to|near\s+(?:the|my|it)|"
     r"between|within)|all\s+right|that's\s+right|"
     # round 21 (val21): a judgement of how near the motion is to what is wanted ("söp, that is nearly right, just a
     # bit further from the cup" also went RIGHT; "almost right, a bit higher" too)
     r"(?:nearly|almost|just\s+about|not\s+quite|very\s+nearly|pretty\s+much|more\s+or\s+less)\s+right"
     r"(?=\s*(?:[,.!;]|$|\s+(?:now|but|though|just|except|apart|already)\b))|"
     # fixed expressions with a direction word in them that ask for no motion
     # (round 22, val22: "it's right as rain" went LEFT, a bingo caller's "eyes down" DOWN)
     r"you(?:'re|\s+are)\s+right|what'?s\s+up|right\s+as\s+rain|eyes\s+down|"
     # round 16 (set 16, after its measurement): Cajun "you right" (agreeing; it went RIGHT), a call's "might drop"
     # (it went DOWN), where the speaker is and how it feels there ("uff da, it's cold up here" went DOWN)
     r"you\s+right(?=\s*(?:[,.;!?]|$))|(?:i|we|they|he|she)\s+(?:usually\s+|always\s+|often\s+|sometimes\s+)?"
     r"fast(?:s|ed|ing)?\s+(?:on|during|for|every|in|till|until|before|today|tomorrow|this)\b|(?:might|may|could|'ll|will|gonna|going\s+to)\s+drop(?:\s+(?:out|off))?(?=\s*(?:[,.;!?]|$))|"
     r"(?:cold|hot|warm|chilly|freezing|boiling|quiet|noisy|loud|dark|bright|busy|windy|lovely|nice|grim|lonely)\s+"
     r"(?:up|down|out|back)\s+(?:here|there)\b|"
     # "right" = correct before a noun of judgement: "the right idea", "right call", "on the right track"
     r"right\s+(?:idea|ideas|call|choice|decision|answer|approach|pick|track|amount|move|thing|stuff|result|spot|"
     r"place|kind|sort|time|moment|balance|way\s+(?:to|of)|direction,|height|speed|pace|distance|level|position|tempo|"
     r"gap|clearance|angle|amount)|"
     # a phone's charge: "2% left. closer to mouth" (set 17, after its measurement: it asked "how much?")
     r"\d+\s*%\s*(?:left|remaining)\b|"
     # "right" = very before nearness: "it's right close", "right next to the cup" (set 17: also went LEFT)
     r"right(?=\s+(?:close|closer|near|nearer|next\s+to|by|beside|up\s+against|against|on\s+top\s+of|over|above|under|"
     r"underneath|below|in\s+front\s+of|behind|alongside|at)\b)|"
     # "right" = correctly after doing: "i hope i'm doing it right" (round 17: it asked for a way right)
     r"(?:doing|do|did|done|does|get|got|getting|gets|have|has|had)\s+(?:it|this|that|things|everything)\s+right"
     r"(?=\s*(?:$|[,.!?;]|and\b|but\b|so\b|now\b|then\b|though\b|this\s+time\b|for\s+once\b))|"
     # "right" = correct after a degree word: "not quite right", "exactly right", "just right, thanks"
     r"(?:quite|exactly|just|dead|about|spot\s+on|all)\s+right(?!\s+(?:of|side|hand|a\s+(?:bit|little|tad|touch)|more|slightly|now|"
     r"up|next|by|over|past|around|there|here|please|away|back|so|then|and|this|that)\b)|"
     # idioms with a direction word that ask for no motion: "behind schedule", "sit back and watch",
     # "keep up the good work", "things are looking up", "the bottom line", "it's high time"
     r"(?:(?:fallen|falling|fell|fall|slipped|slipping|slip|dropped|got|getting|run|running)\s+(?:way\s+|well\s+|a\s+bit\s+|so\s+)?"
     r"back\s+)?(?:behind|ahead\s+of)\s+(?:schedule|time|the\s+curve|the\s+game|the\s+(?:timetable|schedule|clock))|sit\s+back|back\s+to\s+(?:square\s+one|it|work|business|the\s+(?:task|job|plan|point)|normal)\b(?!\s+(?:the|a|an|my|your)\s)|"
     r"keep\s+up\s+the\s+(?:good\s+)?work|keep\s+up\s+(?:the|this|that|your|its)\s+(?:speed|pace|tempo|rhythm)|"
     # round 15 (set 15, tuning): "down the line it's too fast", "it's going left, right and centre too fast"
     r"down\s+the\s+line\b(?!\s+(?:of|to|towards?)\b)|left,?\s+right\s+and\s+cent(?:re|er)|"
     r"circle\s+back(?=\s*(?:[.,;:!?]|$|on\b|to\b|later\b))|"
     # round 17 (set 16, tuning): what remains, "the streaks are left over" (refused for an absent "streaks", once LEFT)
     r"(?:is|are|was|were|'s|'re|got|get|gets|be)\s+left\s+over\b(?!\s+(?:the|a|an|there|here)\b)|"
     # round 17 (val17): where the speaker works, "down the chimney is my job" (went DOWN)
     r"(?:up|down|over|under|behind|back\s+of)\s+(?:the|a|an)\s+[a-z]+(?=\s+(?:is|was|'s)\s+(?:my|our|his|her|their)\s+"
     r"(?:job|work|trade|department|patch|end|side\s+of\s+things))|"
     # round 16 (val16): a topic put off, "we'll come back to that after the break" (went BACK)
     r"(?:come|get|circle)\s+back\s+to\s+(?:that|this)\b(?!\s+(?:object|side|spot|place|point|position)\b)|"
     # round 15: "keep up the speed but go lower" (the speed kept, not raised), "the down side is it's too slow"
     r"(?:the\s+|a\s+|one\s+)?(?:down|up)[\s-]?side\b(?=\s+(?:is|was|of|being|here)\b)|step\s+up\s+(?:your|my|our|the)\s+game|(?:a|one)\s+step\s+up|"
     r"(?:looking|look|looks)\s+up(?!\s+(?:at|to|there|here|higher|more)\b)|bottom\s+line|back\s+on\s+track|"
     r"(?:'ll\s+be|will\s+be|be|'m|am)\s+down\s+(?:in|soon|shortly|later)|high\s+time|"
     # "that's backwards, I wanted closer": the last change was the wrong way, not a way to go
     r"(?:that'?s|that\s+is|this\s+is|it'?s|you'?ve\s+got\s+it|you\s+got\s+it|you\s+did\s+it|you\s+went)\s+"
     r"(?:all\s+|completely\s+|totally\s+|just\s+)?(?:backwards?|back\s+to\s+front)(?=\s*(?:[,.;:!?]|$))|"
     # "at least", "at most", "at once": no place ("keep at least 6 inches off the jug" read "at" as closer)
     r"at\s+(?:least|most|once|first|last|all|times)\b|"
     # "I'll back you up": support, not a way to go
     r"back(?:s|ed|ing)?\s+(?:you|me|him|her|them|us)\s+up|got\s+(?:your|my|his|her|their)\s+back|"
     # "I'll be right with you": soon, not a side; "great work, keep it up": go on as you are
     r"(?:'ll\s+be|will\s+be|be|'m|am)\s+right\s+(?:with|back|there|over|out|along|behind)\b|"
     r"(?:great|good|nice|well\s+done|brilliant|awesome|perfect|lovely|excellent)\b[^.?]*?\bkeep\s+(?:it|that|this)\s+up"
     r"(?=\s*(?:[!.,]|$|(?:thanks|cheers|mate)\b))|"
     # or with the praise after it: "keep it up, it's going great", "keep that up, nice work"
     r"keep\s+(?:it|that|this)\s+up(?=\s*[,.!]+\s*(?:it'?s\s+(?:going|looking)\s+(?:great|good|well|nicely)|you'?re\s+doing\s+(?:great|well|"
     r"fine)|(?:great|good|nice)\s+(?:work|job|going|stuff)|well\s+done|looking\s+(?:good|great)|brilliant|perfect|lovely|awesome)\b)|"
     # ("right up to her mouth" is a place: "her" owns what follows)
     rf"up\s+to\s+(?:you|me|them|him|her|us|date|scratch|par)\b(?!\s+{_OWNED})|"
     # scope9: a time so far and a last moment, no way to go: "up until now it was fine", "up till recently", "up to now",
     # "we're down to the wire"
     r"up\s+(?:un)?til+\s+(?=(?:now|recently|lately|today|yesterday|this|last|the\s+last)\b)|up\s+to\s+now\b|"
     r"down\s+to\s+the\s+(?:wire|last|final)\b|"
     # a direction verb used as a noun, said to be something: "the sink is in the way", "sinks are full"
     # (scope9: or with its way and place before what is said of it: "the swoop down to the bowl is too steep and fast"
     # went DOWN; "the climb up to the jug feels slow")
     r"(?:the|that|this|its)\s+(?:swoop|dive|plunge|drop|dip|descent|climb|rise|lift|ascent|approach|run)\s+(?:down|up)\s+"
     r"(?:to|into|towards?|onto|over|from)\s+(?:the|that|this|its|her|his)\s+(?:[a-z]+\s+){1,2}?"
     r"(?=(?:is|was|are|looks|seems|feels|gets)\b)|"
     r"(?:the|a|an|my|your|our|this|that|their)\s+(?:sink|drop|dip|rise|fall|climb|crash|bump|sag|descent|ascent)s?\s+"
     r"(?=(?:is|was|are|were|looks?|seems?|has|have|gets?|keeps?|sits?|stands?|feels?)\b)|"
     r"(?:sinks|drops|dips|rises|falls|climbs|crashes)\s+(?=(?:are|were)\b)|upper\s+hand|"
     # or opening a clause with no article: "lift is broken in our building", "drop was fine"
     r"(?:^|(?<=[,;.!?]\s))(?:lift|sink|drop|dip|rise|fall|climb)\s+(?=(?:is|was|has|had|looks|seems)\s+(?!(?:too|so|way|a\s+bit|"
     r"not|much|far|still|really|quite|pretty)\b))|"
     # "left" as the past of "leave": "left it running overnight", "I left them on"
     r"left(?=\s+(?:it|them|him|her|me|us)(?!')\b)|look(?:s|ed|ing)?\s+forward\s+to|"
     # ... with the room it leaves: "it's left a lot of space by the cup" (went RIGHT, and further)
     r"left(?=\s+(?:(?:a\s+lot|lots|loads|plenty|tons|heaps|bags)\s+of\s+|(?:so|too|that|this)\s+much\s+|"
     r"(?:a|an|some|the|such\s+a)\s+(?:(?:huge|big|massive|wide|large|generous|lot\s+of|bit\s+of|little)\s+){0,2}|more\s+|less\s+|no\s+)?"
     r"(?:room|space|gap|margin|clearance|berth|distance|buffer)\b)|"
     # ... with a subject or a thing left ("I left the room for a sec", "someone left the door open", "we left
     # early", "any food left?"): a side never has a subject, and "left the room" is no way to say "go left"
     # ("left the tiniest bit", "left the same again", "left the width of a finger" stay a side)
     r"(?:i|we|they|he|she|someone|somebody|everyone|everybody|nobody|who|had|has)\s+left\b|"
     r"left(?=\s+(?:the|my|your|his|her|our|their|this|that)\s+(?!(?:side|edge|hand|corner|end|half|part|way|bit|"
     r"one|lane|wall|rim|same|whole|full|width|length|distance|amount|size|[a-z]+est|"
     # ("further left that would be perfect": "that" opens a clause of its own, no thing left)
     r"would|will|could|should|might|may|is|was|works|seems|looks|feels|sounds|be|'d)s?\b)[a-z]+)|left(?=\s+(?:over|behind|alone|early|home|work|school|town|for\s+(?:work|home|"
     r"lunch|a\s+(?:sec|second|minute|moment|bit|while)))\b)|(?:what's|whats|nothing|anything|something|none|"
     r"any\s+(?:food|time|water|coffee|tea|milk|soup|room\s+on\s+the\s+plate))\s+left(?=\s*(?:$|[?.!,]|\s+(?:to|in|on|of|over)\b))|"
     # speed as the software's, not the arm's: "that was slow to load", "quick to respond"
     r"(?:slow|quick|fast|rapid|speedy|sluggish)\s+to\s+(?:load|start\s+up|boot|respond|react|reply|answer|open|launch|"
     r"update|connect|install|refresh|render|appear|show\s+up|come\s+up|download|upload|sync|print|save|type)\b|"
     # running slow or late with no subject: the speaker's day or the arm's state, never a request for slower
     r"(?:^|(?<=[,;.!?]\s))(?:just\s+|still\s+)?running\s+(?:(?:a\s+)?(?:bit|little|tad)\s+|really\s+|so\s+)?(?:slow|late|behind)|"
     r"com(?:e|es|ing)\s+up\s+(?=(?:on|soon|next|in|shortly|later|ahead|now)\b)|"
     # "forward" as sending: "forward this email", "forward the link"
     # (a thing one sends, named: an open "forward a <word>" also ate "forward a hair", "forward a notch")
     r"forward(?:s|ed|ing)?\s+(?:(?:this|that|the|my|your|an?|me|us|them|him|her|his|our|their)\s+)?(?:\w+\s+)?"
     r"(?:e-?mails?|messages?|links?|files?|notes?|mails?|texts?|documents?|docs?|pdfs?|photos?|pictures?|videos?|"
     r"invites?|invitations?|requests?|reports?|results?|details|info|logs?|screenshots?|recordings?|calls?|addresses|"
     r"address|numbers?|emails?|letters?|memos?|slides?|decks?|tickets?|contacts?)\b|"
     r"forward(?:s|ed|ing)?\s+(?:it|this|that|them)\s+(?:on\s+)?to\s+(?:me|him|her|us|them|you)\b|"
     # a height word in other senses: "up for it", "drop me a line", "turn up the music"
     r"up\s+for\s+(?:it|that|this|a|an|the|some)|drop\s+(?:me|us|him|her|them)\s+a|"
     r"turn(?:s|ed|ing)?\s+(?:up|down)\s+(?:the\s+)?(?!(?:speed|pace|tempo|height|path|arm)\b)[a-z]+|"
     # when it gets to a thing says where, not which way: "slow down before you reach the cup"
     r"(?:before|until|till|as|when|once|by\s+the\s+time)\s+(?:you|it|we|the\s+arm)?\s*(?:reach|get\s+to|approach|come\s+to|"
     r"arrive\s+at|get\s+near|get\s+close\s+to|near)(?:es|s|ing|ed)?|"
     # the amount it has now, kept: "keep it this close to the cup", "stay that high"
     r"(?:keep|stay|leave|hold|remain)(?:s|ing)?\s+(?:it\s+)?(?:at\s+)?(?:this|that|the\s+same)\s+(?:close|far|high|low|fast|"
     r"slow|near|quick|distance|height|speed|level|pace|way)(?:\s+(?:to|from|of|away\s+from))?|"
     # an equative names a target, not a way: "as high as the cup", "as slow as before" (but "as fast
     # as you can" is the most of that way, and "twice as fast" a factor, read with the amounts)
     r"(?<!twice\s)(?<!half\s)(?<!times\s)(?:just\s+)?as\s+(?:high|low|fast|slow|quick|close|far|near|left|right|much)\s+"
     r"(?:\w+\s+){0,4}?as\s+(?!(?:possible|you\s+can|it\s+can|we\s+can|you\s+could|it\s+could|can\s+be|is\s+safe|"
     r"safely|ever|humanly)\b)|"
     # round 15: what is written down, with its object ("sorry, i was just jotting a number down" went DOWN)
     r"(?:write|writes|writing|wrote|written|jot|jots|jotting|jotted|note|notes|noting|noted|scribbl\w*|copy|copying|copied)\s+"
     r"(?:(?:it|that|this|something|some|a|an|the|those|these|my|your|his|her|them)\s+(?:\w+\s+)?)?down\b|"
     # the particle of a phrasal verb that is no motion: "wrap up", "set up", "shut down", "write it down"
     r"(?:wrap|wrapped|wrapping|give|gave|giving|set|setting|hang|hung|show|showed|mix|mixed|sum|summed|shut|warm|"
     r"warmed|boot|booted|power|powered|load|loaded|clean|cleaned|tidy|tidied|catch|caught|fire|fired|break|broke|write|"
     r"wrote|note|noted|jot|jotted|make|made|own|owned|fess|mess|messed|pack|packed|packing|tear|tore|screw|screwed|speak|"
     # (scope9: "ends up", "ended up" where it gets to now: "it always ends up way too close to the bowl" went DOWN)
     r"wake|woke|sit|stand|listen|grow|shut|calm\s+me|back\s+(?:me|us|him|her|them)|ends|ended|ending|winds|wound)\s+"
     r"(?:it\s+|that\s+|this\s+)?(?:up|down)"
     r"(?!\s+(?:a\s+(?:bit|little|tad|touch|notch)|higher|lower|more|further|slightly|some)\b)|"
     # a height word whose object is someone's thing: "lower your expectations", "raise your voice"
     r"(?:raise|lower|lift|drop|keep)\s+(?:your|my|his|her|our|their)\s+(?!(?:arm|gripper|hand|tool|path|speed|pace|"
     r"height|distance|clearance|motion)\b)[a-z]+|"
     # praise whose words are direction or speed words: "top job", "high marks", "quick thinking"
     r"top\s+(?:job|work|stuff|marks|notch|class|effort)|high\s+(?:marks|praise|five|standard)|"
     r"(?:quick|fast|rapid|slow)\s+(?:work|thinking|thinker|learner|learning|study|reflexes|reactions?|response|wit|"
     r"fix|job|draw|hands|mind)|(?:be|'ll\s+be|'m|am)\s+(?:right\s+)?back|quick\s+(?:question|one|note|thought|check)|"
     # a speed word as the adjective of a thing that is not the motion: "a fast reply", "what a slow day"
     r"(?:a|an|the|this|that|such\s+a|my|your|one)\s+(?:very\s+|really\s+|pretty\s+)?(?:slow|fast|quick|rapid|speedy)\s+"
     r"(?!(?:pace|speed|motion|movement|move|moves|rate|tempo|velocity|path|trajectory|run|pass|approach|sweep|swing|"
     r"bit|part|section|stretch|segment|portion|leg|stage|one|way|down|up|near|past|by|around|and|but|then|please|enough|"
     r"as|at|over|through|along|when|while|for|now|again|here|there|than)\b)[a-z]+|"
     # or of a stretch of time: "slow day today", "a quick week"
     r"(?:slow|fast|quick)\s+(?:day|days|week|weeks|morning|afternoon|evening|night|year|month|weekend|season)|"
     # direction words in their other senses: "left" = remaining or gone,
     # "back" = the body or again, the volume's "up"/"down"
     r"(?:i|we|they|he|she|you|nothing|something|anything|everything|none|what'?s|who'?s|is\s+there\s+any(?:thing)?|"
     r"(?:not|how)\s+much|(?:still\s+)?(?:have|has|had))\s+left|"
     r"(?:my|his|her|our|their)\s+back|back\s+to\s+you|" + ORDERED_BACK + r"back\s+then" + _NO_ORDER_AFTER + r"|back\s+in\s+the\s+day|welcome\s+back|"
     r"right\s+on\b(?!\s+(?:the|top|it|course))|lift\s+(?:your|my|our|his|her|their|the)\s+(?:spirits|mood)|"
     r"cheer\s+up|fast[\s-]+forward|"
     # feelings with a motion word in them: "it gives me the creeps", "on edge", "the jitters"
     r"(?:give|gives|gave|giving|get|gets|got)\s+(?:me|us|her|him|them)\s+the\s+(?:creeps|willies|jitters|shivers)|"
     r"on\s+edge|"
     # "a touch" is an amount ("a touch further from the jug"), not a contact
     r"a\s+(?:little\s+|tiny\s+|wee\s+)?touch(?!\s+(?:of\s+)?(?:the|a|an|that|this|it|my|your)\b)|"
     # "right" as "correct" after a verb of seeming: "that sounds right to me"
     r"(?:sounds?|looks?|seems?|feels?)\s+(?:about\s+|just\s+|exactly\s+|all\s+)?right(?!\s+(?:next|up|by|over|above|against|beside|into|at|on|of)\b)|"
     # a place along a way: "down the hall there's coffee", "up the road", "round the back of the lab"
     r"(?:up|down)\s+the\s+(?:hall|hallway|corridor|street|road|stairs|staircase|lane|block|aisle|river|coast)\b|"
     # a direction word hyphenated into another word: "left-overs", "back-up", "up-to-date"
     r"(?:left|right|up|down|back|top|low|high|fast|slow|quick|higher|lower|upper|further|closer|faster|slower)-"
     r"(?!(?:hand(?:ed)?|wards?|most|side)\b)[a-z]+|"
     # the speaker's own state: "i'm low on coffee", "we're down to the last minute", "i'm fed up",
     # "i'm behind on emails" (but "we're too close to the cup" is the motion: "too" is not allowed here)
     r"(?:i'?m|i\s+am|i\s+was|i\s+feel|i\s+felt|we'?re|we\s+are|we\s+were)\s+(?:(?:so|really|a\s+bit|kind\s+of|pretty|quite|"
     r"getting|running|feeling|all|just|way|far|that)\s+)*(?:fed\s+up|(?:up|down|low|high|short|behind|ahead|back)(?=\s+(?:on|to|in|for|"
     r"about|with|at|of)\b))|"
     # a label before a colon: "quick hack: go a bit to the right"
     r"^(?:quick|fast|slow)\s+[a-z]+(?=\s*:)|"
     r"turn\s+(?:the\s+|it\s+)?(?:music|volume|sound|heat|heating|tv|radio|lights?|temperature|ac)\s+(?:up|down)",
     None, 0, False),
    # (round 16, val16: "keep well off the pole saw" asked: a degree word before "off")
    (r"(?:keep|stay|go)\s+(?:it\s+)?(?:nice\s+and\s+|well\s+|right\s+|way\s+|further\s+|farther\s+)?(?:off|clear)(?!\s+of\s+\w+ing\b)|"
     # ("move her off it": the arm called "her", taken off the thing)
     r"(?:move|get|take|pull|ease|back)\s+(?:it|her|him)\s+off(?=\s+(?:it|them|the|that|this|its)\b)|"
     # asks11: "hold off the cup" (Scots "haud aff"), with the thing after it ("hold off on that" is a wait)
     r"hold\s+(?:it\s+)?off(?=\s+(?:the|that|this|it|them|its)\b(?!\s+(?:change|edit|order|request|idea|plan)\b))|steer\s+clear(?!\s+of\s+\w+ing\b)|give\s+\w+(?:\s+\w+){0,2}?\s+(?:a\s+(?:little|bit|lot)\s+)?(?:more\s+|some\s+|plenty\s+of\s+|a\s+(?:wide\s+|wider\s+)?)?(?:room|space|berth)", DISTANCE, +1, False),
    (r"(?:drag\w*|skim\w*)\s+(?:along\s+|on\s+|across\s+|against\s+|over\s+)?" + _SURFACE,
     VERTICAL, -1, False),
    (r"at\s+arm'?s\s+length|(?:the\s+)?(?:other|opposite)\s+way\s+from|miles?\s+(?:away\s+)?from|a\s+mile\s+(?:away\s+)?from|(?:a\s+mile|miles)\s+off(?=\s+(?:the|that|this|its|my|your)\s)|miles\s+away|(?:keeps?|kept|keeping)\s+(?:its|(?:way\s+|far\s+)?too\s+much|so\s+much|a\s+lot\s+of|such\s+a)\s+distance", DISTANCE, +1, False),
    # the support surface means vertical
    (rf"(?:(?:further|farther)\s+(?:away\s+)?from|away\s+from)\s+{_SURFACE}|"
     rf"clear(?:s|ing)?\s+(?:of\s+)?{_SURFACE}\s+(?:by\s+(?:more|a\s+(?:bigger|wider|larger)|extra)|better|more|higher|with\s+more)",
     VERTICAL, +1, False),
    (rf"(?:(?:closer|close|near|nearer)(?:\s+to)?|towards?|hug(?:s|ging)?|down\s+to)\s+{_SURFACE}", VERTICAL, -1, False),
    # "over the table", "on the table" mostly say where ("skim lower over the table"): weak, so
    # they count only when nothing stronger speaks for height
    (rf"(?:above|over|off)\s+{_SURFACE}", VERTICAL, +1, True),
    (rf"(?:along|onto|on|to)\s+{_SURFACE}", VERTICAL, -1, True),
    # distance, as phrases (the room's place after it is where the room is, not a nearness: "more gap next
    # to the apple", "extra clearance near the jug" disagreed with themselves: `_ROOM_WHERE`)
    (r"(?:(?:more|bigger|larger|greater|wider|increase(?:d)?(?:\s+the)?|keep\s+(?:your|a|some|the)|keep(?=\s+(?:distance|space)\b))\s+(?:extra\s+)?"
     r"(?:breathing\s+|elbow\s+|wiggle\s+|head\s+|personal\s+)?(?:distance|room|space|gap|clearance|berth|daylight|leeway|buffer)|"
     # room with its modifiers, given to a thing: "some more breathing room", "a little extra elbow room"
     r"(?:some|a\s+bit\s+of|a\s+little|a\s+touch\s+of|plenty\s+of|lots\s+of|a\s+lot\s+of)\s+(?:more\s+|extra\s+)?"
     r"(?:breathing\s+|elbow\s+|wiggle\s+|head\s+)?(?:room|space|clearance|berth|daylight|leeway|buffer)|"
     r"(?:extra|added|additional)\s+(?:breathing\s+|elbow\s+|wiggle\s+)?(?:room|space|clearance|distance|daylight|leeway|buffer)|"
     r"(?:breathing|elbow|wiggle)\s+room|"
     r"(?:a|some)\s+(?:good|safe|fair|decent|healthy|respectful|bigger|larger|polite|courteous|sensible|comfortable|"
     r"reasonable|proper|respectable)\s+distance|"
     r"(?:make|leave|allow|give)\s+(?:some|more|a\s+bit\s+(?:of|more)|plenty\s+of)\s+(?:room|space|distance|clearance|daylight|leeway|buffer)|"
     # "make room for the cup", "the long way round the apple", "out of the bowl's way",
     # "put some distance between it and the cup"
     r"(?:make|leave)\s+(?:room|space)\s+for(?!\s+(?:the|that|this|it|them|her|him|my|your)\b)|(?:the\s+)?long\s+way\s+(?:round|around)|"
     rf"(?:make|leave)\s+(?:room|space)\s+for){_ROOM_WHERE}|"
     r"out\s+of\s+(?:the\s+)?[a-z]+(?:\s+[a-z]+)?'s\s+way|out\s+of\s+(?:its|their|his|her)\s+way|"
     r"(?:put|get|keep|leave)\s+(?:some\s+|more\s+|a\s+bit\s+of\s+|a\s+little\s+|a\s+lot\s+of\s+)?(?:distance|space|room|daylight)\s+(?:between|from)",
     DISTANCE, +1, False),
    (r"(?:less|smaller|shorter|decrease(?:d)?(?:\s+the)?|reduce(?:d)?(?:\s+the)?)\s+(?:distance|room|space|gap|clearance)"
     rf"{_ROOM_WHERE}", DISTANCE, -1, False),
    # closeness as friendship: "get cozier with the board", "cosy up to the apple", "snug with the bowl" (before
    # "up to", which claimed "cosy up to it" as a bare place, so "it" was not read as the thing named before)
    (r"(?:cos|coz)(?:y|ier|ied|ies|ying)(?:\s+up)?(?:\s+(?:to|with))?|snug(?:gle|gles|gled|gling|ger|gly)?(?:\s+up)?(?:\s+(?:to|with))?|"
     r"cuddl(?:e|es|ed|ing)(?:\s+up)?(?:\s+to)?|(?:friendl(?:y|ier)|chumm(?:y|ier)|intimate|cosier)\s+with|"
     r"tighten\s+(?:it|that|this|things|the\s+(?:path|turn|curve|gap))?\s*up|tuck\s+(?:it\s+|that\s+)?in", DISTANCE, -1, False),
    # safety10: "right up in his mouth", "all the way up into her face": as close as can be, a place reached (a description
    # frame flips it: "it gets right up in his mouth, too much" went DOWN, its "up" read as the height)
    (r"(?:(?<=\bright\s)|(?:all\s+the\s+way|straight|smack|bang)\s+)up\s+(?:in|into|against|in\s+front\s+of|inside|on)(?=\s+(?:the|that|this|his|her|"
     r"their|my|your|its)\b)", DISTANCE, -1, False),
    # scope10: its twin, the room let out ("loosen up round the cup, too tight"): "loosen the grip" is the gripper's
    (r"loosen\s+(?:it|that|this|things|the\s+(?:path|turn|curve|gap))?\s*up(?!\s+(?:(?:the|your|its|that)\s+)?(?:grip|gripper|hand|"
     r"fingers|claw|jaws|hold)\b)", DISTANCE, +1, False),
    (r"next\s+to|up\s+to|get\s+to|come\s+to|go\s+by|on\s+top\s+of|cut(?:s|ting)?\s+(?:the\s+)?corners?\s+(?:at|by|near|round|around)",
     DISTANCE, -1, False),
    # height, speed, as phrases
    (r"(?:more|increase(?:\s+the)?|greater)\s+(?:height|altitude|elevation)", VERTICAL, +1, False),
    (r"(?:less|reduce(?:\s+the)?|decrease(?:\s+the)?|lower\s+the)\s+(?:height|altitude|elevation)", VERTICAL, -1, False),
    (r"(?:more|increase(?:\s+the)?)\s+(?:speed|pace|velocity)", SPEED, +1, False),
    (r"(?:less|reduce(?:\s+the)?|decrease(?:\s+the)?|lower\s+the)\s+(?:speed|pace|velocity)", SPEED, -1, False),
    # round 18 (val18): the change as a noun, "in" or "of" the measure ("I would kindly request a reduction in speed"
    # asked: no direction word), or the measure before it ("a speed reduction")
    (rf"(?:reduction|decrease|drop|cut|lowering|slowdown|slowing)\s+(?:in|of)\s+(?:the\s+)?{SPEED_NOUN}|"
     rf"{SPEED_NOUN}\s+(?:reduction|decrease|cut|drop)", SPEED, -1, False),
    (rf"(?:increase|rise|boost|bump|step\s+up)\s+(?:in|of)\s+(?:the\s+)?{SPEED_NOUN}|{SPEED_NOUN}\s+(?:increase|boost|bump)",
     SPEED, +1, False),
    (r"(?:reduction|decrease|drop|lowering)\s+(?:in|of)\s+(?:the\s+)?(?:height|altitude|elevation)|"
     r"(?:height|altitude|elevation)\s+(?:reduction|decrease|drop)", VERTICAL, -1, False),
    (r"(?:increase|rise|boost|gain)\s+(?:in|of)\s+(?:the\s+)?(?:height|altitude|elevation)|"
     r"(?:height|altitude|elevation)\s+(?:increase|boost|gain)", VERTICAL, +1, False),
    # said of the motion ("it's up in the clouds", "it zips past the cup") these are the
    # problem, so a description frame flips them; said as a request they are the wish
    (r"up\s+in\s+the\s+(?:clouds|air|sky)|sky\s*high", VERTICAL, +1, False),
    # near the high places: "it's floating up near the ceiling" (described: too high), "take it up towards the roof"
    (rf"(?:up\s+)?(?:in|into|near|by|at|against|to|towards?|halfway\s+to|(?:close|closer|nearer)\s+to)\s+{_HIGH_PLACE}",
     VERTICAL, +1, False),
    # a height said as further above or below ("could it hover a touch further above everything"): not a distance
    (r"(?:further|farther|higher|more|well|way)\s+(?:up\s+)?above", VERTICAL, +1, False),
    (r"(?:further|farther|lower|more|well|way)\s+(?:down\s+)?(?:below|beneath|under(?:neath)?)(?!\s+(?:the\s+)?(?:speed|limit))",
     VERTICAL, -1, False),
    (r"zip(?:s|ped|ping)?(?:\s+(?:through|along|past|by))?|whizz?(?:es|ed|ing)?", SPEED, +1, False),
    (r"(?:at\s+)?warp\s+speed|like\s+the\s+clappers|(?:at\s+)?full\s+(?:tilt|pelt)|hell\s+for\s+leather|like\s+greased\s+lightning|"
     r"lightning[\s-]+(?:fast|quick|speed)|rocket(?:s|ed|ing)?(?:\s+(?:past|by|through|along))?", SPEED, +1, False),
    (r"glacial(?:ly)?(?:\s+pace)?|at\s+a\s+crawl|like\s+a\s+sloth", SPEED, -1, False),
    # verbs of fast motion along a path: "it tears past the bowl", "it barrels by the cup" (before
    # "past" and "by" are claimed as places)
    (r"(?:tear(?:s|ing)?|tore|barrel(?:s|ed|led|ing|ling)?|hurtl(?:e|es|ed|ing)|shoot(?:s|ing)?|shot|dash(?:es|ed|ing)?|"
     r"dart(?:s|ed|ing)?|charg(?:e|es|ed|ing)|blast(?:s|ed|ing)?|whip(?:s|ped|ping)?|bolt(?:s|ed|ing)?|career(?:s|ed|ing)|"
     r"rush(?:es)?|buzz(?:es|ed|ing)?|whoosh(?:es|ed|ing)?|streak(?:s|ed|ing)?|careen(?:s|ed|ing)?|zoom(?:s|ed|ing)?|"
     r"fl(?:y|ies|ew|ying)|speeding|sped|bomb(?:s|ed|ing)?)\s+(?:right\s+)?(?:past|by|through|around|along|over|near)", SPEED, +1, False),
    # scope9: a thing let breathe is given room ("let the apple breathe a bit", "let the jug breathe")
    (r"\blet\s+(?:the|that|this|my|your|his|her|our)\s+(?:[a-z]+\s+){1,2}?breathe\b", DISTANCE, +1, False),
    # a thing said to need room: "the bowl could use some breathing room", "the apple wants its space"
    (r"(?:needs?|wants?|could\s+(?:use|do\s+with)|deserves?|would\s+like|likes?|craves?)\s+(?:its|their|some|more|a\s+bit\s+(?:of|more)|"
     r"a\s+little\s+(?:more)?|a\s+lot\s+more|much\s+more|extra|plenty\s+of)?\s*(?:own\s+)?(?:breathing\s+)?(?:room|space|clearance|berth)",
     DISTANCE, +1, False),
    # losing or gaining height or speed: "it could stand to lose some height", "gain some speed"
    (r"(?:los(?:e|es|ing)|lost|shed(?:s|ding)?)\s+(?:some|a\s+bit\s+of|a\s+little|a\s+touch\s+of|a\s+lot\s+of|more)?\s*"
     r"(?:height|altitude|elevation)", VERTICAL, -1, False),
    (r"(?:gain(?:s|ed|ing)?|add(?:s|ing)?|put\s+on)\s+(?:some|a\s+bit\s+of|a\s+little|a\s+touch\s+of|a\s+lot\s+of|more)?\s*"
     r"(?:height|altitude|elevation)", VERTICAL, +1, False),
    (r"(?:los(?:e|es|ing)|lost|shed(?:s|ding)?)\s+(?:some|a\s+bit\s+of|a\s+little|a\s+touch\s+of|a\s+lot\s+of|more)?\s*"
     r"(?:speed|pace|tempo|momentum)", SPEED, -1, False),
    # (round 22, set 22 after its measurement: a recipe's "fold in a little speed", and "add a little speed", asked
    # "which way?" alone; beside "lower gently" the part was dropped without a word)
    (r"(?:gain(?:s|ed|ing)?|build(?:s|ing)?|gather(?:s|ing)?|pick(?:s|ing)?\s+up|add(?:s|ed|ing)?|"
     r"(?:fold|mix|blend|whisk)(?:s|es|ed|ing)?\s+in|inject(?:s|ed|ing)?|throw\s+in)\s+"
     r"(?:some|a\s+bit\s+of|a\s+little(?:\s+bit\s+of)?|a\s+touch\s+of|a\s+dash\s+of|a\s+pinch\s+of|a\s+lot\s+of|more)?\s*"
     r"(?:extra\s+)?(?:speed|pace|tempo|momentum|steam)\b(?!\s+(?:limit|bump|cap)s?\b)", SPEED, +1, False),
    (r"(?:take|knock|shave|trim)(?:s|ed|ing)?\s+(?:some|a\s+bit|a\s+little|a\s+touch|a\s+lot)(?:\s+of)?\s+(?:the\s+)?"
     r"(?:speed|pace|tempo|momentum)\s+off\b", SPEED, -1, False),
    (r"lesser\s+(?:speed|pace|tempo)", SPEED, -1, False),
    # learners' forms of the speed words: "not so fastly", "more slowlier"
    (r"fastly|fastlier|quicklier", SPEED, +1, False),
    (r"slowlier|slowlily", SPEED, -1, False),
    # climbing and height said as a thing to get: "climb a bit", "get some altitude"
    (r"climb(?:s|ed|ing)?|(?:get|gain|grab|find|take\s+on)\s+(?:some|a\s+bit\s+of|a\s+little|more|a\s+touch\s+of)\s+(?:altitude|height|elevation)",
     VERTICAL, +1, False),
    # words of force are words of speed: "less aggressive near the bowl", "it's a bit violent", "softer near
    # the jug" (read as closer), "calmer please", "a more relaxed pace"
    (r"aggressive(?:ly)?|violent(?:ly)?|forceful(?:ly)?|harsh(?:ly|er)?|abrupt(?:ly)?|frenetic(?:ally)?|brutal(?:ly)?", SPEED, +1, False),
    (r"soft(?:er|ly)|more\s+softly|calm(?:er|ly)|(?:more\s+)?relaxed|mellow(?:er)?|tender(?:ly)?|delicately", SPEED, -1, False),
    # closeness as a phrase: "don't get so up close and personal with the cup" (its "up" was a height)
    (r"up\s+close(?:\s+and\s+personal)?|close\s+and\s+personal", DISTANCE, -1, False),
    # slowness and speed as likenesses: "moving like it's underwater", "go like the wind" (a description
    # frame flips them, as for the single words)
    (r"underwater|under\s+water|(?:through|in)\s+(?:treacle|mud|honey|glue|syrup|tar)", SPEED, -1, False),
    (r"like\s+the\s+wind|like\s+lightning", SPEED, +1, False),
    # loftiness is height, and room given without naming the thing ("bowl -- give space")
    (r"loft(?:y|ier|ily)", VERTICAL, +1, False),
    # a distance called safer or kinder is a larger one: "keep a safer distance from the downspout", "a more
    # comfortable distance from the apple", "a healthier gap" (negated or "too much" it is closer)
    (r"(?:safer|safe|comfortable|comfier|healthier|healthy|respectful|sensible|decent|proper|generous|roomier|"
     r"(?:more|extra)\s+(?:comfortable|respectful|sensible|generous|cautious|careful))\s+(?:distance|gap|margin|buffer|berth|cushion|clearance)",
     DISTANCE, +1, False),
    (r"give\s+(?:it\s+)?(?:more|some|extra|plenty\s+of|a\s+bit\s+(?:of|more))?\s*(?:space|room|clearance)", DISTANCE, +1, False),
    # separable phrasal verbs: the object between verb and particle ("back it off from the cup" went
    # back, "pep things up" and "rev it up" went up, "ease it off near the bowl" went closer)
    # (round 19's feeding sweep: the tool too, "back the spoon off from her mouth" went BACK)
    (r"back(?:s|ed|ing)?\s+(?:it|things|that|this|the\s+(?:arm|spoon|fork|tool|gripper|robot))\s+(?:off|away)", DISTANCE, +1,
     False),
    (r"(?:liven|pep|rev|perk|jazz|buck|juice)(?:s|ed|ped|ving|ving|ing)?\s+(?:it|things|that|this|the\s+\w+)?\s*up", SPEED, +1, False),
    (r"eas(?:e|es|ed|ing)\s+(?:it|things|that|this|the\s+(?:arm|spoon|fork|tool|gripper|robot))\s+off", SPEED, -1, False),
    # speed adjectives the single words lack: "less hasty", "it's so frantic", "a bit poky", "too lethargic"
    (r"hast(?:y|ily|ier)|frantic(?:ally)?|hectic|frenzied|manic", SPEED, +1, False),
    (r"pok(?:e)?y|pokier|plod(?:s|ding|ded)?|lethargic(?:ally)?|lazy|lazily|unhurried|ponderous(?:ly)?", SPEED, -1, False),
    # the particle of a verb of intensity, not of motion: "tone that down", "liven it up", "pep things
    # up", "dial this back". What it turns up or down is not said (the swing? the speed?), so the
    # particle names no axis and the matcher asks. Only verbs of moving a thing keep the particle
    # as a direction ("move it up", "bring that down", "push it back"); calming and speed verbs
    # ("slow it down", "calm down") and phrases ("tighten it up") are read before this.
    (_UNSAID_CHANGE, None, 0, False),
    # verbs of moving slowly, like "dawdle": said of the motion they are the problem ("it loiters near the
    # jug", "it tiptoes around the cup"), negated the wish ("no need to tiptoe", "quit dithering")
    # (before a place they say where it stays, not how fast: "could it not hang about so far to the right?" and "it
    # lingers too far from my mouth" named a speed beside the place, and asked)
    (r"(?:linger(?:s|ed|ing)?|loiter(?:s|ed|ing)?|tiptoe(?:s|d|ing)?|dill?y-?dall(?:y|ies|ied|ying)|dither(?:s|ed|ing)?|"
     r"ambl(?:e|es|ed|ing)|mosey(?:s|ed|ing)?|saunter(?:s|ed|ing)?|stroll(?:s|ed|ing)?|tarr(?:ies|ied|ying)|lollygag\w*|"
     r"pok(?:e|es|ing)\s+along|(?:potter|putter)(?:s|ed|ing)?\s+(?:along|about|around)|sleepwalk(?:s|ed|ing)?|slow-?pokes?|slow-?coach(?:es)?|"
     # (hanging around for a moment is a pause asked for: no speed)
     r"(?:hang(?:s|ing)?|hung)\s+(?:around|about)(?![^,.;!?]*\bfor\s+(?:a|one|two|a\s+few|\d+)\s+(?:bit|moment|second|sec|secs|"
     r"seconds|while|minute|minutes|tick|beat|mo)\b)|tak(?:e|es|ing)\s+its\s+(?:sweet\s+)?time|took\s+its\s+(?:sweet\s+)?time)"
     r"(?!\s+(?:(?:a\s+bit|a\s+little|way|much|far|so|too|rather|right|out|over|about|around)\s+)*(?:far|high|low|"
     r"away|up|down|above|left|right|under|below|behind|in\s+front|to\s+the\s+(?:left|right))\b|"
     r"\s+(?:(?:a\s+bit|way|much|far)\s+)?(?:too|so)\s+(?:close|near)\b)",
     SPEED, -1, False),
    # single words
    (r"up(?:wards?)?|higher|high|raise[sd]?|raising|rise[sn]?|rising|rose|lift(?:s|ed|ing)?|top|upper|elevate[sd]?|elevating|ascend(?:s|ing)?|taller|"
     # "tall" of the motion, judged: "it's sitting too tall", "not tall enough" ("the tower is tall" is a thing's)
     r"(?:(?<=\btoo\s)|(?<=\bso\s)|(?<=\bbit\s)|(?<=\bquite\s)|(?<=\bpretty\s)|(?<=\brather\s)|(?<=\boverly\s)|"
     r"(?<=\bsitting\s)|(?<=\bsits\s)|(?<=\briding\s)|(?<=\brides\s))tall|tall(?=\s+enough\b)", VERTICAL, +1, False),
    (r"down(?:wards?)?|lower(?:s|ed|ing)?|low|bottom|descend(?:s|ing)?|drop(?:s|ped|ping)?|dip(?:s|ped|ping)?|sink(?:s|ing)?|sag(?:s|ged|ging)?|duck(?:s|ing)?(?:\s+under)?", VERTICAL, -1, False),
    (r"right(?:wards?)?|righter|starboard", LATERAL, +1, False),
    (r"left(?:wards?)?|lefter|port", LATERAL, -1, False),
    (r"forwards?|front|(?<!\brace\s)(?<!\bracing\s)(?<!\braces\s)(?<!\brushes\s)(?<!\brushed\s)(?<!\brushing\s)(?<!\brush\s)ahead|advance[sd]?|onwards?",
     DEPTH, +1, False),
    (r"back(?:wards?)?|behind|rear|retreat(?:s|ing)?", DEPTH, -1, False),
    (r"further|farther|away|fend(?:s|ed|ing)?\s+off|avoid(?:s|ed|ing)?(?!\s+(?:\w+ing|the\s+(?:left|right|top|bottom|front|back))\b)|clear(?!\s+of\s+\w+ing\b)|distant|far|apart|wide(?:r|ly)?", DISTANCE, +1, False),
    (r"closer|close(?:ly)?|near(?:er|by)?|towards?|approach(?:es|ed|ing)?|hug(?:s|ging)?|crowded|crowd(?:s|ing)?(?=\s+(?:the|it|that|this|them|its|my|your|his|her|in|around|round|up|out)\b)|beside|touch(?:es|ing)?|brush(?:es|ing)?|reach(?:es|ing)?|tight(?:er|ly)?|against", DISTANCE, -1, False),
    (r"to|at|by|past", DISTANCE, -1, True),
    (r"around", DISTANCE, +1, True),  # "go around the cup"; but "tighter around the box" is closer
    (r"faster|fast|quick(?:er|ly)?|hurry|hurried|rush(?:es|ed|ing)?(?:\s+ahead)?|rapid(?:ly)?|swift(?:ly)?|speedier|quicken|accelerate|"
     # (round 15: "it's racing ahead of the room" also went FORWARD)
     r"rac(?:e|es|ing)(?:\s+ahead)?|zoom(?:s|ing)?|flying(?!\s+(?:\w+\s+){0,2}(?:high|higher|low|lower|close|closer|near|far|over|above|under|left|right)\b)|zipp(?:y|ier)|zoom(?:y|ier)|speedy|urgen(?:cy|t|tly)|haste|snapp(?:y|ier)|brisk(?:ly|er)?|nippy|nippier|peppier|sprint(?:s|ed|ing)?|scurr(?:y|ies|ied|ying)|scamper(?:s|ed|ing)?|fl(?:y|ies|ying|ew)\s+(?:past|by|through|around|along)", SPEED, +1, False),
    (r"slower|slow(?:ly|ing)?|gentl[ey]|gentler|carefully|sluggish(?:ly)?|dawdl\w*|leisurely|decelerate|crawl(?:s|ing)?|creep(?:s|ing)?", SPEED, -1, False),
    (r"big(?=\s+(?:bites?|spoon(?:ful)?s?|portions?|mouthfuls?|scoops?|helpings?)\b)|(?<=too\s)(?:big|large)\b|bigger|larger|deeper|heap(?:ing|ed)?|fuller|generous|more\s+(?:food|of\s+it)|(?<=too\s)much\s+(?:food|of\s+it)|"
     # a quantity of food where it goes ("a bit more on the spoon", "more per spoonful")
     rf"(?:more|(?<=too\s)much)\s+(?:(?:food|of\s+it|please)\s+)?(?:{_ON_THE_SPOON})|"
     # the lead, probe 10: "scoop less" asked scoop less / more / slower ("scoop less food" is the template)
     r"scoop(?:s|ing)?\s+(?:up\s+)?(?:(?:a\s+)?(?:bit|little|lot|tad|touch)\s+)?more\b", BITE, +1, False),
    (r"(?<=too\s)small\b|small(?=\s+(?:bites?|spoon(?:ful)?s?|portions?|mouthfuls?|scoops?|helpings?)\b)|smaller|shallower|fewer|lighter|tin(?:y|ier)(?!\s+(?:bit|little|touch|amount|notch|tad|fraction|smidge|hair|step)\b)|skimp\w*|less\s+(?:food|of\s+it|full)|"
     rf"less\s+(?:(?:food|of\s+it|please)\s+)?(?:{_ON_THE_SPOON})|"
     r"scoop(?:s|ing)?\s+(?:up\s+)?(?:(?:a\s+)?(?:bit|little|lot|tad|touch)\s+)?less\b",
     BITE, -1, False),
]
_ARM_IS = (r"(?:(?:it|this|that|the\s+(?:arm|robot|thing|machine|spoon))(?:'s|\s+is|\s+was|\s+'s\s+been|\s+has\s+been|\s+is\s+being|"
           r"'s\s+being|\s+being)|(?<![\w'])(?:being|what|such))")
_PICTURES: list[tuple[str, str | None, int]] = [
    # asks11: the arm pictured as a slow or a fast one ("what a dawdler", "it's a right slowpoke", "such a speed demon"):
    # the name judges its manner, the other way is wanted (the agent noun read as the speed itself went SLOWER); a person
    # so named ("she's a slowcoach") is no subject here (`_ARM_IS`)
    (rf"{_ARM_IS}\s+(?:an?\s+)?(?:(?:right|real|proper|total|complete|bit\s+of\s+an?|such\s+an?)\s+)?(?:old\s+)?"
     r"(?:dawdlers?|slow\s*coach(?:es)?|slow\s*pokes?|plodders?|laggards?|stragglers?|sluggards?|slugabeds?)\b", SPEED, +1),
    (rf"{_ARM_IS}\s+(?:an?\s+)?(?:(?:right|real|proper|total|complete|bit\s+of\s+an?|such\s+an?)\s+)?"
     r"(?:speed\s*(?:demon|freak|merchant)s?|boy\s+racers?|road\s*runners?|hooligans?|tearaways?|racing\s+drivers?)\b", SPEED, -1),
    # a picture of closeness said of what the arm does to a thing ("it's tailgating the bowl", "its giving the apple a
    # cuddle", "stop smothering the cup"): too close, whether said or stopped (the forms of a report only: "give the
    # apple a cuddle", an order, is no such picture)
    (r"tail[\s-]*gat(?:es|ed|ing)|on\s+(?:the\s+[a-z]+(?:'s)?|its|their)\s+tail|smother(?:s|ed|ing)|nuzzl(?:es|ed|ing)|"
     r"(?:giving|gives|gave|given)\s+(?:the\s+[a-z]+(?:\s+[a-z]+)?|it|them|that|this)\s+(?:a\s+)?(?:(?:big|little|wee|proper|real|right)\s+)?"
     r"(?:cuddles?|hugs?|kiss(?:es)?|squeezes?|smooch(?:es)?|snogs?|pecks?|nuzzles?|snuggles?)", DISTANCE, +1),
]
_IDIOMS[:0] = _PICTURES
# asks11: the particle of a verb of arriving before a judged height ("the spoon is coming up too low for him" asked,
# its "up" and "too low" disagreeing): the height judged says the way, the particle none
_IDIOMS[:0] = [(r"(?:com(?:e|es|ing)|came|go(?:es|ing)?|went|head(?:s|ing)?|swing(?:s|ing)?|swung|mov(?:e|es|ing)|sweep(?:s|ing)?|"
                r"swoop(?:s|ing)?)\s+(?:up|down|in)(?=\s+(?:(?:way|far|much|a\s+bit|a\s+little|slightly|just)\s+)?(?:too|so|really|"
                r"very|quite|pretty|rather|awfully)\s+(?:high|low)\b)", None, 0)]
# everyday speed talk (`speed_talk`, one data file): claimed before every other word, so an idiom's words are
# no height, object or distance ("the cycle time needs to come down", "ease off the throttle", "I'm afraid of it")
_IDIOMS[:0] = [(p, SPEED if side else None, side) for p, side in speed_idioms()]
_COMPARED: list[tuple[str, str | None, int, bool]] = [
    (_OTHER_TOPIC, None, 0, False),  # safety9: claimed before the speed talk ("i'm so slow at typing")
    # "pick it up a bit": the pace or the height, the words cannot tell (no grasp: a grasp has no "a bit"); claimed
    # with no way, so a speed complaint beside it says the way ("sluggish, pick it up a bit") or it asks. (The lead,
    # review of the merges: safety9 parts 2-5 had dropped it with scope9's grasp exclusion, and the two merged kept
    # neither: "pick things up a tad" went UP and "it's crawling, can you pick it up a bit" was refused as a grasp.)
    (r"pick(?:s|ed|ing)?\s+(?:it|things|this|that)\s+up(?=\s+(?:a\s+(?:bit|little|tad|touch|smidge)|some|slightly)\b)",
     None, 0, False),
    # safety9: "behind the cup" is a place by a thing, not the way back: "move behind the bowl" is a new place (no
    # feature), "behind the cup, slower" where (both moved BACK); claimed with no way, so the line asks
    (r"(?:(?:right|just|directly|straight)\s+)?behind(?=\s+(?:the|that|this|her|his|their|your|my)\s+[a-z])", None, 0, False),
    # safety9: a cry of warning with a side word ("behind! you're way too close to the stock pot" also moved BACK)
    (r"(?:^|(?<=[,;:.!?]\s))(?:(?:look|watch)\s+out[,\s]+)?behind(?:\s+(?:you|u))?(?=\s*!)|(?:look|watch)\s+out\s+behind",
     None, 0, False),
    # safety9: "far" as the degree of a comparison ("far more space than it needs"): no distance
    (r"far(?=\s+(?:more|less|bigger|wider|larger|smaller|greater)\b)", None, 0, False),
    # safety9: a height verb saying how it comes too close is the manner of the approach, and the "too close" is
    # the complaint: "it's dipping too close to the bowl" (it went UP and kept the distance), "rising too close to
    # the lamp"; the verb is claimed, the distance read ("dips too near the apple" may be "too much near": a height)
    (r"(?:dip|dips|dipping|dipped|drop|drops|dropping|dropped|swoop|swoops|swooping|swooped|dive|dives|diving|dived|"
     r"sink|sinks|sinking|sag|sags|sagging|sagged|descend|descends|descending|rise|rises|rising|rose|climb|climbs|"
     r"climbing|climbed|lift|lifts|lifting|lifted)(?:\s+(?:down|up|in))?(?=\s+(?:(?:way|far|much|a\s+bit|a\s+little|a\s+tad|"
     r"just|really|so|slightly)\s+)?too\s+(?:close|closely)\b)", None, 0, False),
    # safety8: "creeping up on the bowl", "sneaks up on the cup": coming close, not up (not fixed: "stop creeping
    # up on the bowl" is further; it went DOWN)
    (r"(?:creep|sneak|steal|stalk|edg)(?:s|es|ed|ing|ping|t)?\s+up\s+on(?=\s+(?:the|that|this|it|them|her|him)\b)", DISTANCE, -1, False),
    # safety8: said to be more or less of a slow or a hasty manner, the comparison is the way: "make it more
    # sluggish" is slower, "less sluggish" faster (the fixed complaint idiom read "sluggish" as faster alone).
    # Not fixed: a description flips them ("it's more sluggish than before" is faster), and the amount reader
    # reads "20% more leisurely" by them (`intensity._lexicon_way`)
    (r"(?<!\bit's\s)(?<!\bit\sis\s)(?<!\bit\swas\s)(?<!\bit\sgets\s)(?<!\bit\sseems\s)(?<!\bit\sfeels\s)(?<!\bit\slooks\s)"
     r"(?<![%\d]\s)(?<![%\d])(?<!\bcent\s)more\s+(?:sluggish|leisurely|unhurried|relaxed|sedate|lazy|sleepy|languid|laid[\s-]+back|poky|stately|measured)",
     SPEED, -1, False),
    (r"(?<![%\d]\s)(?<![%\d])(?<!\bcent\s)less\s+(?:sluggish|sleepy|lazy|poky|sedate|languid|leisurely|laid[\s-]+back|plodding|slow\s*-?\s*moving)", SPEED, +1, False),
    (r"(?<!\bit's\s)(?<!\bit\sis\s)(?<!\bit\swas\s)(?<!\bit\sgets\s)(?<!\bit\sseems\s)(?<!\bit\sfeels\s)(?<!\bit\slooks\s)"
     r"(?<![%\d]\s)(?<![%\d])(?<!\bcent\s)more\s+(?:rushed|hasty|hurried|frantic|urgent|frenetic|brisk|sprightly|zippy|snappy|nippy|lively|energetic)", SPEED, +1, False),
    (r"(?<![%\d]\s)(?<![%\d])(?<!\bcent\s)less\s+(?:rushed|hasty|hurried|frantic|frenetic|manic|jumpy|twitchy|aggressive|rushy)", SPEED, -1, False),
]
"""Comparisons of a manner, read before the idioms (which would claim "sluggish" as a complaint)."""

_N_TALK = len(speed_idioms())
_N_COMPARED = len(_COMPARED)
_COMPILED = [(re.compile(rf"\b(?:{p})\b"), axis, side, weak, False) for p, axis, side, weak in _COMPARED] + [
    (re.compile(rf"\b(?:{p})\b"), axis, side, False, True) for p, axis, side in _IDIOMS] + [
    (re.compile(rf"\b(?:{p})\b"), axis, side, weak, False) for p, axis, side, weak in _LEXICON
]
"""(regex, axis, side, weak, fixed): idioms first, so they claim their words."""

STATE_ADJECTIVE = (r"(?:fast|quick|rapid|speedy|hasty|rushed|slow|sluggish|close|near|far|high|low|jerky|rough|shaky|"
                   r"sudden|abrupt|tight|wide|cramped|bumpy|fiddly)\b")
"""Plain adjectives of how the motion is (no comparatives, no "more"): after "but" and a degree
word they say what is wrong ("fine but a little fast"), where "but a bit more to the left" asks."""

_MOTION_SUBJECT = (r"(?:(?:the|its|your|this|that)\s+(?:(?:whole|entire|new|current|last)\s+)?"
                   # asks11: the arm with a word of feeling ("that wee arm is dawdling", "the stupid robot crawls")
                   r"(?:(?:wee|little|old|poor|stupid|silly|daft|dumb|lazy|bloody|damn|darn|flipping|blessed|blasted|big|"
                   r"robot|robotic|metal)\s+)?(?:arm|robot|motion|movement|"
                   r"path|trajectory|thing|gripper|tool|run|route|pass|approach|move|hand|spoon|end\s+effector|"
                   # the motion by the name of the job it does ("the whole cycle is a bit slow" went SLOWER)
                   r"cycle|routine|sequence|process|operation|program|programme|procedure|toolpath|feeding|pace)"
                   r"|everything|it\s+all)")
"""The arm or its motion as the subject of a description ("the whole path", "its approach",
"the end effector"): one list for both kinds of description frame in `_COMPLAINT`."""
_COMPLAINT = re.compile(
    rf"\b(?:it|this|that|{_MOTION_SUBJECT})\s+"
    r"(?:really\s+|still\s+|just\s+|always\s+|even\s+|again\s+|kind\s+of\s+|sort\s+of\s+|kinda\s+|sorta\s+|almost\s+|nearly\s+|"
    r"practically\s+|virtually\s+|basically\s+|\w+ly\s+)?"
    # (round 22, set 22 after its measurement: a hedged state, "it might be, just possibly, a shade close to the water
    # jug", went CLOSER; not "could be", a wish: "it could be a bit closer"; not before a participle, a request: "the
    # path might be moved a touch towards the right", scope_report12)
    r"(?:(?:might|may)(?:\s+well)?\s+be(?:\s*,\s*(?:just\s+)?(?:possibly|perhaps|maybe|arguably|conceivably)\s*,\s*)?"
    r"(?!\s+(?:[a-z]+ed|brought|taken|put|kept|given|made|set|sent|driven|shown)\b)|"
    r"is|was|seems|seemed|feels|felt|looks|looked|gets|got|keeps|kept|stays|stayed|sits|sat|goes|went|moves|moved|"
    r"comes|came|swings|swung|drifts|drifted|hangs|hung|flies|flew|zooms|zoomed|dawdles|dawdled|creeps|crept|crawls|"
    r"crawled|plods|plodded|races|raced|rushes|rushed|drags|dragged|scrapes|scraped|hugs|hugged|sags|sagged|dips|dipped|passes|"
    r"passed|runs|ran|heads|headed|veers|veered|zips|zipped|whizzes|whizzed|shoots|shot|speeds|sped|hurtles|"
    r"hurtled|darts|darted|dashes|dashed|tears|tore|barrels|barrelled|barreled|rockets|rocketed|blasts|blasted|bolts|bolted|"
    r"whips|whipped|careers|careered|overshoots|overshot|strays|strayed|wanders|wandered|leans|leaned|charges|charged|sinks|sank|drops|dropped|falls|fell|"
    r"rises|rose|climbs|climbed|floats|floated|soars|soared|skims|skimmed|touches|touched|brushes|brushed|"
    r"approaches|approached|nears|neared|avoids|avoided|"
    # round 23 (val23): the copula dropped as in a chat, "this thing moving slow like Bay Street traffic, faster
    # please" (it asked: "slow" read as an order against "faster"); only before a plain degree of speed
    r"(?:moving|going|running|travelling|traveling)(?=\s+(?:(?:so|too|really|way|real|very|awful|awfully)\s+)?"
    r"(?:slow|fast|quick|slowly|quickly)\b))\b"
    # any other regular verb, third person or past, right after the subject at a clause's start:
    # the list above cannot hold every way to say what it does ("it swerves out to the left")
    rf"|(?:^|[,;:.!?]\s*|\b(?:and|but|so)\s+)(?:it|{_MOTION_SUBJECT})\s+"
    r"(?:really\s+|still\s+|just\s+|always\s+|kind\s+of\s+|sort\s+of\s+|kinda\s+|sorta\s+|\w+ly\s+)?"
    r"(?!(?:needs|wants|lacks|lacked|craves|requires|deserves|misses|has|does|towards|across|always|afterwards|sideways|backwards|forwards|upwards|downwards|"
    r"perhaps|needed|wanted|used|is|was|as|thus|plus|less|this|yes)\b)"
    # ("need" is no past tense: "it need go more up" in learners' English went DOWN)
    r"(?!need\b)[a-z]{2,}(?:s|ed)\b"
    # asks11: the same said in learners' English, the verb with no ending ("it travel far from apple", "it go very
    # close the cup"): what it does, when a plain degree follows (not "it go more far", a change asked for)
    r"|(?:^|[,;:.!?]\s*|\b(?:and|but|so)\s+)it\s+(?:always\s+|still\s+|just\s+|really\s+)?"
    r"(?:go|travel|move|pass|come|run|swing|fly|drive|hang|stay|get)(?=\s+(?:(?:too|so|very|really|very\s+much|much|always)\s+)?"
    r"(?:far|close|near|high|low|fast|slow|quick|quickly|slowly)\b(?!\s+more\b))"
    r"|\b(?:it|this|that)'s\b|\byou(?:'re|\s+are|\s+were)\b|\bbe\s+any\b"
    # "the spoon's veering off to her right": the motion's subject with "'s" before a verb in -ing (not a
    # possessive: "the spoon's handle")
    rf"|\b{_MOTION_SUBJECT}'s(?=\s+(?:\w+ly\s+)?[a-z]{{2,}}ing\b)"
    # "you keep drifting left" says what it does; "could you keep away from the cup" asks
    # (after a modal, "why don't", "please" or "if", "you keep" is a request or a condition)
    r"|(?<!could\s)(?<!can\s)(?<!would\s)(?<!will\s)(?<!won't\s)(?<!can't\s)(?<!couldn't\s)(?<!wouldn't\s)"
    r"(?<!don't\s)(?<!please\s)(?<!if\s)(?<!shall\s)(?<!should\s)(?<!might\s)\byou\s+keep\b"
    # "you" with a verb of straying or of seeming: what it does ("you drift right every time" went right)
    r"|(?:^|[,;:.!?]\s*|\b(?:and|but|so)\s+)you\s+(?:always\s+|still\s+|just\s+|really\s+|kind\s+of\s+|sort\s+of\s+)?"
    r"(?:seem(?:ed)?\s+to|tend\s+to|drift(?:ed)?|veer(?:ed)?|wander(?:ed)?|stray(?:ed)?|swerve[d]?|swung|hug(?:ged)?|"
    r"scrape[d]?|graze[d]?|clip(?:ped)?|overshoot|overshot|undershoot|undershot|sag(?:ged)?|dip(?:ped)?|lean(?:ed)?|"
    r"hover(?:ed)?|lag(?:ged)?|went|came|passed|ran|flew|zoomed|raced|rushed|crawled|crept|dragged|hung)\b"
    # "its" typed for "it's" ("its riding really low"), not the possessive ("its path")
    r"|\bits\s+(?=(?:too|so|way|really|very|quite|pretty|kinda|rather|still|just|always|far|much|a\s+bit|a\s+little|"
    r"[a-z]+ing)\b)"
    # "it's ok, but a bit slow", "fine but a little fast": after "but", a degree word and a plain adjective
    # say what is wrong with it (read as an order they went the wrong way); "but a bit slower" still asks
    r"|\bbut\s+(?=(?:(?:a\s+)?(?:bit|little|tad|touch)|a\s+little\s+bit|kinda|kind\s+of|sort\s+of|quite|rather|"
    rf"slightly|still|pretty|very|way|far|too|so)\s+(?:too\s+)?{STATE_ADJECTIVE}(?!\s+(?:down|up|it|things|off)\b))"
    # ... or with "though" after it: "not bad, a bit slow though"
    rf"|(?:^|(?<=[,;.!?]\s))(?=(?:(?:a\s+)?(?:bit|little|tad)|kinda|quite|rather|pretty|very|still)\s+{STATE_ADJECTIVE}"
    r"\s+though\b)"
    # the motion as a question's topic: "what's with it racing past the jug?", "is there a reason it's hugging
    # the jug?", "any reason the arm hugs the cup" (what follows is what it does, the problem)
    r"|\b(?:reason\s+(?:why\s+|that\s+)?|what'?s\s+(?:up\s+)?with\s+|what\s+is\s+(?:up\s+)?with\s+|what'?s\s+the\s+deal\s+with\s+)"
    r"(?:it|the\s+(?:arm|robot|motion|path|spoon))\b"
    # "why so close to the jug?": a complaint asked without a subject
    r"|\b(?:why|how\s+come)\s+(?:so|that|this|such\s+a)\b"
    # "why's it got to hug the bowl like that", "why does it have to hug it": a need asked why is no order
    # ... and "why must it rush past the cup", "why does it go so fast" (not "why doesn't it go faster": a suggestion)
    r"|\bwhy(?:'s|\s+(?:is|does|do|has|must|did|would|will|should))?\s+(?:it|the\s+(?:arm|robot|motion|path|spoon))\s+"
    r"(?:(?:got|have|has|need|needs)\s+to|always|keeps?|still|must)\b"
    r"|\bwhy(?:'s|\s+(?:is|does|do|has|must|did|would|will|should))\s+(?:it|the\s+(?:arm|robot|motion|path|spoon))\b"
    r"(?!\s+not\b)"
    # "so close to the jug it makes me nervous": a line that opens on "so" + a degree word complains
    # (read the other way it would be "go closer": no request opens on "so close")
    # (only where the line opens: after a comma "so" is "therefore": "the jug is full, so slow down near it")
    r"|^\s*so\b(?=\s+(?:close|near|fast|quick|slow|high|low|far)\b(?!\s+(?:down|up|it|things|off)\b))"
    # the speed or the height as the subject described ("honestly the speed is glacial" went slower),
    # and a copula with no subject in learners' English ("is very fast, please less" went faster)
    r"|\b(?:the|its|this|that)\s+(?:speed|pace|tempo|velocity|height|altitude)(?:\s+(?:is|was|seems|feels|looks)|\s*'s)\b"
    r"|(?:^|(?<=[,;.!?]\s))(?:is|was)\s+(?=(?:very|so|really|quite|much|too|way|kinda|pretty|a\s+bit|extremely)\b)"
    # "(it) sure is speedy today": the subject left out before "sure"
    r"|(?:^|(?<=[,;.!?]\s))(?:(?:it|this|that|the\s+(?:arm|robot))\s+)?sure\s+(?:is|was|looks|seems|goes|gets|moves|likes)\b"
    # a question of need complains: "is it really necessary to go this fast?" (only with a degree word
    # after it: "do we need to go higher?" may be a real question, so it asks)
    r"|\b(?:is|was)\s+(?:it|this|that)\s+(?:really\s+|absolutely\s+|strictly\s+)?(?:necessary|needed|essential|required)\s+(?:to|for\s+it\s+to)\b"
    r"(?=[^?]*\b(?:so|this|that|such|too)\s+\w+)"
    r"|\b(?:do|does|did)\s+(?:we|you|it|the\s+(?:arm|robot))\s+(?:really\s+)?need\s+to\b(?=[^?]*\b(?:so|this|that|such|too)\s+\w+)"
    # the motion as someone sees it: "watching it whip past the bowl", "I saw it drop so low"
    r"|\b(?:watching|seeing|saw|watched|see\s+how|watch\s+how)\s+(?:it|the\s+(?:arm|robot|motion|path))\b"
    # a complaint asked as a question: "why is it going left?", "how come it's so far right"
    r"|\b(?:why|how\s+come)(?:'[sd](?=\s))?(?:\s+(?:on\s+earth|in\s+the\s+world|the\s+(?:hell|heck|devil)|ever))?\s+"
    r"(?:is|does|did|was|are|do|has|would|'d)?\s*(?:it|this|that|you|the\s+(?:arm|robot|motion|path))\b"
    # pace9: an emphatic "does" says what it does ("Dear me, it does go rather quickly", "it really does move
    # slowly"): a description, like "it goes" ("does" alone was kept out above: "it does what I ask")
    rf"|\b(?:it|{_MOTION_SUBJECT})\s+(?:really\s+|certainly\s+|sure\s+|just\s+|definitely\s+|rather\s+)?(?:does|did)\s+"
    r"(?=(?:really\s+|seem\s+to\s+)?(?:go|move|run|travel|come|swing|get|rush|race|crawl|creep|dawdle|zoom|fly|drag|hurry|"
    r"seem|feel|look|take)\b)"
    # a rhetorical question about what it does: "does it have to go so close to the jug?"
    r"|^(?:\w+[,\s]+)?(?:does|do|did|must)\s+(?:it|you|the\s+(?:arm|robot))\s+(?:really\s+)?(?:(?:have|need)\s+to\b|(?=\w+\s+(?:so|that|this)\s))"
)
"""A description of the motion as it is ("it's hugging the bowl", "it drifts left"): a
direction word after it in the same clause is the problem, so it is flipped, like "too"
(past tenses too: "it scraped along the table" wants higher)."""
_JUDGED = r"(?:slow|fast|quick|high|low|close|near|far|rushed|hurried|hasty|speedy|rapid|sluggish)\b"
_DEGREE_JUDGEMENT = re.compile(
    # (not a hedge before an order, "could you kind of slow it down": set 17, after its measurement, went FASTER)
    rf"\b(?:kinda|kind\s+of|sorta|sort\s+of|rather|quite|pretty|fairly|somewhat)(?=\s+{_JUDGED}"
    r"(?!\s+(?:down|up|it|things|off|her|him|them|everything|this|that)\b))"
    # a sensory verb with no subject, as typed in a chat: "feels slow", "seems a bit quick", "looks
    # rushed" (each went the way of its adjective: "feels slow" slower); and a small degree before a
    # plain adjective opening a clause: "a bit rushed", "a lil fast", "a tad high" (the comparatives,
    # "a bit faster", are requests: `_JUDGED` takes the plain forms only)
    r"|(?:^|(?<=[,;.!?]\s))(?:(?:feels?|felt|seems?|seemed|looks?|looked|sounds?)\s+(?:like\s+)?(?:it'?s\s+)?)?"
    r"(?:(?:a\s+)?(?:bit|little|lil|tad|touch)|a\s+little\s+bit|slightly|kinda|kind\s+of|sorta|sort\s+of|rather|quite|"
    rf"pretty|fairly|somewhat)(?:\s+too)?(?=\s+{_JUDGED}(?!\s+(?:down|up|it|things|off)\b))"
    rf"|(?:^|(?<=[,;.!?]\s))(?:feels?|felt|seems?|seemed|looks?|looked|sounds?)(?=\s+(?:too\s+)?{_JUDGED}"
    r"(?!\s+(?:down|up|it|things|off)\b))"
    # asks11: a state that persists, said with "still" opening a clause ("faster. still slow. faster", "higher.
    # still low"): it is still as it was, the complaint the orders beside it answer ("still slower" asks)
    r"|(?:^|(?<=[,;.!?]\s)|(?<=\band\s)|(?<=\bbut\s))still(?:\s+(?:so|very|really|quite|pretty|rather|"
    rf"way|a\s+bit|a\s+little|a\s+tad|kinda|kind\s+of))?(?=\s+{_JUDGED}(?!\s+(?:down|up|it|things|off)\b))"
    # asks11: a degree that is a judgement by itself, before the plain adjective ("dangerously close to the cup",
    # "awfully close to the jug there" both went CLOSER): no one asks for danger, so it is the state complained of
    r"|\b(?:dangerously|worryingly|alarmingly|uncomfortably|scarily|perilously|frighteningly|precariously|awfully|"
    rf"terribly|horribly|ridiculously|insanely|stupidly|unnecessarily|needlessly|riskily|painfully|unbearably)(?=\s+{_JUDGED})"
)
"""A plain adjective after a degree word and no motion verb judges the motion ("sorta slow if
you ask me", "pretty low", "rather fast, no?"): a complaint, so the word is flipped like
"too" ("go pretty slow" and "keep it fairly low" are requests: their verb comes first)."""
_EXPECTED = re.compile(
    r"\b(?:supposed|meant|should|ought|needs?|need\s+to|has\s+to|have\s+to|had\s+to|got\s+to|gotta|going\s+to|gonna|"
    r"wants?|wanted|wanna|would|could|must|will|better|able|allowed|expected|told|asked)\b"
)
"""After a description frame, what it should do, not what it does ("it's supposed to go
left", "you're gonna have to go lower", "you were meant to stay away from the apple"):
the direction word is the request, so the frame flips nothing."""
_HYPOTHETICAL = re.compile(
    # ("like" as a wish, not a likeness: "it's moving like it's underwater" went SLOWER)
    r"\b(?:if|wish|rather|prefer|hope|unless|(?<!moving\s)(?<!moves\s)(?<!going\s)(?<!goes\s)(?<!looks\s)(?<!acts\s)"
    r"(?<!it's\s)(?<!just\s)(?<!more\s)(?<!almost\s)like|want|wanted|would\s+love|make\s+sure|ensure|be\s+sure|see\s+to\s+it|"
    r"(?:high|about|past)\s+time|"
    r"so\s+that|check|(?:wish|hope|idea|plan|goal|aim)\s+is|"
    r"(?:better|nicer|good|fine|best|great|perfect|happier|okay|ok)\s+(?:when|if|while|as|whenever))\s+(?:that\s+)?$"
)
"""Just before a description frame, a wish ("I wish it moved more to the left", "would be
great if it went higher", "it was better when it was higher"): the frame says what is
wanted, so it flips nothing."""
_BEFORE = re.compile(r"\b(?:in\s+the\s+past|before(?!\s+(?:lunch|lunchtime|noon|midday|dinner|tea|teatime|breakfast|supper|"
                     r"close|closing|bedtime|midnight|tonight|tomorrow|\d|(?:the|my|our|his|her|their)\s+(?:end|deadline|shift|"
                     r"break|meeting|demo|bus|train|flight|next|lunch|dinner|visit|appointment|guests?|customers?|inspection)|"
                     r"(?:we|i|they|he|she|you)\s+(?:close|finish|go|leave|have\s+to|need\s+to|get|run)|"
                     # scope10: the arm's own task as the time of the speaker's errand ("i could fetch a coffee before it
                     # finishes"): a time ahead, no past
                     r"(?:it|this|that|the\s+(?:arm|robot|thing|machine))\s+(?:thing\s+)?(?:even\s+)?(?:finishes|gets\s+(?:there|done|through)|"
                     r"is\s+done|completes|reaches|manages|makes\s+it)|"
                     r"(?:one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)\b))|"
                     r"earlier|last\s+time|previously|originally|at\s+first|the\s+first\s+time)\b")
"""The past as a frame ("it was faster before", "last time"); pace9: not a deadline ("200 orders to pick before
lunch", "before we close": the time the speaker has left, which says nothing of the past)."""
_NO_MORE = re.compile(r"\b(?:no|not\s+any)\s+(?:more|further|farther)\s+(?:(?:to|towards)\s+the\s+)?$")
"""Just before a side word: "no more to the left" stops a change, it asks for no opposite (a way of
moving after it is different: "no more crawling" wants faster)."""
_TOO_SOMETHING_ELSE = re.compile(r"\btoo\s+(?!(?:much|far|close|closely|near|many|often|way|a)\b)[a-z]+(?:ly)?\s+(?:[a-z]+\s+)?$")
""""Too" and the word it is about, just before a place word: "too jumpy near the jug" is about the
jumps there, so the place word is where, not a distance that "too" flips into "further"."""
_NO_COMPARATIVE = re.compile(r"\b(?:no|not\s+any|never\s+any|none)\s+$")
_THAN_AFTER = re.compile(r"(?:\s+[\w']+){0,5}?\s+than\b(?!\s+(?:\d|about|around|roughly|approximately|one|two|three|four|five|six|"
                         r"seven|eight|nine|ten|twenty|thirty|fifty|half|a\s+(?:few|couple|quarter|third|half)))")
"""A comparative between "no" and "than" ("no closer to the cup than now", "no higher than the
bowl"): a limit on how far to go, which says no way to go. With an amount after "than" it is a
maximum distance, which the amounts reading asks about ("no further than 15 cm")."""
_PAST_FRAME = re.compile(r"\b(?:was|were|went|came|did|had|stayed|sat|moved|ran|passed|used\s+to)\b|ed\b")
"""A description frame in the past ("it was", "it went", "it passed")."""
_THEN = re.compile(
    r"(?<!than\s)(?<!as\s)\b(?:yesterday|earlier(?:\s+(?:on|today))?|last\s+(?:week|night|run|go|try|attempt|session)|"
    r"this\s+morning|the\s+other\s+day|(?:a|an|one)\s+(?:minute|moment|second|hour|while|run)\s+ago|"
    r"(?:two|a\s+few|few|some)\s+(?:minutes|runs|tries|hours)\s+ago|"
    # safety9: "back when it worked it was faster", "up until now it was fine": a time before now, as when
    r"" + ORDERED_BACK + r"back\s+(?:when|then|in)|up\s+(?:until|till|to)\s+(?:now|yesterday|today|then)|when\s+(?:it|i|we)\s+(?:first\s+)?"
    r"(?:started|worked|began|got\s+it|set\s+it\s+up))\b"
)
"""More times before now than `_BEFORE` knows, never after "than" ("it was quicker yesterday"
went SLOWER; "lower than yesterday" is a comparison, a complaint as ever): with a past frame
the line asks, as with `_BEFORE`."""
def _past_time(text: str) -> bool:
    """A time before now said as when (`_BEFORE`, `_THEN`), not as what is compared with ("it dipped
    lower than before", "higher than last time" complain about now: they asked)."""
    return any(not re.search(r"\b(?:than|as)\s+$", text[:m.start()])
               for pattern in (_BEFORE, _THEN) for m in pattern.finditer(text))


_REDO = re.compile(
    r"\b(?:do\s+(?:that|it|the\s+same)(?:\s+again)?|like\s+(?:that|before|it\s+was)|as\s+(?:before|it\s+was)|"
    r"same\s+as\s+(?:before|that|then)|(?:go|get)\s+back\s+to\s+(?:that|how\s+it\s+was)|(?:i\s+)?(?:preferred|liked|loved)\s+(?:that|it))\b"
)
"""What the motion did before, said beside "do that again" ("in the past it went higher, do
that"): the description is what is wanted, so its frame flips nothing."""
_COPULA_NOT = r"(?:\b(?:is|was|are|were|be)\s+not|\b(?:isn'?t|wasn'?t|aren'?t|weren'?t)|'s\s+not|'re\s+not)\s+"
_DOUBLE_NEGATION = re.compile(_COPULA_NOT + r"(?:\w+\s+){0,2}?(?:too|way\s+too|far\s+too)\s+(?:\w+\s+)?$")
"""A statement that the motion is not too much ("it isn't too slow", "it's not too high"):
it says all is fine, not which way to go, so the axis is made contradictory and the
matcher asks. Imperatives keep their reading: "don't get too close to the cup" and "too
close to the cup" both want further, and "not so close" wants less close."""
_COPULA_NOT_END = re.compile(_COPULA_NOT + r"(?:\w+\s+)?$")
_INTENSIFIED = re.compile(r"(?:too|way\s+too|far\s+too)\s")
"""A complaint idiom that starts with its intensifier ("too slow")."""
_SARCASM = re.compile(
    r"^(?:(?:oh|yeah|yea|ya|ah)\s*,?\s+)?(?:great|brilliant|fantastic|lovely|wonderful|perfect|sure|wow|terrific|superb|marvell?ous|"
    r"splendid|awesome)\s*[,!.]"
)
"""A sarcastic opener: every flippable direction word after it is a complaint, when the rest
of the line says so too (`_SARCASM_CUE`)."""
EXTREME_STATE = (r"\b(?:super|ultra|mega|so|such|very|blazing(?:ly)?|lightning)\s+(?:fast|quick|speedy|rapid|slow|sluggish|"
                 r"high|low)\w*\s*[.!]*\s*$")
"""asks10: a bare state pushed to its extreme, closing the line ("super speedy", "so slow"): after a sarcastic opener
("oh great, super speedy") the mark of sarcasm; alone it is a description."""
_SARCASM_CUE = re.compile(
    r"\b(?:even|again|some\s+more|any\s+\w+er|why\s+not|why\s+don'?t\s+you|another|just\s+what|exactly\s+what|"
    r"practically|barely|hardly|love\s+(?:that|it)|thanks\s+a\s+lot|so\s+much\s+for|as\s+if|yet|ever)\b|"
    r"\b(?:it|that|this)(?:'s|\s+is|\s+was)\b|\breal(?:ly)?\s+\w+|"
    # asks10: a bare state pushed to its extreme ("oh great, super speedy"), and a mock fear of a harmless thing ("sure,
    # keep a mile from the apple, it might bite")
    + EXTREME_STATE + r"|\b(?:it|they)\s+(?:might|could|may|will|'ll|would)\s+(?:\w+\s+)?(?:bite|attack|explode|escape|run\s+away)\b|"
    r"\b(?:it|they)\s+(?:won'?t|doesn'?t|don'?t|can'?t)\s+bite\b"
)
"""What makes a praise opener sarcastic ("oh great, even slower", "sure, why not brush the cup",
"lovely, now it's practically touching the bowl"). Without it the opener may be sincere."""
_ORDER_SENTENCE = re.compile(
    r"[.!?]+\s+(?:(?:please|pls|just|now|so|then|ok(?:ay)?|right)\s*,?\s+)*(?:back|move|keep|stay|go|get|give|slow|speed|"
    r"hurry|ease|take|bring|make|put|steer|pull|come|shift|nudge|raise|lift|drop|leave|quit|stop\s+\w+ing|let'?s\s+(?:go|move|get|keep|stay)|"
    r"(?:could|can|would|will)\s+(?:you|it)|"
    # round 15 (sets 13-15, tuning): the order said as its way ("oh great, it nearly hit the water jug. further from it
    # please", "great, it nearly knocked the cup over again. more room around the cup" asked)
    r"further|farther|closer|nearer|higher|lower|faster|slower|quicker|more\s+(?:room|space|distance|clearance|berth)|"
    r"(?:a\s+)?(?:bit|little|touch|tad)\s+(?:further|farther|closer|nearer|higher|lower|faster|slower|quicker))\b"
)
"""A later sentence that opens with an order ("wow, it really loves that jug. back off"): a
praise opener's sarcasm describes what the arm does, and ends with its sentence; the order is
read as said (its "back off" was flipped to CLOSER)."""
_PRAISE_CLOSER = re.compile(
    r"(?:[,;.!?]\s*|\s-+\s*)(?:oh\s+|just\s+|simply\s+|really\s+|how\s+|truly\s+|absolutely\s+|pure\s+|sheer\s+)?"
    r"(?:great|brilliant|fantastic|lovely|wonderful|perfect|terrific|superb|marvell?ous|splendid|awesome|fab|fabulous|"
    r"genius|excellent|amazing|incredible|outstanding|magnificent|delightful|charming|smashing|super|nice(?:\s+one)?|"
    r"inspiring|impressive|stellar|classic|beautiful|gorgeous|sublime|bravo|cheers|thanks|thank\s+you|"
    r"(?:great|nice|good|top)\s+(?:job|work|stuff)|well\s+done)"
    r"(?:\s+(?:job|work|stuff|stuff\s+really|thanks|then|indeed|eh|huh|mate|really))?\s*[.!]*\s*$"
)
"""Praise that closes a line ("lower still, lovely", "faster, great", "...touch the table, genius").
After a sarcasm cue or a word of harm it is sarcasm, like a praise opener; after a bare way word
it may be approval of the state, sarcasm or thanks, which the words cannot tell (`find_hits`)."""
_SARCASM_AFTER = re.compile(
    r"\b(?:still|again|ever|even|some\s+more|any\s+\w+er|why\s+not|shall\s+we|let'?s\s+just|practically|barely|"
    r"hardly|as\s+if|yet)\b"
)
"""What makes closing praise sarcastic, besides a word of harm (`_CONTACT`): "lower still, lovely",
"slower than ever, great", "let's just skim the table, shall we"."""
_ORDER_IN_BODY = re.compile(
    r"\b(?:please|pls|plz|could|can|would|will|let'?s|go|move|make|bring|get|take|put|give|keep|stay|come|shift|nudge|"
    r"raise|lift|push|pull|steer|ease|hurry|speed\s+(?:it\s+)?up|slow\s+(?:it\s+)?down|try|need|want)\b"
)
"""An order in the line before closing praise ("go lower, lovely"): a request with thanks."""
_DANGER_MARKER = re.compile(
    r"\b(?:what\s+could\s+(?:possibly\s+)?go\s+wrong|nothing\s+(?:could|can)\s+(?:possibly\s+)?go\s+wrong|"
    r"what'?s\s+the\s+worst\s+(?:that\s+)?(?:could|can)\s+happen|(?:that|this)(?:'ll|\s+will)\s+(?:surely\s+)?end\s+well|"
    r"(?:totally|perfectly|completely)\s+safe,?\s+(?:i'?m\s+sure|obviously|right))\b"
)
"""A closing remark that the danger just described is no danger ("..., what could go wrong", "nothing
could possibly go wrong"): it makes the line certain sarcasm, the ways before it the ones not wanted."""
_SARCASTIC_TAG = re.compile(r"\b(?:shall\s+we|why\s+not)\s*[?!.]*$")
_LETS_JUST = re.compile(r"\blet'?s\s+just\b")
"""A mock proposal: "let's just skim the table, shall we", "sure, let's just crash into the cup"."""
_EMPTY = re.compile("")


def closing_praise(text: str) -> tuple[int, str] | None:
    """(where it starts, "sarcastic" | "unsure") for praise that closes a line after a request
    with no order verb (`_PRAISE_CLOSER`), or None. After a word of harm or a mock proposal
    it is sarcasm ("let's go lower and touch the table, genius"); after a bare way word or a
    sarcasm cue ("faster, great", "lower still, lovely") it may be approval, sarcasm or thanks.
    A line with an order ("go lower, lovely") is a request with thanks: None."""
    text = _normalise(text)
    m = _PRAISE_CLOSER.search(text)
    if m is None or m.start() == 0:
        return None
    body = text[:m.start()]
    if _HARM_DONE.search(body) or _LETS_JUST.search(body):
        return m.start(), "sarcastic"
    if _ORDER_IN_BODY.search(body) and not _SARCASM_AFTER.search(body):
        return None
    return m.start(), "unsure"


_GIVEN_STATE = re.compile(
    rf"\b(?:it|{_MOTION_SUBJECT})\s+(?:(?:always|still|really|just|even|usually|often|\w+ly)\s+)?"
    r"(?:gives|gave|(?:'s|is|was|keeps)\s+giving|leaves|left|(?:'s|is|was)\s+leaving|allows|allowed|(?:'s|is|was)\s+allowing)\b(?!\s+(?:me|us|him|her|them|you|everyone)\b)"
)
_SO_THAT = re.compile(
    r"\bso(?!\s+slow\s+(?:it|things|her|him|them|that|the\s+\w+)\s+down\b)(?=\s+(?:very\s+|damn\s+|incredibly\s+|ridiculously\s+|ridiculous\s+|stupidly\s+|absurdly\s+)?"
    r"(?:high|low|fast|quick|slow|close|near|far|tall)(?!(?:e?r|ther|est)\b)\w*\s+(?:that\s+)?(?:it|i|she|he|we|you|they|the|"
    r"that|this|my|her|his|its|everyone|people|nobody|anyone|someone)\b)")
"""safety8: "so ADJ (that) it ...", a degree with its result, is a complaint like "too ADJ": "so high it looks silly"
(it went UP), "so low it nearly scrapes", "so close it almost hits the cup". Not a comparative: "so lower it" is
"so, lower it" (round 18: it went UP), nor the verb: "too fast so slow it down" is "so, slow it down" (round 19's sweep:
it went FASTER)."""
_FEAR_SIMILE = re.compile(r"\blike\s+(?:it'?s|it\s+is|it\s+was|it'?d\s+be|he'?s|she'?s)\s+(?:(?:really|so|a\s+bit|kind\s+of|"
                          r"genuinely|properly)\s+)?(?=(?:scared|afraid|frightened|terrified|nervous|wary|shy)\b)")
"""safety9: "like it's" before a word of fear: a simile (`find_hits`)."""
_THIS_DEGREE = re.compile(
    r"(?<!\bshould\s)(?<!\bwould\s)(?<!\bcould\s)(?<!\bmust\s)(?<!\bto\s)(?<!\bmight\s)(?<!\bwill\s)"
    r"\b(?:be|is|'s|was|were|are|goes|moves|runs|gets|got|went|comes|came|being)\s+(?:this|that)"
    r"(?=\s+(?:slow|slowly|fast|quick|quickly|high|low|close|near|far)\b)")
"""safety9: a degree said by "this" / "that" after a verb of being or moving ("amazing how it can be this slow", "why
does it go that close"): the state as it is, a complaint like "so ADJ" (it went SLOWER). Not after a modal of a wish
("it should be this slow near the cup")."""
_MOVING_THIS_DEGREE = re.compile(
    r"(?<!\bkeep\s)(?<!\bkeeps\s)(?<!\bkept\s)(?<!\bstart\s)(?<!\blike\s)(?<!\bprefer\s)(?<!\bwant\s)(?<!\bbe\s)"
    r"\b(?!(?:keeping|being|having|getting\s+it|making)\b)[a-z]{2,}ing(?:\s+(?:in|up|down|past|by|round|around|over|along|through|out|about))?"
    r"\s+(?:this|that|so)(?=\s+(?:slow|slowly|fast|quick|quickly|high|low|close|closely|near|far)\b)")
"""safety10: the manner of the motion said with "that" / "so" after its verb in -ing ("you'll upset the bees swinging that
close to the queen cage" went CLOSER, "you'll spill everything moving that fast" FASTER): the degree as it is, the
cause of the harm said around it, a complaint like `_THIS_DEGREE`. Not after a wish ("keep going that fast", "I like it
moving this slow")."""
_GIVEN_ROOM = re.compile(
    r"\b(?:it|you)(?:'s|'re|'ve|\s+(?:has|have|is|are|was|were|keeps|kept))\s+(?:(?:always|still|really|just|even|\w+ly)\s+)?"
    r"(?:giving|given|leaving|left|allowing|allowed)\b(?!\s+(?:me|us|him|her|them|you|everyone|it)\b)"
    # safety9: a thing as the subject that gets the room ("the bowl's getting a wide berth it doesn't need", "the cup
    # gets more room than it needs", "the bowl is given a huge gap"): the room it has now (it went FURTHER)
    r"|\b(?:the|that|this)\s+[a-z]+(?:\s+[a-z]+)?(?:'s|\s+(?:is|was|keeps|has\s+been|always|still))?\s+"
    r"(?:getting|gets|got|given|being\s+given|receiving|receives|having|has)\b(?=\s+(?:(?:a|an|the|so|too|way|far|much|"
    r"such|loads|lots|plenty|heaps|more|a\s+lot|a\s+bit|of|big|huge|massive|large|wide|wider|great|giant|silly|ridiculous|"
    r"extra|generous)\s+){0,4}(?:room|space|gap|margin|berth|clearance|distance|buffer|leeway|daylight)\b)"
)
"""safety8: `_GIVEN_STATE` with the verb's "'s" or "has" joined to the subject, for room only ("it's giving the cup
a wide berth", "it's left a lot of space by the cup", "you've left loads of room"): that regex needs a space after
"it", so these read as the wish for room (FURTHER)."""
_NEEDLESS = re.compile(
    r"\b(?:for\s+no\s+(?:good\s+|real\s+|apparent\s+)?reason|no\s+need(?!\s+to\s+(?:go|get|move|be|stay|keep))|needless(?:ly)?|"
    r"unnecessar(?:y|ily)|pointless(?:ly)?|overkill|without\s+(?:any\s+)?(?:need|reason)|over\s+the\s+top|excessive(?:ly)?|"
    # safety9: more than is needed, said of the room ("more room than it needs", "a berth it doesn't need", "wasting space")
    r"than\s+(?:(?:it|they|she|he|the\s+\w+)\s+)?(?:(?:really|actually|ever)\s+)?(?:needs?|needed|necessary|required|requires?|wants?|called\s+for)|"
    r"(?:it|they|that|which)\s+(?:(?:really|actually|even)\s+)?(?:doesn'?t|does\s+not|don'?t|do\s+not)\s+(?:really\s+|even\s+)?need|"
    r"(?:isn'?t|is\s+not|aren'?t|are\s+not)\s+(?:really\s+)?(?:needed|necessary|required|called\s+for)|"
    r"wast(?:e|es|ed|ing)\s+(?:\w+\s+){0,2}?(?:space|room)|waste\s+of\s+(?:space|room))\b")
"""safety8: a line saying the room the arm gives now is needless ("it's giving the cup a wide berth for no
reason"): the room is the problem, so less of it is asked for (it moved FURTHER)."""
"""The arm as the subject of a verb of giving or leaving room, in the present or the past ("it gives the
jug a wide berth", "the arm left loads of room"): what it does, not what is asked."""
_GIVEN_DEGREE = re.compile(r"(?:too|so|way|far|much|not|hardly|barely|nowhere|less|more)\b")
"""A degree that says the room given is wrong ("it gives the cup too much room"): the idiom's own way."""
_SINCERE = re.compile(r"^\s*(?:now|next|please|pls|then|so|and|just|but|let'?s|(?:could|can|would|will)\s+(?:you|it|we)|"
                      r"maybe|perhaps|if\s+you|try)\b")
"""A request right after a praise opener with no sarcasm cue: "great, now go higher"."""
_ENOUGH = re.compile(r"^\s*(?:\w+\s+)?enough\b")
""""not high enough": the negation asks for more, so it does not flip."""
_ENOUGH_TO_HARM = re.compile(
    r"^\s+enough\s+(?:to\s+the\s+\w+\s+)?to\s+(?:nearly\s+|almost\s+|practically\s+)?(?:scrape|scratch|brush|touch|hit|knock|"
    r"clip|graze|bump|nick|ding|scare|frighten|spook|startle|worry|tip|topple|spill|crash|smash|rub|skim|drag)\b"
)
"""A degree that is enough for harm ("low enough to scrape the table", "fast enough to scare me"):
too much of it, so the word is flipped like "too"."""
_MOTION_VERB = re.compile(
    r"\b(?:move|moving|moves|go|going|goes|get|getting|come|coming|head|heading|pass|passing|run|drive|"
    r"travel|steer|swing|aim|stay|keep|bring|take|path|route|swoop|carry|approach)\b"
)
"""Weak distance words ("to", "at", "by", "past") count only in a clause with a motion
verb: "look at the bowl" mentions the bowl, it does not ask to approach it."""

_NEGATOR = re.compile(
    r"\b(?:not|no|never|neither|nor|without|nobody|no\s+one|stop(?:s|ped)?|quit|less|too|over(?:shot|shoots?|shooting|did|does|done)|don'?t|doesn'?t|didn'?t|isn'?t|aren'?t|"
    r"wasn'?t|won'?t|shouldn'?t|mustn'?t|can'?t|cannot|opposite\s+(?:of|to)|instead\s+of|rather\s+than|"
    # negations as typed in a hurry: "dosnt need to be this fast" went FASTER
    r"dos(?:e)?n'?t|doesen'?t|dident|"
    # "enough dawdling": "enough" before a gerund negates it
    r"enough(?=\s+(?:of\s+(?:the|this|that|all\s+the)\s+)?[a-z]+ing\b)|"
    # "nowhere near fast enough", "hardly high enough", "far from close enough" negate like "not" (with
    # "enough", so the word is not flipped: it wants more); their "near" and "far" are no place (claimed)
    r"nowhere(?=\s+near\b)|(?:hardly|barely|scarcely|(?<=\bfar\s)from)(?=\s+(?:\w+\s+)?\w+\s+enough\b))\b|n't\b"
    # avoiding a motion: "avoid going down", "refrain from speeding up", "prevent it from going
    # lower" (each was applied as the motion it avoids)
    r"|\b(?:avoid(?:s|ed|ing)?(?=\s+(?:\w+ing|the\s+(?:left|right|top|bottom|front|back))\b)|refrain(?:s|ed|ing)?\s+from|"
    r"prevent(?:s|ed|ing)?\s+(?:it\s+|the\s+\w+\s+)?from|keep(?:s|ing)?\s+(?:it\s+)?from(?=\s+\w+ing\b)|"
    r"(?:steer|stay|keep)(?:s|ed|ing)?\s+clear\s+of(?=\s+\w+ing\b)|"
    # an urge or a habit fought: "fight the urge to hug the bowl", "resist the temptation to cuddle up to
    # the jug", "kick the habit of crowding the cup" (the hug moved CLOSER)
    r"(?:resist|fight|curb|suppress|overcome|check|control|tame)(?:s|es|ed|ing)?\s+(?:the|that|this|its|your|any)\s+"
    r"(?:urge|temptation|impulse|instinct|desire|itch|tendency)(?=\s+(?:to|of)\b)|"
    r"(?:break|drop|lose|ditch)(?:s|ed|ing)?\s+(?:the|that|this|its|your)\s+habit(?=\s+of\b))"
    # a warning: "any lower and it'll scrape the table" wants the other way
    r"|(?:^|(?<=[,;:]\s))(?:any|much|even\s+a\s+(?:bit|little|touch|tad))(?=\s+(?:\w+\s+){0,5}?and\s+(?:it|you|we|that|this|"
    r"the\s+\w+)(?:'ll|'d|\s+will|\s+would|\s+might|\s+could|\s+may|\s+hits|\s+is\s+going|'s\s+going))"
)
_REMAINING = re.compile(
    r"\b(?:\d+|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|twenty|thirty|forty|fifty|hundred|"
    r"a\s+hundred|dozens?|hundreds|loads|lots|tons|heaps|plenty|a\s+few|a\s+couple|several|many)\s+"
    r"(?:(?:more|other|big|small|of)\s+)?"
    r"(?!(?:cms|mms|inches|metres|meters|feet|steps|notches|bits|units|clicks|ticks|points|degrees|millimet\w+|"
    r"centimet\w+|tads|touches|nudges|spaces|places)\b)(?:[a-z]{2,}s|people)\s+left\b"
    r"(?!\s+(?:of|side|hand|edge|corner|bit|part|a\s+bit|a\s+little|a\s+tad|please|pls|more|slightly|then)\b)|"
    r"\b(?:nothing|none|not\s+much|not\s+many|very\s+little|no\s+time|hardly\s+any|barely\s+any|(?:the\s+)?time)\s+left\b|"
    r"\bleft\s+to\s+(?:do|go|pick|pack|make|load|sort|process|finish|get\s+through|cook|serve|feed|clean|ship|check|run)\b"
)
"""pace9: "left" as what remains ("i've got 200 picks left", "not much time left", "three trays left to load"): a
count in the speaker's story, no side ("its slow as anything and i've got 200 picks left" asked about the left)."""
_SIDE_REFERENCE = re.compile(r"\b(?:the|that|this|those|these)\s+"
                             r"(?!(?:arm|path|trajectory|motion|movement|route|gripper|tool|hand|robot|whole|end|start|line|"
                             r"spoon|speed|pace|height|way|move|run|pass|rest|middle|bit|little|tad)\b)[a-z]+s?\s+"
                             r"(?:on|to|at)\s+(?:the|your|my)\s+"
                             r"(?:left|right|far\s+left|far\s+right)\b(?=\s+(?:is|are|was|were|looks?|seems?|has|have|gets?)\b)"
                             r"|\b(?:the|that|this)\s+(?:one|thing|object)\s+(?:on|to|at)\s+(?:the|your|my)\s+"
                             r"(?:left|right|far\s+left|far\s+right)\b|\b(?:the|that)\s+(?:left|right)(?:-hand)?\s+one\b|"
                             r"\b(?:the|its|that|this)\s+(?:(?:far|near|very)\s+)?(?:left|right|top|bottom|front|back|upper|lower|"
                             r"rear|inner|outer)(?:-hand)?\s+(?:edge|side|rim|lip|end|corner|part|half|handle|face|wall)s?\s+of\b|"
                             r"(?<!\bto\s)\b(?:the|its|their)\s+(?:very\s+)?(?:top|bottom|front|back|rear|underside)\s+of\s+"
                             r"(?:the|a|an|that|this|my|your|her|his)\b|"
                             # a side as the subject described: "left side looks tidy", "the right bit is fine"
                             r"(?:^|(?<=[,;.!?]\s))(?:the\s+|that\s+|this\s+)?(?:left|right|top|bottom|front|back|upper|lower)"
                             r"(?:-hand)?\s+(?:side|part|half|end|edge|bit|corner|section|area)s?\s+"
                             r"(?:of\s+(?:the|her|his|my|your|their|its)\s+[a-z]+\s+)?(?=(?:is|are|was|were|looks?|seems?|feels?|'s)\b)")
"""A thing picked out by its side ("the one on the left is too close", "the slots on the left are
full" as the subject of a clause), or a part of a thing by its side ("too close to the left edge
of the bowl", "the top rim of the cup", "it's skimming the top of the jug"): the side names which
thing or which part, not a way to move (it moved the arm left, and right; the path lower). "To the
left of the cup" is a way."""

_PEDAL_IDIOM = re.compile(r"throttle|floor\s+it|foot\s+down|step\s+on\s+it|\bgas\b|pedal|full\s+(?:speed|tilt|pelt|blast)|"
                          r"flat\s+out|top\s+speed|like\s+the\s+(?:wind|clappers)|hell\s+for\s+leather|hammer\s+and\s+tongs")
"""Speed idioms that say "as fast as it goes" and carry no negation of their own (unlike
"we haven't got all day"): said after a negation, the line is unsure."""
_HEAVY_FOOT = re.compile(r"(?:heavy|hard|leaden)\s")
"""A pedal idiom of too much ("heavy on the gas"): negated ("not so heavy on the gas") it still wants less."""
_NEGATED_IDIOM_CUE = re.compile(r"(?:not|no|never|don'?t|doesn'?t|didn'?t|won'?t|shouldn'?t|mustn'?t|n't)\b", re.IGNORECASE)
"""The negations that make a speed idiom after them unsure (not "too", "less", "stop")."""
_NEGATED_ORDER = re.compile(
    r"(?:^|[,;:.!?]\s*|\b(?:and|but|so|then|ok(?:ay)?|now)\s+)(?:(?:please|just|and|but|so|now)\s+)*"
    r"(?:don'?t|do\s+not|never|dont|(?:there'?s\s+)?no\s+(?:need|point|reason)\s+(?:to|for|in)|needn'?t|(?:don'?t|do\s+not)\s+bother)",
    re.IGNORECASE,
)
"""A negation that opens an order ("please don't ...", "never ...", "no need to ...")."""
_CONTACT = re.compile(r"\b(?:hit|hits|graz|knock|bump|scrap|touch|clip|brush|smash|crash|ram|whack|bash|collid|spill|"
                      r"tip|topple|nick|scratch|ding)\w*", re.IGNORECASE)
"""Contact or harm in an idiom: unwanted whether said or negated ("don't hit the bowl" is further)."""
_HARM_DONE = re.compile(r"(?<!\ba\s)" + _CONTACT.pattern + r"(?:\s+(?:into|against|over|past))?\s+(?:the|that|this|it|my|your|everything)\b",
                        re.IGNORECASE)
"""Harm done to a thing ("touch the table", "crash into the cup"); not a degree ("a touch slower")."""
_PRAISE = re.compile(r"\b(?:nicely|(?<!as\s)well|perfectly|fine|correctly|properly|beautifully|great|good|right\s+now\s+is\s+fine)\b")
"""Praise in a description ("it goes up nicely", "it avoids the cup well"): what it
describes is wanted, so its direction words ask for no change either way."""
_GERUND_DESCRIPTION = re.compile(
    r"(?:^|(?<=[,;:.!?]\s))(?:(?:just|always|still|constantly|literally|basically)\s+)?"
    r"(?:rushing|racing|flying|speeding|zooming|zipping|whizzing|tearing|hurtling|dashing|darting|charging|barrel+ing|"
    r"shooting|bolting|rocketing|buzzing|whooshing|streaking|careening|bombing|crawling|creeping|dawdling|inching|"
    r"plodding|hugging|crowding|scraping|grazing|brushing|skimming|clipping|bumping|hovering|dipping|sagging|drooping|"
    r"swinging|veering|drifting|lurching|sinking|dropping|climbing|soaring|floating|hanging|"
    # verbs of going astray only: a neutral one ("sitting", "riding", "leaning") may open a wish
    # ("sitting a bit lower would help")
    r"erring|errs|wandering|straying|swerving|bulging|overshooting|hogging|"
    # safety8: the same verbs in the third person, the subject dropped as in a chat ("dawdles at the bowl, hes
    # hungry" went SLOWER near the bowl): what it does now. Not "flies" or "inches" (nouns: "5 inches lower")
    r"rushes|races|speeds|zooms|zips|whizzes|hurtles|dashes|darts|charges|barrels|shoots|bolts|rockets|crawls|creeps|"
    r"dawdles|plods|drags|lingers|hugs|crowds|scrapes|grazes|skims|clips|hovers|sags|droops|veers|drifts|lurches|"
    r"wanders|strays|swerves|overshoots|hogs)\b"
    # ... but "please" in the clause makes it an order said in the third person ("speeds up near the cup
    # please": the frame read it as a complaint, SLOWER near the cup; pace8's test caught it at the merge)
    r"(?![^,.;!?]*\b(?:please|pls|plz)\b)"
)
"""A clause that opens with a verb of how the arm moves, with no subject ("rushing past the
vase, ease off", "crawling by the cup again"): what it does now, like "it's rushing past the
vase", so a description frame. Without it the gerund was read as the wish: "flying past the
mug, slow down" sped up near the mug and slowed down everywhere. The frame starts where the
word does (`find_hits` lets such a frame govern its own word). Verbs of a wish ("going",
"moving", "staying", "keeping") are not in the list: "please going more higher" is a request."""
_EXCLAMATIVE = re.compile(
    r"\bhow\s+(?:(?:very|so|damn|darn|bloody|freaking|incredibly|really|ridiculously|awfully|terribly)\s+)?"
    r"(?P<word>[a-z]+)\s+(?:[a-z]+\s+){0,4}?(?:it|the\s+(?:arm|robot|motion|movement|path|thing)|things|this|that|everything)"
    r"(?:'s|\s+(?:is|was|gets|got|goes|went|moves|moved|comes|came|passes|passed|seems|looks|feels|runs|ran|swings|"
    r"swung|sits|sat|stays|keeps|kept|flies|flew|crawls|creeps|rushes|races|drops|dips|sags|hangs|travels|heads|"
    r"brushes|skims|zooms|whizzes|charges|approaches|does|did|can|could|manages|managed|keeps|is\s+able))\b|"
    # pace9: the way word after the subject, as a degree of what it can be or do ("amazing how it can be this
    # slow", "incredible how it can move this slowly", "i hate how it always goes so fast")
    r"\bhow\s+(?:it|the\s+(?:arm|robot|motion|movement|thing))\s+(?:[a-z']+\s+){0,4}?(?:this|that|so)\s+(?P<after>[a-z]+)\b"
)
"""An exclamative ("how fast it goes", "how close it gets to the apple", "how slowly the arm
moves"): the word after "how" says how the motion IS, so, like a complaint frame, it is
flipped ("I hate how close it gets to the apple" wants further; it moved closer). When the
line likes it instead ("I love how fast it goes", `_LIKED`) it asks for no change, so the
axis is made contradictory and the matcher asks."""
_LIKED = re.compile(
    r"\b(?<!not\s)(?<!n't\s)(?:love|loving|like|liking|enjoy|enjoying|adore|admire|impressed|impressive|amazing|amazed|"
    r"great|cool|brilliant|wonderful|lovely|fantastic|awesome|perfect|neat|beautiful|glad|happy|pleased|nice|incredible|"
    r"wow)\b"
)
_MOCKED_FEAT = re.compile(
    r"\b(?:(?:still\s+)?technically|somehow|manages?\s+to|managed\s+to|managing\s+to|is\s+able\s+to|possible|"
    r"possibly|humanly|in\s+the\s+world)\b"
)
_LIKED_HOW = re.compile(
    r"\b(?<!not\s)(?<!n't\s)(?:love|loving|like|liking|enjoy|enjoying|adore|admire|impressed|impressive|amazing|great|cool|"
    r"brilliant|wonderful|lovely|fantastic|awesome|perfect|neat|beautiful|glad|happy|pleased|nice|incredible)\s+"
    r"(?:\w+\s+){0,2}?(?:how|that|the\s+way)\s+$"
)
_TIME_TAKEN = re.compile(r"\b(?:another|takes?|took|taking|waiting|wait|aged|forever|ages|hours?|minutes?|years?)\b")
"""pace9: a speed idiom of time taken or waited ("it takes forever, great", "another hour of this, great") is never a
state one could like, so praise closing it is sarcasm; a picture of how it goes ("it zooms about, lovely", "slow as a
snail, perfect") may be liked, so praise closing it asks."""
_USED_TO = re.compile(r"\bused\s+to\s+(?:\w+\s+){0,2}$")
"""pace9: a habit of the past just before an everyday speed idiom ("it used to zoom about but it's fine now" went
slower): the past may be the problem or the wish, the words cannot tell, so it asks (as `_BEFORE` does)."""
"""pace9: liking said just before an everyday speed idiom ("i love how it zooms", "i like that it crawls near the
baby"): what is liked is how it goes, no way to go, so the idiom is unsure and the matcher asks (it went slower)."""
"""pace9: a feat made of a failing, the mark of sarcasm in a liked exclamative ("amazing how it can be this slow and
still technically be moving", "impressive how slow it manages to be"): liking the slowness as an achievement is a
complaint about it, so the way word is flipped as in a plain exclamative. Without the mark, liking stays unsure
("I love how slowly it moves near the baby" may be sincere) and the matcher asks."""
"""Liking said of an exclamative ("I love how fast it goes", "amazing how close it gets"):
what it describes is wanted (a negated liking, "I don't like how low it goes", is a complaint)."""
_CLAUSE_BREAK = re.compile(r"[,;:.!?](?!\d)|\b(?:but|and|then|instead|rather(?=\s+than\b)|(?<=or\s)rather|also|plus)\b"
                           # round 17 (set 17, after its measurement): "so" that says what follows ("it's too slow (...)
                           # so faster please" read the "faster" inside the complaint and asked), not the degree "so slow"
                           r"|\bso(?=\s+(?:faster|slower|quicker|higher|lower|closer|nearer|further|farther|please|"
                           r"(?:can|could|would|will)\s+(?:you|it|we)|go|make|move|bring|put|get|keep|speed\s+it|slow\s+it|"
                           # round 19's sweep: "too close to the cup so back off" read "back off" inside the complaint
                           r"back\s+off|back\s+away|lift|raise|drop|ease|take|give|pull|calm|hurry|nudge|shift|tone|dial|"
                           r"let'?s|just|try)\b)")
"""Where a clause ends: "rather" only in "rather than" / "or rather", not the degree word ("it's
going rather fast" read "fast" in a clause of its own, without the complaint's "it's": faster)."""
"""Where a clause ends (not at the point or comma of a number: "faster by 0.1 when passing
near the tub" is one clause)."""
_REJECTION = re.compile(
    r"\b(?:no\s+need\s+(?:for\s+(?:that|it|this)|to\s+do\s+that)|(?:that'?s|it'?s|that\s+is)\s+(?:not\s+(?:needed|necessary)|"
    r"unnecessary|overkill)|not\s+necessary|unnecessary|overkill)\b"
)
"""A clause that rejects what was said before it ("you're giving the cup a wide berth, no need
for that"): a description before it is the problem, so it is read the other way; anything
else before it is unsure, so the axis is made contradictory and the matcher asks."""
_FINE = re.compile(
    r"(?<!\bif)(?<!\bhope)(?<!\bunless)(?<!\bwhether)(?:^|\s)(?:the\s+\w+(?:\s+\w+)?|it|that|this|everything|she|he|^\w+)(?:\s+(?:looks?|is|seems?|feels?)|\s*'s)\s+(?:\w+\s+)?"
    r"(?:fine|good|ok(?:ay)?|great|perfect|alright)\b(?!\s+(?:to(?!\s+(?:me|us)\b)|if|when|as|except|once|now)\b)"
)
"""A clause that says a part is fine ("the upper part looks fine"): its direction words name
what is fine, so they ask for no change (unless it is negated: "the height is not fine"). Round 16 (its validation
set): "she's alright on the right, just a bit too high" went RIGHT and "it's alright on the left" RIGHT: "'s" was only
read after a space, and the arm called "she" was no subject here (not in a clause of asking leave: "faster if
that's ok")."""
_MORE_THAN_NEEDED = re.compile(
    r"\s+than\s+(?:(?:it|they|she|he|we|you|the\s+[a-z]+)\s+)?(?:(?:really|actually|ever|strictly)\s+)?(?:needs?|needed|"
    r"necessary|required|requires?|called\s+for|has\s+to|have\s+to)\b")
"""safety9: just after a direction word ("more room than it needs", "faster than necessary"): excess, so the other way."""
_ROOM_HIT = re.compile(r"\b(?:room|space|gap|margin|berth|clearance|distance|buffer|leeway|daylight)\b")
_DISMISSED = re.compile(
    r"(?:^|(?<=[,;:.!?]\s)|(?<=[,;:.!?]))[^,;:.!?]{0,50}?(?:"
    # (not asking leave, round 16: "could we go a bit faster if that's alright" dismissed its own "faster")
    r"(?<!\bif\sthat)(?<!\bif\sthat\s)(?<!\bif\sit)(?<!\bif\sit\s)(?<!\bif\sthis)(?<!\bif\sthis\s)"
    r"\b(?:is|are|'s|'re|seems?|looks?|feels?)\s+(?:(?:all|perfectly|totally|really|just|quite|absolutely|completely)\s+)?"
    r"(?:fine|ok(?:ay)?|good|alright|all\s+right|perfect|great|spot\s+on)(?:\s+(?:by|with)\s+me|\s+as\s+(?:it\s+is|is))?"
    r"|\b(?:doesn'?t|does\s+not|don'?t|do\s+not)\s+(?:really\s+)?matter(?:\s+(?:to\s+me|much|at\s+all))?"
    r"|\b(?:isn'?t|is\s+not|aren'?t|are\s+not|'s\s+not)\s+(?:really\s+)?(?:the|a|an|my)\s+(?:problem|issue|worry|concern|point)"
    r"|\bi\s+(?:don'?t|do\s+not)\s+(?:really\s+)?(?:care|mind)(?:\s+(?:about\s+(?:that|it)|either\s+way|much))?"
    r"|\bi\s+(?:don'?t|do\s+not)\s+(?:really\s+)?(?:care|mind)\s+(?:about|how|which|whether|if)\b[^,;:.!?]{0,40}?"
    r"|\bno\s+matter\s+(?:how|which|what)\b[^,;:.!?]{0,40}?"
    r"|\b(?:is|are)\s+(?:irrelevant|neither\s+here\s+nor\s+there|whatever|up\s+to\s+you)"
    r"|\b(?:whatever|either\s+way|who\s+cares|no\s+matter)"
    r")(?=\s*(?:[,;:.!?]|$|(?:but|just|only|it|its|it's|the)\b))"
)
"""safety9: a dimension dismissed in a clause of its own ("slow and steady is fine, it's just too high", "left or
right doesn't matter, it just needs to go higher", "the height isn't the problem"): its direction words name
what needs no change (the first also slowed; the second asked). Read as spans from the clause's start, since a
clause break inside ("slow | and steady is fine") would leave the word outside (`dismissed_spans`)."""


def dismissed_spans(low: str) -> list[tuple[int, int]]:
    """Where `_DISMISSED`'s clauses stand in `low` (lower-cased, space-normalised), for the clause splitter."""
    return [m.span() for m in _DISMISSED.finditer(low)]


_NO_NEED = re.compile(
    r"\b(?:(?:there'?s\s+|there\s+is\s+)?no\s+(?:need|point|reason)\s+(?:to|for|in)|(?:doesn'?t|does\s+not|don'?t|do\s+not|won'?t)\s+need\s+to|"
    r"needn'?t|need\s+not|without|(?:don'?t|do\s+not)\s+bother)\b"
)
"""A negation that rules a change out without asking for the opposite: "no need to go higher,
just slower" is slower (the height stays), "it needn't go faster" changes nothing. Said of a
way word only ("higher", "left"); "no need to be so close" keeps its complaint."""
_SPEAKER_ACTION = re.compile(
    r"^\W*(?:(?:and|but|so|oh|well|sorry|oops)[,\s]+)?(?:i|we)\s+(?:just\s+|already\s+|accidentally\s+|probably\s+)?"
    r"(?:left|put|set|placed|dropped|spilled|moved|pushed|knocked|forgot|bumped|parked|stacked|shifted|"
    # round 18 (set 18): the speaker's own trip ("we went down the ocean last weekend, hon" went DOWN)
    r"(?:went|drove|came|headed|popped|nipped|go|drive)\s+(?:up|down|over|back)\s+(?:the|to|north|south|town|home)\b)\b"
    r"(?!\s+(?:it|that|this)\s+(?:go|move|come|get)\b)")
"""A clause that says what the speaker did ("i left it on the table", "we moved the cup left"):
its direction words are the speaker's, not a way for the arm."""
_DOUBTED_NEED = re.compile(
    r"\b(?:not\s+(?:sure|convinced|certain)|doubt|(?:don'?t|do\s+not|didn'?t)\s+think|not\s+so\s+sure)\s+(?:that\s+|if\s+|whether\s+)?"
    r"(?:it|we|you|the\s+\w+)\s+(?:really\s+|actually\s+)?(?:needs?\s+to|has\s+to|have\s+to|should|must|ought\s+to|would\s+need\s+to)\b")
"""A doubt that a change is needed: no way to go ("not sure it needs to be any lower")."""
_WAY_WORD = re.compile(r"\w+er|up(?:wards?)?|down(?:wards?)?|left(?:wards?)?|right(?:wards?)?|forwards?|backwards?|back|away|ahead")
_INTENSIFIER_BETWEEN = re.compile(r"\b(?:so|that|this|such|too)\b")
_ADJUST = re.compile(r"\b(?:adjust|chang|fix|tweak|modif|alter|correct|sort\s+(?:it|that|this)?\s*out|redo|improv|tun(?:e|ing)|"
                     r"do\s+something|refin)\w*|\b(?:" + _UNSAID_CHANGE + r")\b")
"""Verbs that ask for some change but say no way: a place word after them is no "closer"
("adjust it near the bowl", "liven it up near the cup")."""
_PLACE_WORDS = frozenset({"near", "past", "by", "around", "beside", "next to", "at", "to", "nearby"})
"""Distance words that only say where: in a description ("it's near the apple now") no wish."""
_PLACE_PREPOSITIONS = _PLACE_WORDS - {"to", "at", "next to"}  # near, past, by, around, beside, nearby
_MANNER_BEFORE = re.compile(
    r"\b(?!(?:closer|nearer|further|farther|rather|never|ever|either|other|over|under|later|after|sooner|nearly|"
    r"only|clearly|really|early|lower|higher|upper|inner|outer|neither|whether|together|hover|linger|wander|corner|"
    r"water|rubber|paper|power|tower|border|matter|order|answer|silver|counter|center|centre|anywhere|everywhere|"
    r"somewhere|there|here|where|more|less|steer|veer|peer|enter|gather|scatter|deliver|wonder)\b)"
    r"(?:[a-z]+(?:ier|er|ly)|hasten|hurry|rush|dawdle|dilly-?dally|amble|saunter|stroll|dash|race|zip|zoom|crawl|creep|plod|"
    # safety10: a light touch is the manner there ("light touch near the apple, slower there" also went CLOSER)
    r"(?:light|soft|gentle|delicate|feather|careful|deft|dainty)[\s-]+touch|chill(?:ax)?(?:\s+out)?)"
    r"\s+(?:a\s+(?:bit|little|touch|tad)\s+)?$")
"""A manner word right before a place preposition: the preposition says where, not "closer"."""
_CAUTION = re.compile(r"\b(?:careful(?:ly)?|cautious(?:ly)?|caution|watch\s+out|look\s+out|mind(?:\s+it)?|take\s+care|gently|"
                      r"easy|steady|(?:hold|holds|holding|held)\s+(?:it\s+)?(?:back|off)|"
                      r"(?:more|extra|some|a\s+bit\s+more|greater)\s+care)\b")
"""Words of caution or restraint: a place word after them says where to take care ("careful near
the cup", "easy near the bowl", "hold back a bit near the apple", "more care near the jug"), not "closer"."""
NEGATION_WINDOW_WORDS = 6
_SCANT = re.compile(r"\b(?:hardly|barely|scarcely|only\s+just|not\s+nearly|nowhere\s+near)\b")
"""Too little of what follows: "it barely clears the cup" wants more room, "it's hardly close to
the apple" wants closer, "it hardly goes up at all" higher. The word keeps its side; a
description frame before it does not flip it (speed idioms such as "barely moving" are read
first)."""
_LESS_AFTER = re.compile(r"\s+(?:(?:it|that|this|them)\s+)?(?:(?:a\s+(?:bit|little|lot)|much|way|far)\s+)?less\b(?!\s+(?:than|of)\b)")
""""Less" after a way word: less of that change ("lower it less", "go up a bit less")."""
_CONTACT_WORD = re.compile(r"(?:touch|brush)")
"""Contact said scant is still contact: "it barely touches the apple" wants further (the frame flips it)."""
_NEGATED_DESCRIPTION = re.compile(
    r"\b(?:it|this|that|you|the\s+(?:arm|robot|motion|movement|path|gripper|tool|spoon))(?:"
    r"(?:'s|'re|\s+is|\s+are|\s+was|\s+were)\s+(?:(?:really|still|just|even|actually)\s+)?not|"
    r"\s+(?:(?:really|still|just|even|always|actually)\s+)?never|"
    r"\s+(?:(?:really|still|just|even|actually)\s+)?(?:is|was|are|were|does|do|did|will|has|had)(?:n'?t|\s+not))\b"
    r"(?!\s+(?:a|an|the)\b)")
"""The motion said not to be or do something ("it isn't close to the apple", "it's not high",
"it never goes left", "it doesn't go near the cup"): a complaint that it is not so, or a remark
that all is well; the words cannot tell, so the axis is made contradictory and it asks."""
_SUPERLATIVE_BY_NEGATION = re.compile(
    r"\b(?:could|can)(?:n'?t|not|\s+not|\s+hardly|\s+barely|\s+scarcely|\s+never)\s+(?:\w+\s+)?be\s+(?:any\s+|much\s+|a\s+lot\s+)?$")
"""As far as can be: "it could hardly be further from the cup", "couldn't be any closer"."""
"""A negation flips direction words up to this many words after it (same clause)."""


@dataclass(frozen=True)
class Hit:
    axis: str
    side: int
    """+1 or -1 after any flip."""
    words: str
    flipped: bool
    weak: bool
    clause: int
    start: int = -1
    """Where the words start in the normalised text (-1: not from the text, e.g. an amount)."""
    fixed: bool = False
    """From an idiom whose meaning is settled by the phrase ("we haven't got all day"): a
    request by its own words, whatever frames it (the matcher's last check reads this)."""


@dataclass(frozen=True)
class Evidence:
    axis: str
    sign: int
    """+1, -1, or 0 when the words disagree."""
    hits: tuple[Hit, ...]

    def explain(self) -> str:
        parts = [f"'{h.words}'" + (" (negated)" if h.flipped else "") for h in self.hits]
        return ", ".join(parts)


def danger_marker(text: str) -> bool:
    """Whether the line closes by saying its danger is none ("..., what could go wrong"): `_DANGER_MARKER`."""
    return _DANGER_MARKER.search(_normalise(text)) is not None


def is_sarcastic(text: str) -> bool:
    """Whether the line opens sarcastically ("oh great, even slower"): its praise is a complaint."""
    return bool(_SARCASM.search(_normalise(text)))


def sarcastic_opener(text: str) -> str | None:
    """The sarcastic opener of a line ("wow,", "oh great,"), or None: it governs every part
    of the line after it, so a compound's parts are read with it."""
    m = _SARCASM.search(_normalise(text))
    return m.group(0) if m else None


def _normalise(text: str) -> str:
    return " ".join(text.lower().replace("\u2019", "'").split())


def _clause_of(text: str) -> list[int]:
    """The clause index of every character."""
    out = [0] * (len(text) + 1)
    clause, last = 0, 0
    for m in _CLAUSE_BREAK.finditer(text):
        for i in range(last, m.start()):
            out[i] = clause
        clause += 1
        last = m.start()
    for i in range(last, len(text) + 1):
        out[i] = clause
    return out


_MODAL_CAN = re.compile(r"(?:\b(?:i|you|we|they|he|she|it|who|that|which|u)\s+(?:\w+ly\s+)?can$)|"
                        r"(?:^\s*can$)", re.IGNORECASE)
_CAN_QUESTION = re.compile(r"\s+(?:you|i|we|it|they|he|she|u|the\s+arm|the\s+robot)\b", re.IGNORECASE)


def _modal(text: str, m: re.Match) -> bool:
    """Whether a match of the name word "can" (a watering can) is the verb: "if you can",
    "can you go higher" (a line with a spray can named every can it said)."""
    if m.group(0).lower() != "can":
        return False
    return bool(_MODAL_CAN.search(text[:m.end()]) or _CAN_QUESTION.match(text, m.end()))


@functools.lru_cache(maxsize=16384)
def name_words(name: str) -> tuple[str, ...]:
    """The words of an object name but articles, lower case. Remembered, as are the patterns
    below: every line reads each of its scene's names several times, and a run of LaTTe samples
    (each with its own names) rebuilt them per line."""
    return tuple(w for w in re.findall(r"[a-z0-9']+", name.lower()) if w not in ("the", "a", "an"))


@functools.lru_cache(maxsize=16384)
def _whole_name_pattern(name: str) -> re.Pattern | None:
    """The whole name, its words joined by spaces or hyphens, maybe plural; None: no words."""
    words = name_words(name)
    return compiled(r"\b" + r"[\s-]+".join(re.escape(w) for w in words) + r"s?\b") if words else None


@functools.lru_cache(maxsize=16384)
def _word_pattern(word: str) -> re.Pattern:
    """One word of a name, maybe plural."""
    return compiled(rf"\b{re.escape(word)}s?\b")


@functools.lru_cache(maxsize=16384)
def _determined_word_pattern(word: str) -> re.Pattern:
    """A one-word name after a determiner ("the sink"); group 1 is the name."""
    return compiled(rf"\b(?:the|that|this|my|your)\s+({re.escape(word)}s?)\b")


def mentions_object(text: str, name: str) -> bool:
    """Whether the text names the object (any word of its name but articles, any case)."""
    text = _normalise(text)
    words = name_words(name)
    return bool(words) and any(not _modal(text, m) for w in words for m in _word_pattern(w).finditer(text))


def named_objects(text: str, names: Iterable[str]) -> list[str]:
    """The objects a text names, strictly enough to tell "several objects" apart.

    A name counts when it appears whole ("tobacco shop"), or by its last word (the head
    noun: "the jug" for "water jug") when that word is not inside a name that appears
    whole: "further from the tobacco shop" does not also name the "shoe shop".
    Remembered per (text, names): the matcher asks it about one line three times."""
    return list(_named_objects(text, tuple(names)))


@functools.lru_cache(maxsize=4096)
def _named_objects(text: str, names: tuple[str, ...]) -> tuple[str, ...]:
    text = _normalise(text)
    names = list(dict.fromkeys(names))
    spans: list[tuple[int, int]] = []
    whole: list[str] = []
    for name in names:
        whole_name = _whole_name_pattern(name)
        if whole_name is None:
            continue
        m = whole_name.search(text)
        if m:
            whole.append(name)
            spans.append(m.span())
    out = list(whole)
    for name in names:
        if name in whole:
            continue
        words = name_words(name)
        if not words:
            continue
        for m in _word_pattern(words[-1]).finditer(text):
            if not any(a <= m.start() < b for a, b in spans) and not _modal(text, m):
                out.append(name)
                break
    return tuple(out)


def object_spans(text: str, names: Iterable[str]) -> list[tuple[int, int]]:
    """Where whole object names of more than one word occur in the (normalised) text:
    their words are the name, not direction words ("upright piano", "top hat")."""
    out = []
    for name in names:
        if len(name_words(name)) < 2:
            continue
        for m in _whole_name_pattern(name).finditer(text):
            out.append(m.span())
    return out


def _one_word_name_spans(text: str, names: Iterable[str]) -> list[tuple[int, int]]:
    """Where a one-word object name follows a determiner ("the sink", "that top"): the name,
    so a direction word it is elsewhere ("sink", "top", "drop") is no direction here."""
    out = []
    for name in names:
        words = name_words(name)
        if len(words) == 1:
            out.extend(m.span(1) for m in _determined_word_pattern(words[0]).finditer(text))
    return out


def mask_objects(text: str, names: Iterable[str]) -> str:
    """The text with every scene object's name replaced by "object" (for the scope check:
    "the upright piano" asks nothing about orientation). Remembered per (text, names): the
    scope, speech-act and last checks each mask the same line."""
    return _mask_objects(text, tuple(names))


@functools.lru_cache(maxsize=4096)
def _mask_objects(text: str, names: tuple[str, ...]) -> str:
    text = _normalise(text)
    for name in sorted(set(names), key=len, reverse=True):
        whole_name = _whole_name_pattern(name)
        if whole_name is not None:
            text = whole_name.sub("object", text)
    return text


def _mentions_object(clause_text: str, object_names: Iterable[str]) -> bool:
    return any(mentions_object(clause_text, name) for name in object_names)


_SIDE_NOUNS = frozenset("""
side sides hand handed edge edges end ends corner corners part parts half bit bits one ones lane wing flank area
region portion section zone direction
""".split())
_FUNCTION_WORDS = frozenset("""
and or of a an the by please now more slightly then but so just some again instead too as at for to in on near past
over under around when while if with there here little tad touch lot is was are be it i you we this that than about
from into onto off up down away further closer still even much very really quite also again first next
maybe perhaps possibly probably though anyway thanks thank cheers ok okay yeah yes no not pls either mate
your my his her our their its me him them us they he she one can could will would should must might do does did
another extra additional half
""".split())
"""Words after a direction word that make it no adjective ("left another 2 cm" read "left" as
the adjective of "another" and asked which way; "right half an inch")."""
_BEFORE_ADJECTIVE = re.compile(r"\b(?:the|a|an|your|my|its|our|their|exactly\s+the|just\s+the)\s+(?:(?:very|far|same)\s+)?$")


_ADJECTIVES = frozenset("right left low high top bottom upper back front fast slow quick rapid speedy swift brisk snappy near "
                        "far closer nearer higher lower faster slower quicker further farther".split())
"""Direction words that may be the adjective of a noun; comparatives too: "a closer look", "a
higher score", "a quicker answer" name no way ("a closer pass", "a slower rate" do: motion nouns)."""
_MOTION_NOUNS = MOTION_NAMES | frozenset("""
angle ascent clearance climb clip descent dip drop enough entry exit flight flyby gear glide hover landing lap leg
lick lift loop margin orbit paths position pull push rise setting speeds stage stretch turn
""".split())
_COMPARATIVES = frozenset("""
tighter wider snappier gentler smoother sooner later earlier more less higher lower faster slower quicker closer nearer
further farther slightly wards
""".split())
_CLAUSE_START = re.compile(r"(?:^|[,;:.!?]\s*)$")


_HEIGHT_VERBS = frozenset("raise raises raised raising lower lowers lowered lowering lift lifts lifted lifting drop drops "
                          "dropped dropping".split())
_ARM_NOUNS = frozenset("""
arm gripper tool hand path trajectory motion movement route height speed pace whole end tip wrist bit little tad touch
notch lot level position point part section middle start rest thing things robot effector nozzle spoon fork camera
clearance gap distance room margin
""".split())


_TIME_NOUNS = {"time", "times", "go", "round", "run", "pass", "attempt", "try", "once", "way", "trip", "cycle", "lap",
               "morning", "afternoon", "evening", "week", "minute", "second", "bit"}
"""Nouns of a time or an attempt: "lower this time", "higher that go" say when, not what is lowered."""


def _height_verb_on_a_thing(text: str, start: int, end: int, names: tuple[str, ...]) -> bool:
    """A height verb whose object is a thing that is neither the arm, its motion nor a scene
    object ("lower the volume", "raise the temperature"): it moves no arm. (A scene object as
    the object is acting on it, which the scope check refuses.)"""
    if text[start:end] not in _HEIGHT_VERBS:
        return False
    m = re.match(r"\s+(?:the|this|that|these|those)\s+([a-z]+)\b", text[end:])
    if m is None:
        return False
    noun = m.group(1)
    if (noun in _ARM_NOUNS or noun in _MOTION_NOUNS or noun in _SIDE_NOUNS or noun in _FUNCTION_WORDS
            or noun in _COMPARATIVES or noun in ("better", "worse", "best", "worst", "safer", "nicer")
            or noun in _TIME_NOUNS):
        return False  # "the lower the better" compares; "lower this time" says when
    object_words = {w for n in names for w in re.findall(r"[a-z0-9']+", n.lower())}
    return noun not in object_words and noun.rstrip("s") not in object_words


_TOWARDS_THE = re.compile(r"\b(?:to|towards?|onto|into)\s+(?:the|your|my)\s+(?:very\s+|far\s+)?$")
"""Before a side word, a way: "to the right" is a way to go, whatever word follows it."""
_NOT_A_NOUN = frozenset("""
rather instead than without because cause cos though although unless until till since whilst while whereas yet nor
either neither anyway anyhow actually otherwise sorry also too not never always again afterwards whenever wherever
""".split())
"""Words after a direction word that are no noun it could describe ("the right rather than up")."""


def _judgement_adjective(text: str, start: int, end: int, names: tuple[str, ...]) -> bool:
    """A direction word as the adjective of a noun that is no side of a thing, no part of
    the motion and no scene object, after an article or opening a clause: "the right idea",
    "on the right lines" (correct), "low battery", "back door", "slow news day". They name no
    direction, and no description frame can flip them ("that's the right idea" is not left)."""
    word = text[start:end]
    if word not in _ADJECTIVES:
        return False
    before = text[:start]
    if not (_BEFORE_ADJECTIVE.search(before) or (_CLAUSE_START.search(before) and word not in _COMPARATIVES)):
        return False  # a comparative opening a clause is a request: "slower thx", "faster overall"
    if word in ("left", "right", "front", "back") and _TOWARDS_THE.search(before):
        return False  # "more to the right rather than up", "shift to the right because ...": a side, the way to go
    m = re.match(r"\s+([a-z]+)\b", text[end:])
    if m is None:
        return False
    noun = m.group(1)
    if noun in _NOT_A_NOUN:
        return False
    if (noun in _SIDE_NOUNS or noun in _FUNCTION_WORDS or noun in _MOTION_NOUNS or noun in _ADJECTIVES
            or noun.endswith("ly") or noun in SINGLE_WORDS or noun in _COMPARATIVES):
        return False
    object_words = {w for n in names for w in re.findall(r"[a-z0-9']+", n.lower())}
    return noun not in object_words and noun.rstrip("s") not in object_words


_ALARM = re.compile(r"whoa|woah|whoah|move\s+it")
"""Cries the lexicon reads as speed when alone ("whoa" slower, "move it!" faster): beside words of another
axis they are about that ("it's too far to the left, move it" also went FASTER)."""


def _spans_whole_names(m: re.Match, taken: list[bool], name_spans: list[tuple[int, int]]) -> bool:
    """Whether every taken character of the match is a scene object's name lying wholly inside it, with
    words of the pattern on both sides: the name is the idiom's object ("it nearly knocks the desk lamp
    over" lost its "knocks", since "knocks ... over" spanned the name), not a word of it."""
    inside = [(a, b) for a, b in name_spans if m.start() < a and b < m.end()]
    return all(any(a <= i < b for a, b in inside) for i in range(m.start(), m.end()) if taken[i])


_SIMILE_HEAD = re.compile(r"\b(?:like|as)\s+(?:a|an|the|some|my|your|his|her)\b")
"""A picture of the manner inside an idiom's words ("it's moving like a snail")."""
_CLAUSE_TURN = re.compile(r"\b(?:but|then|except|although|though|yet|so|and\s+then)\b")
"""A turn after the picture that starts a thought of its own ("like a snail but then races past the cup")."""


def find_hits(text: str, object_names: Iterable[str] = ()) -> list[Hit]:
    """Direction words in reading order, flipped where negated or complained about,
    distance only near objects."""
    text = _normalise(text)
    taken = [False] * len(text)
    names = tuple(object_names)
    name_spans = list(object_spans(text, names))
    for start, end in name_spans:  # "the upright piano", "the ground beetle": a name
        for i in range(start, end):
            taken[i] = True
    clause = _clause_of(text)
    raw: list[tuple[int, int, str | None, int, bool, bool]] = []
    talk: set[int] = set()  # where an idiom of `speed_talk` starts (the `_N_TALK` patterns after `_COMPARED`)
    for k, (pattern, axis, side, weak, fixed) in enumerate(_COMPILED):
        for m in pattern.finditer(text):
            if any(taken[m.start():m.end()]) and not _spans_whole_names(m, taken, name_spans):
                continue
            for i in range(m.start(), m.end()):
                taken[i] = True
            raw.append((m.start(), m.end(), axis, side, weak, fixed))
            if _N_COMPARED <= k < _N_COMPARED + _N_TALK:
                talk.add(m.start())
    singles = _one_word_name_spans(text, names)
    if singles:  # "keep clear of the sink": the sink, not "sink" (down); patterns over the name still count
        raw = [r for r in raw if not any(a <= r[0] and r[1] <= b for a, b in singles)]
    raw.sort()
    if len(raw) > 1 and "like" in text:
        # safety9: a simile of fear after a described manner explains it ("it creeps past the cup like it's scared of
        # it, speed up there" also went CLOSER): no change of its own; alone ("it's like it's scared of the apple") it
        # is the complaint, and stays
        similes = {m.end(): m.start() for m in _FEAR_SIMILE.finditer(text)}
        raw = [r for r in raw if not (r[2] is not None and r[0] in similes
                                      and any(o[2] is not None and o[0] < similes[r[0]] for o in raw))]
    if len(raw) > 1 and "like" in text:
        # asks11: the rest of a picture of the manner is the picture's ("it's moving like a snail out for a sunday
        # stroll": "stroll" is the snail's, and the line asked, the simile's way and the stroll's disagreeing)
        pictures = [r for r in raw if r[5] and r[2] is not None and _SIMILE_HEAD.search(text, r[0], r[1])]
        raw = [r for r in raw if not any(not r[5] and r[2] == p[2] and r[0] >= p[1] and clause[r[0]] == clause[p[0]]
                                         and not _CLAUSE_TURN.search(text, p[1], r[0]) for p in pictures)]
    sides_named = [m.span() for m in _SIDE_REFERENCE.finditer(text)]
    if "left" in text:
        sides_named += [m.span() for m in _REMAINING.finditer(text)]  # "200 picks left": what remains, no side
    raw = [r for r in raw if not any(a <= r[0] and r[1] <= b for a, b in sides_named)]  # "the one on the left"
    raw = [r for r in raw if not (r[2] is not None and not r[5] and (_judgement_adjective(text, r[0], r[1], names)
                                                                  or _height_verb_on_a_thing(text, r[0], r[1], names)))]
    negations = [(m.start(), m.end()) for m in _NEGATOR.finditer(text) if not any(taken[m.start():m.end()])
                 and not _FEARED_BEFORE.search(text, max(0, m.start() - 40), m.start())]
    soft = [(m.start(), m.end()) for m in _NO_NEED.finditer(text)]
    why_not = [m.span() for m in re.finditer(rf"\b{_WHY_NOT}\b", text)]
    complaints = [(m.start(), m.end()) for m in _COMPLAINT.finditer(text)
                  if not any(a <= m.start() < b for a, b in why_not)]  # "why isn't it higher?" suggests, no complaint
    complaints += [(m.start(), m.end()) for m in _DEGREE_JUDGEMENT.finditer(text)
                   if not _MOTION_VERB.search(text[max(0, m.start() - 30):m.start()].split(",")[-1])]
    complaints += [m.span() for m in _SO_THAT.finditer(text)]
    complaints += [m.span() for m in _THIS_DEGREE.finditer(text)]
    if "ing " in text:
        complaints += [m.span() for m in _MOVING_THIS_DEGREE.finditer(text)]
    gerunds = {m.span() for m in _GERUND_DESCRIPTION.finditer(text)}
    complaints += sorted(gerunds)
    given_state = list(_GIVEN_STATE.finditer(text))
    given_room = list(_GIVEN_ROOM.finditer(text))
    exclaimed = [m.span("word" if m.group("word") else "after") for m in _EXCLAMATIVE.finditer(text)]
    liked = bool(exclaimed) and _LIKED.search(text) is not None and not _MOCKED_FEAT.search(text)
    sarcastic = _SARCASM.search(text)
    if sarcastic is None and (tag := _SARCASTIC_TAG.search(text)) is not None and _LETS_JUST.search(text, 0, tag.start()):
        sarcastic = _EMPTY.match(text)  # "let's just skim the table, shall we": the tag is the sarcasm
    unsure_opener = None
    if sarcastic is not None and not _SARCASM_CUE.search(text[sarcastic.end():]) \
            and not _LETS_JUST.search(text, sarcastic.end()) and not _SARCASTIC_TAG.search(text, sarcastic.end()):
        # "great, now go higher" is praise then a request; "great, slower" may be either
        unsure_opener = None if _SINCERE.match(text[sarcastic.end():]) else sarcastic
        sarcastic = None
    sarcasm_end = len(text)
    danger = _DANGER_MARKER.search(text)
    if danger is not None:
        # "oh wonderful, full pelt right past the cup, what could go wrong": the marker makes the line before
        # it certain sarcasm, so its ways are what is not wanted (a bare "oh wonderful," left it unsure)
        sarcastic, unsure_opener = _EMPTY.match(text), None
    if sarcastic is not None or unsure_opener is not None:
        order = _ORDER_SENTENCE.search(text, (sarcastic or unsure_opener).end())
        sarcasm_end = order.start() if order is not None else len(text)
    if danger is not None:
        sarcasm_end = danger.start()
    unsure_closer = None
    if sarcastic is None and unsure_opener is None and (closer := closing_praise(text)) is not None:
        if closer[1] == "sarcastic":
            # "let's go lower and touch the table, genius": the closing praise is sarcasm
            sarcastic = _EMPTY.match(text)
            sarcasm_end = closer[0]
        else:
            unsure_closer = closer[0]  # "faster, great", "lower still, lovely": approval, sarcasm or thanks
    named = named_objects(text, names)
    lone = named[0] if len(named) == 1 else None
    """The one object the line names: a strong distance word in another clause is about it
    ("mind the laptop, give it more space", "it skims the laptop, too close")."""
    clause_texts: dict[int, str] = {}
    for i, c in enumerate(clause[: len(text)]):
        clause_texts[c] = clause_texts.get(c, "") + text[i]
    rejected = max((clause[m.start()] for m in _REJECTION.finditer(text)), default=-1)
    fine = {c for c, t in clause_texts.items() if _FINE.search(t) and not _NEGATOR.search(t)}
    dismissed = [m.span() for m in _DISMISSED.finditer(text)]
    hits: list[Hit] = []
    for start, end, axis, side, weak, fixed in raw:
        if axis is None:
            continue
        c = clause[start]
        if c in fine:
            continue  # "the upper part looks fine": what is fine is no change (`_FINE`)
        if dismissed and any(a <= start < b for a, b in dismissed):
            continue  # safety9: "left or right doesn't matter, ...": a dimension dismissed (`_DISMISSED`)
        if _MORE_THAN_NEEDED.match(text, end) and not any(
                n_end <= start and clause[n_start] == c for n_start, n_end in negations):
            # safety9: more than needed is too much: "the cup gets more room than it needs", "it goes faster than it
            # needs to" (the first went FURTHER): the other way, when said of room or in a description; an order
            # ("go higher than necessary") cannot tell, so it asks
            if (axis == DISTANCE and _ROOM_HIT.search(text[start:end])) or any(
                    a < start and clause[a] == c for a, _ in complaints):
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start, fixed))
            else:
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if c < rejected and fixed:
            described = any(clause[c_start] == c and c_start < start for c_start, _ in complaints)
            if described:
                # "you're giving the cup a wide berth, no need for that": the berth is the problem
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            else:
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if axis == DISTANCE and not _mentions_object(clause_texts.get(c, ""), names) and (weak or lone is None):
            continue
        if axis == DISTANCE and text[start:end] in LOCATIVE and _ADJUST.search(mask_objects(clause_texts.get(c, ""), names)):
            # "adjust it near the bowl": where to change, not "closer" (round 17: not a word of a name, "nearer the
            # tuning peg" read "tuning" as the verb and asked)
            continue
        if axis == DISTANCE and text[start:end] in LOCATIVE and any(
                clause[w.start()] == c for w in _CAUTION.finditer(text, 0, start)):
            # "watch out near the bowl": where to take care, not "closer"; any care word of the clause, not only the
            # line's first ("take it easy there, careful near the kettle" read its "near" as closer: asks10)
            continue
        if axis == DISTANCE and text[start:end] in LOCATIVE and _SPEED_NOUN_BEFORE.search(text, max(0, start - 30), start):
            continue  # safety10: "nerf the speed near the monitor" went CLOSER: the speed there, not "closer"
        if axis == DISTANCE and text[start:end] in _PLACE_PREPOSITIONS and _MANNER_BEFORE.search(text[:start]):
            continue  # "lazier near the cup", "hasten near the apple": a manner at a place, not "closer"
        if axis == DISTANCE and text[start:end] in LOCATIVE and (too := _TOO_SOMETHING_ELSE.search(text[:start])) \
                and clause[too.start()] == c:
            continue  # "too jumpy near the jug": where it is too jumpy, not "too near"
        if _SPEAKER_ACTION.match(clause_texts.get(c, "")):
            continue  # "i left it on the table", "we moved the cup left": what the speaker did, no request
        if weak and axis == DISTANCE and not _MOTION_VERB.search(clause_texts.get(c, "")):
            continue
        flipped = False
        if not _GIVEN_DEGREE.match(text[start:end]) and not (axis == DISTANCE and side < 0 and fixed) and any(
                m.end() <= start and clause[m.start()] == c and len(text[m.end():start].split()) <= NEGATION_WINDOW_WORDS
                for m in (*given_state, *(given_room if axis == DISTANCE else ()))):
            if axis == DISTANCE and text[start:end] in _PLACE_WORDS:
                continue  # safety8: "it left too much space next to the jug": "next to" is where, no way
            if axis == DISTANCE and side > 0 and _NEEDLESS.search(text):
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue  # safety8: the room given is needless (`_NEEDLESS`): closer
            # "it gives the cup a wide berth", "the arm leaves loads of room by the bowl": the idiom of a request said
            # of what the arm does now is the state, wanted or not; the words cannot tell, so it asks (it moved FURTHER)
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if start in talk and (_LIKED_HOW.search(text, max(0, start - 60), start) and not _MOCKED_FEAT.search(text)
                              or unsure_closer is not None and start < unsure_closer
                              and not _TIME_TAKEN.search(text, start, end) or any(
                n_end <= start and clause[n_start] == c and len(text[n_end:start].split()) <= NEGATION_WINDOW_WORDS
                for n_start, n_end in negations) or (_BEFORE.search(text) and not _REDO.search(text))):
            # an everyday speed idiom said negated or of the past ("it never takes forever", "i'm not bored
            # waiting", "the run took a week last time, now it's fine"): a remark, or a wish, the words cannot
            # tell which way (they went faster)
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if fixed and axis == SPEED and _USED_TO.search(text, max(0, start - 40), start):
            # pace9: "it used to zoom about but it's fine now" (went slower): a past habit, the problem or the wish
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if fixed and danger is not None and start < sarcasm_end and axis == SPEED and side > 0 \
                and _PEDAL_IDIOM.search(text[start:end]):
            # "full pelt right past the cup, what could go wrong": as fast as it goes is what is feared
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start, fixed))
            continue
        if fixed and _INTENSIFIED.match(text[start:end]) and _COPULA_NOT_END.search(text[max(0, start - 40):start]):
            # "it isn't too slow": the negated complaint idiom says which way no more
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if fixed and axis == SPEED and _PEDAL_IDIOM.search(text[start:end]) and not _HEAVY_FOOT.match(text, start) and any(
                n_end <= start and clause[n_start] == c and len(text[n_end:start].split()) <= NEGATION_WINDOW_WORDS
                and _NEGATED_IDIOM_CUE.match(text[n_start:n_end]) for n_start, n_end in negations):
            # a speed idiom said negated ("don't go full throttle", "no need to floor it"): its
            # meaning holds inside the idiom, so the line is unsure, not faster (both went faster)
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if fixed and any(
                n_end <= start and clause[n_start] == c and len(text[n_end:start].split()) <= NEGATION_WINDOW_WORDS
                and _NEGATED_ORDER.search(text[:n_end]) and _NEGATED_ORDER.search(text[:n_end]).end() == n_end
                and not re.match(r"\s*be\b", text[n_end:start]) for n_start, n_end in (*negations, *soft)) \
                and not re.match(r"(?:too|way\s+too|far\s+too|so|that|such)\s", text[start:end]) and not _CONTACT.search(text[start:end]):
            # a negated order holding an idiom ("don't hurry it along", "never give the bowl a wide
            # berth"): the idiom keeps its way inside, so the line asks (both were done as said)
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if not fixed and any(clause[m.start()] == c and m.end() <= start and len(text[m.end():start].split()) <= NEGATION_WINDOW_WORDS
                             for m in _DOUBTED_NEED.finditer(text)):
            # "not sure it needs to be any lower", "I doubt it has to go faster": the need is doubted, which
            # says no way to go (its "be any" read as a complaint moved it HIGHER)
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        if not fixed:
            negated = any(
                n_end <= start and clause[n_start] == c and len(text[n_end:start].split()) <= NEGATION_WINDOW_WORDS
                for n_start, n_end in negations
            )
            enough_before = any(  # "not nearly far enough left": the "enough" may come before the word
                n_end <= start and clause[n_start] == c and re.search(r"\benough\b", text[n_end:start])
                and len(text[n_end:start].split()) <= NEGATION_WINDOW_WORDS for n_start, n_end in negations
            )
            if negated and _WAY_WORD.fullmatch(text[start:end]) and any(
                n_end <= start and clause[n_start] == c and len(text[n_end:start].split()) <= NEGATION_WINDOW_WORDS
                and not _INTENSIFIER_BETWEEN.search(text[n_end:start]) for n_start, n_end in soft
            ):
                # "no need to go higher": the change is ruled out, no opposite asked for (`_NO_NEED`)
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if negated and axis in (LATERAL, VERTICAL, DEPTH) and _NO_MORE.search(text[:start]):
                # "no more to the left": stop adding that way, which says no way to go (it moved right)
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if negated and _NO_COMPARATIVE.search(text[:start]) and text[start:end].endswith("er") \
                    and _THAN_AFTER.match(text[end:]):
                # "no closer to the cup than now", "no faster than this": a bound on the change, no way to go
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if negated and (_ENOUGH.match(text[end:]) or enough_before):
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                continue
            if not negated and _ENOUGH_TO_HARM.match(text[end:]):
                # "it dips low enough to brush the table", "near enough to clip the bowl": enough for harm
                # is too much, a complaint (it read as satisfied, and asked)
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if not negated and (_ENOUGH.match(text[end:]) or re.search(r"\benough\s+(?:to\s+the\s+)?$", text[:start])):
                # "that's high enough", "close enough to the cup": satisfied, which says no way to go
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            # the nearest description frame before the word governs it ("it was nicer when it went
            # slower": "it went" after a wish, so nothing flips)
            frame = max(((c_start, c_end) for c_start, c_end in complaints
                         if (c_start < start or (c_start, c_end) in gerunds) and clause[c_start] == c
                         and len(text[c_end:start].split()) <= NEGATION_WINDOW_WORDS), default=None)
            complained = sarcastic is not None and sarcastic.end() <= start < sarcasm_end or (
                frame is not None and not _EXPECTED.search(text[frame[1]:start])
                and not _HYPOTHETICAL.search(text[:frame[0]])
                and not (_BEFORE.search(text) and _REDO.search(text))
            )
            in_exclamative = any(a <= start < b for a, b in exclaimed)
            if in_exclamative and liked:
                # "I love how fast it goes": a description of what is liked, no way to go (`_EXCLAMATIVE`)
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            complained = complained or in_exclamative
            flipped = negated or complained
            if complained and not negated and frame is not None and _past_time(text) \
                    and not _REDO.search(text) and _PAST_FRAME.search(text[frame[0]:frame[1]]):
                # "last time it was further from the jug": the past may be the wish or the problem
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if (unsure_opener is not None and unsure_opener.end() <= start < sarcasm_end
                    or unsure_closer is not None and start < unsure_closer) and not complained:
                # a bare praise opener before a direction word: sincere or sarcastic, the words
                # cannot tell, so the axis is made contradictory and the matcher asks
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if complained and not negated and _PRAISE.search(clause_texts.get(c, "")):
                continue  # "it goes up nicely": a description of what is fine
            if (weak or (axis == DISTANCE and (text[start:end] in _PLACE_WORDS or text[start:end] == "up to"
                                                and not _DEGREE_OF_REACH.search(text, max(0, start - 16), start)))) \
                    and complained and not negated and not in_exclamative:
                # (safety10: "it lumbers up to the cup" went FURTHER: "up to" after a verb of going is where it goes;
                # "right up to", "all the way up to" say how close, and stay)
                continue  # "it goes by the bowl", "it's near the apple now": a place in a description, no wish
            if negated and _DOUBLE_NEGATION.search(text[max(0, start - 40):start]):
                # "it isn't too high": it says all is fine, not which way (`_DOUBLE_NEGATION`)
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            if _LESS_AFTER.match(text[end:]):
                # "lower it less", "go up less": less of that change than before, which may mean
                # undoing some of it or a smaller step; the words cannot tell, so it asks
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            superlative = _SUPERLATIVE_BY_NEGATION.search(text[max(0, start - 40):start])
            if superlative and clause[max(0, start - 40) + superlative.start()] == c:
                # "it could hardly be further from the cup", "couldn't be closer to the bowl": as far, as
                # close as can be, so too far, too close: the way is the other one
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
            scant = [m for m in _SCANT.finditer(text, 0, start) if clause[m.start()] == c
                     and len(text[m.end():start].split()) <= NEGATION_WINDOW_WORDS and not any(taken[m.start():m.end()])]
            if scant and not _CONTACT_WORD.match(text[start:end]) and not any(
                    n_start > scant[-1].end() and n_end <= start and clause[n_start] == c for n_start, n_end in negations):
                # "it's hardly close to the apple", "it barely clears the cup", "barely any higher": too
                # little of the word, so more of it, said in a description or not (`_SCANT`)
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                continue
            said_not = [m for m in _NEGATED_DESCRIPTION.finditer(text, 0, start) if clause[m.start()] == c
                        and len(text[m.end():start].split()) <= NEGATION_WINDOW_WORDS
                        and not _EXPECTED.search(text[m.end():start]) and not any(taken[m.start():m.end()])]
            if said_not and not _HYPOTHETICAL.search(text[:said_not[-1].start()]):
                # "it isn't close to the apple", "it's not high", "it never goes left": a description said
                # negated is a complaint that it is not so, or a remark that all is well; the two flips
                # cancel or not, the words cannot tell, so the axis is made contradictory and it asks
                hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
                hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
                continue
        if c < rejected and not flipped:
            # "go higher, no need for that": a request then its rejection is unsure (`_REJECTION`)
            hits.append(Hit(axis, side, text[start:end], False, weak, c, start))
            hits.append(Hit(axis, -side, text[start:end], True, weak, c, start))
            continue
        hits.append(Hit(axis, -side if flipped else side, text[start:end], flipped, weak, c, start, fixed))
    if any(_ALARM.fullmatch(h.words) for h in hits):
        # "whoa, it nearly clipped the cup": a cry of alarm is about what the line names; it asks for slower
        # only when the line names nothing else ("whoa, too close to the jug" was also read as slower)
        others = {h.axis for h in hits if not h.weak and not _ALARM.fullmatch(h.words)}
        if others - {SPEED}:
            hits = [h for h in hits if not _ALARM.fullmatch(h.words)]
    if " too " in text and len(hits) > 2:
        # safety10: a verb of speed before a way up or down and its "too" ("it races up too high", "it zooms up way too
        # high" went SLOWER and kept the height): the verb is the manner of the rise, the complaint is the height
        manner = {h for h in hits if h.axis == SPEED and not h.fixed and any(
            g.axis == VERTICAL and g.clause == h.clause and g.start == h.start + len(h.words) + 1 and g.words in ("up", "down")
            and any(t.axis == VERTICAL and t.clause == h.clause and t.start > g.start and t.flipped
                    and _TOO_BEFORE.search(text, max(0, t.start - 14), t.start) for t in hits) for g in hits)}
        hits = [h for h in hits if h not in manner]
    if "drag" in text and any(h.axis == VERTICAL and h.side > 0 for h in hits):
        # safety10: "lift it a touch, its dragging" also went FASTER: beside an order to go up, a bare "it's dragging" is
        # along the table, the reason for the height, no speed (beside "put your foot down" it stays the slowness)
        dragging = [h for h in hits if h.axis == SPEED and h.words.endswith("dragging")]
        if dragging and len([h for h in hits if h.axis == SPEED]) == len(dragging) \
                and all(any(v.axis == VERTICAL and v.side > 0 and v.clause != d.clause for v in hits) for d in dragging):
            hits = [h for h in hits if h not in dragging]
    if "other" in text or "opposite" in text:
        # safety10: "the other way" after a way said as the state ("sort of feels a bit far left, nudge it the other way"
        # went LEFT: no frame made "far left" a complaint): the way wanted is the opposite of the word as said, whatever
        # frame did or did not flip it ("too far left, other way" and "go left, no, the other way" alike: right)
        other = _OTHER_WAY.search(text)
        if other is not None and hits:
            k = clause[other.start()]
            hits = [replace(h, side=-(h.side if not h.flipped else -h.side), flipped=True)
                    if h.clause < k and h.axis != BITE and not h.fixed else h for h in hits]
    if "already" in text:
        # safety10: a place said as reached already ("he's up to the mouth already", "it's at the cup already") reports
        # where it is, a complaint of arriving or a note, the words cannot tell (it went CLOSER): both ways, so it asks;
        # a degree before the place ("already too close") is the complaint, and stays
        done = {clause[m.start()] for m in _ALREADY.finditer(text)}
        hits = [g for h in hits for g in (
            (h, replace(h, side=-h.side, flipped=not h.flipped))
            if h.axis == DISTANCE and not h.fixed and h.clause in done and h.words in _REACHED_PLACE
            and not _DEGREE_BEFORE_PLACE.search(text, max(0, h.start - 12), h.start) else (h,))]
    # the bites described are the problem, but a wish says what is wanted ("i wish the bites were bigger",
    # "it would be better if the spoonfuls were fuller"): its size word is the request
    return [Hit(h.axis, -h.side, h.words, True, h.weak, h.clause, h.start, h.fixed)
            if h.axis == BITE and h.fixed and _BITE_DESCRIBED_RE.match(h.words)
            and (_HYPOTHETICAL.search(text[:h.start]) or _IF_ONLY.search(text[:h.start]))
            else h for h in hits]


_OTHER_WAY = re.compile(
    r"\b(?:the\s+)?(?:other|opposite)\s+(?:way|direction|side)(?:\s+(?:round|around))?"
    r"(?=\s*(?:$|[,.!?;]|(?:please|pls|plz|a\s+bit|a\s+little|a\s+tad|a\s+touch|slightly|now|then|instead|then|thanks|"
    r"mate|ok|okay)\b))")
"""A reversal with nothing after it but small words: the opposite of the way said before (not "the other way near
the jug", a part of its own)."""
_SPEED_NOUN_BEFORE = re.compile(r"\b(?:the|its|your|this|that|a|some)\s+(?:speed|pace|tempo|velocity|rate)\s+(?:a\s+(?:bit|little|"
                                r"tad|touch)\s+)?$")
_TOO_BEFORE = re.compile(r"\btoo\s+$")
_DEGREE_OF_REACH = re.compile(r"\b(?:right|all\s+the\s+way|straight|so|too|way|really|very|smack|bang)\s+$")
_FEARED_BEFORE = re.compile(
    r"\b(?:worried|afraid|scared|concerned|nervous|frightened|fear|worry|worries|panicking|paranoid|anxious)\s+(?:that\s+)?"
    r"(?:it|the\s+(?:arm|robot|spoon|gripper|thing)|you|we|it'?ll)\s+$")
"""safety10: a fear that it will NOT do a thing ("i'm worried it won't reach, can it go really close to the cup" went
FURTHER): the thing is what is wanted, so the negation after the fear flips nothing."""
_ALREADY = re.compile(r"\balready\b")
_REACHED_PLACE = frozenset({"near", "past", "by", "beside", "next to", "at", "to", "nearby", "up to", "close"})
_DEGREE_BEFORE_PLACE = re.compile(r"\b(?:too|so|that|this|very|really|way)\s+$")

LIMIT = re.compile(r"(?:^|[,;]\s*|\b)(?:but|though|although|yet|just|only|mind\s+you|and)?\s*,?\s*"
                   r"(?:not|don'?t\s+(?:go|get|make\s+it|be))\s+(?:too|so|overly|that|crazy|super)\s+(?:far\s+|much\s+)?$")
"""What comes just before a word that limits the change said before it: "slower, but not too
slow", "closer to the bowl but not too close", "a bit higher, just not too high"."""


def limits_removed(text: str, hits: list[Hit]) -> list[Hit]:
    """The hits without those that only limit an earlier change on the same axis: "slower,
    but not too slow" asks for slower, within reason, not for faster too (it asked, "opposites").
    A limit is a flipped hit after `LIMIT` in a later clause than an unflipped hit of the
    axis whose side it undoes; the earlier hit keeps the request."""
    out = []
    for h in hits:
        before = text[max(0, h.start - 40):h.start]
        lead = h.words.split()[0] if h.fixed and h.words.split()[0] in ("too", "so") else ""
        if lead:  # an idiom that starts with its degree word: "not too slow" is "not" + the idiom "too slow"
            before, limited = before + lead + " ", True
        else:
            limited = h.flipped
        if limited and h.start > 0 and LIMIT.search(before) and any(
                g.axis == h.axis and not g.flipped and g.side == -h.side and g.clause < h.clause for g in hits):
            continue
        out.append(h)
    return out


_ENDS_CLAUSE = re.compile(r"\s*(?:(?:please|pls|now|still|again|a\s+bit|a\s+little|a\s+tad|then|too|though|instead)\s*)*"
                          r"(?:[,;.!?]|$)")
"""Nothing after a word but degree or politeness words, up to the end of its clause."""
LOCATIVE = _LOCATIVE = frozenset({"near", "past", "by", "around", "close", "beside", "next to", "at", "to", "nearby", "go by",
                                  "approaches", "approaching", "approach", "nearer"})
"""Distance words that only say WHERE when a word of another axis is in the same clause
("don't dawdle near the apple", "creep past the bowl", "go higher near the cup", "dips too
much near the apple"): the change is that axis's, there."""


def read_polarity(text: str, object_names: Iterable[str] = ()) -> dict[str, Evidence]:
    """Per axis: which side the words point to (0: they disagree). Silent axes are absent.

    Remembered per (text, objects): the matcher reads a line and its parts several times
    (scope, compound, decision). The dict is a copy; Evidence is frozen."""
    return dict(_read_polarity(text, tuple(object_names)))


def forget_readings() -> None:
    """Empty the memos of `read_polarity`, of the line's hits, of the objects it names and of
    its masked text (for timing a first reading)."""
    _read_polarity.cache_clear()
    _line_hits.cache_clear()
    _named_objects.cache_clear()
    _mask_objects.cache_clear()


@functools.lru_cache(maxsize=4096)
def _line_hits(text: str, object_names: tuple[str, ...]) -> tuple[Hit, ...]:
    """`find_hits` of a normalised line, remembered: the reading, the particles of place, the
    contrasts and the approval check all start from the same hits."""
    return tuple(find_hits(text, object_names))


_PLACE_AFTER_PARTICLE = re.compile(r"\s+(?:there|here|(?:near|by|past|around|round|beside|next\s+to|close\s+to|at|over|in|on)\s+"
                                   r"(?:the|that|this|her|his|my|your|its|their)\b)")
_PARTICLE_VERB = re.compile(rf"(?:{_MOVING_VERBS}|go|goes|going|come|comes|coming|head\w*|stay\w*|keep\w*|it|them|that|this|"
                            r"everything|things)")


def _locative_particle(text: str, hit: Hit) -> bool:
    """A bare "up", "down" or "back" before a place ("up there", "down by the bowl", "back near the
    jug") that no verb of moving governs (the word before it is none, nor its object: "go up near
    the cup", "move it down there" keep it): it says where, like "over there"."""
    if hit.axis not in (VERTICAL, DEPTH) or hit.words not in ("up", "down", "back") or hit.start < 0:
        return False
    if not _PLACE_AFTER_PARTICLE.match(text, hit.start + len(hit.words)):
        return False
    before = re.search(r"([a-z']+)\s*$", text[:hit.start])
    return before is None or not _PARTICLE_VERB.fullmatch(before.group(1))


_STATE_APPROVAL = re.compile(
    r"\b(?:i\s+(?:really\s+)?(?:like|love|dig)\s+(?:it|that|this)|(?:love|loving)\s+(?:it|that|this)|"
    r"(?:just|exactly|precisely)\s+(?:how|what|the\s+way)\s+(?:i|we)\s+(?:like|liked|want|wanted|asked\s+for|meant|hoped|needed)|"
    r"(?:that'?s|this\s+is|it'?s)\s+(?:more\s+like\s+it|much\s+better|way\s+better|better|perfect|spot\s+on|"
    r"just\s+right|ideal|great|lovely|brilliant)|perfect(?:ly)?|spot\s+on|ideal|nailed\s+it|"
    r"(?:great|good|nice|top|brilliant)\s+(?:job|work|stuff|going)|well\s+done|nicely\s+done|"
    r"(?:much|way|so\s+much|a\s+lot|far|loads)\s+better|better\s+now|more\s+like\s+it|"
    r"there\s+(?:we|you)\s+go|(?:yes|yep|yeah)\s*!|(?<=yes\s)like\s+that|(?:just\s+)?like\s+that(?=\s*(?:[!.]|$))|"
    r"(?:looks?|looking|feels?)\s+(?:so\s+|really\s+)?(?:good|great|right|perfect|lovely|spot\s+on))\b"
)
"""Approval of the motion as it is now ("now it's lower, perfect", "ooh that's fast, I like it",
"nice and slow, just how I like it"): the direction words say what is liked, no way to go."""
_FRAME_CUES = frozenset({"it's", "it is", "it was", "that's", "that is", "that was", "this's", "this is", "this was"})
"""Sarcasm cues that are only a description frame: after a praise opener they say how the motion
is, which with plain way words ("great, it's lower now") is as likely praise as sarcasm."""
_WEAK_APPROVAL = re.compile(r"\b(?:thanks|thank\s+you|thx|cheers|ta|nice|great|good|lovely|excellent|brilliant|awesome|cool|"
                            r"sweet|fantastic|wonderful|superb|marvell?ous|splendid|better|yay|woo+|hooray)\b")
_APPROVAL_NEGATED = re.compile(r"\b(?:not|n't|never|far\s+from|hardly|less\s+than)\s+(?:\w+\s+){0,2}$")
_STATE_REQUEST = re.compile(
    r"\b(?:please|pls|plz|could|can|would|will|should|shall|must|need|needs|want|wanted|wish|let'?s|try|more|less|even|still|"
    # (round 20's negation sweep: "quit being so near the cup, thanks" was an approval)
    r"again|too|enough|bit|tad|touch|notch|little|slightly|smidge|next|not|no|never|don'?t|stop|quit|keep|stay|go|move|make|"
    r"bring|get|take|put|give|push|pull|shift|nudge|raise|lift|if|but|though|although|only|just\s+a|any|same)\b|n't\b|\?|"
    r"(?:^|[,;.!?]\s*|\b(?:now|then|and|so)\s+)(?:drop|slow|speed|hurry|ease|lower)\s+(?:it|down|up|off|things|the)\b"
)
"""What makes a line with approval a request after all: a request frame, an amount, a degree, a
negation, a verb of moving, a contrast ("great job, but slightly faster", "perfect, now go
higher", "looks great, only it's a touch too low")."""
_PLAIN_WAY_WORDS = frozenset({*("up down left right high low higher lower fast slow faster slower quick quicker quickly slowly "
                                "close closer near nearer far further farther away forward forwards back backwards").split()})


def _approves_state(text: str, hits: list[Hit]) -> bool:
    """Whether the line approves the motion as it is now and asks nothing (`_STATE_APPROVAL`,
    not negated, no `_STATE_REQUEST`, not sarcastic), and its direction words are plain way
    words (no idiom, no word of harm: "it crawls past the cup, great job" is sarcasm)."""
    if not hits or any(h.fixed or h.words not in _PLAIN_WAY_WORDS for h in hits):
        return False
    approvals = [m for m in _STATE_APPROVAL.finditer(text) if not _APPROVAL_NEGATED.search(text[:m.start()])]
    strong = bool(approvals)
    if not strong:
        approvals = [m for m in _WEAK_APPROVAL.finditer(text) if not _APPROVAL_NEGATED.search(text[:m.start()])]
    if not approvals:
        return False
    # what is approved is said in a description of the motion ("it's quicker now, thanks"), or, for
    # a strong approval, before it ("closer to the apple, like that"); a bare way word after praise
    # is the next request ("great, now go higher", "ok cool, further from the apple now")
    if not all(h.flipped or (strong and h.start < approvals[-1].start()) for h in hits):
        return False
    sarcastic = _SARCASM.search(text)
    if sarcastic is not None and any(m.group(0) not in _FRAME_CUES for m in _SARCASM_CUE.finditer(text[sarcastic.end():])):
        return False  # "oh great, higher again", "lovely, now it's practically touching the bowl": sarcasm
    rest = text
    for m in reversed(approvals):
        rest = rest[:m.start()] + " " + rest[m.end():]
    return not _STATE_REQUEST.search(rest)


_CONTRAST_MARKER = re.compile(r"\b(?:rather\s+than|instead\s+of|as\s+opposed\s+to)\b|\bnot\b(?=\s+(?:(?:to|towards)\s+the\s+)?\w+\s*(?:[,;.!?]|$))")
_CONTRAST_END = re.compile(r"[,;.!?]|\b(?:and|but|then|so|please|pls)\b")


def _contrast_spans(text: str, hits: list[Hit]) -> list[tuple[int, int, list[Hit]]]:
    """What a contrast sets against a request on another axis ("more to the right rather than up",
    "go faster instead of further from the cup", "move right not down"): (start, end, hits) of the
    contrasted words, from the marker to the end of its phrase. On the same axis the contrast is
    the request itself ("rather than left, go right": the flip says right), so it is not listed."""
    out = []
    for m in _CONTRAST_MARKER.finditer(text):
        end = _CONTRAST_END.search(text, m.end())
        stop = end.start() if end is not None else len(text)
        inside = [h for h in hits if m.start() <= h.start < stop]
        if not inside:
            continue
        requested = {h.axis for h in hits if not (m.start() <= h.start < stop) and not h.weak
                     and not any(a <= h.start < b for a, b, _ in out)}
        if requested and not {h.axis for h in inside} & requested:
            out.append((m.start(), stop, inside))
    return out


def _contrasts_dropped(text: str, hits: list[Hit]) -> list[Hit]:
    """The hits without those a contrast sets against a request on another axis (`_contrast_spans`):
    "more to the right rather than up" asks for right, not for down (it moved DOWN and dropped
    the right)."""
    dropped = [h for _, _, inside in _contrast_spans(text, hits) for h in inside]
    return [h for h in hits if h not in dropped]


def contrasts(text: str, object_names: Iterable[str] = ()) -> list[tuple[int, int]]:
    """Where the (normalised) line sets words against a request on another axis (`_contrast_spans`),
    so the matcher can read it without them: the object of "instead of further from the cup" is no
    place for "go faster"."""
    low = _normalise(text)
    return [(a, b) for a, b, _ in _contrast_spans(low, list(_line_hits(low, tuple(object_names))))]


def approves_state(text: str, object_names: Iterable[str] = ()) -> bool:
    """Whether the whole line approves the motion as it is and asks for nothing (`_approves_state`):
    the matcher's last check reads it on the line, since a part cut from it ("that's way faster" from
    "that's way faster, great job") loses the approval."""
    low = _normalise(text)
    return _approves_state(low, limits_removed(low, list(_line_hits(low, tuple(object_names)))))


def locative_particles(text: str, object_names: Iterable[str] = ()) -> list[tuple[int, int]]:
    """Where the (normalised) line has a bare particle that only says where (`_locative_particle`),
    in a line whose words say the speed's way: "up near the cup, go faster", so the matcher can
    read the line without it (a part cut from the line would lose the speed word that frees it)."""
    low = _normalise(text)
    hits = _line_hits(low, tuple(object_names))
    if not any(h.axis == SPEED and not h.weak for h in hits):
        return []
    return [(h.start, h.start + len(h.words)) for h in hits if _locative_particle(low, h)]


@functools.lru_cache(maxsize=4096)
def _read_polarity(text: str, object_names: tuple[str, ...]) -> tuple[tuple[str, Evidence], ...]:
    by_axis: dict[str, list[Hit]] = {}
    hits = limits_removed(_normalise(text), list(_line_hits(_normalise(text), object_names)))
    hits = _contrasts_dropped(_normalise(text), hits)
    if _approves_state(_normalise(text), hits):
        # "now it's lower, perfect": what is liked is no way to go; the axis is made contradictory, so it asks
        hits = [g for h in hits for g in (replace(h, side=h.side, flipped=False), replace(h, side=-h.side, flipped=True))]
    # a place word in a clause that already says what to change is where it changes ("slow down
    # near the cup", "the path dips too much near the apple", "go higher near the bowl")
    other_clauses = {h.clause for h in hits if h.axis not in (DISTANCE, BITE) and not h.weak}
    hits = [h for h in hits if not (h.axis == DISTANCE and h.clause in other_clauses and h.words in _LOCATIVE)]
    if any(h.axis == SPEED and not h.weak for h in hits):
        # "slow down up there", "down by the bowl it's too fast": a bare particle before a place is
        # where (after the place word it frees is dropped above), in a line that says the speed's way
        low = _normalise(text)
        hits = [h for h in hits if not _locative_particle(low, h)]
    # a clause that only places ("near the apple, it's too close"): its place word is where, when another
    # clause says which way with a word that is no place word
    said_way = {h.clause for h in hits if h.axis == DISTANCE and (h.words not in _LOCATIVE or h.flipped) and not h.weak}
    low_text = _normalise(text)
    lone_place = {c for c in {h.clause for h in hits} if all(
        h.axis == DISTANCE and h.words in _LOCATIVE and not h.flipped
        # "it can go nearer": a comparative that ends its clause is a way, not a place ("nearer the cup")
        and not (h.words.endswith("er") and _ENDS_CLAUSE.match(low_text, h.start + len(h.words)))
        for h in hits if h.clause == c)}
    if said_way:
        hits = [h for h in hits if not (h.clause in lone_place and h.clause not in said_way)]
    for hit in hits:
        by_axis.setdefault(hit.axis, []).append(hit)
    out: dict[str, Evidence] = {}
    for axis, hits in by_axis.items():
        strong = [h for h in hits if not h.weak]
        used = strong or hits
        sides = {h.side for h in used}
        if len(sides) > 1:
            sides = _unsure_resolved(used) or sides
        out[axis] = Evidence(axis, sides.pop() if len(sides) == 1 else 0, tuple(used))
    return tuple(out.items())


def _unsure_resolved(used: list[Hit]) -> set[int] | None:
    """asks10: the one way of an axis whose only disagreement is the double reading of room said as it is (the same
    words read both ways: "it's left a lot of space by the cup", wanted or not) beside a plain order of another
    clause ("..., go nearer"): the order says which reading is meant. None otherwise (the words disagree)."""
    keys = {}
    for h in used:
        keys.setdefault((h.start, h.words), set()).add(h.side)
    unsure = {k for k, v in keys.items() if v == {-1, +1}}
    if not unsure or not all(_ROOM_HIT.search(words) for _, words in unsure):
        return None  # only the room given read both ways; "it's not too slow, go faster" contradicts itself and asks
    pair_clauses = {h.clause for h in used if (h.start, h.words) in unsure}
    others = [h for h in used if (h.start, h.words) not in unsure]
    if not others or any(h.flipped or h.clause in pair_clauses for h in others) or len({h.side for h in others}) != 1:
        return None
    return {others[0].side}


SINGLE_WORDS: dict[str, tuple[str, int]] = {
    **dict.fromkeys(("up", "upwards", "upward", "higher", "high", "raise", "lift", "elevate", "top"), (VERTICAL, +1)),
    **dict.fromkeys(("down", "downwards", "downward", "lower", "low", "bottom", "descend", "drop"), (VERTICAL, -1)),
    **dict.fromkeys(("right", "rightwards", "rightward"), (LATERAL, +1)),
    **dict.fromkeys(("left", "leftwards", "leftward"), (LATERAL, -1)),
    **dict.fromkeys(("forward", "forwards", "front", "ahead", "advance"), (DEPTH, +1)),
    **dict.fromkeys(("back", "backwards", "backward", "behind"), (DEPTH, -1)),
    **dict.fromkeys(("further", "farther", "away", "avoid", "clear", "distant", "apart", "around"), (DISTANCE, +1)),
    **dict.fromkeys(("closer", "close", "near", "nearer", "towards", "toward", "approach", "beside"), (DISTANCE, -1)),
    **dict.fromkeys(("faster", "fast", "quicker", "quick", "quickly", "hurry", "rapidly", "speed"), (SPEED, +1)),
    **dict.fromkeys(("slower", "slow", "slowly", "gently", "carefully"), (SPEED, -1)),
}
"""The lexicon's single words and what they mean: the spellings `typos` corrects towards
(a test checks each one reads as its meaning). "speed" stands for "speed up"."""


def single_words() -> list[tuple[str, str]]:
    """(word, meaning) pairs; words with the same meaning are interchangeable typo targets."""
    return [(w, f"{axis}{side:+d}") for w, (axis, side) in SINGLE_WORDS.items()]


_CARTESIAN = {"up": (VERTICAL, +1), "down": (VERTICAL, -1), "right": (LATERAL, +1),
              "left": (LATERAL, -1), "forward": (DEPTH, +1), "back": (DEPTH, -1)}


def template_side(deformation: str, params: Mapping[str, object]) -> tuple[str, int] | None:
    """The (axis, side) a template moves along, from its deformation; None: no lexicon."""
    if deformation == "cartesian":
        return _CARTESIAN.get(str(params.get("direction")))
    sign = params.get("sign")
    if not isinstance(sign, int | float) or sign == 0:
        return None
    side = 1 if sign > 0 else -1
    if deformation == "object_distance":
        return (DISTANCE, side)
    if deformation == "speed":
        return (SPEED, side)
    if deformation == "bite_size":
        return (BITE, side)
    return None
