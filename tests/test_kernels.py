"""Reference kernels vs a brute-force float64 oracle written from each kind's definition; FLOP costs; specs.

The oracle builds, for every kind that is a masked attention, the boolean ``[B, H, N, N]`` matrix of allowed
(query, key) pairs from the kind's definition (saf3r_kernels/specs.py docstrings, the original-SAF3R semantics in
saf3r_adapters/core/seed_import.py) and computes softmax(QKᵀ/√D, masked)·V in float64. It uses only the layout's
fields, none of its index helpers. Test style of flash-attention: the kernel's error against the float64 oracle
must be at most twice the error of a same-dtype PyTorch baseline (SDPA with the oracle's mask), plus a tiny
floor for fp32.
"""
from __future__ import annotations

import functools
import math

import pytest
import torch
import torch.nn.functional as F

from saf3r_kernels import (KINDS, AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelContext, LayerPlan,
                           OwnFrame, QProbeTopK, Skip, Stride, TokenLayout, run_layer, spec_from_dict)

# (batch, layout): VGGT-like (5 special tokens before the patches), DA3-like (1 before), MapAnything-like (1 after,
# plus 1 global token), patches only, and a mix; non-square grids; anchor frames other than 0.
LAYOUTS = {
    "vggt-S1": (1, TokenLayout(1, (3, 4), special_before=5)),
    "vggt-S3-B2": (2, TokenLayout(3, (4, 5), special_before=5)),
    "vggt-S5-B2-anchor4": (2, TokenLayout(5, (4, 6), special_before=5, anchor_frame=4)),
    "da3-S5-anchor3": (1, TokenLayout(5, (3, 5), special_before=1, anchor_frame=3)),
    "mapanything-S3-B2-anchor2": (2, TokenLayout(3, (5, 3), special_after=1, global_tokens=1, anchor_frame=2)),
    "patches-S3-anchor1": (1, TokenLayout(3, (6, 7), anchor_frame=1)),
    "mixed-S3-B2-anchor1": (2, TokenLayout(3, (3, 4), special_before=2, special_after=1, global_tokens=2,
                                           anchor_frame=1)),
}

SPECS = [
    Dense(),
    Skip(),
    Stride(3),
    Stride(4, offset=1),
    Stride(5, offset=4, keep_special=False),
    Stride(2, offset=1, keep_anchor=False),
    Stride(3, offset=2, keep_special=False, keep_anchor=False),
    AnchorFrame(),
    AnchorFrame(keep_special=False),
    OwnFrame(),
    BroadcastAnchor(),
    QProbeTopK(topk=7),
    QProbeTopK(topk=10, keep_special=False),
    QProbeTopK(stride=4, keep_anchor=False),
    QProbeTopK(stride=3, keep_special=False, keep_anchor=False),
    QProbeTopK(topk=10_000),  # more than N: every key
    DinoTopK(topk=2),
    DinoTopK(topk=3, keep_special=False),
    DinoTopK(topk=2, mode="block", block=4),
    DinoTopK(topk=1, mode="block", block=5, keep_special=False),
    DinoTopK(topk=2, source="qk"),
    DinoTopK(topk=3, source="qk", mode="block", block=3, keep_special=False),
    DinoTopK(topk=2, special_stride=3),
    DinoTopK(topk=100),  # more than the patches of a frame: every patch
]

DTYPES = [torch.float32, torch.float16, torch.bfloat16]
NUM_HEADS, HEAD_DIM, DINO_DIM = 2, 16, 8
TIE_MARGIN = 1e-5
"""Smallest gap between the last selected and the first rejected Top-K score (float64) the test data may have:
the kernels rank in fp32, so closer scores could legitimately rank either way."""
FP32_FLOOR = 1e-5


# ---- the oracle -------------------------------------------------------------------------------------------------
def frame_length(lay: TokenLayout) -> int:
    return lay.special_before + lay.grid[0] * lay.grid[1] + lay.special_after


@functools.lru_cache(maxsize=None)
def token_roles(lay: TokenLayout) -> tuple[torch.Tensor, torch.Tensor]:
    """Per sequence position ``[N]``: its frame (-1 for a global token) and its patch index inside the frame
    (-1 for a special or global token), from the layout definition ``[frame 0][frame 1]...[global tokens]`` with
    every frame ``[special_before][patches][special_after]``."""
    per_frame = frame_length(lay)
    n = lay.num_frames * per_frame + lay.global_tokens
    frame, patch = torch.full((n,), -1), torch.full((n,), -1)
    for i in range(lay.num_frames * per_frame):
        frame[i], r = divmod(i, per_frame)
        if lay.special_before <= r < lay.special_before + lay.grid[0] * lay.grid[1]:
            patch[i] = r - lay.special_before
    return frame, patch


def topk_choice(scores: torch.Tensor, k: int) -> tuple[torch.Tensor, float]:
    """Boolean mask of the ``k`` largest entries along the last dim (``-inf`` entries are never candidates) and the
    smallest gap between a chosen and a rejected candidate."""
    candidates = int(torch.isfinite(scores[(0,) * (scores.dim() - 1)]).sum())
    k = min(k, candidates)
    ranked = scores.sort(dim=-1, descending=True)
    chosen = torch.zeros_like(scores, dtype=torch.bool).scatter_(-1, ranked.indices[..., :k], True)
    margin = math.inf if k == candidates else float((ranked.values[..., k - 1] - ranked.values[..., k]).min())
    return chosen, margin


def allowed_pairs(spec, lay: TokenLayout, q, k, dino) -> tuple[torch.Tensor, float]:
    """``[B, H, N, N]`` bool, True where query i may attend key j; and the Top-K tie margin of the data."""
    b, h, n, _ = q.shape
    frame, patch = token_roles(lay)
    is_special = patch < 0  # per-frame special tokens and global tokens
    in_anchor = frame == lay.anchor_frame
    pos = torch.arange(n)
    margin = math.inf

    def same_keys(keys):  # [N] or [B, H, N] → [B, H, N, N]: one key set for all queries of a head
        return keys.unsqueeze(-2).expand(b, h, n, n)

    if isinstance(spec, Dense):
        return torch.ones(b, h, n, n, dtype=torch.bool), margin
    if isinstance(spec, Stride):
        keys = (pos >= spec.offset) & ((pos - spec.offset) % spec.stride == 0)
        keys |= (is_special & spec.keep_special) | (in_anchor & spec.keep_anchor)
        return same_keys(keys), margin
    if isinstance(spec, AnchorFrame):
        return same_keys(in_anchor | (is_special & spec.keep_special)), margin
    if isinstance(spec, OwnFrame):
        frame_q, frame_k = frame[:, None], frame[None, :]
        mask = (frame_q == -1) | (frame_k == frame_q) | (frame_k == -1)
        return mask.expand(b, h, n, n), margin
    if isinstance(spec, QProbeTopK):
        # "every query attends the top keys" by q̄·k, the kept special / anchor tokens "on top": the top
        # topk (or N // stride) keys among the others, plus all kept tokens.
        extra = (is_special & spec.keep_special) | (in_anchor & spec.keep_anchor)
        scores = (q.double().mean(dim=2, keepdim=True) @ k.double().transpose(-1, -2)).squeeze(2)  # [B, H, N]
        count = spec.topk if spec.topk is not None else max(1, n // spec.stride)
        chosen, margin = topk_choice(scores.masked_fill(extra, -math.inf), count)
        return same_keys(chosen | extra), margin
    if isinstance(spec, DinoTopK):
        return dino_allowed(spec, lay, q, k, dino)
    raise TypeError(f"{spec.kind} is not a masked attention")


def spatial_group(grid: tuple[int, int], block: int) -> torch.Tensor:
    """``[P]`` block of every patch of a frame: patches read tile by tile (th × tw tiles in raster order, each tile
    row by row; th = 2**(floor(log2 block) // 2), tw = block // th), and every ``block`` consecutive in that reading
    form one block."""
    rows, cols = grid
    th = 2 ** (int(math.log2(block)) // 2)
    tw = block // th
    reading = sorted(range(rows * cols), key=lambda i: (i // cols // th, i % cols // tw, i // cols % th, i % cols % tw))
    group = torch.empty(rows * cols, dtype=torch.long)
    for rank, patch in enumerate(reading):
        group[patch] = rank // block
    return group


def dino_allowed(spec: DinoTopK, lay: TokenLayout, q, k, dino) -> tuple[torch.Tensor, float]:
    """Each patch query attends, in every frame, the ``topk`` patches most similar to it (cosine of DINO features,
    or the first head's q·k); in block mode the union over its block (:func:`spatial_group`) of one frame;
    plus every special token if ``keep_special``. Special / global queries attend keys 0, s, 2s, ... (s =
    ``special_stride``)."""
    b, h, n, _ = q.shape
    frame, patch = token_roles(lay)
    s, p = lay.num_frames, lay.grid[0] * lay.grid[1]
    patch_pos = torch.nonzero(patch >= 0).flatten()  # frame-major, row-major: the order of dino's [S, P]
    if spec.source == "dino":
        feats = F.normalize(dino.double(), dim=-1).reshape(b, s * p, -1)
        sim = feats @ feats.transpose(1, 2)  # [B, S·P queries, S·P keys]
    else:
        sim = q[:, 0, patch_pos].double() @ k[:, 0, patch_pos].double().transpose(1, 2)
    chosen, margin = topk_choice(sim.view(b, s * p, s, p), spec.topk)  # per query and key frame
    chosen = chosen.view(b, s * p, s * p)
    if spec.mode == "block":
        tile = frame[patch_pos] * n + spatial_group(lay.grid, min(spec.block, p))[patch[patch_pos]]
        same_tile = tile[:, None] == tile[None, :]  # [S·P, S·P]
        chosen = (same_tile[None, :, :, None] & chosen[:, None, :, :]).any(dim=2)
    mask = torch.zeros(b, n, n, dtype=torch.bool)
    mask[:, patch_pos[:, None], patch_pos[None, :]] = chosen
    if spec.keep_special:
        mask[:, patch_pos[:, None], torch.nonzero(patch < 0).flatten()[None, :]] = True
    mask[:, patch < 0] = torch.arange(n) % spec.special_stride == 0
    return mask[:, None].expand(b, h, n, n), margin


def attend_float64(q, k, v, allowed=None):
    scores = q.double() @ k.double().transpose(-1, -2) / math.sqrt(q.shape[-1])
    if allowed is not None:
        scores = scores.masked_fill(~allowed, -math.inf)
    return scores.softmax(dim=-1) @ v.double()


def attend_sdpa(q, k, v, allowed=None):
    return F.scaled_dot_product_attention(q, k, v, attn_mask=allowed)


def expected_output(spec, lay: TokenLayout, q, k, v, allowed, attend):
    """The kind's output computed with ``attend(q, k, v, allowed)`` (the float64 oracle or the SDPA baseline)."""
    if isinstance(spec, Skip):
        return torch.zeros_like(v)
    if isinstance(spec, BroadcastAnchor):
        # Not a mask: the anchor frame's T×T attention A applied to every frame's values, O_f = A·V_f;
        # global-token queries attend everything.
        t = frame_length(lay)
        a0 = lay.anchor_frame * t
        q_a, k_a = q[:, :, a0:a0 + t], k[:, :, a0:a0 + t]
        parts = [attend(q_a, k_a, v[:, :, f * t:(f + 1) * t]) for f in range(lay.num_frames)]
        if lay.global_tokens:
            parts.append(attend(q[:, :, lay.num_frames * t:], k, v))
        return torch.cat(parts, dim=2)
    return attend(q, k, v, allowed)


def random_inputs(batch: int, lay: TokenLayout, dtype, seed: int):
    gen = torch.Generator().manual_seed(seed)
    q, k, v = (torch.randn(batch, NUM_HEADS, lay.num_tokens, HEAD_DIM, generator=gen).to(dtype) for _ in range(3))
    dino = torch.randn(batch, lay.num_frames, lay.num_patches, DINO_DIM, generator=gen)
    return q, k, v, dino


def tie_free_case(spec, batch: int, lay: TokenLayout, dtype):
    """Random q, k, v, DINO features whose Top-K selections have no near ties, and the oracle's allowed pairs."""
    for seed in range(20):
        q, k, v, dino = random_inputs(batch, lay, dtype, seed)
        allowed = margin = None
        if not isinstance(spec, (Skip, BroadcastAnchor)):
            allowed, margin = allowed_pairs(spec, lay, q, k, dino)
        if margin is None or margin > TIE_MARGIN:
            return q, k, v, dino, allowed
    pytest.fail(f"no random data without a Top-K near tie for {spec} on {lay}")


# ---- kernels vs oracle ------------------------------------------------------------------------------------------
def test_grid_covers_every_kind():
    assert {spec.kind for spec in SPECS} == set(KINDS)


@pytest.mark.parametrize("dtype", DTYPES, ids=str)
@pytest.mark.parametrize("layout_name", LAYOUTS)
@pytest.mark.parametrize("spec", SPECS, ids=lambda s: s.label)
def test_reference_kernel_matches_oracle(spec, layout_name, dtype):
    batch, lay = LAYOUTS[layout_name]
    q, k, v, dino, allowed = tie_free_case(spec, batch, lay, dtype)
    out = run_layer(LayerPlan([spec] * NUM_HEADS), q, k, v, KernelContext(lay, dino), backend="reference")
    assert out.shape == v.shape and out.dtype == dtype
    oracle = expected_output(spec, lay, q, k, v, allowed, attend_float64)
    baseline = expected_output(spec, lay, q, k, v, allowed, attend_sdpa)
    assert baseline.dtype == dtype
    err = (out.double() - oracle).abs().max().item()
    baseline_err = (baseline.double() - oracle).abs().max().item()
    floor = FP32_FLOOR if dtype == torch.float32 else 0.0
    assert err <= 2 * baseline_err + floor, f"max error {err:.3g}, same-dtype baseline {baseline_err:.3g}"


def test_oracle_mask_matches_definition_by_hand():
    """The oracle itself on a layout small enough to write down: 2 frames of [1 special, 2×2 patches] + 1 global
    token (N = 11), anchor frame 1."""
    lay = TokenLayout(2, (2, 2), special_before=1, global_tokens=1, anchor_frame=1)
    q = k = torch.zeros(1, 1, lay.num_tokens, 4)
    keys_of = lambda spec: torch.nonzero(allowed_pairs(spec, lay, q, k, None)[0][0][0, 0]).flatten().tolist()
    assert keys_of(Stride(3)) == [0, 3, 5, 6, 7, 8, 9, 10]  # 0,3,6,9 + special 0,5,10 + anchor frame 5..9
    assert keys_of(Stride(3, offset=1, keep_special=False, keep_anchor=False)) == [1, 4, 7, 10]
    assert keys_of(AnchorFrame()) == [0, 5, 6, 7, 8, 9, 10]
    own = allowed_pairs(OwnFrame(), lay, q, k, None)[0][0, 0]
    assert torch.nonzero(own[2]).flatten().tolist() == [0, 1, 2, 3, 4, 10]
    assert bool(own[10].all())


def test_dino_qk_index_comes_from_the_first_head():
    """With source="qk", every head of the group uses the first head's q·k selection: the kernel matches the
    oracle, and does not match the selection head 1 would make from its own q·k."""
    batch, lay = LAYOUTS["vggt-S3-B2"]
    spec = DinoTopK(topk=2, source="qk", keep_special=False)
    q, k, v, dino, allowed = tie_free_case(spec, batch, lay, torch.float32)
    out = run_layer(LayerPlan([spec] * NUM_HEADS), q, k, v, KernelContext(lay), backend="reference")
    torch.testing.assert_close(out.double(), attend_float64(q, k, v, allowed), atol=FP32_FLOOR, rtol=0)
    own_allowed, _ = allowed_pairs(spec, lay, q[:, 1:].contiguous(), k[:, 1:].contiguous(), dino)
    own = attend_float64(q[:, 1:], k[:, 1:], v[:, 1:], own_allowed)
    assert (out[:, 1:].double() - own).abs().max() > 1e-2


@pytest.mark.parametrize("source", ["dino", "qk"])
def test_dino_blocks_of_one_patch_are_token_mode(source):
    """A block of one patch is its own query: its union is its own list, so block mode gives token mode's output."""
    batch, lay = LAYOUTS["vggt-S5-B2-anchor4"]
    q, k, v, dino = random_inputs(batch, lay, torch.float32, 0)
    token, block = (run_layer(LayerPlan([DinoTopK(topk=2, source=source, mode=mode, block=1)] * NUM_HEADS), q, k, v,
                              KernelContext(lay, dino), backend="reference") for mode in ("token", "block"))
    torch.testing.assert_close(block, token, rtol=0, atol=0)


def test_dino_source_without_features_fails_loudly():
    batch, lay = LAYOUTS["vggt-S3-B2"]
    q, k, v, _ = random_inputs(batch, lay, torch.float32, 0)
    with pytest.raises(RuntimeError, match="no DINO features"):
        run_layer(LayerPlan([DinoTopK()] * NUM_HEADS), q, k, v, KernelContext(lay), backend="reference")


def test_dino_features_of_the_wrong_shape_are_rejected():
    batch, lay = LAYOUTS["vggt-S3-B2"]
    q, k, v, dino = random_inputs(batch, lay, torch.float32, 0)
    with pytest.raises(ValueError, match="features cover 2 frames"):
        run_layer(LayerPlan([DinoTopK()] * NUM_HEADS), q, k, v, KernelContext(lay, dino[:, :2]),
                  backend="reference")


# ---- FLOP costs -------------------------------------------------------------------------------------------------
def _exact_cost(spec) -> bool:
    """Kinds whose spec counts exactly the pairs they compute: dense, skip, anchor frame, own frame, token-wise
    dino_topk, and stride / q-probe without kept tokens (whose count is an upper bound: they may overlap)."""
    if isinstance(spec, (Stride, QProbeTopK)):
        return not (spec.keep_special or spec.keep_anchor)
    if isinstance(spec, DinoTopK):
        return spec.mode == "token"
    return isinstance(spec, (Dense, Skip, AnchorFrame, OwnFrame))


@pytest.mark.parametrize("layout_name", LAYOUTS)
@pytest.mark.parametrize("spec", SPECS, ids=lambda s: s.label)
def test_flops_count_the_allowed_pairs(spec, layout_name):
    _, lay = LAYOUTS[layout_name]
    n, d = lay.num_tokens, HEAD_DIM
    flops = spec.flops(lay, d)
    if isinstance(spec, BroadcastAnchor):
        t, s, g = lay.tokens_per_frame, lay.num_frames, lay.global_tokens
        # the oracle's matmuls: q_a·k_aᵀ once, A·V_f per frame (2 FLOPs per multiply-add), dense global rows
        assert flops == 2 * t * t * d + s * 2 * t * t * d + 4 * g * n * d
        return
    if isinstance(spec, Skip):
        assert flops == 0
        return
    _, _, _, _, allowed = tie_free_case(spec, 1, lay, torch.float32)
    pairs = int(allowed[0, 0].sum())
    if isinstance(spec, QProbeTopK):
        flops -= 2 * n * d  # the q̄·Kᵀ scoring
    if _exact_cost(spec):
        assert flops == 4 * pairs * d
    else:
        assert flops >= 4 * pairs * d


def test_dense_flops():
    lay = TokenLayout(4, (5, 6), special_before=5)
    assert Dense().flops(lay, 64) == 4 * lay.num_tokens ** 2 * 64


# ---- specs --------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("spec", SPECS, ids=lambda s: s.label)
def test_spec_dict_round_trip(spec):
    assert spec_from_dict(spec.to_dict()) == spec


def test_labels_are_unique():
    assert len({spec.label for spec in SPECS}) == len(set(SPECS))


@pytest.mark.parametrize("data, message", [
    ({"stride": 4}, "expected a mapping with a 'kind' key"),
    ("stride", "expected a mapping with a 'kind' key"),
    ({"kind": "strided"}, "unknown kernel kind 'strided'"),
    ({"kind": "stride", "stride": 4, "step": 2}, "unknown parameter 'step' for kind 'stride'"),
    ({"kind": "dense", "stride": 4}, "unknown parameter 'stride' for kind 'dense'"),
    ({"kind": "stride", "stride": "4"}, r"where\.stride: expected int, got '4'"),
    ({"kind": "stride", "stride": True}, r"where\.stride: expected int, got True"),
    ({"kind": "stride", "stride": 4.0}, r"where\.stride: expected int"),
    ({"kind": "stride", "stride": 4, "keep_special": 1}, r"where\.keep_special: expected bool, got 1"),
    ({"kind": "dino_topk", "mode": 3}, r"where\.mode: expected str"),
    ({"kind": "stride", "stride": None}, r"where\.stride: expected int"),
    ({"kind": "stride"}, "kind 'stride' needs parameter"),
    ({"kind": "stride", "stride": 4, "offset": 4}, "offset must be in"),
    ({"kind": "stride", "stride": 0}, "stride must be >= 1"),
    ({"kind": "qprobe_topk"}, "set exactly one of topk and stride"),
    ({"kind": "qprobe_topk", "topk": 8, "stride": 4}, "set exactly one of topk and stride"),
    ({"kind": "dino_topk", "mode": "tile"}, "mode must be 'token' or 'block'"),
    ({"kind": "dino_topk", "source": "clip"}, "source must be 'dino' or 'qk'"),
    ({"kind": "dino_topk", "topk": 0}, "topk must be >= 1"),
])
def test_spec_from_dict_errors(data, message):
    with pytest.raises(ValueError, match=message) as info:
        spec_from_dict(data, where="where")
    assert str(info.value).startswith("where")


def test_qprobe_none_is_an_unset_choice():
    assert spec_from_dict({"kind": "qprobe_topk", "topk": None, "stride": 4}) == QProbeTopK(stride=4)
