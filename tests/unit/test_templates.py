"""Template packs: validation errors name the file and key, learned phrases persist safely."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from extract_chat.errors import TemplateError
from extract_chat.features.templates import add_phrase, forget_phrase, load_pack

SHIPPED = Path(__file__).resolve().parents[2] / "templates"

MINI = """# a comment that must survive
[pack]
name = "mini"

[[feature]]
id = "z_cart_increase"
opposite = "z_cart_decrease"
deformation = "cartesian"
params = { direction = "up" }
phrases = ["Move up"]

[[feature]]
id = "z_cart_decrease"
opposite = "z_cart_increase"
deformation = "cartesian"
params = { direction = "down" }
phrases = ["Move down"]  # keep me

[[feature]]
id = "obj_distance_increase"
scene_specific = true
deformation = "object_distance"
phrases = ["Avoid {obj}"]
"""


@pytest.fixture
def mini(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    (tmp_path / "packs").mkdir()
    (tmp_path / "packs" / "mini.toml").write_text(MINI)
    return tmp_path / "packs"


def test_the_shipped_pack_has_table_one_and_the_added_phrases():
    pack = load_pack("manipulation", SHIPPED, overlay=False)
    ids = {t.id for t in pack.templates}
    assert {"obj_distance_decrease", "obj_distance_increase", "z_cart_decrease", "z_cart_increase",
            "y_cart_decrease", "y_cart_increase", "x_cart_decrease", "x_cart_increase",
            "speed_increase", "speed_decrease", "obj_speed_increase", "obj_speed_decrease"} <= ids
    assert "Stay further away from the {obj}" in pack.get("obj_distance_increase").phrases
    assert {"Move towards {obj}", "Move to {obj}"} <= set(pack.get("obj_distance_decrease").phrases)
    assert "Move to the right" in pack.get("y_cart_increase").phrases
    assert len(pack.get("z_cart_increase").phrases) == 9


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda s: s.replace('phrases = ["Move up"]', "phrases = []"), "non-empty 'phrases'"),
        (lambda s: s.replace('id = "z_cart_decrease"', 'id = "z_cart_increase"', 1), "line 13.*duplicate id"),
        (lambda s: s.replace('"Avoid {obj}"', '"Avoid {object}"'), "malformed placeholder"),
        (lambda s: s.replace('"Avoid {obj}"', '"Avoid {obj"'), "malformed placeholder"),
        (lambda s: s.replace("scene_specific = true", "scene_specifc = true"), "unknown key 'scene_specifc'"),
        (lambda s: s.replace('"cartesian"', '"cartesain"', 1), "unknown deformation 'cartesain'"),
        (lambda s: s + "\n[[feature\n", "not valid TOML"),
    ],
)
def test_bad_templates_give_one_line_errors_naming_file_and_key(mini, edit, message):
    path = mini / "mini.toml"
    path.write_text(edit(MINI))
    with pytest.raises(TemplateError, match=message) as err:
        load_pack("mini", mini)
    assert "mini.toml" in str(err.value) and "\n" not in str(err.value)


def test_unknown_task_lists_the_available_ones(mini):
    with pytest.raises(TemplateError, match="available: mini"):
        load_pack("cooking", mini)


def test_learned_phrase_persists_keeps_comments_and_is_not_duplicated(mini):
    pack = load_pack("mini", mini)
    target = add_phrase(pack, "z_cart_increase", "Lift it")
    add_phrase(load_pack("mini", mini), "z_cart_increase", "lift  it")
    assert target == mini / "mini.toml"
    text = target.read_text()
    assert "# a comment that must survive" in text and "# keep me" in text
    reloaded = load_pack("mini", mini)
    assert reloaded.get("z_cart_increase").phrases.count("Lift it") == 1
    assert reloaded.learned["z_cart_increase"] == ("Lift it",)
    assert reloaded.version != pack.version
    forget_phrase(reloaded, "z_cart_increase", "Lift it")
    assert "Lift it" not in load_pack("mini", mini).get("z_cart_increase").phrases


def test_two_sessions_never_lose_each_others_phrases(mini):
    first, second = load_pack("mini", mini), load_pack("mini", mini)
    add_phrase(first, "z_cart_increase", "Raise it")
    add_phrase(second, "z_cart_decrease", "Drop it")
    pack = load_pack("mini", mini)
    assert "Raise it" in pack.get("z_cart_increase").phrases
    assert "Drop it" in pack.get("z_cart_decrease").phrases


def test_shipped_phrases_cannot_be_forgotten(mini):
    with pytest.raises(TemplateError, match="not a learned phrase"):
        forget_phrase(load_pack("mini", mini), "z_cart_increase", "Move up")


def test_scene_specific_phrases_need_the_placeholder(mini):
    with pytest.raises(TemplateError, match="needs \\{obj\\}"):
        add_phrase(load_pack("mini", mini), "obj_distance_increase", "keep away from the cup")


@pytest.mark.skipif(os.geteuid() == 0, reason="root ignores file permissions")
def test_read_only_templates_go_to_the_user_layer(mini, tmp_path):
    os.chmod(mini / "mini.toml", 0o444)
    os.chmod(mini, 0o555)
    try:
        target = add_phrase(load_pack("mini", mini), "z_cart_increase", "Lift it")
        assert target == tmp_path / "config" / "extract-chat" / "templates" / "mini.toml"
        assert "Lift it" in load_pack("mini", mini).get("z_cart_increase").phrases
    finally:
        os.chmod(mini, 0o755)


def test_user_layer_is_used_when_target_is_not_writable(mini, tmp_path, monkeypatch):
    from extract_chat.features import templates

    monkeypatch.setattr(templates, "_writable", lambda path: False)
    target = add_phrase(load_pack("mini", mini), "z_cart_increase", "Lift it")
    assert target.parent == tmp_path / "config" / "extract-chat" / "templates"
    assert "Lift it" in load_pack("mini", mini).get("z_cart_increase").phrases
    assert "Lift it" not in (mini / "mini.toml").read_text()


def test_copy_of_shipped_pack_loads(tmp_path):
    shutil.copytree(SHIPPED, tmp_path / "t")
    assert load_pack("manipulation", tmp_path / "t", overlay=False).name == "manipulation"
