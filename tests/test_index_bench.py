"""``benchmarks/index_bench.py`` in its CPU smoke-test mode (Triton interpreter, fp32, one frame): it times saf3r's
index kernel and a ``--compare`` module's at the adapter's reference layout, records where their indices differ, and
refuses a malformed spec or an unknown model in one line."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def run(*args):
    env = {**os.environ, "TRITON_INTERPRET": "1", "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, str(ROOT / "benchmarks" / "index_bench.py"), *args], env=env,
                          capture_output=True, text=True, timeout=600)


def test_index_bench_cpu_smoke(tmp_path):
    pytest.importorskip("triton", reason="the index kernel is Triton's")
    out = tmp_path / "index.json"
    proc = run("--device", "cpu", "--frames", "1", "--repeats", "1", "--models", "da3-giant", "--out", str(out),
               "--compare", f"same={ROOT / 'saf3r_kernels' / 'triton_dino.py'}")
    assert proc.returncode == 0, proc.stderr[-4000:]
    model = json.loads(out.read_text())["models"]["da3-giant"]
    assert (model["tokens"], model["patches"]) == (973, 972)
    assert set(model["runs"]) == {"saf3r", "same"}
    for row in model["runs"].values():
        assert row["differs_from_saf3r"] == 0.0 and len(row["times_s"]) == 1 and row["median_s"] > 0


def test_index_bench_refuses_a_compare_without_a_file(tmp_path):
    proc = run("--device", "cpu", "--out", str(tmp_path / "x.json"), "--compare", "base")
    assert proc.returncode == 2 and "--compare wants NAME=FILE" in proc.stderr


def test_index_bench_refuses_an_unknown_model(tmp_path):
    proc = run("--device", "cpu", "--out", str(tmp_path / "x.json"), "--models", "vggt2")
    assert proc.returncode == 2 and "unknown model 'vggt2'" in proc.stderr
