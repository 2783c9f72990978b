"""Which 8-bit scheme for attention on the kept keys: the relative error ``‖O − O_ref‖ / ‖O_ref‖`` against float64
of each way to quantize q·kᵀ and p·v, emulated in float64 on the CPU (no kernel, no GPU).

The schemes quantize q per block of 128 rows and k per block of 64 (k smoothed by its mean over the keys first), in
e4m3 (scale: the block's max over 448, torch's round-to-nearest-even cast) or int8 (max over 127, rounded); v per
channel in e4m3; the probabilities ``p ∈ [0, 1]`` times 448 in e4m3. ``saf3r_kernels.triton_8bit`` runs
``int8_qk+e4m3_pv``, which this comparison chose. Inputs: unit-normal q, k (+0.5, an offset the smoothing removes),
v, and q × 4 (``peaked`` scores). Usage::

    python benchmarks/attention_8bit_schemes.py --out OUT/attention_8bit_schemes.json
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch
import torch.nn.functional as F

from saf3r_kernels.oracle import relative_error

SCHEMES = {  # (q·kᵀ as, v as, p as)
    "e4m3_qk+e4m3_pv": ("e4m3", "e4m3", "e4m3"),
    "int8_qk+e4m3_pv": ("int8", "e4m3", "e4m3"),
    "e4m3_qk_only": ("e4m3", None, None),
    "int8_qk_only": ("int8", None, None),
    "e4m3_v_only": (None, "e4m3", None),
    "e4m3_p_only": (None, None, "e4m3"),
}
INPUTS = {"flat": 1.0, "peaked": 4.0}


def e4m3(x: torch.Tensor) -> torch.Tensor:
    return x.float().clamp(-448, 448).to(torch.float8_e4m3fn).double()


def per_block(x: torch.Tensor, rows: int, how: str) -> torch.Tensor:
    """``x [n, L, D]`` rounded as ``how`` with one scale per block of ``rows`` rows."""
    out = torch.empty_like(x)
    top = 127 if how == "int8" else 448
    for start in range(0, x.shape[1], rows):
        block = x[:, start:start + rows]
        scale = block.abs().amax((1, 2), keepdim=True).clamp_min(1e-30) / top
        out[:, start:start + rows] = (torch.round(block / scale) if how == "int8" else e4m3(block / scale)) * scale
    return out


def scheme_error(scheme, q, k, v) -> float:
    qk_as, v_as, p_as = scheme
    ref = F.scaled_dot_product_attention(q, k, v)
    k = k - k.mean(1, keepdim=True)  # exact under softmax
    if qk_as:
        q, k = per_block(q, 128, qk_as), per_block(k, 64, qk_as)
    if v_as:
        scale = v.abs().amax(1, keepdim=True) / 448
        v = e4m3(v / scale) * scale
    scores = q @ k.transpose(1, 2) * q.shape[-1] ** -0.5
    p = torch.exp(scores - scores.amax(-1, keepdim=True))
    total = p.sum(-1, keepdim=True)
    if p_as:
        p = e4m3(p * 448) / 448
    return relative_error(p @ v / total, ref)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="JSON file to write")
    parser.add_argument("--heads", type=int, default=4)
    parser.add_argument("--queries", type=int, default=1024)
    parser.add_argument("--keys", type=int, default=2048)
    parser.add_argument("--head-dim", type=int, default=64)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    if min(args.heads, args.queries, args.keys, args.head_dim) < 1:
        parser.error("--heads, --queries, --keys and --head-dim must be positive")
    gen = torch.Generator().manual_seed(args.seed)
    shape = (args.heads, args.queries, args.head_dim)
    q = torch.randn(*shape, dtype=torch.float64, generator=gen)
    k = torch.randn(args.heads, args.keys, args.head_dim, dtype=torch.float64, generator=gen) + 0.5
    v = torch.randn(args.heads, args.keys, args.head_dim, dtype=torch.float64, generator=gen)
    errors = {label: {name: scheme_error(scheme, q * scale, k, v) for name, scheme in SCHEMES.items()}
              for label, scale in INPUTS.items()}
    for label, scale in INPUTS.items():
        bf16 = F.scaled_dot_product_attention(*(x.to(torch.bfloat16) for x in (q * scale, k, v))).double()
        ref = F.scaled_dot_product_attention(q * scale, k, v)
        errors[label]["bf16_sdpa"] = relative_error(bf16, ref)
    result = {"shape": {"heads": args.heads, "queries": args.queries, "keys": args.keys, "head_dim": args.head_dim},
              "seed": args.seed, "relative_error": errors}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    for label, row in errors.items():
        print(f"{label}: " + ", ".join(f"{name} {value:.4f}" for name, value in row.items()), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
