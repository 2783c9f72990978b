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
        assert set(summary) == {"token", "block16", "block64", "square16", "square64"}
        assert len(inputs[kind]["layers"]) == 2
        assert summary["token"]["keys_per_patch_query"] == frames * 4  # S frames × K = 4, no special tokens
        for label in ("block16", "block64", "square16", "square64"):  # a block's union holds its queries' lists
            assert summary[label]["keys_per_patch_query"] >= summary["token"]["keys_per_patch_query"]
        for row in summary.values():
            assert 0 <= row["nmse_mean"] < float("inf")
        for tile, loads in summary["token"]["distinct_keys_per_tile"].items():  # JSON keys are strings
            assert loads["of"] == int(tile) * 4 and 1 <= loads["distinct"] <= loads["of"]


def test_square_blocks_of_one_patch_are_token_mode():
    """A square block of one patch is its own query: the union is its own list, so the study's block attention must
    give token mode's output (the reference kernel's) exactly, and token mode's key count."""
    import torch

    sys.path.insert(0, str(ROOT / "benchmarks"))
    import dino_formulations as study
    from saf3r_kernels import KernelContext, LayerPlan, TokenLayout, run_layer

    layout = TokenLayout(num_frames=3, grid=(4, 6), special_before=2)
    gen = torch.Generator().manual_seed(0)
    q, k, v = (torch.randn(1, 2, layout.num_tokens, 16, generator=gen) for _ in range(3))
    out, keys = study.square_block_attention(q, k, v, KernelContext(layout), 1)
    token = run_layer(LayerPlan([study.FORMULATIONS["token"]] * 2), q, k, v, KernelContext(layout), "reference")
    torch.testing.assert_close(out, token, rtol=1e-5, atol=1e-6)
    assert keys == layout.num_frames * 4
