"""A person's taste granted before a complaint ("she likes it slow but this is too slow even for her") is no
request: the complaint after "but" is.

Why: the granted taste names a way of its own ("likes it slow", "prefers it fast", "is used to a gentle
pace"), which read as a request pulled against the complaint that follows, and the policy asked about
"opposites" or an "unclear part", though the line says one thing: even for that person the motion is too
slow. The concession is the speaker's allowance, the part after "but" the change asked for; so the
concession is set aside when what follows it has a way of its own.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

_PERSON = (r"(?:she|he|they|i|we|(?:my|our|his|her|their|the)\s+(?:\w+\s+)?(?:(?:patient|kid|child|son|daughter|dad|mum|mom|"
           r"mother|father|gran|granny|nan|nana|grandma|grandpa|grandad|granddad|husband|wife|partner|client|resident|boss|"
           r"customer|user|guest|team|crew|chef|nurse|carer|folk|parent|friend|mate|resident|kiddie|toddler)s?|children)|"
           r"(?:grandma|grandpa|granny|nan|nana|mum|mom|dad|gran|grandad))")
_TASTE = (r"(?:likes?|liked|prefers?|preferred|enjoys?|enjoyed|loves?|loved|(?:is|are|was|were|'s|'re|am|'m)\s+"
          r"(?:used\s+to|fine\s+with|ok(?:ay)?\s+with|happy\s+with|into)|(?:does|do)(?:n'?t|\s+not)\s+mind|(?:can|could)\s+"
          r"(?:handle|take|cope\s+with|manage))")
_CONCESSION = re.compile(
    rf"^\s*(?:(?:i\s+know|sure|ok(?:ay)?|yes|yeah|granted|look|now|normally|usually|generally|i\s+get\s+(?:it|that))\s*,?\s+)?"
    rf"(?:(?:normally|usually|generally|always|really)\s+)?{_PERSON}(?:\s+|(?='))(?:(?:normally|usually|generally|always|really|"
    rf"quite|does)\s+)?{_TASTE}\b(?P<granted>[^,;.!?]{{0,50}}?)\s*,?\s+(?:but|though|although|yet)\s+(?P<rest>\S.*)$",
    re.IGNORECASE)

_ORDER_WORDS = re.compile(r"\b(?:[a-z]+er|more|less|further|farther|than)\b")
"""A comparative is a change asked for ("i like it slower but only near the cup"), no taste granted."""


def read_concession(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line without a taste granted before "but", a note); unchanged and None when there is none, when the
    granted taste names a thing of the scene (it may say where) or a comparative (a change: "i'd like it higher")."""
    m = _CONCESSION.match(text)
    if m is None:
        return text, None
    granted = m.group("granted").lower()
    if _ORDER_WORDS.search(granted):
        return text, None
    if any(re.search(rf"\b{re.escape(n.lower())}s?\b", granted) for n in names):
        return text, None
    rest = m.group("rest")
    return rest, f"{text[:m.start('rest')].strip(' ,')!r} grants a person's taste: the request is {rest!r}"
