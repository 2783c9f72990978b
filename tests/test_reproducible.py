"""The same command gives the same numbers on CPU: `saf3r run` and `saf3r profile` with random-init DA3-small, twice
with the default seed (identical), and once with another seed (different, so the comparison can fail)."""
import json

import numpy as np
import pytest

import shared_data
from saf3r_adapters.cli import main
from saf3r_adapters.core.profile import Profile

pytest.importorskip("depth_anything_3", reason="DA3-small runs need: pip install depth-anything-3 --no-deps")


@pytest.fixture(scope="module")
def photos(tmp_path_factory):
    return shared_data.kitchen_photos(tmp_path_factory.mktemp("photos"), 3)


def run_once(photos, out, *extra):
    code = main(["run", "--model", "da3-small", "--images", str(photos), "--weights", "random", "--out", str(out),
                 "--profile", "uniform:qprobe_topk,stride=4", "--process-res", "70", "--device", "cpu",
                 "--compare-dense", "--warmup", "0", "--quiet", *extra])
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    return summary["deviation"], np.load(out / "depth.npz")["depth"], summary["seed"]


def test_run_twice_gives_the_same_numbers_and_another_seed_does_not(photos, tmp_path):
    first = run_once(photos, tmp_path / "a")
    second = run_once(photos, tmp_path / "b")
    assert first[0] == second[0] and first[2] == second[2] == 0
    np.testing.assert_array_equal(first[1], second[1])
    other = run_once(photos, tmp_path / "c", "--seed", "1")
    assert other[2] == 1 and not np.array_equal(other[1], first[1])


def profile_once(photos, out, *extra):
    code = main(["profile", "--model", "da3-small", "--weights", "random", "--calib", str(photos), "--frames", "3",
                 "--resolution", "70", "--device", "cpu", "--no-progress", "--out", str(out), *extra])
    assert code == 0
    profile = Profile.load(out)
    return [[spec.label for spec in heads] for heads in profile.layers], profile.search["nmse"], profile.provenance


def test_profile_twice_chooses_the_same_heads(photos, tmp_path, capsys):
    heads, nmse, provenance = profile_once(photos, tmp_path / "a.yaml")
    again = profile_once(photos, tmp_path / "b.yaml")
    assert (heads, nmse) == again[:2]
    assert provenance["seed"] == 0 and provenance["pretrained"] is False and provenance["weights"] == "random"
    other = profile_once(photos, tmp_path / "c.yaml", "--seed", "3")
    assert other[1] != nmse
    assert "weights: RANDOM INIT (seed 0)" in capsys.readouterr().out
