"""The full-screen curation review: decisions, edits, the final confirm, cancelling.

The session is recorded once with the real model (proposals made with the hashing
encoder would say nothing about language); each test reviews it against a fresh copy
of the templates and checks what reached the file, byte for byte when nothing should.
"""

from __future__ import annotations

import argparse
import io
import shutil

import pytest

from extract_chat.tui.curate import (
    CurationApp,
    EditRefused,
    EffectChecked,
    PhrasesWritten,
    make_curation_app,
)
from extract_chat.tui.curation_state import ACCEPT, SKIP
from extract_chat.tui.screens.confirm_write import ConfirmWrite
from tests.conftest import record_demo_session
from tests.tui.conftest import SIZE

LINES = [  # the failures tests/unit/test_curation.py relies on
    "stay further away from the cup",
    "mind the cup",
    "1",
    "no",
    "go lower",
    "hover above it more",
    "no",
    "move up",
    "no",
]
MIND, HOVER = "mind the {obj}", "hover above it more"


@pytest.fixture(scope="module")
def recording(tmp_path_factory, real_encoder):
    _, path, templates = record_demo_session(
        tmp_path_factory.mktemp("curate-tui"), real_encoder, LINES
    )
    return path, templates


@pytest.fixture
def review_of(recording, tmp_path):
    """A plan over a fresh templates copy: returns (app, manipulation.toml path)."""
    from extract_chat.commands.curate import collect_logs, curate

    templates = tmp_path / "templates"
    shutil.copytree(recording[1], templates)
    args = argparse.Namespace(task=None, templates=templates, threshold=0.6)
    matchers: dict = {}
    plan = curate(collect_logs([recording[0]], lambda _: None), args, matchers, lambda _: None)
    assert {p.phrase for p in plan.proposals} == {MIND, HOVER}, (
        "the recorded session no longer yields the two proposals these tests review"
    )
    return make_curation_app(plan, matchers), templates / "manipulation.toml"


def learned(toml_path) -> set[tuple[str, str]]:
    """(template, phrase) for every learned phrase in a pack file."""
    import tomllib

    doc = tomllib.loads(toml_path.read_text())
    return {(f["id"], p) for f in doc.get("feature", []) for p in f.get("learned", [])}


async def settle(app: CurationApp, pilot) -> None:
    for _ in range(3):
        await app.workers.wait_for_complete()
        await pilot.pause()


async def go_to(app: CurationApp, pilot, phrase: str) -> None:
    index = next(i for i, p in enumerate(app.review.proposals) if p.phrase == phrase)
    app.query_one("#proposals").highlighted = index
    await pilot.pause()


async def decide(app, pilot, phrase: str, key: str) -> None:
    await go_to(app, pilot, phrase)
    await pilot.press(key)
    await settle(app, pilot)


async def test_accept_one_skip_one_writes_exactly_the_accepted_phrase(review_of):
    app, toml = review_of
    before = learned(toml)
    messages: list = []
    async with app.run_test(size=SIZE, message_hook=messages.append) as pilot:
        await decide(app, pilot, MIND, "a")
        assert not isinstance(app.screen, ConfirmWrite)  # one is still undecided
        await decide(app, pilot, HOVER, "s")
        assert isinstance(app.screen, ConfirmWrite), "deciding the last one should ask to write"
        assert [p.phrase for p in app.screen.chosen] == [MIND]
        await pilot.press("y")
        await settle(app, pilot)
    assert learned(toml) - before == {("obj_distance_increase", MIND)}
    assert before <= learned(toml)
    [written] = [m for m in messages if isinstance(m, PhrasesWritten)]
    assert app.return_value == written.lines and len(written.lines) == 1


async def test_edit_then_accept_writes_the_edited_phrase_and_rechecks_it(review_of):
    app, toml = review_of
    before = learned(toml)
    messages: list = []
    async with app.run_test(size=SIZE, message_hook=messages.append) as pilot:
        await go_to(app, pilot, MIND)
        index = app.query_one("#proposals").highlighted
        await pilot.press("e")
        editor = app.query_one("#phrase-edit")
        assert editor.has_focus and editor.value == MIND
        editor.value = "please mind the {obj}"
        await pilot.press("enter")
        await settle(app, pilot)
        [checked] = [m for m in messages if isinstance(m, EffectChecked)]
        assert (checked.index, checked.phrases) == (index, ("please mind the {obj}",))
        assert index in app.review.rechecked
        await pilot.press("a")
        await settle(app, pilot)
        await decide(app, pilot, HOVER, "s")
        assert isinstance(app.screen, ConfirmWrite)
        await pilot.press("y")
        await settle(app, pilot)
    assert learned(toml) - before == {("obj_distance_increase", "please mind the {obj}")}


async def test_an_edit_that_drops_obj_is_refused_with_a_message(review_of):
    app, toml = review_of
    messages: list = []
    async with app.run_test(size=SIZE, message_hook=messages.append) as pilot:
        await go_to(app, pilot, MIND)
        index = app.query_one("#proposals").highlighted
        await pilot.press("e")
        app.query_one("#phrase-edit").value = "mind the cup"
        await pilot.press("enter")
        await settle(app, pilot)
        [refused] = [m for m in messages if isinstance(m, EditRefused)]
        assert refused.index == index and "{obj}" in refused.why
        assert any("{obj}" in n.message for n in app._notifications)
        assert app.review.proposals[index].phrase == MIND
        assert app.query_one("#curate-side").has_class("editing"), "the editor stays open"
        await pilot.press("escape")  # drops the edit, does not leave
        assert not app.query_one("#curate-side").has_class("editing")
        assert app.is_running


@pytest.mark.parametrize("leave", ["escape", "ctrl+q"])
async def test_cancel_after_accepting_writes_nothing(review_of, leave):
    app, toml = review_of
    before = toml.read_bytes()
    async with app.run_test(size=SIZE) as pilot:
        await decide(app, pilot, MIND, "a")
        await pilot.press(leave)
        await settle(app, pilot)
    assert app.return_value is None
    assert toml.read_bytes() == before


async def test_ctrl_q_at_the_final_confirm_writes_nothing(review_of):
    app, toml = review_of
    before = toml.read_bytes()
    async with app.run_test(size=SIZE) as pilot:
        await decide(app, pilot, MIND, "a")
        await decide(app, pilot, HOVER, "a")
        assert isinstance(app.screen, ConfirmWrite)
        await pilot.press("n")  # back to the review
        assert not isinstance(app.screen, ConfirmWrite)
        await pilot.press("w")
        await settle(app, pilot)
        assert isinstance(app.screen, ConfirmWrite)
        await pilot.press("ctrl+q")
        await settle(app, pilot)
    assert app.return_value is None
    assert toml.read_bytes() == before


async def test_a_skip_is_marked_in_the_list_and_the_footer_shows_the_review_keys(review_of):
    app, _ = review_of
    async with app.run_test(size=SIZE) as pilot:
        await decide(app, pilot, HOVER, "s")
        hover = next(i for i, p in enumerate(app.review.proposals) if p.phrase == HOVER)
        assert app.review.decisions[hover] == SKIP
        row = app.query_one("#proposals").get_option_at_index(hover).prompt
        assert str(row).startswith("- ")
        shown = {a.binding.id for a in app.active_bindings.values() if a.binding.show}
        assert {"curate.accept", "curate.edit", "curate.skip", "curate.cancel"} <= shown


def test_plain_keeps_the_line_prompt_on_a_terminal(recording, tmp_path, monkeypatch):
    """--plain asks line by line even on a terminal; the full-screen app is never built."""
    from extract_chat import cli

    templates = tmp_path / "templates"
    shutil.copytree(recording[1], templates)
    stdin, stdout = io.StringIO("a\na\ny\n"), io.StringIO()
    stdin.isatty = stdout.isatty = lambda: True  # both terminals: only --plain keeps the prompt
    monkeypatch.setattr("sys.stdin", stdin)
    monkeypatch.setattr("sys.stdout", stdout)

    def no_app(*_a, **_k):
        raise AssertionError("--plain opened the full-screen review")

    monkeypatch.setattr("extract_chat.tui.curate.make_curation_app", no_app)
    assert cli.main(["curate", str(recording[0]), "--plain", "--templates", str(templates)]) == 0
    assert "added 'mind the {obj}'" in stdout.getvalue()
    assert ("obj_distance_increase", MIND) in learned(templates / "manipulation.toml")


def test_on_a_terminal_curate_opens_the_full_screen_review(recording, tmp_path, monkeypatch):
    from extract_chat import cli

    templates = tmp_path / "templates"
    shutil.copytree(recording[1], templates)
    stdin, stdout = io.StringIO(), io.StringIO()
    stdin.isatty = stdout.isatty = lambda: True
    monkeypatch.setattr("sys.stdin", stdin)
    monkeypatch.setattr("sys.stdout", stdout)
    opened: list = []

    def fake_run(self):
        opened.append(self)
        return None  # as if cancelled

    monkeypatch.setattr(CurationApp, "run", fake_run)
    before = (templates / "manipulation.toml").read_bytes()
    assert cli.main(["curate", str(recording[0]), "--templates", str(templates)]) == 0
    [app] = opened
    assert {p.phrase for p in app.review.proposals} == {MIND, HOVER}
    assert "Cancelled; nothing written." in stdout.getvalue()
    assert (templates / "manipulation.toml").read_bytes() == before


def test_the_review_state_refuses_obj_in_a_whole_path_phrase(review_of):
    from extract_chat.errors import UserInputError

    app, _ = review_of
    review = app.review
    hover = next(i for i, p in enumerate(review.proposals) if p.phrase == HOVER)
    with pytest.raises(UserInputError, match="must not contain"):
        review.edit(hover, "hover above the {obj}")
    review.decide(hover, ACCEPT)
    review.edit(hover, "  hover   higher ")
    assert [p.phrase for p in review.chosen()] == ["hover higher"]


async def test_a_refused_edit_gives_the_text_back_to_fix(review_of):
    """The editor empties at Enter (keys typed ahead start a new line); a refused edit puts
    the text back so it can be fixed rather than typed again."""
    app, _ = review_of
    async with app.run_test(size=SIZE) as pilot:
        await go_to(app, pilot, MIND)
        await pilot.press("e")
        editor = app.query_one("#phrase-edit")
        editor.value = "mind the cup"
        await pilot.press("enter")
        await settle(app, pilot)
        assert editor.value == "mind the cup" and editor.has_focus
