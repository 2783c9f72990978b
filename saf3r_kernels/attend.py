"""The SDPA call every sparse kernel makes on its kept keys, with the backend choice ``$SAF3R_SPARSE_SDPA``.

Why a choice: a patched layer calls SDPA at many shapes (one per kept-key count and head-run width), and PyTorch's
cuDNN backend, its first choice on Hopper, builds an execution plan on the host for every new shape, which a new
process pays again at every new S (BENCHMARKS.md, cold start); the flash and memory-efficient backends plan nothing
per shape but run the kept keys slower. So the default takes flash for a small forward, where the plans cost more
than flash's slower forward, and torch's choice above (:data:`SMALL_FORWARD_TOKENS`). One call per head keeps cuDNN
and leaves it the kept-key counts alone to plan, not each times every run width. ``8bit`` is issue 9's 8-bit lever:
saf3r's INT8/FP8 attention kernel (:mod:`.triton_8bit`) on the kept keys. An all-dense layer plan
(``dispatch.run_layer``) and the model's own frame attention never come here: they keep torch's default.

The choice is saf3r's alone: a model whose attention pins SDPA backends (π³'s ``FlashAttentionRope`` allows flash
alone for bf16) pins them for its dense path, not for the kernels' calls on their kept keys, which run with every
backend allowed again where torch's choice is taken (``torch``, ``per_head``, ``default`` above the threshold,
``8bit``'s fallback).
"""
from __future__ import annotations

import contextlib

import torch
import torch.nn.functional as F

from . import choices

SPARSE_SDPA_CHOICES = choices.VALUES[choices.SPARSE_SDPA]
"""``default``: ``flash`` for a forward of at most :data:`SMALL_FORWARD_TOKENS` tokens in its global sequence,
``torch`` above (and where the caller gives no token count). ``torch``: torch picks the backend among all of them
(cuDNN first on Hopper), whatever backends an enclosing ``sdpa_kernel`` allows. ``flash``: flash, then
memory-efficient, then math (the last two where flash does not take the inputs, e.g. fp32 or a head dim over 256).
``per_head``: torch's choice, one call per head (each head's math is the same as in one call; one head's output
more is alive), on views laid out for ``TORCH_CUDNN_SDPA_AVOID_RECOMPILE=1`` (:func:`one_head`). ``8bit``: q·kᵀ in
INT8, p·v in FP8, softmax and accumulation in fp32 (:func:`triton_8bit.attention`) where it runs (CUDA; a head dim
of 32, 64, 128 or 256), else ``torch``; opt-in: on an H200 it runs at 0.85× of cuDNN at the kept-key shapes of 500
frames, with 17–25× bf16's error (docs/design.md)."""

SMALL_FORWARD_TOKENS = 200_000
"""The largest global sequence (frames × tokens per frame) whose kept keys ``default`` runs on flash.

Measured on an H100 (BENCHMARKS.md, runs 35–36; VGGT, π³, DA3-Giant, a new process after the two-frame warm-up):
cuDNN's plans cost the first forward at a new frame count about 2 s of host time, of which the GPU's queue hides
less the shorter the forward; a warm forward on flash is 8–17 % slower. At 150 frames (146k–191k tokens)
flash's first forward was 0.93–1.33 s shorter; at 220 frames (214k–281k) the two were within 0.16 s of each other;
at 300 frames (292k–383k) cuDNN's was 0.37–0.58 s shorter, at 500 frames about 2 s. So below about 200 frames of
~1000 tokens flash, above it torch's choice (the faster warm forward)."""


def sparse_sdpa_choice() -> str:
    """``$SAF3R_SPARSE_SDPA``, else ``default``."""
    return choices.read(choices.SPARSE_SDPA)


def backend_choice(sequence_tokens: int | None = None) -> str:
    """What a kept-key call runs on for a forward of ``sequence_tokens`` tokens in its global sequence (None:
    unknown): :func:`sparse_sdpa_choice`, ``default`` resolved to ``flash`` or ``torch``."""
    choice = sparse_sdpa_choice()
    if choice != "default":
        return choice
    small = sequence_tokens is not None and sequence_tokens <= SMALL_FORWARD_TOKENS
    return "flash" if small else "torch"


def short_warmup_choice(choice: str | None = None) -> str:
    """The choice a warm-up forward on fewer frames than the scene runs its kept keys with, for a scene run with
    ``choice`` (default :func:`sparse_sdpa_choice`): ``flash`` where ``choice`` may plan cuDNN per shape
    (``default``, ``torch``, ``per_head``), else ``choice`` (``flash``; ``8bit``, whose kernel the warm-up loads).

    Why: a short warm-up's kept-key shapes are its own frame count's, which the scene never calls, so cuDNN's plans
    for them are wasted host time (1.5–1.8 s of a two-frame warm-up on an H100, BENCHMARKS.md run 35), while the
    scene's forward pays its own plans either way (its first forward the same after either warm-up, run 35)."""
    choice = choice or sparse_sdpa_choice()
    return "flash" if choice in ("default", "torch", "per_head") else choice


def attend(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, sequence_tokens: int | None = None) -> torch.Tensor:
    """``softmax(q kᵀ / √D) v`` for ``q [..., M, D]`` over ``k, v [..., L, D]`` (SDPA's calling convention), under
    :func:`backend_choice`'s backends for a forward of ``sequence_tokens`` tokens in its global sequence (the
    kernels pass their layout's ``num_tokens``; None: torch's choice under ``default``)."""
    choice = backend_choice(sequence_tokens)
    if choice == "8bit":
        from . import triton_8bit  # imports Triton: only when chosen

        if triton_8bit.runs_on(q) and triton_8bit.supports(q, k, v):
            return triton_8bit.attention(q, k, v)
    if choice == "flash":
        from torch.nn.attention import SDPBackend, sdpa_kernel

        with sdpa_kernel([SDPBackend.FLASH_ATTENTION, SDPBackend.EFFICIENT_ATTENTION, SDPBackend.MATH]):
            return F.scaled_dot_product_attention(q, k, v)
    with every_backend():
        if choice == "per_head" and q.dim() >= 3 and q.shape[-3] > 1:
            return _per_head(q, k, v)
        return F.scaled_dot_product_attention(q, k, v)


def every_backend() -> contextlib.AbstractContextManager:
    """A context in which SDPA may pick any of torch's backends again (flash, memory-efficient, math, cuDNN), the
    state outside it restored on exit; a no-op where all of them are on already (the common case, no flag set).

    Why: π³'s attention allows flash alone for bf16, and flash runs the kept keys' shapes at about 0.79× cuDNN's
    rate (BENCHMARKS.md: VGGT's global attention at 500 frames, 14.61 s on flash against 11.49 s on cuDNN)."""
    cuda = torch.backends.cuda
    if cuda.flash_sdp_enabled() and cuda.mem_efficient_sdp_enabled() and cuda.math_sdp_enabled() \
            and cuda.cudnn_sdp_enabled():
        return contextlib.nullcontext()
    from torch.nn.attention import SDPBackend, sdpa_kernel

    return sdpa_kernel([SDPBackend.FLASH_ATTENTION, SDPBackend.EFFICIENT_ATTENTION, SDPBackend.MATH,
                        SDPBackend.CUDNN_ATTENTION])


def _per_head(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    # The first head's call gives the output dtype (autocast may cast); the others write into their slice.
    first = F.scaled_dot_product_attention(*(one_head(x, 0) for x in (q, k, v)))
    out = first.new_empty(*first.shape[:-3], q.shape[-3], *first.shape[-2:])
    out[..., :1, :, :] = first
    del first
    for h in range(1, q.shape[-3]):
        out[..., h:h + 1, :, :] = F.scaled_dot_product_attention(*(one_head(x, h) for x in (q, k, v)))
    return out


def one_head(x: torch.Tensor, h: int) -> torch.Tensor:
    """Head ``h`` of ``x [..., H, L, D]`` as a ``[..., 1, L, D]`` view of the same memory, its head stride set to D
    where its ``(L, D)`` rows are contiguous.

    Why: with one head, such a view is BSHD in memory with a stride that depends on D alone, which is what torch's
    opt-in ``TORCH_CUDNN_SDPA_AVOID_RECOMPILE=1`` needs to key cuDNN's plans on sequence lengths rounded up to powers
    of two (the slice's own head stride, L·D, would put the exact length back in the key). The stride of a size-one
    dim addresses nothing, so the values and every backend's result are the same."""
    head = x[..., h:h + 1, :, :]
    length, dim = head.shape[-2:]
    if head.stride(-1) == 1 and (head.stride(-2) == dim or length == 1):
        head = head.as_strided(head.shape, (*head.stride()[:-3], dim, dim, 1))
    return head
