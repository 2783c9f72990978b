"""``benchmarks/cold_start.py`` in its CPU smoke-test mode (tiny VGGT): the seventeen processes run, each in its order and
SDPA setting, and the report holds every first/second forward."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_cold_start_cpu_smoke(tmp_path):
    pytest.importorskip("vggt", reason="the smoke test runs the tiny VGGT")
    out = tmp_path / "cold.json"
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "cold_start.py"), "--out", str(out),
                           "--models", "vggt", "--frames", "2", "3", "--profile", "uniform:stride,stride=2",
                           "--device", "cpu", "--tiny"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    runs = json.loads(out.read_text())["models"]["vggt"]
    expected = {"empty_cache": ("saf3r,dense", "default", "default", 2),
                "warm_cache_new_s": ("saf3r,dense", "default", "default", 3),
                "warm_cache_saf3r_only": ("saf3r", "default", "default", 3),
                "warm_cache_dense_first": ("dense,saf3r", "default", "default", 3),
                "warm_cache_dense_first_flash": ("dense,saf3r", "flash", "default", 3),
                "warm_cache_dense_first_sparse_flash": ("dense,saf3r", "default", "flash", 3),
                "warm_cache_dense_first_sparse_per_head": ("dense,saf3r", "default", "per_head", 3),
                "warm_cache_dense_first_sparse_per_head_avoid_recompile": ("dense,saf3r", "default", "per_head", 3),
                "warm_cache_saf3r_only_host_register": ("saf3r", "default", "default", 3),
                "warm_cache_saf3r_only_cuda_host_alloc": ("saf3r", "default", "default", 3),
                "warm_cache_saf3r_only_sparse_flash": ("saf3r", "default", "flash", 3),
                "warm_cache_saf3r_only_op_diff": ("saf3r", "default", "default", 3),
                "warm_cache_saf3r_only_short_warmup": ("saf3r", "default", "default", 3),
                "warm_cache_saf3r_only_short_warmup_op_diff": ("saf3r", "default", "default", 3),
                "warm_cache_saf3r_only_short_warmup_sparse_flash": ("saf3r", "default", "flash", 3),
                "warm_cache_saf3r_only_short_warmup_flash_warmup": ("saf3r", "default", "default", 3),
                "warm_cache_saf3r_only_short_warmup_flash_warmup_sparse_torch": ("saf3r", "default", "torch", 3)}
    for name, (order, sdpa, sparse_sdpa, frames) in expected.items():
        run = runs[name]
        assert (run["order"], run["sdpa"], run["sparse_sdpa"], run["frames"]) == (order, sdpa, sparse_sdpa, frames), \
            name
        assert list(k for k in run if k in ("saf3r", "dense")) == order.split(","), name
        for label in order.split(","):
            assert run[label]["first"]["host_s"] > 0 and run[label]["first_over_second"] > 0
            assert 1 <= run[label]["sdpa_shapes"] <= run[label]["sdpa_calls"], name
            # every forward's time by region: the regions add up to the forward, and only saf3r parks
            for forward in ("first", "second"):
                regions = run[label][forward]["regions_s"]
                assert {"global_attention", "dino_encoder", "frame_blocks", "heads", "dino_index", "park",
                        "other"} <= set(regions), name
                assert regions["global_attention"] > 0 and regions["frame_blocks"] > 0, name
                assert (regions["park"] > 0) == (label == "saf3r"), name
                covered = sum(seconds for region, seconds in regions.items() if region not in ("dino_index", "park"))
                assert covered == pytest.approx(run[label][forward]["event_s"]), name
            assert set(run[label]["first_minus_second_by_region_s"]) == set(run[label]["first"]["regions_s"])
        if "dense" in run:
            assert run["dense"]["sdpa_shapes"] == 3, name  # the DINO encoder's, frame and global attention's shapes
    # only processes 13-17 run a short warm-up forward first, on the first 2 of their 3 frames, timed by region too,
    # under the process's kept-key SDPA, except 16's and 17's on flash
    short = [name for name, run in runs.items() if isinstance(run, dict) and "warmup" in run.get("saf3r", {})]
    assert short == ["warm_cache_saf3r_only_short_warmup", "warm_cache_saf3r_only_short_warmup_op_diff",
                     "warm_cache_saf3r_only_short_warmup_sparse_flash",
                     "warm_cache_saf3r_only_short_warmup_flash_warmup",
                     "warm_cache_saf3r_only_short_warmup_flash_warmup_sparse_torch"]
    for name in short:
        warmup = runs[name]["saf3r"]["warmup"]
        assert warmup["frames"] == 2 and warmup["host_s"] > 0 and warmup["regions_s"]["park"] > 0
        assert warmup["sparse_sdpa"] == ("flash" if name.endswith(("_sparse_flash", "_flash_warmup", "_sparse_torch"))
                                         else "default")
    assert [name for name, run in runs.items() if isinstance(run, dict) and "op_diff" in run.get("saf3r", {})] == \
        ["warm_cache_saf3r_only_op_diff", "warm_cache_saf3r_only_short_warmup_op_diff"]
    # one call per head for the kernels' kept keys: more calls, no more shapes on this one-stride profile
    per_head, batched = runs["warm_cache_dense_first_sparse_per_head"]["saf3r"], runs["warm_cache_dense_first"]["saf3r"]
    assert per_head["sdpa_calls"] > batched["sdpa_calls"] and per_head["sdpa_shapes"] <= batched["sdpa_shapes"]
    # The per-head calls (and only they) are in the BSHD layout torch's AVOID_RECOMPILE path takes; the model's
    # own dense calls and the batched kernel calls are not.
    assert per_head["sdpa_bshd_calls"] > 0
    assert batched["sdpa_bshd_calls"] == 0 and runs["warm_cache_dense_first"]["dense"]["sdpa_bshd_calls"] == 0
    assert 1 <= per_head["sdpa_bshd_rounded_keys"] <= per_head["sdpa_bshd_calls"]
    assert runs["warm_cache_dense_first_sparse_per_head_avoid_recompile"]["env"] == {
        "TORCH_CUDNN_SDPA_AVOID_RECOMPILE": "1"} and runs["warm_cache_dense_first_sparse_per_head"]["env"] == {}
    assert "compile_overhead_s" in runs
    conf = runs["warm_cache_saf3r_only_host_register"]["env"]["PYTORCH_CUDA_ALLOC_CONF"]
    assert conf.endswith("pinned_use_cuda_host_register:True,pinned_num_register_threads:8")
    assert runs["warm_cache_saf3r_only_cuda_host_alloc"]["env"] == {"SAF3R_PINNED_HOST_REGISTER": "0"}
    # the op-by-op excess: only in the process that asks for it, its top ops sorted, every op's times recorded
    diff = runs["warm_cache_saf3r_only_op_diff"]["saf3r"]
    assert runs["warm_cache_saf3r_only_op_diff"]["env"] == {"SAF3R_COLD_START_OP_DIFF": "40"}
    assert "op_diff" not in runs["warm_cache_saf3r_only"]["saf3r"]
    assert 1 <= len(diff["op_diff"]) <= 40 and "unattributed_first_minus_second_s" in diff
    excess = [row["excess_s"] for row in diff["op_diff"]]
    assert excess == sorted(excess, reverse=True)
    assert all(isinstance(row["op"], str) and row["op"] for row in diff["op_diff"])
    assert any(row["calls_first"] > 0 for row in diff["op_diff"])


def test_the_excess_by_op_sorts_by_the_larger_of_host_and_device_and_keeps_the_rest_unattributed():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import cold_start

    first = {"plan": (0.50, 0.0, 2), "gemm": (0.01, 2.00, 4), "only_first": (0.20, 0.0, 1)}
    second = {"plan": (0.05, 0.0, 2), "gemm": (0.01, 1.90, 4), "only_second": (0.03, 0.0, 1)}
    result = cold_start.excess_by_op(first, second, top=3, excess_s=1.0)
    assert [row["op"] for row in result["op_diff"]] == ["plan", "only_first", "gemm"]
    assert result["op_diff"][2]["excess_s"] == pytest.approx(0.10)  # device 2.00 - 1.90 beats host 0
    # host excess attributed: 0.45 + 0.20 + 0 - 0.03 = 0.62 of the 1.0 s
    assert result["unattributed_first_minus_second_s"] == pytest.approx(0.38)


def test_cold_start_runs_only_the_processes_named(tmp_path):
    pytest.importorskip("vggt", reason="the smoke test runs the tiny VGGT")
    out = tmp_path / "cold.json"
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "cold_start.py"), "--out", str(out),
                           "--models", "vggt", "--frames", "2", "3", "--profile", "uniform:stride,stride=2",
                           "--device", "cpu", "--tiny",
                           "--processes", "warm_cache_dense_first_sparse_flash", "empty_cache"],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    runs = json.loads(out.read_text())["models"]["vggt"]
    assert list(k for k in runs if k.startswith(("empty", "warm"))) == [
        "empty_cache", "warm_cache_dense_first_sparse_flash"]  # the fixed order, not the order named
    assert runs["warm_cache_dense_first_sparse_flash"]["sparse_sdpa"] == "flash"


def test_the_launch_timer_records_each_callees_calls_while_installed_and_restores_the_method():
    import cold_start

    class Kernel:
        def __init__(self, name):
            self.__name__ = name

        def run(self, x, grid=None):
            return x + 1

    a, b = Kernel("a"), Kernel("b")
    timer = cold_start.LaunchTimer(Kernel)
    real = Kernel.run
    with timer.installed():
        assert a.run(1) == 2 and a.run(2, grid=(1,)) == 3 and b.run(0) == 1
    assert Kernel.run is real and a.run(5) == 6
    calls = timer.take()
    assert {name: entry["calls"] for name, entry in calls.items()} == {"a": 2, "b": 1}
    assert all(0 <= entry["first_call_s"] <= entry["host_s"] for entry in calls.values())
    assert timer.take() == {}
