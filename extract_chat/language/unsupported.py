"""Requests the feature set cannot express, recognised before any matching.

Why before: the embedding maps whatever names a scene object onto that object's
distance features ("grab the cup" scores high on "Move to cup", "stop at the bowl" on
"Stay away from bowl"), and direction words inside such requests ("tilt the tool to the
left", "drop the apple into the bowl") would make the matcher act. What the deformations
can do is narrow: distance to one object, a shift up/down/left/right/forward/back, the
speed of the whole path or near an object. So the categories below are a short,
explicit list of what they cannot do, each with the words that name it and how to say
it in a reply. A line is refused when any of its parts falls in one; the matcher
offers the parts it can do instead (`Matcher._decide`).

Objects: a request about an object that is not in the scene is never mapped to the
nearest scene object ("further from the mug" must not move away from the cup).
`absent_objects` finds nouns in the object slot of a relation ("from the", "near the",
"avoid the", ...) that name no scene object and are not words for the arm, the path or
the table.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache

from extract_chat.language.abstract_levels import ABSTRACT_NOUNS
from extract_chat.language.patterns import compiled
from extract_chat.language.politeness import POLITE_IF
from extract_chat.language.vocabulary import ARM_AND_SIDES, MOTION_NAMES

_OBJ = r"(?:the|a|an|it|that|this|them|my|your|\w+)"
_NOT_THE_ARM = (r"(?!(?:arm|gripper|tool|hand|path|trajectory|height|speed|pace|motion|movement|whole|end|wrist|"
                r"robot|thing|route|line|level|bar|position|course|stakes|game|temperature|tempo|velocity|rate|clearance|gap|"
                r"margin|distance|room|space|berth|"
                r"bit|little|tad|touch|smidge|notch|lot|few|fraction|hair|couple|half|wee|small|tiny|hint|good|"
                r"brakes?|gas|pedal|accelerator|throttle|"
                # a time or an attempt: "raise this round a bit", "drop this run lower"
                r"time|times|round|run|pass|attempt|try|go|trip|cycle|lap|"
                # figurative things lifted or dropped: "lift the mood", "raise the spirits", "drop the subject"
                r"mood|moods|spirits|morale|atmosphere|vibe|vibes|ban|curse|veil|fog|subject|topic|act|attitude|ante|"
                r"volume|voice|tone|hopes|expectations|standard|standards)\b)")
"""After "lift the" / "push the": what moves is the arm, not a thing ("lift the arm higher")."""

_MOTION_OBJECT = (r"(?:{verb})(?:s|es|ed|ing)?\s+(?:(?:the|its|your|this|that)\s+(?:whole\s+)?(?:motion|movement|move|path|"
                  r"trajectory|run|route|trip|journey|sweep|pass|reach|arc|stroke)|it(?=\s+(?:(?:a\s+)?(?:bit|little|tad|touch|lot)\b|\d|"
                  r"(?:one|two|three|four|five|ten)\s|further|farther|higher|lower|closer|nearer|(?:more\s+)?to\s+the\s+(?:left|right))))"
                  r"\s+(?:off\s+)?(?:(?:a\s+)?(?:bit|little|tad|"
                  r"touch|lot)\s+|(?:\d+(?:[.,]\d+)?|one|two|three|four|five|ten)\s*(?:cm|mm|m|in|inch(?:es)?|centimet(?:re|er)s?|"
                  r"millimet(?:re|er)s?)\s+)?(?:(?:more\s+)?to\s+the\s+(?=left|right))?"
                  r"(?:at|by|near|next|beside|over|under|closer|nearer|further|farther|higher|lower|left|right|"
                  r"on|in|inside|above|below|behind|more|just|right|against|up|from|past|beyond|short\s+of)")
"""An end or a start said with the motion (or "it") as the verb's object: "end the motion next to
the apple", "finish the run closer to the jug", "start the motion by the bowl"; round 12: with an
amount, "start the path 3 cm higher", "start it 3 cm to the right" (both blind sets had it, and it
moved the whole path); round 15's validation set: "end the path 5 cm past the cup" moved closer to the cup."""

_SPEED_WORD = (r"(?:slow\w*|fast\w*|quick\w*|speed\w*|pace|brisk\w*|eas(?:e|y)|gentl\w*|brak\w*|hurr\w*|rush\w*|"
               r"accelerat\w*|decelerat\w*)")
_RUN_PART = (r"(?:(?:at|in|for|during|near|towards?|toward|by)\s+the\s+(?:start|beginning|middle|outset)|at\s+first|early\s+on|"
             r"later\s+on|(?:in|for|during)\s+the\s+(?:first|second|last|final|early|later)\s+(?:half|part|third|stretch|bit|leg|"
             r"section|stage)|(?:towards?|toward)\s+the\s+middle|halfway\s+(?:through|along)|"
             # the part as the verb's object: "speed the middle bit up", "slow the last part down"
             r"(?:the|that|this)\s+(?:first|second|last|final|early|later|middle|opening|closing|starting|end|tail)\s+"
             r"(?:half|part|third|stretch|bit|leg|section|stage|portion|segment|quarter))\b")
"""Speed words and a part of the run in time: together, a speed profile ("ease off at the
start", "slow the last part down"); a height word with a part of the path ("it sags in the
middle") is a shift, not this."""

_WAY_LEG = r"(?:on|for)\s+the\s+way\s+(?:down|up|back|in|out|over|there|across|home)\b"
"""One leg of the run ("on the way down"): a speed said for it is a speed over time."""
_DONE = (r"(?:once|after|when|as\s+soon\s+as|the\s+moment|by\s+the\s+time)\s+(?:you|it|we|the\s+(?:arm|robot|motion|"
         r"movement|run|path|move|trip))(?:'ve|'re|'s|\s+have|\s+has|\s+are|\s+is|\s+get|\s+gets|\s+got|\s+were|\s+was)?\s+"
         r"(?:all\s+|completely\s+|fully\s+|finally\s+)?(?:done|finished|complete[ds]?|arrived|there|(?:over|through)"
         r"(?!\s+(?:the|a|an|it|that|this|my|your|with)\b))\b|"
         r"(?:once|after|when|as\s+soon\s+as)\s+(?:you|it|we)\s+(?:finish|complete|arrive|wrap\s+up)(?:es|s|d|ed)?\b|"
         r"^\s*(?:once|after|when)\s+(?:that|this)(?:'s|\s+is|\s+has\s+been|\s+was)\s+(?:all\s+)?(?:done|finished|over|complete)")
"""A clause of completion, with any subject: the motion is over ("once you're done", "after
you've finished", "when the run is complete", "once that's done" opening the line): what
follows is a motion after the goal. ("After that" alone, between two changes, is "then".)"""

_RUN_VERB = (r"(?:run|ran|play|do|did|done|go|went|trace|follow|take|took|drive|perform|execute|travel|ride|rode|walk|repeat|"
             r"replay|redo|make)(?:s|es|ed|ing)?")
_PATH_NOUN = (r"(?:the|this|that|your|its|my)\s+(?:(?:whole|entire|full|same|complete|usual|current|last)\s+)*(?:path|route|motion|"
              r"movement|trajectory|thing|run|move|trip|journey|sequence|sweep|pass|approach|course)")
_OTHER_WAY = (r"(?:backwards?|in\s+reverse|the\s+other\s+way(?:\s+(?:round|around))?|the\s+wrong\s+way\s+(?:round|around)|"
              r"in\s+the\s+(?:opposite|other|reverse)\s+direction|from\s+(?:the\s+)?end\s+to\s+(?:the\s+)?(?:start|beginning)|"
              r"(?:starting\s+)?from\s+the\s+(?:end|goal|finish))")
_BACKWARDS_RUN = (rf"{_RUN_VERB}\s+{_PATH_NOUN}\s+(?:\w+\s+)?{_OTHER_WAY}|"
                  # with "it" only verbs of performing: "take it backward" shifts it
                  rf"(?:run|ran|play|do|did|replay|redo|repeat|perform|execute|trace)(?:s|es|ed|ing)?\s+(?:it|that|this)\s+"
                  rf"(?:\w+\s+)?{_OTHER_WAY}|"
                  rf"{_PATH_NOUN}\s+(?:but\s+|only\s+|just\s+)?{_OTHER_WAY}|"
                  r"(?:same|that|this)\s+(?:path|route|motion|movement|trajectory)\s+(?:but\s+)?(?:going\s+)?(?:the\s+other\s+way|"
                  r"in\s+the\s+(?:opposite|other|reverse)\s+direction|backwards?)")
"""The motion run the other way: the verb's object is the motion, so "backwards" is the order of
its points, not a way to shift it ("run the whole path backwards", "play it in the opposite
direction", "the route backwards from the goal"). "Move it backwards" shifts it (no run verb)."""

_TIP = (r"(?<!\bthe\s)(?<!\ba\s)(?<!\btop\s)(?<!\bhot\s)(?<!\bquick\s)tip(?:ping)?\s+(?:it|them|that|this|the|your|my|her|his|some|"
        r"everything|over|out|in|forward|back|up|down|sideways)\b")
"""Tipping the tool or what it holds, asked ("tip the spoon in", "tip it over"): an orientation.
"The tip of the spoon", "a quick tip:" are nouns, "it tips over easily" says what a thing does."""
_TOOL_WORK = (r"(?:dip|dunk|ladle|spear|stab|skewer|mash|dollop|smear|sprinkle|swirl|dab|spoon)(?:s|ped|ping|ed|ing)?\s+"
              r"(?:(?:the|a|an|some|your|my|her|his)\s+" + _NOT_THE_ARM + r"[a-z]+|(?:it|them|some)\s+(?:in|into|inside)\b)")
"""Work done with the tool on a thing: "dip the spoon into the bowl", "dunk it in", "spear a
piece". "Dip lower", "dip down a bit", "dip the arm lower" are heights."""
_INTO_OBJECT = (r"(?:^|[,;.!?]\s*|\b(?:and|then|please|now|just|also|so)\s+)(?:go|move|lower|bring|put|come|get|push|sink|descend|"
                r"head|slide|plunge|drive|steer|guide|ease|take|set|press|dip|dunk|tip|lean|reach|drop)(?:s|es|ed|ing)?\s+"
                r"(?:(?:it|the\s+\w+|down|right|all\s+the\s+way|straight|further|deeper|a\s+bit|a\s+little)\s+)*"
                r"(?:into|onto|inside(?:\s+of)?|in\s+to|on\s+to)\s+(?:the\s+|that\s+|this\s+|my\s+|your\s+|her\s+|his\s+)?object\b")
"""A move asked to end in or on a scene object (its name masked to "object"): "lower it into the
cup", "move down onto the apple", "go inside the bowl" is contact, not a distance. Only as a
request opening its clause: "it nearly went into the bowl" and "don't go into the jug" are not."""

_NOT_A_TIME = (r"(?!\s+(?:then|now|(?:next\s+|this\s+|the\s+end\s+of\s+)?(?:christmas|easter|tomorrow|tonight|"
               r"midnight|noon|lunch|dinner|teatime|monday|tuesday|wednesday|thursday|friday|saturday|sunday|week|month|year|"
               r"spring|summer|autumn|winter|morning|evening|the\s+weekend)\b))")
"""After "by": no time ("finish by then", "we'll finish by Christmas": round 19, set 19, refused as an end point)."""
_PLACE_COMPLEMENT = (r"(?:from|at(?!\s+(?:once|last|least|most|first|all|(?:a|the\s+same)\s+(?:time|rate|pace|speed)))|"
                     r"on(?!\s+(?:time|schedule|cue|its\s+own))|onto|into\s+(?:the|that|this)|by(?!\s+(?:\d|half|a\s+))" + _NOT_A_TIME + r"|near|nearer|next\s+to|beside|over|above|under|below|behind|"
                     r"on\s+top\s+of|in\s+front\s+of|alongside|closer|further|farther|higher|lower|more\s+to|to\s+the\s+(?:left|right)|"
                     r"somewhere|elsewhere|anywhere|(?:a\s+)?(?:different|new|other)\s+(?:spot|place|point|position|location|side)|"
                     r"another\s+(?:spot|place|point|position|location))\b")
"""Where a motion starts or ends, said after the verb (not a time: "finish in half the time", "end at
once", "start on cue", "finish by then", "we'll finish by Christmas": round 19, set 19, refused as an end point)."""
_VERB_TAIL = r"(?:\s+(?!(?:and|but|then|while|or|so|faster|slower|quicker)\b)[a-z']+){0,3}?\s+"
"""Up to three words between a verb of starting or ending and its place ("start its run next to
the jug", "wrap up the motion on top of the bowl", "set off from", "finish up over the apple")."""
_START_VERB = (r"(?:start(?:s|ed|ing)?|begin(?:s|ning)?|began|commenc\w+|launch(?:es|ed|ing)?|"
               r"(?:kick|set|head|push|take|tee|lead)(?:s|ed|ing)?\s+(?:off|out)|depart\w*|originat\w+|embark\w*)")
_END_VERB = (r"(?:end(?:s|ed|ing)?|finish(?:es|ed|ing)?|wrap(?:s|ped|ping)?\s+(?:up|things\s+up)|terminat\w+|"
             # (round 15: "settle it lower", "let it settle a little lower" ask the height, no end: both were refused)
             r"conclud\w+|land(?:s|ed|ing)?|settl(?:e|es|ed|ing)(?!\s+(?:it\s+)?(?:(?:a\s+)?(?:bit|little|touch|tad|hair|smidge|"
             r"fraction)\s+)?(?:lower|higher|deeper)\b)|park(?:s|ed|ing)?|wind(?:s|ing)?\s+up|wound\s+up|"
             r"touch(?:es|ed|ing)?\s+down|sign(?:s|ed|ing)?\s+off|clos(?:e|es|ed|ing)\s+out|"
             r"(?:come|comes|coming|came)\s+to\s+(?:a\s+)?(?:rest|stop|halt))")
_NOT_A_NOUN = (r"(?<!\bthe\s)(?<!\bits\s)(?<!\bthat\s)(?<!\bthis\s)(?<!\ba\s)(?<!\bone\s)"
               r"(?<!'s\s)(?<!\bis\s)(?<!\bwas\s)(?<!\bare\s)(?<!\bbeen\s)(?<!\bsits\s)(?<!\bstays\s)")
"""Before a verb of starting or ending: "the end near the cup" is a part of the path, and "it's parked
on the jug" the state it is in now (too close), no new end."""
"""Verbs of starting and ending a motion, with their particles ("kick off", "set out", "wrap up"):
with a place after them (`_PLACE_COMPLEMENT`), a new start or end point, whatever the verb."""

_PART_SAID = (r"(?:\s+of\s+(?:the|its|this|that)\s+(?:whole\s+)?(?:path|motion|movement|run|trajectory|move|route|arc|"
              r"sweep|reach))?(?:\s+(?:should|could|must|needs?|has|ought|would|wants?|is|was|looks|seems|feels|might|can)|\s*'s)\b"
              r"(?:\s+[a-z']+){0,5}?\s+")
"""After "the start" / "the end" as a subject: a modal or a copula and up to five words, before what is said of it."""
_END_PLACE_SAID = (r"(?:\s+of\s+(?:the|its|this|that)\s+(?:whole\s+)?(?:path|motion|movement|run|trajectory|move|route|arc|"
                   r"sweep|reach))?\s+(?:should|could|must|needs?|has|ought|would|wants?|is|'s|was|looks|seems|feels|sits|"
                   r"might|can)\b(?:\s+[a-z']+){0,5}?\s+(?:further|farther|higher|lower|closer|nearer|left|right|forwards?|"
                   r"backwards?|back|up|down|over|away|out|in\s+front|behind|above|below|next\s+to|beside)\b")
"""After "the start" / "the end" as a subject: a modal or a copula, then a place within four words (a new start or
end point, not the speed of that part: "the end should be slower" is a speed profile, read there)."""

_TIME_SO_FAR = (r"(?!\s+(?:now|recently|lately|today|yesterday|just\s+now|a\s+(?:minute|moment|second|while|bit)\s+ago|"
                r"this\s+(?:morning|afternoon|evening|week|point|run|time)|last\s+(?:\w+)|the\s+last\s+(?:\w+\s+)?(?:run|pass|"
                r"time|go|try|few|couple|minute|day|week|update|change))\b)")
"""scope9: after "until" / "till", a time up to now ("up until now it was fine", "till recently", "until the last
run"): how it went so far, said as context, no condition the path should wait for ("wait until she's ready")."""

ABSENT = "object not in the scene"
"""How `MatchResult.unsupported` names an object the scene lacks ("object not in the scene: 'kettle'"): the dialogue's
answer to a refusal and the learned reader's second reading read it back, so it is written in one place."""
LIMIT = "limit"
"""The category of a limit ("no faster than this"): no change, so the learned reader offers none for it."""
SPEED_PROFILE = "speed profile"
"""The category of a speed over time ("speed up gradually"): made of comparatives, so it is looked for again in the
line a bite's words were masked in."""

_PASSING_THING = r"(?!\s+(?:it|you)\s+(?:pass(?:es)?|go(?:es)?\s+(?:past|by|over|round|around|near))\s+(?:the|that|this)\b)"
"""Round 19's sweep: "speed up as it passes the cup" is the speed near the cup, no speed over time (it was refused; "speed
up as it goes" stays a profile)."""

CATEGORIES: tuple[tuple[str, str, str], ...] = (
    # (category, what the reply says it cannot do, pattern)
    ("grasp", "grasp or pick up objects",
     r"\b(?:grab|grabs|grabbing|grasp\w*|seize|clutch|take\s+hold|get\s+hold|hold\s+on\s+to|"
     # lifting, holding or carrying a thing (not the arm): "lift the cup", "while holding the bowl"
     # (the spoon or fork lifted is the feeding tool's height: "lift the spoon a bit higher" was a grasp)
     r"(?:lift|rais|hoist)(?:s|e|es|ed|ing)?\s+(?:up\s+)?(?:the|a|an|that|this|my)\s+(?!(?:spoon|fork)\b)" + _NOT_THE_ARM + r"\w+|"
     r"(?:hold|carr(?:y|ie))(?:s|e|es|ed|ing)?\s+(?:up\s+)?(?:the|a|an|that|this|my)\s+" + _NOT_THE_ARM + r"\w+"
     # scope9: a thing held at a distance is the room given it ("it holds the jug at arm's length, get nearer")
     r"(?!(?:\s+[a-z]+)?\s+at\s+(?:(?:an?\s+)?arm'?s'?[\s-]*length|a\s+distance|bay))|"
     r"hold(?:s|ing)?\s+(?:it|them)\s+(?:steady|tight(?:ly)?|firm(?:ly)?)|"
     # (round 23, set 23 after its measurement: "it's sort of slow near the water jug, could it pick up there" was refused
     # as a grasp: up there is where, and no thing is picked up)
     r"pick(?:s|ed|ing)?\s+up\s+(?!(?:the\s+)?(?:pace|speed|steam|tempo|rate)\b|(?:there|here|again|now|please|a\s+bit|a\s+little)\b)" + _OBJ + r"|pick(?:s|ed|ing)?\s+" + _OBJ + r"(?:\s+\w+)?\s+up(?!\s+(?:a\s+(?:notch|gear|bit|little|tad|touch|smidge)|some|slightly|"
     r"[^.!?]*\b(?:pace|speed|tempo)))|"
     # round 14: fastening the tool to a thing ("clip onto the carabiner" moved the path AWAY: "clip" reads as grazing)
     r"(?:clip|hook|latch|clamp|fasten|attach|lock)(?:s|es|ed|ped|ping|ing)?\s+(?:it\s+|yourself\s+)?(?:onto|on\s+to)\s+|"
     r"(?:attach|fasten|clip|hook)(?:es|ed|ped|ing|ping|s)?\s+(?:it|the\s+\w+)\s+to\s+(?:the|a|that|this)\s+|"
     # round 19 (val19): a thing taken by its part ("can it take the water jug by the handle?" moved CLOSER to the jug)
     r"(?:take|takes|taking|took)\s+(?:the|a|an|that|this|my)\s+" + _NOT_THE_ARM
     + r"\w+(?:\s+(?!(?:way|route|path|line)\b)\w+)?\s+by\s+(?:the|its)\s+"
     r"(?:handle|rim|lid|neck|stem|edge|side|base|top|ear|spout|strap)|"
     r"grip\s+(?:the|it|that|this))\b"),
    ("release", "release or put down objects",
     r"\b(?:release\w*|let\s+go|let\s+(?:it|them|that|this)\s+(?:drop|fall)|drop(?:s|ped|ping)?\s+(?:the|a|an|that|this)\s+" + _NOT_THE_ARM + r"\w+|"
     r"drop(?:s|ped|ping)?\s+it\s+(?:in|into|on|onto|off)|"
     # round 19 (set 19): a thing left at a place ("lower the spoon, then drop it by her mouth" went LOWER, half the line)
     r"drop(?:s|ped|ping)?\s+it\s+(?:by|at|near|beside|next\s+to)\s+(?:the|her|his|their|my|your)\s+|put\s+(?:it|the\s+\w+(?:\s+\w+)?|that)\s+down|"
     r"set\s+(?:it|the\s+\w+)\s+down|place\s+(?:it|the)|"
     # putting a thing somewhere: "leave the cup on the table", "dump it in the bowl"
     # "drop it down a tad" is a height change: "down" with an amount after it is the arm's way; so is "drop it down"
     # after a clause that says why (val15: "it's running a course too high, drop it down" was refused); alone it
     # stays a release
     r"(?!(?<=[,;.]\s)drop\s+it\s+down\s*(?:[,;.!?]|$))"
     r"(?:put|set|leave|lay|rest|deposit|dump|drop)(?:s|ped|ping)?\s+(?:it|them|that|this|the\s+\w+(?:\s+\w+)?)\s+"
     r"(?:down(?!\s+(?:a\s+)?(?:bit|little|tad|touch|notch|smidge|hair|fraction|few|lot|some|lower|more|further|slightly|course|level|\d))|"
     r"on|onto|in|into|inside|there|here|next\s+to|beside)|drop\s+off)\b"),
    ("gripper", "open or close the gripper",
     r"\b(?:(?:open|close|shut)\w*\s+(?:up\s+)?(?:the\s+|your\s+)?(?:gripper|hand|claw|fingers|jaws)|clamp\w*|"
     r"gripper\s+(?:\w+\s+)?(?:open|closed?|shut)|grip\b|(?<!\ba\s)(?<!\btight\s)(?<!\bgetting\s)(?<!\bgets\s)(?<!\bget\s)(?<!\bgot\s)(?<!\bbeing\s)(?<!\bbeen\s)(?<!\bis\s)(?<!'s\s)squeez\w*\b(?!\s+(?:past|by|through|between|around|round|in\s+between|beside|under|over)\b)|(?<!\ba\s)pinch\w*(?!\s+(?:back|off|of)\b)|"
     # scope10: "loosen up" with no hold after it relaxes the path's room ("loosen up round the cup, too tight")
     r"loosen\w*(?!\s+up\b(?!\s+(?:(?:the|your|its|that|on\s+the|on\s+your)\s+)?(?:grip|gripper|hand|fingers|claw|jaws|hold)\b)))"),
    ("orientation", "change the tool's orientation",
     # (round 20, val20: "faster than a twister across red dirt" is a storm, no twist)
     # (round 20, set 20 after its measurement: "closer to the windlass and turn it": a turn of the thing or the tool,
     # said bare; "turn it down", "turn it left" are read elsewhere)
     # (round 22, set 22 after its measurement: "lower the spoon and turn it sideways" lowered it)
     r"\bturn\s+(?:it|them)(?=\s*(?:[.!]|$)|\s+(?:over|round|around|upside|sideways|side\s*on|on\s+its\s+side|a\s+(?:bit|little|quarter|half)|slightly|90|180)\b)|"
     r"\b(?:rotat\w*|(?<!full\s)tilt\w*|spin(?:s|ning)?(?!\s+(?:right\s+)?(?:past|by|through|along|round\s+the\s+object))|twist(?!ers?\b)\w*|orient\w*|upright|"
     r"(?:turn|roll|angle|flip|aim)(?:s|ed|ing)?\s+(?:the\s+|your\s+)?(?:wrist|tool|gripper|hand|end\s+effector|camera|head|tip)|"
     r"upside\s+down|facing\s+(?:forward|down|up|back|away|left|right|the|towards?)|"
     r"(?:wrist|tool|gripper|hand|end\s+effector|camera)\s+(?:\w+\s+){0,2}(?:point\w*|facing|level|angled|tilted|still)|"
     r"point(?:s|ed|ing)?\s+(?:the\s+)?(?:tool|gripper|hand|camera|wrist|end\s+effector|tip|nozzle|head|nose|fingers|claw)|"
     # round 18 (set 18): "point the end towards the sonar console" went CLOSER to it
     r"point(?:s|ed|ing)?\s+(?:the\s+|its\s+)?(?:end|spoon|front|business\s+end)(?=\s+(?:at|towards?|to|down|up|away|"
     r"straight|more)\b)|"
     r"yaw\w*|pitch(?:es|ed|ing)?\s+(?:it\s+|the\s+\w+\s+)?(?:up|down|forward|back)|"
     r"angle\s+(?:the|it)|face\s+the\s+(?:camera|tool|gripper)|hold\s+it\s+level|" + _TIP + r"|keep\s+it\s+level|"
     # round 16 (val16): the tool held flat ("closer to her mouth and keep the spoon flat" moved closer only)
     r"(?:keep|hold|have)s?\s+(?:it|the\s+(?:spoon|fork|tool|gripper|hand|tip|head|nozzle|camera|scoop|blade))\s+"
     r"(?:(?:nice\s+and|dead|perfectly|completely)\s+)?(?:flat|level|horizontal|vertical|upright|tilted|angled)\b(?!\s+with\b)|"
     r"\w+\s+the\s+wrist|wrist|flip(?:s|ped|ping)?\s+(?:it\s+|that\s+|this\s+|them\s+|the\s+\w+\s+)?over|twirl\w*|pirouett\w*|"
     r"(?:aim|point)(?:s|ed|ing)?\s+(?:it\s+)?(?:at|towards?)\s+(?:the|it|that|this|my|your|her|his)\b|"
     # safety8: which way the tool points, with any subject: "keep it pointing straight down", "make sure it points
     # down", "keep the tool aimed downward" (the "down" moved the path DOWN)
     r"(?:point|aim|angl|fac)(?:s|es|ed|ing|e)?\s+(?:(?:straight|directly|right|vertically|more|dead|exactly|perfectly|"
     r"squarely|always)\s+)?(?:down|up|downwards?|upwards?|forwards?|sideways|away|outwards?|inwards?)\b"
     r"(?!\s+(?:to|towards?|at|from|near|by|the|a|an|and|then)\s+(?:the\s+)?object\b))\b"),
    ("start point", "move the start point",
     r"\b(?:" + _MOTION_OBJECT.format(verb=r"start|begin|commence|launch") + r"|(?:keep|leave|hold)(?:s|ing)?\s+the\s+(?:start|beginning|start\s+point|first\s+point)\s+(?:where|in\s+place|"
     r"fixed|the\s+same|put|as\s+it\s+is|unchanged|alone)|start(?:s|ing)?\s+(?:from|at|point|position|off\s+(?:at|from))|starting\s+(?:point|position|pose)|"
     r"start(?:s|ing)?\s+(?:(?:a\s+)?(?:bit|little|tad|touch|lot)\s+|(?:\d+(?:[.,]\d+)?|one|two|three|four|five|ten)\s*"
     r"(?:cm|mm|m|in|inch(?:es)?|centimet(?:re|er)s?|millimet(?:re|er)s?)\s+)?(?:(?:so|too|as|that)\s+far\s+)?(?:(?:more\s+)?to\s+the\s+)?(?:further|farther|higher|lower|closer|nearer|more|"
     r"left|right|forward|back|over|out|behind|in\s+front|above|below|next)\b|"
     r"begin(?:s|ning)?\s+(?:from|at|the\s+motion|(?:(?:a\s+)?(?:bit|little|tad|touch|lot)\s+)?(?:(?:more\s+)?to\s+the\s+)?(?:closer|further|farther|"
     r"higher|lower|nearer|near|next|beside|by|left|right|forward|back|over|behind|in\s+front|above|below|on|close))|where\s+it\s+starts|"
     r"the\s+start\s+(?:point|position)|start\s+point|start(?:ing)?\s+(?:spot|place|location|pose)|"
     r"first\s+(?:point|spot|waypoint|position)|"
     # safety8: the start as the subject, said where it should be: "the beginning should be further left", "the start
     # of the path needs to be a bit higher" (it moved the whole path)
     r"(?:the|its)\s+(?:very\s+)?(?:start|beginning|begining|starting\s+bit|outset)" + _END_PLACE_SAID + r"|"
     + _NOT_A_NOUN + _START_VERB + _VERB_TAIL + _PLACE_COMPLEMENT
     + r")\b"),
    ("end point", "move the end point or the goal",
     r"\b(?:" + _MOTION_OBJECT.format(verb=r"end|finish|stop|terminate|conclude|complete") + r"|end(?:s|ing)?\s+(?:up|at|point|position|next|over|near|beside|by|closer|further|higher|lower|on|in|under|"
     r"inside|right|just)"
     # round 21 (val21): how a thing will turn out is no end point ("this'll end in tears, ... slow it down")
     r"(?!\s+(?:tears|disaster|a\s+(?:disaster|mess|crash|catastrophe)|catastrophe|trouble|grief|misery|the\s+bin|badly|"
     r"well|in\s+tears|up\s+(?:in\s+tears|broken|smashed|a\s+mess)))|"
     # where the motion comes to rest: "come to rest beside the bowl", "settle next to the cup", "wind up near it"
     r"com(?:e|es|ing)\s+to\s+(?:a\s+)?rest|settl(?:e|es|ed|ing)\s+(?:down\s+)?(?:next|near|by|beside|on|in|at|over|above|"
     r"under|close|right|just)|(?:finish(?:es|ed|ing)?|wind(?:s|ing)?|wound)\s+up\b|"
     # the end kept where it is while the rest moves: "shift it up but keep the end where it is"
     r"(?:keep|leave|hold)(?:s|ing)?\s+the\s+(?:end|goal|target|finish|end\s+point|destination|last\s+point)\s+(?:where|in\s+place|"
     r"fixed|the\s+same|put|as\s+it\s+is|unchanged|alone)|"
     r"endpoint|end\s+point|finish(?:es|ing)?\s+(?:at|over|near|beside|by" + _NOT_A_TIME + r"|the\s+motion|closer|higher|lower|next|further|"
     r"farther|left|right|more|in\s+front|behind|above|below)|"
     r"end(?:s|ing)?\s+(?:a\s+)?(?:bit|little|tad|touch|lot)\s+(?:further|farther|higher|lower|closer|more|left|right|"
     r"forward|back)|"
     # round 21 (val21): the end moved by an amount ("end 5 cm further right, ayuh" moved the whole path right)
     r"(?:^|(?<=[,;.!?]\s)|(?<=\bthe\s))end(?:s|ing)?\s+(?:up\s+)?\d+(?:\.\d+)?\s*(?:mm|cm|m|millimet\w+|centimet\w+|inch\w*|"
     r"met(?:er|re)s?)\s+(?:further|farther|higher|lower|closer|nearer|more|left|right|forwards?|back|up|down)|"
     r"goal\s+(?:position\s+)?(?:further|closer|higher|lower|left|right|should)|(?:move|shift|put|change)\s+the\s+"
     r"(?:goal|target|destination|end)|the\s+(?:target|destination)\s+(?:should|must|is)|instead\s+of\s+the\s+end|"
     r"final\s+(?:position|point|pose)|(?:last|final|ending|end)\s+(?:point|spot|place|location|pose|position|waypoint)|"
     # safety8: the end as the subject, said where it should be: "the end should be lower", "the end of the motion
     # needs to be further right"
     r"(?:the|its)\s+(?:very\s+)?(?:end|ending|finish)" + _END_PLACE_SAID + r"|"
     r"where\s+it\s+(?:lands|ends|stops|finishes)|land(?:s|ing)?\s+(?:a\s+bit|spot|point|further|closer|higher|lower|"
     r"left|right|to|on|next|near|by)|"
     + _NOT_A_NOUN + _END_VERB + _VERB_TAIL + _PLACE_COMPLEMENT
     + r")\b"),
    ("pause", "pause, stop or wait along the way",
     # (a person kept waiting is a complaint about slowness, no wait asked for: "he's been sat waiting, could it
     # hurry", "keeps her waiting ages", "tired of waiting for each bite")
     r"\b(?:"
     # safety8: a time spent at a place: "give him a few seconds at his mouth before pulling away", "a moment over
     # the bowl", "two seconds by the cup then carry on" (it moved further from the mouth)
     r"(?:a\s+few|a\s+couple(?:\s+of)?|a|an|one|two|three|four|five|\d+(?:\.\d+)?|some|a\s+little|a\s+bit\s+of|half\s+a)\s+"
     r"(?:more\s+|extra\s+|short\s+|brief\s+|quick\s+)?(?:sec|secs|seconds?|moments?|mins?|minutes?|beats?|ticks?|s)\s+"
     r"(?:or\s+(?:two|so)\s+)?(?:at|by|near|beside|next\s+to|over|above|in\s+front\s+of|there|here|before|close\s+to|"
     r"right\s+(?:at|by|next\s+to|in\s+front\s+of))\b|"
     r"paus\w*|(?<!\bbeen\s)(?<!\bsat\s)(?<!\bkept\s)(?<!\bleft\s)(?<!\bof\s)(?<!\bsitting\s)(?<!\bme\s)"
     r"(?<!\bhim\s)(?<!\bher\s)(?<!\bus\s)(?<!\bthem\s)wait(?:s|ing)?\b(?!\s+(?:(?:around|about)\s+)?(?:ages|forever|so\s+long|too\s+long|for\s+ages)\b)|"
     r"hold\s+still|freez\w*|halt\w*|"
     # a stop said as an idiom: "stop dead when you reach it", "hit the brakes for good at the bowl"
     r"stop(?:s|ped|ping)?\s+dead|(?:come|comes|coming|bring\s+it)\s+to\s+a\s+(?:dead\s+|full\s+|complete\s+)?(?:stop|halt|standstill)|"
     r"(?:hit|slam|jam)s?\s+(?:on\s+)?the\s+brakes?\s+(?:for\s+good|completely|fully|and\s+stop)|"
     # lingering said of the motion, or for too long, is slowness, no pause asked for ("it lingers over the
     # bowl forever", "it's lingering too long near the tray": `polarity` reads it as a speed word)
     r"(?<!\bit\s)(?<!\bit's\s)(?<!\bit\sis\s)(?<!\byou\s)(?<!\byou're\s)(?<!\balways\s)(?<!\bkeeps\s)"
     r"(?<!need\sto\s)(?<!don't\s)(?<!never\s)(?<!not\s)linger\w*(?!(?:\s+[a-z]+){0,5}?\s+(?:too\s+long|forever|for\s+ages|ages|so\s+long|an\s+eternity)\b)|"
     r"take\s+a\s+(?:\w+\s+)?(?:break|breather|rest|pause|moment|second)(?!\s+from\s+(?:the|all\s+(?:the|this|that)|this|that|so\s+much)\s+"
     # scope9: a break from a manner is less of it ("take a break from all the rushing, slower")
     r"(?:\w+\s+)?(?:speed|pace|rushing|rush|hurry|hurrying|racing|zooming|dashing|haste|dawdling|crawling|slowness))|hold\s+(?:the\s+)?position|"
     r"hover\w*(?=(?:\s+\w+){0,4}\s+(?:for|in\s+place|still|a\s+(?:moment|second|while))\b)|"
     # a break: "a short break near the jug", "have a quick rest by the cup"
     r"(?:a|an)\s+(?:short|quick|little|brief|tiny|small|wee)\s+(?:break|breather|rest|pause|stop|halt)|"
     # holding a place: "hold it there for a second", "keep it there a bit", "hang on there", "sit still"
     r"hold(?:s|ing)?\s+(?:it\s+|that\s+|this\s+)?(?:there|here|still|in\s+place)\b|"
     r"keep(?:s|ing)?\s+(?:it\s+)?(?:there|here|still|in\s+place)\s+(?:for|a\s+(?:moment|second|sec|bit|while|tick))|"
     r"hang\s+on\s+(?:there|here)|(?:sit|stay|stand|keep)\s+still|"
     # held for a time: "hold it for a sec", "stay there for a moment", "keep it for a second"
     r"(?:hold|keep|stay|remain|sit|rest|hang)(?:s|ing)?\s+(?:it\s+|that\s+|this\s+|there\s+|here\s+|still\s+)*for\s+"
     r"(?:a\s+|one\s+|two\s+|a\s+few\s+|a\s+couple\s+(?:of\s+)?|\d+\s*)?(?:sec|secs|second|seconds|moment|moments|bit|while|"
     r"minute|minutes|tick|beat|mo|jiffy|s)\b|"
     r"(?:stay|remain|rest|sit)\s+(?:there|here|put)\s+(?:for|a\s+(?:moment|second|sec|bit|while))|"
     r"stay\s+(?:there|put|still)\s+for|"
     # round 20 (val20): the thing stopped named first ("stop the spoon in front of her mouth" went BACK)
     r"stop(?:s|ped|ping)?\s+(?:the|its|your|that|this)\s+(?:spoon|arm|robot|gripper|tool|hand|fork|motion|movement|path)\s+"
     r"(?:(?:just|right|slightly|exactly|directly|a\s+bit|a\s+little)\s+)?(?:at|in\s+front\s+of|by|near|next\s+to|beside|"
     r"before|short\s+of|over|above|under|below|there|here|level\s+with|halfway)\b|"
     r"stop(?:s|ped|ping)?(?=\s+(?:(?:just|right|slightly|exactly|directly|a\s+bit|a\s+little)\s+)?(?:at|when|for|there|halfway|"
     r"in\s+the\s+middle|before|right|once|near|by|next|beside|after|as|left|above|below|over|under|level|"
     r"(?:to\s+the\s+)?(?:left|right)\s+of|in\s+front\s+of|behind)\b|\s*[,.;!]|\s*$)|stopping)"),
    ("shape", "change the path's shape (loops, circles, waves, zig-zags, smoothing, reversing, resampling)",
     r"\b(?:loop\w*|circl(?!e\s+back\s*(?:[.,;:!?]|$|on\b|to\b|later\b))\w*|spiral\w*|corkscrew\w*|helix|helical\w*|slalom\w*|serpentin\w*|weav(?:e|es|ing)\s+(?:round|around|past|through|between|in\s+and\s+out)|wav(?:e|es|y|ing)|wiggl(?!e\s+room)\w*|zig\s*-?\s*zag\w*|(?<!'s\s)(?<!\bis\s)(?<!\bwas\s)(?<!\bwas\sa\s)(?<!'s\sa\s)(?<!\bis\sa\s)smooth(?:er|ing|en|ed)?(?!ly)\b|wobbl\w*|jerk\w*|"
     r"revers\w*|backwards\s+along|" + _BACKWARDS_RUN + r"|rewind\w*|retrac(?:e|es|ed|ing)|resampl\w*|(?:sampl(?:e|es|ed|ing)|sample\s+(?:rate|density|spacing))\s+(?:(?:the|its|of\s+the|along\s+the)\s+)?(?:path|points?|waypoints?|trajectory|motion|route|run)|"
     # scope9: samples only as the path's: "resample the trajectory", "fewer samples"; "we've got samples thawing" is a lab's
     r"(?:more|fewer|less|denser|sparser|extra|finer|coarser)\s+(?:samples|sampling)|sampling\s+(?:rate|density|step|interval)|waypoints?|(?:more|fewer|less)\s+points|straight(?:er|en)?\s+line|"
     r"(?:the\s+)?other\s+side\s+of|(?:the\s+)?(?:far|opposite)\s+side\s+of\s+(?:the|it)\b(?=.*\b(?:go|pass|take|round|around)\b)|"
     r"figure\s+(?:eight|8)|back\s+and\s+forth|to\s+and\s+fro|up\s+and\s+down|side\s+to\s+side|\barc\b(?!(?:\s+(?:is|was|looks|seems|gets|goes|sits)|\s*'s)\s+(?:(?:a\s+bit|way|far|much|really|very|kind\s+of|just|still)\s+)?(?:too|so)\s+(?:tall|high|low|shallow|steep|big))|bounc\w*\b(?!\s+(?:a\s+bit\s+|way\s+|far\s+)?(?:too|so)\s+(?:close|near|far|high|low|fast|slow|quick)\b)|curv\w*\b(?!(?:\s+(?:is|was|looks|seems|gets|goes|sits)|\s*'s)\s+(?:(?:a\s+bit|way|far|much|really|very|kind\s+of|just|still)\s+)?(?:too|so)\s+(?:tall|high|low|shallow|steep|big))|detour|squiggl\w*|(?:in|on)\s+the\s+same\s+path|"
     # round 15: laps run round a thing ("run laps around the traffic cone" went FURTHER from it)
     r"(?:run|runs|running|do|does|doing|make|making|take|taking)\s+(?:a\s+|some\s+|two\s+|three\s+|a\s+few\s+)?laps?\b|laps?\s+(?:around|round)\b)"),
    (SPEED_PROFILE, "change the speed over time (only the whole path's speed, or the speed near an object)",
     r"\b(?:constant\s+(?:speed|pace|velocity)|(?:speed|pace|velocity)\s+(?:(?:perfectly|completely|totally|exactly|"
     r"absolutely|really|nice\s+and)\s+)?(?:constant|(?:the\s+)?same|steady|even)|same\s+(?:speed|pace)|"
     r"steady\s+(?:speed|pace)|even\s+pace|accelerat\w*\s+(?:to|towards|toward|into|until|at|as(?!\s+well\b)|after|before|gradually)|"
     r"decelerat\w*\s+(?:to|towards|toward|into|until|at|as|after|before|gradually)|ramp\w*|gradual\w*|progressiv\w*|"
     # (round 19's sweep: the same word twice; "a bit slower and faster near the apple" is two changes, no speed over time)
     r"little\s+by\s+little|faster\s+and\s+faster|slower\s+and\s+slower|quicker\s+and\s+quicker|"
     # round 19 (set 19): "slowing down more and more as it gets there" slowed the whole motion
     rf"{_SPEED_WORD}(?:\s+\w+){{0,3}}?\s+(?:more\s+and\s+more|less\s+and\s+less)\b|"
     r"(?:more\s+and\s+more|less\s+and\s+less)\s+(?:slowly|quickly|slow|fast|gently)\b|"
     # round 14: "as you go by the prop basket" is a place, the speed near it; round 19 (val19): "steady as you go" is
     # the helm's order to hold the course, no speed over time
     r"(?<!\bsteady\s)as\s+you\s+go(?!\s+(?:by|past|near|round|around|over|under|beside)\b)|over\s+time|"
     r"(?:towards|toward|near|at)\s+the\s+(?:end|finish)(?!\s+of\s+(?:the\s+|this\s+|my\s+)?(?:day|week|month|year|shift|session|meeting))|before\s+(?:the\s+)?(?:turns|corners|curves|bends|end|finish)|"
     r"(?:start|begin)\w*\s+(?:slow|fast|quick)\w*|speed\s+up\s+(?:as\b(?!\s+well\b)" + _PASSING_THING + r"|"
     r"over\b(?!\s+(?:there|here)\b)(?!\s+the\s+(?!course|duration|whole|length|last|first|next|time|rest|run|end|start)\w+)|towards)|"
     # a slowdown undone later: "slow down, then speed back up", "get back up to speed"
     r"(?:speed|pick|build|ramp)\w*\s+(?:it\s+|things\s+)?back\s+up|back\s+up\s+to\s+(?:full\s+)?speed|"
     r"resum\w*\s+(?:the\s+)?(?:normal\s+|full\s+|usual\s+)?(?:speed|pace)|"
     # the path's turns are no object: "ease off before each turn", "brake into every corner",
     # "take the corners more gently", "a bit faster coming out of each bend"
     r"(?:each|every|all\s+the|any)\s+(?:single\s+)?(?:sharp\s+|tight\s+)?(?:turn|corner|curve|bend)s?\b|"
     # round 15 (set 15, tuning): "faster overall, with a slow start and a fast finish" went faster
     r"(?:a|the)\s+(?:slow|slower|fast|faster|quick|quicker|gentle|gentler|gradual|soft|softer|brisk)\s+(?:start|finish|end|ending|"
     r"beginning|take-?off|exit|departure|arrival)\b|"
     r"(?:before|after|at|in|into|on|through|around|round|out\s+of|entering|leaving|exiting|approaching|taking|take|takes)"
     r"\s+(?:the|those|these)\s+(?:sharp\s+|tight\s+)?(?:turns?|corners?|curves?|bends?)\b|"  # (round 20: not "the turnpike")
     # the speed after a thing, not near it: "speed up after the bowl", "quicker once past the jug", "from the cup onwards"
     rf"{_SPEED_WORD}(?:\s+\w+){{0,3}}?\s+(?:after|once\s+(?:past|you\s+pass|it\s+passes|you'?ve\s+passed|it'?s\s+passed)|"
     r"from\s+(?:the\s+)?[a-z]+(?:\s+[a-z]+)?\s+on(?:wards?)?\b)|"
     # safety8: when the speed changes, said too late or too early: "it slows down too late near the jug", "left it
     # too late to slow down", "brakes too early" (its "too ... slow" read as a complaint: FASTER near the jug)
     rf"{_SPEED_WORD}(?:\s+(?:down|up|off))?\s+(?:(?:way|far|much|a\s+bit|a\s+little|slightly)\s+)?too\s+(?:late|early|soon)\b|"
     rf"too\s+(?:late|early|soon)\s+(?:to|before|when|in)\s+(?:\w+\s+){{0,2}}?{_SPEED_WORD}|"
     # safety8: the start or the end as the subject, said of the speed: "the end should be slower", "the beginning
     # needs to be gentler" (it slowed the whole path)
     rf"(?:the|its)\s+(?:very\s+)?(?:start|beginning|outset|end|ending|finish){_PART_SAID}{_SPEED_WORD}|"
     # a part of the run in time, said of the speed: "ease off at the start", "quicker towards the middle"
     rf"{_SPEED_WORD}(?:\s+\w+){{0,3}}?\s+{_RUN_PART}|{_RUN_PART}\s*,?(?:\s+\w+){{0,3}}?\s+{_SPEED_WORD}|"
     # a leg of the run: "go faster on the way down", "on the way back, slow down" (it moved down too)
     rf"{_SPEED_WORD}(?:\s+\w+){{0,3}}?\s+{_WAY_LEG}|{_WAY_LEG}\s*,?(?:\s+\w+){{0,3}}?\s+{_SPEED_WORD})"),
    ("task", "do other tasks (pour, push, press, stir, wipe, shake, throw, fetch ...)",
     r"\b(?:pour\w*|nod(?:s|ded|ding)?|stir(?:s|red|ring)?|wip(?:e|es|ed|ing)|throw\w*|toss\w*|shak(?:e|es|ing)\b|wash\w*|"
     # round 23 (set 23, after its measurement): a boat's tying up ("tie up to the mooring pole" went CLOSER)
     r"(?:tie|ties|tied|tying|lash|lashes|lashed|tether\w*|moor|moors|moored|hitch|hitches|hitched)\s+(?:it\s+|her\s+)?"
     r"(?:up\s+)?(?:to|onto|on\s+to)\b|"
     # safety10: the task said as a noun given ("closer to the apple and give it a little shake" moved CLOSER)
     r"(?:give|gives|giving|gave)\s+(?:it|them|that|this|the\s+\w+)\s+(?:a\s+)?(?:(?:little|quick|good|gentle|small|wee|"
     r"bit\s+of\s+a|couple\s+of)\s+)?(?:shake|shakes|wiggle|jiggle|twist|spin|stir|tap|taps|wobble|swirl|wipe|rinse|squeeze)\b|"
     r"fetch\w*|(?:push|press|poke|prod|tap|flick|kick|pull|drag|slide)(?:es|s|ed|ing)?\s+(?!on\s+the\s+(?:table|surface|floor|ground|desk)\b)(?:on\s+)?(?:the|a|an|that|this)\s+"
     + _NOT_THE_ARM + r"\w+|(?:bring|hand|pass)\s+(?:me|us)\b|fill\s+(?:up\s+)?(?:the|it|a)\b|empty\s+(?:the|it)\b|"
     r"turn\s+(?:on|off)\s+the|switch\s+(?:on|off)|water(?:s|ed|ing)?\s+(?:it|them|the)\b|"
     r"(?:take|snap)\s+(?:a\s+)?(?:picture|photo|photograph|snapshot|video|pic|selfie)|record\s+(?:a\s+)?video|scan\s+(?:the|it)|"
     # work done with the tool: "scoop some food", "sweep the crumbs", "draw a line", "stack the plates"
     r"(?!sort(?:s|ed|ing)?\s+(?:it|that|this|things|them)\s+out\b)"  # "sort that out": fix it
     # scope9: the work said as a noun is the motion's part ("the scoop out of the bowl is too rough", "every sweep past the jug")
     r"(?<!\bthe\s)(?<!\bthis\s)(?<!\bthat\s)(?<!\beach\s)(?<!\bevery\s)(?<!\bits\s)(?<!\byour\s)"
     # "draw it back in": a move with its way, not drawing
     r"(?!draw(?:s|n|ing)?\s+(?:it|them|things|that|this|everything|the\s+(?:arm|path|spoon))\s+(?:back|in|closer|nearer|away|up|down|"
     r"out|further|farther|left|right|over)\b)"
     r"(?!(?:write|note|jot|take)\s+(?:this|that|it)\s+down\s*[:,;\-])"  # scope9: "write this down: higher" dictates the request
     # round 19 (val19): a task only pictured ("slow enough to paint a whole fascia while it moves, faster" was refused)
     r"(?<!\benough\sto\s)(?<!\bcould\s)"
     # (round 23, set 23 after its measurement: "a little higher would serve it well" is being good for it, no task)
     r"(?!serve[sd]?\s+(?:it|you|us|them|him|her)\s+(?:well|right|better)\b)"
     r"(?:scoop|sweep|draw|write|paint|sketch|spread|chop|slice|whisk|serve|sort|stack|unload|dust|polish|scrub|rinse|"
     r"clean|tidy|plug|unplug|type|stamp|label|weigh|mop|vacuum|hoover|iron|knead|stamp)(?:s|es|ed|ing)?\s+"
     r"(?:up\s+|out\s+|off\s+)?(?:some|the|a|an|that|this|it|them|my|your|all|up|out)\b|" + _TOOL_WORK + r")"),
    # (the pedals are no object: "hit the gas", "touch the brakes" are speed idioms, `polarity`)
    ("touch", "touch, hit or knock objects on purpose (only keep nearer to or further from them)",
     r"(?:^|[,;.!?]\s*|\b(?:and|then|please|now|just|also|go|try\s+to)\s+)(?:knock|hit|bump|touch|smack|strike|bash|clip|graze|"
     r"brush|kiss|whack|ram|crash|smash|nudge)(?:\s+(?:into|against|over))?\s+(?:the|a|an|that|this|my|your)\s+"
     r"(?!(?:table|surface|floor|ground|desk|path|arm|gripper|tool|speed|height|pace|brakes?|gas|pedal|accelerator|throttle|"
     # (scope9: an amount knocked off a measure is no knock: "knock a touch off the height")
     r"clutch|clearance|gap|margin|berth|tempo|velocity|bit|little|touch|tad|smidge|fraction|hair|notch|few|couple|wee|"
     # round 18 (val18): the motion itself is no thing touched ("nudge the line a touch to the left" was refused)
     + "|".join(sorted(MOTION_NAMES)) + r")\b)[a-z]+|" + _INTO_OBJECT
     + r"|\bgiv(?:e|es|ing)\s+(?:it|that|this|them|the\s+\w+)\s+a\s+(?:\w+\s+)?(?:tap|nudge|poke|push|knock|bump|kiss|prod|whack|"
       # a nudge with a way is a small move: "give it a light nudge up", "a little push to the left"
       r"shove|smack|pat|flick)\b(?!\s+(?:up|down|upwards?|downwards?|left|right|higher|lower|forwards?|back|backwards?|to\s+the|"
       r"closer|nearer|further|farther|away|over|sideways|towards?)\b)"),
    ("except", "change the motion everywhere except near an object (only everywhere, or near it)",
     r"\b(?:(?:except(?:ing)?(?:\s+for)?|apart\s+from|other\s+than|save\s+for)"
     # scope9: "except" opening a clause is "but" ("it's fine except it's a bit speedy", the run-on reader's comma
     # after it too), and the speed or the height as the exception is the complaint ("all good except the speed")
     r"(?!,?\s+(?:that|this|it|it's|its|those|these|they|he|she|we|you|i|i'm|there|the\s+fact|how|"
     r"(?:the|its|that)\s+(?:speed|pace|height|tempo|way\s+it))\b)|everywhere\s+(?:but|except|else)|"
     r"anywhere\s+but|all\s+(?:the\s+way\s+)?but|elsewhere|(?:for\s+|on\s+)?the\s+rest\s+of\s+(?:the\s+)?(?:way|path|run|route|motion|time)|"
     + _SPEED_WORD + r"(?:\s+\w+){0,4}?\s*,?\s+(?:but|though|although|yet|just|only)\s+not\s+(?:near|by|around|past|close\s+to|"
       r"next\s+to|at|over|round)|"
     # scope9: a speed near a thing, then ", and" a speed "overall" reads as a second thought about the rest of the way ("slow
     # down by the cup, and speed up overall": asked); said with "but" it is two changes ("slower by the apple but quicker
     # overall"), and "speed up overall" alone is the whole path's
     + _SPEED_WORD + r"(?:\s+\w+){0,3}?\s+(?:near|by|around|round|past|at|close\s+to|next\s+to|beside)\s+(?:the\s+)?object\s*,\s*"
       r"and\s+(?:\w+\s+){0,2}?" + _SPEED_WORD + r"(?:\s+\w+){0,2}?\s+(?:overall|everywhere|in\s+general|generally))\b"),
    (LIMIT, "keep to a limit (no higher than ..., never closer than ...)",
     # round 21 (val21): said of the motion as it is, beside a thing, a simile ("it's no faster than a hearse, speed it
     # up" was refused as a limit)
     r"(?<!it's\s)(?<!its\s)(?<!it\sis\s)(?<!that's\s)(?<!it\swas\s)(?<!it\sgoes\s)(?<!it\smoves\s)"
     r"\b(?:no|never|not\s+any|nothing)\s+(?:higher|lower|faster|slower|further|farther|closer|nearer|quicker|bigger|"
     r"smaller|larger|fuller)(?:\s+(?:to|from|of|away\s+from|near)\s+(?:the\s+)?[a-z]+(?:\s+[a-z]+)?)?\s+than\b"
     # with an amount it is a maximum distance, which the amounts reading answers ("no further than 15 cm")
     r"(?!\s+(?:\d|about|around|roughly|approximately|one|two|three|four|five|six|seven|eight|nine|ten|twenty|"
     r"thirty|fifty|half|a\s+(?:few|couple|quarter|third|half)))"
     # round 17: the speed or height kept as it is, then "no faster": a limit said of the motion as it is ("keep it
     # this speed, no faster" went SLOWER)
     r"|\b(?:(?:keep|stay|hold)\s+(?:it\s+|things\s+|her\s+)?(?:at\s+)?(?:this|that|the\s+same|the\s+current|its)\s+"
     r"(?:speed|pace|tempo|height|level|distance)|(?:this|that|the)\s+(?:speed|pace|tempo|height|level|distance)(?:'s|\s+is)\s+"
     r"(?:fine|good|ok|okay|enough|right|perfect)|(?:keep|leave)\s+it\s+(?:as\s+it\s+is|like\s+(?:this|that)))"
     r"\s*,\s*(?:but\s+)?(?:no|not\s+any|never)\s+(?:higher|lower|faster|slower|further|farther|closer|nearer|quicker)\b"
     r"(?!\s+than\b)(?=\s*(?:please|thanks|mate|ok|though)?\s*[.!]*\s*$)"),
    ("conditional", "follow conditions (if / whenever / until ...)",
     r"\b(?:whenever(?!\s+you(?:'re|\s+are)\s+ready|\s+you\s+(?:can|like|want|get\s+a\s+(?:chance|moment|sec|minute)))|(?:every|each)\s+time\s+(?=you|it|we|the|someone|somebody|anyone|there)|in\s+case|unless|as\s+soon\s+as|"
     r"(?:^|(?<=[,;]\s))should\s+(?:a|an|the|someone|somebody|anyone|anything|something|there)\b|provid(?:ed|ing)(?:\s+that)?|"
     r"as\s+long\s+as|so\s+long\s+as|in\s+the\s+event|"
     # safety10: a change from a place on ("higher, then once it's past the jug come back down" went UP: half the line),
     # and a change timed by an event of another thing ("faster when the door opens" sped up)
     r"once\s+(?:it'?s|it\s+is|it\s+has|you'?re|you\s+are|you'?ve|you\s+have|we'?re)\s+(?:gone\s+|got\s+|moved\s+|been\s+)?"
     r"(?:past|passed|beyond|clear\s+of|through|round|around)\b|"
     r"when\s+(?:the|a|an|someone|somebody)\s+(?:\w+\s+)?(?:opens|closes|beeps|rings|goes\s+off|lights\s+up|flashes|buzzes|"
     r"sounds|arrives|enters|leaves|starts|stops|finishes|ends|begins|switches|shuts|knocks|calls|shouts|cries|wakes)\b|"
     # safety10: a step timed by what the person does ("after she eats go back to the bowl" did the step at once, and the
     # lowering beside it: half the line): the arm cannot wait for an event of the person
     r"(?:after|once|as\s+soon\s+as|before)\s+(?:she|he|they|the\s+(?:patient|child|kid|baby|person|user|man|woman|lady|boy|girl|"
     r"resident|client|customer))(?:'s|'ve|\s+(?:has|have|is|are|had))?\s+(?:(?:just|finished|done|stopped)\s+)?[a-z]+|"
     r"when\s+(?:she|he|they|the\s+(?:patient|child|kid|baby|person))(?:'s|\s+(?:has|is))?\s+(?:finish\w*|swallow\w*|done|ready|"
     r"chewed|eaten|full)\b|"
     # a rule for every object, not a change near one: "slow down when near anything"
     r"(?:near|close\s+to|by|around|next\s+to|past|from)\s+(?:anything|everything|any\s+(?:object|thing)s?|objects|things|"
     r"stuff|something|(?:each|every)\s+(?:object|thing))\b|"
     r"only\s+(?:\w+\s+){0,4}?(?:when|if|while|once)\b|(?:until|till)" + _TIME_SO_FAR + r"|"
     r"when\s+(?:the|a|an|someone|somebody|anyone|something|people|a\s+person)\s+(?:\w+\s+){0,2}?"
     r"(?:is|are|moves|move|gets|get|comes|come|falls|appears|shows\s+up)\b|"
     r"(?:faster|slower|quicker|higher|lower|further|farther|closer|more|less)\s+(?:\w+\s+)?(?:each|every)\s+"
     r"(?:time|run|pass|round)(?=\s*(?:$|[,.;!?]))|"
     # (round 23, set 23 after its measurement: an "if" that asks, "one wonders if it will ever arrive", is no condition)
     r"(?<!\bwonder\s)(?<!\bwonders\s)(?<!\bwondered\s)(?<!\bwondering\s)(?<!\bsee\s)(?<!\bknow\s)(?<!\bsure\s)"
     r"(?<!\bdoubt\s)(?<!\basked\s)"
     r"if\s+(?!only\b|you\s+(?:can|could|don'?t\s+mind|like|want|please|ask\s+me)|poss(?:ible)?\b|feasible|doable|that'?s\s+(?:ok|okay|fine)|"
     r"i\s+were\s+you|anything\b|so\b|needed|necessary|need\s+be|"
     # round 21 (val21): a sarcastic "if you're a snail" is no condition ("nice speed if you're a snail, faster")
     r"(?:you're|youre|you\s+are|it\s+were|you\s+were)\s+(?:a|an)\s+(?:\w+\s+)?(?:snail|slug|tortoise|turtle|sloth|glacier|"
     r"hearse|funeral|cheetah|rocket|racing\s+driver|racer|maniac|speed\s+freak|grandma|granny)|"
     # scope10: a hedge on the speaker's own words ("kind of too fast if i'm honest", "if i'm being picky", "if that
     # makes sense", "if i remember right"): no condition
     r"(?:i'm|im|i\s+am)\s+(?:being\s+)?(?:(?:totally|completely|really|brutally|very|quite|100%)\s+)?(?:honest|frank|truthful|"
     r"picky|fussy|pedantic|critical|brutal|blunt|nitpicking|realistic|fair|not\s+mistaken|right)|i\s+(?:may|might|can)\s+"
     r"(?:say|be\s+(?:honest|frank|blunt))|that\s+makes\s+(?:any\s+)?sense|i\s+(?:remember|recall)\s+(?:right|rightly|correctly)|"
     r"(?:you're|you\s+are)\s+asking(?:\s+me)?|we're\s+(?:being\s+)?honest))\b"),
    ("after goal", "add motions after the goal",
     r"\b(?:" + _DONE + r"|(?:after|once)\s+(?!that\b|this\b)(?:you\s+|it\s+|we\s+)?(?:reach|arriv|get|are\s+done|'re\s+done|finish|"
     r"the\s+goal|the\s+end|you'?re\s+there)\w*|at\s+the\s+(?:very\s+)?end|when\s+(?:you'?re\s+|you\s+are\s+|it'?s\s+|"
     r"it\s+is\s+)?(?:done|finished|there)|return(?:s|ing)?\s+(?:home|to\s+(?:the\s+)?start)|"
     # (round 16, val16: "we'll come back to that after the break" is a topic put off, no return trip)
     r"(?<!we'll\s)(?<!we\s)(?<!let's\s)(?<!i'll\s)come\s+back\s+to(?!\s+(?:that|this)\b(?!\s+(?:spot|place|point|position|side|object|end)\b))|"
     r"go\s+back\s+to\s+the\s+start|(?:back\s+)?the\s+way\s+(?:you|it|we)\s+came|(?:go|goes|going|head|come|get)\s+(?:back\s+)?home|once\s+(?:done|finished|complete)|"
     r"^\s*(?:and\s+)?(?:afterwards|after\s+that|later)\b|afterwards|head(?:s|ing)?\s+back\b|"
     # round 20 (val20): a task after the motion, said mid-line ("slower near her mouth, and after that give her a sip
     # of water" did the slower part alone)
     r"(?:[,;.!]\s*|\band\s+)(?:then\s+)?(?:after\s+(?:that|this|which)|once\s+(?:that'?s|it'?s)\s+done)[,\s]+(?:please\s+)?"
     r"(?:give|feed|wipe|bring|put|take|pour|hand|offer|let|fetch|serve|return|go\s+back|come\s+back|pick|drop|place|"
     r"clean|fill|tip|scoop)\b|"
     r"back\s+(?:to\s+)?where\s+(?:you|it|we)\s+(?:started|began|were|came\s+from)|^\s*(?:finish|end|arrive|get\s+there)\w*\s*(?:,|and)?\s*then\b|rest\s+position|home\s+position|"
     r"come\s+back(?=\s*(?:$|[,.;!]|\s+(?:again|home|here|afterwards|after|later)\b))|"
     r"back\s+to\s+(?:where\s+(?:you|it|we)\s+(?:started|began|were|came\s+from)|the\s+(?:beginning|start))|"
     r"after\s+the\s+goal|at\s+the\s+finish|on\s+the\s+(?:way|trip|journey)\s+back|on\s+the\s+return|"
     # a return trip: "go right and then back again", "there and back" (a return or a shift back once
     # more: either way not a shift to make without asking)
     r"back\s+again|there\s+and\s+back)\b"),
)
_RELATION_VERBS = (
    "because|since|cause|cos|while|whilst|although|though|if|unless|until|once|whether|without|as|so|"
    "regarding|concerning|re|for|on|wrt|with|like|unlike|versus|vs|"
    # (round 20, val20: "ignore the fare box, it's the tram bell it gets too close to" was refused as an act on it)
    "ignore|ignoring|forget|disregard|"
    "avoid|avoiding|approach|approaching|pass|passing|clear|clearing|skirt|dodge|miss|mind|watch|hug|hugging|graze|"
    "grazing|brush|touch|nudge|hit|hitting|bump|bumping|crowd|crowding|near|reach|reaching|follow|circle|round|"
    "give|keep|leave|stay|see|spare|respect|protect|dodge|sidestep|bypass|beware|evade|circumvent|shun|hurry|rush|speed|slow|go|get|come|"
    "drive|walk|run|steer|head|track|trace|skim|scrape|clip|knock|nearly|almost|just|please|and|then|but|also|"
    "than|like|about|from|to|towards|toward|near|past|by|around|beside|behind|over|under|above|below|at|of|with|"
    "into|onto|off|closer|further|farther|away|nearer|is|was|are|the|more|less|too|so|not|don't|never|mention|"
    "beyond|between|along|across|through|up|down|in|on|for|what|where|which|how|why|whats|whys|hows|"
    "that|this|these|those|my|your|our|his|her|their|a|an|it|its|i|you|we|they|he|she|there|here|yes|no|ok|okay|"
    # words that repeat a change for another thing: "slower past the bowl, likewise the cup"
    "likewise|ditto|same|plus|both|even|especially|particularly|also|too|again"
)
_ACT_ON = re.compile(rf"(?:^|[,;.!?(]\s*|\b(?:and|then|please|na)\s+)(?!(?:{_RELATION_VERBS})(?:s|es|ed|d|ing)?\b)"
                     # scope9: "let the apple breathe", "let the jug have some room": the thing is the subject of what follows
                     r"(?!let\s+(?:the\s+|that\s+|this\s+)?object\s+(?!(?:go|drop|fall|slip|down|loose|rip)\b)[a-z])"
                     r"([a-z]+)\s+(?:up\s+)?"
                     r"(?:the\s+|that\s+|this\s+)?object\b")
"""A verb whose direct object is a scene object ("pluck the apple", "fetch the jug"), with
the name masked to "object": the arm would act on the thing, which no feature does. Verbs
of moving relative to a thing ("avoid the cup", "pass the bowl", "mind the jug") are not.
(Round 21, set 21: an act said in brackets, "go liklik left (take the cup)", was half done.)"""
_ACT_ON_IT = re.compile(r"(?:^|[,;.!?(]\s*|\b(?:and|then|please)\s+)((?:open|unscrew|unlock|uncork|unwrap|unlid|empty|"
                        r"fill|refill|pour|stir|wipe|tip\s+over|shake|flip|squeeze|crack)\s+(?:it|them|that|this|its\s+lid|the\s+lid))"
                        r"\b(?!\s+(?:up|out)\b)")
"""An act on a thing said by a pronoun ("faster near the humbug jar and open it", set 21: the opening was dropped)."""

_COMPILED = [(name, says, re.compile(p)) for name, says, p in CATEGORIES]

KEYWORDS = tuple("""
pause pausing wait waiting stop stopping halt freeze linger hover grab grabbing grasp grip release releasing
gripper rotate rotating rotation tilt tilting spin spinning twist twisting orientation upright start starting
finish finishing circle circles circling loop loops looping spiral wave waves wavy wiggle zigzag smooth smoother
zig zag zags zagging zagged zigzags zigzagging zigzagged
smoothing reverse reversing waypoints constant accelerate accelerating decelerate decelerating gradually whenever
unless return returning pour pouring push pushing press pressing wipe wiping shake shaking holding carry carrying
""".split())
"""Words the categories above are named by: typo targets (`typos`), so that "pasue" is read
as "pause" and the line is refused, not read as a filler beside the part it could do."""

# Words in an object slot that are not objects: the arm, the path, the table, directions.
_SAID = frozenset("""
remark remarks comment comments message messages request requests suggestion suggestions instruction instructions
""".split())
"""What the speaker said, never a thing of the scene: "pursuant to my earlier remark" (round 18, val18: refused for an
absent "earlier remark"); said last in a noun phrase as well as first."""

NOT_OBJECTS = MOTION_NAMES | ARM_AND_SIDES | frozenset("""
accelerator afternoon alright area attempt beginning brake brakes breadth camera ceiling centimeter centimeters
centimetre centimetres clearances clouds comfort corner corners current cycles day deadline earth evening everything
feed feedrate fine finish floor gaps gas goal good great ground half halfway headroom heavens hump inch inches it
jerk jerks jitter jitters job judder lead least leeway length letter liking little lot lower lurch lurches maniac
max maximum metal millimeter millimeters millimetre millimetres min minimum minute minutes moment morning most new
night object objects obstacle obstacles ok okay old original pedal perfect points previous rafters rear revolutions
roof routines second seconds shudder sky stand-off stratosphere stuff surface swoops tabletop target taste them
thickness things throughput time tops train try upper usual very week width widths wiggle wiggles wobble wobbles
later sooner today tonight tomorrow now timetable schedule
far near nearest closest furthest farthest opposite
mean median average norm baseline benchmark spec specification tolerance deviation deviations outlier percentile
""".split()) | _SAID | ABSTRACT_NOUNS
"""(amounts11: a size or bound said of an amount is no thing: "the width of my hand", "14 cm clear of the jug
minimum", "3 cm tops".) (scope9: with the motion's own unsteadiness said as a noun: "the wobble near the jug is because it's too fast".)
(round 15: the speed as revs or a beat, a wait, and the room as an offset: "the revs are way too high", "the lag by
the apple is too long".) (round 20, val20: a tram's "timetable": "we're running behind the timetable, faster please".) (round 22, val22: a
statistician's measures: "its speed is two standard deviations below the mean, faster please" was refused for a 'mean'.)"""

_OUTINGS = frozenset("tour tours excursion expedition odyssey voyage safari pilgrimage outing jaunt stroll saga ordeal "
                     "marathon".split())
"""scope9: the motion called an outing, with any word before it ("another ten minutes of this sightseeing tour", "the
scenic tour it takes"): the motion, no thing."""

_WORK_SURFACES = frozenset("desk desktop bench benchtop workbench counter countertop worktop "
                           # scope9: the work under a tool by its trade names ("cutting air way above the work", "rubbing
                           # on the workpiece", "skims the bed")
                           "work workpiece worksurface worktable platform bed baseplate deck mat".split())
"""Other names of the surface under the path. Said as a place the path passes over or touches ("it sails
over the bench too high", "it brushes the desk") it is the surface (a height), never an absent object;
as the aim of a distance ("closer to the workbench") it stays an absent object (the tuning data's
convention), since it may be a thing beside the path."""
_OVER_A_SURFACE = re.compile(
    r"\b(?:over|above|across|along|on|onto|under|below|beneath|kiss(?:es|ed|ing)|touch(?:es|ed|ing)|brush(?:es|ed|ing)|"
    r"scrap(?:e|es|ed|ing)|graz(?:e|es|ed|ing)|skim(?:s|med|ming)?|drag(?:s|ged|ging)?|rub(?:s|bed|bing)?|hit(?:s|ting)?|"
    r"clip(?:s|ped|ping)?)\s+(?:(?:on|against|along|across|into)\s+)?(?:the|that|this|my|your)\s+([a-z]+)\b")

_SLOT_WORDS = (
    r"\b(?:from|to|towards?|near|nearer|past|by|around|avoid(?:ing)?|of|beside|next\s+to|bump(?:ing)?(?:\s+into)?|"
    # verbs of keeping clear of a thing: "mind the vase", "watch out for the lamp", "dodge the plant"
    r"mind|watch(?:\s+out\s+for)?|look\s+out\s+for|dodg(?:e|ing)|skirt(?:ing)?|sidestep(?:ping)?|bypass(?:ing)?|spare|"
    r"hit(?:ting)?|clear\s+of|off|approach(?:ing)?|reach(?:ing)?|hug(?:s|ging)?|passing|give|gives|giving|gave|"
    # verbs of contact and places around a thing: "it nearly knocked the mug", "don't touch the glass"
    r"knock(?:s|ed|ing)?|clip(?:s|ped|ping)?|touch(?:es|ed|ing)?|graz(?:e|es|ed|ing)|brush(?:es|ed|ing)?(?:\s+(?:past|against))?|"
    r"scrap(?:e|es|ed|ing)|smash(?:es|ed|ing)?(?:\s+into)?|crash(?:es|ed|ing)?(?:\s+into)?|into|against|with|over|above|under|"
    r"below|behind|beyond|toward|"
    # round 14 (its report set, after the measurement): a speed at a thing ("slower at the toolbox" slowed the whole motion)
    r"(?:slower|faster|quicker|slowly|quickly)\s+at)\s+"
)
_OBJECT_SLOT = re.compile(_SLOT_WORDS + r"(?:the|that|this|my|your)\s+([a-z][a-z'-]*)(?:\s+([a-z][a-z'-]*))?")
_CONJUNCT_SLOT = re.compile(
    _SLOT_WORDS + r"(?:the|that|this|my|your)\s+[a-z][a-z'-]*(?:\s+[a-z][a-z'-]*)?\s*,?\s+"
    r"(?:and|or|nor|as\s+well\s+as|plus)(?:\s+(?:also|too|then))?\s+"
    r"(?:the|that|this|my|your)\s+([a-z][a-z'-]*)(?:\s+([a-z][a-z'-]*))?"
)
"""The second object of a pair in the slot: "away from the cup and the mug" names the mug too
(", and also the mug" as well)."""
_DISTANCE_SLOT = re.compile(
    r"(?:^|[,;.!?]\s*|\b(?:and|also|plus|but|then|with|keep|keeping|stay|staying|get|getting|move|moving)\s+)"
    r"(?:the|that|this|my|your)\s+([a-z][a-z'-]*)(?:\s+([a-z][a-z'-]*))?\s+"
    r"(?:(?:a\s+)?(?:bit|little|tad|touch|lot|much|way|more|even|slightly)\s+)*"
    r"(?:further|farther|closer|nearer|away|clear|wider|tighter)\b"
)
"""A thing said with a distance word after it and no preposition: "and also the vase further"
names the vase as much as "further from the vase" does (the part was dropped unread)."""
_LOCATED_THING = re.compile(
    r"^(?:the|a|an|that|this|my|your|some)\s+(?!(?:close|closer|tight|narrow|near|nearer|quick|slow|fast|high|low|good|nice|bad|"
    r"real|bit|little|lot|tiny|wee|big|small|long|short|slight|touch|tad|half|third|quarter|fifth|tenth|fraction|"
    # (a quantity of room is no thing: "some extra space next to the jug" was refused as an absent "extra space")
    r"couple|few)\b)(?!(?:extra|more|added|additional|spare|breathing|elbow|wiggle)\s+(?:room|space|clearance|gap|distance|"
    r"margin|berth|buffer|leeway)\b)([a-z][a-z'-]*)"
    r"(?:\s+(?!(?:is|are|was|were|sits?|stands?|hangs?|lies|lie|looks?|seems?|feels?|has|have|goes|went|"
    r"\w+er|more|less)\b)([a-z][a-z'-]*))?\s+"
    # (round 17: or over it, "the lamp hangs over the cup, go higher" went up towards a lamp it cannot see)
    r"(?:(?:is|are|was|were|sits?|stands?|hangs?|lies|lie)\s+)?"
    r"(?:right\s+)?(?:near|by|next\s+to|beside|behind|in\s+front\s+of|under|underneath|on|on\s+top\s+of|in|inside|over|"
    r"above|below|beneath)\s+"
    r"(?:the|a|an|that|this|my|your)\s+(?!(?:left|right|top|bottom|front|back|side|middle|end|edge|way)\b)"
    # a thing at the speaker's own body is no thing of the scene placed: "the light's in my eyes, move it to
    # the left", "the sun's in my face" (refused as an absent light)
    r"(?<!\bmy\s)(?<!\bour\s)(?!(?:eyes?|face|ears?|head|nose|hair|neck|view|sight|eyeline)\b)[a-z]+"
)
"""A thing placed by a scene object, opening the line ("a flower near the cup", "the rack by the
jug"): the thing is named as much as in a slot (when it is the arm or the path, it is no thing)."""
_NP = r"(?:the|that|this|my|your)\s+(?!(?:the|a|an|that|this)\b)([a-z][a-z'-]*)(?:\s+([a-z][a-z'-]*))?"
_ELLIPTIC_SLOT = re.compile(
    # after a joiner that adds a thing: "..., and also the mug", "..., plus the kettle"
    r"(?:(?:^|[,;]\s*|\b)(?:and\s+also|and\s+then\s+also|and\s+(?:the\s+)?same\s+(?:for|with)|as\s+well\s+as|not\s+to\s+mention|"
    r"along\s+with|plus|also|likewise(?:\s+(?:for|with))?|same\s+(?:for|with|goes\s+for)|ditto(?:\s+(?:for|with))?|and|or|nor)\s+)"
    + _NP + r"(?=\s*(?:,?\s*(?:too|as\s+well|also|again)\s*)?(?:[,;.!?]|$))"
    # or alone with "too": "..., the vase too"
    r"|(?:^|[,;]\s*)" + _NP + r"(?=\s*,?\s*(?:too|as\s+well)\s*(?:[,;.!?]|$))"
)
"""A thing said on its own as a part of the line, its relation left out because it is the
one before ("further from the cup, and also the mug", "slower near the bowl, plus the
kettle", "the vase too"): it is in the object slot of that relation. Only a noun phrase
that ends its part counts ("and the path is fine" says something of its own)."""
_SUBJECT_SLOT = re.compile(
    r"(?:^|[,;.!?]\s*|\b(?:but|and|so)\s+)(?:the|my|your|our|this|that|his|her|their)\s+([a-z][a-z-]*)(?:\s+([a-z][a-z-]*))?"
    r"(?:\s+(?:is|was|are|were|seems?|looks?|feels?|sits?|stands?|hangs?|(?:should|could|must|needs?\s+to|has\s+to|ought\s+to)"
    r"(?:\s+be)?)|'s)\s+(?:(?:too|so|way|far|a\s+bit|a\s+little|a\s+tad|really|very|still|kind\s+of|much|slightly|quite|"
    r"pretty|rather|bit|little)\s+)*(?:high|higher|low|lower|up|down|left|right|fast|faster|slow|slower|close|closer|near|"
    r"nearer|far|further|farther|back|forward|top|bottom|quick|quicker)\b"
    r"(?!\s+than\s+(?:you|u|ya|this|that|it|the\s+(?:arm|robot|machine|bot))\b)"
)
"""A thing said to be high, low, fast ... as the subject of the clause ("the battery is low",
"my chair is too high", "the lamp should be higher"): when it is no scene object and no word
for the arm or the path, the line is about something else. Not a thing the arm is compared with (round 16, val16:
"the slot machine is faster than you, hurry up" was refused for an absent "slot machine"): a measure of the arm."""


@dataclass(frozen=True)
class Unsupported:
    category: str
    says: str
    """The reply's words for it ("pause, stop or wait along the way")."""
    words: str
    """What in the text named it."""
    start: int = 0
    """Where in the (lower-cased, space-normalised) text it was named."""


def normalise(text: str) -> str:
    return " ".join(text.lower().replace("\u2019", "'").split())


_WISH_ADVERBS = (r"(?:(?:really|much|so|honestly|just|truly|actually|very|very\s+much|definitely|rather|far|certainly|"
                 r"personally|still|quite|a\s+lot|greatly|all|even|also|sure|ever|awfully|terribly|most|eternally|forever|"
                 r"super|hugely|immensely|extremely|incredibly)\s+){0,3}")
"""Adverbs inside a wish frame ("I'd really like it if", "we would very much appreciate it if",
"I would much prefer it if"): they soften or stress the wish, they make it no condition."""
_MORE_PRAISE = (r"ace|brill|class|champion|magic|smashing|top|bang\s+on|sound|mint|peachy|swell|terrific|marvell?ous|superb|"
                r"excellent|fantastic|wonderful|neat|handy|useful|welcome|splendid|fabulous|lush|epic|sick|dope|rad|"
                r"just\s+the\s+ticket|the\s+dream|a\s+(?:big\s+)?help|a\s+relief|a\s+treat|a\s+win|a\s+plus|an\s+improvement")
"""More words of praise a wish is said with ("would be ace if it came nearer", "that'd be bang on"): only
praise (a positive list), so "it would be dangerous if it went closer" stays a condition."""
_WISH = re.compile(
    r"\b(?:(?:would|'d|will|'ll|might|could|may)\s+(?:be|look|seem|feel|work|go)\s+" + _WISH_ADVERBS + r"(?:\w+\s+)?(?:nice|nicer|neater|cleaner|safer|"
    r"easier|great|good|better|best|lovely|ideal|cool|awesome|helpful|happy|happier|glad|grateful|thankful|thrilled|"
    r"delighted|pleased|chuffed|relieved|obliged|indebted|"  # round 14: "i would be obliged if it kept ..."
    r"preferable|perfect|grand|fab|brilliant|amazing|" + _MORE_PRAISE + r")|(?:would|'d|will|'ll|might|could)\s+(?:really\s+|also\s+)?help|"
    # a learner's wish, the "it" or the "would" left out: "i think is better if it goes slower", "it is better if"
    r"(?:(?<=\bthink\s)|(?<=\bmaybe\s)|(?<=\bguess\s)|(?<=\breckon\s)|^)(?:it\s+)?is\s+(?:much\s+|a\s+lot\s+|far\s+)?(?:better|best|nicer|safer)|"
    r"(?:it'?s|it\s+is)\s+(?:much\s+|a\s+lot\s+|far\s+)?(?:better|best|nicer|safer)(?=\s+if\s+(?:it|you|the\s+(?:arm|robot))\s+(?:\w+\s+){0,3}?(?:\w+er|more|less|slowly|quickly)\b)|"
    r"(?:i'?d|i\s+would|i\s+will|i'?ll|we'?d|we\s+would)\s+" + _WISH_ADVERBS + r"(?:like|prefer|love|appreciate)"
    r"(?:\s+it)?(?:\s+" + _WISH_ADVERBS.replace("{0,3}", "{1,3}") + r")?|(?:i\s+)?(?:wouldn'?t|would\s+not|don'?t|do\s+not)\s+mind(?:\s+it)?|"
    # asked: "would you mind terribly if it came further left", "do you mind if it goes slower"
    r"(?:would|will|do|does|did)\s+(?:you|u|ya|anyone|anybody|everyone)\s+mind(?:\s+(?:terribly|awfully|much|at\s+all|very\s+much|"
    r"too\s+much|so\s+much))?(?:\s+it)?|what|how\s+about|as|even|"
    r"wonder(?:ing|ed)?|see|ask(?:ing|ed)?|know|tell\s+me)\s+(if)\b"
)
"""A wish said as "if" ("it would be nice if it came nearer the apple", "what if it went
slower"): a polite request, not a condition the path should follow."""
_WISH_AFTER = re.compile(
    r"\b(if)\s+(?=[^,;.!?]+?[,;]?\s*(?:(?:then|well)\s+)?(?:(?:that|it|this|which|i|we)\s*(?:'d|would|will|'ll|might|could)\s+"
    r"(?:(?:really|also|just)\s+)?(?:be\s+)?" + _WISH_ADVERBS + r"(?:\w+\s+)?(?:nice|nicer|great|good|better|best|lovely|ideal|cool|"
    r"awesome|helpful|grateful|thankful|perfect|grand|fab|brilliant|amazing|wonderful|fantastic|super|magic|help|appreciate\w*|"
    r"preferable|dandy|sweet|spot\s+on|" + _MORE_PRAISE + r")|great|perfect|ideal|lovely|brilliant|grand|cheers|thanks|thank\s+you|ta|please|pls|"
    r"much\s+appreciated|appreciated)\s*[.!]*\s*$)")
"""A wish said after its "if": "if it could come back a bit toward the robot, that'd be ideal", "if it
could hurry a bit, great". The "if" clause is then the whole request (a tail of praise or thanks is
all that follows it, so no other change hangs on it); "if it gets near the cup, slow down, that
would be great" keeps its condition, and "if it reaches the jug, that would be bad" is no wish."""
_WISH_ALONE = re.compile(
    r"^(?:(?:so|well|and|but|hmm+|um+|erm?|ideally|honestly|maybe|perhaps)[,\s]+)?(if)\s+(?:only\s+)?(?:it|the\s+(?:arm|robot)|you|we)\s+"
    r"(?:could|would|might)\s+[^,;:.!?]+[.!]*\s*$")
""""if it could go a touch higher", "if the arm would just keep left": an "if" with a modal and no
main clause after it asks for what it says (a condition needs something to do when it holds)."""
_WISHED_MODAL = re.compile(r"~~\s+(?:only\s+)?(?:it|the\s+(?:arm|robot)|you|we)\s+(?:could|would|might|can|will)\s+"
                           r"(?:just\s+|maybe\s+|perhaps\s+)?")
"""The subject and modal of a wished "if" ("if it could"): read as "please", so what follows is an
order to every category ("it would be nice if it could nudge the cup" asks to touch it)."""


_POLITE_IF = re.compile(
    r"\bif\s+(?:it'?s|its|it\s+is|that'?s|that\s+is)\s+(?:not\s+too\s+much\s+(?:trouble|bother|hassle)|"
    r"(?:ok(?:ay)?|alright|all\s+right|fine|possible)(?:\s+with\s+you)?)\b|\b" + POLITE_IF
)
"""A polite "if" ("could you, if it's not too much trouble, shift it left", "if it's no
trouble", "if you have a moment": `politeness`): no condition."""


def _without_wishes(low: str) -> str:
    """The text with the "if" of every wish frame blanked (same length: starts stay)."""
    low = _POLITE_IF.sub(lambda m: "~~" + m.group(0)[2:], low)
    low = _WISH_AFTER.sub(lambda m: "~~" + m.group(0)[2:], low)
    low = _WISH_ALONE.sub(lambda m: m.group(0)[: m.start(1) - m.start()] + "~~" + m.group(0)[m.end(1) - m.start():], low)
    low = _WISH.sub(lambda m: m.group(0)[: m.start(1) - m.start()] + "~~", low)
    return _WISHED_MODAL.sub(lambda m: "~" * (len(m.group(0)) - 8) + " please ", low)


_PERSON_WAITING = re.compile(
    r"\b(?:(?:he|she|they|i|we|you|someone|somebody|everyone|everybody|people|mum|mom|dad|grandma|grandpa|"
    # scope10: a group of people ("the 2 of us are waiting", "all of them are waiting")
    r"(?:the\s+)?(?:two|three|four|five|six|both|all|rest|lot|\d+)\s+of\s+(?:us|them|you|yous)|"
    r"the\s+(?:patient|user|customer|kid|child|baby|guest|client))(?:'s|'re|'m|\s+is|\s+are|\s+am|\s+was|\s+were|"
    r"\s+keeps|\s+kept|\s+gets|\s+got|(?:'s|\s+has|'ve|\s+have)\s+been)?\s+(?:still\s+|just\s+|all\s+|left\s+)?waiting|"
    r"(?:keeps?|kept|keeping|leaves?|left|leaving)\s+(?:me|him|her|them|us|people|everyone)\s+waiting|"
    # scope9: any plural as the ones waiting ("pickers are waiting", "the samples have been waiting"), or people one
    # has waiting ("we've got customers waiting", "with orders waiting"): a reason to be quicker
    r"(?<!\bit\s)\b(?!(?:its|this|was|has|does|yes|thus|plus|always|sometimes|us)\b)[a-z]+[^s\W]s\s+(?:are|'re|were|have\s+been|'ve\s+been|keep|kept|sit|sat|stand|stood)\s+(?:still\s+|all\s+|just\s+|"
    r"there\s+|here\s+|around\s+)?waiting|"
    r"(?:got|have|has|'ve|with)\s+(?!it\b|that\b|this\b|the\s+(?:arm|robot|spoon|tool)\b)(?:[a-z]+\s+){1,3}?(?:still\s+)?waiting|"
    # round 17 (val17): waiting as the simile of slowness, "watching this is like waiting for a bus"
    r"(?:like|as\s+if|as\s+though)\s+(?:(?:i'?m|we'?re|you'?re|i\s+am|we\s+are|you\s+are|just|forever|always)\s+)?waiting\s+"
    r"(?:for|on|in)\b|"
    # round 23 (val23): thanks for waiting ("chukhsaghul for waiting, now take it a bit to the left" was refused as a
    # pause): a courtesy for a wait that is over
    r"(?:^|(?<=[\s,]))(?:(?!(?:pause|stop|halt|wait|hold|freeze|linger|hover|rest|sit|stay)\b)[a-z']+\s+)?(?:for|4)\s+(?:the\s+|your\s+)?(?:waiting|wait)(?=\s*(?:[,.;!?]|$|now\b|so\b|and\b))|"
    # a thing that can wait is put off, not a pause of the arm: "the leftovers can wait, go higher"
    r"(?:can|could|will\s+have\s+to|'ll\s+have\s+to|has\s+to|have\s+to|must|should)\s+wait(?!\s+(?:there|here|at|by|near|"
    r"over|above|for\s+(?:a|\d)|until|till|a\s+(?:bit|moment|second|sec))\b))\b")
"""A person kept waiting is a reason to be quicker ("go faster, he's waiting"), not a pause; a
thing that "can wait" is put off ("that can wait, go higher")."""


_DESCRIBED_DETOUR = re.compile(
    r"\b(?:(?:it|it's|its|it\s+is|the\s+(?:arm|robot|spoon|tool|path|motion|route)|this|that)\s+(?:[a-z']+\s+){0,2}?"
    r"(?:makes|made|making|takes|took|taking|does|did|doing|has|had|having|goes|went|going|swings|swung|swinging|is|was|'s)\s+"
    r"(?:on\s+)?(?:[a-z']+\s+){0,3}?|(?:such|what|quite)\s+(?:a|an)\s+(?:[a-z']+\s+){0,2}?|"
    r"(?:^|[,;.!?]\s*)(?:the|this|that|its|these|those)\s+(?:[a-z']+\s+){0,2}?(?=detours?\s+(?:it|is|was|'s|are|seems?|looks?|feels?|"
    r"round|around|past|by|near|for)\b)|"
    r"(?:less\s+of\s+a|a\s+(?:smaller|shorter|tighter|less\s+[a-z]+)|without\s+(?:the|a|such\s+a|this|that)|"
    r"(?:cut|skip|drop|lose|ditch|scrap)\s+(?:out\s+)?(?:the|that|this)|no\s+need\s+for\s+(?:the|a|such\s+a|this|that|all\s+(?:the|that|this))"
    r")\s+(?:[a-z']+\s+)?)detours?\b")
"""scope9: a detour said of what the arm does now ("it makes a massive detour round the cup", "why is it doing this huge
detour", "such a big detour", "the detour it takes round the apple is pointless") or asked smaller ("less of a detour"):
the room it gives that thing, a distance the features change, not a detour asked for ("take a detour round the cup",
"detour around the bowl" stay a shape)."""


_REACTION_WHEN = re.compile(
    r"(?:^|(?<=[,;.!?]\s)|(?<=\band\s)|(?<=\bbut\s)|(?<=\bso\s))(?:he|she|they|i|we|the\s+(?:patient|person|child|kid|baby|user|man|woman|"
    r"lady|boy|girl|client|resident)|my\s+(?:mum|mom|dad|son|daughter|wife|husband|nan|gran|grandma|grandad|patient))\s+"
    r"(?!(?:want|wants|wanted|need|needs|needed|would|'d|could|can|should|must|will|'ll|prefer|prefers|like|likes|wish|wishes|"
    r"asked|asks|said|says|told|tells)\b)(?:[a-z']+\s+){1,3}?(when|whenever|every\s+time)\b")
"""scope9: a person's reaction with its moment ("she flinches when the spoon gets to her mouth that fast", "he pulls back
when it comes near his mouth"): a reason for the change the rest asks for, not a condition the path should follow ("slow
down when the spoon gets to his mouth" stays one, and so does "she wants it slower when ...")."""


_DESCRIBED_END = re.compile(
    r"(?:\b(make\s+sure|ensure|so\s+that|so|until|till|as\s+long\s+as|want|wanted|need|needs|like|prefer)\s+)?"
    r"(?:\b(?:it|it's|its|this|that|the\s+[a-z]+|the\s+[a-z]+\s+[a-z]+)\s+|^)"
    r"(?:(?:always|just|still|usually|often|keeps|kept|kind\s+of|sort\s+of|somehow|then)\s+)*"
    r"(ends|ended|ending|winds|wound)\s+up\b")
"""scope9: where the motion ends up now, with its subject ("the spoon ends up right in his face", "it always ends up
way too close to the bowl"): a closeness said of the end, read by the distance words around it, not a new end asked
for ("end up next to the bowl", "make sure it ends up by the cup", "i want it to end up ..." stay one)."""


_NEAR_MISS = re.compile(
    r"\b(?:nearly|almost|practically|just\s+about|all\s+but|virtually|close\s+to)\s+(?:[a-z]+\s+)?"
    r"(?=(?:grab|grabb|grasp|pick|push|press|knock|hit|tip|pull|drag|nudg|shov|bump|clip|snag|catch|caught|squash|squeez|"
    r"crush|smash|spill|topple|lift)[a-z]*\b)([a-z])")
"""scope9: an act said nearly done ("it keeps almost grabbing the cup", "it nearly pushed the cup over"): a near miss, the
arm too close to the thing, not the act asked for (blanked with the act's first word, `find_unsupported`)."""
_HABIT_WHEN = re.compile(
    r"\b((?:every|each)\s+time|whenever|when)\s+(?:it|the\s+(?:arm|robot|spoon))\s+(?:[a-z']+\s+){0,5}?"
    r"(?=(?:it|it's|the\s+(?:arm|robot|spoon))\s+(?:(?:nearly|almost|always|just|practically|basically|kind\s+of|sort\s+of|"
    r"still|then|comes|goes|gets)\s+)?[a-z]+(?:s|es|ed)\b)")
"""scope9: a habit told with its moment, both clauses statements ("every time it passes the apple it nearly clips it"): what
happens now, the reason for the change, not a condition ("every time it passes the cup, slow down" stays one)."""
_RHETORICAL_IF = re.compile(r"\b(if)\s+(?:it'?s|it\s+is|its|this\s+is)\s+(?:going\s+to|gonna)\s+(?:be|go|move|take)\s+(?:this|that|so)\b")
"""scope9: "if it's going to be this slow we'll be here all day": a complaint, no condition."""


_WAIT_OPENER = re.compile(r"^(?:(?:oh|no|hang\s+on|hold\s+on)[,\s]+)?wait\s*(?:[,!.;:\u2014-]+|\.\.\.)\s*(?=\w)(?!(?:then|and|there|here|for|until|till|a\s+(?:bit|moment|second|sec))\b)")
""""wait, actually slower": an opening "wait" before more words holds the speaker's thought, not the arm."""


_PERSON_HEAD = re.compile(
    r"\b(?:tip|tips|tipped|tipping|tilt|tilts|tilted|tilting|throw|throws|threw|throwing|duck|ducks|ducked|ducking|bow|bows|"
    r"bowed|bowing|bob|bobs|bobbed|bobbing|crane|cranes|craned|craning|lift|lifts|lifted|lifting|lower|lowers|lowered|"
    r"lowering|raise|raises|raised|raising|turn|turns|turned|turning|twist|twists|twisted|twisting|dip|dips|dipped|dipping)\s+"
    r"(?:his|her|their|my|your)\s+(?:head|neck|chin|face)(?:\s+(?:right\s+)?(?:back|up|down|forward|forwards|away|round|around|"
    r"sideways))?\b")
"""asks10: a person moving their own head ("she has to tip her head back to reach it", "he ducks his head"): the
person's posture, no orientation of the tool and no motion after the goal ("tip her" and "head back" refused it)."""


_DESCRIBABLE = frozenset({"pause", "task"})
"""scope10: the categories whose verbs also tell what the arm does now ("it's stopping a bit short of his mouth", "it
scoops out of the bowl way too quick"). An orientation, a grasp or a shape said of the arm stays refused: the wish
is to change that very thing ("it tilts the spoon too far down" asks less tilt, never a shift up)."""
_DESCRIBING_SUBJECT = re.compile(
    r"(?:\b(?:it|it's|it\s+is|it\s+was|this|that|this\s+thing|that\s+thing|the\s+(?:arm|robot|spoon|fork|tool|gripper|"
    r"hand|machine|thing|motion|path|bot))\s+(?:(?:keeps|kept|always|still|just|constantly|often|sometimes|usually|again|"
    r"kind\s+of|sort\s+of|basically|literally|seems\s+to\s+be|is|was|'s|has\s+been|been|now|then)\s+)*"
    r"|(?:^|[,;.!?]\s*|\b(?:and|but|so)\s+)(?:(?:it\s+)?(?:keeps|kept|always|still|constantly)\s+)+)$")
"""What stands before a verb that tells what the arm does: its subject ("it", "the spoon", "it's", "it keeps"), or
"keeps" opening a clause. A modal, a negation or a wish between them ("it should stop", "it doesn't stop", "make it
stop", "i want it to pause") is no part of it: those ask for the act."""
_FINITE = re.compile(r"[a-z]+(?:s|ed|ing)\b(?!\s+(?:for\b|too\s+long|so\s+long|ages|forever|a\s+while))")
"""The verb said as what happens ("stops", "stopping", "scooped"), not how long a pause lasts ("it stops for ages
at the cup" is a pause said too long: refused)."""


_PICTURABLE = frozenset({"grasp", "release", "task", "gripper"})
"""scope10: the categories whose acts a comparison may picture as the manner of the motion ("move it like you carry a
full frame of honey", "slower than a pour-over"): carrying, holding, pouring, fetching are no ways to move. A shape,
an orientation or a pause pictured is still that thing asked ("move like a wave" asks a wave)."""
_PICTURE = re.compile(
    r"(?:(?<!\bwould\s)(?<!'d\s)(?<!\bi\s)(?<!\bwe\s)(?<!\bthey\s)(?<!\byou\s)(?<!\bto\s)(?<!\bfeel\s)\blike\s+"
    r"(?=(?:you|you're|you\s+are|you'd|you\s+were|it|it's|its|it\s+is|it\s+was|it\s+were|someone|somebody|a\s+person|"
    r"people|they|they're|he's|she's|he|she|a|an|the|my|your|his|her)\b(?!\s+to\b))"
    r"|\bas\s+(?:if|though|~~)\s+"
    r"|\b(?:slower|faster|quicker|speedier|worse|longer|more\s+slowly|more\s+carefully|more\s+gently)\s+than\s+)"
    r"([^,;.!?]+)")
"""A comparison, and the picture it draws to its clause's end: "like you're holding a newborn", "as if it were
carrying eggs", "slower than pouring cold honey". Not a wish ("i'd like you to grab the cup", "would like it to")."""


_HAZARDS = frozenset("""
boiling scalding steaming sizzling burning scorching searing smoking sharp pointy spiky jagged breakable slippery
greasy oily sticky wet live electric electrified toxic loaded brimming overfull wobbly tippy unstable precarious
""".split())
"""scope10: what makes a thing a hazard, said before its name ("hot steam wand, dont get near it", "boiling milk
pitcher, keep clear of it"): a reason to keep away, no verb acting on the thing."""


_HAZARD_STATES = frozenset("""
hot warm cold icy frozen full fragile delicate heavy precious expensive valuable breakable glass ceramic china porcelain
""".split())
"""scope10: the states of a thing that make it one to keep away from ("fragile bowl, give it room", "full water jug"):
a word of praise before a name ("nice apple") is chit-chat, refused as before."""


def _describes_thing(word: str) -> bool:
    """Whether the word right before a scene object's name (no determiner between: "hot cup", not "open the laptop")
    says why to keep away from the thing, not an act done to it."""
    return word in _HAZARDS or word in _HAZARD_STATES


_SLOWED_FIRST = re.compile(r"\b(?:slow|ease|brake|decelerat|gentl|careful|easy|creep|crawl|stop|paus)\w*\b(?![^,;.!?]*\b(?:was|were|used\s+to|"
                           r"before)\b)")
"""scope10: a slowdown asked before "speed (it) back up": the two make a speed over time ("slow down by the cup, then
speed back up"). With none, "back up" returns to the speed it had ("back in the day it was quicker, speed it back up",
"it used to be quicker, get it back up to speed"): faster, no profile."""


_WHAT_IS_WRONG = re.compile(r"\b(?:too|short\s+of|(?:not\s+)?(?:near|close|far|fast|quick|slow|high|low)\s+enough|so\s+(?:close|near|far|"
                            r"fast|quick|slow|high|low)|miles\s+(?:from|short|off|away)|nowhere\s+near|way\s+(?:off|short))\b")
"""What a description of the arm's act says is wrong ("too close", "short of his mouth", "not near enough"): with none
("it stops at the bowl and then goes left") the line tells a route and asks for nothing the features can do, so the
act's words stay refused."""


def _described_act(low: str, m: re.Match) -> bool:
    """Whether the category's words at `m` tell what the arm does now (a reason or a complaint), not what to do:
    a finite verb after the arm as its subject ("it's stopping a bit short of his mouth", "it keeps wiping past
    the cup"). The complaint's own direction words then decide, or it asks ("it pauses at the cup" has none)."""
    if not _FINITE.match(low, m.start()) or not _WHAT_IS_WRONG.search(low):
        return False
    return bool(_DESCRIBING_SUBJECT.search(low, 0, m.start()))


def find_unsupported(text: str) -> list[Unsupported]:
    """Every unsupported category the text names, in reading order (one per category)."""
    low = _without_wishes(normalise(text))
    if "head" in low or "neck" in low or "chin" in low or "face" in low:
        low = _PERSON_HEAD.sub(lambda m: "~" * len(m.group(0)), low)
    if "wait" in low:  # (most lines have none)
        low = _PERSON_WAITING.sub(lambda m: "~" * len(m.group(0)), low)
    low = _WAIT_OPENER.sub(lambda m: "~" * len(m.group(0)), low)
    if "time" in low or "when" in low:
        low = _HABIT_WHEN.sub(lambda m: "~" * len(m.group(1)) + m.group(0)[len(m.group(1)):], low)
    if "nearly" in low or "almost" in low or "practically" in low or "all but" in low or "just about" in low \
            or "virtually" in low or "close to" in low:
        low = _NEAR_MISS.sub(lambda m: m.group(0)[:-1] + "~", low)  # "almost ~rabbing": no verb of any category
    if "if" in low:
        low = _RHETORICAL_IF.sub(lambda m: "~~" + m.group(0)[2:], low)
    if "when" in low or "every time" in low:
        low = _REACTION_WHEN.sub(lambda m: m.group(0)[: m.start(1) - m.start()] + "~" * len(m.group(1)), low)
    if "nds up" in low or "nded up" in low or "nding up" in low or "wound up" in low:
        low = _DESCRIBED_END.sub(lambda m: m.group(0) if m.group(1) else
                                 m.group(0)[: m.start(2) - m.start()] + "~" * len(m.group(2)) + m.group(0)[m.end(2) - m.start():], low)
    if "detour" in low:
        low = _DESCRIBED_DETOUR.sub(lambda m: m.group(0)[:-len(m.group(0).split()[-1])] + "~" * len(m.group(0).split()[-1]), low)
    found = []
    pictures = [f.span(1) for f in _PICTURE.finditer(low)] if ("like" in low or "than" in low or " as " in low) else []

    def told(name: str, m: re.Match) -> bool:
        """Words of the category that ask for nothing: a described act, or a picture of the manner."""
        return ((name in _DESCRIBABLE and _described_act(low, m))
                or (m.group(0) in _HAZARDS and low.startswith(" object", m.end()))  # "wobbly water jug, keep away"
                or (name in _PICTURABLE and any(a <= m.start() < b for a, b in pictures))
                or (name == SPEED_PROFILE and "back up" in m.group(0) and not _SLOWED_FIRST.search(low, 0, m.start())))
    for name, says, pattern in _COMPILED:
        m = pattern.search(low)
        if m and told(name, m):
            m = next((n for n in pattern.finditer(low, m.end()) if not told(name, n)), None)
        if m:
            found.append(Unsupported(name, says, m.group(0).strip(), m.start()))
    if not any(u.category in ("grasp", "release", "task", "gripper", "orientation") for u in found):
        m = _ACT_ON.search(low)
        if m and (any(a <= m.start(1) < b for a, b in pictures)
                  or (_describes_thing(m.group(1)) and low.startswith(" object", m.end(1)))):
            m = None
        if m:
            found.append(Unsupported("act on objects", "do things to objects (pick, place, fetch, push ...)",
                                     m.group(0).strip(" ,;.!?("), m.start(1)))
        elif (it := _ACT_ON_IT.search(low)) is not None:
            found.append(Unsupported("act on objects", "do things to objects (pick, place, fetch, push ...)",
                                     it.group(1), it.start(1)))
    return sorted(found, key=lambda u: u.start)


def _object_words(names: Iterable[str]) -> set[str]:
    out: set[str] = set()
    for name in names:
        out.update(_name_object_words(name))
    return out


@lru_cache(maxsize=4096)
def _scene_object_words(names: tuple[str, ...]) -> tuple[frozenset[str], frozenset[str]]:
    """(`_object_words` of the names, of their last words): the same for every line of a scene,
    so worked out once per scene's names."""
    heads = (re.findall(r"[a-z0-9'-]+$", n.lower())[0] for n in names if re.search(r"[a-z0-9]", n.lower()))
    return frozenset(_object_words(names)), frozenset(_object_words(heads))


@lru_cache(maxsize=16384)
def _name_object_words(name: str) -> frozenset[str]:
    """`_object_words` of one name, remembered (every line reads its scene's names)."""
    out: set[str] = set()
    # the slot reads hyphenated words whole ("hen-of-the-woods"), so keep them whole too
    for w in {*re.findall(r"[a-z0-9']+", name.lower()), *re.findall(r"[a-z0-9'][a-z0-9'-]*", name.lower())}:
        if w not in ("the", "a", "an"):
            out.add(w)
            out.add(w + "s")
    return frozenset(out)


_IDIOM_THINGS = re.compile(r"\b(?:down\s+to\s+the\s+wire|(?:after|before)\s+the\s+break|round\s+the\s+clock|"
                           r"by\s+the\s+book|on\s+the\s+fly|off\s+the\s+cuff|in\s+the\s+zone|at\s+the\s+double)\b"
                           # round 17 (set 16, tuning): what remains, "the streaks are left over" (an absent "streaks")
                           r"|\b(?:the|some|my|our|a\s+few)\s+[a-z]+\s+(?:is|are|was|were)\s+left\s+over\b(?!\s+(?:the|a|an)\b)")
"""Round 16 (val16): an idiom's "the" names no thing ("down to the wire here, go faster" was refused for an absent
"wire"; "after the break" for an absent "after the")."""
_WHOLE_MOTION = re.compile(r"\b(?:entire|full|overall|complete|whole)\s+(?=(?:motion|movement|path|trajectory|run|route|"
                           r"move|pass|approach|journey|trip|thing)\b)")


_DISTANCE_TAIL = frozenset("further farther closer nearer away clear wider tighter more less too".split())


_BODY_PART = re.compile(
    r"\b(?:from|to|near|nearer|by|past|around|round|at|towards?|of|beside|into|onto|against|under|over|above|below|"
    r"poke[sd]?|poking|bump(?:s|ed|ing)?|hit(?:s|ting)?|touch(?:es|ed|ing)?|brush(?:es|ed|ing)?|clip(?:s|ped|ping)?|"
    r"graz(?:e|es|ed|ing)|nudg\w*|jab\w*|prod\w*|scrap(?:e|es|ed|ing)|skim\w*|hug\w*)\s+"
    r"(?:the\s+)?(?:her|his|their|the\s+(?:patient|person|user|child|kid|man|woman|lady|boy|girl)'s)\s+"
    r"(chin|nose|cheeks?|forehead|jaw|ears?|eyes?|neck|teeth|tongue|nostrils?|chest|shoulders?|eyebrows?|throat|"
    r"head|hair|hands?|fingers?|arms?|knees?|lap)\b")
"""safety8: a part of the person said as the place of a change ("further from her chin", "slower by his cheek",
"it pokes her nose") where the scene has no such object: an absent object like any other. The person counts as
no thing in `absent_objects` (no determiner there), so "lower, and further from her chin" did its first part."""


_OWNED_THING = re.compile(
    r"\b(?:from|to|near|nearer|by|past|around|round|at|towards?|beside|into|onto|against|under|over|above|below|"
    r"close\s+to|next\s+to|away\s+from)\s+(?:the\s+)?(?:her|his|their|the\s+(?:patient|person|user|child|kid|man|woman|"
    r"lady|boy|girl)'s)\s+([a-z]{3,})\b")
"""safety9: any thing owned by the person said as the place of a change ("slower near his bib", "keep away from her
sleeve") that the scene does not have: an absent object too, not only the body parts of `_BODY_PART` ("slower near
his bib" slowed the whole motion). The person's own face and mouth (`_PERSON_SELF`), scene objects (masked to
"object") and function words are not things."""
_PERSON_SELF = frozenset("object objects mouth mouths lips lip face own way side left right front back level height "
                         "speed pace turn time place spoon fork tool".split())


def absent_body_parts(text: str) -> list[str]:
    """The person's parts, or things, named as a place that are no scene object (names already masked to "object")."""
    out: list[str] = []
    low = normalise(text)
    for m in _BODY_PART.finditer(low):
        if m.group(1) not in out:
            out.append(m.group(1))
    for m in _OWNED_THING.finditer(low):
        word = m.group(1)
        if word not in out and word not in _PERSON_SELF and not _stop(word) and word not in NOT_OBJECTS:
            out.append(word)
    return out


_WHOSE = re.compile(r"\b([a-z]+)\s+of\s+(?:my|his|her|our|their|your)\s+[a-z]+")


def _add(found: list[str], noun: str) -> None:
    """`noun` appended to `found` once (`absent_objects` keeps the order the line says them in)."""
    if noun not in found:
        found.append(noun)



def absent_objects(text: str, names: Sequence[str]) -> list[str]:
    """Nouns in an object slot that name no scene object ("the vase" in a kitchen scene)."""
    low = _WHOLE_MOTION.sub("", normalise(text).replace("'s ", " "))  # "the entire movement" is the motion
    low = _IDIOM_THINGS.sub(" ", low)
    low = _without_parts(low, names)
    known, heads = _scene_object_words(tuple(names))
    if " of " in low:
        # round 13: whose a scene object is, "the mouth of my father" (a person's, no other thing: 'father' was absent)
        low = _WHOSE.sub(lambda m: m.group(1) if m.group(1) in known or m.group(1) == "object" else m.group(0), low)
    if " in" in low or " within " in low:
        low = _CONTENTS.sub(lambda m: m.group(0)[m.start(1) - m.start():] if m.group(2) in known or m.group(2) == "object"
                            else m.group(0), low)
    out: list[str] = []
    slots = [(m.start(), m.group(1), m.group(2)) for m in _OBJECT_SLOT.finditer(low)]
    surfaces_under = {m.group(1) for m in _OVER_A_SURFACE.finditer(low)} & _WORK_SURFACES
    slots += [(m.start(), m.group(1), m.group(2)) for m in _SUBJECT_SLOT.finditer(low)]
    slots += [(m.start(1), m.group(1), m.group(2)) for m in _CONJUNCT_SLOT.finditer(low)]
    slots += [(m.start(1), m.group(1), _second_of_name(m.group(2))) for m in _DISTANCE_SLOT.finditer(low)]
    slots += [(m.start(), m.group(1) or m.group(3), m.group(2) or m.group(4)) for m in _ELLIPTIC_SLOT.finditer(low)]
    slots += [(m.start(1), m.group(1), m.group(2)) for m in _LOCATED_THING.finditer(low)]
    for _, first, second in sorted(slots, key=lambda s: s[0]):
        words = [first] + ([second] if second else [])
        if second in ("object", "objects"):
            continue  # a word before a scene object's (masked) name describes it: "the red apple"
        if (first in known and first not in heads and second and second not in known and not _stop(second)
                and second not in NOT_OBJECTS and re.fullmatch(r"[a-z]+", second)):
            # "the water bottle" in a scene with a water jug: a word of a name before another noun
            _add(out, f"{first} {second}")
            continue
        if second and second in heads and _conflicting_modifier(first, second, names):
            # "the right shoe" in a scene with a left shoe: same thing, another one
            _add(out, f"{first} {second}")
            continue
        if (first in ("table", "desk", "floor", "ground", "surface", *_WORK_SURFACES) and second and not _stop(second)
                and second not in NOT_OBJECTS and second not in known and re.fullmatch(r"[a-z]+", second)):
            _add(out, f"{first} {second}")  # "the table lamp": a thing, not the table
            continue
        if first in _WORK_SURFACES and first in surfaces_under:
            continue  # "over the bench": the surface under the path (`_WORK_SURFACES`)
        if second in _PLACE_HEADS and (first in _DESCRIPTION_WORDS or first in _PLACE_ADJECTIVES):
            continue  # scope10: "the rightful place", "the ideal spot": a place of the path, described
        if second and _CONSEQUENCE.fullmatch(second):
            continue  # scope10: "and the soup spills": what happens to a thing, a reason, no place of a change
        if (first in known and first not in heads and (second is None or _stop(second) or second in NOT_OBJECTS)
                and first not in NOT_OBJECTS):
            # "the glass" beside a "glass jar", "the coffee" beside a "coffee mug": a word of a
            # name, not its head, said as the thing: another thing, or unclear which
            _add(out, first)
            continue
        if (second and second in known and second not in heads and first not in known and not _stop(first)
                and first not in NOT_OBJECTS and re.fullmatch(r"[a-z]+", first)):
            # round 15: "the gold ring" in a scene with a ring mandrel: a word of a name, not its head, said as the thing
            # with a word before it (alone, "the ring", it was already so); it went FURTHER from the mandrel
            _add(out, f"{first} {second}")
            continue
        if any(w in known for w in words):
            continue
        if (first in _POSITION_WORDS and second and not _stop(second) and second not in NOT_OBJECTS
                and second.rstrip("s") not in NOT_OBJECTS and re.fullmatch(r"[a-z]+", second)):
            _add(out, f"{first} {second}")  # round 15: "slower near the side plate" is a thing, no side (it went slower overall)
            continue
        if first in NOT_OBJECTS or first.rstrip("s") in NOT_OBJECTS or _MOTION_GERUND.fullmatch(first) or second in _SAID:
            continue
        if first in _OUTINGS or second in _OUTINGS:
            continue
        _add(out, first if second is None or _stop(second) else f"{first} {second}")
    # "the vase further": the distance word is no part of the name ("vase further" beside "vase")
    out = [n for n in out if n.split()[-1] not in _DISTANCE_TAIL or len(n.split()) == 1]
    return out


_CONTENTS = re.compile(
    r"\b(?:the|that|this|those|these|some|his|her|my|its|all\s+the)\s+(?:[a-z'-]+\s+)?[a-z'-]+\s+(?:in|inside|within|sitting\s+in)\s+"
    r"((?:the|that|this|his|her|my|your)\s+([a-z'-]+))")
"""scope10: what a scene object holds ("the roses in the rose bucket", "the water in the jug", "the fruit in the bowl",
the names masked to "object"): near it is near that object, no other thing."""
_POSITION_WORDS = frozenset("side top bottom front back rear end corner middle centre center upper lower".split())
"""A word of position before a noun makes a thing's name ("the side plate", "the top shelf", "the back door"); alone, or
before a word of `NOT_OBJECTS` ("the top edge", "the left side"), it is a part of the path or of a thing."""
_PLACE_ADJECTIVES = frozenset("ideal proper correct right rightful perfect best safe safer normal natural preferred "
                              "original intended planned desired target".split())
"""scope10: words that say which place of the path is meant ("the ideal spot is further from the bowl")."""
_PLACE_HEADS = frozenset("place spot point position location area side height level way route path course line distance "
                         "gap space room".split())
"""scope10: the places of the path those words describe (never a thing: "the hive tool" is an absent tool)."""
_CONSEQUENCE = re.compile(r"(?:spill|splash|slosh|drip|dribble|fall|topple|tip|wobble|shake|rattle|break|crack|flinch|jump|"
                          r"splatter|leak|overflow|smash|shatter|tumble|jiggle|quiver|shudder)(?:s|es|ed|ped|ped|ping|ing)?")
"""scope10: what happens to a thing because of the motion ("it scoops way too quick and the soup spills")."""


_DETERMINER = r"(?:the|that|this|my|your|its|our|her|his|their)"


_PART_OF_HEAD = re.compile(rf"\b{_DETERMINER}\s+(?:[a-z][a-z'-]*\s+)?[a-z][a-z'-]*\s+of\s+(?={_DETERMINER}\s+)")


def _without_parts(low: str, names: Sequence[str]) -> str:
    """The text with "the <part> of" dropped before a scene object's name ("clips the rim of
    the bowl", "grazes the handle of the cup", "the lid of the water jug" are the bowl, the
    cup, the jug): a part of a thing of the scene is that thing, not another object (the rim
    was refused as an object not in the scene). Said possessively ("the cup's rim") the
    name already comes first. (The matcher passes the text with names masked as "object".)"""
    if " of " not in low:  # (before spelling the names: most lines have no "of")
        return low
    if _PART_OF_HEAD.search(low) is None:
        return low  # the pattern below with its lookahead cut to the determiner: no match, no names to spell
    spelled = sorted({"object", *(n.lower() for n in names if re.search(r"[a-z]", n.lower())),
                      *(w for n in names for w in re.findall(r"[a-z0-9'-]+$", n.lower()))}, key=len, reverse=True)
    if not spelled:
        return low
    known = "|".join(re.escape(n) for n in spelled)
    part = compiled(rf"\b{_DETERMINER}\s+(?:[a-z][a-z'-]*\s+)?[a-z][a-z'-]*\s+of\s+(?={_DETERMINER}\s+(?:{known})s?\b)")
    return part.sub("", low)


_ATTRIBUTES = (
    frozenset("left right front back top bottom upper lower middle rear inner outer".split()),
    frozenset("red green blue yellow black white grey gray brown orange pink purple silver gold".split()),
    frozenset("big small large little tiny huge tall short long wide narrow".split()),
    frozenset("glass plastic metal wooden wood paper ceramic steel iron stone cardboard".split()),
)
"""Closed classes of modifiers: one value of a class names another thing than the scene's
own value of the same class ("right shoe" is not the "left shoe", "red box" not the
"black box", "plastic jar" not the "glass jar"); a modifier of another class ("the big mug"
for "coffee mug") is a description."""
_DESCRIPTIVE = frozenset("""
old new clean dirty empty full hot cold warm shiny nice same other first second last usual
whole entire heavy light open closed broken little wee
""".split())
"""Modifiers that describe a thing's state rather than name a kind of it: never a conflict."""


def _conflicting_modifier(modifier: str, head: str, names: Sequence[str]) -> bool:
    """Whether the modifier names another kind of the thing than every scene name with this
    head: a value of the same class ("right shoe" / "left shoe"), or a word of no class
    at all ("tea mug" / "coffee mug", "jam jar" / "glass jar"). Descriptions never conflict."""
    own = [w for n in names for w in [re.findall(r"[a-z0-9'-]+", n.lower())]
           if len(w) >= 2 and w[-1] in (head, head.rstrip("s"))]
    if not own or any(len(w) < 2 for w in own) or modifier in _DESCRIPTIVE:
        return False
    if any(w[-2] == modifier for w in own):
        return False
    for cls in _ATTRIBUTES:
        if modifier in cls:
            return all(w[-2] in cls for w in own)
    return modifier not in NOT_OBJECTS and modifier not in _STOP


_MOTION_GERUND = re.compile(
    r"(?:rush|dawdl|crawl|creep|speed|rac|zoom|hurry|hurry|swing|dipp|sagg|drift|veer|flail|lurch|dash|dart|"
    r"tear|bolt|wander|hover|climb|sink|drop|rise|dragg|scrap|grind|graz|bump|clipp|knock)ing"
)
"""What the motion does, said as a noun ("less of the rushing", "the dipping near the cup"):
no thing of the scene."""
_STOP = frozenset("""
and or but then while plus please a bit too so more less is was it its by to for with at in on of like as when
if again instead now though either very again slightly little also keeping going
over off up down out away around into onto past there here this that next time every
some any much enough all each again
would could should will can might must near nearer
""".split())


_ADVERBS = frozenset("""
almost already yet anyway anyhow today tonight maybe perhaps lol haha pls plz please thanks thx cheers ok okay
though altogether either neither as well too instead otherwise sometimes always never ever
fr frfr tbh ngl imo imho rn smh fyi btw af asf istg idk lmao lmfao jk ong deadass bruh fam innit tho ty pls plz
""".split())
"""(scope9: with the texting tails that close a clause, "its scraping the table fr, raise it", "brushing the desk ngl":
no word of a name, so "table fr" is the table.)"""


def _stop(word: str) -> bool:
    """A word that ends a noun phrase: a function word, or an adverb ("scraping the table
    almost" is the table, not a "table almost"; "-ly" words: "the cup really")."""
    return word in _STOP or word in _ADVERBS or (word.endswith("ly") and len(word) > 4)


def _second_of_name(word: str | None) -> str | None:
    """The second word of a two-word thing before a distance word ("the water jug further"),
    not a degree word ("the vase a bit further" is the vase)."""
    return None if word in (None, "a", "bit", "little", "tad", "touch", "lot", "much", "way", "more", "even",
                            "slightly", "further", "farther", "closer", "nearer", "away", "clear") else word


def known_objects_text(names: Sequence[str]) -> str:
    if not names:
        return "This scene has no objects."
    listed = ", ".join(f"the {n}" for n in names[:-1])
    listed = f"{listed} and the {names[-1]}" if listed else f"the {names[-1]}"
    return f"The objects I know here are {listed}."


_DESCRIPTION_WORDS = frozenset("""
other same first second third fourth last next previous final only one very actual real main usual whole entire
near far nearest closest farthest furthest nearby middle centre center lone single remaining
nearer closer further farther bigger smaller larger taller shorter higher lower
big small large little tiny huge tall short long wide narrow round square flat deep shallow
shiny dusty dirty empty heavy pretty ugly silly messy wobbly sticky tippy fancy plain cheap
good nice lovely bad poor dumb stupid damn darn bloody blasted freaking flipping ruddy wretched
precious beloved favourite favorite special important fragile delicate expensive valuable
half new old clean full hot cold warm cool wet dry open closed broken cracked chipped bent
glass plastic metal wooden wood paper ceramic steel iron stone cardboard tin china porcelain clay
left right front back top bottom upper lower rear inner outer
red green blue yellow black white grey gray brown orange pink purple silver gold golden dark light pale bright
poor ol' ole wee teeny tiny pot potted house indoor fine
""".split())
"""Words before a scene object's name that describe THAT thing (which one, its look, its state,
the speaker's feeling about it, where a plant is kept: "the pot plant"): "the big bowl", "that darn
cup", "the red apple". Any other word there is read as naming a kind (`kind_modified_names`)."""
_ADJECTIVE_ENDINGS = ("ed", "ful", "less", "ous", "ish", "ive", "est", "able", "ible", "ical")
_DETERMINERS_BEFORE = r"(?:the|that|this|my|your|its|our|his|her|their|a|an|some)"
_DETERMINER_WORDS = frozenset("the that this these those my your its our his her their a an some any each every no".split())


def kind_modified_names(text: str, names: Sequence[str]) -> list[tuple[str, str]]:
    """(the phrase, the scene name) for each scene object's name said with a noun before it that
    names another kind of thing ("the sugar bowl", "the coffee cup", "a crab apple" in a scene with
    a bowl, a cup, an apple): that is another object, or the words cannot tell, so it is never read
    as the scene's object unasked. A describing word is no kind ("the big bowl", "that darn cup":
    `_DESCRIPTION_WORDS` and adjective endings); nor is a possessive ("the baby's cup") or a word of
    the scene's own names ("the water jug"). Objects not named this way come from `absent_objects`."""
    low = normalise(text)
    known = _scene_object_words(tuple(names))[0]
    out: list[tuple[str, str]] = []
    for name in dict.fromkeys(names):
        words = _name_words(name)
        if not words or not all(w in low for w in words):
            continue  # both patterns spell every word of the name: a name not said matches neither (most lines),
            # so their patterns are not even built (a LaTTe run meets new names on every sample)
        for m in (_said_pattern(words).finditer(low) if _may_say_kind(low, words[0]) else ()):
            word = m.group(1)
            if (word in known or word in _DESCRIPTION_WORDS or word in _STOP or word in _ADVERBS or word in _DETERMINER_WORDS
                    or word in NOT_OBJECTS or not re.search(r"[aeiouy]", word) or word.endswith(("'s", "s'")) or word.endswith(_ADJECTIVE_ENDINGS)
                    or len(word) < 3 or word.endswith("er") and word[:-2] + "est" in _DESCRIPTION_WORDS):
                continue
            phrase = f"{word} {' '.join(words)}"
            if all(p != phrase for p, _ in out):
                out.append((phrase, name))
        for m in (_after_pattern(words).finditer(low) if _may_say_after(low, words[-1]) else ()):
            word = m.group(1)
            if (word in known or word in _DESCRIPTION_WORDS or word in _STOP or word in _ADVERBS or word in _PARTS
                    or word.rstrip("s") in _PARTS or word in _DISTANCE_TAIL or not re.search(r"[aeiouy]", word) or word in _TRAILING or word in NOT_OBJECTS
                    or len(word) < 3 or word.endswith("ly") or _no_english_word(word)):
                continue
            phrase = f"{' '.join(words)} {word}"
            if all(p != phrase for p, _ in out):
                out.append((phrase, name))
    return out


def _no_english_word(word: str) -> bool:
    """val15: a word after a name at a clause's end that no English word list has is a particle or a word of
    address of another language ("move away from the bowl ftit", "too near the cup kasi", "from the water jug
    walaal"), not a kind of thing: "the cup holder" stays another thing. The model's vocabulary is asked first, so
    the dictionary is read only for such rare words (`typos.is_real_word` asks it last)."""
    from extract_chat.language.typos import is_real_word

    return not is_real_word(word)


@lru_cache(maxsize=16384)
def _name_words(name: str) -> tuple[str, ...]:
    """The words of a scene name that `_kind_patterns` spells (articles left out)."""
    return tuple(w for w in re.findall(r"[a-z0-9']+", name.lower()) if w not in ("the", "a", "an"))


@lru_cache(maxsize=4096)
def _kind_patterns(name: str) -> tuple[tuple[str, ...], re.Pattern, re.Pattern] | None:
    """(the name's words, the pattern of a word before the name, of a word after it) for
    `kind_modified_names`: made once per name, not per line; None for a name of no words."""
    words = _name_words(name)
    if not words:
        return None
    return words, _said_pattern(words), _after_pattern(words)


_KIND_BEFORE = rf"\b{_DETERMINERS_BEFORE}\s+(?:[a-z][a-z'-]*\s+)?([a-z][a-z'-]*)\s+"
_WORD_AFTER = r"\s+([a-z][a-z-]*)(?=\s*(?:[,;.!?]|$|\b(?:and|but|please|pls|then|too|again|now)\b))"
_KIND_BEFORE_AT_END = re.compile(_KIND_BEFORE + r"\Z")
_WORD_AFTER_HERE = re.compile(_WORD_AFTER)


@lru_cache(maxsize=4096)
def _said_pattern(words: tuple[str, ...]) -> re.Pattern:
    """A word before the name ("the sugar bowl"): its group 1."""
    return compiled(_KIND_BEFORE + r"[\s-]+".join(re.escape(w) for w in words) + r"s?\b")


@lru_cache(maxsize=4096)
def _after_pattern(words: tuple[str, ...]) -> re.Pattern:
    """A word after the name in an object's slot ("from the bowl lid", at a clause's end): its group 1."""
    return compiled(_SLOT_WORDS + rf"{_DETERMINERS_BEFORE}\s+(?:[a-z][a-z'-]*\s+)?"
                    + r"[\s-]+".join(re.escape(w) for w in words) + _WORD_AFTER)


def _may_say_kind(low: str, first: str) -> bool:
    """Whether the name's first word is somewhere right after what `_said_pattern` needs before the name
    (a determiner and a word): False means that pattern cannot match, so it is not built for this name
    (building both patterns was a tenth of a LaTTe run, whose names are new on nearly every sample)."""
    at = low.find(first)
    while at >= 0:
        if _KIND_BEFORE_AT_END.search(low, 0, at) is not None:
            return True
        at = low.find(first, at + 1)
    return False


def _may_say_after(low: str, last: str) -> bool:
    """Whether the name's last word is somewhere right before what `_after_pattern` needs after the name (a
    word closing the clause): False means that pattern cannot match (see `_may_say_kind`)."""
    at = low.find(last)
    while at >= 0:
        if _WORD_AFTER_HERE.match(low, at + len(last)) is not None:
            return True
        at = low.find(last, at + 1)
    return False


_PARTS = frozenset("""
rim edge handle lid side top bottom base lip spout stem neck mouth spout cap brim middle centre center
area region end ends corner part half surface outside inside front back rear skin core tip
""".split())
"""Parts of a thing said after its name ("the bowl rim", "the cup handle"): that thing, no other."""
PART_NOUNS = _PARTS
"""The same, for the matcher (a part said bare beside one scene object's name is that object's part)."""
_TRAILING = frozenset("""
quicker faster slower higher lower sooner later better worse gentler softer harder tho though thx ty mate pal buddy
dude man guys folks everyone sir maam ma'am boss chief bro bruv bestie fam hun yet still instead either anymore altogether overall entirely
fine forever today tonight already anyway okay alright
keep keeps stay stays remain remains
itself themselves
""".split())
"""Words that may close a line after an object's name and are no noun of a kind ("past the cup quicker",
"further from the bowl, mate"; round 14: "very near to the cup itself" was refused for an absent "cup itself")."""
