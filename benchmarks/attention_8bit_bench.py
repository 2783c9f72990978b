"""8-bit attention on the kept keys (``SAF3R_SPARSE_SDPA=8bit``: INT8 q·kᵀ, FP8 p·v) against the bf16 SDPA it would
replace, per call, at the shapes a VGGT global layer hands over (issue 9 item 4: "8-bit attention on the kept keys,
kept only where it pays, with its error against the fp32 oracle reported next to bf16's").

Shapes: VGGT's layout at 518×392 (``latency.CUDA_LAYOUT``: 1041 tokens a frame, 16 heads of 64) at each S; the
kept keys of a stride-4 and a stride-8 head (strided views, as ``fast.shared_keys`` hands them), of a q-probe Top-K
head keeping every sixth key (gathered), of the anchor frame, and each frame over its own tokens (``own_frame``).
Per case: median seconds (CUDA events, after a warm-up) of torch's SDPA (its default backend, cuDNN on Hopper, and
flash), of :func:`triton_8bit.attention` whole (also at the other ``--key-blocks``, and with the conversion
instruction for its scores, ``8bit_cvt``) and of its quantization alone, and
the attention FLOPs' rate; and the relative error ``‖O − O_ref‖ / ‖O_ref‖`` of bf16 SDPA and of 8-bit against float64
on the first ``--check-queries`` queries of every head, for unit-normal q, k, v (``flat``: scores of standard
deviation 1) and with q scaled by 4 (``peaked``). Usage, from the repo root on the GPU machine::

    python benchmarks/attention_8bit_bench.py --out $OUT/attention_8bit.json --frames 300 500

CPU smoke test (Triton interpreter, 2 frames of a tiny layout)::

    TRITON_INTERPRET=1 python benchmarks/attention_8bit_bench.py --out /tmp/8bit.json --frames 2 --device cpu --tiny
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch
import torch.nn.functional as F

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import layer_bench  # noqa: E402  (its CUDA-event timer)
from bench_env import card  # noqa: E402

from saf3r_adapters.profiling.latency import CUDA_LAYOUT, CUDA_SHAPE  # noqa: E402
from saf3r_kernels import TokenLayout, fast, triton_8bit  # noqa: E402

TINY_LAYOUT, TINY_SHAPE = TokenLayout(num_frames=2, grid=(4, 6), special_before=1), (2, 64)
CASES = ("stride4", "stride8", "qprobe_every6", "anchor_frame", "own_frame")
INPUTS = {"flat": 1.0, "peaked": 4.0}


def case_inputs(case: str, q, k, v, layout: TokenLayout):
    """What the kernels hand to SDPA for ``case``: ``(q, k, v)`` of the kept keys."""
    if case.startswith("stride"):
        step = int(case.removeprefix("stride"))
        return q, k[:, :, 1::step], v[:, :, 1::step]
    if case == "qprobe_every6":
        index = torch.arange(0, k.shape[2], 6, device=k.device)
        return q, k.index_select(2, index), v.index_select(2, index)
    if case == "anchor_frame":
        keys = slice(*layout.frame_range(layout.anchor_frame))
        return q, k[:, :, keys], v[:, :, keys]
    return tuple(fast._frames(x, layout) for x in (q, k, v))


def reference_error(out, q, k, v, check_queries: int) -> float:
    """``‖out − O‖ / ‖O‖`` over the first ``check_queries`` queries of every head (every batch row), O in float64,
    one head at a time (the scores of one head's checked queries are what is held)."""
    rows = slice(0, min(check_queries, q.shape[2]))
    num = den = 0.0
    for b in range(q.shape[0]):
        for h in range(q.shape[1]):
            ref = F.scaled_dot_product_attention(q[b, h, rows].double()[None], k[b, h].double()[None],
                                                 v[b, h].double()[None])[0]
            num += (out[b, h, rows].double() - ref).square().sum().item()
            den += ref.square().sum().item()
    return (num / den) ** 0.5


def with_setting(name: str, value, q, k, v):
    """:func:`triton_8bit.attention` with the module's setting ``name`` (``KEY_BLOCK``, ``SCORE_CONVERSION``) at
    ``value`` instead of the shipped one."""
    shipped = getattr(triton_8bit, name)
    setattr(triton_8bit, name, value)
    try:
        return triton_8bit.attention(q, k, v)
    finally:
        setattr(triton_8bit, name, shipped)


def measure(case: str, frames: int, layout: TokenLayout, heads: int, dim: int, device, args) -> dict:
    row = {"case": case, "frames": frames}
    gen = torch.Generator(device=device).manual_seed(0)
    n = layout.num_tokens
    base = [torch.randn(1, heads, n, dim, generator=gen, device=device, dtype=torch.bfloat16) for _ in range(3)]
    q, k, v = case_inputs(case, *base, layout)
    row.update(queries=q.shape[2], keys=k.shape[2], batch=q.shape[0], heads=heads, head_dim=dim)
    flops = 4 * q.shape[0] * heads * q.shape[2] * k.shape[2] * dim
    row["flops"] = flops
    if device.type == "cuda":
        from torch.nn.attention import SDPBackend, sdpa_kernel

        def flash():
            with sdpa_kernel([SDPBackend.FLASH_ATTENTION]):
                return F.scaled_dot_product_attention(q, k, v)

        runs = {"sdpa_default": lambda: F.scaled_dot_product_attention(q, k, v), "sdpa_flash": flash}
    else:
        runs = {"sdpa_default": lambda: F.scaled_dot_product_attention(q, k, v)}
    runs["8bit"] = lambda: triton_8bit.attention(q, k, v)
    for block in args.key_blocks:  # the same kernel on other key blocks: which size the card wants
        if block != triton_8bit.KEY_BLOCK:
            runs[f"8bit_key_block{block}"] = lambda block=block: with_setting("KEY_BLOCK", block, q, k, v)
    for conversion in triton_8bit.SCORE_CONVERSIONS:  # the same scores: which pipe the card wants them on
        if conversion != triton_8bit.SCORE_CONVERSION:
            runs[f"8bit_{conversion}"] = lambda c=conversion: with_setting("SCORE_CONVERSION", c, q, k, v)
    runs["8bit_quantize"] = lambda: (
        triton_8bit.quantize(q, triton_8bit.QUERY_BLOCK, int8=True),
        triton_8bit.quantize(k, triton_8bit.KEY_BLOCK, int8=True, smooth=True),
        triton_8bit.quantize(v, triton_8bit.KEY_BLOCK, per_channel=True, transpose=True))
    for name, fn in runs.items():
        if device.type == "cuda":
            torch.cuda.reset_peak_memory_stats(device)
            before = torch.cuda.memory_allocated(device)
        seconds = layer_bench.timed(fn, budget_s=args.budget_s, max_reps=args.repeats)
        row[f"{name}_s"] = seconds
        if not name.endswith("_quantize"):
            row[f"{name}_tflops"] = flops / seconds / 1e12
        if device.type == "cuda":
            row[f"{name}_extra_peak_bytes"] = torch.cuda.max_memory_allocated(device) - before
    row["8bit_speedup_over_default"] = row["sdpa_default_s"] / row["8bit_s"]
    if "sdpa_flash_s" in row:
        row["8bit_speedup_over_flash"] = row["sdpa_flash_s"] / row["8bit_s"]
    for label, scale in INPUTS.items():
        qs = (q.float() * scale).to(q.dtype) if scale != 1.0 else q
        row[f"{label}_rel_err_bf16"] = reference_error(F.scaled_dot_product_attention(qs, k, v), qs, k, v,
                                                       args.check_queries)
        row[f"{label}_rel_err_8bit"] = reference_error(triton_8bit.attention(qs, k, v), qs, k, v,
                                                       args.check_queries)
    del q, k, v, base
    return row


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="JSON file to write")
    parser.add_argument("--frames", type=int, nargs="+", default=[300, 500])
    parser.add_argument("--cases", nargs="+", default=list(CASES), choices=CASES)
    parser.add_argument("--repeats", type=int, default=5, help="most timed calls per run (median reported)")
    parser.add_argument("--budget-s", type=float, default=2.0, help="timed calls stop after this many seconds")
    parser.add_argument("--check-queries", type=int, default=512, help="queries a head whose error is checked")
    parser.add_argument("--key-blocks", type=int, nargs="*", default=[64, 128],
                        help="key block sizes to time the 8-bit kernel at (powers of two ≥ 32; the shipped one is "
                             "the row 8bit)")
    parser.add_argument("--device", default="cuda")
    parser.add_argument("--tiny", action="store_true", help="a tiny layout of 2 heads (CPU smoke test)")
    args = parser.parse_args(argv)
    if min(args.frames) < 1 or args.repeats < 1 or args.check_queries < 1:
        parser.error("--frames, --repeats and --check-queries must be positive")
    if any(block < 32 or block & (block - 1) for block in args.key_blocks):
        parser.error("--key-blocks: each a power of two, at least 32 (8-bit wgmma's reduction)")
    device = torch.device(args.device)
    if device.type == "cuda" and not torch.cuda.is_available():
        parser.error("--device cuda: CUDA is not available here (use --device cpu --tiny under TRITON_INTERPRET=1)")
    if not triton_8bit.runs_on(torch.empty(0, device=device)):
        parser.error(f"the 8-bit kernel does not run on {device} (set TRITON_INTERPRET=1 for a CPU smoke test)")
    layer_bench.DEVICE = device.type
    base_layout, (heads, dim) = (TINY_LAYOUT, TINY_SHAPE) if args.tiny else (CUDA_LAYOUT, CUDA_SHAPE)
    result = {**card(device), "layout": {"grid": base_layout.grid, "special_before": base_layout.special_before,
                                         "heads": heads, "head_dim": dim, "dtype": "bfloat16"},
              "query_block": triton_8bit.QUERY_BLOCK, "key_block": triton_8bit.KEY_BLOCK,
              "score_conversion": triton_8bit.SCORE_CONVERSION, "runs": []}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    for frames in args.frames:
        layout = TokenLayout(num_frames=frames, grid=base_layout.grid, special_before=base_layout.special_before)
        for case in args.cases:
            row = measure(case, frames, layout, heads, dim, device, args)
            result["runs"].append(row)
            print(f"attention_8bit_bench S={frames} {case}: SDPA {row['sdpa_default_s'] * 1e3:.2f} ms, 8-bit "
                  f"{row['8bit_s'] * 1e3:.2f} ms ({row['8bit_speedup_over_default']:.2f}×; quantize "
                  f"{row['8bit_quantize_s'] * 1e3:.2f} ms); error flat bf16 {row['flat_rel_err_bf16']:.2e} 8-bit "
                  f"{row['flat_rel_err_8bit']:.2e}, peaked bf16 {row['peaked_rel_err_bf16']:.2e} 8-bit "
                  f"{row['peaked_rel_err_8bit']:.2e} [{time.perf_counter() - started:.0f} s]", file=sys.stderr,
                  flush=True)
            args.out.write_text(json.dumps(result, indent=1) + "\n")
            if device.type == "cuda":
                torch.cuda.empty_cache()
    return 0


if __name__ == "__main__":
    sys.exit(main())
