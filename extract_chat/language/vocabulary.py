"""The nouns several readers test a word against: what names the arm's motion, and what names the arm,
its parts and the sides of things. One list each, so a word added for one reader ("the revs are way too
high", round 15) is known to all of them; each reader adds only the words of its own question
(`polarity._MOTION_NOUNS`: after a direction word, a motion's adjective; `second_reading.MOTION_NOUNS`:
what "the ..." may name in a line applied without a yes; `unsupported.NOT_OBJECTS`: words in an object's
slot that are no object)."""

MOTION_NAMES = frozenset("""
altitude approach arc bpm course curve cycle delay distance dive elevation gap go height journey lag latency level
line motion move movement moves offset operation pace pass passes path place point procedure process program
programme rate revs route routine rpm run runs separation sequence speed spot standoff sweep swing swoop tempo
toolpath trajectory trip turns velocity way
""".split())
"""The motion itself, a stretch of it, or what it is measured by: "the arc", "the revs", "the gap"."""

ARM_AND_SIDES = frozenset("""
air arm back base bit bottom center centre edge end feeding first front gripper hand last left middle next one other
part rest right robot room same section side space start table thing tool top whole wrist
""".split())
"""The arm, its tool and parts, the table it works on, and the sides and parts of anything: "the wrist", "the
left", "the rest", "the middle"."""

SPEED_NOUN = r"(?:speed|pace|tempo|velocity)"
"""The four nouns that name the speed itself, as a regular-expression group: the readers that ask whether a line
speaks of the speed ("the pace is too high, bring it down") build their patterns on this one group, so a noun added
here is heard by all of them."""

SPEED_COPULA = r"(?:'s|\s+is|\s+was|\s+seems|\s+looks|\s+feels)"
"""What follows the speed as the subject of a remark: "the speed's", "the pace seems"."""

PICTURED_AFTER_THAN = (r"(?:a|an|my|your|his|her|our|their|the(?!\s+(?:last|previous|prior|first|second|third|original|"
                       r"default|usual|normal|standard|current|old|start|other|one|ones|rest|setting|settings|speed|pace|"
                       r"tempo|limit|height|distance|way|time|run|before|object|objects|demo|plan|path|route|line|"
                       r"trajectory|motion|robot|arm)\b))")
"""What opens a thing compared with after "than" that is a picture of the motion, not a measure for it: "slower
than a wet weekend", "slower than the incline on a Sunday" say how slow it is; "slower than the last run", "than
the default", "than the cup" (an object, masked as "object") are what the change is measured against."""
