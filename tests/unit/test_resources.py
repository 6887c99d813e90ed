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
    monkeypatch.chdir(tmp_path)
    assert resources.sessions_dir() == tmp_path / "data" / "extract-chat" / "sessions"
    monkeypatch.setenv("EXTRACT_CHAT_SESSIONS", str(tmp_path / "mine"))
    assert resources.sessions_dir() == tmp_path / "mine"


def test_sessions_go_to_the_current_folders_sessions_not_the_checkouts(tmp_path, monkeypatch):
    """Run from another folder, recordings landed in the checkout's sessions/."""
    monkeypatch.delenv("EXTRACT_CHAT_SESSIONS", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    assert (resources.REPO_ROOT / "sessions").is_dir()  # the checkout has one
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    assert resources.sessions_dir() == tmp_path / "data" / "extract-chat" / "sessions"
    assert not (work / "sessions").exists()  # nothing created in a plain folder
    (work / "sessions").mkdir()
    assert resources.sessions_dir() == work / "sessions"
    monkeypatch.chdir(resources.REPO_ROOT)
    assert resources.sessions_dir() == resources.REPO_ROOT / "sessions"  # `make chat`, from the checkout
