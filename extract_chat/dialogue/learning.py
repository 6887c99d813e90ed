"""Learning phrases from the conversation: offer, check, save, forget.

A phrase the person had to explain is offered for saving once its meaning is clear
(`offer`); `/add` saves one directly. Either way a phrase is refused when it would do
harm (`phrase_conflict`: it reads more like another feature) or, for a per-object
feature, when it does not name the object (it would fit every object alike).
`generalise` is also curation's rule, so a phrase learned live and one proposed from a
recording are written alike.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

from extract_chat.dialogue.questions import LEARN_HINT, LearnOffer
from extract_chat.dialogue.turns import Reply
from extract_chat.errors import ExtractChatError
from extract_chat.features.model import Feature, fill_object
from extract_chat.features.templates import add_phrase, forget_phrase, load_pack
from extract_chat.language.matcher import FeatureMatch, Matcher
from extract_chat.language.questions import describe
from extract_chat.language.references import without_instance_words
from extract_chat.scene import Scene

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session

OPPOSITE_LEARN_MARGIN = 0.05
"""A phrase is refused for sitting nearer its feature's opposite only by more than this."""


def offer(session: Session, learn_from: str | None, matches: Sequence[FeatureMatch]) -> str:
    """After an explained correction applied one feature: ask to remember the first words.

    Returns the sentence to add to the reply ("" when there is nothing to offer)."""
    if learn_from is None or len(matches) != 1:
        return ""
    feature = matches[0].feature
    phrase = generalise(learn_from, feature)
    if phrase is None:
        return ""
    session._pending = LearnOffer(phrase, feature)
    return f" Shall I remember {phrase!r} for '{describe(feature)}'? {LEARN_HINT}"


def learn(session: Session, feature: Feature, phrase: str, *, utterance: str, explicit: bool = False) -> Reply:
    """Save the phrase for the feature's template unless it would do harm."""
    kind = "command" if explicit else "answer"
    if feature.template.scene_specific and "{obj}" not in phrase:
        return session.reply("refused", f"I can't learn {phrase!r} for {feature.template.id}: it doesn't name the "
                             "object, so it would fit every object alike.", utterance=utterance,
                             kind=kind, decision="refused", reason="no object")
    conflict = phrase_conflict(session.matcher, session.scene, feature, phrase)
    if conflict:
        return session.reply("refused", f"I won't add {phrase!r}: {conflict}", utterance=utterance,
                             kind=kind, decision="refused", reason=conflict)
    try:
        target = add_phrase(session.matcher.pack, feature.template.id, phrase)
    except ExtractChatError as err:
        return session.reply("error", f"Couldn't save the phrase: {err}. The session goes on.",
                             utterance=utterance, kind="answer", decision="error", reason=str(err))
    reload_templates(session)
    return session.reply("info", f"Learned {phrase!r} for {feature.template.id} (saved to {target}).",
                         utterance=utterance, kind=kind, decision="info",
                         template_edit={"action": "add", "feature": feature.template.id, "phrase": phrase,
                                        "file": str(target)})


def forget(session: Session, feature: Feature, phrase: str, *, utterance: str) -> Reply:
    """Remove a learned phrase (as `/add` would have written it)."""
    phrase = generalise(phrase, feature) or phrase
    target = forget_phrase(session.matcher.pack, feature.template.id, phrase)
    reload_templates(session)
    return session.reply("info", f"Forgot {phrase!r} for {feature.template.id} ({target}).",
                         utterance=utterance, kind="command", decision="info",
                         template_edit={"action": "forget", "feature": feature.template.id,
                                        "phrase": phrase, "file": str(target)})


def phrase_conflict(matcher: Matcher, scene: Scene, feature: Feature, phrase: str) -> str | None:
    """Why a phrase would do harm: it sits closer to another feature than to its own."""
    index = matcher.index(scene)
    obj = feature.object
    text = fill_object(phrase, obj.name) if obj is not None else phrase
    vec = matcher.encoder.encode_phrases([text])
    best, _ = index.scores(vec)
    scores = {f.id: float(best[0, j]) for j, f in enumerate(index.features)}
    own = scores.get(feature.id, 0.0)
    rival_id = max((fid for fid in scores if fid != feature.id), key=scores.get, default=None)
    # Opposites read alike to the model by nature (that is why people teach phrases),
    # so only a clear lead of the opposite refuses; any other feature must not lead.
    margin = OPPOSITE_LEARN_MARGIN if rival_id == feature.opposite_id else 0.0
    if rival_id is not None and scores[rival_id] > own + margin:
        return (f"it reads more like {rival_id} ({scores[rival_id]:.2f}) than like {feature.id} "
                f"({own:.2f}), so it would pull other corrections the wrong way")
    return None


def reload_templates(session: Session) -> None:
    """The session's matcher over the templates as they are on disk now."""
    pack = load_pack(session.task, session.templates_dir)
    session.matcher = session.matcher.with_pack(pack)


def generalise(utterance: str, feature: Feature) -> str | None:
    """The utterance as a template phrase: the object's name becomes {obj}.

    Returns None for a scene-specific feature whose object the words don't name. The words
    that pick one of several cups ("the left cup") are dropped: a phrase fits every cup."""
    text = " ".join(utterance.split())
    obj = feature.object
    if obj is None:
        return text
    text = without_instance_words(text, obj)
    pattern = re.compile(r"\b(?:the\s+|a\s+|an\s+)?" + re.escape(obj.name.strip()) + r"\b", re.IGNORECASE)
    if not pattern.search(text):
        pattern = re.compile(r"\b(?:the\s+|a\s+|an\s+)?" + re.escape(obj.key) + r"\b", re.IGNORECASE)
    if not pattern.search(text):
        return None
    return pattern.sub("the {obj}", text)
