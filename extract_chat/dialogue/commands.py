"""Slash commands beside corrections: parsing, help text, and running them on a session.

`/undo` and plain `undo` both work; arguments are checked by `parse` so a command with
wrong arguments gets a usage line instead of doing something half-right. `run` looks
the command up in `HANDLERS` (name -> function of the session, the arguments and the
reply's turn fields), so a new command is a `Spec` and a handler. The file commands
(`/export`, `/load`, `/robot`) import the file formats and the robot model only when
used, so the TUI's command palette can import `SPECS` cheaply.
"""

from __future__ import annotations

import re
import shlex
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from extract_chat.dialogue import learning, planning, running
from extract_chat.dialogue.history import step_words
from extract_chat.dialogue.turns import Reply
from extract_chat.errors import UserInputError
from extract_chat.features.model import Feature
from extract_chat.language.discourse import strip_discourse
from extract_chat.scene import name_key

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session


@dataclass(frozen=True)
class Spec:
    name: str
    usage: str
    help: str
    nargs: tuple[int, int]


SPECS = {
    s.name: s
    for s in (
        Spec("help", "/help", "this list", (0, 0)),
        Spec("undo", "/undo", "go back one change", (0, 0)),
        Spec("redo", "/redo", "re-apply the change you undid", (0, 0)),
        Spec("reset", "/reset", "back to the initial trajectory (undo-able)", (0, 0)),
        Spec("features", "/features [FILTER]", "list the features and their phrases", (0, 1)),
        Spec("add", "/add FEATURE PHRASE", "teach a phrase, e.g. /add z_cart_increase lift it up", (2, 2)),
        Spec("forget", "/forget FEATURE PHRASE", "remove a learned phrase", (2, 2)),
        Spec("scene", "/scene", "show the objects, the table and the robot", (0, 0)),
        Spec("export", "/export FILE [--force] [--ros2-bag]",
             "write the current trajectory (scene format; .csv: joint trajectory; --ros2-bag: FILE is a new ROS 2 bag "
             "folder); a file that exists is kept unless --force",
             (1, 3)),
        Spec("load", "/load FILE [--force]",
             "open another scene (changes not written with /export are kept unless --force)", (1, 2)),
        Spec("robot", "/robot NAME|none", "switch robot (xarm6, ur5, panda, xarm7, a URDF, or none)", (1, 1)),
        Spec("run", "/run [sim|xarm]", "run the current trajectory (default: in the MuJoCo simulation)", (0, 1)),
        Spec("quit", "/quit", "leave", (0, 0)),
    )
}
ALIASES = {"exit": "quit", "q": "quit", "?": "help", "list": "features", "teach": "add"}
BARE_WORDS = {"undo", "redo", "reset", "help", "quit", "exit"}


@dataclass(frozen=True)
class Command:
    name: str
    args: tuple[str, ...]


def parse(line: str) -> Command | None:
    """A command, or None when the line is a correction."""
    text = line.strip()
    bare = strip_discourse(text)[0].strip(" .!").lower()  # "undo, thanks", "hey, undo that"
    bare = re.sub(r"^actually,?\s+", "", bare)  # "hmm, actually undo"
    if re.fullmatch(r"(?:undo|redo)\s+(?:that|it|this|the\s+last\s+one|please)", bare):
        bare = bare.split()[0]  # not "quit that", which is no wish to leave
    if text.lower() in BARE_WORDS or bare in BARE_WORDS:
        text = "/" + (text.lower() if text.lower() in BARE_WORDS else bare)
    if not text.startswith("/"):
        return None
    head, _, rest = text[1:].partition(" ")
    name = ALIASES.get(head.lower(), head.lower())
    spec = SPECS.get(name)
    if spec is None:
        raise UserInputError(f"unknown command /{head}; /help lists them")
    if name in ("add", "forget"):
        feature, _, phrase = rest.strip().partition(" ")
        args = tuple(a for a in (feature, phrase.strip().strip("'\"")) if a)
    else:
        try:
            args = tuple(shlex.split(rest))
        except ValueError as err:
            raise UserInputError(f"/{name}: {err}; usage: {spec.usage}") from None
    low, high = spec.nargs
    if not low <= len(args) <= high:
        raise UserInputError(f"usage: {spec.usage}")
    return Command(name, args)


def help_text(examples: tuple[str, ...] = ("stay further away from the cup", "go a bit lower")) -> str:
    """/help: how to talk to it (with `examples` this task and scene take), and the commands."""
    width = max(len(s.usage) for s in SPECS.values())
    lines = [f"Type a correction in plain words ({', '.join(repr(e) for e in examples)}), or:"]
    lines += [f"  {s.usage.ljust(width)}  {s.help}" for s in SPECS.values()]
    return "\n".join(lines)


# --- running a command on a session ----------------------------------------------------


def run(session: Session, cmd: Command, raw: str) -> Reply:
    """One parsed command -> its reply (UserInputError for a mistake the person can fix)."""
    handler = HANDLERS.get(cmd.name)
    if handler is None:
        raise UserInputError(f"unknown command /{cmd.name}; /help lists them")
    return handler(session, cmd.args, {"utterance": raw, "kind": "command"})


def _help(session: Session, args, info) -> Reply:
    return session.reply("info", help_text(session.examples()), decision="info", **info)


def _quit(session: Session, args, info) -> Reply:
    return session.reply("info", "Bye.", decision="info", quit=True, **info)


NOTHING_TO_UNDO = "Nothing to undo: this is the initial trajectory."


def _undo(session: Session, args, info) -> Reply:
    undone = session.timeline.undo()
    if undone is None:
        return session.reply("error", NOTHING_TO_UNDO, decision="error",
                             reason="nothing to undo", **info)
    return session.reply("applied", f"Undone: {step_words(undone)}.", decision="undo", **info)


def _redo(session: Session, args, info) -> Reply:
    redone = session.timeline.redo()
    if redone is None:
        return session.reply("error", "Nothing to redo.", decision="error", reason="nothing to redo", **info)
    return session.reply("applied", f"Redone: {step_words(redone)}.", decision="redo", **info)


def _reset(session: Session, args, info) -> Reply:
    if not session.timeline.reset():
        return session.reply("info", "Already at the initial trajectory.", decision="info", **info)
    return session.reply("applied", "Back to the initial trajectory (undo to go back).", decision="reset", **info)


def _features(session: Session, args, info) -> Reply:
    return session.reply("info", features_text(session, args[0] if args else None), decision="info", **info)


def _scene(session: Session, args, info) -> Reply:
    return session.reply("info", scene_text(session), decision="info", **info)


def _add(session: Session, args, info) -> Reply:
    feature = find_feature(session, args[0], phrase=args[1])
    return learning.learn(session, feature, learning.generalise(args[1], feature) or args[1],
                          utterance=info["utterance"], explicit=True)


def _forget(session: Session, args, info) -> Reply:
    feature = find_feature(session, args[0], phrase=args[1])
    return learning.forget(session, feature, args[1], utterance=info["utterance"])


def _export(session: Session, args, info) -> Reply:
    flags = [a for a in args if a.startswith("--")]
    paths = [a for a in args if not a.startswith("--")]
    if len(paths) != 1 or any(f not in ("--ros2-bag", "--force") for f in flags) or len(set(flags)) != len(flags):
        raise UserInputError(f"usage: {SPECS['export'].usage}")
    path = Path(paths[0]).expanduser()
    if "--ros2-bag" in flags:
        text = export_ros2_bag(session, path)
    else:
        text = export(session, path, force="--force" in flags)
    return session.reply("info", text, decision="info", **info)


def _load(session: Session, args, info) -> Reply:
    paths = [a for a in args if a != "--force"]
    if len(paths) != 1:
        raise UserInputError(f"usage: {SPECS['load'].usage}")
    path = Path(paths[0]).expanduser()
    return session.reply("info", load_scene(session, path, force="--force" in args), decision="info", **info)


def _robot(session: Session, args, info) -> Reply:
    return session.reply("info", switch_robot(session, args[0]), decision="info", **info)


def _run(session: Session, args, info) -> Reply:
    from extract_chat.execution import BACKENDS

    backend = args[0].lower() if args else "sim"
    if backend not in BACKENDS:
        raise UserInputError(f"unknown backend {args[0]!r}; usage: /run [{'|'.join(BACKENDS)}]")
    if backend == "xarm" and not session.execution.robot_ip:
        raise UserInputError("/run xarm needs the arm's address: start the chat with --robot-ip ADDRESS")
    return running.run_current(session, backend, info)


HANDLERS: dict[str, Callable[[Session, tuple[str, ...], dict], Reply]] = {
    "help": _help, "quit": _quit, "undo": _undo, "redo": _redo, "reset": _reset,
    "features": _features, "scene": _scene, "add": _add, "forget": _forget,
    "export": _export, "load": _load, "robot": _robot, "run": _run,
}
"""Every name in `SPECS` has a handler (tests/unit/test_dialogue_parts.py checks)."""


def find_feature(session: Session, ident: str, phrase: str | None = None) -> Feature:
    """A feature by id (`template` or `template:object`); for a scene-specific
    template named without its object, the object the phrase names."""
    index = session.matcher.index(session.scene)
    if phrase is not None and ":" not in ident:
        for f in index.features:
            if (f.template.id == ident and f.object is not None
                    and learning.generalise(phrase, f) not in (None, phrase)):
                return f
    for f in index.features:
        if f.id == ident or (f.object is not None and f.template.id == ident.split(":")[0]
                             and ":" in ident and name_key(ident.split(":", 1)[1]) == f.object.key):
            return f
    for f in index.features:
        if f.template.id == ident:
            return f
    known = sorted({f.template.id for f in index.features})
    raise UserInputError(f"unknown feature {ident!r}; known: {', '.join(known)}")


def _feature_fits(template, needle: str, object_names) -> bool:
    """Does `/features NEEDLE` mean this template? NEEDLE is part of its id
    ("cart_increase"), a word of its phrases or description ("up", "faster"), or, for a
    per-object template, one of the scene's objects ("bowl", "'water jug'")."""
    n = needle.lower().strip()
    words = set(re.findall(r"[a-z]+", " ".join((template.description, *template.phrases)).lower()))
    if n in template.id or n in words:
        return True
    key = name_key(needle)
    return bool(template.scene_specific and key and any(key in name_key(o) for o in object_names))


def features_text(session: Session, needle: str | None = None) -> str:
    lines = []
    pack = session.matcher.pack
    names = [o.name for o in session.scene.objects]
    for t in pack.templates:
        if needle and not _feature_fits(t, needle, names):
            continue
        learned = set(pack.learned.get(t.id, ()))
        phrases = ", ".join(f"{p!r}" + (" (learned)" if p in learned else "") for p in t.phrases)
        scope = " [per object]" if t.scene_specific else ""
        lines.append(f"{t.id}{scope}: {phrases}")
    return "\n".join(lines) or (f"no feature matches {needle!r} (give a word of a phrase such as 'up' or "
                                 "'faster', part of an id, or an object in the scene)")


def scene_text(session: Session) -> str:
    s = session.scene
    objs = ", ".join(
        f"{o.name if o.ref == o.name else f'{o.ref} ({o.readable})'} at "
        f"({', '.join(f'{v:.2f}' for v in o.position)})" for o in s.objects
    ) or "no objects"
    robot = session.robot.name if session.robot is not None else "none"
    table = "unknown" if s.table_z is None else f"{s.table_z:.2f}"
    return (f"Scene {s.name!r} ({s.source_format}, units {s.units}): {objs}. Table height {table}. "
            f"{len(session.current.trajectory)} waypoints. Robot: {robot}. Task: {session.task}.")


def export(session: Session, path: Path, *, force: bool = False) -> str:
    """Write the current trajectory: the scene's format, or the joint trajectory for .csv.

    A file that exists is refused unless `force`: an earlier export (or the scene the
    session was opened from) is never replaced by a slip of the keyboard."""
    from extract_chat.formats.scene_files import write_scene

    if path.is_dir():
        raise UserInputError(f"{path} is a folder; give a file name")
    if path.exists() and not force:
        raise UserInputError(f"{path} already exists; /export {path} --force replaces it, or give a new file name")
    if path.suffix == ".csv":
        plan = session.current.plan
        if plan is None:
            raise UserInputError("no joint trajectory to export (no robot, or the current one is not executable)")
        try:
            plan.joint_trajectory.to_csv(path)
        except OSError as err:
            raise UserInputError(f"cannot write {path} ({err.strerror})") from None
        session.exported = session.current
        return f"Wrote the joint trajectory to {path}."
    write_scene(session.scene, path, session.current.trajectory)
    session.exported = session.current
    return f"Wrote the current trajectory to {path} ({session.scene.source_format} format)."


def export_ros2_bag(session: Session, path: Path) -> str:
    """Write the current joint trajectory as a ROS 2 bag folder (rosbag2, MCAP storage)."""
    from extract_chat.formats.ros2_bag import check_bag_target, write_ros2_bag

    flag = "/export --ros2-bag"
    check_bag_target(path, flag=flag)
    plan = session.current.plan
    if plan is None:
        raise UserInputError("no joint trajectory to export (no robot, or the current one is not executable)")
    write_ros2_bag(path, plan.joint_trajectory, flag=flag)
    session.exported = session.current
    return (f"Wrote the joint trajectory to the ROS 2 bag {path} (topic /joint_trajectory, "
            f"{len(plan.joint_trajectory)} points; play it with `ros2 bag play {path}`).")


def unsaved_changes(session: Session) -> bool:
    """Does the current trajectory carry changes that no /export has written?"""
    return session.current.change is not None and session.current is not session.exported


def load_scene(session: Session, path: Path, *, force: bool = False) -> str:
    """Open another scene: a new history starting at its trajectory (the old one is gone),
    and the scene's task pack when it is another (the feeding scene's words are not the
    kitchen table's). A current trajectory with changes no /export wrote is kept unless
    `force`: /undo cannot bring it back after a /load (nothing the person had is lost)."""
    from extract_chat.formats.scene_files import load_scene as read_scene

    scene = read_scene(path)  # first: a file that cannot be read says so, whatever else
    if not force and unsaved_changes(session):
        raise UserInputError(
            f"/load would drop the changes made to {session.scene.name!r} (/undo cannot bring them back): "
            f"/export FILE writes them first, or /load {path} --force opens {path} anyway")
    task = scene.task or "manipulation"  # as at start-up: the scene's task pack, else the default
    pack = None
    if task != session.task:  # read before anything changes: a missing pack leaves the session as it was
        from extract_chat.features.templates import load_pack

        pack = load_pack(task, session.templates_dir)
    session.scene = scene
    if pack is not None:  # feeding words on the kitchen table (or the reverse) would match nothing useful
        session.matcher = session.matcher.with_pack(pack)
        session.task = task
    session.restart()
    text = f"Loaded {path}: {len(scene.objects)} objects, {len(scene.trajectory)} waypoints."
    if pack is not None:
        text += f" Task: {task} ({'the scene names it' if scene.task else 'the scene names none'})."
    problem = session.current.problem
    if problem:  # the robot is kept across /load: say at once when it cannot run this scene
        text += f" The current trajectory is not executable: {problem}"
        if scene.units != "m":
            text += f" (the file's units are {scene.units!r}, not metres: /robot none works on its path alone)"
    return text


def switch_robot(session: Session, spec: str) -> str:
    """Another robot (or none): the current step is re-planned for it."""
    if spec.lower() == "none":
        session.robot = None
    else:
        from extract_chat.kinematics.robot import load_robot

        session.robot = load_robot(spec)
    session.timeline.replan(lambda trajectory: planning.plan_or_problem(session, trajectory))
    problem = session.current.problem
    name = "none (Cartesian only)" if session.robot is None else session.robot.name
    return f"Robot: {name}." + (f" The current trajectory is not executable: {problem}" if problem else "")
