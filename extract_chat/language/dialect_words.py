"""Dialect words read as the English words they are ("dinnae hug the cup" is "don't hug the cup").

Why: Scots speakers type as they speak, and the words of negation and degree are the ones that decide the way:
"dinnae" (don't), "ower close" (too close), "awfy" (awfully), "tae" (to), "gie" (give), "mair" (more), "aff"
(off). Unread, the negation was lost ("dinnae hug the apple" went CLOSER, "dinnae go sae fast" FASTER), "ower"
read as "over" (height), and the typo reader took "awfy" for "away" (so "awfy close tae the jug" held two
opposite ways and asked). This reader runs before the typo reader, one word for one word, with no guess: a
word is read only if it is in the table, and only whole. Most of the table is Scots (the module was
`scots.py` until round 18); Geordie words of the same kinds, Philadelphia's "wooder" (water) and Caribbean
English's "fastah" joined it, so it is named for what it holds: dialect words, one for one (and one form of
grammar, "needs brought": "needs to be brought").
"""

from __future__ import annotations

import re

_WORDS = {
    "dinnae": "don't", "dinna": "don't", "dinny": "don't", "disnae": "doesn't", "disna": "doesn't",
    "didnae": "didn't", "didna": "didn't", "cannae": "can't", "canna": "can't", "couldnae": "couldn't",
    "couldna": "couldn't", "wouldnae": "wouldn't", "wouldna": "wouldn't", "shouldnae": "shouldn't",
    "shouldna": "shouldn't", "willnae": "won't", "winnae": "won't", "wullnae": "won't", "isnae": "isn't",
    "isna": "isn't", "wasnae": "wasn't", "wasna": "wasn't", "arenae": "aren't", "hasnae": "hasn't",
    "havenae": "haven't", "mustnae": "mustn't",
    "awfy": "awfully", "tae": "to", "gie": "give", "gies": "give me", "mair": "more", "sae": "so", "aff": "off",
    "doon": "down", "oot": "out", "ye": "you", "ye're": "you're", "yer": "your", "gaun": "going", "haud": "hold",
    "fae": "from", "frae": "from", "wi": "with", "nae": "no", "richt": "right", "hing": "hang", "hingin": "hanging",
    "stoap": "stop", "slaw": "slow",
    # Aberdeen's Doric (round 20, set 20 after its measurement: "affa close tae the watter jug" asked; "far's it gaan?"
    # is "where's it going?", no distance)
    "affa": "awfully", "watter": "water", "gang": "go", "gaan": "going", "far's it": "where's it", "bittie": "bit",
    "quine": "girl", "loon": "boy",
    # Orkney and the West Country (round 21, set 21 after its measurement: "hid's no too slow, hid's too fast, beuy"
    # asked; "gert slow and too low, faster and higher" asked)
    "hid's": "it's", "gert": "very", "no too": "not too",
    # Scottish Gaelic's thanks, before the typo reader takes "leat" for "left" (set 20: "tapadh leat, slowre please"
    # also went LEFT)
    "tapadh leat": "thank you", "tapadh leibh": "thank you",
    # Geordie (round 13: "divvent gan so close to the cup pet" went CLOSER once the "pet" was read as an address)
    "divvent": "don't", "divvint": "don't", "gan": "go", "gannin": "going", "howay": "come on",
    # Philadelphia's "wooder" (round 17, val17: "too close to the wooder jug" was refused for an absent "wooder jug")
    "wooder": "water",
    # Caribbean English (round 17, set 17 after its measurement: "mek it go fastah" asked)
    "fastah": "faster", "slowah": "slower", "highah": "higher", "lowah": "lower", "closah": "closer",
    # Vincentian and other Caribbean English (round 19, val19: "wha happen to it? it slow slow, ..." asked)
    "wha happen": "what happened", "wha' happen": "what happened", "wa happen": "what happened",
    "quickah": "quicker", "furthah": "further",
    # Early Modern English, as people write it for fun (round 23, val23: "prithee, slow thy pace and rise a little"
    # rose only, "slow thy pace" dropped without a word)
    "thy": "your", "thine": "your", "thee": "you", "thou": "you", "ye olde": "the", "prithee": "please",
    "dost": "do", "doth": "does", "hath": "has", "'tis": "it's", "art thou": "are you", "thou art": "you are",
}
_WORD = re.compile(r"(?<![\w'])(?:" + "|".join(sorted(map(re.escape, _WORDS), key=len, reverse=True)) + r")(?![\w'])",
                   re.IGNORECASE)
_TOO_OWER = re.compile(r"(?<![\w'])ower(?=\s+(?:close|near|far|fast|slow|high|low|quick|quickly|slowly|much|tight|"
                       r"big|wide|rushed|sluggish)\b)", re.IGNORECASE)
""""ower" before a degree is "too" ("ower close"); elsewhere it is "over" ("ower the bowl")."""
_OWER = re.compile(r"(?<![\w'])ower(?![\w'])", re.IGNORECASE)
_WELL_AS_VERY = re.compile(
    r"(?:" + "|".join(rf"(?<=\b{w}\s)" for w in ("it's", "its", "is", "was", "that's", "thats", "proper", "be", "being"))
    + r")well(?=\s+(?:slow|slower|fast|faster|quick|quicker|high|higher|"
    r"low|lower|close|closer|near|far|rushed|sluggish|speedy)\b)", re.IGNORECASE)
""""well" before a degree, as England's South and Midlands say it: "it's well slow" is "it's very slow" (round 18:
read as the filler, the line had no way and asked)."""
_NEEDS_DONE = re.compile(
    r"\b(needs|need|wants|want)\s+(?=(?:brought|moved|lifted|raised|lowered|pushed|pulled|slowed|sped|speeded|taken|"
    r"shifted|put|nudged|kept|dropped|eased|turned|bumped|backed|pulled|tucked|edged|swung|set|given)\b)", re.IGNORECASE)
""""needs" before a past participle, as Pittsburgh, Scotland and the Midlands say it: "the arm needs brought back"
is "needs to be brought back" (round 18, val18: unread, nothing in the line asked for a change)."""

_DOE = re.compile(r"(?<!\bthe\s)(?<!\ba\s)(?<!\bthat\s)(?<!\bthis\s)(?<!\bmy\s)(?<![\w'])doe(?=\s*(?:[,.;!?]|$))",
                  re.IGNORECASE)
""""doe" closing a clause, as Detroit says "though" ("too close to the cup doe, back off": round 19, set 19, refused for
an absent "cup doe"); never the deer ("the doe")."""

_NO_AS_ANY = re.compile(
    r"\b((?:do|does|did|is|was|ca|wo|ai)n'?t|dont|aint|never)((?:\s+[a-z']+){0,2}?)\s+no(?=\s+(?:fast|slow|quick|high|low|clos|near|"
    r"furth|farth)[a-z]*r\b|\s+(?:more|less|better)\b)", re.IGNORECASE)
""""no" after a negation, before a comparative, as many Englishes double a negative: "it don't go no faster than a
snail" is "it doesn't go any faster" (round 22, val22: refused for a limit, "no faster than", it never set). A comparative
misspelt keeps its start and its last "r" ("no fastr" is read after the typo reader mends it)."""


def well_as_very(text: str) -> str:
    """The line with "well" before a degree said as "very" ("it's well slow"); the tag-question reader uses it too."""
    return _WELL_AS_VERY.sub("very", text)


def read_dialect_words(text: str) -> tuple[str, str | None]:
    """(the line with its dialect words read as English, a note naming them); unchanged and None when it has none."""
    said: list[str] = []

    def swap(m: re.Match[str], word: str | None = None) -> str:
        said.append(m.group(0).strip())
        return word if word is not None else _WORDS[m.group(0).lower()]

    out = _WORD.sub(swap, text)
    out = _TOO_OWER.sub(lambda m: swap(m, "too"), out)
    out = _OWER.sub(lambda m: swap(m, "over"), out)
    out = _WELL_AS_VERY.sub(lambda m: swap(m, "very"), out)
    out = _NEEDS_DONE.sub(lambda m: swap(m, f"{m.group(1)} to be "), out)
    out = _DOE.sub(lambda m: swap(m, "though"), out)
    out = _NO_AS_ANY.sub(lambda m: swap(m, f"{m.group(1)}{m.group(2)} any"), out)
    if not said:
        return text, None
    return out, f"read dialect words as English: {', '.join(repr(w) for w in dict.fromkeys(said))}"
