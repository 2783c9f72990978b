"""Triton kernel that prepares q or k of a DINOv2-style attention in one pass: per-head LayerNorm, 2D rotary
position embedding (rotate-half, y on the first half of the head, x on the second), cast to the attention's dtype.

Upstream runs these as a dozen PyTorch element-wise ops over fp32 copies of q and k (the norm's output, each half's
products, the rotation's negate and concatenations, the final concatenation, the cast in SDPA); this reads the
``qkv`` projection's slice once and writes the result once, computing in fp32 in registers. One fixed launch
configuration, no autotuning (nothing compiles per sequence length); runs under ``TRITON_INTERPRET=1`` on CPU.
"""
from __future__ import annotations

import os

import torch
import triton
import triton.language as tl

_INTERPRET = os.environ.get("TRITON_INTERPRET") == "1"
ROWS_PER_PROGRAM = 64
"""Tokens of one head each program prepares."""


@triton.jit
def _rotate_half(x0, x1, Cos, Sin, pos, cols, ok, stride_t, D4: tl.constexpr):
    """RoPE of one half of the head (quarters ``x0``, ``x1``) at positions ``pos``: upstream's
    ``x * cos + cat(-x1, x0) * sin`` with its own ``[T, D/2]`` tables."""
    row = pos[:, None] * stride_t + cols[None, :]
    c0 = tl.load(Cos + row, mask=ok[:, None], other=0.0).to(tl.float32)
    c1 = tl.load(Cos + row + D4, mask=ok[:, None], other=0.0).to(tl.float32)
    s0 = tl.load(Sin + row, mask=ok[:, None], other=0.0).to(tl.float32)
    s1 = tl.load(Sin + row + D4, mask=ok[:, None], other=0.0).to(tl.float32)
    return x0 * c0 - x1 * s0, x1 * c1 + x0 * s1


# Sizes that grow with S are not specialized on (Triton would compile a variant per divisibility by 16), and the
# strides that can pass 2**31 are int64 at every S (Triton types an integer by its value: int32, then int64).
@triton.jit(do_not_specialize=["stride_xb", "stride_ob", "stride_oh", "stride_pb", "H", "N", "row_blocks"])
def _norm_rope_kernel(
    X, Out, W, Bias, Cos, Sin, Pos,
    stride_xb: tl.int64, stride_xh: tl.int64, stride_xn, stride_ob: tl.int64, stride_oh: tl.int64, stride_on,
    stride_pb, stride_pn, stride_t,
    H, N, row_blocks, eps,
    D4: tl.constexpr, BN: tl.constexpr, NORM: tl.constexpr, WEIGHT: tl.constexpr, BIAS: tl.constexpr,
    ROPE: tl.constexpr,
):
    # One grid axis (up to 2**31 - 1 programs): a second axis over B·H would stop at 65535, which frame-local
    # attention ([B·S, H, P, D]) reaches at 4096 frames of 16 heads. A head's row blocks are consecutive programs.
    pid = tl.program_id(0).to(tl.int64)
    bh = pid // row_blocks
    rows = (pid % row_blocks) * BN + tl.arange(0, BN)
    b, h = bh // H, bh % H
    ok = rows < N
    cols = tl.arange(0, D4)
    x_ptr = X + b * stride_xb + h * stride_xh + rows[:, None] * stride_xn + cols[None, :]
    # The head's four quarters: RoPE pairs quarter 0 with 1 (y) and 2 with 3 (x).
    x0 = tl.load(x_ptr, mask=ok[:, None], other=0.0).to(tl.float32)
    x1 = tl.load(x_ptr + D4, mask=ok[:, None], other=0.0).to(tl.float32)
    x2 = tl.load(x_ptr + 2 * D4, mask=ok[:, None], other=0.0).to(tl.float32)
    x3 = tl.load(x_ptr + 3 * D4, mask=ok[:, None], other=0.0).to(tl.float32)
    if NORM:  # LayerNorm over the head dimension: biased variance, as torch's
        mean = (tl.sum(x0, 1) + tl.sum(x1, 1) + tl.sum(x2, 1) + tl.sum(x3, 1)) / (4 * D4)
        x0, x1, x2, x3 = x0 - mean[:, None], x1 - mean[:, None], x2 - mean[:, None], x3 - mean[:, None]
        var = (tl.sum(x0 * x0, 1) + tl.sum(x1 * x1, 1) + tl.sum(x2 * x2, 1) + tl.sum(x3 * x3, 1)) / (4 * D4)
        rstd = (1.0 / tl.sqrt(var + eps))[:, None]
        x0, x1, x2, x3 = x0 * rstd, x1 * rstd, x2 * rstd, x3 * rstd
        if WEIGHT:
            x0 = x0 * tl.load(W + cols).to(tl.float32)[None, :]
            x1 = x1 * tl.load(W + D4 + cols).to(tl.float32)[None, :]
            x2 = x2 * tl.load(W + 2 * D4 + cols).to(tl.float32)[None, :]
            x3 = x3 * tl.load(W + 3 * D4 + cols).to(tl.float32)[None, :]
        if BIAS:
            x0 = x0 + tl.load(Bias + cols).to(tl.float32)[None, :]
            x1 = x1 + tl.load(Bias + D4 + cols).to(tl.float32)[None, :]
            x2 = x2 + tl.load(Bias + 2 * D4 + cols).to(tl.float32)[None, :]
            x3 = x3 + tl.load(Bias + 3 * D4 + cols).to(tl.float32)[None, :]
    if ROPE:
        pos_ptr = Pos + b * stride_pb + rows * stride_pn
        pos_y = tl.load(pos_ptr, mask=ok, other=0)
        pos_x = tl.load(pos_ptr + 1, mask=ok, other=0)
        x0, x1 = _rotate_half(x0, x1, Cos, Sin, pos_y, cols, ok, stride_t, D4)
        x2, x3 = _rotate_half(x2, x3, Cos, Sin, pos_x, cols, ok, stride_t, D4)
    o_ptr = Out + b * stride_ob + h * stride_oh + rows[:, None] * stride_on + cols[None, :]
    dtype = Out.dtype.element_ty
    tl.store(o_ptr, x0.to(dtype), mask=ok[:, None])
    tl.store(o_ptr + D4, x1.to(dtype), mask=ok[:, None])
    tl.store(o_ptr + 2 * D4, x2.to(dtype), mask=ok[:, None])
    tl.store(o_ptr + 3 * D4, x3.to(dtype), mask=ok[:, None])


def norm_rope(x: torch.Tensor, out_dtype: torch.dtype, norm: tuple | None = None,
              rope: tuple | None = None) -> torch.Tensor:
    """``rope(layer_norm(x))`` cast to ``out_dtype``, computed in fp32.

    Args:
        x: ``[B, H, N, D]``, any strides with the last dimension contiguous (a view of the ``qkv`` projection's
            output), D a multiple of 4 whose quarter is a power of two (64: quarters of 16).
        norm: ``(weight, bias, eps)`` of a LayerNorm over D (weight or bias may be None), or None for no norm.
        rope: ``(cos, sin, positions)``: upstream's ``[T, D/2]`` tables (the first D/4 columns the angles, the
            last D/4 the same again) and ``[B or 1, N, 2]`` integer ``(y, x)`` positions below T, or None.
    Returns:
        ``[B, H, N, D]``, contiguous, in ``out_dtype``.
    """
    b, h, n, d = x.shape
    if d % 4 or (d // 4) & (d // 4 - 1) or x.stride(3) != 1:
        raise ValueError(f"norm_rope: head dim must be 4 × a power of two with a contiguous last dimension, "
                         f"got {d} (stride {x.stride(3)})")
    out = torch.empty(b, h, n, d, dtype=out_dtype, device=x.device)
    if out.numel() == 0:
        return out
    weight, bias, eps = norm if norm is not None else (None, None, 0.0)
    if rope is not None:
        cos, sin, positions = rope
        if cos.shape != sin.shape or cos.shape[1] != d // 2 or cos.stride(1) != 1 or sin.stride() != cos.stride():
            raise ValueError(f"norm_rope: cos and sin must be [T, {d // 2}] with the same strides")
        if positions.shape[-2:] != (n, 2) or positions.shape[0] not in (1, b) or positions.stride(2) != 1:
            raise ValueError(f"norm_rope: positions must be [{b} or 1, {n}, 2], got {tuple(positions.shape)}")
        pos_strides = (positions.stride(0) if positions.shape[0] > 1 else 0, positions.stride(1))
        table_stride = cos.stride(0)
    else:
        cos = sin = positions = x  # any valid pointer; never read when ROPE is off
        pos_strides, table_stride = (0, 0), 0
    any_ptr = x
    row_blocks = triton.cdiv(n, ROWS_PER_PROGRAM)
    _norm_rope_kernel[(row_blocks * b * h,)](
        x, out, weight if weight is not None else any_ptr, bias if bias is not None else any_ptr, cos, sin,
        positions, x.stride(0), x.stride(1), x.stride(2), out.stride(0), out.stride(1), out.stride(2),
        *pos_strides, table_stride, h, n, row_blocks, float(eps),
        D4=d // 4, BN=ROWS_PER_PROGRAM, NORM=norm is not None, WEIGHT=weight is not None, BIAS=bias is not None,
        ROPE=rope is not None, **({} if _INTERPRET else {"num_warps": 4, "num_stages": 1}),
    )
    return out
