"""The words a person answers a question with: yes, no, cancel, and picking an option.

One list for everyone who reads an answer: the chat (a clarifying question, an offer to
learn a phrase) and curation (was a question answered with "no"?), so a word that means
"no" in the chat is read as "no" when the session is reviewed later.
"""

from __future__ import annotations

import re

YES = frozenset({"yes", "y", "yeah", "yep", "yup", "ya", "yea", "yh", "sure", "ok", "okay", "k", "kk", "correct",
                 "right", "please", "pls", "yes please", "yes pls", "do it"})
NO = frozenset({"no", "n", "nope", "nah", "naw", "nay", "no way", "nope nope", "none", "neither", "none of them",
                "none of those", "none of these", "neither of them", "neither of those", "no thanks", "no thank you",
                "wrong", "not that", "not those", "not that one", "no no"})
CANCEL = frozenset({"cancel", "never mind", "nevermind", "forget it", "stop", "skip"})
ORDINALS = {"first": 1, "second": 2, "third": 3, "1st": 1, "2nd": 2, "3rd": 3, "one": 1, "two": 2, "three": 3}

ANSWER_PUNCTUATION = " .!?"
"""Stripped from both ends of an answer before it is read ("no." and "yes!" count)."""


_CHAT_FORMS = {"ya": "yes", "yah": "yes", "ye": "yes", "yas": "yes", "yh": "yes", "yse": "yes", "yess": "yes",
               "k": "ok", "kk": "ok", "okk": "ok", "okey": "okay", "oki": "ok", "okie": "ok", "pls": "please",
               "plz": "please", "nah": "no", "naw": "no", "nop": "nope", "nvm": "never mind", "thx": "thanks",
               "ty": "thanks"}
"""Answers typed as in a chat (issue 14): "ya", "k", "nah", "yes pls" were read as no answer."""
_STRETCHED = re.compile(r"([a-z])\1+$")
_WORDS = re.compile(r"[a-z']+|[^a-z']+")


def _chat_word(word: str) -> str:
    """A chat form as its word: "yesss" -> "yes", "nooo" -> "no", "okk" -> "ok", "nah" -> "no"."""
    if word in _CHAT_FORMS:
        return _CHAT_FORMS[word]
    short = _STRETCHED.sub(r"\1", word)  # a last letter typed again and again
    if short != word and (short in YES or short in NO or short in _CHAT_FORMS or short in ("yup", "yeah", "nope")):
        return _CHAT_FORMS.get(short, short)
    return word


def answer_word(text: str, strip: str = ANSWER_PUNCTUATION) -> str:
    """The answer as a bare lower-case phrase, for looking up in the word lists ("hey, yes
    thanks" is "yes": `discourse.strip_discourse`; "ya", "k", "nah", "yesss" are "yes",
    "ok", "no", "yes")."""
    from extract_chat.language.discourse import strip_discourse

    word = strip_discourse(str(text))[0].lower().strip(strip)
    chat = "".join(_chat_word(w) for w in _WORDS.findall(word))
    if chat != word:
        chat = strip_discourse(chat)[0].strip(strip)  # "yes pls thx" -> "yes please thanks" -> "yes please"
    return chat


_YES_PHRASE = re.compile(
    r"(?:(?:ok(?:ay)?|yes|yeah|yep|yup|yea|sure|alright|all\s+right|fine|great|perfect|good|cool|right|please)[,!.\s]+)*"
    r"(?:ok(?:ay)?|yes|yeah|yep|yup|yea|sure|alright|all\s+right|"
    r"(?:please\s+)?(?:do\s+(?:that|it|so|this)|go\s+(?:ahead|for\s+it|on)|sounds\s+good|that'?s\s+fine|that\s+works|"
    r"please\s+do|why\s+not|absolutely|definitely|of\s+course|sure\s+thing|proceed|let'?s\s+do\s+(?:that|it)))"
    r"(?:[,!.\s]+(?:please|thanks|thank\s+you|then|now|mate))*")
"""A yes said in more words: "ok do that", "yes please, go ahead", "sure thing" (the bare words are `YES`)."""


def means_yes(word: str) -> bool:
    """`word` is an `answer_word`: one of `YES`, or a yes said in more words (`_YES_PHRASE`)."""
    return word in YES or bool(_YES_PHRASE.fullmatch(word))


def is_yes(text: str) -> bool:
    return means_yes(answer_word(text))


def is_no(text: str) -> bool:
    return answer_word(text) in NO


def is_cancel(text: str) -> bool:
    return answer_word(text) in CANCEL


def option_number(word: str, n: int) -> int | None:
    """Which of n numbered options a bare answer picks ("2", "the second", "option 3"), if any.

    `word` is already an `answer_word`; the result is 1-based."""
    word = re.sub(r"^(?:option|number|the)\s+", "", word)
    word = re.sub(r"\s+(?:one|option)$", "", word) if word not in ORDINALS else word
    if word.isdigit() and 1 <= int(word) <= n:
        return int(word)
    value = ORDINALS.get(word)
    return value if value is not None and value <= n else None
