"""``benchmarks/e2e_bench.py --profile`` with several entries: ``SPEC`` / ``LABEL=SPEC`` parsing, and several saf3r
configurations timed in one process on the tiny models (the whole script on CPU: tests/test_vggt_lean.py)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))
import e2e_bench  # noqa: E402


def test_one_unlabelled_profile_stays_the_saf3r_configuration():
    assert e2e_bench.profile_configs(["uniform:dino_topk,source=qk,topk=1"]) == {
        "saf3r": "uniform:dino_topk,source=qk,topk=1"}
    assert e2e_bench.parse_args(["--out", "x.json", "--device", "cpu"]).profiles == {
        "saf3r": ".upstream/seed-profiles/{model}.json"}


def test_labelled_profiles_are_saf3r_label_configurations():
    entries = ["s2=uniform:stride,stride=2", "seed=.upstream/seed-profiles/{model}.json", "v=vggt-stride-0.85",
               "hf://org/repo/p=1.yaml"]
    assert e2e_bench.profile_configs(entries) == {
        "saf3r-s2": "uniform:stride,stride=2", "saf3r-seed": ".upstream/seed-profiles/{model}.json",
        "saf3r-v": "vggt-stride-0.85", "saf3r": "hf://org/repo/p=1.yaml"}


@pytest.mark.parametrize("entries, message", [
    (["a=uniform:stride,stride=2", "a=dense"], "two entries are the configuration saf3r-a"),
    (["dense", "vggt-stride-0.85"], "two entries are the configuration saf3r "),
    (["=dense"], "expected SPEC or LABEL=SPEC"),
    (["a b=dense"], "expected SPEC or LABEL=SPEC"),
    (["a="], "expected SPEC or LABEL=SPEC"),
])
def test_bad_profile_entries_are_rejected(entries, message):
    with pytest.raises(ValueError, match=message):
        e2e_bench.profile_configs(entries)


def test_duplicate_label_exits_2_with_one_error_line(tmp_path):
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(tmp_path / "e2e.json"),
           "--device", "cpu", "--tiny", "--profile", "a=dense", "a=uniform:stride,stride=2"]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=120)
    assert done.returncode == 2
    assert done.stderr.strip().splitlines()[-1].endswith(
        "error: --profile: two entries are the configuration saf3r-a (give each its own LABEL=)")
    assert not (tmp_path / "e2e.json").exists()


def test_labelled_profiles_run_as_configurations_in_one_process(tmp_path):
    from saf3r_vggt.adapter import VGGTAdapter

    pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")
    out = tmp_path / "e2e.json"
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(out), "--device", "cpu",
           "--tiny", "--models", "vggt", "--frames", "2", "--configs", "dense", "saf3r",
           "--profile", "s4=uniform:stride,stride=4", "qp=uniform:qprobe_topk,stride=4", "bad=no-such-profile"]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    entry = json.loads(out.read_text())["models"]["vggt"]
    configs = entry["configs"]
    assert set(configs) == {"saf3r-s4", "saf3r-qp", "saf3r-bad"}
    assert configs["saf3r-s4"]["profile"] == "uniform:stride,stride=4"
    assert set(configs["saf3r-s4"]["kernel_counts"]) == {"stride-s4"}
    assert configs["saf3r-qp"]["profile"] == "uniform:qprobe_topk,stride=4"
    assert set(configs["saf3r-qp"]["kernel_counts"]) == {"qprobe_topk-s4"}
    assert "no-such-profile" in configs["saf3r-bad"]["error"] and "kernel_counts" not in configs["saf3r-bad"]
    assert [r["config"] for r in entry["warmup"]] == ["dense", "saf3r-s4", "saf3r-qp"]
    runs = {r["config"]: r for r in entry["runs"]}
    assert set(runs) == {"dense", "saf3r-s4", "saf3r-qp"}
    for label in ("saf3r-s4", "saf3r-qp"):
        assert runs[label]["status"] == "ok" and "speedup_vs_dense" in runs[label] and runs[label]["sparsity"] > 0
    assert out.with_suffix(".png").stat().st_size > 0


def test_compiled_regions_give_the_same_outputs(tmp_path):
    """--compile-regions compiles the frame blocks' and the heads' forwards (dynamo traces the upstream code, here
    with the aot_eager backend: no C++ compile on the CPU), RoPE's scalar without a graph break; the model's outputs
    are unchanged at two S."""
    from saf3r_vggt.adapter import VGGTAdapter

    pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")
    import torch
    from torch._dynamo.utils import counters

    counters.clear()
    adapter = VGGTAdapter()
    torch.manual_seed(0)
    model = adapter.tiny().eval()
    inputs = {s: adapter.example_inputs(model, s, adapter.tiny_image_hw) for s in (2, 3)}
    with torch.no_grad():
        before = {s: model(*args, **kwargs) for s, (args, kwargs) in inputs.items()}
        record = e2e_bench.compile_regions(adapter, model, ["frame_blocks", "heads"], "aot_eager")
        after = {s: model(*args, **kwargs) for s, (args, kwargs) in inputs.items()}
    assert record == {"regions": ["frame_blocks", "heads"], "absent": [], "modules": 4 + 3,
                      "backend": "aot_eager", "dynamic": True}
    assert counters["stats"]["unique_graphs"] > 0
    # VGGT's RoPE int(positions.max()) is traced, not a graph break in every frame attention. (Other breaks depend on
    # the process: after the DA3 tests, dynamo skips torch.linspace in the heads.)
    breaks = dict(counters["graph_break"])
    assert not [reason for reason in breaks if "Tensor.item()" in reason], breaks
    for s in inputs:
        for key, value in before[s].items():
            if isinstance(value, torch.Tensor):
                torch.testing.assert_close(after[s][key], value, rtol=1e-5, atol=1e-5, msg=f"S={s} {key}")


def test_e2e_bench_records_the_compiled_regions(tmp_path):
    from saf3r_vggt.adapter import VGGTAdapter

    pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")
    out = tmp_path / "e2e.json"
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(out), "--device", "cpu",
           "--tiny", "--models", "vggt", "--frames", "2", "--configs", "dense", "saf3r",
           "--profile", "uniform:stride,stride=4", "--compile-regions", "frame_blocks", "--compile-backend", "eager"]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    entry = json.loads(out.read_text())["models"]["vggt"]
    assert entry["compiled"] == {"regions": ["frame_blocks"], "absent": [], "modules": 4, "backend": "eager",
                                 "dynamic": True}
    assert {r["config"]: r["status"] for r in entry["runs"]} == {"dense": "ok", "saf3r": "ok"}
    bad = subprocess.run(cmd[:-4] + ["--compile-regions", "trunk"], capture_output=True, text=True, cwd=REPO,
                         timeout=120)
    assert bad.returncode == 2 and "--compile-regions" in bad.stderr.strip().splitlines()[-1]


def test_a_compiling_warm_up_does_not_predict_the_timed_run(tmp_path):
    """--budget skips a run predicted (from the configuration's last run) to end past it; with --compile-regions
    the warm-up pays the compile, so it predicts nothing and the timed runs go ahead. A budget already spent shows
    both: without compiled regions the timed runs are skipped, with them they run."""
    from saf3r_vggt.adapter import VGGTAdapter

    pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")
    base = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--device", "cpu", "--tiny", "--models",
            "vggt", "--frames", "2", "--configs", "dense", "saf3r", "--profile", "uniform:stride,stride=4",
            "--budget", "1e-9"]
    statuses = {}
    for name, extra in (("plain", []), ("compiled", ["--compile-regions", "frame_blocks", "--compile-backend",
                                                      "eager"])):
        out = tmp_path / f"{name}.json"
        done = subprocess.run(base + ["--out", str(out)] + extra, capture_output=True, text=True, cwd=REPO,
                              timeout=120)
        assert done.returncode == 0, done.stderr[-3000:]
        entry = json.loads(out.read_text())["models"]["vggt"]
        assert {r["status"] for r in entry["warmup"]} == {"ok"}
        statuses[name] = {r["config"]: r["status"] for r in entry["runs"]}
    assert statuses == {"plain": {"dense": "skipped", "saf3r": "skipped"}, "compiled": {"dense": "ok", "saf3r": "ok"}}


def test_qk_prep_modes_run_each_patched_configuration_once_per_mode(tmp_path):
    """--qk-prep upstream fused: every patched configuration twice (``LABEL`` and ``LABEL+fused``), each record
    naming its mode; an all-dense profile warms up at --dense-warmup-frames like dense (the fused kernel runs under
    the Triton interpreter here)."""
    from saf3r_vggt.adapter import VGGTAdapter

    pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")
    pytest.importorskip("triton")
    out = tmp_path / "e2e.json"
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(out), "--device", "cpu",
           "--tiny", "--models", "vggt", "--frames", "3", "--warmup-frames", "3", "--dense-warmup-frames", "2",
           "--configs", "dense", "saf3r", "--profile", "s4=uniform:stride,stride=4", "all=dense",
           "--qk-prep", "upstream", "fused"]
    env = {**os.environ, "TRITON_INTERPRET": "1"}
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=300, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    entry = json.loads(out.read_text())["models"]["vggt"]
    warmups = {r["config"]: r["frames"] for r in entry["warmup"]}
    assert warmups == {"dense": 2, "saf3r-s4": 3, "saf3r-s4+fused": 3, "saf3r-all": 2, "saf3r-all+fused": 2}
    runs = {r["config"]: r for r in entry["runs"]}
    assert {label: r["qk_prep"] for label, r in runs.items()} == {
        "dense": "upstream (unpatched)", "saf3r-s4": "upstream", "saf3r-s4+fused": "fused",
        "saf3r-all": "upstream", "saf3r-all+fused": "fused"}
    assert all(r["status"] == "ok" for r in runs.values())
    bad = subprocess.run(cmd[:-1] + ["upstream"], capture_output=True, text=True, cwd=REPO, timeout=120)
    assert bad.returncode == 2 and "--qk-prep: each mode once" in bad.stderr.strip().splitlines()[-1]


def test_a_cpu_run_records_the_q_k_preparation_it_ran(tmp_path):
    """Without Triton's interpreter a CPU forward takes upstream's q/k preparation whatever --qk-prep says
    (kit.attention.fused_prep_wanted): the record says so, not ``fused``."""
    from saf3r_vggt.adapter import VGGTAdapter

    pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")
    out = tmp_path / "e2e.json"
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(out), "--device", "cpu",
           "--tiny", "--models", "vggt", "--frames", "2", "--warmup-frames", "2", "--configs", "saf3r",
           "--profile", "s4=uniform:stride,stride=4", "--qk-prep", "upstream", "fused"]
    env = {key: value for key, value in os.environ.items() if key not in ("TRITON_INTERPRET", "SAF3R_QK_PREP")}
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=300, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    runs = {r["config"]: r for r in json.loads(out.read_text())["models"]["vggt"]["runs"]}
    assert {label: r["qk_prep"] for label, r in runs.items()} == {
        "saf3r-s4": "upstream", "saf3r-s4+fused": "upstream (the fused prep runs on CUDA tensors only)"}


def test_sparse_sdpa_modes_run_each_patched_configuration_once_per_mode(tmp_path):
    """--sparse-sdpa default 8bit: every patched configuration twice (``LABEL`` and ``LABEL+8bit``), each record
    naming its mode; a mode named twice is exit 2. DA3's tiny model has VGGT's head dim (64, which the 8-bit kernel
    takes; the tiny VGGT's 16 it does not), so its kernel runs, under the Triton interpreter."""
    pytest.importorskip("depth_anything_3")
    pytest.importorskip("triton")
    out = tmp_path / "e2e.json"
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(out), "--device", "cpu",
           "--tiny", "--models", "da3-giant", "--frames", "3", "--configs", "dense", "saf3r",
           "--profile", "s4=uniform:stride,stride=4", "--sparse-sdpa", "default", "8bit"]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=300,
                          env={**os.environ, "TRITON_INTERPRET": "1"})
    assert done.returncode == 0, done.stderr[-3000:]
    runs = {r["config"]: r for r in json.loads(out.read_text())["models"]["da3-giant"]["runs"]}
    assert {label: r["sparse_sdpa"] for label, r in runs.items()} == {
        "dense": "(unpatched)", "saf3r-s4": "default", "saf3r-s4+8bit": "8bit"}
    assert all(r["status"] == "ok" for r in runs.values())
    bad = subprocess.run(cmd[:-1] + ["default"], capture_output=True, text=True, cwd=REPO, timeout=120)
    assert bad.returncode == 2 and "--sparse-sdpa: each mode once" in bad.stderr.strip().splitlines()[-1]


@pytest.mark.parametrize("option, variable, value", [
    ("sparse_sdpa", "SAF3R_SPARSE_SDPA", "flash"), ("qk_prep", "SAF3R_QK_PREP", "upstream")])
def test_the_environments_mode_is_the_default_and_an_option_overrides_it(option, variable, value, monkeypatch):
    """Each patched forward sets the variable to its configuration's mode, so a value the user exported (run 24
    of BENCHMARKS.md timed ``default`` under ``SAF3R_SPARSE_SDPA=flash``) must be the options' default."""
    base = ["--out", "x.json", "--device", "cpu"]
    monkeypatch.delenv(variable, raising=False)
    first = e2e_bench.parse_args(base)
    assert getattr(first, option) != [value]
    monkeypatch.setenv(variable, value)
    assert getattr(e2e_bench.parse_args(base), option) == [value]
    named = getattr(first, option)[0]
    assert getattr(e2e_bench.parse_args(base + [f"--{option.replace('_', '-')}", named]), option) == [named]


def test_a_bad_environment_mode_exits_2_with_one_line(monkeypatch, capsys):
    monkeypatch.setenv("SAF3R_SPARSE_SDPA", "fast")
    with pytest.raises(SystemExit) as exit_info:
        e2e_bench.parse_args(["--out", "x.json", "--device", "cpu"])
    assert exit_info.value.code == 2
    assert capsys.readouterr().err.strip().splitlines()[-1].endswith(
        "SAF3R_SPARSE_SDPA='fast': expected one of default, torch, flash, per_head, 8bit")
