"""``benchmarks/cost_model_check.py``: the shipped H200 latency table against run 1's and run 4's measured
end-to-end global-attention times (committed JSON), and its refusals."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import shared_data

ROOT = Path(__file__).resolve().parents[1]
RESULTS = shared_data.RESULTS
RUNS = [RESULTS / "h200-2026-12-16-run1" / "e2e_vggt.json", shared_data.RUN4 / "e2e_da3.json",
        shared_data.RUN4 / "e2e_pi3.json"]


def check(*args):
    return subprocess.run([sys.executable, str(ROOT / "benchmarks" / "cost_model_check.py"), *map(str, args)],
                          capture_output=True, text=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)},
                          timeout=300)


def seed(model):
    path = shared_data.SEED_PROFILES / f"{model}.json"
    if not path.is_file():
        pytest.skip(f"original profiles not found at {shared_data.SEED_PROFILES} (set SAF3R_TEST_DATA)")
    return f"{model}={path}"


def test_the_table_predicts_vggt_and_da3_giant_and_flags_pi3(tmp_path):
    for package in ("vggt", "pi3", "depth_anything_3"):  # the token layouts come from the upstream architectures
        pytest.importorskip(package)
    profiles = [a for model in ("vggt", "pi3", "da3-giant") for a in ("--profile", seed(model))]
    proc = check("--out", tmp_path / "check.json", *profiles, *RUNS)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = {row["model"]: row for row in json.loads((tmp_path / "check.json").read_text())["rows"]}
    assert set(rows) == {"vggt", "pi3", "da3-giant"} and all(r["frames"] == 500 for r in rows.values())
    # VGGT and DA3-Giant: dense runs at the table's rate (its kernels are 96 % of the module), and saf3r's measured
    # global attention is within 10 % of the prediction (0.91x, 1.04x).
    for model in ("vggt", "da3-giant"):
        row = rows[model]
        assert 0.93 < row["dense_kernels_share"] < 1.0
        assert 0.9 < row["measured_over_predicted"] < 1.1, (model, row)
        assert row["saf3r_predicted_s"] == pytest.approx(row["saf3r_kernels_s"] + row["module_rest_s"])
        assert row["module_rest_s"] == pytest.approx(row["dense_measured_s"] - row["dense_kernels_s"])
    # π³'s upstream pins torch's flash backend, slower than the table's: its dense is a quarter over the table's
    # rate, so the rest taken from it is not projections alone, and the row shows it.
    assert rows["pi3"]["dense_kernels_share"] < 0.8 and rows["pi3"]["measured_over_predicted"] < 0.5
    for model, row in rows.items():
        assert f"{model} saf3r S=500: dense measured {row['dense_measured_s']:.2f} s" in proc.stdout


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    proc = check("--profile", "vggt", RUNS[0])
    assert proc.returncode == 2 and proc.stderr.strip() == "cost_model_check: --profile takes MODEL=PATH, got ['vggt']"
    proc = check(tmp_path / "missing.json")
    assert proc.returncode == 2 and proc.stderr.startswith(f"cost_model_check: {tmp_path / 'missing.json'}: ")
    assert len(proc.stderr.strip().splitlines()) == 1
    # A profile other than the one the run used (its recorded kernel counts) is refused.
    pytest.importorskip("vggt")
    proc = check("--profile", seed("pi3").replace("pi3=", "vggt=", 1), RUNS[0])
    assert proc.returncode == 2
    assert proc.stderr.strip().endswith("is not the profile the run used (its kernel counts differ)")
    # A run on another card than the table's is refused: the table prices its own card only.
    h100 = RESULTS / "h100-2026-12-13-e2e" / "e2e_vggt.json"
    proc = check(h100)
    assert proc.returncode == 2 and proc.stderr.strip().endswith(
        "the run was on NVIDIA H100 80GB HBM3, the table "
        f"{ROOT / 'saf3r_adapters' / 'profiling' / 'latency_tables' / 'latency-nvidia-h200.json'} was measured on "
        "NVIDIA H200")
    empty = tmp_path / "empty.json"
    empty.write_text(json.dumps({"models": {}}))
    proc = check(empty)
    assert proc.returncode == 2 and "no model with both a dense and a saf3r run" in proc.stderr
