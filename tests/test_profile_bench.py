"""``benchmarks/profile_bench.py`` in its CPU smoke-test modes (small synthetic layout; tiny VGGT): the script runs
against the current profiler API, writes its report and profile, and times the chosen profile against the
baseline afterwards."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def run_bench(tmp_path, *args):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "profile_bench.py"), "--out", str(tmp_path),
                           "--device", "cpu", "--scenes", "2", "--frames", "4", *args],
                          env=env, capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert (tmp_path / "profile_bench_profile.yaml").is_file()
    return json.loads((tmp_path / "profile_bench.json").read_text())


def check(report, mode):
    assert report["mode"] == mode and report["scenes"] == 2 and report["frames"] == 4
    measured = report["cost"]["measured"]
    assert measured["profile"] > 0 and measured["baseline"] > 0 and measured["device"].startswith("cpu")
    assert report["total_s"] > 0 and report["device"] == "cpu" and report["kinds"]
    assert len(report["timing"]["scene_s"]) == 2  # the search record's timing, its estimate where a table was found


def test_profile_bench_synthetic_cpu_smoke(tmp_path):
    report = run_bench(tmp_path, "--grid", "4", "6", "--layers", "2")
    check(report, "synthetic")
    assert report["tokens"] == 4 * (5 + 24) and len(report["scene_s"]) == 2


def test_profile_bench_model_cpu_smoke(tmp_path):
    pytest.importorskip("vggt", reason="the model mode runs the tiny VGGT")
    report = run_bench(tmp_path, "--model", "vggt", "--tiny", "--image-hw", "56", "84")
    check(report, "model")
    assert len(report["dense_forward_s"]) == 2  # --dense-scenes 2, the default


def test_profile_check_runs_a_made_profile_against_its_baseline_and_the_original(tmp_path):
    """benchmarks/profile_check.sh on the tiny VGGT: the made profile and its search baseline are timed in one
    process; the original (a full-size profile, or absent in CI) is recorded as an error, not a crash."""
    pytest.importorskip("vggt", reason="the tiny VGGT")
    run_bench(tmp_path / "made", "--model", "vggt", "--tiny", "--image-hw", "56", "84")
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PROFILE_CHECK_OPTIONS": "--tiny --device cpu",
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}  # the script's python
    proc = subprocess.run(["bash", str(ROOT / "benchmarks" / "profile_check.sh"), str(tmp_path / "check"),
                           str(tmp_path / "made" / "profile_bench_profile.yaml"), "vggt", "2"],
                          env=env, capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    model = json.loads((tmp_path / "check" / "e2e_profiles_2.json").read_text())["models"]["vggt"]
    assert "error" in model["configs"]["saf3r-original"]
    assert model["configs"]["saf3r-baseline"]["profile"].startswith("uniform:stride,stride=")
    done = {(run["config"], run["frames"]) for run in model["runs"] if run.get("status") == "ok"}
    assert {("saf3r-made", 2), ("saf3r-baseline", 2)} <= done
