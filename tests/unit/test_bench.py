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
