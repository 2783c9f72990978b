"""``benchmarks/dino_block_profile.py``: token-mode DINO heads switched to block mode, every other head untouched."""
import sys
from pathlib import Path

import pytest

import shared_data
from saf3r_adapters.core.loading import load_profile
from saf3r_adapters.core.profile import Profile
from saf3r_kernels import DinoTopK

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import dino_block_profile  # noqa: E402


def test_switches_only_the_token_mode_dino_heads(tmp_path):
    source = shared_data.SEED_PROFILES / "da3-giant.json"
    if not source.is_file():
        pytest.skip(f"seed profiles not found at {shared_data.SEED_PROFILES}")
    out = tmp_path / "block.yaml"
    assert dino_block_profile.main([str(source), str(out), "--block", "16"]) == 0
    before, after = load_profile(source), Profile.load(out)
    switched = 0
    for heads_before, heads_after in zip(before.layers, after.layers, strict=True):
        for old, new in zip(heads_before, heads_after, strict=True):
            if isinstance(old, DinoTopK) and old.mode == "token":
                assert (new.mode, new.block) == ("block", 16) and new.topk == old.topk and new.source == old.source
                switched += 1
            else:
                assert new == old
    assert switched == 53 == after.provenance["dino_block_profile"]["heads_switched"]  # DA3-Giant's DINO heads
