"""``benchmarks/make_carry.sh`` builds ``.upstream/`` (what the device benchmarks import and ``run`` carries) from a
shared folder and ``.venv``; a missing source is one line and exit 2, and leaves an earlier ``.upstream/`` whole."""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".venv"


def _checkout(tmp_path):
    """A checkout holding only the script, with this one's .venv (where depth_anything_3, omegaconf, addict are)."""
    repo = tmp_path / "repo"
    (repo / "benchmarks").mkdir(parents=True)
    shutil.copy(ROOT / "benchmarks" / "make_carry.sh", repo / "benchmarks")
    (repo / ".venv").symlink_to(VENV)
    return repo


def _shared(tmp_path):
    shared = tmp_path / "shared"
    for package in ("vggt/vggt", "pi3/pi3"):
        (shared / "upstream" / package).mkdir(parents=True)
        (shared / "upstream" / package / "__init__.py").write_text(f"NAME = {package.split('/')[0]!r}\n")
    (shared / "reference" / "seed-profiles").mkdir(parents=True)
    (shared / "reference" / "seed-profiles" / "vggt.json").write_text("{}\n")
    return shared


def _make(repo, *args, cwd=None):
    return subprocess.run(["bash", str(repo / "benchmarks" / "make_carry.sh"), *map(str, args)], cwd=cwd or repo,
                          capture_output=True, text=True, timeout=120)


def _venv_has_the_packages():
    python = VENV / "bin" / "python"
    return python.exists() and subprocess.run(
        [str(python), "-c", "import depth_anything_3, omegaconf, addict"], capture_output=True).returncode == 0


needs_venv = pytest.mark.skipif(not _venv_has_the_packages(),
                                reason="scripts/setup.sh's .venv with depth-anything-3 is not here")


@needs_venv
def test_the_carry_holds_the_packages_the_benchmarks_import_and_the_seed_profiles(tmp_path):
    repo, shared = _checkout(tmp_path), _shared(tmp_path)
    proc = _make(repo, shared, cwd=tmp_path)  # SHARED relative to the caller's folder, not the checkout
    assert proc.returncode == 0, proc.stderr
    carry = repo / ".upstream"
    assert sorted(p.name for p in carry.iterdir()) == [
        "addict", "depth_anything_3", "omegaconf", "pi3", "seed-profiles", "vggt"]
    assert (carry / "seed-profiles" / "vggt.json").read_text() == "{}\n"
    assert not list(carry.rglob("__pycache__"))
    # What --upstream-path .upstream does: the folder first on sys.path, so its copies are the ones imported.
    code = ("import os, sys; sys.path[:0] = ['.upstream']; import vggt, pi3, depth_anything_3, omegaconf, addict; "
            "print(vggt.NAME, pi3.NAME, list(depth_anything_3.__path__)[0].startswith(os.path.abspath('.upstream')))")
    run = subprocess.run([sys.executable, "-c", code], cwd=repo, capture_output=True, text=True)
    assert run.stdout.split() == ["vggt", "pi3", "True"], run.stderr


@needs_venv
def test_a_missing_source_is_one_line_exit_2_and_the_old_carry_stays(tmp_path):
    repo, shared = _checkout(tmp_path), _shared(tmp_path)
    assert _make(repo, shared).returncode == 0
    before = sorted(p.relative_to(repo) for p in (repo / ".upstream").rglob("*"))
    shutil.rmtree(shared / "upstream" / "pi3")
    proc = _make(repo, shared)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.strip().splitlines() == [f"make_carry: {shared}/upstream/pi3/pi3 not found"]
    assert sorted(p.relative_to(repo) for p in (repo / ".upstream").rglob("*")) == before
    proc = _make(repo, tmp_path / "nowhere")
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1 and "nowhere" in proc.stderr
    no_profiles = _shared(tmp_path / "no_profiles")  # everything else there: the one problem is the one named
    (no_profiles / "reference" / "seed-profiles" / "vggt.json").unlink()
    proc = _make(repo, no_profiles)
    assert proc.returncode == 2 and proc.stderr.strip().splitlines() == [
        f"make_carry: no {no_profiles}/reference/seed-profiles/*.json found"]
    assert sorted(p.relative_to(repo) for p in (repo / ".upstream").rglob("*")) == before
