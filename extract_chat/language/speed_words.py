"""Words for "slowly", "quickly" and "a little" from other languages, read as the English words they are
("piano piano near the apple" is "slowly near the apple").

Why: people who speak another language first say the speed in it, in the middle of an English line: "siga siga,
and higher please", "polako near the mouth", "a bit more devagar", "thoda jaldi karo". Unread, the word was no word at
all: the line asked what it meant (`cue_conflicts.foreign_words_before_place`), read its place alone as a distance
("piano piano near the apple" went CLOSER to the apple) or did the English half only ("siga siga, and higher" went
higher and no slower). The table holds well-known words only, each with its language for the note, and only words
no English line uses: a word that is also English ("piano", "pole", "siga", "small") is read only doubled, as it is
said ("piano piano", "pole pole", "small small"). A word is read whole, never guessed from a near spelling.
"""

from __future__ import annotations

import re

_SLOWLY = {
    # doubled: the single word is English or a name
    "piano piano": "Italian", "pian piano": "Italian", "siga siga": "Greek", "pole pole": "Swahili",
    "small small": "West African Pidgin", "pelan pelan": "Malay", "pelan-pelan": "Malay", "pelan2": "Malay",
    "alon alon": "Javanese", "alon-alon": "Javanese", "dahan dahan": "Tagalog", "dahan-dahan": "Tagalog",
    "dheere dheere": "Hindi", "dheere": "Hindi", "dhire dhire": "Hindi", "dhire": "Hindi", "aahista": "Hindi",
    "ahista": "Hindi",
    "polako": "Serbo-Croatian", "pomalu": "Czech", "powoli": "Polish", "lassan": "Hungarian",
    "devagar": "Portuguese", "devagarinho": "Portuguese", "despacio": "Spanish", "despacito": "Spanish",
    "langsam": "German", "langsamer": "German", "doucement": "French", "lentement": "French",
    "sakte": "Norwegian", "sakta": "Swedish", "hitaasti": "Finnish", "yavas": "Turkish", "yavaş": "Turkish",
    "medlenno": "Russian", "pomalo": "Slovak", "yukkuri": "Japanese", "nemmadiga": "Telugu", "mella": "Tamil",
    "mellaga": "Tamil", "nidhanavagi": "Kannada", "mora mora": "Malagasy", "moramora": "Malagasy", "sekin": "Uzbek",
    # round 17 (set 17, after its measurement)
    "nwayọ nwayọ": "Igbo", "nwayo nwayo": "Igbo", "nwayọọ": "Igbo", "nwayoo": "Igbo", "sannu sannu": "Hausa",
    "qes bel": "Tigrinya", "qes qes": "Tigrinya",
    # round 18 (set 18, after its measurement)
    "butle butle": "Sesotho", "butle": "Sesotho", "buhoro buhoro": "Kinyarwanda", "buhoro": "Kinyarwanda",
    "ohista ohista": "Tajik", "ohista": "Tajik", "ýuwaş ýuwaş": "Turkmen", "ýuwaş": "Turkmen", "yuwas yuwas": "Turkmen",
    "hemin hemin": "Sinhala", "hemin": "Sinhala",
    # round 19 (set 19, after its measurement): "asta" and "malembe" only doubled ("asta" is a name; a lone "malembe"
    # opens a remark as well: "malembe, I am still learning English")
    "breoo breoo": "Twi", "brɛoo brɛoo": "Twi", "breoo": "Twi", "brɛoo": "Twi", "malembe malembe": "Lingala",
    "kahora kahora": "Kikuyu", "kahora": "Kikuyu", "asta asta": "Uyghur",
    "goustadik": "Breton", "goustadig": "Breton",
    # round 20 (val20)
    "pamelekh": "Yiddish", "chianu chianu": "Sicilian", "mbegue mbegue": "Guarani", "mbegue": "Guarani",
    "k'achata": "Aymara", "yolic": "Nahuatl", "lotte lotte": "Kashmiri", "zawi zawi": "Mizo",
    # round 20 (set 20, after its measurement)
    "āta haere": "Maori", "ata haere": "Maori", "panono panono": "Bemba", "dooni dooni": "Bambara",
    "lahe lahe": "Assamese", "plan plan": "Occitan", "pianu pianu": "Corsican", "hallu": "Konkani",
    "slaodach": "Scottish Gaelic",
    # round 21 (val21)
    "mayĕpen": "Chuvash", "mayepen": "Chuvash", "sabyrgai": "Ossetian", "palan-palan": "Minangkabau",
    "palan palan": "Minangkabau", "hinay-hinay": "Waray", "hinay hinay": "Waray", "hinay": "Waray", "mellange": "Tulu",
    "suki suki": "Khasi", "avagar avagar": "Ladino", "avagar": "Ladino", "bytaannyk": "Sakha",
    # round 21 (set 21, after its measurement)
    "pomału": "Upper Sorbian", "pomalu pomalu": "Upper Sorbian", "inayad": "Ilocano", "planc planc": "Friulian",
    "plaun": "Romansh", "pocopoco": "Papiamento", "poco poco": "Papiamento", "despasio": "Chamorro",
    "neineik": "Tetum", "hi ku nonoka": "Tsonga", "isi isi": "Tok Pisin",
    # round 22 (val22)
    "chiano chiano": "Neapolitan", "a espacio": "Aragonese", "cian cianin": "Ligurian",
}
_QUICKLY = {
    "jaldi": "Hindi", "jaldi jaldi": "Hindi", "schnell": "German", "schneller": "German", "vite": "French",
    "plus vite": "French", "rapido": "Spanish", "rápido": "Spanish", "pobrzo": "Macedonian", "brzo": "Serbo-Croatian",
    "brže": "Serbo-Croatian", "bystro": "Russian", "hayaku": "Japanese", "tondaraga": "Telugu",
    "shesha": "Zulu", "tezroq": "Uzbek", "khutchej": "Belarusian", "da sauri": "Hausa",
    # round 18 (val18): doubled, as the single words are English
    "kwik kwik": "West African Pidgin", "sharp sharp": "West African Pidgin",
    # round 18 (set 18, after its measurement)
    "kapele": "Sesotho", "ka bonako": "Tswana", "vuba vuba": "Kinyarwanda", "vuba": "Kinyarwanda", "tez": "Tajik",
    "çalt": "Turkmen", "ikmanin": "Sinhala",
    # round 19 (set 19, after its measurement)
    "ntem ntem": "Twi", "ntɛm ntɛm": "Twi", "ntem": "Twi", "ntɛm": "Twi", "noki noki": "Lingala", "noki": "Lingala",
    "narua": "Kikuyu", "tez tez": "Uyghur", "séier": "Luxembourgish", "seier": "Luxembourgish", "buan": "Breton",
    # round 20 (val20)
    "gikh": "Yiddish", "lestu": "Sicilian", "pya'e": "Guarani", "jank'aki": "Aymara", "ihciuhca": "Nahuatl",
    "rang takin": "Mizo", "tappee": "Manx",
    # round 20 (set 20, after its measurement)
    "kia tere": "Maori", "khawuleza": "Xhosa", "joona": "Bambara", "khorkoi khorkoi": "Assamese", "lèu lèu": "Occitan",
    "leu leu": "Occitan", "prestu": "Corsican", "avahah": "Dhivehi",
    # round 21 (val21)
    "khăvărt": "Chuvash", "khavart": "Chuvash", "enggal-enggal": "Balinese", "enggal enggal": "Balinese",
    "dali-dali": "Waray", "dali dali": "Waray", "bega bega": "Tulu", "kloi kloi": "Khasi", "mas presto": "Ladino",
    "capek": "Minangkabau",
    # round 21 (set 21, after its measurement)
    "mas lihé": "Papiamento", "mas lihe": "Papiamento", "chaddek": "Chamorro", "lalais": "Tetum", "hariap": "Tok Pisin",
    # round 22 (val22)
    "ampressa": "Neapolitan",
}
_A_LITTLE = {
    "thoda": "Hindi", "thora": "Hindi", "thodu": "Gujarati", "konchem": "Telugu", "swalpa": "Kannada",
    "hanyane": "Sesotho", "saketek": "Minangkabau",
}
_LITTLE = {"podi": "Sinhala"}
"""round 18: "little" itself, said inside the English "a ... bit" ("lower the spoon a podi bit")."""
_ENGLISH = {**{w: "slowly" for w in _SLOWLY}, **{w: "faster" for w in _QUICKLY}, **{w: "a bit" for w in _A_LITTLE},
            **{w: "little" for w in _LITTLE}}
_LANGUAGE = {**_SLOWLY, **_QUICKLY, **_A_LITTLE, **_LITTLE}
_WORD = re.compile(r"(?<![\w'-])(?:" + "|".join(sorted(map(re.escape, _ENGLISH), key=len, reverse=True))
                   + r")(?![\w'-])", re.IGNORECASE)
_COMPARATIVE = {"slow": "slower", "fast": "faster", "quick": "quicker", "high": "higher", "low": "lower",
                "close": "closer", "near": "nearer", "far": "further"}
_LITTLE_THEN_STATE = re.compile(
    r"(?<![\w'-])(?P<little>" + "|".join(map(re.escape, _A_LITTLE)) + r")\s+(?P<state>" + "|".join(_COMPARATIVE)
    + r")(?![\w'-])", re.IGNORECASE)
""""a little" before a bare adjective says the change, as in the speaker's language: "thoda slow" is "a bit slower"
(read "a bit slow", it was the complaint, and went FASTER)."""
_DO_IT = re.compile(r"(?<=faster)\s+karo\b|(?<=slowly)\s+karo\b", re.IGNORECASE)
"""Hindi's "karo" (do it) after the word: "jaldi karo" is "faster"."""


def read_speed_words(text: str) -> tuple[str, str | None]:
    """(the line with its other languages' speed words read as English, a note naming them and their languages);
    unchanged and None when it has none."""
    said: list[str] = []

    def swap(m: re.Match[str]) -> str:
        word = " ".join(m.group(0).lower().split())
        said.append(f"{m.group(0)!r} ({_LANGUAGE[word]}: {_ENGLISH[word]})")
        return _ENGLISH[word]

    def swap_comparative(m: re.Match[str]) -> str:
        word = m.group("little").lower()
        said.append(f"{m.group('little')!r} ({_LANGUAGE[word]}: a bit)")
        return f"a bit {_COMPARATIVE[m.group('state').lower()]}"

    out = _WORD.sub(swap, _LITTLE_THEN_STATE.sub(swap_comparative, text))
    if not said:
        return text, None
    out = _DO_IT.sub("", out)
    return out, f"read words of other languages as English: {', '.join(dict.fromkeys(said))}"
