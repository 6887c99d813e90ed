"""Words around a request that change nothing: openers, thanks, run-on clauses, "the arm's".

Why a module of its own: people wrap the same request in talk ("hey, ...", "ok so ...",
"..., thanks") and text without punctuation ("it seems slow go quicker"). Each guard of the
policy was written for the plain line, so each wrapping broke a different one: an opener hid
a chit-chat line from its guard ("um lift looks fine to me" moved up), a missing comma made
a complaint and its request one clause ("it stops short of his mouth come in closer" went
further away), "the arm's" was not read like "it's" ("the arm's going at a glacial pace" went
slower). The invariance check (`extract_chat.evaluation.invariance`) found these by
rewording lines the policy gets right; this module undoes the rewording before any guard
reads the line, so one fix serves every guard.

Each function returns the text and a note for the result's `notes` (None when unchanged).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.vocabulary import SPEED_COPULA, SPEED_NOUN

_AY_UP = r"(?:eh|ey|ay|'?ey)\s+up"
"""The North's and the Midlands' greeting, before a request or after its comma: no way up."""
_COURTESIES = (r"jërëjëf|jerejef|daalụ|daalu|biko|"
               # round 18 (set 18, after its measurement): Sesotho, Kinyarwanda, Tajik, Turkmen, Sinhala
               r"hle|ke\s+a\s+leboha|nyabuneka|murakoze|yego|lutfan|rahmat|tashakkur|haýyş|hayys|sag\s+bol|hawa|"
               r"karunakarala|istuti|ayubowan|dumela|mwaramutse|salom|"
               # round 19 (val19): Chichewa, Cebuano, Sundanese, Ewe, West Frisian, Galician
               r"chonde|zikomo|palihug|salamat|punten|hatur\s+nuhun|akpe|meɖekuku|medekuku|asjebleaft|tankewol|grazas|"
               # round 19 (set 19, after its measurement): Twi, Lingala, Kikuyu, Uyghur, Faroese, Luxembourgish, Breton
               r"mepa\s+wo\s+kyew|medaase|matondo|palado|ni\s+ngatho|nĩ\s+ngatho|yaxshimusiz|rehmet|rahmet|takk\s+fyri|"
               r"wannechgelift|merci\s+villmools|trugarez|mar\s+plij|"
               # round 20 (val20): Yiddish, Sicilian, Manx, Guarani, Aymara, Nahuatl, Kashmiri, Maithili, Inuktitut, Mizo
               r"zay\s+azoy\s+gut|a\s+dank|grazzi|pi\s+piaciri|gura\s+mie\s+ayd|aguyje|yuspagara|tlazohcamati|"
               r"meharbaeni\s+karith|shukriya|dhanyavaad|qujannamiik|ka\s+lawm\s+e|"
               # round 20 (set 20, after its measurement): Scottish Gaelic ("tapadh leat" was read as "left"), Maori,
               # Xhosa, Kirundi, Bemba, Bambara, Assamese, Konkani, Dhivehi, Occitan, Corsican, Bislama; Doric, Texas
               r"tapadh\s+leat|tapadh\s+leibh|mas\s+e\s+do\s+thoil\s+e|madainn\s+mhath|ciamar\s+a\s+tha\s+thu|kia\s+ora|"
               r"tēnā\s+koe|tena\s+koe|ngā\s+mihi|nga\s+mihi|molo|enkosi|nceda|amahoro|mwapoleni|natotela|ee\s+mukwai|"
               r"i\s+ni\s+ce|nomoskar|dhanyabad|dev\s+borem\s+korum|upkar\s+korun|shukuriyaa|adiu|se\s+vos\s+plai|mercé|"
               r"bonghjornu|per\s+piacè|tankyu(?:\s+tumas)?|plis|fit\s+like|howdy|ow\s+bist|"
               # round 21 (val21): Sakha, Chuvash, Marshallese, Ossetian, Dinka, Balinese, Minangkabau, Waray,
               # Kapampangan, Tulu, Khasi, Ladino ("söp, that is nearly right, ..." also went RIGHT)
               r"söp|doroobo|makhtal|tavtapuç|tavtapuc|tarkhasshăn|tarkhasshan|iokwe|kommol(?:\s+tata)?|aet|"
               r"dæ\s+bon\s+xorz|buznyg|cï\s+yï\s+bäk|yïn\s+acä\s+lec|om\s+swastiastu|suksma|nggih|tarimo\s+kasih|sanak|"
               r"maupay\s+nga\s+aga|alayon|mayap\s+a\s+abak|dakal\s+a\s+salamat|wa|solmelu|dhanyavada|"
               r"khublei(?:\s+shibun)?|hooid|grasias|kerida|cor|guv|ayuh|"
               # round 21 (set 21, after its measurement): Upper Sorbian, Ilocano, Friulian, Romansh, Papiamento,
               # Greenlandic, Northern Sami, Chamorro, Tetum, Kabyle, Tsonga, Tok Pisin; Orkney
               r"dobry\s+dźeń|dźakuju\s+so|prošu|prosu|naimbag\s+nga\s+aldaw|agyamanak|manong|mandi|graciis|par\s+plasê|"
               r"allegra|grazia\s+fitg|per\s+plaschair|bon\s+dia|danki|por\s+fabor|aluu|qujanaq|buorre\s+beaivi|giitu|"
               r"håfa\s+adai|hafa\s+adai|si\s+yu'os\s+ma'åse'|si\s+yu'os\s+ma'ase'|hunggan|bondia|obrigad[ao]|"
               r"halo\s+favor|azul|tanemmirt|avuxeni|inkomu|tenkyu(?:\s+tru)?|beuy")
"""Thanks, please and yes of other languages (Wolof, Igbo; Sesotho, Kinyarwanda, Tajik, Turkmen, Sinhala; Chichewa,
Cebuano, Sundanese, Ewe, West Frisian, Galician; Twi, Lingala, Kikuyu, Uyghur, Faroese, Luxembourgish, Breton; Yiddish,
Sicilian, Manx, Guarani, Aymara, Nahuatl, Kashmiri, Maithili, Inuktitut, Mizo; val21's twelve) said before or after a
request (rounds 17-21)."""
_PLEASE_NO_COMMA = r"chonde|palihug|punten|biko|meɖekuku|medekuku"
"""Please of other languages, which open a request without a comma ("chonde the bowl is too near, ..."; round 19,
val19: "chonde the bowl" was read as a thing done to the bowl)."""

_OPENER_WORD = (
    r"hey|hi|hello|oi|um+|uh+|uhm+|erm*|hmm+|mm+|oh|ah|look|listen|so|well|alright|all\s+right|"
    r"ok(?:ay)?|k|yeah|honestly|seriously|basically|anyway|anyways|good\s+grief|jeez|geez|gosh|man|dude|yikes|oof|"
    # round 19 (set 19, after its measurement): a term of address before its comma ("brah, anodda 1 cm" was refused)
    r"bro|brah|bruh|bruv|cuz|fam|"
    r"ugh+|meh|blimey|crikey|ooh|eh|sheesh|phew|"
    r"ok(?:ay)?\s+so|alright\s+so|so\s+yeah|right\s+so|"
    # round 15 (val15 and the tuning sets): exclamations of other languages before their comma ("aduh, too fast and too
    # high, slower and lower please" asked; "ħej, ...", "ejja, ...", "nossa, ...")
    r"aduh|aiyo+h?|aiya+h?|alamak|wah+|ejja|ħej|hej|ej|nossa|arre+y?|ayy+|oye|uff+|ajde|hajde|haide|joj|jao|yalla|bre|"
    # round 15 (set 15, tuning): a video call's asides before their dash ("one sec - yes I'm here - can you make the arm
    # slower" read "one sec" as an amount; not "sorry": "sorry, i was just writing something down" then went DOWN)
    r"one\s+sec|a\s+sec|one\s+second|one\s+moment|one\s+minute|just\s+a\s+(?:sec|second|moment|minute)|hang\s+on|"
    # round 16 (set 16, after its measurement): a phone's signature pasted in ("Sent from my iPhone. ok lower it")
    r"sent\s+from\s+my\s+(?:iphone|ipad|phone|android|samsung|galaxy|pixel|mobile)|"
    r"yes,?\s+i'?m\s+(?:here|back|listening)|can\s+you\s+hear\s+me|"
    # round 16 (val16): the North's greeting and Newfoundland's word of address ("eh up, is it on?" went UP, "b'y, ...")
    rf"{_AY_UP}|b'y|uff\s+da|mais|"
    # round 18 (set 18): Bermuda's greeting ("wa'appenin bye, this thing slower than the bus ...")
    r"wa'?appenin(?:\s+bye)?|wagwan|"
    # round 19 (val19): a theatre's cues before their mark ("lights up! now go faster" also went UP)
    r"(?:house\s+)?lights\s+(?:up|down|out)|curtain\s+(?:up|down)|places(?:\s+please)?|stand\s*by|"
    # round 20 (val20): a cheer and a commentator's call before their mark ("high five! now a bit slower near the cup"
    # asked what "five" was an amount of; "and it's off! but ..." asked)
    r"high[\s-]*fives?|(?:and\s+)?(?:it'?s|they'?re)\s+off|(?:but\s+)?oh\s+dear|dear\s+me|"
    # round 17 (val17 and set 17): thanks and please of other languages before their comma or point ("jërëjëf.
    # higher. and quicker.", "zehmet olmasa, to the right", "daalụ, now ...")
    rf"{_COURTESIES}|zehmet\s+olmasa|zəhmət\s+olmasa|na\s+gode|yekenyeley"
)
_OPENER = re.compile(
    # a discourse word before a comma (or a dash, colon, ellipsis): "hey, ...", "ok so, ..."
    rf"^\s*(?:(?:{_OPENER_WORD})\s*(?:,|\.\.\.|…|:|-|—|!|\.(?!\d))\s*)+"
    # fillers that need no comma: "um go up", "ok so go up", "hey go up"
    rf"|^\s*(?:(?:hey|hi|oi|um+|uh+|uhm+|erm+|hmm+|ok(?:ay)?\s+so|alright\s+so|so\s+yeah|{_PLEASE_NO_COMMA})\s+)+"
    # round 13, after set 13's measurement: the speaker's own reckoning, with or without its comma ("by my count 0.15
    # lower" was refused for an absent "count")
    r"|^\s*by\s+my\s+(?:count|reckoning|estimate|estimation|calculations?|measurements?|eye)\s*,?\s+"
    # round 18: "wait" typed without its comma before an order ("wait lower it" was refused as a pause); "wait for
    # ...", "wait there", "wait 2 seconds" stay pauses
    r"|^\s*(?:oh\s+)?wait\s+(?=(?:lower|raise|lift|drop|go|move|slow|speed|faster|slower|quicker|higher|closer|nearer|further|"
    r"farther|left|right|back|forward|forwards|make|bring|take|keep|no|nope|actually|sorry)\b)"
    # round 18 (val18): the filler "like" before a statement of degree ("like it is dead slow" went SLOWER: the frame
    # was not at the clause's start)
    r"|^\s*like,?\s+(?=(?:it'?s|its|it\s+is|this\s+is|that'?s|it\s+was)\s+(?:proper|dead|well|really|so|very|way|super|"
    r"too|bare|mad|like|literally|honestly|a\s+bit|kind\s+of|sort\s+of)\b)"
    # round 18: leave given before the request ("go ahead and lower it", "yes go ahead, slower" went FORWARD too)
    r"|^\s*(?:(?:yes|yeah|yep|ok(?:ay)?|sure|right|alright|so)[,\s]+)?go\s+ahead\s*(?:,|\.|!|:|-|—|\s+and\b)\s*(?=\S)"
    # an exclamation typed without its comma before a statement: "far out it's nearly there" (not "far out to the left")
    r"|^\s*(?:(?:let'?s\s+)?(?:get\s+)?(?:down|back)\s+to\s+business)\s+"
    r"|^\s*(?:far\s+out|good\s+grief|jeez|geez|gosh|yikes|oof|ugh+|sheesh|blimey|crikey)\s+"
    r"(?=(?:it|it's|its|that|that's|thats|this|the|i|i'm|im|you|you're|youre)\b)"
    # scope10: a word of candour typed without its comma before a degree ("tbh a bit high", "honestly a bit slow",
    # "frankly way too close to the cup" went UP, SLOWER, CLOSER: the complaint frame did not see its opening)
    r"|^\s*(?:honestly|frankly|tbh|ngl|truthfully|seriously|genuinely|basically|literally|imo|imho|to\s+be\s+(?:honest|fair|"
    r"frank))\s+(?=(?:a\s+(?:bit|little|tad|touch|wee\s+bit|smidge)|too|way\s+too|far\s+too|much\s+too|so|kind\s+of|sort\s+of|"
    r"quite|really|pretty|rather|slightly|very|super|bit|little|tad)\b)"
    # round 15: a word of address typed without its comma before a statement ("bro its too high and too slow" read
    # "bro it's too high" as one unclear part and asked)
    r"|^\s*(?:bro|bruv|mate|dude|fam|babe|hun|boss|chief|man)\s+(?=(?:it|it's|its|that|that's|thats|this|you|you're|youre|"
    r"u|ur|can|could|please|pls)\b)"
    # the robot addressed by name, typed without its comma: "ok robot it keeps almost bumping the jug please give
    # it some room" (the name kept the run-on reader from seeing the statement's subject, and it asked)
    r"|^\s*(?:(?:hey|hi|ok(?:ay)?|oi|yo|alright|so|um+|well)\s+)*(?:robot|bot|robo|mr\.?\s+robot|(?<=\s)arm)\s*[,!:]?\s+"
    r"(?=(?:it|it's|its|you|you're|youre|u|please|pls|can|could|would|will|i|i'm|im|the|that|this|just|why)\b)",
    re.IGNORECASE,
)
_TAIL = re.compile(
    r"(?:[\s,.!]+(?:thanks(?:\s+a\s+lot|\s+so\s+much)?|thank\s+you(?:\s+so\s+much)?|thx|ty|cheers|ta|"
    r"much\s+appreciated|appreciated|mate|buddy|pal|"
    # round 18: a "yeah" or an "asap" closing the request ("closer to the cup yeah" was refused for an absent "cup yeah")
    r"yeah|yep|yea|asap|"
    # round 20 (val20): a rhyme's close, "just so" ("..., so make it go faster and higher, just so" asked)
    r"(?<=,\s)just\s+so|"
    # round 13 (its validation set): a term of address or endearment after the request ("slower past the spray
    # bottle hun" was refused for an absent "spray bottle hun"; "another 10 percent, boy" was no follow-up), and
    # a thanks or a "well" in the speaker's language ("2 cm more, takk", "go up 0.2 then, jaeja")
    # (round 14, its validation set: "kid" and the Malayalam "chetta" as address, the Serbian "hvala" as thanks; its
    # report set, after the measurement: the Urdu "yaar", the Tamil "da", the Brummie "bab", the Danish "tak"; round
    # 15's validation set: the Cumbrian "marra"; words no English list has go by `_without_foreign_tail`; round 16 below)
    r"(?<!\bi )(?<!\bwe )(?<!you )(?<!they )(?<!'d )(?<!\boh )(?<!would )(?<!\bso )(?<!the )(?<!\ba )(?<!his )(?<!her )(?<!your )(?<!our )(?<!this )(?<!that )"
    r"(?<!to )(?<!for )(?<!with )(?<!from )(?<!\bat )(?<!\bby )(?<!\bmy )(?:my\s+)?"
    r"(?:hun|hon|honey|love|luv|pet|dear|darling|babe|bro|bruv|boyo|boy|our\s+kid|handsome|sweetheart|sweetie|"
    r"chief|boss|kid|marra|yaar|bab|da|takk|tak|hvala|jæja|ishi|krub|khrub|krap|khrap|chetta|chettan|chechi|bhai|bhaiya|"
    # round 16 (val16): Newfoundland's "b'y", the Khmer "bong" and the Uzbek "aka" (brother) ("raise her 1 b'y" dropped
    # its "1"; "keep at least 16 cm from the cup bong" was refused for an absent "cup bong")
    r"b'y|bong|aka|"
    # round 17 (val17): the East Midlands' "me duck" (a bare "duck" may be the order to go under)
    # (round 18, set 18: Sheffield's "duck" and Bermuda's "bye" after a comma: "further form the cup, duck" went DOWN)
    rf"(?:me|mi|m')\s*duck|(?<=,\s)duck|(?<=,\s)bye|{_COURTESIES})|"
    # round 17 (val17): the Midlands' greeting after the request, after its comma ("ten percent quicker, ay up" went UP)
    rf"(?<=,)\s*{_AY_UP}(?:\s+(?:me|mi|m')\s*duck)?))+\s*[.!]*\s*$",
    re.IGNORECASE,
)


_LAST_WORD_AFTER_COMMA = re.compile(r",\s*([^\W\d_][^\W\d_']{2,})\s*[.!]*\s*$")


def _without_foreign_tail(text: str) -> str:
    """val15: a last word after a comma that no English word list has and that is no slip of a word the assistant reads
    is a word of address or thanks of another language ("another 2 cm, marra", "1 cm more, walaal", "make that at
    least 17 cm, aper"): each follow-up asked what the word meant. A slip ("go up, fastr") is mended, not dropped."""
    m = _LAST_WORD_AFTER_COMMA.search(text)
    if m is None or len(text[:m.start()].split()) < 2:
        return text
    from extract_chat.language.typos import foreign_word

    if not foreign_word(m.group(1).lower()):
        return text
    return text[:m.start()]


_REGARDLESS = re.compile(r"\s*,\s*([a-z]+)\s+or\s+no\s+\1\s*[.!]*\s*$", re.IGNORECASE)
""""X or no X" closing a line ("it needs to get a move on, wedding or no wedding"): "whatever X", no request."""


def strip_discourse(text: str) -> tuple[str, str | None]:
    """(text without its opening discourse words and closing thanks, a note).

    "hey, go up", "um go up", "ok so go up" and "go up, thanks" are "go up". Only what
    carries no request is cut; the opening "right" (a direction or "OK": `speech_acts`),
    "no" ("no, the other way" rejects the last change), "now", an opening "thanks" ("thanks,
    back to it" is no order to go back) and "please" (a cue that a request follows) stay. Nothing is cut
    when nothing would be left."""
    out = text
    m = _OPENER.match(out)
    if m and out[m.end():].strip(" .!?,"):
        out = out[m.end():]
    m = _TAIL.search(out)
    if m and out[:m.start()].strip(" .!?,"):
        out = out[:m.start()].rstrip(" ,")
    out = _without_foreign_tail(out)
    regardless = _REGARDLESS.search(out)
    if regardless and out[:regardless.start()].strip(" .!?,"):
        out = out[:regardless.start()]  # round 18 (set 18): "..., wedding or no wedding" asked as an act alongside
    out = out.strip()
    if out == text.strip():
        return text, None
    return out, f"read {text.strip()!r} as {out!r} (the words around the request change nothing)"


# "the arm's going ..." is "it's going ...", "the arm's path" is a possessive
_SUBJECT_IS = re.compile(
    # (not after "of": "the speed of the robot is insufficient" is the speed's, read "the speed of it's ..." it asked)
    # (round 17: or with no article at the start of a clause, "robot's slow" went SLOWER)
    r"(?:(?<!\bof\s)\b(?:the|this|that|your|our|my)\s+|^\s*|(?<=[,;.!?]\s))(?:robot\s+arm|robot|arm|machine|thing|bot)"
    r"(?:'s|\s+is)\s+"
    r"(?!(?:path|route|motion|movement|trajectory|speed|pace|arm|hand|gripper|tool|tip|end|elbow|wrist|base|"
    r"spoon|way|line|course|position|height|own)\b)",
    re.IGNORECASE,
)


_MOTION_IS = re.compile(
    r"\b(?:the|this|that|your|our|my)\s+(?:(?:whole|entire|new|current)\s+)?(?:path|route|motion|movement|trajectory|run)'s\s+"
    r"(?=(?:off|over|out|up|down|too|way|far|much|a\s+(?:bit|little|tad|touch|lot)|still|really|slightly|not|just|all|pretty|"
    r"quite|rather|kind\s+of|sort\s+of|kinda|sorta|miles|leaning|drifting|sitting|going|running|heading|veering|hugging|"
    r"skewed|shifted|biased|crooked|lopsided|wonky|[a-z]+ing)\b)",
    re.IGNORECASE,
)
"""The motion's 's as "is" before a place, a degree or a gerund ("the whole path's off to the right",
"the route's way too low"); before a noun it is a possessive ("the path's end") and stays."""


_TOOL_FIRST = re.compile(
    r"(?:^|(?<=\band\s)|(?<=,\s))(?:the|your|that)\s+(?:spoon|fork|arm|robot\s+arm|robot|tool|gripper|tip)\s+"
    r"(?=(?:\d|(?:a\s+)?(?:bit|little|touch|tad|smidge)\b|slightly\b|much\b|way\b|higher\b|lower\b|further\b|farther\b|"
    r"closer\b|nearer\b|faster\b|slower\b|quicker\b))",
    re.IGNORECASE,
)
"""round 13 (its validation set): the tool named before a verbless change, "the spoon 2 cm higher and 25 percent
slower": the part "the spoon 2 cm higher" was too unlike any phrase for a part of a line and the whole line asked."""


_CLEFT = re.compile(
    r"\bit(?:'s|\s+is|\s+was)\s+(?P<thing>(?:the|that|this|my|your)\s+[a-z]+(?:\s+(?!that\b|which\b|it\b)[a-z]+)?)\s+"
    r"(?:that\s+|which\s+)?it\s+(?P<verb>crowds|hugs|hits|bumps|brushes|clips|grazes|scrapes|knocks|nudges|squeezes|"
    r"rubs|touches|skims|(?:clatters|bangs|crashes|runs)\s+into|(?:gets|comes|goes)\s+(?:too|so|way\s+too)\s+"
    r"(?:close|near)\s+to)(?=\s*(?:$|[,.!?;]))",
    re.IGNORECASE)
"""round 17 (val17): the thing put first, "it's the cup it crowds", is "it crowds the cup" (read as typed, no word
said which way: it asked)."""


def read_subject(text: str) -> tuple[str, str | None]:
    """(text with "the arm's" / "the robot is" read as "it's", a note).

    Every complaint frame of the policy starts with "it" ("it's too low", "it's going at a
    glacial pace"); users name the arm instead. A possessive ("the arm's path") stays. The tool
    named before a change with no verb ("the spoon a bit higher") is left out: it is what moves."""
    out = _TOOL_FIRST.sub("", _MOTION_IS.sub("it's ", _SUBJECT_IS.sub("it's ", text)))
    out = _CLEFT.sub(lambda m: f"it {m.group('verb')} {m.group('thing')}", out)
    if out == text:
        return text, None
    return out, f"read {text!r} as {out!r}"


# a new clause that gives an order: the verbs that start a correction
_ORDER_VERB = (
    r"go|come|get|keep|stay|give|pull|push|bring|raise|hurry|ease|tighten|liven|quicken|steer|nudge|shift|move|"
    r"make|take|put|try|aim|"
    # words that also describe ("it is slow", "it goes lower") start an order only with their particle
    r"slow\s+(?:down|it|up)|speed\s+(?:up|it)|back\s+(?:off|away|it)|step\s+(?:on|it\s+up)|"
    r"(?:lift|drop|lower)\s+(?:it|the|that|this)"
)
_CLAUSE_START = re.compile(
    # (not a noun before its verb: "the signal box shift went slow today", round 17)
    rf"\s(?=(?:{_ORDER_VERB})\b(?!\s+(?:went|was|were|is|are|has|had|did)\b))"
    # a request that starts with its own frame: "please ...", "just go ...", "can you ...", "never mind ...",
    # "i want ...": "it's kinda slow can you speed it up", "the robot goes very fast i want slow"
    # and a participle or "while" clause: "slower near the box keeping the drill bit pointed down" (refused once cut)
    rf"|\s(?=(?:keeping|holding|while|whilst)\s)"
    rf"|\s(?=(?:please|just\s+(?:{_ORDER_VERB})|(?:can|could|would|will)\s+(?:you|it|we)|never\s+mind|no\s+need|"
    # "it's ..." starts a clause, but not "how slow it is make it quicker" (an order follows, no predicate)
    rf"(?:you|we)\s+(?:can|could|may|might)|it(?:'s|\s+is)\s+(?!been\b|(?:{_ORDER_VERB})\b)(?=\w)|"
    r"i\s+(?:want|need|wish|would\s+like|'d\s+like|'d\s+prefer|prefer)|let'?s)\b)",
    re.IGNORECASE)
# an elliptic order after a noun phrase: "it's a slog quicker please", "it clips the bowl edge more room"
_ELLIPTIC_START = re.compile(
    r"\s(?=(?:just\s+)?(?:(?:a\s+)?(?:bit|little|tad|touch|lot)\s+|slightly\s+|much\s+)?"
    # not "more gently" (it says how the verb before it is done) nor "more than"
    r"(?:more|less|higher|lower|closer|nearer|further|farther|quicker|faster|slower)\b(?!\s+(?:than\b|\w+ly\b)))",
    re.IGNORECASE)
# a verb with two objects: "give the apple more room" is one order, not "give the apple" and "more room"
_TWO_OBJECTS = re.compile(
    r"\b(?:give|gives|giving|gave|leave|leaves|leaving|allow|allowing|afford|grant|offer|make|makes|making|keep|"
    r"keeps|keeping|get|gets|getting|take|takes|taking|want|need|needs)\s+(?:(?:it|him|her|them|me|us)\s+)?"
    r"(?:the|a|an|his|her|my|your|its|their|this|that)"
    r"\s+[a-z]+(?:\s+[a-z]+)?\s*$", re.IGNORECASE)
_NOUN_AHEAD = re.compile(r"\b(?:(?:a|an|some|another|one|any|no)(?:\s+\w+)?|the|this|that|my|your|his|her)\s*$",
                         re.IGNORECASE)
_JUST = re.compile(r"\s*just\s", re.IGNORECASE)
_AUXILIARY_END = re.compile(r"\b(?:to|can|could|will|would|should|must|may|might|do|does|did|\w+n'?t|not|never|is|are|"
                            r"was|were|be|i|you|we|they|it|it's|goes|go|moves|move|runs|seems|looks|feels|gets|got|"
                            r"went|moved|ran)\s*$", re.IGNORECASE)
_NOUN_PHRASE_END = re.compile(
    # not an amount ("make it a third slower", "a notch faster"): the comparative is measured by it
    r"\b(?:the|a|an|his|her|my|your|its|their|this|that|each|every)\s+(?!(?:way|bit|little|lot|tad|touch|third|"
    r"quarter|half|fifth|tenth|fraction|notch|hair|smidge|step|few|couple|inch|foot|cm|mm|centimetre|centimeter|"
    r"millimetre|millimeter|metre|meter|second|percent)s?\s*$)"
    r"[a-z]+(?:\s+[a-z]+)?\s*$"
    # or a clause that ends in a place or a time: "don't jab at his mouth like that slower there"
    r"|\b(?:like\s+that|like\s+this|there|again|every\s+time|each\s+time|all\s+the\s+time)\s*$", re.IGNORECASE)
# words after which an order verb continues the clause instead of starting one
_GOVERNS = re.compile(
    r"(?:\b(?:to|can|could|will|would|should|shall|must|may|might|do|does|did|don'?t|doesn'?t|didn'?t|won'?t|"
    r"wouldn'?t|can'?t|couldn'?t|shouldn'?t|not|never|always|and|or|but|then|i|you|we|they|he|she|it|let|let'?s|"
    r"'ll|'d|wanna|gonna|gotta|need|needs|want|wants|to|please|just|maybe|perhaps|make|makes|made|help|helps|"
    r"the|a|an|some|any|no|much|way|bit|little|lot|tad|touch|slightly|even|still|too|so|than|of|and|or|"
    r"very|really|rather|quite|pretty|kinda|kind|sort|sorta|more|less|go|come|get|keep|stay|move|"
    r"when|whenever|if|because|cause|cuz|since|while|until|unless|though|although|as|where|how|what|sure|"
    r"think|thought|guess|know|knew|say|said|feel|felt|mean|hope|bet|see|saw|notice|noticed|tell|told|like|"
    r"i'?m|you'?re|we'?re|they'?re|i'?ll|you'?ll|it'?ll|there|here|let|lets|should've|would've|"
    # safety10: "don't you dare speed up" went FASTER, cut as "don't you dare, speed up"
    r"dare|dares|daring|think\s+about|even)|\w+ly|\w+n'?t)\s*$",
    re.IGNORECASE,
)
# a finite clause before the order: a subject and something said of it
_SUBJECT = re.compile(
    r"^\s*(?:(?:the|this|that|my|his|her|your|our)\s+\w+(?:\s+\w+)?|it|it'?s|its|he|she|they|you|you'?re|"
    r"he'?s|she'?s|they'?re|there'?s|i'?m|i|we|we'?re|that'?s|this)\s+\w+",
    re.IGNORECASE,
)
# or an order, or a complaint without its subject: "don't upset the cup give it room", "way too low raise it"
_CLAUSE_OPENING = re.compile(
    rf"^\s*(?:(?:don'?t|do\s+not|never|please|just)\s+\w+|(?:{_ORDER_VERB})\b|"
    r"(?:way\s+|far\s+|a\s+bit\s+|bit\s+|kinda\s+|much\s+)?(?:too|so|very|super)\s+\w+|"
    r"there'?s|here'?s|what\s+an?\s+\w+|what'?s\s+\w+|what\s+is\s+\w+|how'?s\s+\w+|(?:more|less|higher|lower|closer|nearer|further|farther|quicker|faster|slower)\b)", re.IGNORECASE)
_NEVER_MIND = re.compile(r"\bnever\s+mind(?:\s+(?:it|that|this|them|about\s+(?:it|that)))?\b", re.IGNORECASE)
_ASIDE_END = re.compile(r"\b(?:lol|lmao|haha+|hehe|btw|anyway|anyways|jk|tbh|imo|ngl)\b(?=\s)", re.IGNORECASE)
_PUNCTUATED = re.compile(r"[,;:.!?()\u2014\u2013]|\s-\s")
_ENDS_THE_MOTION = re.compile(
    r"\b(?:end|ends|ending|finish|finishes|finishing|stop|stops|complete|completes|conclude|concludes)\s+"
    r"(?:the|its|your|this|that)\s+(?:whole\s+)?(?:motion|movement|move|path|trajectory|run|route|trip|journey|sweep|pass|"
    r"reach|arc|stroke)\s*$", re.IGNORECASE)
"""val15: "the spoon should end its trip closer to the bowl" is where the motion ends (an end point, refused), not
"..., closer to the bowl" (cut so, it moved closer)."""


def restore_clause_breaks(text: str) -> tuple[str, str | None]:
    """(a run-on line with a comma where its order starts, a note).

    "it stops short of his mouth come in closer" is "it stops short of his mouth, come in
    closer": a statement, then an order. Read as one clause, the complaint frame claims the
    order's direction word and flips it. Only a line without any punctuation is cut, only
    before a verb that starts a correction, only when a subject and a verb come before it,
    and never after a word that governs the verb ("you can get closer", "make it go")."""
    if _PUNCTUATED.search(text.strip().rstrip(".!?")):
        return text, None
    cuts = []
    starts = sorted([(m.start(), False) for m in _CLAUSE_START.finditer(text)]
                    + [(m.start(), True) for m in _ELLIPTIC_START.finditer(text)])
    for at, elliptic in starts:
        left, right = text[:at], text[at:]
        since = text[cuts[-1]:at].lstrip(" ,") if cuts else left  # the clause this cut would end
        if len(since.split()) < 2 or len(right.split()) < 2:
            continue
        if _GOVERNS.search(left) and not (_JUST.match(right) and not _AUXILIARY_END.search(left)):
            continue  # "just" starts a clause of its own: "it's nearly there just a tad closer"
        if not (_SUBJECT.match(since) or _CLAUSE_OPENING.match(since) or cuts):
            continue
        if not elliptic and _NOUN_AHEAD.search(left):
            continue  # "give it a light nudge up": the verb's word is a noun after an article
        if elliptic and _JUST.match(right):
            if _AUXILIARY_END.search(left):
                continue  # "it goes just a bit faster" says how it goes
        elif elliptic and (not _NOUN_PHRASE_END.search(left) or _TWO_OBJECTS.search(left) or _ENDS_THE_MOTION.search(left)):
            continue  # "it goes much faster": a comparative after a verb says what it does
        cuts.append(at)
    # "never mind (it)" is a clause of its own, and no negation of the order after it:
    # "ignore that scratch never mind it just go lower" went HIGHER
    for m in _NEVER_MIND.finditer(text):
        for at in (m.start() - 1, m.end()):  # the cuts sit on the space before a clause
            if at > 0 and text[:at].strip() and text[at:].strip() and at not in cuts:
                cuts.append(at)
    # a texting aside ends its clause: "it's snowing outside lol anyway closer to the apple"
    for m in _ASIDE_END.finditer(text):
        if text[m.end():].strip() and len(text[:m.start()].split()) >= 2 and m.end() not in cuts:
            cuts.append(m.end())
    cuts.sort()
    if not cuts:
        return text, None
    out = text
    for at in reversed(cuts):
        out = out[:at].rstrip() + "," + out[at:]
    return out, f"read the run-on line as {out!r}"


_DIRECTION_PART = (
    r"up|down|left|right|forward|forwards|back|backward|backwards|high|higher|low|lower|top|bottom|front|"
    r"fast|faster|slow|slower|quick|quicker|near|far|close|closer|away|over|under|above|below|side"
)
# the other half of a compound that keeps it a direction or a speed ("left-hand side", "slow-moving")
_KEEPS_DIRECTION = (
    r"hand|side|sided|most|ward|wards|up|down|left|right|front|back|top|bottom|axis|direction|moving|going|paced|"
    r"motion|mo|forward|forwards|backward|backwards|over|under|high|low|fast|slow|near|far|close|away|ish"
)
_COMPOUND = re.compile(r"\b([a-z]+)-([a-z]+)\b", re.IGNORECASE)
_DIR = re.compile(rf"(?:{_DIRECTION_PART})", re.IGNORECASE)
_KEEP = re.compile(rf"(?:{_KEEPS_DIRECTION})", re.IGNORECASE)
_SPEED_HEAD = re.compile(r"(?:fast|faster|slow|slower|quick|quicker)", re.IGNORECASE)


def join_word_compounds(text: str, names: tuple[str, ...] | list[str] = ()) -> tuple[str, str | None]:
    """(text with compounds like "forward-thinking" written as one word, a note).

    "forward-thinking", "left-handed", "back-up", "high-speed", "up-to-date" hold a
    direction word but name no direction; read word by word they moved the arm ("she is
    left-handed" went left). A compound stays as it is when both halves are direction or
    motion words, or one half makes it a direction ("left-hand side", "top-left",
    "slow-moving", "far-away"), and inside a scene object's name ("the quick-ship crate")."""
    joined = []
    named = " ".join(n.lower() for n in names)
    text, stammered = drop_stammers(text, named)

    def one(m: re.Match) -> str:
        a, b = m.group(1), m.group(2)
        if m.group(0).lower() in named:
            return m.group(0)
        a_dir, b_dir = _DIR.fullmatch(a) is not None, _DIR.fullmatch(b) is not None
        if not (a_dir or b_dir):
            return m.group(0)
        if (a_dir and _KEEP.fullmatch(b)) or (b_dir and _KEEP.fullmatch(a)):
            return m.group(0)
        if b_dir and not a_dir and _SPEED_HEAD.fullmatch(b):
            # round 18 (val18): a speed word heads the compound, and says its way: "jerky-quick", "lightning-fast"
            return f"{a} {b}"
        joined.append(m.group(0))
        return a + b

    out = _COMPOUND.sub(one, text)
    # "up-to-date", "down-to-earth": three parts, the first a direction word
    out2 = re.sub(r"\b(up|down|back|over|high|low|left|right)-(to|and|of|in|on|the)-([a-z]+)\b",
                  lambda m: (joined.append(m.group(0)), "".join(m.groups()))[1], out, flags=re.IGNORECASE)
    notes = [f"read {', '.join(map(repr, stammered))} as the word stammered"] if stammered else []
    if joined:
        notes.append("read " + ", ".join(repr(j) for j in joined) + " as one word, not a direction")
    return out2, "; ".join(notes) or None


_STAMMER = re.compile(r"\b((?:[a-z]{1,3}-){1,4})([a-z]+)\b", re.IGNORECASE)


def drop_stammers(text: str, named: str = "") -> tuple[str, list[str]]:
    """The line with each stammered word said once ("h-h-higher" is "higher", "sl-slower" "slower", "n-no" "no"),
    and the stammers read. Round 22 (val22): read as a compound, "h-higher, and, um, f-further forward" moved forward
    only, its height part dropped without a word. A stammer is one to three letters and a hyphen, once or more, each
    the start of the word after it and shorter than it: "no-no", "so-so", "bye-bye", "re-do" stay as they are. Read
before the repairs too (`matcher._read_before_typos`: "h-h-higher, n-no, lower" is "higher, no, lower"); `named`: the
scene's names, lower case, whose hyphens stay."""
    said: list[str] = []

    def one(m: re.Match) -> str:
        word = m.group(2)
        starts = m.group(1).rstrip("-").split("-")
        if m.group(0).lower() in named or not all(len(s) < len(word) and word.lower().startswith(s.lower()) for s in starts):
            return m.group(0)
        said.append(m.group(0))
        return word

    return _STAMMER.sub(one, text), said


def unshout(text: str) -> tuple[str, str | None]:
    """(a line typed in capitals, in lower case; a note).

    "SLOWR DOWN" is "slowr down": shouting adds urgency, not meaning, but some phrase
    readers are written for lower case ("SLOWR DOWN" also went down). Only a line that is
    nearly all capitals is lowered; "go 5 cm towards the TV" keeps its name."""
    letters = [c for c in text if c.isalpha()]
    if len(letters) < 3 or sum(c.isupper() for c in letters) < 0.8 * len(letters):
        return text, None
    return text.lower(), "read the line in capitals as lower case"


_SPEED_NAMED = re.compile(rf"\b{SPEED_NOUN}\b", re.IGNORECASE)
_HEIGHT_NAMED = re.compile(r"\b(?:high|higher|low|lower|height|tall|above|below|over|under|spoon|floor|table|ceiling)\b",
                           re.IGNORECASE)
_IT_UP_DOWN = re.compile(r"\b(?P<verb>bring|turn|take|knock|dial|tone|wind|crank|ramp)\s+(?:it|that|her|him)\s+"
                         r"(?P<way>down|up)\b", re.IGNORECASE)
_RAISE_IT = re.compile(r"\b(?P<verb>raise|lift|increase|boost|lower|drop|reduce|decrease|cut)\s+(?:it|that)\b(?!\s+(?:up|down)\b)",
                       re.IGNORECASE)
"""Round 15: "the speed is too low, raise it please" also went HIGHER (a verb of height with "it", the speed named)."""
_AMOUNT_IT = re.compile(r"(?<=[,;.!?]\s)(?P<verb>reduce|decrease|cut|increase|boost)\s+it\b(?=\s*(?:$|[,.;!?]|please|pls|"
                        r"thanks|a\s+(?:bit|little|touch|tad|lot)\b))", re.IGNORECASE)
"""An order of amount on "it" that opens its clause ("..., reduce it"): not a verb of height."""
_SPEED_TOO = re.compile(rf"\b{SPEED_NOUN}{SPEED_COPULA}\s+(?:\w+\s+)?too\b",
                        re.IGNORECASE)
"""The speed complained of ("the speed is too high"): then "lower it" is the speed's, whatever verb of height it takes."""
_ALSO = re.compile(r"\b(?:also|as\s+well)\b|\btoo\s*[.!?]*\s*$", re.IGNORECASE)
"""A second change said to come as well ("..., and lower it too"): "it" may be the arm there."""
_SPEED_AS_SUBJECT = re.compile(rf"\b{SPEED_NOUN}(?:\s+of\s+(?:the\s+)?[a-z]+)?{SPEED_COPULA}\b", re.IGNORECASE)
"""The speed as the subject of what is said ("the speed is too low, raise it"): only then is a bare "it" the speed's."""
_SPEED_STATE = re.compile(rf"\b{SPEED_NOUN}{SPEED_COPULA}?\s+(?:\w+\s+)?(?:too\s+)?"
                          r"(?:high|low)\b|\b(?:over|above)\s+the\s+(?:line\s+)?speed(?:\s+limit)?", re.IGNORECASE)
""""the speed is too low": a height word that is the speed's, not a height named."""
_SPEED_FINE = re.compile(rf"\b{SPEED_NOUN}{SPEED_COPULA}\s+(?:\w+\s+)?"
                         r"(?:fine|ok|okay|good|right|perfect|great|spot\s+on|alright|all\s+right)\b", re.IGNORECASE)
"""The speed named to say it is fine: "the speed is fine, bring it down" is about something else (the height)."""
_SLOW_HER_DOWN = re.compile(r"\bslow\s+(?:her|him|them|things|everything)\s+down\b", re.IGNORECASE)
_SPEED_COMPLAINT = re.compile(r"\b(?:too|so|way\s+too|far\s+too|much\s+too)\s+(?:(?P<fast>fast|quick|speedy|rushed|zippy)|"
                              r"(?P<slow>slow|sluggish|sleepy|pokey))\b", re.IGNORECASE)
_EASE_IT = re.compile(r"\b(?P<verb>bring|take|knock|dial|tone|wind|ease|notch)\s+(?:it|that|things)\s+(?P<way>down|up)\b"
                      r"(?=\s*(?:$|[,.;!?]|a\s+(?:bit|little|touch|notch|tad|smidge|peg|gear)|(?:please|pls|thanks|abit)\b))",
                      re.IGNORECASE)
"""Round 19 (val19): "it going too fast, ease it down a bit" also went DOWN: after a complaint of the speed the same
way ("too fast" and "down", "too slow" and "up"), a bare "ease it down", "bring it down a notch" is the speed's."""
_FACTOR_IT = re.compile(r"(?<=[,;.!?]\s)(?P<pre>(?:so|then|just|and)\s+)?(?P<verb>double|halve|triple|treble)\s+it\b"
                        r"(?=\s*(?:$|[,.;!?]|please|pls|thanks))", re.IGNORECASE)
"""Round 22 (val22): "the speed is too low, double it" and "too slow, so double it" went faster by the usual step, the
factor dropped without a word. After the speed named, or after a complaint of it the factor mends ("too slow" and
"double", "too fast" and "halve"), "double it" is "double the speed"."""


def _factor_of_the_speed(m: re.Match) -> str:
    """A `_FACTOR_IT` match said of the speed: "so double it" is "so double the speed"."""
    return f"{m.group('pre') or ''}{m.group('verb')} the speed"


def _names_height(text: str) -> bool:
    """Whether a line that names the speed also names a height: not the speed's own "too high" (`_SPEED_STATE`), nor,
    where the speed is complained of, a verb of height with "it" (round 16: "the speed is too high, lower it"; "..., and
    lower it too" may be the arm's)."""
    rest = _SPEED_STATE.sub(" ", text)
    if _SPEED_TOO.search(text) and not _ALSO.search(text):
        rest = _RAISE_IT.sub(" ", rest)
    return bool(_HEIGHT_NAMED.search(rest))


def read_speed_pronoun(text: str) -> tuple[str, str | None]:
    """(the line with "it" read as the speed it names, a note): set 13 (after its measurement, as tuning data) had
    "that's a lot of speed for a first try, bring it down" applied as LOWER and "too much way on, slow her down" as
    slower and lower. Where the line names the speed and nothing of height, "bring it down" is the speed's; "slow
    her down" is "slow it down" (the boat's "her", the arm's "him")."""
    out = _SLOW_HER_DOWN.sub("slow it down", text)
    if _SPEED_NAMED.search(out) and not _names_height(out) and not _SPEED_FINE.search(out):
        out = _IT_UP_DOWN.sub(lambda m: f"{m.group('verb')} the speed {m.group('way')}", out)
        if _SPEED_AS_SUBJECT.search(out):  # "speed it up and raise it a tad" raises the arm
            out = _RAISE_IT.sub(lambda m: f"{m.group('verb')} the speed", out)
        else:
            # round 21 (val21): "it runs at twice the tolerable speed, reduce it": a verb of amount, no height verb,
            # after the clause that names the speed, is the speed's (it asked)
            out = _AMOUNT_IT.sub(lambda m: f"{m.group('verb')} the speed" if _SPEED_NAMED.search(out[:m.start()])
                                 else m.group(0), out)
        out = _FACTOR_IT.sub(lambda m: _factor_of_the_speed(m) if _SPEED_NAMED.search(out[:m.start()]) else m.group(0),
                             out)
    elif (complaint := _SPEED_COMPLAINT.search(out)) is not None and not _names_height(out):
        way = "down" if complaint.group("fast") else "up"
        out = _EASE_IT.sub(lambda m: f"{m.group('verb')} the speed {way}" if m.group("way").lower() == way
                           and m.start() > complaint.end() else m.group(0), out)
        out = _FACTOR_IT.sub(lambda m: _factor_of_the_speed(m)
                             if m.start() > complaint.end() and (m.group("verb").lower() == "halve") == (way == "down")
                             else m.group(0), out)
    if out == text:
        return text, None
    return out, f"read {text!r} as {out!r}"


_TRAILING_OFF = re.compile(
    r"\b(it'?s|its|it\s+is|it\s+was|this\s+is|that'?s|the|a|an|so|really|too|very|way|bit|just|is|was|kind\s+of|"
    r"sort\s+of|and|but|a\s+bit)\s*(?:\.{2,}|\u2026)\s*(?=[a-z])", re.IGNORECASE)
"""An ellipsis after a word no clause ends on ("it's... really slow... faster maybe"): the speaker trailing off in the
middle of the clause, so the clause goes on."""


def join_trailing_off(text: str, names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line with a mid-clause ellipsis read as a space, a note); unchanged and None when it has none. Round 18
    (set 18, after its measurement): "it's... really slow" lost its "it's" (the frame of the complaint) and asked.
    `names` is unused: the matcher's early readers share one signature."""
    out = _TRAILING_OFF.sub(lambda m: f"{m.group(1)} ", text)
    if out == text:
        return text, None
    return out, f"read the trailing-off in {text!r} as one clause: {out!r}"
