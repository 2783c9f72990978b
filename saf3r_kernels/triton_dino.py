"""Triton kernels of the ``dino_topk`` kind.

Three kernels, written with plain pointer arithmetic (no block pointers, so they run on Triton 3.2 to 3.9 and under
``TRITON_INTERPRET=1`` on CPU tensors), each with one fixed launch configuration: no autotuning, so nothing is
compiled or benchmarked per sequence length, and Triton's on-disk cache holds everything a new process needs.

- :func:`query_attention` (token mode): every patch query attends exactly its own per-frame Top-K keys, read
  straight from the ``[B, S·P, S, K]`` int16 index (no union lists, so no memory beyond the index). A program
  holds a tile of spatially coherent queries; two schedules (docs/design.md "Token-mode DINO Top-K schedules"):
  one ``tl.dot`` per step masked to each query's own columns (block diagonal, 16-query tiles), or the tile's
  distinct keys of a few frames, found by sorting, masked to ownership (shared keys, tiles of 16 or more). With
  ``union`` it runs block mode on blocks of one tile: every query attends the tile's distinct keys.
- :func:`tile_attention` (block mode of other sizes): attention of query tiles over a key list shared by the tile
  (CSR): every query of a tile attends the union of the block's key lists.
- :func:`per_frame_topk`: for every query row and every frame, the ``topk`` most similar key rows of that frame,
  fused (the similarity tile never leaves the chip), so the per-input index costs O(N·S·K) memory and no N² traffic.

Under the interpreter bf16 ``tl.dot`` is wrong (triton-lang/triton#11584): CPU tests use fp32 or fp16 inputs.
"""
from __future__ import annotations

import math
import os

import torch
import triton
import triton.language as tl

_INTERPRET = os.environ.get("TRITON_INTERPRET") == "1"
LOG2E = 1.4426950408889634


QUERY_TILE = 16
"""Patch queries per program of :func:`query_attention` (the smallest ``tl.dot`` height)."""
QUERY_KEYS_PER_STEP = 8
"""Keys of each query gathered per step of :func:`query_attention` (a power of two; 2 frames at K = 4)."""


def _launch(num_warps: int, num_stages: int) -> dict:
    # The interpreter ignores warps and stages; on GPU these are fixed per kernel (see the kernels' comments).
    return {} if _INTERPRET else {"num_warps": num_warps, "num_stages": num_stages}


def _dot_precision(dtype: torch.dtype) -> str:
    # fp32 inputs appear only in tests (interpreter); they must not be rounded to tf32.
    return "ieee" if dtype == torch.float32 else "tf32"


@triton.jit
def _attend_chunk(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, kpos, ok, allowed, offs_d,
                  qk_scale, DOT_PRECISION: tl.constexpr):
    """One online-softmax step over the gathered keys ``kpos`` (``ok``: in range; ``allowed``: [BM, BN] mask)."""
    k = tl.load(K + k_base + kpos[:, None] * stride_kn + offs_d[None, :], mask=ok[:, None], other=0.0)
    v = tl.load(V + v_base + kpos[:, None] * stride_vn + offs_d[None, :], mask=ok[:, None], other=0.0)
    s = tl.dot(q, tl.trans(k), input_precision=DOT_PRECISION) * qk_scale
    s = tl.where(allowed, s, float("-inf"))
    m_new = tl.maximum(m_i, tl.max(s, 1))
    m_safe = tl.where(m_new == float("-inf"), 0.0, m_new)  # rows with nothing allowed yet
    p = tl.exp2(s - m_safe[:, None])
    alpha = tl.exp2(m_i - m_safe)
    l_i = l_i * alpha + tl.sum(p, 1)
    acc = acc * alpha[:, None] + tl.dot(p.to(v.dtype), v, input_precision=DOT_PRECISION)
    return acc, m_new, l_i


@triton.jit
def _attend_extra(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, Extra, num_extra, row_ok, offs_d,
                  qk_scale, BN: tl.constexpr, DOT_PRECISION: tl.constexpr):
    """The online-softmax steps over ``Extra`` (keys every valid query row attends), ``BN`` keys at a time."""
    for j in range(0, num_extra, BN):
        offs = j + tl.arange(0, BN)
        ok = offs < num_extra
        kpos = tl.load(Extra + offs, mask=ok, other=0).to(tl.int64)
        acc, m_i, l_i = _attend_chunk(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, kpos, ok,
                                      ok[None, :] & row_ok[:, None], offs_d, qk_scale, DOT_PRECISION)
    return acc, m_i, l_i


@triton.jit
def _start_rows(Q, q_base, rows, row_ok, stride_qn, offs_d, BM: tl.constexpr, D: tl.constexpr):
    """The tile's query rows (zeros where padding) and an empty online-softmax state for them."""
    q = tl.load(Q + q_base + rows[:, None] * stride_qn + offs_d[None, :], mask=row_ok[:, None], other=0.0)
    m_i = tl.full([BM], float("-inf"), tl.float32)
    l_i = tl.zeros([BM], tl.float32)
    acc = tl.zeros([BM, D], tl.float32)
    return q, m_i, l_i, acc


@triton.jit
def _store_rows(O, acc, l_i, b, h, rows, row_ok, stride_ob, stride_oh, stride_on, offs_d):
    """Normalize and write the valid rows (a row that attended nothing is written as zeros)."""
    l_i = tl.where(l_i == 0.0, 1.0, l_i)
    out = acc / l_i[:, None]
    tl.store(O + b * stride_ob + h * stride_oh + rows[:, None] * stride_on + offs_d[None, :],
             out.to(O.dtype.element_ty), mask=row_ok[:, None])


# Triton specializes integer arguments on divisibility by 16 and on being 1, i.e. compiles a variant per pattern. The
# counts that change with the frame count are loop bounds, where that gains nothing: they are not specialized, so a new
# S never recompiles. Nor is H, the heads of the run handed over: a patch hands runs of 1 to 16 heads, as many as its
# head chunk holds, and the chunk shrinks as S grows. Strides keep it (vectorized loads and stores): q/k/v strides are
# multiples of D, and the index's rows are padded to a multiple of 16 entries (per_frame_topk), so their pattern never
# changes. The strides that can pass 2**31 (batch strides, q's and k's head strides, the index's batch stride) are int64
# at every S: Triton types an integer by its value, int32 below 2**31 and int64 above, so DA3-Giant's v batch stride
# N·3·H·D (2.24e9 at 500 frames) compiled the kernel again (benchmarks/kernel_compile.py checks both).
@triton.jit(do_not_specialize=["num_extra", "num_tiles", "H"])
def _tile_attention_kernel(
    Q, K, V, O,
    stride_qb: tl.int64, stride_qh: tl.int64, stride_qn, stride_kb: tl.int64, stride_kh: tl.int64, stride_kn,
    stride_vb: tl.int64, stride_vh, stride_vn, stride_ob: tl.int64, stride_oh, stride_on,
    TileRows, ListStart, ListStop, Keys, Extra,
    num_extra, num_tiles, H, qk_scale,
    D: tl.constexpr, BM: tl.constexpr, BN: tl.constexpr, DOT_PRECISION: tl.constexpr,
):
    tile = tl.program_id(0)
    bh = tl.program_id(1)
    b = (bh // H).to(tl.int64)
    h = (bh % H).to(tl.int64)
    offs_m = tl.arange(0, BM)
    offs_d = tl.arange(0, D)
    rows = tl.load(TileRows + tile * BM + offs_m)
    row_ok = rows >= 0
    rows = tl.where(row_ok, rows, 0).to(tl.int64)
    q, m_i, l_i, acc = _start_rows(Q, b * stride_qb + h * stride_qh, rows, row_ok, stride_qn, offs_d, BM, D)
    k_base = b * stride_kb + h * stride_kh
    v_base = b * stride_vb + h * stride_vh

    entry = b * num_tiles + tile
    start = tl.load(ListStart + entry)
    stop = tl.load(ListStop + entry)
    for j in range(start, stop, BN):
        offs = j + tl.arange(0, BN)
        ok = offs < stop
        kpos = tl.load(Keys + offs, mask=ok, other=0).to(tl.int64)
        acc, m_i, l_i = _attend_chunk(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, kpos, ok,
                                      ok[None, :] & row_ok[:, None], offs_d, qk_scale, DOT_PRECISION)
    acc, m_i, l_i = _attend_extra(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, Extra, num_extra,
                                  row_ok, offs_d, qk_scale, BN, DOT_PRECISION)
    _store_rows(O, acc, l_i, b, h, rows, row_ok, stride_ob, stride_oh, stride_on, offs_d)


def _check_attention_inputs(kernel: str, q, k, v, out, tile_rows, max_tile: int | None = None) -> None:
    """The shape and layout rules both attention kernels share (one message per broken rule)."""
    d, bm = q.shape[-1], tile_rows.shape[1]
    if d < 16 or d & (d - 1) or bm < 16 or bm & (bm - 1) or (max_tile is not None and bm > max_tile):
        bound = f", tile ≤ {max_tile}" if max_tile is not None else ""
        raise ValueError(f"{kernel}: head_dim {d} and tile size {bm} must be powers of two (≥ 16{bound})")
    for name, x in (("q", q), ("k", k), ("v", v), ("out", out)):
        if x.stride(-1) != 1:
            raise ValueError(f"{kernel}: {name} must be contiguous in its last dimension")


def tile_attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, out: torch.Tensor, tile_rows: torch.Tensor,
                   list_start: torch.Tensor, list_stop: torch.Tensor, keys: torch.Tensor, extra: torch.Tensor) -> None:
    """Block-mode ``dino_topk``: write the attention output of every tile's queries into ``out``, each query over
    its tile's whole key list (other rows are left untouched).

    Args:
        q, k, v, out: ``[B, H, N, D]``, last dimension contiguous, D a power of two ≥ 16.
        tile_rows: ``[num_tiles, BM]`` int32 sequence positions of each tile's queries, -1 for padding; BM a power
            of two in 16..128.
        list_start, list_stop: ``[B, num_tiles]`` int64: the tile's key list is ``keys[start:stop]``.
        keys: ``[nnz]`` int32 key sequence positions.
        extra: ``[E]`` int32 keys every query attends (may be empty).
    """
    b, h, n, d = q.shape
    num_tiles, bm = tile_rows.shape
    _check_attention_inputs("tile_attention", q, k, v, out, tile_rows, max_tile=128)
    if num_tiles == 0:
        return
    extra_ptr = extra if extra.numel() else tile_rows  # any valid pointer; never read when num_extra == 0
    grid = (num_tiles, b * h)
    _tile_attention_kernel[grid](
        q, k, v, out,
        q.stride(0), q.stride(1), q.stride(2), k.stride(0), k.stride(1), k.stride(2),
        v.stride(0), v.stride(1), v.stride(2), out.stride(0), out.stride(1), out.stride(2),
        tile_rows, list_start, list_stop, keys, extra_ptr,
        extra.numel(), num_tiles, h, LOG2E / math.sqrt(d),
        D=d, BM=bm, BN=64, DOT_PRECISION=_dot_precision(q.dtype), **_launch(4, 3),
    )


@triton.jit
def _own_keys_step(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, index_row, col_ok, own, j0,
                   keys_per_query, topk, frame_len, frame_skip, offs_d, qk_scale, J: tl.constexpr,
                   BN: tl.constexpr, DOT_PRECISION: tl.constexpr):
    """Block-diagonal step: column c holds key ``j0 + c % J`` of tile query ``c // J`` (``own`` masks the rest)."""
    j = j0 + tl.arange(0, BN) % J
    ok = col_ok & (j < keys_per_query)
    local = tl.load(index_row + j, mask=ok, other=0).to(tl.int64)
    kpos = (j // topk).to(tl.int64) * frame_len + frame_skip + local
    return _attend_chunk(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, kpos, ok,
                         own & ok[None, :], offs_d, qk_scale, DOT_PRECISION)


_NO_KEY = tl.constexpr(2147483647)
"""Key id of an empty candidate slot: sorts after every real id (S·P < 2**31)."""


@triton.jit
def _shared_keys_step(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, Index, b, stride_ib,
                      stride_iq, patch, row_ok, f0, num_frames, P, topk, frame_len, frame_skip, offs_d, qk_scale,
                      BM: tl.constexpr, KP: tl.constexpr, FRAMES: tl.constexpr, BN: tl.constexpr,
                      UNION: tl.constexpr, DOT_PRECISION: tl.constexpr):
    """Deduplicated step over frames ``f0 .. f0 + FRAMES``: the tile's candidate keys (every query's own Top-K in
    those frames) are sorted, duplicates dropped and the distinct ones packed first, then attended ``BN`` at a
    time, each query masked to its own keys. Neighbouring queries share most keys, so far fewer than
    ``BM·FRAMES·K`` keys are loaded and scored; every query still attends exactly its own keys, once each.
    ``UNION``: every query of the tile attends all its distinct keys (block mode), so no ownership mask is built."""
    offs_w = tl.arange(0, FRAMES * KP)
    frame = f0 + offs_w // KP
    slot = offs_w % KP
    ok = row_ok[:, None] & ((slot < topk) & (frame < num_frames))[None, :]
    local = tl.load(Index + b * stride_ib + patch[:, None] * stride_iq + (frame * topk + slot)[None, :], mask=ok,
                    other=0).to(tl.int32)
    ids = tl.where(ok, frame[None, :].to(tl.int32) * P + local, _NO_KEY)  # [BM, W] key ids frame·P + patch
    ordered = tl.sort(tl.reshape(ids, [BM * FRAMES * KP]))
    pos = tl.arange(0, BM * FRAMES * KP)
    first = (pos == 0) | (ordered != tl.gather(ordered, tl.maximum(pos - 1, 0), 0))
    distinct = tl.sort(tl.where(first, ordered, _NO_KEY))  # the distinct ids first, ascending
    num_distinct = tl.sum((distinct != _NO_KEY).to(tl.int32), 0)
    chunks = tl.reshape(distinct, [BM * FRAMES * KP // BN, BN])
    chunk_row = tl.arange(0, BM * FRAMES * KP // BN)
    for c in range(0, tl.cdiv(num_distinct, BN)):
        key = tl.sum(tl.where(chunk_row[:, None] == c, chunks, 0), 0)  # [BN] row c of the packed ids
        key_ok = key != _NO_KEY
        key = tl.where(key_ok, key, 0)
        if UNION:
            allowed = row_ok[:, None] & key_ok[None, :]
        else:
            own = tl.max((ids[:, :, None] == key[None, None, :]).to(tl.int32), 1) > 0  # [BM, BN] query owns key
            allowed = own & key_ok[None, :]
        kpos = (key // P).to(tl.int64) * frame_len + frame_skip + (key % P)
        acc, m_i, l_i = _attend_chunk(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, kpos, key_ok,
                                      allowed, offs_d, qk_scale, DOT_PRECISION)
    return acc, m_i, l_i


@triton.jit(do_not_specialize=["num_extra", "num_frames", "H"])
def _query_attention_kernel(
    Q, K, V, O, Index,
    stride_qb: tl.int64, stride_qh: tl.int64, stride_qn, stride_kb: tl.int64, stride_kh: tl.int64, stride_kn,
    stride_vb: tl.int64, stride_vh, stride_vn, stride_ob: tl.int64, stride_oh, stride_on,
    stride_ib: tl.int64, stride_iq,
    TileRows, Extra, num_extra, H, P, frame_len, frame_skip, num_frames, topk, qk_scale,
    D: tl.constexpr, BM: tl.constexpr, J: tl.constexpr, BN: tl.constexpr, SHARED: tl.constexpr,
    UNION: tl.constexpr, KP: tl.constexpr, FRAMES: tl.constexpr, DOT_PRECISION: tl.constexpr,
):
    tile = tl.program_id(0)  # fastest: the programs in flight are neighbouring tiles of one head, sharing keys
    bh = tl.program_id(1)
    b = (bh // H).to(tl.int64)
    h = (bh % H).to(tl.int64)
    offs_m = tl.arange(0, BM)
    offs_d = tl.arange(0, D)
    patch = tl.load(TileRows + tile * BM + offs_m)
    row_ok = patch >= 0
    patch = tl.where(row_ok, patch, 0).to(tl.int64)
    rows = (patch // P) * frame_len + frame_skip + patch % P
    q, m_i, l_i, acc = _start_rows(Q, b * stride_qb + h * stride_qh, rows, row_ok, stride_qn, offs_d, BM, D)
    k_base = b * stride_kb + h * stride_kh
    v_base = b * stride_vb + h * stride_vh

    if SHARED:
        for f0 in range(0, num_frames, FRAMES):
            acc, m_i, l_i = _shared_keys_step(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, Index,
                                              b, stride_ib, stride_iq, patch, row_ok, f0, num_frames, P, topk,
                                              frame_len, frame_skip, offs_d, qk_scale, BM, KP, FRAMES, BN, UNION,
                                              DOT_PRECISION)
    else:
        offs_n = tl.arange(0, BN)
        col_query = offs_n // J
        col_patch = tl.load(TileRows + tile * BM + col_query)
        col_ok = col_patch >= 0
        index_row = Index + b * stride_ib + tl.where(col_ok, col_patch, 0).to(tl.int64) * stride_iq
        own = col_query[None, :] == offs_m[:, None]
        for j0 in range(0, num_frames * topk, J):
            acc, m_i, l_i = _own_keys_step(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, index_row,
                                           col_ok, own, j0, num_frames * topk, topk, frame_len, frame_skip, offs_d,
                                           qk_scale, J, BN, DOT_PRECISION)
    acc, m_i, l_i = _attend_extra(q, acc, m_i, l_i, K, V, k_base, v_base, stride_kn, stride_vn, Extra, num_extra,
                                  row_ok, offs_d, qk_scale, BN, DOT_PRECISION)
    _store_rows(O, acc, l_i, b, h, rows, row_ok, stride_ob, stride_oh, stride_on, offs_d)


SHARED_KEY_COLUMNS = 128
"""Candidate keys one deduplicated step of :func:`query_attention` sorts (the tile's 16 queries × K keys × frames;
a power of two): 2 frames at K = 4."""
SHARED_KEY_BLOCK = 32
"""Distinct keys one deduplicated step attends at a time (the ``tl.dot`` width)."""
UNION_KEY_BLOCK = 64
"""The same for ``union`` (block mode): it builds no ownership mask, whose cost grows with the width."""


def query_attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, out: torch.Tensor, tile_rows: torch.Tensor,
                    index: torch.Tensor, num_patches: int, frame_len: int, frame_skip: int,
                    extra: torch.Tensor, shared_keys: bool = False, union: bool = False) -> None:
    """Token-mode ``dino_topk``: write into ``out`` the attention of every patch query over its own per-frame
    Top-K keys (and ``extra``); other rows of ``out`` are left untouched. With ``union``, block mode instead: every
    query attends the union of its tile's lists (the tile is the block).

    Two schedules of the same attention. Block diagonal (default): each step scores 8 keys of every tile query
    in one ``[16, 128]`` dot masked to each query's own columns (15/16 of the dot is masked). ``shared_keys``:
    each step sorts the tile's candidate keys of a few frames, drops duplicates, and scores only the distinct ones
    (``[16, 32]`` dots masked to ownership), so it loads and scores less where neighbouring queries share keys
    (DINO correspondences of a spatially coherent tile) and pays for two small sorts per step where they do not.

    Args:
        q, k, v, out: ``[B, H, N, D]``, last dimension contiguous, D a power of two ≥ 16.
        tile_rows: ``[num_tiles, BM]`` int32 patch query ids ``frame·P + patch`` (-1 = padding), spatially
            coherent tiles (``TokenLayout.patch_groups``); BM = :data:`QUERY_TILE` for the block-diagonal schedule,
            any power of two ≥ 16 for ``shared_keys`` (the deduplication sorts BM · K candidates per frame).
        index: ``[B, S·P, S, K]`` per-frame Top-K patch ids (0..P-1) inside each key frame, int16 or int32,
            contiguous in its last two dimensions; a query's keys in one frame are distinct.
        num_patches, frame_len, frame_skip: P, tokens per frame, special tokens before a frame's patches: the patch
            p of frame f is sequence position ``f·frame_len + frame_skip + p``.
        extra: ``[E]`` int32 keys every patch query also attends (may be empty).
        shared_keys: use the deduplicated schedule.
        union: every query attends its tile's whole union (block mode over the tiles; needs ``shared_keys``).
    """
    b, h, n, d = q.shape
    num_tiles, bm = tile_rows.shape
    num_frames, topk = index.shape[2], index.shape[3]
    _check_attention_inputs("query_attention", q, k, v, out, tile_rows)
    if union and not shared_keys:
        raise ValueError("query_attention: union (block mode) runs on the shared_keys schedule")
    if not shared_keys and bm != QUERY_TILE:  # its dot is [tile, tile · 8] wide
        raise ValueError(f"query_attention: the block-diagonal schedule takes tiles of {QUERY_TILE} queries, "
                         f"got {bm} (larger tiles: shared_keys)")
    if index.stride(3) != 1 or index.stride(2) != topk:
        raise ValueError("query_attention: index must be contiguous in its last two dimensions")
    if num_patches * num_frames >= 2 ** 31:
        raise ValueError("query_attention: S·P must be below 2**31")
    if num_tiles == 0:
        return
    key_slots = triton.next_power_of_2(topk)
    frames = max(1, SHARED_KEY_COLUMNS // (bm * key_slots))
    block = (UNION_KEY_BLOCK if union else SHARED_KEY_BLOCK) if shared_keys else bm * QUERY_KEYS_PER_STEP
    extra_ptr = extra if extra.numel() else tile_rows  # any valid pointer; never read when num_extra == 0
    _query_attention_kernel[(num_tiles, b * h)](
        q, k, v, out, index,
        q.stride(0), q.stride(1), q.stride(2), k.stride(0), k.stride(1), k.stride(2),
        v.stride(0), v.stride(1), v.stride(2), out.stride(0), out.stride(1), out.stride(2),
        index.stride(0), index.stride(1),
        tile_rows, extra_ptr, extra.numel(), h, num_patches, frame_len, frame_skip, num_frames, topk,
        LOG2E / math.sqrt(d),
        D=d, BM=bm, J=QUERY_KEYS_PER_STEP, BN=block, SHARED=shared_keys, UNION=union, KP=key_slots, FRAMES=frames,
        DOT_PRECISION=_dot_precision(q.dtype), **_launch(4, 2),
    )


@triton.jit(do_not_specialize=["num_queries"])
def _per_frame_topk_kernel(
    Qf, Kf, Out,
    stride_qb: tl.int64, stride_qn, stride_kb: tl.int64, stride_kn, stride_ob: tl.int64, stride_on, stride_of,
    num_queries, P, frame_len, frame_skip, C,
    TOPK: tl.constexpr, KP: tl.constexpr, BC: tl.constexpr, BM: tl.constexpr, BN: tl.constexpr,
    DOT_PRECISION: tl.constexpr,
):
    pid_m = tl.program_id(0)
    frame = tl.program_id(1).to(tl.int64)
    b = tl.program_id(2).to(tl.int64)
    rows = (pid_m * BM + tl.arange(0, BM)).to(tl.int64)
    row_ok = rows < num_queries
    q_pos = (rows // P) * frame_len + frame_skip + rows % P
    offs_c = tl.arange(0, BC)
    kcols = tl.arange(0, KP)
    local = tl.arange(0, BN)
    low = BN - 1  # BN is a power of two: the key's low bits hold the column
    none = -2147483647 - 1  # below every score's key
    run_v = tl.full([BM, KP], none, tl.int32)  # the running Top-K: score keys without their column bits
    run_i = tl.zeros([BM, KP], tl.int32)
    for n0 in range(0, P, BN):
        cols = n0 + local
        col_ok = cols < P
        k_pos = frame * frame_len + frame_skip + cols
        s = tl.zeros([BM, BN], tl.float32)
        for c0 in range(0, C, BC):
            c_ok = (c0 + offs_c) < C
            qc = tl.load(Qf + b * stride_qb + q_pos[:, None] * stride_qn + (c0 + offs_c)[None, :],
                         mask=row_ok[:, None] & c_ok[None, :], other=0.0)
            kc = tl.load(Kf + b * stride_kb + k_pos[:, None] * stride_kn + (c0 + offs_c)[None, :],
                         mask=col_ok[:, None] & c_ok[None, :], other=0.0)
            s += tl.dot(qc, tl.trans(kc), input_precision=DOT_PRECISION)
        # One int32 key per score: its bits made order-preserving (int order = float order), the lowest log2(BN)
        # mantissa bits replaced by the column (the lower column the larger), so that each selection round is one
        # max and one compare on the tile, with no index carried: 1.6× faster than an arg-max round at every
        # model's layout (H100, run 39). Scores equal in their 16 highest mantissa bits tie, to the lower column.
        bits = s.to(tl.int32, bitcast=True)
        key = bits ^ ((bits >> 31) & 0x7FFFFFFF)
        key = tl.where(col_ok[None, :], (key & ~low) | (low - local)[None, :], none)
        # Merge the chunk into the running Top-K, one winner per round; ties go to the running list (lower indices).
        new_v = tl.full([BM, KP], none, tl.int32)
        new_i = tl.zeros([BM, KP], tl.int32)
        for r in tl.static_range(TOPK):
            c_key = tl.max(key, 1)
            c_val = c_key & ~low
            r_max, r_arg = tl.max(run_v, 1, return_indices=True, return_indices_tie_break_left=True)
            take_chunk = c_val > r_max
            r_idx = tl.sum(tl.where(kcols[None, :] == r_arg[:, None], run_i, 0), 1)
            win_v = tl.where(take_chunk, c_val, r_max)
            win_i = tl.where(take_chunk, n0 + low - (c_key & low), r_idx)
            new_v = tl.where(kcols[None, :] == r, win_v[:, None], new_v)
            new_i = tl.where(kcols[None, :] == r, win_i[:, None], new_i)
            taken = tl.where(take_chunk, c_key, none)  # keys are distinct in a row: this removes the winner alone
            key = tl.where(key == taken[:, None], none, key)
            run_v = tl.where((~take_chunk)[:, None] & (kcols[None, :] == r_arg[:, None]), none, run_v)
        run_v = new_v
        run_i = new_i
    out_ptr = Out + b * stride_ob + rows[:, None] * stride_on + frame * stride_of + kcols[None, :]
    tl.store(out_ptr, run_i.to(Out.dtype.element_ty), mask=row_ok[:, None] & (kcols[None, :] < TOPK))


def per_frame_topk(features: torch.Tensor, num_frames: int, num_patches: int, frame_len: int, frame_skip: int,
                   topk: int, keys: torch.Tensor | None = None) -> torch.Tensor:
    """Fused per-frame Top-K of dot-product similarity between patch rows.

    Args:
        features: ``[B, M, C]`` query rows; the patch p of frame f is row ``f·frame_len + frame_skip + p``
            (``frame_len = num_patches, frame_skip = 0`` for per-patch features; a head's q of the full token
            sequence uses the tokens per frame and the special tokens before the patches).
        keys: ``[B, M, C]`` key rows in the same layout (default: ``features``).
    Returns:
        ``[B, S·P, S, topk]`` (S = num_frames, P = num_patches) patch indices inside each key frame, by decreasing
        similarity, ties to the lower index; similarities that agree in their 16 highest mantissa bits tie (the
        kernel drops the 7 lowest of fp32's 23 to hold the column in the key). int16 when P < 2**15, else int32;
        contiguous in its last two dimensions, each query's row padded to a multiple of 16 entries:
        :func:`index_view` of :func:`per_frame_topk_rows`.
    """
    return index_view(per_frame_topk_rows(features, num_frames, num_patches, frame_len, frame_skip, topk, keys),
                      num_frames, min(topk, num_patches))


def index_view(rows: torch.Tensor, num_frames: int, topk: int) -> torch.Tensor:
    """``[B, S·P, S, topk]`` view of the padded index rows ``[B, S·P, R]`` (R ≥ S·topk) of
    :func:`per_frame_topk_rows`."""
    return rows[:, :, :num_frames * topk].unflatten(2, (num_frames, topk))


def per_frame_topk_rows(features: torch.Tensor, num_frames: int, num_patches: int, frame_len: int,
                        frame_skip: int, topk: int, keys: torch.Tensor | None = None) -> torch.Tensor:
    """:func:`per_frame_topk`'s index as the contiguous tensor it lives in, ``[B, S·P, R]``: each query's S·topk
    entries padded to R, a multiple of 16 (see the note on specialization above). Moving this tensor (to pinned host
    memory and back) keeps the padding, so the attention kernel sees the same strides."""
    keys = features if keys is None else keys
    b, _, c = features.shape
    if features.stride(-1) != 1 or keys.stride(-1) != 1:
        raise ValueError("per_frame_topk: features and keys must be contiguous in their last dimension")
    topk = min(topk, num_patches)
    num_queries = num_frames * num_patches
    dtype = torch.int16 if num_patches < 2 ** 15 else torch.int32
    row = -(-num_frames * topk // 16) * 16
    rows = torch.empty(b, num_queries, row, dtype=dtype, device=features.device)
    out = index_view(rows, num_frames, topk)
    block_c = min(64, max(16, triton.next_power_of_2(c)))

    block_m, block_n = 64, 128  # the first of the earlier autotuning candidates, the one the interpreter ran
    grid = (triton.cdiv(num_queries, block_m), num_frames, b)
    _per_frame_topk_kernel[grid](
        features, keys, out,
        features.stride(0), features.stride(1), keys.stride(0), keys.stride(1),
        out.stride(0), out.stride(1), out.stride(2),
        num_queries, num_patches, frame_len, frame_skip, c,
        TOPK=topk, KP=triton.next_power_of_2(topk), BC=block_c, BM=block_m, BN=block_n,
        DOT_PRECISION=_dot_precision(features.dtype), **_launch(4, 2),
    )
    return rows
