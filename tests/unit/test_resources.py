"""Shipped data is found in a checkout and in a regular install's share/ folder."""

from __future__ import annotations

from extract_chat import resources


def test_a_checkout_uses_its_own_folders():
    assert resources.data_dir("templates") == resources.REPO_ROOT / "templates"
    assert resources.default_scene_for("feeding").name == "feeding.json"
    assert resources.default_scene_for(None).name == "demo.json"


def test_an_install_falls_back_to_share(tmp_path, monkeypatch):
    (tmp_path / "share" / "templates").mkdir(parents=True)
    monkeypatch.setattr(resources, "REPO_ROOT", tmp_path / "site-packages")
    monkeypatch.setattr(resources, "SHARE", tmp_path / "share")
    assert resources.data_dir("templates") == tmp_path / "share" / "templates"


def test_sessions_go_to_the_user_data_folder_outside_a_checkout(tmp_path, monkeypatch):
    monkeypatch.delenv("EXTRACT_CHAT_SESSIONS", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    monkeypatch.setattr(resources, "REPO_ROOT", tmp_path / "site-packages")
    assert resources.sessions_dir() == tmp_path / "data" / "extract-chat" / "sessions"
    monkeypatch.setenv("EXTRACT_CHAT_SESSIONS", str(tmp_path / "mine"))
    assert resources.sessions_dir() == tmp_path / "mine"
