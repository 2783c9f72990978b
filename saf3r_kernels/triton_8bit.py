"""8-bit attention over the kept keys: issue 9's 8-bit lever, selected by ``$SAF3R_SPARSE_SDPA=8bit``.

``softmax(q kᵀ / √D) v`` on Hopper's 8-bit tensor cores (twice bf16's rate) with SageAttention2's scheme: q·kᵀ in
INT8 with int32 accumulation, q per block of 128 rows and k per block of 64, k first smoothed by its mean over the
keys (``q·(k − k̄) = q·k − q·k̄`` shifts each query's scores by one constant, which softmax removes); p·v in FP8
(e4m3) with fp32 accumulation, v per head channel, the probabilities ``p ∈ [0, 1]`` scaled by 448 (e4m3's largest
value) before their cast. The softmax runs in fp32 and its normalizer sums the unquantized ``p``. INT8 for q·kᵀ
because e4m3 keeps 3 mantissa bits: on peaked scores (q × 4) e4m3 q·kᵀ alone gives a 9.6 % relative error, int8
2.8 % (``benchmarks/attention_8bit_schemes.py``).

Two kernels, each with one launch configuration and every length left unspecialized (nothing compiles per S):
:func:`quantize` (one pass over a ``[..., L, D]`` tensor, any strides) and the attention. v is stored transposed
(``[..., D, L]``): Hopper's 8-bit ``wgmma`` reads its second operand K-major, which for ``p · v`` means keys
contiguous. Under ``TRITON_INTERPRET=1`` the float → e4m3 cast of Triton's interpreter rounds wrongly where rounding
crosses a power of two (3.9.0: 127.6 becomes 64; its fp32 → bf16 cast too), so there the value is rounded in fp32
first (:func:`_round_mantissa`) and the cast is exact; on the GPU the cast is the hardware's (round to nearest even,
saturating), the same values.
"""
from __future__ import annotations

import os

import torch
import triton
import triton.language as tl

_INTERPRET = os.environ.get("TRITON_INTERPRET") == "1"
LOG2E = 1.4426950408889634
E4M3_MAX, INT8_MAX = tl.constexpr(448.0), tl.constexpr(127.0)
"""The largest finite e4m3 (``torch.float8_e4m3fn``) and int8 magnitudes (constexprs: the kernels read them)."""
QUERY_BLOCK, KEY_BLOCK = 128, 64
"""Rows of q, and of k, that share one scale: the attention's query block and key block."""
HEAD_DIMS = (32, 64, 128, 256)
"""Head dims the kernel takes (a power of two, at least 8-bit ``wgmma``'s reduction of 32)."""
SCORE_CONVERSIONS = ("magic", "cvt")
SCORE_CONVERSION = "magic"
"""How the attention turns its int32 q·kᵀ into fp32 scores, the same values either way (:func:`_int_to_float`):
``magic`` (shipped) on the integer and FMA pipes, ``cvt`` with the conversion instruction. Why: at head dim 64 a
score costs the tensor cores about what its exponential costs the special-function units (docs/design.md), and a
conversion a score would be a second such op; the benchmark times both."""


def runs_on(x: torch.Tensor) -> bool:
    """Whether the kernels run on ``x``'s device: CUDA, or any device under ``TRITON_INTERPRET=1``."""
    return x.is_cuda or _INTERPRET


def supports(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor) -> bool:
    """Whether :func:`attention` takes these SDPA-convention inputs: 3-D or more, a head dim of :data:`HEAD_DIMS`,
    the same dims before L, and at least one key."""
    return (q.dim() >= 3 and q.shape[-1] in HEAD_DIMS and k.shape[-1] == q.shape[-1] == v.shape[-1]
            and k.shape[:-2] == q.shape[:-2] == v.shape[:-2] and k.shape[-2] == v.shape[-2] >= 1)


@triton.jit
def _round_mantissa(x, DROP: tl.constexpr):
    """fp32 ``x`` rounded to nearest even at ``23 − DROP`` mantissa bits, in the normal range (the carry runs into the
    exponent): the rounding the interpreter's casts get wrong at powers of two."""
    bits = x.to(tl.int32, bitcast=True)
    bits = (bits + ((1 << (DROP - 1)) - 1) + ((bits >> DROP) & 1)) & -(1 << DROP)
    return bits.to(tl.float32, bitcast=True)


@triton.jit
def _int_to_float(x, MAGIC: tl.constexpr):
    """int32 ``x`` as fp32: with ``MAGIC``, ``bits(x + 0x4B400000) − 1.5·2²³`` (exact for |x| < 2²², which holds for
    every q·kᵀ of int8 rows of :data:`HEAD_DIMS`: 256 · 127² < 2²²), an integer add and a float subtract; else the
    conversion instruction (``I2FP``), one a score on a conversion pipe beside the exponential's."""
    if MAGIC:
        return (x + 0x4B400000).to(tl.float32, bitcast=True) - 12582912.0
    return x.to(tl.float32)


@triton.jit
def _to_e4m3(x, INTERPRET: tl.constexpr):
    """``x`` (fp32, |x| ≤ 448 after the clamp) as e4m3, rounded to nearest even."""
    x = tl.minimum(tl.maximum(x, -E4M3_MAX), E4M3_MAX)
    if INTERPRET:  # 3 mantissa bits; below 2⁻⁶ subnormal steps of 2⁻⁹, which adding 1.5·2¹⁴ rounds to in fp32
        x = tl.where(tl.abs(x) < 0.015625, (x + 24576.0) - 24576.0, _round_mantissa(x, 20))
    return x.to(tl.float8e4nv)


# Lengths and the strides that grow with them are not specialized on (Triton would compile a variant per divisibility
# by 16, so a new S could compile again), nor is H (the heads of the run handed over, 1 to 16 by the head chunk);
# the strides that can pass 2**31 are int64 at every S (Triton types an integer by its value).
@triton.jit(do_not_specialize=["L", "blocks", "stride_xb", "stride_xh", "stride_xn", "stride_ob", "stride_on",
                               "stride_od", "H"])
def _quantize_kernel(
    X, Mean, ChannelScale, Out, RowScale,
    stride_xb: tl.int64, stride_xh: tl.int64, stride_xn, stride_ob: tl.int64, stride_on, stride_od,
    H, L, blocks, extra_scale,
    D: tl.constexpr, BR: tl.constexpr, SMOOTH: tl.constexpr, PER_CHANNEL: tl.constexpr, INT8: tl.constexpr,
    INTERPRET: tl.constexpr,
):
    # One grid axis over (batch·head, row block): a second axis would stop at 65535.
    pid = tl.program_id(0).to(tl.int64)
    bh, blk = pid // blocks, pid % blocks
    rows = blk * BR + tl.arange(0, BR)
    cols = tl.arange(0, D)
    ok = rows < L
    x_rows = X + (bh // H) * stride_xb + (bh % H) * stride_xh + rows[:, None] * stride_xn
    x = tl.load(x_rows + cols[None, :], mask=ok[:, None], other=0.0).to(tl.float32)
    if SMOOTH:
        x = tl.where(ok[:, None], x - tl.load(Mean + bh * D + cols)[None, :], 0.0)
    if PER_CHANNEL:  # the channel scales are given (they span every row)
        x = x / tl.load(ChannelScale + bh * D + cols)[None, :]
    else:
        scale = tl.maximum(tl.max(tl.max(tl.abs(x), 1), 0), 1e-30) / (INT8_MAX if INT8 else E4M3_MAX)
        x = x / scale
        tl.store(RowScale + pid, scale * extra_scale)
    if INT8:  # round half away from zero; the cast truncates
        x = (x + tl.where(x >= 0, 0.5, -0.5)).to(tl.int8)
    else:
        x = _to_e4m3(x, INTERPRET)
    tl.store(Out + bh * stride_ob + rows[:, None] * stride_on + cols[None, :] * stride_od, x)


def quantize(x: torch.Tensor, rows: int, *, int8: bool = False, smooth: bool = False, per_channel: bool = False,
             transpose: bool = False, extra_scale: float = 1.0) -> tuple[torch.Tensor, torch.Tensor]:
    """``x [..., H, L, D]`` (any strides; 3-D or more) as e4m3, or int8 with ``int8``, ``[n, Lp, D]`` (``[n, D, Lp]``
    if ``transpose``; ``n`` the product of the dims before L, ``Lp`` L rounded up to ``rows``, pad rows zero) and its
    scales: per block of ``rows`` rows ``[n, Lp / rows]`` fp32 (a block's max over 448, or 127 for int8, times
    ``extra_scale``), or with ``per_channel`` (e4m3) per channel ``[n, D]`` (the channel's max over L over 448).
    ``smooth`` subtracts the mean over L first (for k; not with ``per_channel``). Reads ``x`` once (twice with
    ``smooth`` or ``per_channel``) and copies nothing unless its last dim is strided."""
    if per_channel and (smooth or int8):
        raise ValueError("quantize: per_channel is e4m3 without smoothing (v's quantization)")
    *_, heads, length, dim = x.shape
    x4 = x.reshape(-1, heads, length, dim)  # a view for the [B, H, L, D] inputs of SDPA's convention
    if x4.stride(3) != 1:
        x4 = x4.contiguous()
    n, blocks = x4.shape[0] * heads, triton.cdiv(length, rows)
    padded = blocks * rows
    none = x.new_empty(0, dtype=torch.float32)
    # Reductions of bf16 into fp32 accumulate on load: no fp32 copy of x.
    mean = (x4.sum(2, dtype=torch.float32) / length).reshape(n, dim) if smooth else none
    if per_channel:
        amax = torch.linalg.vector_norm(x4, float("inf"), dim=2).reshape(n, dim)
        channel = scales = (amax.float().clamp_min(1e-30) / E4M3_MAX.value).contiguous()
    else:
        channel, scales = none, torch.empty(n, blocks, dtype=torch.float32, device=x.device)
    dtype = torch.int8 if int8 else torch.float8_e4m3fn
    if transpose:
        out = torch.empty(n, dim, padded, dtype=dtype, device=x.device)
        strides = (out.stride(0), 1, padded)
    else:
        out = torch.empty(n, padded, dim, dtype=dtype, device=x.device)
        strides = (out.stride(0), dim, 1)
    _quantize_kernel[(n * blocks,)](
        x4, mean, channel, out, scales, x4.stride(0), x4.stride(1), x4.stride(2), *strides,
        heads, length, blocks, extra_scale, D=dim, BR=rows, SMOOTH=smooth, PER_CHANNEL=per_channel,
        INT8=int8, INTERPRET=_INTERPRET, **({} if _INTERPRET else {"num_warps": 8, "num_stages": 1}))
    return out, scales


@triton.jit(do_not_specialize=["M", "L", "q_blocks", "k_blocks"])
def _attention_kernel(
    Q, QScale, K, KScale, VT, VScale, Out,
    M, L, q_blocks, k_blocks,
    D: tl.constexpr, BM: tl.constexpr, BN: tl.constexpr, EXACT_CVT: tl.constexpr, INTERPRET: tl.constexpr,
):
    # Addresses from block counts times constexprs, not from stride arguments: Triton then knows every row start is
    # 16-byte aligned and moves the tiles with asynchronous copies, pipelined over the key blocks.
    pid = tl.program_id(0).to(tl.int64)
    bh, qb = pid // q_blocks, pid % q_blocks
    q_len, k_len = q_blocks * BM, k_blocks * BN  # the padded lengths of the 8-bit copies
    rows = qb * BM + tl.arange(0, BM)
    d = tl.arange(0, D)
    q = tl.load(Q + bh * q_len * D + rows[:, None] * D + d[None, :])  # int8; pad rows are zero
    q_scale = tl.load(QScale + bh * q_blocks + qb)  # includes 1/√D · log2(e)
    m_i = tl.full([BM], float("-inf"), tl.float32)
    l_i = tl.zeros([BM], tl.float32)
    acc = tl.zeros([BM, D], tl.float32)
    for kb in range(0, k_blocks):
        cols = kb * BN + tl.arange(0, BN)
        k = tl.load(K + bh * k_len * D + cols[:, None] * D + d[None, :])
        k_scale = tl.load(KScale + bh * k_blocks + kb)
        s = _int_to_float(tl.dot(q, tl.trans(k), out_dtype=tl.int32), EXACT_CVT) * (q_scale * k_scale)
        s = tl.where((cols < L)[None, :], s, float("-inf"))
        m_new = tl.maximum(m_i, tl.max(s, 1))  # finite: every block has a real key
        alpha = tl.exp2(m_i - m_new)
        p = tl.exp2(s - m_new[:, None])
        l_i = l_i * alpha + tl.sum(p, 1)
        v = tl.load(VT + bh * D * k_len + d[None, :] * k_len + cols[:, None])  # [BN, D], keys contiguous
        acc = acc * alpha[:, None] + tl.dot(_to_e4m3(p * E4M3_MAX, INTERPRET), v)
        m_i = m_new
    v_scale = tl.load(VScale + bh * D + d) / E4M3_MAX
    out = acc * v_scale[None, :] / l_i[:, None]
    if INTERPRET and Out.dtype.element_ty == tl.bfloat16:  # the interpreter's bf16 cast has the e4m3 cast's fault
        out = _round_mantissa(out, 16)
    tl.store(Out + bh * M * D + rows[:, None] * D + d[None, :], out.to(Out.dtype.element_ty),
             mask=(rows < M)[:, None])


def attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """``softmax(q kᵀ / √D) v`` for ``q [..., M, D]`` over ``k, v [..., L, D]`` (SDPA's convention; the batch dims
    the same, D in :data:`HEAD_DIMS`, any strides), in 8 bits → ``[..., M, D]``, contiguous, in the dtype SDPA's
    would have: autocast's where it is on for q's device (upstream's q/k preparation hands over fp32 q and k, which
    SDPA casts), else q's.

    Memory beyond the output: 8-bit copies of q, k and v (one byte an element, padded to whole blocks) and their
    scales, and k's fp32 mean ``[..., D]``."""
    if not supports(q, k, v):
        raise ValueError(f"8-bit attention: unsupported inputs q {tuple(q.shape)}, "
                         f"k {tuple(k.shape)}, v {tuple(v.shape)}")
    *batch, m, dim = q.shape
    device = q.device.type
    dtype = torch.get_autocast_dtype(device) if torch.is_autocast_enabled(device) else q.dtype
    # Off for the quantization's reductions (k's mean, v's channel maxima): their dtypes are set here, not by
    # autocast's op lists, which may give vector_norm an fp32 copy of v.
    with torch.autocast(device, enabled=False):
        return _attention(q, k, v, dtype).view(*batch, m, dim)


def _attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, dtype: torch.dtype) -> torch.Tensor:
    *_, m, dim = q.shape
    length = k.shape[-2]
    q8, q_scale = quantize(q, QUERY_BLOCK, int8=True, extra_scale=dim ** -0.5 * LOG2E)
    k8, k_scale = quantize(k, KEY_BLOCK, int8=True, smooth=True)
    v8, v_scale = quantize(v, KEY_BLOCK, per_channel=True, transpose=True)
    n, q_blocks, k_blocks = q8.shape[0], q_scale.shape[1], k_scale.shape[1]
    out = torch.empty(n, m, dim, dtype=dtype, device=q.device)
    _attention_kernel[(n * q_blocks,)](
        q8, q_scale, k8, k_scale, v8, v_scale, out, m, length, q_blocks, k_blocks,
        D=dim, BM=QUERY_BLOCK, BN=KEY_BLOCK, EXACT_CVT=SCORE_CONVERSION == "magic", INTERPRET=_INTERPRET,
        **({} if _INTERPRET else {"num_warps": 8, "num_stages": 3}))
    return out
