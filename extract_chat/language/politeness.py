"""Polite "if" frames that wrap a request ("if it's no trouble, move it forward a bit").

Why a module of its own: two readers must agree on them. The scope check (`unsupported`)
would read the "if" as a condition and refuse the line; the direction lexicon (`polarity`)
would read their "no", "not" or "isn't" as a negation and flip a direction word in the
same clause ("if it's no trouble go left" would go right). Both claim these frames
first, so the request after them is read as said.

A frame is polite when what follows "if" is about the person's convenience, not about
the scene or the motion: trouble, bother, hassle, problem, or being fine/ok/possible, or
"you would", "you have a moment". "if the cup is there" and "if it gets near the bowl"
are conditions and stay so.
"""

from __future__ import annotations

_IT = r"(?:it|that|this)"
_BE = (r"(?:'?s|\s+is|\s+was|\s+isn'?t|\s+is\s+not|'?s\s+not|\s+wasn'?t|\s+won'?t\s+be|\s+wouldn'?t\s+be|\s+would\s+be|"
       r"'?d\s+be|\s+will\s+be|'?ll\s+be)")
_TROUBLE = r"(?:trouble|bother|hassle|problem|issue|imposition|effort|(?:big\s+)?deal|skin\s+off\s+your\s+nose)"

POLITE_IF = (
    r"if\s+(?:"
    # "if it's no trouble", "if it isn't too much bother", "if that's not a problem"
    rf"{_IT}{_BE}\s+(?:(?:no|not|not\s+too\s+much|too\s+much|not\s+a|not\s+any|any|a)\s+)?{_TROUBLE}|"
    # "if it's ok (with you)", "if that's alright", "if it's all the same to you"
    # (round 14: "if it is at all possible", "if it's at all ok")
    rf"{_IT}{_BE}\s+(?:at\s+all\s+)?(?:ok(?:ay)?|alright|all\s+right|fine|possible|cool|convenient|doable|all\s+the\s+same)"
    r"(?:\s+(?:with|to|by|for)\s+(?:you|everyone|you\s+guys))?|"
    # "if you would", "if you'd be so kind", "if you have a moment", "if you don't mind"
    # (round 20, val20: "a touch more right, if you might", a rhyme's courtesy)
    r"you(?:\s+(?:would|could|can|will|might|wouldn'?t\s+mind|don'?t\s+mind|do\s+not\s+mind|like|please|want|"
    r"(?:have|get|got)\s+(?:a|the)\s+(?:moment|minute|second|chance|sec|mo))|"
    r"(?:'d|\s+would|\s+could)\s+be\s+so\s+kind|(?:'d|\s+would)\s+(?:like|not\s+mind))|"
    # "if it were up to me", "if it was left to me": an opinion, not a condition
    r"(?:it|things)\s+(?:were|was|'?s|is)\s+(?:left\s+)?(?:up\s+)?to\s+me|i\s+(?:had|got)\s+my\s+way|i\s+were\s+you|"
    r"possible|at\s+all\s+possible|you\s+can\s+manage(?:\s+it)?|that\s+works(?:\s+for\s+you)?|"
    # round 17 (set 17, after its measurement): the old courtesy, "if it please you", "if it pleases you"
    r"it\s+please(?:s)?\s+(?:you|ye|thee|your\s+\w+)|"
    # round 18 (val18): leave asked, "if I may", "if I might", "if we may" ("If I may, chuck it forward a bit" was
    # refused as a condition)
    r"(?:i|we)\s+(?:may|might)(?:\s+(?:say|suggest|ask|add|be\s+so\s+bold))?(?=\s*(?:[,;:.!?\-]|$)))"
    r"(?![a-z'])"
)
"""The polite frames, as a pattern over lower-case text (no surrounding \\b)."""
