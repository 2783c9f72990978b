"""One attention layer of VGGT-1B (upstream ``Attention``: dim 1024, 16 heads, LayerNorm q/k norms, 2D RoPE),
random-init, fp32 weights under bf16 autocast, at S frames of 37×37 patches + 5 special tokens, as a global layer
(one ``[1, S·P, C]`` sequence, a head chunk at a time) and as a frame-local one (``[S, P, C]``): the q/k preparation
(norms + RoPE) as upstream runs it and fused (``SAF3R_QK_PREP=fused``), alone and inside the whole layer (the
patched forward with an all-dense attend), with upstream's own forward beside them.
Records median seconds (wall clock around synchronized calls, after a warm-up), peak allocated bytes, and the fused
layer's output against upstream's. Usage, from the repo root on the GPU machine::

    PYTHONPATH=.upstream python benchmarks/qk_prep_bench.py --out $OUT/qk_prep.json --frames 100 300 500

CPU smoke test (Triton interpreter, a tiny layer)::

    TRITON_INTERPRET=1 python benchmarks/qk_prep_bench.py --out /tmp/qk_prep.json --frames 2 --device cpu --tiny
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from contextlib import nullcontext
from pathlib import Path

import torch
import torch.nn.functional as F

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_env import card  # noqa: E402  (benchmarks/ is on sys.path: these run as scripts)

PATCH_GRID, SPECIAL = (37, 37), 5  # VGGT at 518×518: 37×37 patches, camera + 4 register tokens per frame


def upstream_attention(dim: int, heads: int):
    """VGGT's ``Attention`` with its RoPE when VGGT is importable, else DA3's (the same class shape, on PyPI)."""
    try:
        from vggt.layers.attention import Attention
        from vggt.layers.rope import RotaryPositionEmbedding2D
        source = "vggt"
    except ImportError:
        from depth_anything_3.model.dinov2.layers.attention import Attention
        from depth_anything_3.model.dinov2.layers.rope import RotaryPositionEmbedding2D
        source = "depth_anything_3"
    attn = Attention(dim, num_heads=heads, qkv_bias=True, qk_norm=True, rope=RotaryPositionEmbedding2D(100.0))
    return attn, source


def positions(frames: int, grid: tuple[int, int], special: int, device) -> torch.Tensor:
    """``[1, S·(special + h·w), 2]``: VGGT's global-attention positions (patches ``(y + 1, x + 1)``, special 0)."""
    h, w = grid
    ys, xs = torch.meshgrid(torch.arange(h), torch.arange(w), indexing="ij")
    frame = torch.cat([torch.zeros(special, 2, dtype=torch.long), torch.stack([ys, xs], -1).reshape(-1, 2) + 1])
    return frame.repeat(frames, 1)[None].to(device)


def timed(fn, sync, max_reps: int = 10, budget_s: float = 2.0) -> float:
    fn()
    sync()
    times = []
    while len(times) < max_reps and sum(times) < budget_s:
        start = time.perf_counter()
        fn()
        sync()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def measure(row, layer, frames, attn, prep, patched, grid, dim, heads, device, sync, autocast) -> None:
    """Fill ``row`` for one layer at ``frames``: ``global``, all tokens in one sequence ``[1, S·P, C]`` attended
    a head chunk at a time as saf3r's index layers do; ``frame``, each frame its own sequence ``[S, P, C]``, all heads
    at once (saf3r's frame-local forward)."""
    from saf3r_adapters.kit.attention import heads_per_chunk

    cuda = device.type == "cuda"
    pos = positions(frames, grid, SPECIAL, device)
    if layer == "frame":
        pos = pos.reshape(frames, -1, 2)
    b, n = pos.shape[:2]
    row["tokens"] = b * n
    with torch.inference_mode(), autocast:
        x = torch.randn(b, n, dim, device=device)
        qkv = attn.qkv(x).reshape(b, n, 3, heads, dim // heads).permute(2, 0, 3, 1, 4)
        step = heads_per_chunk(heads, n, dim // heads, b) if layer == "global" else heads
        chunk = slice(0, step)
        q, k, v = qkv[0][:, chunk], qkv[1][:, chunk], qkv[2][:, chunk]

        def upstream_prep():
            return attn.rope(attn.q_norm(q), pos), attn.rope(attn.k_norm(k), pos)

        row["heads_per_chunk"] = step
        row["prep_upstream_s"] = timed(upstream_prep, sync) * heads / step
        fused = prep(pos, v.dtype, q)  # the RoPE tables, once per layer in the patched forward
        row["prep_fused_s"] = timed(lambda: fused(q, k), sync) * heads / step
        qu, ku = upstream_prep()
        qf, kf = fused(q, k)
        row["prep_rel_err_q"] = ((qf.float() - qu.float()).norm() / qu.float().norm()).item()
        row["prep_rel_err_k"] = ((kf.float() - ku.float()).norm() / ku.float().norm()).item()
        del qkv, q, k, v, qu, ku, qf, kf
        outputs = {}
        for mode, fn in (("module", lambda: attn(x, pos=pos)), ("patched_upstream", lambda: patched(x, pos)),
                         ("patched_fused", lambda: patched(x, pos))):
            os.environ["SAF3R_QK_PREP"] = "fused" if mode == "patched_fused" else "upstream"
            if cuda:
                torch.cuda.empty_cache()
                torch.cuda.reset_peak_memory_stats(device)
                before = torch.cuda.memory_allocated(device)
            row[f"layer_{mode}_s"] = timed(fn, sync, max_reps=5)
            if cuda:
                row[f"layer_{mode}_peak_bytes_above_input"] = torch.cuda.max_memory_allocated(device) - before
            outputs[mode] = fn().float()
        os.environ.pop("SAF3R_QK_PREP", None)
        ref = outputs["module"]
        for mode in ("patched_upstream", "patched_fused"):
            row[f"layer_{mode}_rel_err"] = ((outputs[mode] - ref).norm() / ref.norm()).item()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--frames", type=int, nargs="+", default=[100, 300, 500])
    parser.add_argument("--device", default="cuda")
    parser.add_argument("--tiny", action="store_true", help="dim 64, 2 heads of 32, a 3×4 grid (CPU smoke test)")
    args = parser.parse_args(argv)
    from saf3r_adapters.kit.attention import dinov2_attention_forward, fused_qk_prep, sdpa

    device = torch.device(args.device)
    dim, heads, grid = (64, 2, (3, 4)) if args.tiny else (1024, 16, PATCH_GRID)
    torch.manual_seed(0)
    attn, source = upstream_attention(dim, heads)
    attn = attn.to(device).eval()
    cuda = device.type == "cuda"
    sync = torch.cuda.synchronize if cuda else (lambda: None)
    autocast = torch.autocast("cuda", dtype=torch.bfloat16) if cuda else nullcontext()
    prep = fused_qk_prep(attn)
    if prep is None:
        print("qk_prep_bench: the fused preparation does not apply to this attention (is Triton installed?)")
        return 2

    def attend(q, k, v, heads=slice(None)):
        return F.scaled_dot_product_attention(q, k, v)

    attend.takes_head_chunks = True
    patched = dinov2_attention_forward(attn, attend)
    results = {"benchmark": "qk_prep_bench", "attention": source, "dim": dim, "heads": heads, "grid": list(grid),
               "special_tokens": SPECIAL, "dtype": "bf16 autocast, fp32 weights" if cuda else "fp32",
               "pytorch_cuda_alloc_conf": os.environ.get("PYTORCH_CUDA_ALLOC_CONF"), **card(device), "runs": []}
    frame_attention = dinov2_attention_forward(attn, sdpa)  # as a patch runs a frame-local module
    for frames in args.frames:
        for layer in ("global", "frame"):
            row = {"layer": layer, "frames": frames}
            try:
                measure(row, layer, frames, attn, prep, patched if layer == "global" else frame_attention, grid, dim,
                        heads, device, sync, autocast)
            except torch.OutOfMemoryError as exc:
                row["error"] = f"out of memory: {str(exc).splitlines()[0]}"
            results["runs"].append(row)
            print(json.dumps(row), flush=True)
            args.out.parent.mkdir(parents=True, exist_ok=True)
            args.out.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
