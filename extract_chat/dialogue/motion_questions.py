"""Questions about the motion itself: "is it safe?", "why did you do that?".

Both are among the first things a person asks before running a corrected motion on a
real arm, and both were refused as "a question or a remark about the scene". The answers
come from what the session already knows: the robot stage's verdict on the current
trajectory and its closest approaches, and the last applied turn's record (feature,
similarity, phrase, notes). Whole lines only: "why so slow, go faster" is a correction."""

from __future__ import annotations

import re

import numpy as np

from extract_chat.deformation.distance import format_gap, surface_gap
from extract_chat.deformation.profiles import format_length

_SAFE = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+)[\s,]+)*(?:"
    r"(?:is|does)\s+(?:it|this|that|the\s+(?:motion|path|trajectory|new\s+path))\s+"
    r"(?:look\s+)?(?:safe|ok|okay|fine|alright|all\s+right|good|executable|feasible|ready)(?:\s+(?:to|for)\s+(?:run|go|use|the\s+robot|the\s+arm)(?:\s+it)?|\s+now)*"
    r"|(?:will|would|could|might|does|can)\s+(?:it|the\s+(?:arm|robot))\s+"
    r"(?:hit|touch|collide(?:\s+with)?|crash(?:\s+into)?|bump(?:\s+into)?|knock(?:\s+over)?)\s+(?:anything|something|stuff|the\s+\w+(?:\s+\w+)?)"
    r"|any\s+(?:collisions?|problems?|issues?|risks?)|(?:can|could)\s+(?:i|we|it)\s+run\s+(?:it|this|that)(?:\s+now)?"
    r"|safe\s+to\s+run(?:\s+(?:it|this|now))*|is\s+it\s+safe(?:\s+now)?"
    r")[\s?!.]*$",
    re.IGNORECASE,
)
_WHY = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|wait)[\s,]+)*(?:"
    r"why(?:\s+did\s+(?:you|u|it)\s+(?:do|change|pick|choose)\s+(?:that|this|it)|\s+that(?:\s+one)?|\s+this)?"
    r"|what\s+(?:did|have)\s+(?:you|u|it)\s+(?:just\s+)?(?:do|done|change|changed|understand)|what\s+(?:just\s+)?(?:happened|changed)"
    r"|what'?s\s+(?:just\s+)?(?:happened|changed)"
    r"|explain(?:\s+(?:that|this|yourself|the\s+last\s+(?:one|change|turn)))?|how\s+did\s+you\s+(?:read|understand|get)\s+that"
    # "which way did it go?", "where did it move?", "what direction did you move it": the last change
    r"|(?:which\s+way|what\s+(?:way|direction)|where|in\s+which\s+direction)\s+did\s+(?:it|you|u|the\s+(?:arm|path|robot))"
    r"\s+(?:just\s+)?(?:go|move|change|shift|get\s+moved)(?:\s+(?:it|the\s+path))?(?:\s+(?:just\s+now|then|now))?"
    r")[\s?!.]*$",
    re.IGNORECASE,
)


# a question about a change already made, naming it: "why did you move it up", "by how much did
# you raise it", "did it speed up?", "how far did it go left". Read as a correction, "why did you
# move it up" moved the path DOWN (a complaint's reading) and "by how much did you raise it" raised
# it 10 cm more: a question must never move the arm. "why didn't you go higher" is a complaint
# (no negation here), and so is "why is it so high" (no past action of the assistant's).
_ABOUT_LAST = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|wait|sorry|erm?)[\s,]+)*(?:"
    r"(?:why|how\s+come|by\s+how\s+(?:much|many\s+\w+)|how\s+(?:much|far|many\s+\w+))\s+(?:did|has|have)"
    r"|why'?d|did)\s+(?:you|u|it|the\s+(?:arm|robot|path|motion|spoon|tool))\s+(?:just\s+|really\s+|actually\s+)?"
    r"(?!not\b|never\b)(?:[a-z]+\s*){1,5}[?!.]*$"
    # "by how much?" right after a change (it was refused as a remark about the scene)
    r"|^(?:(?:so|ok|okay|and|but|um|hm+|wait|sorry)[\s,]+)*(?:by\s+)?how\s+(?:much|far)"
    r"(?:\s+(?:was\s+(?:that|it)|did\s+(?:it|you)\s+(?:go|move)|then|exactly))?[?!.]*$",
    re.IGNORECASE,
)


def asks_about_last_change(text: str) -> bool:
    """"why did you move it up?", "by how much did you raise it", "did it speed up?": a
    question about the change made, answered like "why did you do that?" (`why_answer`:
    what was understood and its effect, with 'undo' offered; with nothing changed yet, that
    nothing has been). Whole lines, no negation."""
    line = " ".join(text.split())
    return bool(_ABOUT_LAST.match(line)) and not re.search(r"n'?t\b|\bnot\b|\bnever\b", line, re.IGNORECASE)


_RUN = re.compile(
    r"^(?:(?:so|ok|okay|now|alright|then|great|good)[\s,]+)*(?:please\s+)?(?:can\s+you\s+|could\s+you\s+)?"
    r"(?:run|execute|simulate|play|try|test)(?:\s+(?:it|this|that|the\s+(?:motion|path|trajectory|movement)))?"
    r"(?:\s+(?:in|on)\s+(?:the\s+)?(?:sim|simulation|simulator|mujoco))?(?:\s+(?:now|please|for\s+me))*"
    r"[\s?!.]*$",
    re.IGNORECASE,
)


def asks_to_run(text: str) -> bool:
    """"run it", "execute", "simulate it", "try it in the simulation": a request to run the
    motion, which the words of a correction cannot be ("run it" was asked about as a speed,
    "simulate it" refused with the feature list). Whole lines only; answered with how to
    run it (`RUN_HINT`): /run is what runs, with its progress bar and Stop key."""
    return bool(_RUN.match(" ".join(text.split())))


RUN_HINT = ("I don't run the motion from words: type /run to run the current trajectory in the MuJoCo "
            "simulation (Escape or 'stop' stops it). 'is it safe?' checks it first.")


_HOW = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+)[\s,]+)*(?:"
    r"how\s+(?:long|fast|quick(?:ly)?|slow(?:ly)?)\s+(?:does\s+it\s+take|is\s+it(?:\s+now)?|does\s+it\s+(?:go|move|run)"
    r"|will\s+it\s+take|is\s+the\s+(?:motion|path|trajectory|run))"
    r"|how\s+(?:far|close|near)\s+(?:is\s+(?:it|the\s+(?:arm|robot|path|tool))\s+(?:from|to)|does\s+it\s+(?:get|come|pass)\s+"
    r"(?:to|near|by)?|(?:is|are)\s+(?:the\s+)?)\s*(?:the\s+)?\w+(?:\s+\w+)?"
    r"|how\s+(?:low|high)\s+does\s+it\s+(?:go|get)|what(?:'s|\s+is)\s+the\s+(?:closest|nearest)\s+(?:object|thing|point)"
    r")[\s?!.]*$",
    re.IGNORECASE,
)


_GOING_TO_HIT = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|wait)[\s,]+)*(?:is|are)\s+(?:it|we|the\s+(?:arm|robot|spoon|tool))\s+"
    r"(?:going\s+to|gonna|about\s+to|likely\s+to)\s+(?:hit|touch|collide(?:\s+with)?|crash\s+into|bump(?:\s+into)?|"
    r"knock(?:\s+over)?|clip)\s+(?:anything|something|stuff|the\s+\w+(?:\s+\w+)?)[\s?!.]*$", re.IGNORECASE)
"""'is it going to hit the cup' was refused as a remark about the scene."""


def asks_if_safe(text: str) -> bool:
    """"is it safe?", and the questions its answer answers ("how long does it take?", "how
    far is it from the cup?", "how low does it go?"), which were refused as "a question or
    a remark about the scene": the answer gives the duration, the closest approach to each
    object and the lowest point. Whole lines only."""
    line = " ".join(text.split())
    return bool(_SAFE.match(line) or _HOW.match(line) or _GOING_TO_HIT.match(line))


_AT_LIMIT = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|wait)[\s,]+)*(?:"
    r"(?:is|was)\s+(?:that|this|it)\s+(?:the\s+)?(?:max(?:imum)?|most|limit|furthest|farthest|highest|lowest|fastest|"
    r"slowest|closest|as\s+(?:far|high|low|fast|slow|close|much)\s+as\s+it\s+(?:goes|can\s+go|gets|will\s+go))"
    r"(?:\s+(?:it\s+(?:can|will)\s+(?:go|do)|possible|you\s+can\s+do))?"
    r"|(?:can|could)\s+(?:it|you)\s+(?:go|get|do)\s+(?:any\s+)?(?:further|farther|higher|lower|faster|slower|closer|"
    r"more)(?:\s+than\s+that)?"
    r")[\s?!.]*$", re.IGNORECASE)
_LIMIT_NOTES = ("stopped at", "stays", "edge of", "capped", "limit", "cannot", "can't")


def asks_if_at_limit(text: str) -> bool:
    """"is that the max?", "is that as far as it goes", "can it go any further?" after a change."""
    return bool(_AT_LIMIT.match(" ".join(text.split())))


def _last_applied(session) -> dict | None:
    """The newest turn that applied a change with features (asks, refusals and undos are
    skipped): what "is that the max?" and "why?" are both about."""
    return next((t for t in reversed(session.turns) if t.get("decision") == "applied" and t.get("features")), None)


def limit_answer(session) -> str:
    """Whether the last change stopped at a limit, by its own notes (a clearance, the fixed
    start, the edge of an object's reach, a speed cap), or else that it can go on."""
    turn = _last_applied(session)
    if turn is None:
        return "Nothing has been changed yet. Say how the motion should change."
    limits = [n for n in turn.get("notes") or [] if any(k in n.lower() for k in _LIMIT_NOTES)]
    said = f"The last change, {turn['utterance']!r} ({turn.get('effect') or 'no effect'})"
    if limits:
        return f"{said}, reached a limit: {'; '.join(limits)}."
    reach = (" No robot is loaded, so the arm's reach and joint limits are not checked (/robot NAME loads one)."
             if session.robot is None else "")
    return f"{said}, hit no limit: 'more' does it again, and the reply says if a limit stops it.{reach}"


def asks_why(text: str) -> bool:
    return bool(_WHY.match(" ".join(text.split())))


def safety_answer(session) -> str:
    """What the robot stage says about the current trajectory, and how close it gets."""
    snap, scene = session.current, session.scene
    points = snap.plan.tool_positions_world if snap.plan is not None else snap.trajectory.positions
    approaches = _approaches(snap.trajectory.positions, points, scene)
    if session.robot is None:
        verdict = ("There is no robot in this session, so nothing checks joint limits or the arm's links "
                   "(/robot NAME loads one).")
    elif snap.plan is None:
        verdict = f"No: the robot cannot execute the current trajectory ({snap.problem or 'the robot stage refused it'})."
    else:
        capped = " (the speed was capped to the robot's limits)" if snap.plan.speed_capped else ""
        verdict = (f"The robot stage accepts the current trajectory: every waypoint has an IK solution, joint "
                   f"position, speed and acceleration limits hold, the tool keeps its margins to the table and the "
                   f"objects and the arm's links clear them; it takes {snap.plan.duration_s:.1f} s{capped}.")
    tail = (" That is a check against the scene as modelled, not the real one: run it in the simulation "
            "first (/run).") if session.robot is not None and snap.plan is not None else ""
    return f"{verdict} {approaches}{tail}"


def _approaches(path: np.ndarray, points: np.ndarray, scene) -> str:
    """The closest approach to each object's surface, measured on the trajectory `path` as
    every reply's effect measures it (`surface_gap`: "closest approach to the cup's surface
    9.6 cm -> 12.8 cm" and then "is it safe?" give the same 12.8 cm; measured on the plan's
    samples it read 0.1 cm less), and the lowest of the tool's `points` above the table."""
    parts = [f"the {obj.name} {format_gap(surface_gap(path, obj), scene.units)}" for obj in scene.objects]
    text = f"Closest approach of the tool to each object's surface: {', '.join(parts)}." if parts else ""
    if scene.table_z is not None:
        pts = np.asarray(points, dtype=float)
        low_m = float(np.min(pts @ np.asarray(scene.frame.up))) - scene.table_z
        text += f" Lowest point {format_length(low_m, scene.units)} above the table."
    return text.strip()


def why_answer(session) -> str:
    """How the last applied turn was read: its words, the feature, the similarity and phrase, notes."""
    turn = _last_applied(session)
    if turn is None:
        return "Nothing has been changed yet, so there is nothing to explain. Say how the motion should change."
    feats = ", ".join(f["id"] for f in turn["features"])
    how = turn.get("explanation")
    if not how:
        # the chosen feature's own phrase and score ("higher": closest to 'Move higher' at 0.57), not
        # the top-scoring one's ('Low' at 0.67, which the direction words overruled: the notes say so)
        first = turn["features"][0]
        score = first.get("confidence", turn.get("confidence"))
        phrase = first.get("phrase") or turn.get("phrase")
        how = (f"it matched {feats}" + (f" at similarity {score:.2f}" if score is not None else "")
               + (f", closest to the phrase {phrase!r}" if phrase else ""))
    notes = "; ".join(turn.get("notes") or [])
    undo = "" if session.cursor == 0 else " Say 'undo' to take it back."
    return (f"The last change, {turn['utterance']!r}: {how}. Effect: {turn.get('effect') or 'none'}."
            + (f" Notes: {notes}." if notes else "") + undo)


# "how fast is it now?", "how far is that now", "what have you changed so far": the net effect of
# the changes in effect, against the scene's own motion. "how fast is it now?" was answered with
# "there is no robot in this session ..." (the safety answer, which gives no speed), and "how far is
# that now" after "forward 2 cm" "and 2 more" was refused: a person keeping count needs the total.
_PROGRESS = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|right|wait)[\s,]+)*(?:"
    r"how\s+(?:fast|quick|slow|far|high|low|close|near|much\s+(?:faster|slower|quicker|higher|lower|further|farther|"
    r"closer|nearer|more|less|has\s+(?:it|that)\s+(?:moved|changed)))\s+(?:is|are|does|has|did)\s+"
    r"(?:it|that|this|the\s+(?:arm|path|motion|robot|tool|trajectory|spoon))(?:\s+(?:go|get|gone|got|moved?|come|changed?))?"
    r"(?:\s+(?:now|so\s+far|in\s+(?:all|total)|altogether|then|overall))+"
    r"|how\s+(?:far|much)\s+(?:is\s+that|is\s+it|have\s+(?:we|you|i)\s+(?:moved|changed|gone|come|got(?:ten)?)(?:\s+(?:it|the\s+path))?)"
    r"(?:\s+(?:now|so\s+far|in\s+(?:all|total)|altogether|overall))*"
    r"|how\s+(?:far|much)\s+in\s+(?:all|total)|what(?:'s|\s+is)\s+the\s+(?:speed|height|total)(?:\s+(?:now|so\s+far))+"
    r"|where\s+(?:is\s+it|are\s+we)\s+(?:now|at)(?:\s+now)?"
    r"|what\s+(?:have\s+(?:you|we)\s+(?:changed|done)|has\s+changed|(?:is|are)\s+the\s+changes?)(?:\s+so\s+far)?(?:\s+in\s+(?:all|total))?"
    r"|(?:show|list|tell)\s+(?:me\s+)?(?:the\s+|all\s+the\s+|my\s+)?changes(?:\s+so\s+far)?"
    # "recap please", "can you summarise the changes", "what's different now?"
    r"|(?:(?:can|could)\s+(?:you|u)\s+)?(?:give\s+(?:me\s+)?)?(?:a\s+)?(?:recap|summary|summari[sz]e)(?:\s+(?:the\s+changes|of\s+the\s+changes|so\s+far|please|pls))*"
    r"|what(?:'s|\s+is)\s+different(?:\s+(?:now|so\s+far))*|what\s+did\s+(?:we|you)\s+change(?:\s+so\s+far)?"
    # "is that back to normal?", "is it the original speed now", "which way is it now"
    # "how many changes so far" (asked "relative to which object?")
    r"|how\s+many\s+(?:changes|corrections|steps)(?:\s+(?:have\s+(?:you|we)\s+made|are\s+there|in\s+effect))?"
    r"(?:\s+(?:now|so\s+far|in\s+(?:all|total)))*"
    r"|(?:is|are)\s+(?:it|that|this|we)\s+(?:back\s+(?:to\s+)?)?(?:(?:the\s+)?(?:normal|original|usual)|how\s+it\s+was"
    r"|where\s+(?:it|we)\s+(?:was|were|started)|the\s+(?:start|beginning))"
    r"(?:\s+(?:speed|pace|path|height|motion))?(?:\s+(?:now|again))*"
    r"|which\s+way\s+is\s+it\s+(?:now|off|out|going\s+now)"
    # "is it faster now", "is it any slower" (refused as a remark about the scene)
    r"|(?:is|was)\s+(?:it|that|this|the\s+(?:arm|motion|path))\s+(?:any\s+|much\s+|a\s+bit\s+)?(?:faster|slower|quicker|higher|"
    r"lower|further|farther|closer|nearer|further\s+away)(?:\s+(?:now|then|than\s+before))*"
    # "how far left is it now", "how much higher has it gone"
    r"|how\s+(?:far|much)\s+(?:left|right|up|down|forward|back|higher|lower|further|farther|closer|nearer|faster|slower)"
    r"\s+(?:is\s+(?:it|that)|has\s+(?:it|that)\s+(?:moved|gone|got(?:ten)?)|did\s+(?:it|that)\s+go)(?:\s+(?:now|so\s+far|in\s+(?:all|total)))*"
    # "is that enough?", "is it far enough now", "is that better": asked, so answered with what changed
    r"|(?:is|was)\s+(?:that|it|this)\s+(?:(?:far|high|low|close|fast|slow|quick|much)\s+)?(?:enough|better|right|correct)(?:\s+(?:now|then))*"
    r")[\s?!.]*$",
    re.IGNORECASE,
)


def asks_about_progress(text: str) -> bool:
    """"how fast is it now?", "how far is that now", "what have you changed so far?": a
    question about the changes in effect taken together (whole lines only)."""
    return bool(_PROGRESS.match(" ".join(text.split())))


_SHIFT_TOLERANCE_M = 1e-3
"""Shifts smaller than this (and speed ratios within 0.5%) are not reported as changes."""


def _largest_shifts(scene, start, now) -> list[tuple[str, float]]:
    """The largest shift between two trajectories along each of the person's directions that
    moved: ("down", 0.051) [scene units]."""
    if now.positions.shape != start.positions.shape:
        return []
    shift, found = now.positions - start.positions, []
    for positive, negative in (("up", "down"), ("right", "left"), ("forward", "back")):
        along = shift @ np.asarray(scene.frame.direction(positive))
        k = int(np.argmax(np.abs(along)))
        if abs(along[k]) > _SHIFT_TOLERANCE_M:
            found.append((positive if along[k] > 0 else negative, abs(float(along[k]))))
    return found


def _approach_changes(objects, start, now) -> list[tuple[str, float, float]]:
    """Each object's closest approach (`surface_gap`) that changed: (name, before, after)."""
    found = []
    for obj in objects:
        before, after = surface_gap(start.positions, obj), surface_gap(now.positions, obj)
        if abs(after - before) > _SHIFT_TOLERANCE_M:
            found.append((obj.name, before, after))
    return found


def progress_answer(session) -> str:
    """The net effect of the changes in effect against the scene's own motion: the speed
    ratio, the largest shift along each of the person's directions, the closest approach to
    each object that changed; and which changes those are (the history up to the cursor)."""
    scene, start, now = session.scene, session.initial.trajectory, session.current.trajectory
    if session.cursor == 0:
        return "Nothing has been changed yet: this is the scene's own motion. " + safety_answer(session)
    parts = []
    plan_before, plan_now = session.initial.plan, session.current.plan
    if plan_before is not None and plan_now is not None:
        parts.append(f"it takes {plan_now.duration_s:.1f} s (was {plan_before.duration_s:.1f} s)")
    speed_before = float(np.mean(start.speed)) if start.speed is not None else 1.0
    speed_now = float(np.mean(now.speed)) if now.speed is not None else 1.0
    if abs(speed_before) > 1e-9 and abs(speed_now / speed_before - 1.0) > 0.005:
        parts.append(f"speed x{speed_now / speed_before:.2f} of the original")
    parts += [f"{way} by up to {format_length(value, scene.units)}" for way, value in _largest_shifts(scene, start, now)]
    parts += [f"closest approach to the {name} {format_gap(before, scene.units)} -> {format_gap(after, scene.units)}"
              for name, before, after in _approach_changes(scene.objects, start, now)]
    steps = [s.label for s in session.history[1:session.cursor + 1]]
    listed = "; ".join(steps)
    effect = "; ".join(parts) if parts else "no measurable difference in speed, place or closest approaches"
    count = f"{len(steps)} change{'s' if len(steps) != 1 else ''} in effect"
    return f"Compared with the scene's own motion ({count}: {listed}): {effect}. 'undo' takes back the last one."


# "in cm please" after "down 2 inches", "what's that in inches?": the last change's lengths said in
# that unit (it was refused as out of scope)
_IN_UNIT = re.compile(
    r"^(?:(?:ok|okay|so|and|sorry|um|hmm+)[\s,]+)*(?:(?:can|could)\s+(?:you|u)\s+(?:say|give|tell\s+me)\s+(?:it|that)\s+)?"
    r"(?:(?:what'?s|what\s+is|how\s+much\s+is|how\s+far\s+is)\s+(?:that|it)\s+)?in\s+"
    r"(?P<unit>cm|centimet(?:er|re)s?|mm|millimet(?:er|re)s?|inch(?:es)?|in|metres?|meters?|m)"
    r"(?:\s+(?:please|pls|then|instead))*[\s?!.]*$",
    re.IGNORECASE,
)
_UNIT_M = {"cm": 0.01, "mm": 0.001, "in": 0.0254, "m": 1.0}


def asks_in_unit(text: str) -> str | None:
    """The unit ("cm", "mm", "in", "m") a line like "in cm please" asks for, or None."""
    hit = _IN_UNIT.match(" ".join(text.split()))
    if hit is None:
        return None
    unit = hit.group("unit").lower()
    return ("mm" if unit.startswith("mil") or unit == "mm" else "cm" if unit.startswith("cent") or unit == "cm"
            else "in" if unit.startswith("in") else "m")


def in_unit_answer(session, unit: str) -> str:
    """The last change's lengths in `unit`, measured between the trajectory before it and
    the one in effect: its largest shift along each direction and the closest approach to
    each object it names (metric scenes only: a LaTTe file's units have no metric scale)."""
    if session.cursor == 0:
        return "Nothing has been changed yet, so there is no length to say in another unit."
    label = session.current.label
    if session.scene.units != "m":
        return (f"The last change, '{label}', is in this scene's own units ({session.scene.units}); "
                "it has no metric scale to convert.")
    digits = 0 if unit == "mm" else 2 if unit == "m" else 1

    def length(value_m: float) -> str:
        return f"{abs(value_m) / _UNIT_M[unit]:.{digits}f} {unit}"

    scene, change = session.scene, session.current.change
    before, now = session.history[session.cursor - 1].trajectory, session.current.trajectory
    named = {m.feature.object.name for m in (change.matches if change is not None else ()) if m.feature.object}
    parts = [f"{way} {length(value)}" for way, value in _largest_shifts(scene, before, now)]
    parts += [f"closest approach to the {name} {length(gap_before)}{' inside it' if gap_before < 0 else ''} -> "
              f"{length(gap_after)}{' inside it' if gap_after < 0 else ''}"
              for name, gap_before, gap_after in _approach_changes(scene.objects, before, now) if name in named]
    if not parts:
        return f"The last change, '{label}', has no length to convert."
    name = {"cm": "centimetres", "mm": "millimetres", "in": "inches", "m": "metres"}[unit]
    return f"The last change ('{label}') in {name}: {'; '.join(parts)}."
