"""Planted-structure study: synthetic global-attention Q/K/V with known head types, to check that the profiler and
the kernels recover what was planted. Head types and their kernel families: docs/design.md, "Planted-structure
study".
"""
from __future__ import annotations

import collections
import math
from dataclasses import dataclass
from typing import Sequence

import torch

from saf3r_kernels import Dense, DinoTopK, KernelContext, LayerPlan, TokenLayout, run_layer

from saf3r_adapters.core.profile import Profile
from saf3r_adapters.profiling.profiler import profile_qkv

HEAD_TYPES = ("anchor", "fixed_position", "own_frame", "vertical", "correspondence", "scanning")
FAMILY_OF_TYPE = {"anchor": "position", "fixed_position": "position", "own_frame": "position",
                  "vertical": "vertical", "correspondence": "correspondence", "scanning": "scanning"}
FAMILY_OF_KIND = {"anchor_frame": "position", "own_frame": "position", "broadcast_anchor": "position",
                  "qprobe_topk": "vertical", "dino_topk": "correspondence", "stride": "scanning"}
NUM_SALIENT = 8
"""Salient keys of a vertical-line head."""
SCAN_LOGIT_STD, SCAN_FRAME_SHIFT, SCAN_NOISE = 0.1, 0.1, 0.05
"""Scanning heads: logit spread (near-uniform attention); value shift per frame and per-token noise, relative to the
smooth positional component."""


@dataclass
class PlantedScene:
    """One synthetic scene.

    Attributes:
        layout: the token layout (one batch element).
        head_types: ``[L][H]`` planted type of every head.
        layers: per global layer ``(q, k, v)``, each ``[1, H, N, D]`` float32.
        dino_features: ``[1, S, P, C]`` DINO-like patch features.
        matches: ``[S, P, S]`` the patch index, in frame g, of the match of patch p of frame f.
    """

    layout: TokenLayout
    head_types: list[list[str]]
    layers: list[tuple[torch.Tensor, torch.Tensor, torch.Tensor]]
    dino_features: torch.Tensor
    matches: torch.Tensor

    @property
    def num_heads(self) -> int:
        return len(self.head_types[0])

    @property
    def head_dim(self) -> int:
        return self.layers[0][0].shape[-1]

    def as_profiler_scene(self):
        """``(layout, dino_features, layers)`` as :func:`saf3r_adapters.profiling.profiler.profile_qkv` takes it."""
        return self.layout, self.dino_features, self.layers


def mixed_head_types(num_layers: int, heads_per_type: int, types: Sequence[str] = HEAD_TYPES,
                     seed: int = 0) -> list[list[str]]:
    """``[L][H]`` head types, ``heads_per_type`` of each type in every layer, shuffled within each layer."""
    gen = torch.Generator().manual_seed(seed)
    layers = []
    for _ in range(num_layers):
        row = [t for t in types for _ in range(heads_per_type)]
        layers.append([row[i] for i in torch.randperm(len(row), generator=gen).tolist()])
    return layers


def planted_scene(head_types: Sequence[Sequence[str]], num_frames: int = 16, grid: tuple[int, int] = (8, 8),
                  special: int = 1, head_dim: int = 64, dino_dim: int = 64, gap: float = 30.0,
                  dino_noise: float = 0.2, qk_noise: float = 0.0, seed: int = 0) -> PlantedScene:
    """Generate a scene with the given ``[L][H]`` head types (see the module docstring).

    ``head_dim`` must exceed ``num_frames`` (position heads put a one-hot frame code in ``num_frames`` channels).
    """
    unknown = {t for row in head_types for t in row} - set(HEAD_TYPES)
    if unknown:
        raise ValueError(f"unknown head type(s) {sorted(unknown)} (known: {', '.join(HEAD_TYPES)})")
    if head_dim <= num_frames:
        raise ValueError(f"head_dim ({head_dim}) must exceed num_frames ({num_frames})")
    gen = torch.Generator().manual_seed(seed)
    layout = TokenLayout(num_frames, grid, special_before=special)
    s, p, t, n, d = num_frames, layout.num_patches, layout.tokens_per_frame, layout.num_tokens, head_dim
    frame = torch.arange(n) // t
    slot = torch.arange(n) % t
    patch_pos = layout.patch_index().flatten()  # sequence position of patch (f, p), frame-major
    # Frame f shows scene point perm[f, p] at patch p.
    perm = torch.stack([torch.randperm(p, generator=gen) for _ in range(s)])
    where = torch.argsort(perm, dim=1)  # where[f, point] = patch of frame f showing the point
    matches = torch.stack([where[:, perm[f]].T for f in range(s)])  # [S, P, S]
    point = torch.full((n,), -1, dtype=torch.long)
    point[patch_pos] = perm.flatten()

    def unit_rows(rows: int, dim: int) -> torch.Tensor:
        """Orthonormal rows when rows <= dim, else random unit vectors."""
        x = torch.randn(max(rows, dim), dim, generator=gen)
        if rows <= dim:
            return torch.linalg.qr(x.T).Q.T[:rows]
        return torch.nn.functional.normalize(x[:rows], dim=-1)

    def pattern(rows: int, dim: int) -> torch.Tensor:
        """Vectors whose pairwise dot products are ~N(0, 1) (a random attention pattern of unit logit spread)."""
        return torch.randn(rows, dim, generator=gen) * dim ** -0.25

    scale = d ** 0.25  # (scale·x)·(scale·y)/√D = x·y: build logits directly as dot products
    root_gap = math.sqrt(gap)
    e0 = torch.zeros(d)
    e0[0] = 1.0
    anchor = frame == layout.anchor_frame
    point_code = unit_rows(p, d)
    dino_code = unit_rows(p, dino_dim)
    layers = []
    for row in head_types:
        q = torch.zeros(len(row), n, d)
        k = torch.zeros(len(row), n, d)
        v = torch.randn(len(row), n, d, generator=gen)
        for h, kind in enumerate(row):
            if kind in ("anchor", "vertical"):
                # Logit gap on a shared direction e0 (channel 0), positional pattern in the other channels.
                key_set = anchor if kind == "anchor" else _salient(layout, gen)
                z_q, z_k = pattern(n, d - 1), pattern(n, d - 1)
                q[h, :, 0], q[h, :, 1:] = root_gap, z_q
                k[h, :, 0], k[h, :, 1:] = root_gap * key_set.float(), z_k
            elif kind in ("fixed_position", "own_frame"):
                # One-hot frame code in the last S channels (own-frame gap), pattern in the others.
                code = torch.zeros(n, s)
                code[torch.arange(n), frame] = root_gap
                rows = t if kind == "fixed_position" else n
                z_q, z_k = pattern(rows, d - s), pattern(rows, d - s)
                if kind == "fixed_position":
                    z_q, z_k = z_q[slot], z_k[slot]
                q[h] = torch.cat([z_q, code], dim=1)
                k[h] = torch.cat([z_k, code], dim=1)
            elif kind == "correspondence":
                # Point code scaled to the gap; noise of per-channel std σ = qk_noise / √(2·gap) puts ~N(0, qk_noise²)
                # on the logits (cross terms), independently per head.
                patch = point >= 0
                sigma = qk_noise / math.sqrt(2 * gap)
                for x in (q, k):
                    noise = torch.randn(int(patch.sum()), d, generator=gen) * sigma
                    x[h, patch] = root_gap * point_code[point[patch]] + noise
                q[h, ~patch] = pattern(int((~patch).sum()), d)
            else:  # scanning
                q[h] = pattern(n, d) * math.sqrt(SCAN_LOGIT_STD)
                k[h] = pattern(n, d) * math.sqrt(SCAN_LOGIT_STD)
                v[h] = _smooth_values(layout, frame, slot, d, gen)
        layers.append(((q * scale)[None], (k * scale)[None], v[None]))
    dino = dino_code[perm.flatten()] + torch.randn(s * p, dino_dim, generator=gen) * (dino_noise / math.sqrt(dino_dim))
    return PlantedScene(layout, [list(r) for r in head_types], layers, dino.view(1, s, p, dino_dim), matches)


def _salient(layout: TokenLayout, gen: torch.Generator) -> torch.Tensor:
    """Boolean ``[N]``: NUM_SALIENT random patch tokens outside the anchor frame."""
    patches = layout.patch_index()
    others = torch.cat([patches[f] for f in range(layout.num_frames) if f != layout.anchor_frame])
    mask = torch.zeros(layout.num_tokens, dtype=torch.bool)
    mask[others[torch.randperm(others.numel(), generator=gen)[:NUM_SALIENT]]] = True
    return mask


def _smooth_values(layout, frame, slot, d, gen) -> torch.Tensor:
    """``[N, D]`` values of a scanning head: a mean, a low-frequency function of the grid position (patch tokens
    only: special tokens have no grid position), a small shift per frame and a little noise."""
    rows, cols = layout.grid
    cell = slot - layout.special_before
    is_patch = (cell >= 0) & (cell < layout.num_patches)
    r = (cell.clamp(0, layout.num_patches - 1) // cols).float() / rows
    c = (cell.clamp(0, layout.num_patches - 1) % cols).float() / cols
    freq = torch.randint(0, 3, (2, d), generator=gen).float()
    phase = torch.rand(d, generator=gen) * 2 * math.pi
    smooth = torch.cos(2 * math.pi * (r[:, None] * freq[0] + c[:, None] * freq[1]) + phase) * is_patch[:, None]
    mean = torch.randn(d, generator=gen)
    shift = torch.randn(layout.num_frames, d, generator=gen)[frame] * SCAN_FRAME_SHIFT
    return mean + smooth + shift + torch.randn(layout.num_tokens, d, generator=gen) * SCAN_NOISE


# ---- the study ------------------------------------------------------------------------------------------------
def profile_planted(scenes: Sequence[PlantedScene], sparsity: float = 0.85, candidates=None,
                    dino_sources: Sequence[str] = ("dino", "qk")) -> Profile:
    """Profile planted scenes with the same search as :func:`saf3r_adapters.profile_model`."""
    first = scenes[0]
    return profile_qkv((scene.as_profiler_scene() for scene in scenes), len(first.layers), first.num_heads,
                       first.head_dim, sparsity, candidates, dino_sources, adapter="synthetic", model="planted",
                       description=f"{len(scenes)} planted scene(s)", backend="reference")


def confusion(profile: Profile, head_types: Sequence[Sequence[str]]) -> dict[str, collections.Counter]:
    """``{planted type: Counter(chosen kernel kind)}``."""
    table = {t: collections.Counter() for t in HEAD_TYPES}
    for kinds, types in zip(profile.kinds(), head_types):
        for kind, planted in zip(kinds, types):
            table[planted][kind] += 1
    return {t: c for t, c in table.items() if c}


def family_accuracy(profile: Profile, head_types: Sequence[Sequence[str]]) -> float:
    """Share of heads whose chosen kernel is of the planted type's family."""
    pairs = [(kind, planted) for kinds, types in zip(profile.kinds(), head_types) for kind, planted in zip(kinds, types)]
    return sum(FAMILY_OF_KIND.get(kind) == FAMILY_OF_TYPE[planted] for kind, planted in pairs) / len(pairs)


def source_study(scene: PlantedScene, topk: int = 4) -> dict[str, float]:
    """Mean NMSE over the scene's correspondence heads of ``dino_topk(topk)`` with each index source.

    - ``"dino"``: cosine Top-K of the DINO features (one index per input, shared by every head);
    - ``"qk_first"``: the first correspondence head's q·k Top-K, reused by the later ones — what ``patch()`` runs
      for a profile whose correspondence heads use ``source="qk"`` (one context for the whole forward);
    - ``"qk_own"``: each head's own q·k Top-K (a bound, which inference never runs: its heads share one index, and
      the profiler scores ``source="qk"`` with that shared index).
    """
    ctx_dino = KernelContext(scene.layout, scene.dino_features)
    ctx_first = KernelContext(scene.layout)
    sums = collections.Counter()
    count = 0
    for (q, k, v), types in zip(scene.layers, scene.head_types):
        heads = [h for h, t in enumerate(types) if t == "correspondence"]
        if not heads:
            continue
        index = torch.tensor(heads)
        qh, kh, vh = (x.index_select(1, index) for x in (q, k, v))
        dense = run_layer(LayerPlan([Dense()] * len(heads)), qh, kh, vh, ctx_dino)
        plan = LayerPlan([DinoTopK(topk=topk, source="qk")] * len(heads))
        outs = {
            "dino": run_layer(LayerPlan([DinoTopK(topk=topk, source="dino")] * len(heads)), qh, kh, vh, ctx_dino),
            "qk_first": run_layer(plan, qh, kh, vh, ctx_first),
            "qk_own": torch.cat([run_layer(LayerPlan(plan.specs[:1]), *(x[:, i:i + 1] for x in (qh, kh, vh)),
                                           KernelContext(scene.layout)) for i in range(len(heads))], dim=1),
        }
        ref = dense.square().sum(dim=(0, 2, 3))
        for name, out in outs.items():
            sums[name] += float(((out - dense).square().sum(dim=(0, 2, 3)) / ref).sum())
        count += len(heads)
    if not count:
        raise ValueError("source_study: the scene has no correspondence heads")
    return {name: sums[name] / count for name in ("dino", "qk_first", "qk_own")}

