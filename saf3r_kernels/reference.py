"""PyTorch reference implementation of every built-in kernel kind (the kind table, :mod:`.kinds`, names them).

Each function takes one head group: q, k, v ``[B, Hg, N, D]`` (all heads of the group share the spec), the spec
and the per-input :class:`KernelContext`, and returns ``[B, Hg, N, D]`` in v's dtype. Shared-key kinds gather the
kept keys once and call SDPA on the compact K/V; the per-query kind (dino_topk) computes softmax in fp32.
"""
from __future__ import annotations

import torch

from . import indices, no_autocast
from .attend import attend
from .context import KernelContext
from .specs import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip,
                    Stride)

# Patch queries per chunk in the per-query kind (dino_topk); bounds its score and mask blocks.
QUERY_CHUNK = 1024


def gather_keys(x: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """Select keys/values ``x [B, H, N, D]`` at ``index``: ``[L]`` (shared) or ``[B, H, L]`` (per head)."""
    if index.dim() == 1:
        return x.index_select(2, index)
    return x.gather(2, index.unsqueeze(-1).expand(*index.shape, x.shape[-1]))


def dense(spec: Dense, q, k, v, ctx):
    return attend(q, k, v, ctx.layout.num_tokens)


def skip(spec: Skip, q, k, v, ctx):
    return torch.zeros_like(v)


def shared_keys(spec: Stride | AnchorFrame, q, k, v, ctx: KernelContext):
    index = indices.static_keys_for(spec, ctx, q.device)
    return attend(q, gather_keys(k, index), gather_keys(v, index), ctx.layout.num_tokens)


def qprobe_topk(spec: QProbeTopK, q, k, v, ctx: KernelContext):
    index = indices.qprobe_keys(spec, q, k, ctx)
    return attend(q, gather_keys(k, index), gather_keys(v, index), ctx.layout.num_tokens)


def own_frame(spec: OwnFrame, q, k, v, ctx: KernelContext):
    lay = ctx.layout
    b, h, n, d = q.shape
    s, t, g = lay.num_frames, lay.tokens_per_frame, lay.global_tokens
    frames = slice(0, s * t)
    qf, kf, vf = (x[:, :, frames].reshape(b, h, s, t, d) for x in (q, k, v))
    if g:
        kf = torch.cat([kf, k[:, :, s * t:, None].transpose(2, 3).expand(b, h, s, g, d)], dim=3)
        vf = torch.cat([vf, v[:, :, s * t:, None].transpose(2, 3).expand(b, h, s, g, d)], dim=3)
    out = attend(qf, kf, vf, ctx.layout.num_tokens).reshape(b, h, s * t, d)
    if g:
        out = torch.cat([out, attend(q[:, :, s * t:], k, v, ctx.layout.num_tokens)], dim=2)
    return out


def anchor_attention_map(q, k, layout) -> torch.Tensor:
    """The anchor frame's own attention map ``softmax(q_a k_aᵀ / √D)``, ``[B, H, T, T]`` in fp32 (both
    broadcast_anchor paths apply it)."""
    a0, a1 = layout.frame_range(layout.anchor_frame)
    scores = no_autocast.matmul(q[:, :, a0:a1].float(), k[:, :, a0:a1].float().transpose(-1, -2))
    return (scores * q.shape[-1] ** -0.5).softmax(dim=-1)


def broadcast_anchor(spec: BroadcastAnchor, q, k, v, ctx: KernelContext):
    lay = ctx.layout
    b, h, n, d = q.shape
    s, t = lay.num_frames, lay.tokens_per_frame
    attn = anchor_attention_map(q, k, lay)  # [B, H, T, T]
    out = no_autocast.matmul(attn[:, :, None], v[:, :, :s * t].float().reshape(b, h, s, t, d))
    out = out.reshape(b, h, s * t, d).to(v.dtype)
    if lay.global_tokens:
        out = torch.cat([out, attend(q[:, :, s * t:], k, v, ctx.layout.num_tokens)], dim=2)
    return out


def dino_index(spec: DinoTopK, q, k, ctx: KernelContext) -> torch.Tensor:
    """``[B, S·P, S·topk]`` key positions per patch query, computed once per input and shared by every head.

    ``source="qk"`` takes the first head that asks (its q, k of patch tokens); ``"dino"`` the DINO tap features.
    """
    lay = ctx.layout

    def build():
        if spec.source == "dino":
            if ctx.dino_features is None:
                raise RuntimeError("dino_topk(source='dino'): no DINO features were captured for this input; "
                                   "the adapter's DINO tap did not fire")
            return indices.dino_topk_keys(spec, ctx.dino_features, lay, normalize=True)
        patch = lay.patch_index(q.device).flatten()
        b, _, _, d = q.shape
        qk = torch.stack([x[:, 0, patch].reshape(b, lay.num_frames, lay.num_patches, d) for x in (q, k)])
        return indices.dino_topk_keys(spec, qk, lay, normalize=False)

    return ctx.cached(("dino_index", *spec.index_key), build)


def block_members(key_index: torch.Tensor, layout, block: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Block-wise key sets: ``(members [B, num_blocks, N] bool, block_of_query [S·P])``; a block is one of the
    frame's :meth:`~saf3r_kernels.layout.TokenLayout.patch_groups` of ``block`` patches and its key set is the
    union of its queries' key lists."""
    b, n = key_index.shape[0], layout.num_tokens
    groups = layout.patch_groups(block, key_index.device)
    rows, cols = (groups >= 0).nonzero(as_tuple=True)
    tile = torch.empty(layout.num_frames * layout.num_patches, dtype=torch.long, device=key_index.device)
    tile[groups[rows, cols]] = rows  # block of every patch query
    member = torch.zeros(b, groups.shape[0] * n, dtype=torch.bool, device=key_index.device)
    member.scatter_(1, (tile.view(1, -1, 1) * n + key_index).view(b, -1), True)
    return member.view(b, groups.shape[0], n), tile


def _masked_attention(q_rows, k, v, allowed):
    """Attention of ``q_rows [B, H, m, D]`` over all keys with ``allowed [B, m, N]``, softmax in fp32."""
    d = q_rows.shape[-1]
    scores = no_autocast.matmul(q_rows.float(), k.float().transpose(-1, -2)) * d ** -0.5
    attn = scores.masked_fill(~allowed[:, None], float("-inf")).softmax(dim=-1)
    return no_autocast.matmul(attn, v.float()).to(v.dtype)


def dino_topk(spec: DinoTopK, q, k, v, ctx: KernelContext):
    lay = ctx.layout
    b, h, n, d = q.shape
    key_index = dino_index(spec, q, k, ctx)  # [B, S·P, S·K]
    patch = lay.patch_index(q.device).flatten()
    special = lay.special_index(q.device)
    out = torch.empty_like(v)
    special_keys = torch.arange(0, n, spec.special_stride, device=q.device)
    if special.numel():
        out[:, :, special] = attend(
            q[:, :, special], gather_keys(k, special_keys), gather_keys(v, special_keys), ctx.layout.num_tokens)
    members = block_members(key_index, lay, spec.block) if spec.mode == "block" else None
    for start in range(0, patch.numel(), QUERY_CHUNK):
        rows = patch[start:start + QUERY_CHUNK]
        if members is None:
            allowed = torch.zeros(b, rows.numel(), n, dtype=torch.bool, device=q.device)
            allowed.scatter_(2, key_index[:, start:start + QUERY_CHUNK], True)
        else:
            allowed = members[0][:, members[1][start:start + QUERY_CHUNK]]
        if spec.keep_special:
            allowed[:, :, special] = True
        out[:, :, rows] = _masked_attention(q[:, :, rows], k, v, allowed)
    return out
