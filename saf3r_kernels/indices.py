"""Key selection shared by the reference and fast kernels: static key sets, q-probe scores, per-frame Top-K."""
from __future__ import annotations

import torch

from . import no_autocast
from .layout import TokenLayout
from .pinned import to_device
from .specs import AnchorFrame, DinoTopK, QProbeTopK, Stride

# Bytes of similarity scores one Top-K chunk may hold; bounds memory at O(chunk + N·S·K) instead of O(N²).
TOPK_CHUNK_BYTES = 1 << 28
QPROBE_CHUNK = 1 << 16
"""Keys per fp32 scoring chunk of q-probe (bounds the fp32 copy of k)."""

# The key sets below depend on the layout only: callers cache them per input (KernelContext.keys). They are built
# on the CPU and moved without waiting for the device (pinned.to_device): torch.unique on a CUDA tensor is a
# host-device sync, which in a forward's later layers would cut the host's lead over the GPU.


def extra_keys(layout: TokenLayout, keep_special: bool, keep_anchor: bool, device=None) -> torch.Tensor:
    """Sorted, unique positions of the kept special tokens and / or anchor frame, on ``device`` (None: the CPU)."""
    parts = [torch.empty(0, dtype=torch.long)]
    if keep_special:
        parts.append(layout.special_index())
    if keep_anchor:
        parts.append(layout.anchor_index())
    return to_device(torch.unique(torch.cat(parts)), device)


def static_keys(spec: Stride | AnchorFrame, layout: TokenLayout, device) -> torch.Tensor:
    """Sorted, unique key positions ``[L]`` of a kind whose key set depends on the layout only."""
    if isinstance(spec, Stride):
        own = torch.arange(spec.offset, layout.num_tokens, spec.stride)
        extra = extra_keys(layout, spec.keep_special, spec.keep_anchor)
    elif isinstance(spec, AnchorFrame):
        own = layout.anchor_index()
        extra = extra_keys(layout, spec.keep_special, False)
    else:
        raise TypeError(f"static_keys: {spec.kind} has no static key set")
    return to_device(torch.unique(torch.cat([own, extra])), device)  # sorted


def static_keys_for(spec: Stride | AnchorFrame, ctx, device) -> torch.Tensor:
    """:func:`static_keys` of ``ctx``'s layout, built once per input (``ctx``: the :class:`KernelContext`)."""
    return ctx.keys(("static_keys", spec), lambda: static_keys(spec, ctx.layout, device))


def extra_keys_for(spec: QProbeTopK, ctx, device) -> torch.Tensor:
    """:func:`extra_keys` of a q-probe spec on ``ctx``'s layout, built once per input."""
    return ctx.keys(("extra_keys", spec.keep_special, spec.keep_anchor),
                    lambda: extra_keys(ctx.layout, spec.keep_special, spec.keep_anchor, device))


def qprobe_scores(q: torch.Tensor, k: torch.Tensor) -> torch.Tensor:
    """``[B, H, N]`` key scores q̄·k with q̄ the mean query of each head: exactly the column mean of QKᵀ (fp32,
    also under the caller's autocast), in key chunks so no fp32 copy of q or k is made."""
    q_mean = q.mean(dim=2, dtype=torch.float32).unsqueeze(-1)  # [B, H, D, 1]
    scores = torch.empty(k.shape[:3], dtype=torch.float32, device=k.device)
    for start in range(0, k.shape[2], QPROBE_CHUNK):
        chunk = k[:, :, start:start + QPROBE_CHUNK]
        scores[:, :, start:start + chunk.shape[2]] = no_autocast.matmul(chunk.float(), q_mean).squeeze(-1)
    return scores


def qprobe_keys(spec: QProbeTopK, q: torch.Tensor, k: torch.Tensor, ctx) -> torch.Tensor:
    """``[B, H, L]`` kept key positions per head: the top q̄·k keys plus the kept special / anchor tokens
    (:func:`extra_keys_for` of the input's :class:`KernelContext` ``ctx``).

    Extra tokens are forced in by an infinite score, so every head keeps the same number L of distinct keys.
    """
    layout = ctx.layout
    scores = qprobe_scores(q, k)
    extra = extra_keys_for(spec, ctx, q.device)
    if extra.numel():
        scores[..., extra] = float("inf")
    num_keys = min(layout.num_tokens, spec.num_selected(layout) + extra.numel())
    return scores.topk(num_keys, dim=-1, sorted=False).indices.sort(dim=-1).values  # sorted: contiguous gathers


def per_frame_topk(queries: torch.Tensor, keys: torch.Tensor, topk: int,
                   chunk_bytes: int = TOPK_CHUNK_BYTES, dtype: torch.dtype = torch.long) -> torch.Tensor:
    """For every query token and every frame, the ``topk`` most similar key tokens of that frame.

    Args:
        queries: ``[B, Nq, C]`` query features.
        keys: ``[B, S, P, C]`` key features per frame.
    Returns:
        ``[B, Nq, S, topk]`` patch indices (0..P-1) inside each frame, by decreasing similarity (dot product in
        the features' dtype, also under the caller's autocast), in ``dtype``.
    Computed in query chunks, so memory is O(chunk_bytes + Nq·S·topk).
    """
    b, nq, c = queries.shape
    _, s, p, _ = keys.shape
    topk = min(topk, p)
    keys_flat = keys.reshape(b, s * p, c).transpose(1, 2)  # [B, C, S·P]
    rows = max(1, chunk_bytes // max(1, b * s * p * 4))
    out = torch.empty(b, nq, s, topk, dtype=dtype, device=queries.device)
    for start in range(0, nq, rows):
        sim = no_autocast.matmul(queries[:, start:start + rows], keys_flat).view(b, -1, s, p)
        out[:, start:start + rows] = sim.topk(topk, dim=-1).indices
    return out


def dino_topk_keys(spec: DinoTopK, features: torch.Tensor, layout: TokenLayout, normalize: bool) -> torch.Tensor:
    """``[B, S·P, S·topk]`` sequence positions each patch query attends (its per-frame Top-K in every frame).

    ``features``: ``[B, S, P, C]`` per-patch features (DINO features with ``normalize=True`` → cosine similarity;
    or one head's q and k stacked as ``[2, B, S, P, D]`` with ``normalize=False`` for the q·k source).
    """
    if normalize:
        feats = torch.nn.functional.normalize(features.float(), dim=-1)
        queries, keys = feats, feats
    else:
        queries, keys = features[0].float(), features[1].float()
    b, s, p, c = keys.shape
    if (s, p) != (layout.num_frames, layout.num_patches):
        raise ValueError(f"dino_topk: features cover {s} frames × {p} patches, the layout has "
                         f"{layout.num_frames} × {layout.num_patches}")
    local = per_frame_topk(queries.reshape(b, s * p, c), keys, spec.topk)  # [B, S·P, S, K]
    frame_offset = layout.patch_index(features.device)[:, 0].view(1, 1, s, 1)
    return (local + frame_offset).flatten(2)
