"""`extract-chat bench`: every stable key is there, with plausible values."""

from __future__ import annotations

import json

import pytest

STAGES = {"encode_ms", "match_ms", "deform_ms", "ik_ms", "timing_ms", "end_to_end_ms"}
TOP = STAGES | {"scaling", "startup_s", "new_scene_ms", "eval_samples_per_s", "sim_rt_factor",
                "live_latency_ms"}
COLD = {"cold_first_result_s", "cold_first_result_torch_s", "tui_first_frame_s", "tui_ready_s",
        "tui_first_frame_exit_s", "tui_ready_exit_s", "encode_torch_ms", "outside_encode_ms", "correct_each_samples_per_s"}
"""Start-up keys; the fresh processes behind them take minutes, so tests only see the keys."""


def _check_figure(fig):
    assert set(fig) == {"p50", "p90"}
    assert 0.0 <= fig["p50"] <= fig["p90"]


def test_small_bench_has_the_stage_keys(real_encoder, manipulation_pack):
    """Quick variant: no fresh process, one object count, few eval samples."""
    from extract_chat.evaluation.bench import run_bench
    from extract_chat.language.matcher import Matcher

    res = run_bench(Matcher(real_encoder, manipulation_pack), 2, eval_samples=20, startup=False,
                    object_counts=(1,), cold=False, torch=False)
    assert TOP | COLD <= set(res)
    assert {k for k in COLD if res[k] is not None} == {"outside_encode_ms"}
    assert {"cold_met", "tui_first_frame_met", "encode_met", "correct_each_met"} <= set(res["goals"])
    assert set(res["scaling"]) == {"40", "200"}
    for n in ("40", "200"):
        assert set(res["scaling"][n]) == STAGES
        for key in STAGES:
            _check_figure(res["scaling"][n][key])
    for key in STAGES:
        assert res[key] == res["scaling"]["40"][key]
    assert set(res["new_scene_ms"]["1"]) == {"cold", "cached"}
    assert res["eval_samples_per_s"] > 0
    assert res["sim_rt_factor"] > 0 and res["sim_contacts"] == 0 and 0 < res["sim_max_tracking_mm"] <= 5.0
    live = res["live_latency_ms"]
    assert live["turns"] == 2 and 0.0 < live["p50"] <= live["p90"]
    assert res["goals"]["live_latency_met"] == live["met"]
    _check_figure({k: res["references_ms"][k] for k in ("p50", "p90")})
    assert res["references_ms"]["lines"] >= 120 and isinstance(res["goals"]["references_met"], bool)
    dec = res["decision_ms_per_line"]
    _check_figure(dec["words"])
    _check_figure(dec["embedding_only"])
    assert dec["lines"] >= 7 and isinstance(res["goals"]["decision_met"], bool)
    assert dec["words"] == res["policy_ms"]["decision"]["words_ms_per_line"]


@pytest.mark.slow
def test_bench_command_json_has_every_stable_key(capsys, real_encoder):
    from extract_chat.cli import main

    assert main(["bench", "--json", "--repeats", "2", "--eval-samples", "50", "--no-cold"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert TOP <= set(res)
    assert set(res["new_scene_ms"]) == {"1", "10", "100"}
    for v in res["new_scene_ms"].values():
        assert set(v) == {"cold", "cached"} and v["cold"] > 0
    assert res["startup_s"] > 0
    assert set(res["scaling"]) == {"40", "200"}


def _canned_bench() -> dict:
    """A `run_bench` result with every line of `format_bench` present (figures made up)."""
    fig = {"p50": 1.0, "p90": 2.0}
    stages = {k: fig for k in STAGES}
    goals = {"end_to_end_over_encode": 1.2, "end_to_end_met": True, "eval_10000_s": 50.0, "eval_met": False,
             "sim_met": True, "live_latency_met": False, "references_met": True, "encode_over_torch": 0.3,
             "encode_met": True, "cold_over_torch": 0.2, "cold_met": False, "tui_first_frame_met": False,
             "tui_ready_met": None, "correct_each_met": True}
    return {**stages, "scaling": {"40": stages, "200": stages}, "goals": goals, "eval_samples_per_s": 200.0,
            "sim_rt_factor": 100.0, "sim_rt_factor_with_build": 9.0, "sim_build_ms": 300.0, "sim_contacts": 0,
            "sim_max_tracking_mm": 2.0, "startup_s": 1.0, "new_scene_ms": {"4": {"cold": 1.0, "cached": 0.1}},
            "policy_ms": None, "encoder": "onnx", "encode_ms": fig, "encode_torch_ms": fig,
            "outside_encode_ms": {"onnx": 0.5, "torch": 0.7}, "cold_first_result_s": 1.0,
            "cold_first_result_torch_s": 5.0, "tui_first_frame_s": 1.0, "tui_ready_s": 2.0,
            "tui_first_frame_exit_s": 1.2, "tui_ready_exit_s": 2.2,
            "correct_each": {"samples": 10, "seconds": 1.0, "samples_per_s": 10.0},
            "live_latency_ms": {"p50": 4.0, "p90": 5.0, "goal_ms": 100.0, "met": False},
            "references_ms": {"p50": 0.4, "p90": 0.5, "lines": 9}, "load_average": [1.0, 1.0, 1.0],
            "repeats": 3, "cpus": 2}


def test_every_goal_verdict_in_the_text_comes_from_one_helper(monkeypatch):
    """The end-to-end, eval, simulation and live lines spelled "met/NOT met" by hand."""
    from extract_chat.evaluation import bench

    monkeypatch.setattr(bench, "met", lambda flag: f"<verdict {flag}>", raising=False)
    text = bench.format_bench(_canned_bench())
    goal_lines = [line for line in text.splitlines() if "goal" in line]
    assert len(goal_lines) == 9
    assert text.count("goal") == text.count("<verdict ") == 10
    assert "NOT met" not in text and " met)" not in text


def test_a_goal_not_measured_reads_as_a_dash():
    from extract_chat.evaluation.bench import met

    assert (met(True), met(False), met(None)) == ("met", "NOT met", "-")
