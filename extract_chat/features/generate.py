"""Features for a scene, generated online (the paper's Fig. 1): every scene-specific
template once per object, plus every scene-independent template."""

from __future__ import annotations

from extract_chat.features.model import Feature
from extract_chat.features.templates import TemplatePack
from extract_chat.scene import Scene


def generate_features(scene: Scene, pack: TemplatePack) -> list[Feature]:
    features: list[Feature] = []
    for template in pack.templates:
        if template.scene_specific:
            features.extend(Feature(template, obj) for obj in scene.objects)
        else:
            features.append(Feature(template))
    return features
