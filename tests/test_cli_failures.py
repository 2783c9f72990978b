"""How commands end when they do not succeed, and what they say about defaults: Ctrl-C and unexpected errors in one
line with a clean --out, an unreachable Hub detected once without retries, `--help` without torch, `saf3r profile`
defaulting to the published weights, random weights announced."""
import socket
import subprocess
import sys
import time

import pytest

import shared_data
from saf3r_adapters.running import inference as I
from saf3r_adapters.cli import EXIT_INTERRUPTED, main

def da3_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("depth_anything_3") is not None


requires_da3 = pytest.mark.skipif(not da3_available(), reason="needs depth-anything-3 (pip install --no-deps)")


@pytest.fixture
def photos(tmp_path):
    return shared_data.kitchen_photos(tmp_path / "photos", 2)


def run_args(photos, out):
    return ["run", "--model", "da3-small", "--images", str(photos), "--weights", "random", "--out", str(out),
            "--process-res", "70", "--device", "cpu", "--quiet"]


@requires_da3
def test_ctrl_c_is_one_line_exit_130_and_leaves_no_output(photos, tmp_path, monkeypatch, capsys):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(I, "run_model", interrupted)
    out = tmp_path / "out"
    assert main(run_args(photos, out)) == EXIT_INTERRUPTED == 130
    assert capsys.readouterr().err.splitlines() == ["saf3r run: interrupted (outputs left as they were)"]
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["photos"]


@requires_da3
def test_an_unexpected_failure_is_one_line_exit_1(photos, tmp_path, monkeypatch, capsys):
    def broken(*args, **kwargs):
        raise RuntimeError("CUDA out of memory.\nTried to allocate 2 GiB")

    monkeypatch.setattr(I, "run_model", broken)
    monkeypatch.delenv("SAF3R_TRACEBACK", raising=False)
    assert main(run_args(photos, tmp_path / "out")) == 1
    err = capsys.readouterr().err.splitlines()
    assert err == ["saf3r run: failed: RuntimeError: CUDA out of memory. Tried to allocate 2 GiB "
                   "(set SAF3R_TRACEBACK=1 for the traceback)"]
    assert not (tmp_path / "out").exists()
    monkeypatch.setenv("SAF3R_TRACEBACK", "1")
    with pytest.raises(RuntimeError, match="CUDA out of memory"):
        main(run_args(photos, tmp_path / "out"))


def test_help_does_not_import_torch():
    code = ("import sys; from saf3r_adapters.cli import build_parser; build_parser().format_help(); "
            "import saf3r_adapters; saf3r_adapters.hookimpl; print('torch' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"


@requires_da3
def test_an_unreachable_hub_is_probed_once_and_fails_fast(tmp_path, monkeypatch):
    from huggingface_hub import constants

    from saf3r_adapters.kit import hub
    from saf3r_adapters.core.errors import Saf3rError

    probes = []

    def refused(address, timeout):
        probes.append((address, timeout))
        raise OSError("Network is unreachable")

    monkeypatch.setattr(socket, "create_connection", refused)
    monkeypatch.setattr(constants, "HF_HUB_OFFLINE", False)
    monkeypatch.setenv("HF_HUB_OFFLINE", "0")  # restored after the test, as is the constant
    for variable in hub.PROXY_VARIABLES:
        monkeypatch.delenv(variable, raising=False)
    monkeypatch.setenv("HF_HUB_CACHE", str(tmp_path / "hf"))
    monkeypatch.setattr(constants, "HF_HUB_CACHE", str(tmp_path / "hf"))
    hub.hub_reachable.cache_clear()
    try:
        start = time.perf_counter()
        for _ in range(2):
            with pytest.raises(Saf3rError, match="not in the local Hugging Face cache and the Hub cannot be reached"):
                I.load_model("da3-small", None, I.resolve_device("cpu"))
        assert time.perf_counter() - start < 10  # no retry storm (huggingface_hub's back-off takes ~26 s)
        assert len(probes) == 1 and probes[0][0][0] == "huggingface.co"
        assert constants.HF_HUB_OFFLINE is True
    finally:
        hub.hub_reachable.cache_clear()


def test_profile_defaults_to_the_published_weights(monkeypatch, tmp_path):
    from saf3r_adapters.cli import build_parser

    args = build_parser().parse_args(["profile", "--model", "da3-small", "--calib", "x", "--out", "p.yaml"])
    assert args.weights is None and args.seed is None  # None: the adapter's hub id, as `saf3r run`
    seen = []

    class Stop(Exception):
        pass

    def load_model(model_name, weights, device, seed=0):
        seen.append((model_name, weights, seed))
        raise Stop

    monkeypatch.setattr(I, "load_model", load_model)
    monkeypatch.setenv("SAF3R_TRACEBACK", "1")  # main re-raises instead of printing one line
    with pytest.raises(Stop):
        main(["profile", "--model", "da3-small", "--calib", str(tmp_path), "--out", str(tmp_path / "p.yaml")])
    assert seen == [("da3-small", None, 0)]


@requires_da3
def test_random_weights_are_announced_on_stderr(photos, tmp_path, capsys):
    argv = [a for a in run_args(photos, tmp_path / "out") if a != "--quiet"]
    assert main(argv) == 0
    captured = capsys.readouterr()
    assert "saf3r run: note: weights are a RANDOM INIT (seed 0)" in captured.err
    assert "weights: RANDOM INIT (seed 0): not the published model" in captured.out
    assert "preprocessing 2 images" in captured.err


def test_unknown_model_is_reported_before_any_progress(photos, tmp_path, capsys):
    assert main(["run", "--model", "vggt2", "--images", str(photos), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("saf3r run: error: ") and "vggt2" in err[0]


def test_inspect_says_a_profile_was_searched_on_random_weights(toy_model, tmp_path, capsys):
    from toy_adapter import ToyAdapter

    from saf3r_adapters import uniform_profile

    profile = uniform_profile(toy_model, "stride", adapter=ToyAdapter(), stride=2)
    profile.provenance.update(weights="random", seed=4, pretrained=False)
    profile.save(tmp_path / "random.yaml")
    profile.provenance.update(weights="depth-anything/DA3-SMALL", seed=0, pretrained=True)
    profile.save(tmp_path / "trained.yaml")
    assert main(["inspect", str(tmp_path / "random.yaml")]) == 0
    assert ("searched on RANDOM-INIT weights (seed 4), not the published model"
            in capsys.readouterr().out.splitlines()[2])
    assert main(["inspect", str(tmp_path / "trained.yaml")]) == 0
    assert "searched on weights depth-anything/DA3-SMALL" in capsys.readouterr().out


def test_a_multi_line_library_message_is_printed_as_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("layers: [unclosed\n  0: x\n")
    assert main(["inspect", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("saf3r inspect: error: ")


def test_github_only_upstreams_say_so_with_the_exact_command(monkeypatch, capsys):
    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_vggt.adapter import VGGTAdapter

    monkeypatch.setattr(VGGTAdapter, "missing_upstream", lambda self: ["vggt"])
    advice = ('not on PyPI, only on GitHub (or pip install --no-deps a local clone); install with: pip install '
              '--no-deps "vggt @ git+https://github.com/facebookresearch/vggt@44b3afbd1869d8bde4894dd8ea1e293112dd5eba"')
    assert main(["doctor"]) == 0
    assert f"vggt: missing vggt; {advice}" in capsys.readouterr().out.splitlines()
    with pytest.raises(Saf3rError) as info:
        VGGTAdapter().require_upstream()
    assert str(info.value) == f"vggt: upstream package(s) vggt not installed; {advice}"


@pytest.mark.parametrize("version, flagged", [("3.5.1", True), ("3.6.0", False), ("3.10.0+git1a2b", False)])
def test_doctor_flags_a_triton_older_than_the_kernels_compile_with(monkeypatch, capsys, version, flagged):
    triton = pytest.importorskip("triton")
    from saf3r_kernels import TRITON_OLDEST

    monkeypatch.setattr(triton, "__version__", version)
    assert main(["doctor"]) == 0
    line = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("triton "))
    assert line == (f"triton {version}: older than {TRITON_OLDEST}, the oldest the fast kernels are known to compile "
                    f'with; install with: pip install "triton>={TRITON_OLDEST}"' if flagged else f"triton {version}")


def test_the_fast_extra_asks_for_the_triton_the_kernels_name():
    import tomllib
    from pathlib import Path

    from saf3r_kernels import TRITON_OLDEST

    extras = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]
    assert f"triton>={TRITON_OLDEST}" in extras["fast"]


def test_a_builtin_stride_profile_says_why_its_sparsity_is_lower_on_few_frames():
    from saf3r_adapters import load_profile
    from saf3r_kernels import TokenLayout

    profile = load_profile("da3-small-stride-0.85")
    few = TokenLayout(3, (9, 12), special_before=1)
    note = I.sparsity_note(profile, few)
    assert note.startswith(f"sparsity {100 * profile.sparsity(few, profile.head_dim):.1f}% here, 86.6% at the profile's "
                           "reference input (128 frames of 378x504)")
    assert I.sparsity_note(profile, TokenLayout(128, (27, 36), special_before=1)) is None
