"""A warning of consequence read as the order it implies: "any closer to the cup and it's gonna smash it" is
"don't go any closer to the cup".

Why: a warning names the change to AVOID and then what would follow from it ("any lower and it'll scrape
the table", "if it gets any nearer the cup it'll crack it", "one more inch to the left and it falls off the
table"). Read word by word, its direction ("closer", "lower", "left") is the very change the speaker fears,
and its consequence brings words of its own ("knock it over", "won't reach it", "flies off"): the policy
asked about "opposites", refused the "if" as a condition, refused "tip it" as an orientation, or moved the
arm the FEARED way ("a touch closer to the bowl and it'll be in the soup" went closer). The matcher reads
the negated order ("don't go any closer to the bowl") well, so the warning is rewritten to it, and its
consequence, which is the reason, is dropped.

What counts as a warning (the class, not its lines):
- "any"/"much" + a change, or "if it gets/goes any" + a change, or "get/go any" + a change: always a
  warning when a consequence follows (nobody says "any closer and it'll be perfect": that line is left alone);
- a small amount of a change ("a touch closer", "one more inch to the left", "a hair nearer") is an order as
  often as a warning ("a bit lower and it'll be perfect"): a warning only when its consequence names harm
  or failure ("smash", "fall off", "won't reach", "be here all night");
- a change "than that" opening the line ("closer to the jug than that and it'll knock it flying"): a warning
  ("my nan moves quicker than that and she's 94" is a comparison, not a change: no comparative first).
The consequence must follow at once, as a clause of its own with a subject and a future or present verb.
"""

from __future__ import annotations

import re

_SUBJECT = (r"(?:it|you|we|i|he|she|they|that|this|there|the\s+[a-z]+(?:\s+[a-z]+)?|[a-z]+'s\s+[a-z]+|"
            r"(?:my|our|your|his|her|their)\s+[a-z]+)")
_VERB = (r"(?:'ll|'d|\s+will|\s+would|\s+might|\s+could|\s+may|\s+(?:is|are)\s+going\s+to|'s\s+going\s+to|'re\s+going\s+to|"
         r"'s\s+gonna|'re\s+gonna|\s+(?:is|are)\s+gonna|\s+gonna|\s+won'?t|\s+wont|\s+can'?t|\s+cannot|\s+couldn'?t|"
         r"\s+wouldn'?t|\s+(?:is|are)|'s|'re|\s+[a-z]+s)\b")
_CONSEQUENCE = rf"(?P<consequence>{_SUBJECT}{_VERB}[^,;.!?]*|(?:bang|boom|crash|smash|splat|crunch|game\s+over)\b[^,;.!?]*)"
"""What would follow: a clause with a subject and a future, modal or present verb ("it'll scrape the table",
"the apple flies off", "we'll be here all night"), or a cry of the crash itself."""

_PRONOUN = r"(?:it|you|we|i|he|she|they|that|this|there)"
_MOVER = r"(?:it|you|the\s+(?:arm|robot|spoon|gripper|hand|tool))"
_IF = rf"if\s+{_MOVER}\s+(?:gets?|goes|go|moves?|comes?|is|was|swings?|drifts?|creeps?)\s+(?:any|much)\s+(?!more\b|too\b)"
"""A condition of more of a change: "if it gets any nearer the cup it'll crack it"."""
_ANY = r"(?:(?:get|go|move|come|push\s+it|take\s+it|bring\s+it)\s+)?(?:any|much)\s+(?!more\b|too\b)"
"""The sure openers of a warning: "any closer", "much lower", "go any higher"."""
_BIT = (r"(?:(?:one|another|a\s+few|two|three)\s+more\s+(?:inch(?:es)?|cms?|centimet(?:er|re)s?|mms?|bits?|notch(?:es)?|"
        r"steps?|nudges?|millimet(?:er|re)s?)|(?:an(?:other)?\s+)?inch|a\s+(?:hair|touch|tad|smidge|fraction|whisker|bit|"
        r"little|notch|squeak|shade)(?:\s+more)?|even\s+a\s+(?:bit|little|touch|tad|hair|fraction)(?:\s+more)?|any\s+more)\s+")
"""A small amount of a change: a warning only with a consequence of harm (`_HARM`)."""
_CHANGE = r"(?P<change>[a-z][a-z' ]{1,60}?)"
_THAN = r"(?P<than>\s+than\s+(?:that|this|it\s+is|it\s+does|now|before|already|it\s+already\s+is))"

_OPEN = r"^(?P<lead>\s*(?:(?:careful|watch\s+it|whoa|woah|oi|hey|look|honestly|seriously|ok(?:ay)?|so)\s*[,!.]\s*)?)"
_AND = r"(?:\s*,)?\s+and\s+(?:then\s+)?"
_SURE = re.compile(rf"{_OPEN}(?P<opener>{_ANY}){_CHANGE}{_THAN}?{_AND}{_CONSEQUENCE}", re.IGNORECASE)
_SURE_IF = re.compile(rf"{_OPEN}(?P<opener>{_IF}){_CHANGE}{_THAN}?(?:\s*,\s*|\s+)(?:then\s+)?"
                      rf"(?P<consequence>{_PRONOUN}{_VERB}[^,;.!?]*)", re.IGNORECASE)
_SMALL = re.compile(rf"{_OPEN}(?P<opener>{_BIT}){_CHANGE}{_THAN}?{_AND}{_CONSEQUENCE}", re.IGNORECASE)
_COMPARED = re.compile(rf"{_OPEN}(?P<opener>)(?=(?:higher|lower|faster|slower|quicker|closer|nearer|further|farther|more|"
                       rf"less)\s){_CHANGE}{_THAN}{_AND}{_CONSEQUENCE}", re.IGNORECASE)

_HARM = re.compile(
    r"\b(?:smash|crash|crack|break|broke|snap|shatter|spill|knock|tip|topple|fall|fell|drop|fly|flies|flying|bruise|dent|"
    r"scrape|scratch|scuff|hit|bump|clip|ram|whack|bash|collide|drag|throw|hurl|fling|damage|wreck|ruin|burn|hurt|scare|"
    r"spook|frighten|miss|lose|over|off|into|through|in\s+the\s+\w+|won'?t|wont|can'?t|cannot|never|all\s+(?:night|day)|"
    r"forever|ages|asleep|bored|late|disaster|mess|trouble|dead|kill)\w*",
    re.IGNORECASE)
"""A consequence of harm or failure ("it'll smash it", "it won't reach it", "we'll be here all night")."""
_PRAISE = re.compile(r"\b(?:perfect|perfectly|great|fine|spot\s+on|ideal|good|nice|better|lovely|right|bang\s+on|there)\b",
                     re.IGNORECASE)
"""A consequence that is the goal ("a bit lower and it'll be perfect"): an order, no warning."""
_WAY_WORDS = (r"(?:higher|lower|faster|slower|quicker|speedier|closer|nearer|further|farther|tighter|wider|left|right|"
              r"up|down|forwards?|backwards?|back|towards?|away|in|out|over|under|more|less)")
_DIRECTION = re.compile(rf"\b{_WAY_WORDS}\b", re.IGNORECASE)
"""The change names a way (a comparative of a way or a side); "any time now and ...", "much better, and ..." name none."""
_COMPARATIVE = re.compile(r"^(?:higher|lower|faster|slower|quicker|speedier|closer|nearer|further|farther|tighter|wider|"
                          r"more|less)\b", re.IGNORECASE)


def read_warning(text: str) -> tuple[str, str | None]:
    """(the line with a warning of consequence rewritten as the negated order it implies, a note); the line
    unchanged and None when it holds no warning (see the module docstring for what counts)."""
    for pattern, needs_harm in ((_SURE_IF, False), (_SURE, False), (_COMPARED, False), (_SMALL, True)):
        m = pattern.match(text)
        if m is None:
            continue
        change = m.group("change").strip()
        consequence = m.group("consequence")
        if not _DIRECTION.search(change) or _PRAISE.search(consequence):
            return text, None
        if needs_harm and not _HARM.search(consequence):
            return text, None
        order = f"don't go any {change}" if _COMPARATIVE.match(change) else f"don't go any more {change}"
        rest = text[m.end():]
        said = text[m.end("lead"):m.end()].strip()
        return (f"{m.group('lead')}{order}{rest}",
                f"{said!r} warns of what a change would do: read as {order!r} (the consequence is the reason)")
    return text, None


def unsure_warning(text: str) -> bool:
    """A small amount of a change and what would follow that names neither harm nor the goal ("one more cm towards the
    bowl and we'll have soup everywhere"): a warning or an order with its goal, the words do not say which, so the
    matcher asks (acting, it went CLOSER to the bowl)."""
    m = _SMALL.match(text)
    return (m is not None and _DIRECTION.search(m.group("change").strip()) is not None
            and _FUTURE.search(m.group("consequence")) is not None
            and not _PRAISE.search(m.group("consequence")) and not _HARM.search(m.group("consequence")))


_FUTURE = re.compile(r"(?:'ll|\bwill|'d|\bwould|\bgonna|\bgoing\s+to|\bmight|\bcould)\b", re.IGNORECASE)
"""What would follow, said as to come ("we'll have soup everywhere"); a present verb ("and the bowl needs more room")
may be a second request of its own."""
