"""``benchmarks/dino_formulations.py`` on the CPU (planted q/k and the tiny VGGT): every formulation scored, the keys
each attends counted (a block's union holds its queries' own lists)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_dino_formulations_cpu_smoke(tmp_path):
    pytest.importorskip("vggt", reason="the model inputs come from the tiny VGGT")
    out = tmp_path / "formulations.json"
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "dino_formulations.py"), "--out", str(out),
                           "--frames", "3", "--heads", "2", "--layers", "2", "--model", "vggt", "--model-frames", "2",
                           "--tiny"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    inputs = json.loads(out.read_text())["inputs"]
    assert set(inputs) == {"planted", "model"}
    for kind, frames in (("planted", 3), ("model", 2)):
        summary = inputs[kind]["summary"]
        assert set(summary) == {"token", "block16", "block64"}
        assert len(inputs[kind]["layers"]) == 2
        assert summary["token"]["keys_per_patch_query"] == frames * 4  # S frames × K = 4, no special tokens
        for label in ("block16", "block64"):  # a block's union holds its queries' lists
            assert summary[label]["keys_per_patch_query"] >= summary["token"]["keys_per_patch_query"]
        for row in summary.values():
            assert 0 <= row["nmse_mean"] < float("inf")
        for tile, loads in summary["token"]["distinct_keys_per_tile"].items():  # JSON keys are strings
            assert loads["of"] == int(tile) * 4 and 1 <= loads["distinct"] <= loads["of"]
