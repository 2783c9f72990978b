"""``benchmarks/layer_bench.py`` in its CPU smoke-test mode (Triton interpreter, fp16, a small layout): the script
still runs against the current kernel API, and every kind it measures passes its float64-oracle check (2× rule)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_layer_bench_cpu_smoke(tmp_path):
    pytest.importorskip("triton", reason="layer_bench's dino_topk rows need triton")
    env = {**os.environ, "TRITON_INTERPRET": "1", "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "layer_bench.py"), "--device", "cpu",
                           "--dtype", "float16", "--sizes", "2", "--profile-sizes", "", "--heads", "1",
                           "--grid", "8x8", "--out", str(tmp_path), "--budget-s", "300"],
                          env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-4000:]
    rows = json.loads((tmp_path / "layer_bench.json").read_text())["kinds"]
    measured = {row["kind"] for row in rows if row["kind"] != "dense"}
    assert {"stride-s4", "qprobe-s4", "anchor_frame", "own_frame", "broadcast_anchor", "dino-token",
            "dino-token-shared", "dino-token-shared64", "dino-block64", "dino-block64-lists",
            "dino-block64-union"} <= measured
    for kind, schedule, tile in (("dino-token-shared", "shared_keys", 16),
                                 ("dino-token-shared64", "shared_keys_64", 64)):
        shared = [row for row in rows if row["kind"] == kind]
        assert shared and all(row["schedule"] == schedule and row["tile"] == tile
                              and 1 <= row["distinct_keys_per_tile_frame"] <= tile * 4 for row in shared)
    # an 8x8 grid: block mode of 64 is one tile per frame, timed on both block kernels; of 16, four tiles
    assert {row["kind"]: row["schedule"] for row in rows if row["kind"].startswith("dino-block")} == {
        "dino-block16": "union", "dino-block64": "lists", "dino-block64-lists": "lists", "dino-block64-union": "union"}
    # the 2x rule's baseline (fp16 dense SDPA against the same oracle) must itself be at fp16 rounding level
    assert all(row["rel_err"] < 2e-3 for row in rows if row["kind"] == "dense")
    failed = [(row["kind"], row.get("inputs"), row.get("error") or row["err_ratio"]) for row in rows
              if row["kind"] != "dense" and not row.get("err_ok")]
    assert not failed, failed
