"""A line typed the way people type in a chat, read as the line they meant (issue 14).

Why: every reader of the policy (the complaint frames, negation, the approvals, the scope
guards) is written for the punctuated line: "don't", "it's", "you're", "please", "a bit". In a
chat people type "dont", "its", "youre", "pls", "abit", "u", "ur", "n", "rn", "2 close",
"more slow", "too much near". Each form broke a different reader, some of them the worst way:
"bro its basically touching the apple" moved CLOSER ("its" is no "it's" for the complaint
frame), "youre right about that" moved right, "put ur foot down a bit" moved down, "slow down
near the cup n the teapot" dropped the absent teapot and slowed near the cup. The invariance
check (`evaluation/invariance.py`, its typing rewordings) found them; this reader writes the
line back in the words the other readers know, before any of them runs, so one fix serves
every reader.

What it does, in one pass of one compiled pattern (no per-line compile):
- apostrophes left out: "dont" -> "don't", "im" -> "i'm", "youre" -> "you're", "thats" ->
  "that's". Words that are also words are read by their neighbours: "its" is "it's" unless a
  thing it owns follows ("its path", "its slow pace") or a word that takes an owner comes
  before it ("on its way", "change its speed"); "cant", "wont" unless an article comes before
  ("the cant"); "lets" only where a request starts; "id" only before a verb of wanting;
  "ill", "well", "were", "hell", "shed" never (they are words more often than not);
- texting forms: "pls"/"plz" -> "please", "abit" -> "a bit", "alot", "lil", "u" -> "you" (not
  "u turn"), "ur" -> "you're" before what one is ("ur too close") else "your" ("ur foot"), "r"
  -> "are" beside a pronoun, "n" -> "and" between two words, "v" -> "very" before a word,
  "tho", "cuz", "w/" -> "with", "rn"/"atm" left out (it says when, and "go right rn" is no "at once"), "af" after a word -> dropped (an
  intensifier: "slow af" is "really slow");
- grammar of a learner: "the robot go" -> "the robot goes" (not after "make it", "can it", ...),
  "more slow" -> "slower" (the comparatives of the direction and speed
  words only), "more slower" -> "slower", "too much near" -> "too near", "too much down" ->
  "too low", "go to more up" -> "go more up", "please to come back" -> "please come back".

A word inside a scene object's name is never rewritten. The reader returns the text and a
note for the result's `notes` (None when nothing changed).
"""

from __future__ import annotations

import re

_CONTRACTIONS = {
    "dont": "don't", "doesnt": "doesn't", "didnt": "didn't", "isnt": "isn't", "arent": "aren't",
    "wasnt": "wasn't", "werent": "weren't", "hasnt": "hasn't", "havent": "haven't", "hadnt": "hadn't",
    "couldnt": "couldn't", "shouldnt": "shouldn't", "wouldnt": "wouldn't", "mustnt": "mustn't",
    "neednt": "needn't", "aint": "ain't", "im": "i'm", "ive": "i've", "youre": "you're", "youve": "you've",
    "youll": "you'll", "youd": "you'd", "theyre": "they're", "theyve": "they've", "theyll": "they'll",
    "weve": "we've", "thats": "that's", "whats": "what's", "theres": "there's", "heres": "here's",
    "wheres": "where's", "hows": "how's", "whos": "who's", "itll": "it'll", "thatll": "that'll",
    "u're": "you're", "u'll": "you'll", "u've": "you've", "u'd": "you'd", "itd": "it'd", "thatd": "that'd", "hes": "he's", "shes": "she's", "shouldve": "should've",
    "wouldve": "would've", "couldve": "could've", "cmon": "c'mon", "yall": "y'all",
    "doan": "don't",  # val15: Caribbean "doan rush so past de bowl" was read "down" (a slip), it went LOWER
}
"""Contractions typed without the apostrophe that are no English word without it."""

_TEXTING = {
    "pls": "please", "plz": "please", "plss": "please", "plez": "please", "pleez": "please", "pleeze": "please",
    "plse": "please", "abit": "a bit", "alil": "a little", "lil": "little", "alot": "a lot", "abt": "about",
    "bout": "about", "tho": "though", "altho": "although", "cuz": "because", "coz": "because", "bcuz": "because",
    "becuz": "because", "bc": "because", "rn": "", "atm": "", "thru": "through", "b4": "before",
    "rly": "really", "rlly": "really", "smth": "something", "sth": "something", "prolly": "probably",
    "nd": "and", "wat": "what", "wut": "what", "da": "the", "4ever": "forever", "in2": "into", "on2": "onto",
    "2day": "today", "2nite": "tonight", "fastly": "fast",
    # words10: "cn u go slwr", "thx, now slwr pls"
    "cn": "can", "thx": "thanks", "thnx": "thanks", "thnks": "thanks",
    # ways, shortened as in a note ("further fwd", "a bit more bwd")
    "fwd": "forward", "fwds": "forwards", "fwrd": "forward", "frwd": "forward", "bwd": "backward", "bwds": "backwards",
    "bkwd": "backward", "bkwds": "backwards", "dwn": "down",
    # words spelt with a digit ("too high m8" asked about the amount "m8": 8 of a unit "m")
    "m8": "mate", "m8s": "mates", "gr8": "great", "l8r": "later", "l8": "late",
    # round 16 (val16): "a bit mor to th lft" (the slip of "left" after "to th" was no side)
    "th": "the",
}
"""Texting forms that stand for one reading wherever they are typed."""

_MORE = {"slow": "slower", "fast": "faster", "quick": "quicker", "high": "higher", "low": "lower",
         "close": "closer", "near": "nearer", "far": "further", "rapid": "faster", "speedy": "faster"}
_COMPARATIVES = ("slower", "faster", "quicker", "higher", "lower", "closer", "nearer", "further", "farther", "better")
_TOO_MUCH_WAY = {"up": "too high", "down": "too low", "forward": "too far forward", "forwards": "too far forward",
                 "back": "too far back", "backward": "too far back", "backwards": "too far back",
                 "left": "too far left", "right": "too far right"}

_OWNED = frozenset((
    "path paths speed speeds pace route routes motion motions movement movements moves move trajectory arm hand "
    "hands gripper tool tip end elbow wrist base spoon position height heights course line approach distance own "
    "current usual normal new old last first next final whole top bottom side front grip joint joints start goal "
    "target turn turns place spot journey trip run runs swing arc descent climb shadow job best momentum direction "
    "clearance reach load cargo angle lane timing rhythm tempo stroke pass passes sweep loop lap middle finish "
    "ending beginning edge corner rim handle lid contents passage entry exit landing altitude elevation level "
    "velocity acceleration legs leg fingers claw head body parts part owner maker battery power cable motor "
    "motors settings setting limit limits range work task cycle feet toes time thing course sweet space room air "
    "berth breathing bubble margin").split())
"""Nouns a thing owns ("its path"): after them "its" stays the possessive."""

_TAKES_OWNER = frozenset((
    "on in of from to at with by for about into onto over under through along past near around across towards "
    "toward off than change changed slow slowed speed keep kept make made lower raise move moved shift adjust "
    "reduce increase lift drop watch check let give take lose lost find found do doing did done finish finished "
    "start started know get got set follow follows followed halve double cut ease boost up down is like "
    "hate love dislike").split())
"""Words after which "its" owns what follows ("on its way", "change its speed", "halve its pace")."""
_DEGREE_AFTER_LIKE = frozenset("proper dead well really so very too bare mad literally super".split())
"""round 18 (val18): after the filler "like", "its" before a degree is "it's" ("like its proper dead slow"); "like its
speed" still owns."""

_VERBS_BEFORE_ITS = frozenset((
    "drags takes makes keeps loses finds gets has does knows shows hits bumps clips follows changes wants needs "
    "gives deserves likes "
    "slows speeds lifts lowers raises moves shifts halves doubles").split())
_BARE_VERBS = {"go": "goes", "move": "moves", "come": "comes", "get": "gets", "stay": "stays", "keep": "keeps",
               "pass": "passes", "swing": "swings", "hit": "hits", "touch": "touches", "run": "runs"}
_THIRD_PERSON = frozenset("it arm robot machine bot".split())
_TAKES_BARE_VERB = frozenset((
    "make makes made let lets let's have has had see sees saw watch want wants need needs help helps can could will "
    "would should must may might did does do don't doesn't didn't to and or please just i you we they never not "
    "won't can't couldn't shouldn't wouldn't cant wont dont doesnt didnt couldnt shouldnt wouldnt").split())
_NEVER_OWNED = frozenset((
    "too so very really not a an the kinda getting going moving coming being still just almost nearly quite pretty "
    "super fine ok okay all also always never been gone basically practically literally totally definitely "
    "actually clearly barely hardly").split())
"""Words that never follow the possessive: "on its so slow" is "on, it's so slow"."""
_OWNED_SIDE = frozenset("side sides hand arm edge corner half part end wing wrist elbow joint leg flank".split())
_DIRECTION_AFTER_ITS = frozenset("left right up down back high low forward".split())

_YOU_ARE_NEXT = frozenset((
    "too so way very really going getting moving coming not still almost nearly a an kinda kind sort being fine ok "
    "okay good close near far fast slow quick high low doing right wrong basically literally about gonna always "
    "never just like super quite pretty all totally definitely clearly way better worse slower faster closer "
    "higher lower further done over under off on in at headed heading").split())

_BARE_SUBJECT = frozenset("robot arm machine".split())
_ARTICLES = frozenset("the this that my your its his her our their".split())
_SUBJECT_NEXT = frozenset("is was are go goes move moves run runs come comes very too so always still really".split())
"""A learner leaves the article out: "robot is very slowly" is "the robot is very slow"; and the
copula before a verb in -ing: "robot going very slow" is "the robot is going very slow". Both only
where a clause starts, so the complaint frames ("the robot is ...") read them."""
_ADVERB_AS_STATE = {"slowly": "slow", "quickly": "quick", "fastly": "fast", "speedily": "speedy"}
_COPULA = frozenset("is are was were it's its am be".split())
_DEGREE = frozenset("very too so really quite much extremely rather".split())
"""A manner adverb said after a copula is the learner's adjective: "is very slowly" is "is very slow"."""

_PRONOUN = frozenset("u you we they these those ur".split())
_U_KEEPS = frozenset("turn turns shape shaped bend bends bolt joint".split())
_REQUEST_START = frozenset("ok okay so now and then please pls plz hey um well alright".split())
_WANTING = frozenset("like love prefer rather want say feel be think appreciate go need".split())

_WORD = re.compile(r"(?:[A-Za-z]|\d(?=[A-Za-z]))[A-Za-z0-9/]*(?:['\u2019][A-Za-z]+)*")  # "can't", "4ever": one word
_CANDIDATES = frozenset({*_CONTRACTIONS, *_TEXTING, *_BARE_VERBS, *_BARE_SUBJECT, *_ADVERB_AS_STATE, "its", "cant", "wont",
                         "lets", "id", "u", "ur", "r", "n", "v", "b", "w/", "w/o", "af", "more", "much", "to", "go", "please"})
# a cheap gate: does the line hold any word the reader may rewrite?
_GATE = re.compile(r"(?i)(?<![\w'])(?:" + "|".join(sorted((re.escape(w) for w in _CANDIDATES), key=len, reverse=True))
                   + r")(?![\w'])")


_BEFORE_BE = frozenset("please pls plz can could will would should must to u you it just gonna wanna cud shud wud".split())
_YOU_GERUND = {"go": "going", "move": "moving", "come": "coming", "run": "running", "swing": "swinging"}
_DESCRIBING_DEGREE = frozenset("too so very really quite way".split())
_ORDER_CUES = frozenset("please pls plz".split())
_DESCRIBING = frozenset("too so very really always still quite just".split())
_DROPPED_IT_NEXT = frozenset("going moving getting coming running very too so really quite way kind".split())
"""After a copula that opens a line with no subject: the learner's "is going very slowly" is "it is going ..."."""


def _orders_the_robot(low: list[str], gaps: list[str], i: int) -> bool:
    """Whether "robot go more slow please" (the bare subject at `i`, a bare verb after it) is an order to the robot
    rather than a description: a comparative or "please" in the clause and no degree word that describes ("robot
    go too fast" is a complaint). A learner leaves the comma of address out; read as "the robot goes slower", the
    line described the motion, and "..., is scary" then went FASTER."""
    for j in range(i + 2, len(low)):
        if any(ch in gaps[j] for ch in ",;.!?"):
            break
        w = low[j]
        if w in _DESCRIBING:
            return False
        if w in _ORDER_CUES or w in _COMPARATIVES or (w == "more" and j + 1 < len(low) and low[j + 1] in _MORE):
            return True
    return False


_DROPPED_IT = re.compile(r"(?:^|[,;.!?]\s*)(?:is|was)\s+(?:" + "|".join(sorted(_DROPPED_IT_NEXT)) + r")\b", re.IGNORECASE)


_NOT_GERUND = frozenset("thing nothing something anything everything bring ring string".split())
_CLAUSE_END_WORDS = frozenset("and but please so now then more can could make".split())


_POLITE_WORDS = frozenset("please pls plz kindly".split())
_SMALL_WORDS = frozenset("a bit little tad lil touch".split())


def _asked_comparative(low: list[str], i: int) -> bool:
    """safety10: the bare verb before a comparative in a line that says please ("robot go more slow please, is
    scary"): the learner's order to the robot, not a description ("the robot goes slower" read as the complaint went
    FASTER). A "than" after it compares, a description, and stays."""
    if not _POLITE_WORDS.intersection(low) or "than" in low[i + 1:]:
        return False
    j = i + 1
    while j < len(low) and low[j] in _SMALL_WORDS:
        j += 1
    if j < len(low) and low[j] == "more":
        return j + 1 < len(low) and low[j + 1].isalpha() and low[j + 1] not in ("than", "and", "or", "of")
    return j < len(low) and low[j] in _COMPARATIVES


_WAYS = frozenset("left right up down forward forwards back backward backwards higher lower".split())


def _names_a_way(low: list[str], gaps: list[str], i: int) -> bool:
    """val15: the bare verb at `i` followed, in its clause, by a way to go before any word that describes ("it go
    more to de left", "it go higher"): the learner's "let it go ...", an order. Read as "it goes more to the left",
    a description of the motion, it went RIGHT. A degree word anywhere in the clause keeps it a description ("the
    robot go very fast", "it go up too much"), and so does "than". A slip right after the verb may be the way ("mek
    it go lowa" went HIGHER), so it counts as one."""
    from extract_chat.language.typos import is_real_word

    if i >= 2 and low[i - 2] in ("if", "when", "whether", "that", "because", "cause", "until", "unless"):
        return False  # "is more good if it go more fast": a clause of condition describes ("if it goes faster")
    way = False
    for j in range(i + 1, len(low)):
        if j > i + 1 and any(ch in gaps[j] for ch in ",;.!?"):
            break
        w = low[j]
        if w in _DESCRIBING or w == "than":
            return False
        way = way or w in _WAYS or w in _COMPARATIVES or (w == "more" and j + 1 < len(low) and low[j + 1] in _MORE)
        # a slip where the way should be ("mek it go lowa"): the typo reader comes after this one, so the verb stays bare
        way = way or (j == i + 1 and len(w) >= 3 and w.isalpha() and not is_real_word(w))
    return way


def _after_copula(low: list[str], i: int) -> bool:
    """Whether the word at `i` follows a copula, degree words between ("is very ...", "are too ...")."""
    j = i - 1
    while j >= 0 and low[j] in _DEGREE:
        j -= 1
    return j >= 0 and low[j] in _COPULA


def _meaning(word: str) -> str:
    """A typed word as the word it stands for ("pls" -> "please"), to read its neighbour by."""
    return _TEXTING.get(word) or _CONTRACTIONS.get(word) or word


def _case_like(typed: str, meant: str) -> str:
    return meant[:1].upper() + meant[1:] if typed[:1].isupper() else meant


def read_texting(text: str, object_names: tuple[str, ...] | list[str] = ()) -> tuple[str, str | None]:
    """(the line in the words the policy reads, a note); see the module docstring."""
    if _GATE.search(text) is None and _DROPPED_IT.search(text) is None:
        return text, None
    named = {w for n in object_names for w in n.lower().split()}
    words = list(_WORD.finditer(text))
    low = [m.group(0).lower() for m in words]
    out: list[str] = []
    last = 0
    said: list[tuple[str, str]] = []
    skip_to = -1
    gaps = [text[words[k - 1].end():words[k].start()] if k else text[:words[0].start()] for k in range(len(words))]
    addressed = -1  # the index of a bare verb that orders the robot ("robot go more slow please"): not conjugated
    for i, m in enumerate(words):
        if i <= skip_to:
            continue
        w = low[i]
        prev = low[i - 1] if i > 0 and text[words[i - 1].end():m.start()].strip() == "" else None
        nxt = low[i + 1] if i + 1 < len(low) and text[m.end():words[i + 1].start()].strip() == "" else None
        nxt2 = low[i + 2] if nxt is not None and i + 2 < len(low) else None
        start, end, meant = m.start(), m.end(), None
        if w in named or text[max(0, m.start() - 1):m.start()] in ("'", "-") or text[m.end():m.end() + 1] == "-":
            continue  # part of a name, after an apostrophe ("'n'"), or of a compound ("u-turn", "rock-n-roll")
        if w in _CONTRACTIONS and _CONTRACTIONS[w] != w:
            meant = _CONTRACTIONS[w]
        elif w == "da" and nxt is None:
            pass  # round 14: a closing "da" is the Tamil word of address ("closer to the cup da"), no "the"
        elif w in _TEXTING:
            meant = _TEXTING[w]
            if w in ("rn", "atm"):
                start, meant = (words[i - 1].end() if i else m.start()), ""  # no "go right now" (at once)
        elif w == "its":
            owned = nxt in _OWNED or (nxt2 in _OWNED and nxt not in ("too", "so", "very", "way", "a", "not"))
            if nxt in _DIRECTION_AFTER_ITS:
                owned = nxt2 in _OWNED_SIDE
            elif nxt == "way":
                owned = nxt2 not in ("too", "more", "less", "to", "so", "over", "under", "off", "out", "faster",
                                     "slower", "higher", "lower", "closer", "further", "quicker", "better", "worse")
            # after a verb "its" owns: "dragging its", "drags its", "lost its"
            verb_before = prev is not None and (prev.endswith(("ing", "ed")) or prev in _VERBS_BEFORE_ITS)
            if nxt in _NEVER_OWNED or (not owned and prev not in _TAKES_OWNER and not verb_before and nxt is not None) \
                    or (prev == "like" and nxt in _DEGREE_AFTER_LIKE):
                meant = "it's"
        elif w in ("cant", "wont"):
            if prev not in ("the", "a", "an", "his", "her", "its", "their", "of"):
                meant = {"cant": "can't", "wont": "won't"}[w]
        elif w == "lets":
            if prev is None or prev in _REQUEST_START:
                meant = "let's"
        elif w == "id":
            if (prev is None or prev in _REQUEST_START or prev in ("but", "so", "and")) and nxt in _WANTING:
                meant = "I'd"
        elif w in ("you", "u") and nxt in _YOU_GERUND and nxt2 in _DESCRIBING_DEGREE and (
                prev is None or any(ch in gaps[i] for ch in ",;.!?") or (i == 1 and prev in _BARE_SUBJECT)):
            # words10: a learner's present simple describes: "robot you go very fast, please slow" went FASTER ("you
            # go very fast" read as an order); "you go too close" is "you're going too close"
            end, meant, skip_to = words[i + 1].end(), f"you're {_YOU_GERUND[nxt]}", i + 1
        elif w == "u":
            if nxt not in _U_KEEPS and prev not in ("a", "the"):
                meant = "you"
        elif w == "ur":
            if nxt in _YOU_ARE_NEXT or (nxt or "").endswith(("ing", "ly")):
                meant = "you're"
            elif nxt is not None:
                meant = "your"
        elif w == "r":
            if prev in _PRONOUN or nxt in _PRONOUN:
                meant = "are"
        elif w == "n":
            # round 14: "too close 2 the water jug n 2 slow" ("2" is "too", a number to this reader, not a word)
            before_two = i + 1 < len(words) and re.fullmatch(r"\s+[24]\s+", text[m.end():words[i + 1].start()])
            if prev is not None and (nxt is not None or before_two) and not prev.isdigit():
                meant = "and"
        elif w == "v":
            if nxt is not None and nxt.isalpha() and nxt not in ("shape", "shaped", "neck"):
                meant = "very"
        elif w == "b":
            if prev in _BEFORE_BE and nxt is not None and nxt.isalpha():
                meant = "be"  # words10: "plz b more careful near da bowl" ("plan b", "part b" stay)
        elif w in ("w/", "w/o"):
            meant = "with" if w == "w/" else "without"
        elif w == "af":
            if prev is not None and prev.isalpha():
                start = words[i - 1].end()
                meant = ""
        elif w in _BARE_SUBJECT and prev is None and i == 0 and nxt in _BARE_VERBS and _orders_the_robot(low, gaps, i):
            meant, addressed = f"{w},", i + 1  # words10: "robot go more slow please" is "robot, go slower please"
        elif w in _THIRD_PERSON and w != "it" and prev == "the" and nxt == "it" and nxt2 in _BARE_VERBS:
            end, meant, skip_to = words[i + 1].end(), w, i + 1  # words10: a learner's "the robot it go": one subject
        elif w in ("is", "was") and (prev is None or any(ch in gaps[i] for ch in ",;.!?")) and nxt in _DROPPED_IT_NEXT:
            meant = f"it {w}"  # words10: "is going very slowly, can be more rapid?" ("is going" read as an order)
        elif w == "keep" and nxt == "distance" and (nxt2 is None or nxt2 not in ("from", "to", "with", "of")):
            end, meant, skip_to = words[i + 1].end(), "keep your distance", i + 1  # words10: a learner drops "your"
        elif w in _BARE_SUBJECT and nxt is not None and (prev is None or prev == "the") and (
                nxt in _SUBJECT_NEXT or (nxt.endswith("ing") and nxt not in _NOT_GERUND)):
            if prev is None:
                meant = f"the {w} is" if nxt.endswith("ing") else f"the {w}"
            elif nxt.endswith("ing"):
                meant = f"{w} is"
        elif w in _ADVERB_AS_STATE and _after_copula(low, i) and (nxt is None or nxt in _CLAUSE_END_WORDS):
            meant = _ADVERB_AS_STATE[w]
        elif w in _BARE_VERBS and i != addressed and prev in _THIRD_PERSON and not _asked_comparative(low, i) and not _names_a_way(low, gaps, i) and (
                i < 2 or (_meaning(low[i - 2]) not in _TAKES_BARE_VERB and not low[i - 2].endswith(("n't", "n\u2019t"))
                          # "make the arm go a little lower": the verb before the subject's article takes the bare
                          # verb too (read as "the arm goes ... lower", a description, it went HIGHER)
                          and not (i >= 3 and low[i - 2] in _ARTICLES and _meaning(low[i - 3]) in _TAKES_BARE_VERB))):
            meant = _BARE_VERBS[w]  # "the robot go very fast" is "the robot goes" ("make it go" stays)
        elif w == "more" and nxt is not None:
            if nxt in _MORE and prev not in ("no", "any", "the"):
                end, meant, skip_to = words[i + 1].end(), _MORE[nxt], i + 1
            elif nxt in _COMPARATIVES and prev not in ("no", "any", "the"):
                end, meant, skip_to = words[i + 1].end(), nxt, i + 1
            elif nxt == "good" and prev not in ("no", "any", "the"):
                end, meant, skip_to = words[i + 1].end(), "better", i + 1  # a learner's "more good"
        elif w == "much" and prev == "too" and nxt is not None:
            if nxt in _MORE or nxt in ("quickly", "slowly", "rapid", "speedy", "fastly"):
                start, end, meant, skip_to = words[i - 1].start(), words[i + 1].end(), "too " + nxt.replace("fastly", "fast"), i + 1
            elif nxt in _TOO_MUCH_WAY and nxt2 not in ("and", "or"):
                start, end, meant, skip_to = words[i - 1].start(), words[i + 1].end(), _TOO_MUCH_WAY[nxt], i + 1
        elif w == "to" and prev in ("go", "move", "come", "get") and nxt == "more":
            end, meant = words[i + 1].start(), ""
        elif w == "please" and nxt == "to" and nxt2 is not None and nxt2.isalpha():
            end, meant = words[i + 1].end(), "please"
        if meant is None or text[start:end].lower() == meant.lower():
            continue
        if start < last:
            continue
        out.append(text[last:start])
        out.append(_case_like(text[start:end], meant) if meant else "")
        said.append((text[start:end].strip(), meant))
        last = end
    if not said:
        return text, None
    out.append(text[last:])
    fixed = " ".join("".join(out).split())
    return fixed, "read the line as typed in a chat: " + ", ".join(
        f"{a!r} as {b!r}" if b else f"{a!r} left out" for a, b in said)
