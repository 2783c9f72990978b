"""Fast implementations of the kernel kinds, put into the kind table (:mod:`.kinds`) when this module is imported.

``dispatch`` imports it on the first CUDA call. Same calling convention and semantics as ``reference.py``: one
head group ``q, k, v [B, Hg, N, D]`` (every head of the group shares the spec) → ``[B, Hg, N, D]`` in v's dtype.

- Shared-key kinds (``stride``, ``anchor_frame``, ``qprobe_topk``): the kept keys are gathered once for the whole
  group (or taken as a strided/sliced view when they are one) and every head runs in one dense SDPA (flash) call on
  the compact K/V. Static key sets are cached per input (``KernelContext.keys``) and q-probe is the reference's
  (scores of all heads of the group in one chunked fp32 pass, see :mod:`saf3r_kernels.indices`).
- ``own_frame``: a reshape of the frames onto the SDPA batch dimension (no N×N mask).
- ``broadcast_anchor``: the anchor's T×T attention map, then one batched matmul over all frames.
- ``dino_topk`` (Triton, :mod:`saf3r_kernels.triton_dino`): token mode gives each patch query its own per-frame
  Top-K keys straight from the per-input index; block mode shares a block's key union; special-token queries run one
  SDPA pass. Registered only when Triton imports; without it the reference runs.

Everything but ``dino_topk`` is plain PyTorch and runs on any device (tests call these functions on CPU tensors).
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

from . import choices, indices
from .attend import attend
from .context import KernelContext
from .kinds import register_fast
from .layout import TokenLayout
from . import reference
from .specs import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip, Stride)

try:
    from . import triton_dino
except ImportError:  # no Triton: dino_topk keeps its reference implementation
    triton_dino = None

UNION_CHUNK_BYTES = 1 << 29
"""Bytes of the membership table one union-building chunk may hold."""


# ---- shared-key kinds ------------------------------------------------------------------------------------------
def _key_view(spec: Stride | AnchorFrame, layout: TokenLayout) -> slice | None:
    """The kept keys as one slice of the sequence when they are one (no gather needed), else None."""
    if isinstance(spec, AnchorFrame) and not spec.keep_special:
        return slice(*layout.frame_range(layout.anchor_frame))
    if isinstance(spec, Stride) and not spec.keep_special and not spec.keep_anchor:
        return slice(spec.offset, None, spec.stride)
    return None


def shared_keys(spec: Stride | AnchorFrame, q, k, v, ctx: KernelContext):
    view = _key_view(spec, ctx.layout)
    if view is not None:
        return attend(q, k[:, :, view], v[:, :, view], ctx.layout.num_tokens)
    index = indices.static_keys_for(spec, ctx, q.device)
    return attend(q, k.index_select(2, index), v.index_select(2, index), ctx.layout.num_tokens)


# ---- frame-structured kinds -----------------------------------------------------------------------------------
def _frames(x: torch.Tensor, layout: TokenLayout) -> torch.Tensor:
    """``[B, H, N, D]`` → ``[B·S, H, T, D]`` frame tokens (a view when B == 1)."""
    b, h, _, d = x.shape
    s, t = layout.num_frames, layout.tokens_per_frame
    return x[:, :, :s * t].unflatten(2, (s, t)).transpose(1, 2).flatten(0, 1)


def _unframes(x: torch.Tensor, batch: int) -> torch.Tensor:
    """Inverse of :func:`_frames`: ``[B·S, H, T, D]`` → ``[B, H, S·T, D]``."""
    _, h, t, d = x.shape
    return x.unflatten(0, (batch, -1)).transpose(1, 2).reshape(batch, h, -1, d)


def own_frame(spec: OwnFrame, q, k, v, ctx: KernelContext):
    lay = ctx.layout
    b = q.shape[0]
    s, t, g = lay.num_frames, lay.tokens_per_frame, lay.global_tokens
    qf, kf, vf = (_frames(x, lay) for x in (q, k, v))
    if g:  # every frame also attends the global tokens
        kf, vf = (torch.cat([xf, x[:, :, s * t:].repeat_interleave(s, dim=0)], dim=2) for xf, x in ((kf, k), (vf, v)))
    out = _unframes(attend(qf, kf, vf, ctx.layout.num_tokens), b)
    if g:
        out = torch.cat([out, attend(q[:, :, s * t:], k, v, ctx.layout.num_tokens)], dim=2)
    return out


def broadcast_anchor(spec: BroadcastAnchor, q, k, v, ctx: KernelContext):
    lay = ctx.layout
    b, h, _, d = q.shape
    s, t = lay.num_frames, lay.tokens_per_frame
    attn = reference.anchor_attention_map(q, k, lay).to(v.dtype).flatten(0, 1)  # [B·H, T, T]
    # One [T, T] × [T, S·D] product per head: the frames side by side as columns.
    v_cols = v[:, :, :s * t].reshape(b * h, s, t, d).transpose(1, 2).reshape(b * h, t, s * d)
    out = torch.bmm(attn, v_cols).view(b * h, t, s, d).transpose(1, 2).reshape(b, h, s * t, d)
    if lay.global_tokens:
        out = torch.cat([out, attend(q[:, :, s * t:], k, v, ctx.layout.num_tokens)], dim=2)
    return out


# ---- dino_topk ---------------------------------------------------------------------------------------------------
def _query_tiles(layout: TokenLayout, device: torch.device, tile: int | None = None) -> torch.Tensor:
    """int32 :meth:`TokenLayout.patch_groups` of ``tile`` patch queries (default :data:`triton_dino.QUERY_TILE`),
    for the token-mode kernel."""
    return layout.patch_groups(tile or triton_dino.QUERY_TILE, device).to(torch.int32)


def _block_tiles(block: int) -> tuple[int, int]:
    """Tile height (a power of two in 16..128) and pieces per block for the block-wise mode."""
    tile = min(128, max(16, 1 << (block - 1).bit_length()))
    return tile, -(-block // tile)


def union_lists(local_index: torch.Tensor, members: torch.Tensor, layout: TokenLayout):
    """Per list (a block of patch queries) the union of its members' key lists, in CSR form.

    Args:
        local_index: ``[B, S·P, S, K]`` per-frame Top-K patch indices of every patch query.
        members: ``[G, M]`` patch ids of each list's queries (-1 = padding).
    Returns:
        ``(start [B, G] int64, stop [B, G] int64, keys [nnz] int32)``: list g of batch b is
        ``keys[start[b, g]:stop[b, g]]`` (sequence positions, ascending).
    Built on the device in chunks of lists: the membership table of a chunk is ``[chunk, S·P]``.
    """
    b = local_index.shape[0]
    s, p = layout.num_frames, layout.num_patches
    g, m = members.shape
    device = local_index.device
    patch_pos = layout.patch_index(device).flatten().to(torch.int32)
    frame_offset = (torch.arange(s, device=device) * p).view(1, 1, s, 1)
    valid = members >= 0
    weight = valid.long()  # [G, M]: padding members add nothing
    per_chunk = max(1, min(UNION_CHUNK_BYTES // (s * p * 8), UNION_CHUNK_BYTES // (m * local_index[0, 0].numel() * 8)))
    counts, keys = [], []
    for batch in range(b):
        for start in range(0, g, per_chunk):
            chunk = members[start:start + per_chunk]
            rows = chunk.shape[0]
            key_ids = (local_index[batch, chunk.clamp(min=0)].long() + frame_offset).view(rows, -1)  # [rows, M·S·K]
            table = torch.zeros(rows, s * p, dtype=torch.long, device=device)
            table.scatter_add_(1, key_ids, weight[start:start + rows, :, None].expand(
                rows, m, key_ids.shape[1] // m).reshape(rows, -1))
            list_id, key = table.nonzero(as_tuple=True)
            counts.append(torch.bincount(list_id, minlength=rows))
            keys.append(patch_pos[key])
    count = torch.cat(counts)
    stop = count.cumsum(0).view(b, g)
    return stop - count.view(b, g), stop, torch.cat(keys)


FUSED_TOPK_MAX = 16
"""Largest per-frame K the fused Triton index kernel takes: it unrolls K selection rounds, so a larger K is a large
compile; above it the index is chunked matmuls + ``torch.topk`` (:func:`indices.per_frame_topk`)."""


def dino_local_index(spec: DinoTopK, q, k, ctx: KernelContext) -> torch.Tensor:
    """``[B, S·P, S, topk]`` per-frame Top-K patch indices (int16 where P < 2**15) of every patch query, computed
    once per input and shared by every head; same selection as :func:`reference.dino_index` (up to ties and the
    inputs' precision: DINO features are normalized in fp32, then compared in q's dtype; the fused kernel ties
    similarities equal in their 16 highest mantissa bits, :func:`triton_dino.per_frame_topk`)."""
    lay = ctx.layout
    s, p = lay.num_frames, lay.num_patches

    def build():
        if spec.source == "dino":
            if ctx.dino_features is None:
                raise RuntimeError("dino_topk(source='dino'): no DINO features were captured for this input; "
                                   "the adapter's DINO tap did not fire")
            if tuple(ctx.dino_features.shape[1:3]) != (s, p):
                raise ValueError(f"dino_topk: features cover {ctx.dino_features.shape[1]} frames × "
                                 f"{ctx.dino_features.shape[2]} patches, the layout has {s} × {p}")
            feats = F.normalize(ctx.dino_features.float(), dim=-1).to(q.dtype).flatten(1, 2)
            rows, keys, frame_len, skip = feats, feats, p, 0
        else:
            rows, keys, frame_len, skip = q[:, 0], k[:, 0], lay.tokens_per_frame, lay.special_before
        if spec.topk <= FUSED_TOPK_MAX:  # the padded rows are cached (and parked): the kernels see one layout
            return triton_dino.per_frame_topk_rows(rows, s, p, frame_len, skip, spec.topk, keys=keys)
        patch = torch.arange(s * p, device=q.device)
        patch = patch // p * frame_len + skip + patch % p
        dtype = torch.int16 if p < 2 ** 15 else torch.int32
        return indices.per_frame_topk(rows[:, patch], keys[:, patch].unflatten(1, (s, p)), spec.topk,
                                      dtype=dtype).flatten(2)

    rows = ctx.cached(("fast_dino_index", *spec.index_key), build)
    return triton_dino.index_view(rows, s, min(spec.topk, p))  # only reached with Triton (dino_topk's fast path)


def dino_lists(spec: DinoTopK, q, k, ctx: KernelContext):
    """Block mode's tiles and their key lists for :func:`triton_dino.tile_attention`, cached per input:
    ``(tile_rows [T, BM] int32, list_start [B, T], list_stop [B, T], keys)``."""
    lay = ctx.layout

    def build():
        local_index = dino_local_index(spec, q, k, ctx)
        block = min(spec.block, lay.num_patches)  # a block never spans frames
        members = lay.patch_groups(block, q.device)  # built once: the lists are cached per input
        height, pieces = _block_tiles(block)
        tiles = torch.nn.functional.pad(members, (0, height * pieces - block), value=-1).view(-1, height)
        tile_list = torch.arange(members.shape[0], device=q.device).repeat_interleave(pieces)
        start, stop, keys = union_lists(local_index, members, lay)
        patch_pos = lay.patch_index(q.device).flatten()
        tile_rows = torch.where(tiles >= 0, patch_pos[tiles.clamp(min=0)], -1).to(torch.int32).contiguous()
        return tile_rows, start[:, tile_list].contiguous(), stop[:, tile_list].contiguous(), keys

    return ctx.cached(("fast_dino_lists", *spec.index_key, spec.block), build)


TOKEN_SCHEDULE_TILES = {"block_diagonal": 16, "shared_keys": 16, "shared_keys_64": 64}
"""The token-mode kernel's schedules (:func:`triton_dino.query_attention`) and the query tile each runs: the same
attention, equal up to the order of summation. ``shared_keys_64`` is ``shared_keys`` on 8×8 tiles: more queries
share each distinct key it loads, for more masked columns per dot."""
TOKEN_SCHEDULES = choices.VALUES[choices.DINO_SCHEDULE]


def token_schedule() -> str:
    """``$SAF3R_DINO_SCHEDULE``, else ``block_diagonal``, the fastest on an H100 (BENCHMARKS.md, run 13).
    ``shared_keys`` and ``shared_keys_64`` (sort and deduplicate a tile's keys per step) ran 11–57× slower there on
    random and planted q/k; they are kept for measuring against it."""
    return choices.read(choices.DINO_SCHEDULE)


UNION_TILES = (16,)
"""Block sizes (after clamping to a frame) that block mode runs as :func:`triton_dino.query_attention`'s ``union``
schedule: each block is one query tile (4×4 patches), whose distinct keys it finds per frame from the index, so no
union lists are built or stored. Other sizes build the lists (:func:`dino_lists`) for
:func:`triton_dino.tile_attention`. Not 64: on an H100 (BENCHMARKS.md, runs 13 and 15) the lists kernel ran 8×8
blocks 2.2–3.6× faster than ``union`` (per head, 300 / 500 frames: 22.5 / 66.8 ms against 53.2 / 148.3 on
random q/k, 10.6 / 30.7 against 38.4 / 107.5 on planted), for lists of 0.6–3.5 GB per input built in 0.05–0.2 s."""


BLOCK_KERNELS = choices.VALUES[choices.DINO_BLOCK_KERNEL]
"""``$SAF3R_DINO_BLOCK_KERNEL``: ``auto`` (a block of :data:`UNION_TILES` runs ``union``, any other ``lists``), or one
of the two kernels for every block size. Both compute the same attention (up to the order of summation); the
choice is kept for measuring one against the other."""


def block_kernel(spec: DinoTopK, layout: TokenLayout) -> str:
    """Which kernel block-mode ``spec`` runs on at ``layout``: ``"union"`` or ``"lists"``, by
    ``$SAF3R_DINO_BLOCK_KERNEL`` (:data:`BLOCK_KERNELS`; default ``auto``)."""
    choice = choices.read(choices.DINO_BLOCK_KERNEL)
    if choice != "auto":
        return choice
    return "union" if min(spec.block, layout.num_patches) in UNION_TILES else "lists"


def dino_topk(spec: DinoTopK, q, k, v, ctx: KernelContext):
    """Token mode: :func:`triton_dino.query_attention` straight from the per-frame index (exact per query, no
    memory beyond the index). Block mode: the same kernel's ``union`` schedule or
    :func:`triton_dino.tile_attention` over each block's union list, as :func:`block_kernel` says."""
    lay = ctx.layout
    out = torch.empty_like(v)
    special = ctx.keys("special", lambda: lay.special_index(q.device))
    if special.numel():
        keys = slice(None, None, spec.special_stride)
        out.index_copy_(2, special, attend(q.index_select(2, special), k[:, :, keys], v[:, :, keys],
                                           ctx.layout.num_tokens))
    extra = special.to(torch.int32) if spec.keep_special else special.new_empty(0, dtype=torch.int32)
    if spec.mode == "token":
        index = dino_local_index(spec, q, k, ctx)
        schedule = token_schedule()
        tile = TOKEN_SCHEDULE_TILES[schedule]
        tiles = ctx.keys(("query_tiles", tile), lambda: _query_tiles(lay, q.device, tile))
        triton_dino.query_attention(q, k, v, out, tiles, index, lay.num_patches, lay.tokens_per_frame,
                                    lay.special_before, extra, shared_keys=schedule != "block_diagonal")
        return out
    if block_kernel(spec, lay) == "union":
        block = min(spec.block, lay.num_patches)
        tiles = ctx.keys(("query_tiles", block), lambda: _query_tiles(lay, q.device, block))
        triton_dino.query_attention(q, k, v, out, tiles, dino_local_index(spec, q, k, ctx), lay.num_patches,
                                    lay.tokens_per_frame, lay.special_before, extra, shared_keys=True, union=True)
        return out
    tile_rows, start, stop, keys = dino_lists(spec, q, k, ctx)
    triton_dino.tile_attention(q, k, v, out, tile_rows, start, stop, keys, extra)
    return out


# ---- registration ------------------------------------------------------------------------------------------------
# dense, skip and qprobe_topk: the reference is already the fast path (one SDPA call per group; q-probe gathers the
# kept keys once for the group); registered so that backend="fast" accepts them.
register_fast(Dense.kind, reference.dense)
register_fast(Skip.kind, reference.skip)
register_fast(QProbeTopK.kind, reference.qprobe_topk)
register_fast(Stride.kind, shared_keys)
register_fast(AnchorFrame.kind, shared_keys)
register_fast(OwnFrame.kind, own_frame)
register_fast(BroadcastAnchor.kind, broadcast_anchor)
if triton_dino is not None:  # without Triton, dino_topk runs its reference
    register_fast(DinoTopK.kind, dino_topk)
