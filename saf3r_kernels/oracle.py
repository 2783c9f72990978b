"""An oracle of every built-in kernel kind, written from the kinds' definitions (:mod:`.specs`) alone.

Tests and ``benchmarks/layer_bench.py`` check the kernels against it. It shares no code with the kernels: key sets
come from the definitions here (not :mod:`.indices`), and attention is a plain masked softmax. The one input
taken from a kernel is ``dino_topk``'s per-frame Top-K index (``local_index``): a selection that tests compare
exactly elsewhere, whereas the attention a kind builds over it (blocks, special tokens) is defined here.

``dtype=torch.float64`` gives the oracle. Any other ``dtype`` gives the same-dtype baseline of flash-attention's
2× rule: the same computation with q·kᵀ and p·v in ``dtype`` and the softmax in fp32; a kernel passes when its
error against the oracle is at most twice the baseline's (+ 1e-6).
"""
from __future__ import annotations

import torch

from .layout import TokenLayout
from .specs import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelSpec, OwnFrame, QProbeTopK, Skip,
                    Stride)


def _frame_of(layout: TokenLayout, device) -> torch.Tensor:
    """``[N]`` frame of every token, -1 for global tokens."""
    frame = torch.full((layout.num_tokens,), -1, dtype=torch.long, device=device)
    s, t = layout.num_frames, layout.tokens_per_frame
    frame[:s * t] = torch.arange(s, device=device).repeat_interleave(t)
    return frame


def _patch_slot(layout: TokenLayout, device) -> torch.Tensor:
    """``[N]`` position of every token inside its frame's patch grid, -1 for special and global tokens."""
    s, t, sb, p = layout.num_frames, layout.tokens_per_frame, layout.special_before, layout.num_patches
    pos = torch.arange(layout.num_tokens, device=device)
    slot = pos % t - sb
    return torch.where((pos < s * t) & (slot >= 0) & (slot < p), slot, torch.full_like(slot, -1))


def allowed_keys(spec: KernelSpec, layout: TokenLayout, q: torch.Tensor, k: torch.Tensor, rows: torch.Tensor,
                 local_index: torch.Tensor | None = None) -> torch.Tensor:
    """``[B, H, R, N]`` bool (size-1 dimensions broadcast): which keys each query row in ``rows`` attends.

    Args:
        q, k: ``[B, H, N, D]``; read by ``qprobe_topk`` (its scores) only.
        rows: ``[R]`` query positions.
        local_index: ``dino_topk`` only: ``[B, S·P, S, topk]`` per-frame Top-K patch indices of every patch query.
    """
    n, device = layout.num_tokens, rows.device
    keys = torch.arange(n, device=device)
    frame, slot = _frame_of(layout, device), _patch_slot(layout, device)
    special = slot < 0  # special and global tokens
    anchor = frame == layout.anchor_frame
    if isinstance(spec, Dense):
        return torch.ones(1, 1, rows.numel(), n, dtype=torch.bool, device=device)
    if isinstance(spec, Stride):
        kept = (keys >= spec.offset) & ((keys - spec.offset) % spec.stride == 0)
        kept |= (special & spec.keep_special) | (anchor & spec.keep_anchor)
        return kept.expand(1, 1, rows.numel(), n)
    if isinstance(spec, AnchorFrame):
        kept = anchor | (special & spec.keep_special)
        return kept.expand(1, 1, rows.numel(), n)
    if isinstance(spec, QProbeTopK):
        forced = (special & spec.keep_special) | (anchor & spec.keep_anchor)
        # q̄·k in fp32 (the kind's definition; fp64 would swap near-tied keys at the cut against fp32 kernels)
        scores = (k.float() @ q.float().mean(dim=2).unsqueeze(-1)).squeeze(-1)  # [B, H, N]
        scores = scores.masked_fill(forced, float("-inf"))
        num = min(spec.num_selected(layout), n - int(forced.sum()))
        kept = forced.expand_as(scores).clone()
        kept.scatter_(-1, scores.topk(num, dim=-1).indices, True)
        return kept[:, :, None].expand(-1, -1, rows.numel(), -1)
    if isinstance(spec, OwnFrame):
        qf = frame[rows]
        kept = (qf[:, None] == frame[None, :]) | (frame[None, :] < 0) | (qf[:, None] < 0)
        return kept[None, None]
    if isinstance(spec, DinoTopK):
        if local_index is None:
            raise ValueError("oracle: dino_topk needs the per-frame Top-K index (local_index)")
        s, p = layout.num_frames, layout.num_patches
        b = local_index.shape[0]
        kept = torch.zeros(b, rows.numel(), n, dtype=torch.bool, device=device)
        frame_patch0 = torch.arange(s, device=device) * layout.tokens_per_frame + layout.special_before
        groups = layout.patch_groups(min(spec.block, p), device)
        for i, row in enumerate(rows.tolist()):
            if slot[row] < 0:  # special-token query: every special_stride-th key
                kept[:, i] = keys % spec.special_stride == 0
                continue
            query = int(frame[row]) * p + int(slot[row])  # patch-query number, frame-major
            if spec.mode == "token":
                members = torch.tensor([query], device=device)
            else:  # the query's group of `block` patches (TokenLayout.patch_groups)
                members = groups[(groups == query).any(dim=1)].flatten()
                members = members[members >= 0]
            positions = local_index[:, members].long() + frame_patch0.view(1, 1, s, 1)  # [B, m, S, K]
            kept[:, i].scatter_(1, positions.flatten(1), True)
            if spec.keep_special:
                kept[:, i] |= special
        return kept[:, None]
    raise TypeError(f"oracle: no definition for kernel kind {spec.kind!r}")


def _matmul(a: torch.Tensor, b: torch.Tensor, dtype: torch.dtype) -> torch.Tensor:
    return a.to(dtype) @ b.to(dtype)


def attention(spec: KernelSpec, layout: TokenLayout, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor,
              rows: torch.Tensor | None = None, local_index: torch.Tensor | None = None,
              dtype: torch.dtype = torch.float64) -> torch.Tensor:
    """``[B, H, R, D]`` output of the query rows ``rows`` (default: all) of ``spec`` on ``q, k, v [B, H, N, D]``,
    in float64 (the oracle) or as the ``dtype`` baseline (see the module docstring); returned in ``dtype``."""
    rows = torch.arange(layout.num_tokens, device=q.device) if rows is None else rows
    if isinstance(spec, Skip):
        return torch.zeros(*q.shape[:2], rows.numel(), q.shape[-1], dtype=dtype, device=q.device)
    if isinstance(spec, BroadcastAnchor):
        return _broadcast_anchor(layout, q, k, v, rows, dtype)
    return masked_attention(q[:, :, rows], k, v, allowed_keys(spec, layout, q, k, rows, local_index), dtype)


def masked_attention(q_rows: torch.Tensor, k: torch.Tensor, v: torch.Tensor, allowed: torch.Tensor,
                     dtype: torch.dtype = torch.float64) -> torch.Tensor:
    """Softmax attention of ``q_rows [B, H, R, D]`` over the keys ``allowed [B, H, R, N]`` (size-1 dimensions
    broadcast), in float64 or as the ``dtype`` baseline (q·kᵀ and p·v in ``dtype``, softmax in fp32)."""
    wide = torch.float64 if dtype == torch.float64 else torch.float32
    scores = _matmul(q_rows, k.transpose(-1, -2), dtype).to(wide) * q_rows.shape[-1] ** -0.5
    p = scores.masked_fill(~allowed, float("-inf")).softmax(dim=-1)
    return _matmul(p, v, dtype)


def _broadcast_anchor(layout, q, k, v, rows, dtype):
    """O_f = A·V_f with A = softmax(q_a k_aᵀ) of the anchor frame; frame rows only, global rows attend all keys."""
    wide = torch.float64 if dtype == torch.float64 else torch.float32
    d, t = q.shape[-1], layout.tokens_per_frame
    a0, a1 = layout.frame_range(layout.anchor_frame)
    attn = (_matmul(q[:, :, a0:a1], k[:, :, a0:a1].transpose(-1, -2), dtype).to(wide) * d ** -0.5).softmax(-1)
    out = torch.empty(*q.shape[:2], rows.numel(), d, dtype=dtype, device=q.device)
    frame = _frame_of(layout, q.device)[rows]
    for i, row in enumerate(rows.tolist()):
        if frame[i] < 0:
            scores = _matmul(q[:, :, row:row + 1], k.transpose(-1, -2), dtype).to(wide) * d ** -0.5
            out[:, :, i] = _matmul(scores.softmax(-1), v, dtype)[:, :, 0]
        else:
            start = int(frame[i]) * t
            out[:, :, i] = _matmul(attn[:, :, row - start:row - start + 1], v[:, :, start:start + t], dtype)[:, :, 0]
    return out


def relative_error(out: torch.Tensor, oracle: torch.Tensor) -> float:
    """‖out − oracle‖ / ‖oracle‖ in float64 (0 when both are 0, as for ``skip``)."""
    ref = oracle.double()
    num = (out.double() - ref).norm()
    return (num / ref.norm()).item() if ref.norm() > 0 else num.item()
