"""Offline head profiling: which kernel every global-attention head gets, by each candidate's per-head NMSE against
the dense output under a FLOP or time budget (:func:`profile_model`, :func:`profile_qkv`, :class:`HeadSearch`).
The search is described in docs/design.md, "Head profiling".
"""
from __future__ import annotations

import contextlib
import itertools
import math
import sys
import time
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Sequence

import torch
from torch import nn

from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelContext, KernelSpec, LayerPlan,
                           OwnFrame, QProbeTopK, Stride, TokenLayout, built_from_qk, run_layer)
from saf3r_kernels.dispatch import implementation
from saf3r_kernels.kinds import bytes_per_head

from saf3r_adapters.core.adapter import Adapter
from saf3r_adapters.profiling.calibration import CalibrationScene
from saf3r_adapters.core.errors import Saf3rError
# layout_from_dict is re-exported: callers import it from here.
from saf3r_adapters.profiling.latency import LatencyTable, layout_from_dict, layout_to_dict  # noqa: F401
from saf3r_adapters.core.loading import uniform_profile
from saf3r_adapters.core.patching import PatchHandle
from saf3r_adapters.core.profile import Profile, provenance
from saf3r_adapters.core.registry import get_registry

DINO_TOPK_VALUES = (4, 16, 64)
"""Per-frame Top-K values of the ``dino_topk`` candidates, for each index source (those within the budget are kept).
Each value is an index of its own (and a Triton specialization of the fast Top-K kernel), built once per input (a
pass over all patch pairs) and shared by every head of that value and source."""
COARSER_STEPS = 5
"""Stride and q-probe candidates: the baseline stride times 2⁰ (q-probe only), 2¹, …, 2⁵, as the original profiler."""
TIE_RTOL = 0.10
"""Relative tie tolerance: a candidate within 10 % of the best NMSE ties with it. A choice, not a measurement: a
10 % difference in one head's error is a small change of the layer's output error (one head of H, before the
output projection and the residual), while the cheaper kernel's saving is certain."""
TIE_ATOL = 1e-5
"""Absolute tie tolerance: NMSEs within 1e-5 of the best tie whatever their ratio. Inference runs in bf16, whose
rounding of the output alone (unit roundoff u = 2⁻⁸, error uniform in ±u·|x|) has NMSE u²/3 ≈ 5e-6; the dense and
the sparse output are both rounded, so NMSE differences below ~1e-5 do not show at inference. A best NMSE below it
is a near-exact head (every kernel that close is exact to bf16)."""
BUDGETS = ("flops", "time")
AUTO_BUDGET = "auto"
"""The entry points' default budget: ``"time"`` on a CUDA device (the card's latency table: shipped, cached, or
measured once and cached), ``"flops"`` elsewhere (a CPU has no latency that predicts a GPU's). On a GPU the FLOP
budget admits kernels far slower than the baseline (DINO Top-K in token mode runs at 22-62x its FLOP share), so a
profile made under it may run slower than the uniform stride it was meant to beat."""
CHUNK_BYTES = 1 << 30
"""Memory one candidate call may hold (the reference kernels' score blocks, the fast kernels' outputs); sets how many
heads are scored together."""

CandidateSource = Sequence[KernelSpec] | Callable[[Stride, TokenLayout, int, Sequence[str]], Sequence[KernelSpec]]


# ---- budget and candidates -----------------------------------------------------------------------------------
def resolve_budget(budget: str, device: torch.device | str) -> str:
    """``budget`` (one of :data:`BUDGETS` or :data:`AUTO_BUDGET`) as the search uses it, on ``device``."""
    if budget == AUTO_BUDGET:
        return "time" if torch.device(device).type == "cuda" else "flops"
    if budget not in BUDGETS:
        raise Saf3rError(f"budget must be one of {', '.join((*BUDGETS, AUTO_BUDGET))}, got {budget!r}")
    return budget


def search_budget(budget: str, device: torch.device | str | None, latency: LatencyTable | None = None,
                  backend: str = "auto") -> tuple[str, LatencyTable | None]:
    """``(budget, latency)`` a search on ``device`` runs with: the budget resolved (:func:`resolve_budget`; no
    device: as on the CPU) and, unless given, the device's latency table
    (:func:`saf3r_adapters.profiling.latency.latency_table`: measured now if there is none and the budget is time;
    under flops only used, if found, for the record's time estimates). No device, no table is looked up."""
    budget = resolve_budget(budget, device if device is not None else "cpu")
    if latency is None and device is not None:
        from saf3r_adapters.profiling.latency import latency_table

        latency = latency_table(device, measure=budget == "time", backend=backend)
    return budget, latency


def baseline_stride(layout: TokenLayout, head_dim: int, sparsity: float) -> Stride:
    """The uniform-stride baseline: the smallest stride whose FLOP cost on ``layout`` leaves at least ``sparsity``.

    It keeps the special tokens and the anchor frame, as the original SAF3R base stride does. On layouts too small
    for that (few frames: the anchor frame alone is above the budget) it drops the anchor frame, then the special
    tokens. Raises :class:`Saf3rError` if even one key per query is above the budget.
    """
    if not 0.0 < sparsity < 1.0:
        raise Saf3rError(f"sparsity must be in (0, 1), got {sparsity}")
    budget = (1.0 - sparsity) * Dense().flops(layout, head_dim)
    for keep_special, keep_anchor in ((True, True), (True, False), (False, False)):
        def cost(stride):
            return Stride(stride, keep_special=keep_special, keep_anchor=keep_anchor).flops(layout, head_dim)

        n = layout.num_tokens
        if cost(n) > budget:
            continue
        lo, hi = 1, n  # cost is non-increasing in the stride: binary search the smallest one within budget
        while lo < hi:
            mid = (lo + hi) // 2
            lo, hi = (lo, mid) if cost(mid) <= budget else (mid + 1, hi)
        return Stride(lo, keep_special=keep_special, keep_anchor=keep_anchor)
    raise Saf3rError(f"sparsity {sparsity} cannot be reached on the calibration layout ({layout}): even one key "
                     "per query costs more; use more frames or a larger resolution, or a lower sparsity")


def default_candidates(baseline: Stride, layout: TokenLayout, head_dim: int,
                       dino_sources: Sequence[str] = ("dino", "qk")) -> list[KernelSpec]:
    """The baseline, coarser strides, q-probe Top-K (stride form), DINO Top-K per source, and the static patterns;
    only those whose cost does not exceed the baseline's are returned, the baseline first."""
    budget = baseline.flops(layout, head_dim)
    n = layout.num_tokens
    keep = dict(keep_special=baseline.keep_special, keep_anchor=baseline.keep_anchor)
    specs: list[KernelSpec] = [baseline]
    specs += [Stride(baseline.stride << j, **keep) for j in range(1, COARSER_STEPS + 1) if baseline.stride << j <= n]
    # q-probe keeps N // stride keys plus the q̄·k scoring: its stride-s form can cost a little more than stride s,
    # so the densest q-probe candidate is the smallest stride >= s that fits.
    first = baseline.stride
    while first <= n and QProbeTopK(stride=first, **keep).flops(layout, head_dim) > budget:
        first += 1
    specs += [QProbeTopK(stride=first << j, **keep) for j in range(COARSER_STEPS + 1) if first << j <= n]
    specs += [DinoTopK(topk=k, source=source) for source in dino_sources for k in DINO_TOPK_VALUES
              if k <= layout.num_patches]
    specs += [AnchorFrame(), OwnFrame(), BroadcastAnchor()]
    return within_budget(specs, budget, lambda spec: spec.flops(layout, head_dim))[0]


def within_budget(specs: Iterable[KernelSpec], budget: float,
                  cost: Callable[[KernelSpec], float]) -> tuple[list[KernelSpec], list[KernelSpec]]:
    """``(kept, dropped)``: the distinct specs by ``cost(spec) <= budget``, order kept."""
    kept, dropped = [], []
    for spec in dict.fromkeys(specs):
        (kept if cost(spec) <= budget else dropped).append(spec)
    return kept, dropped


# ---- the search -----------------------------------------------------------------------------------------------
class HeadSearch:
    """Streaming per-head NMSE of candidate kernels against dense attention, and the budgeted per-head choice.

    Call :meth:`score` once per scene and global layer, in layer order, with the layer's q, k, v ``[B, H, N, D]``
    (after the model's q/k norm and RoPE), its dense output and the scene's :class:`KernelContext` (one context for
    all layers of a scene, as at inference); then :meth:`to_profile`.

    Args:
        num_layers, num_heads, head_dim: the model's global-attention shape.
        sparsity: the target; sets the baseline stride (the uniform stride with that FLOP sparsity).
        candidates: kernels to try: a list of specs (the baseline is added, specs over the budget are dropped), or
            ``fn(baseline, layout, head_dim, dino_sources) -> specs``; default :func:`default_candidates` (those
            within the baseline's FLOPs; under the time budget, those also within its estimated time).
        dino_sources: the ``dino_topk`` sources the default candidates use (``"dino"`` needs DINO features).
        layout: the calibration layout the budget is computed on; default the first scored scene's.
        backend: kernel backend for :func:`saf3r_kernels.run_layer` (``"auto"``: fast kernels on CUDA, else the
            PyTorch reference).
        chunk_bytes: memory bound that sets how many heads one candidate call scores together.
        time_candidates: record each candidate's scoring time (synchronizing CUDA around it) in
            ``search["candidate_seconds"]``.
        budget: ``"flops"``: every candidate costs at most the baseline's FLOPs (``spec.flops``: the attention of
            each head; per-input DINO index builds are not counted); ``"time"``: at most its estimated time from
            ``latency`` (a :class:`~saf3r_adapters.profiling.latency.LatencyTable`), and the profile's estimated
            global-attention time, per-input DINO index builds included, at most the baseline's.
        latency: the latency table (required for ``budget="time"``; with ``"flops"`` it adds time estimates to
            the record).
        qk_index_owner: ``(global layer, head)`` whose q·k builds the shared index of ``dino_topk(source="qk")``.

    Shared q·k index (:class:`~saf3r_kernels.DinoTopK` ``source="qk"``): at inference, the first head of the
    forward that runs ``dino_topk(source="qk", topk=K)`` builds the per-frame Top-K index from its own q·k and
    every later such head reuses it. The search scores these candidates exactly so: only at heads from
    ``qk_index_owner`` on (layer order, then head order), with the index built from the owner's q·k in the
    scene's shared context. A profile uses at most one q·k Top-K group, and only if the owner itself runs it (then
    the owner is the first such head, and every later one gets the index it was scored with); the choice
    (:meth:`choose`) compares the profile without q·k DINO heads against, per Top-K, the one whose owner runs it.
    """

    def __init__(self, num_layers: int, num_heads: int, head_dim: int, sparsity: float = 0.85,
                 candidates: CandidateSource | None = None, dino_sources: Sequence[str] = ("dino", "qk"),
                 layout: TokenLayout | None = None, backend: str = "auto", chunk_bytes: int = CHUNK_BYTES,
                 time_candidates: bool = False, budget: str = "flops", latency: LatencyTable | None = None,
                 qk_index_owner: tuple[int, int] = (0, 0)):
        if not 0.0 < sparsity < 1.0:
            raise Saf3rError(f"sparsity must be in (0, 1), got {sparsity}")
        if budget not in BUDGETS:
            raise Saf3rError(f"budget must be one of {', '.join(BUDGETS)}, got {budget!r}")
        if budget == "time" and latency is None:
            raise Saf3rError("budget 'time' needs a latency table (saf3r_adapters.profiling.latency.latency_table)")
        owner_layer, owner_head = qk_index_owner
        if not (0 <= owner_layer < num_layers and 0 <= owner_head < num_heads):
            raise Saf3rError(f"qk_index_owner {qk_index_owner} is outside {num_layers} layers x {num_heads} heads")
        self.num_layers, self.num_heads, self.head_dim = num_layers, num_heads, head_dim
        self.sparsity, self.backend, self.chunk_bytes = sparsity, backend, chunk_bytes
        self.budget_kind, self.latency, self.qk_index_owner = budget, latency, (owner_layer, owner_head)
        self.dino_sources = tuple(dino_sources)
        self._candidate_source = candidates
        self.layout: TokenLayout | None = None
        self.device: torch.device | None = None  # of the scored q/k/v; the measured check runs there
        self.baseline: Stride | None = None
        self.candidates: list[KernelSpec] = []
        self.dropped: list[KernelSpec] = []
        self.unpriced: list[KernelSpec] = []
        self._nmse_sum: torch.Tensor | None = None  # [L, H, C] float64
        self._count = torch.zeros(num_layers, dtype=torch.long)
        self.candidate_seconds: dict[str, float] | None = {} if time_candidates else None
        self.first_score_s: float | None = None
        self.score_s = 0.0
        self.dense_s = 0.0  # the dense attention the scores are read against (timed with the candidates)
        if layout is not None:
            self._setup(layout)

    # ---- setup --------------------------------------------------------------------------------------------------
    def _setup(self, layout: TokenLayout) -> None:
        self.layout = layout
        self.baseline = baseline_stride(layout, self.head_dim, self.sparsity)
        source = self._candidate_source
        if source is None:
            specs = default_candidates(self.baseline, layout, self.head_dim, self.dino_sources)
        elif callable(source):
            specs = list(source(self.baseline, layout, self.head_dim, self.dino_sources))
        else:
            specs = list(source)
        for spec in specs:
            if not isinstance(spec, KernelSpec):
                raise Saf3rError(f"profiler candidates must be kernel specs, got {spec!r}")
        self.unpriced = []
        if self.budget_kind == "time":
            # A kernel the table has no latency for cannot be held to a time budget: not a candidate (recorded).
            if not self.latency.prices(self.baseline):
                raise Saf3rError(f"latency table {self.latency.describe()} has no stride entry for the baseline")
            self.unpriced = [spec for spec in dict.fromkeys(specs) if not self.latency.prices(spec)]
            specs = [spec for spec in specs if spec not in self.unpriced]
            if self.unpriced:
                print(f"saf3r: the latency table has no entry for {', '.join(s.label for s in self.unpriced)}; "
                      "left out of the time-budgeted search", file=sys.stderr, flush=True)
        self.candidates, self.dropped = within_budget([self.baseline, *specs], self.cost(self.baseline), self.cost)
        # Per candidate, once: FLOP share, estimated time share (None without a table), per-input build.
        self.flop_costs = [self.flop_cost(spec) for spec in self.candidates]
        try:
            self.time_costs = [self.time_cost(spec) for spec in self.candidates]
        except Saf3rError as exc:
            if self.budget_kind == "time":
                raise
            # Under the FLOP budget the table only adds estimates: one it cannot price them all with is left out.
            print(f"saf3r: profile without time estimates: {exc}", file=sys.stderr, flush=True)
            self.latency = None
            self.time_costs = [None] * len(self.candidates)
        self.build_costs = [self.latency.build_heads(spec) if self.latency is not None else 0.0
                            for spec in self.candidates]
        self._nmse_sum = torch.zeros(self.num_layers, self.num_heads, len(self.candidates), dtype=torch.float64)

    @property
    def budget(self) -> float:
        """FLOPs per head allowed on the calibration layout: the baseline's cost."""
        return self.baseline.flops(self.layout, self.head_dim)

    def flop_cost(self, spec: KernelSpec) -> float:
        """FLOPs of ``spec`` per head on the calibration layout, as a share of dense attention's."""
        return spec.flops(self.layout, self.head_dim) / Dense().flops(self.layout, self.head_dim)

    def time_cost(self, spec: KernelSpec) -> float | None:
        """Estimated time of ``spec`` per head on the calibration layout, as a share of dense attention's (None
        without a latency table)."""
        return None if self.latency is None else self.latency.time_ratio(spec, self.layout, self.head_dim)

    def cost(self, spec: KernelSpec) -> float:
        """The cost the budget is in: :meth:`flop_cost` or :meth:`time_cost`."""
        return self.time_cost(spec) if self.budget_kind == "time" else self.flop_cost(spec)

    def scoring_estimate(self) -> dict[str, float] | None:
        """What the latency table predicts the search's attention work costs per global layer of one scene, on the
        calibration layout (None without a table or before the layout is known): the dense reference, every
        candidate on the heads it is scored on (:meth:`available`), and each per-input index build once per scene,
        spread over the layers. ``dense_layers`` is that work in dense layers, ``dense_layer_s`` a dense layer's
        time (the table's, scaled by dense FLOPs to this layout), ``layer_scene_s`` their product. The model's own
        forward beyond global attention is not in it.

        Why: how long a search takes is known before it runs. On run 4's H200 table, the FLOP budget's 21
        candidates at 128 frames of 37×37 come to 9.4 dense layers, 2.85 s, where that run measured 2.93 s a
        layer-scene (BENCHMARKS.md)."""
        if self.latency is None or self.layout is None:
            return None
        heads = self.num_heads * self.num_layers
        scored = sum(self.time_costs[c] * sum(len(range(self.num_heads)[self.available(layer, c)])
                                              for layer in range(self.num_layers)) / heads
                     for c in range(len(self.candidates)))
        dense_layers = 1.0 + scored + self.latency.index_builds(self.candidates) / heads
        dense_layer_s = self.latency.dense_time(self.layout, self.num_heads, self.head_dim)
        return {"dense_layers": _round(dense_layers), "dense_layer_s": _round(dense_layer_s),
                "layer_scene_s": _round(dense_layers * dense_layer_s)}

    def available(self, layer: int, c: int) -> slice:
        """Heads of ``layer`` where candidate ``c`` can be scored as it runs: all, except for q·k DINO candidates
        (only from the index owner on: the owner layer's heads from the owner head, the later layers' all)."""
        if not built_from_qk(self.candidates[c].index_key):
            return slice(0, self.num_heads)
        owner_layer, owner_head = self.qk_index_owner
        if layer < owner_layer:
            return slice(0, 0)
        return slice(owner_head if layer == owner_layer else 0, self.num_heads)

    # ---- scoring ------------------------------------------------------------------------------------------------
    def score(self, layer: int, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, dense: torch.Tensor,
              ctx: KernelContext) -> None:
        """Accumulate one scene's per-head NMSE of every candidate at global layer ``layer``.

        Args:
            q, k, v: ``[B, H, N, D]``; dense: ``[B, H, N, D]`` the exact dense attention output.
            ctx: the scene's context (layout, DINO features, the per-input index cache shared by its layers).
        """
        start = time.perf_counter()
        if self.layout is None:
            self._setup(ctx.layout)
        self.device = q.device
        if not 0 <= layer < self.num_layers:
            raise Saf3rError(f"profiler: global layer {layer} out of range (0..{self.num_layers - 1})")
        b, h, n, d = q.shape
        if (h, d) != (self.num_heads, self.head_dim):
            raise Saf3rError(f"profiler: global layer {layer} has {h} heads of dim {d}, expected "
                             f"{self.num_heads} of dim {self.head_dim}")
        err = torch.full((h, len(self.candidates)), math.nan, dtype=torch.float64)
        ref = dense.float().square().sum(dim=(0, 2, 3)).double().cpu()  # [H]
        for c, spec in enumerate(self.candidates):
            heads = self.available(layer, c)
            clock = self._clock(q)
            try:
                step = self._heads_per_chunk(spec, q, b, n, d)
                # Chunks start at the first available head: a q·k DINO chunk that builds the shared index builds
                # it from its first head, the owner.
                for h0 in range(heads.start, heads.stop, step):
                    chunk = slice(h0, min(heads.stop, h0 + step))
                    err[chunk, c] = self._squared_error(spec, *(x[:, chunk] for x in (q, k, v, dense)), ctx)
            except (RuntimeError, ValueError) as exc:
                raise Saf3rError(f"profiler: candidate {spec.label} failed at global layer {layer}: {exc}") from None
            if self.candidate_seconds is not None:
                self.candidate_seconds[spec.label] = self.candidate_seconds.get(spec.label, 0.0) + (
                    self._clock(q) - clock)
        ref = ref[:, None]
        ratio = torch.where(ref > 0, err / ref.clamp_min(1e-300), torch.where(err > 0, math.inf, 0.0))
        self._nmse_sum[layer] += torch.where(err.isnan(), 0.0, ratio)  # unavailable heads stay unscored
        self._count[layer] += 1
        if q.is_cuda:
            torch.cuda.synchronize(q.device)
        seconds = time.perf_counter() - start
        self.score_s += seconds
        if self.first_score_s is None:  # the first layer compiles and autotunes the kernels (first calls)
            self.first_score_s = seconds

    def timed_dense(self, run: Callable[[], torch.Tensor], like: torch.Tensor) -> torch.Tensor:
        """``run()``, the layer's dense attention, timed into ``dense_s`` when candidates are timed: the yardstick
        their scoring time is read against (the latency table prices each at a share of it)."""
        clock = self._clock(like)
        out = run()
        if self.candidate_seconds is not None:
            self.dense_s += self._clock(like) - clock
        return out

    def _clock(self, q: torch.Tensor) -> float:
        if self.candidate_seconds is None:
            return 0.0
        if q.is_cuda:
            torch.cuda.synchronize(q.device)
        return time.perf_counter()

    def _squared_error(self, spec, q, k, v, dense, ctx) -> torch.Tensor:
        """``[Hc]`` ‖O_full − O_spec‖² per head of the chunk, the chunk run as inference runs it (one head
        group, the scene's context)."""
        out = run_layer(LayerPlan([spec] * q.shape[1]), q, k, v, ctx, self.backend)
        return (out.float() - dense.float()).square().sum(dim=(0, 2, 3)).double().cpu()

    def _heads_per_chunk(self, spec: KernelSpec, q: torch.Tensor, batch: int, num_tokens: int, head_dim: int) -> int:
        """Heads per candidate call within ``chunk_bytes``: the fast kernels hold O(N·D) per head (output and its
        fp32 error), the reference per-query kinds an fp32 score block of one query chunk (the kind table's rule)."""
        per_head = bytes_per_head(spec.kind, implementation(spec.kind, q, self.backend), batch, num_tokens, head_dim)
        return max(1, min(self.num_heads, self.chunk_bytes // per_head))

    # ---- selection ----------------------------------------------------------------------------------------------
    def mean_nmse(self) -> torch.Tensor:
        """``[L, H, C]`` NMSE per layer, head and candidate, averaged over the scenes scored; NaN where a candidate
        is not available (:meth:`available`)."""
        missing = [layer for layer in range(self.num_layers) if self._count[layer] == 0]
        if self._nmse_sum is None or missing:
            raise Saf3rError(f"profiler: global layer(s) {missing or list(range(self.num_layers))} were never "
                             "scored (no calibration scene reached them)")
        nmse = self._nmse_sum / self._count.view(-1, 1, 1).double()
        for layer in range(self.num_layers):
            for c in range(len(self.candidates)):
                heads = self.available(layer, c)
                nmse[layer, :heads.start, c] = math.nan
                nmse[layer, heads.stop:, c] = math.nan
        return nmse

    def choose(self) -> Selection:
        """The per-head choice (:class:`Selection`) under the tie rule and, for shared indices, the rule of the
        class docstring: every option (no q·k DINO group, or one group whose owner runs it; every subset of the
        DINO-feature groups) is selected head by head, options whose estimated total time exceeds the baseline's
        (``budget="time"``) are dropped, and the option with the lowest total NMSE is taken, ties (the head tie
        rule on the totals) to the lower total cost."""
        nmse = self.mean_nmse()
        values = torch.where(nmse.isnan(), math.inf, nmse).tolist()
        costs = self.time_costs if self.budget_kind == "time" else self.flop_costs
        groups = {}
        for c, spec in enumerate(self.candidates):
            group = spec.index_key
            if group is not None:
                groups.setdefault(group, []).append(c)
        qk_groups = [g for g in groups if built_from_qk(g)]
        dino_groups = [g for g in groups if not built_from_qk(g)]
        options = []
        for qk in [None, *qk_groups]:
            for r in range(len(dino_groups) + 1):
                for dino in itertools.combinations(dino_groups, r):
                    allowed = {g for g in (qk, *dino) if g is not None}
                    banned = {c for g, members in groups.items() if g not in allowed for c in members}
                    option = self._select(values, costs, banned, qk and groups[qk])
                    if option is not None:
                        options.append(option)
        baseline_total = self.num_layers * self.num_heads * self.cost(self.baseline)
        feasible = [o for o in options if self.budget_kind != "time" or o.total_time(self) <= baseline_total * (
            1 + 1e-12)]
        best = min(o.total_nmse for o in feasible)
        tied = [o for o in feasible if o.total_nmse <= best + max(TIE_RTOL * best, TIE_ATOL * o.num_heads)]
        return min(tied, key=lambda o: (o.total_cost(self), o.total_nmse))

    def _select(self, values, costs, banned: set[int], owner_group: list[int] | None) -> "Selection | None":
        """Head-by-head choice among the candidates not ``banned``; the q·k index owner restricted to
        ``owner_group`` when given (None if it cannot run any of them)."""
        owner = self.qk_index_owner if owner_group else None
        choice, reasons, best_of = [], [], []
        for layer, rows in enumerate(values):
            row, why, top = [], [], []
            for head, x in enumerate(rows):
                allowed = [c for c in range(len(x)) if c not in banned and math.isfinite(x[c])]
                if owner == (layer, head):
                    allowed = [c for c in owner_group if math.isfinite(x[c])]
                    if not allowed:
                        return None
                c, reason, best = select_head(x, costs, allowed)
                row.append(c)
                why.append("qk_index_owner" if owner == (layer, head) else reason)
                top.append(best)
            choice.append(row)
            reasons.append(why)
            best_of.append(top)
        return Selection(choice, reasons, best_of, values)

    def measure(self, profile: Profile, repeats: int = 3) -> dict[str, Any]:
        """Measure ``profile``'s global-attention time and the uniform baseline's on the scored device, at the
        calibration layout (:func:`~saf3r_adapters.profiling.latency.measure_global_attention`), and record both in
        ``profile.search["cost"]["measured"]`` (returned): the check that a time-budgeted profile runs within the
        baseline's time, on the card, and not only in the latency table's estimate."""
        from saf3r_adapters.profiling.latency import device_name, measure_global_attention

        if self.layout is None or self.device is None:
            raise Saf3rError("profiler: nothing was scored, so there is no calibration layout to measure on")
        baseline = [[self.baseline] * self.num_heads for _ in range(self.num_layers)]
        seconds = [measure_global_attention(layers, self.layout, self.head_dim, self.device, backend=self.backend,
                                            repeats=repeats) for layers in (profile.layers, baseline)]
        record = {"unit": "seconds of one forward's global attention on random q/k/v at the calibration layout "
                          f"(median of {repeats})",
                  "profile": float(f"{seconds[0]:.4g}"), "baseline": float(f"{seconds[1]:.4g}"),
                  "ratio": round(seconds[0] / seconds[1], 3) if seconds[1] > 0 else None,
                  "device": device_name(self.device), "backend": self.backend}
        profile.search["cost"]["measured"] = record
        return record

    def to_profile(self, adapter: str, model: str, calibration: dict[str, Any], made_by: str,
                   timing: dict[str, Any] | None = None) -> Profile:
        """The chosen profile, with the search record in ``Profile.search``."""
        nmse = self.mean_nmse()
        selection = self.choose()
        choice = selection.choice
        layers = [[self.candidates[c] for c in heads] for heads in choice]
        profile = Profile(adapter=adapter, model=model, num_heads=self.num_heads, layers=layers,
                          head_dim=self.head_dim, provenance=provenance(made_by))
        dense = Dense().flops(self.layout, self.head_dim)
        labels = [spec.label for spec in self.candidates]
        costs = self.time_costs if self.budget_kind == "time" else self.flop_costs
        used_qk = sorted({spec.topk for heads in layers for spec in heads if built_from_qk(spec.index_key)})
        profile.search = {
            "method": f"per-head lowest NMSE among kernels within the {self.budget_kind} budget of the "
                      "uniform-stride baseline",
            "metric": "nmse = |O_full - O_kernel|^2 / |O_full|^2 per head, mean over calibration scenes",
            "budget": self.budget_kind,
            "tie_rule": f"candidates with NMSE <= best + max({TIE_RTOL} * best, {TIE_ATOL}) tie; the lowest "
                        f"{self.budget_kind} cost wins. reason: clear (no other candidate within the tolerance), "
                        f"tie (several), near_exact (best NMSE <= {TIE_ATOL}: exact up to bf16 output rounding), "
                        "qk_index_owner (the head that builds the shared q.k index runs it)",
            "qk_index": {"owner": list(self.qk_index_owner), "topk_used": used_qk,
                         "rule": "dino_topk(source=qk) is scored from the owner head on, with the owner's q.k "
                                 "index, which inference builds at the owner (the first such head)"},
            "sparsity_target": self.sparsity,
            "sparsity": _round(profile.sparsity(self.layout, self.head_dim)),
            "layout": layout_to_dict(self.layout),
            "head_dim": self.head_dim,
            "calibration": calibration,
            "baseline": self.baseline.label,
            "budget_flops_per_head": self.budget,
            "dense_flops_per_head": dense,
            "cost": {
                "unit": "share of dense global attention on the calibration layout (all layers and heads)",
                "flops": {"profile": _round(selection.total_flops(self) / selection.num_heads),
                          "baseline": _round(self.flop_cost(self.baseline))},
                "time": None if self.latency is None else {
                    "profile": _round(selection.total_time(self) / selection.num_heads),
                    "baseline": _round(self.time_costs[0]),
                    "index_builds": _round(selection.build_time(self) / selection.num_heads),
                    "latency_table": self.latency.describe()},
            },
            "candidates": [{"name": label, "kernel": spec.to_dict(), "flops": _round(self.flop_costs[c]),
                            "time": None if self.latency is None else _round(self.time_costs[c]),
                            **({"index_build": _round(self.build_costs[c])}
                               if self.latency is not None and isinstance(spec, DinoTopK) else {})}
                           for c, (label, spec) in enumerate(zip(labels, self.candidates))],
            "over_budget": [spec.label for spec in self.dropped],
            "unpriced": [spec.label for spec in self.unpriced],
            "choice": {
                "reason": selection.reasons,
                "best": [[labels[c] for c in row] for row in selection.best],
                "best_nmse": [[_round(nmse[l, h, c]) for h, c in enumerate(row)] for l, row in enumerate(selection.best)],
                "cost": [[_round(costs[c]) for c in row] for row in choice],
            },
            **({"candidate_seconds": {k: round(v, 3) for k, v in self.candidate_seconds.items()},
                "dense_attention_s": round(self.dense_s, 3)}
               if self.candidate_seconds is not None else {}),
            "timing": {"first_layer_s": round(self.first_score_s or 0.0, 3),
                       "scoring_s": round(self.score_s, 3), **(timing or {})},
            "nmse": {
                "chosen": [[_round(nmse[l, h, c]) for h, c in enumerate(heads)] for l, heads in enumerate(choice)],
                "baseline": [[_round(x) for x in row] for row in nmse[:, :, 0].tolist()],
                "candidates": {label: [[_nullable(x) for x in row] for row in nmse[:, :, c].tolist()]
                               for c, label in enumerate(labels)},
            },
        }
        return profile


def select_head(nmse: Sequence[float], costs: Sequence[float], allowed: Sequence[int]) -> tuple[int, str, int]:
    """``(chosen, reason, best)`` for one head: ``best`` has the lowest NMSE among ``allowed`` candidates; every
    candidate within ``max(TIE_RTOL · best, TIE_ATOL)`` of it ties, and the cheapest tied one is chosen.

    ``reason``: ``"near_exact"`` when the best NMSE is itself below ``TIE_ATOL`` (the head is exact up to output
    rounding for every tied kernel), ``"tie"`` when other candidates are within the tolerance, else ``"clear"``."""
    best = min(allowed, key=lambda c: (nmse[c], costs[c], c))
    tolerance = max(TIE_RTOL * nmse[best], TIE_ATOL)
    tied = [c for c in allowed if nmse[c] <= nmse[best] + tolerance]
    chosen = min(tied, key=lambda c: (costs[c], nmse[c], c))
    reason = "near_exact" if nmse[best] <= TIE_ATOL else "tie" if len(tied) > 1 else "clear"
    return chosen, reason, best


@dataclass
class Selection:
    """One per-head choice: ``choice[l][h]`` candidate index, ``reasons[l][h]``, ``best[l][h]`` the lowest-NMSE
    candidate; ``values[l][h][c]`` the NMSE (inf where unavailable)."""

    choice: list[list[int]]
    reasons: list[list[str]]
    best: list[list[int]]
    values: list[list[list[float]]]

    @property
    def num_heads(self) -> int:
        return sum(len(row) for row in self.choice)

    @property
    def total_nmse(self) -> float:
        return sum(self.values[l][h][c] for l, row in enumerate(self.choice) for h, c in enumerate(row))

    def chosen(self) -> list[int]:
        return [c for row in self.choice for c in row]

    def total_flops(self, search: HeadSearch) -> float:
        return sum(search.flop_costs[c] for c in self.chosen())

    def build_time(self, search: HeadSearch) -> float:
        """Per-input index builds (once per DINO index group the choice uses), dense-head times (0 without a
        table)."""
        if search.latency is None:
            return 0.0
        return search.latency.index_builds(search.candidates[c] for c in self.chosen())

    def total_time(self, search: HeadSearch) -> float:
        """Estimated time of all heads, index builds included, in dense-head times (0 without a table)."""
        if search.latency is None:
            return 0.0
        return sum(search.time_costs[c] for c in self.chosen()) + self.build_time(search)

    def total_cost(self, search: HeadSearch) -> float:
        return self.total_time(search) if search.budget_kind == "time" else self.total_flops(search)


def _nullable(x) -> float | None:
    return None if math.isnan(x) else _round(x)


def _round(x) -> float:
    x = float(x)
    return x if not math.isfinite(x) or x == 0 else float(f"{x:.6g}")


# ---- entry points -------------------------------------------------------------------------------------------------
def profile_qkv(scenes: Iterable[tuple[TokenLayout, torch.Tensor | None, Iterable[tuple[torch.Tensor, ...]]]],
                num_layers: int, num_heads: int, head_dim: int, sparsity: float = 0.85,
                candidates: CandidateSource | None = None, dino_sources: Sequence[str] = ("dino", "qk"),
                adapter: str = "qkv", model: str = "qkv", description: str = "q/k/v given directly",
                backend: str = "auto", chunk_bytes: int = CHUNK_BYTES, time_candidates: bool = False,
                budget: str = AUTO_BUDGET, latency: LatencyTable | None = None,
                qk_index_owner: tuple[int, int] = (0, 0), progress: bool = False,
                measure_time: bool | None = None, device: torch.device | str | None = None) -> Profile:
    """Profile global attention from Q/K/V given directly.

    Args:
        scenes: per scene ``(layout, dino_features [B, S, P, C] or None, layers)`` with ``layers`` yielding
            ``(q, k, v)`` ``[B, H, N, D]`` for global layers 0..L-1 in order (a generator keeps one at a time).
        progress: a progress bar (scene × global layer) on stderr.
        measure_time: time the chosen profile and the baseline afterwards (:meth:`HeadSearch.measure`); default:
            with ``budget="time"``.
        budget: ``"flops"``, ``"time"`` or ``"auto"`` (:data:`AUTO_BUDGET`: time if ``device`` is CUDA).
        device: where the q/k/v are: picks the ``"auto"`` budget and, without ``latency``, the table
            (:func:`search_budget`). None: the FLOP budget for ``"auto"``, no table looked up.
        The other arguments are those of :class:`HeadSearch`.
    Returns:
        The chosen :class:`Profile` (adapter and model names as given), with its search record.
    """
    budget, latency = search_budget(budget, device, latency, backend)
    search = HeadSearch(num_layers, num_heads, head_dim, sparsity, candidates, dino_sources,
                        backend=backend, chunk_bytes=chunk_bytes, time_candidates=time_candidates, budget=budget,
                        latency=latency, qk_index_owner=qk_index_owner)
    dense_plan = LayerPlan([Dense()] * num_heads)
    clock = _Clock(search, scenes)
    bar = _progress(clock.steps(num_layers), progress)
    try:
        for i, (layout, dino_features, layers) in enumerate(scenes):
            bar.set_description(f"profiling scene {i}")
            ctx = KernelContext(layout, dino_features)  # one per scene, shared by its layers as at inference
            for layer, (q, k, v) in enumerate(layers):
                search.score(layer, q, k, v, search.timed_dense(lambda: run_layer(dense_plan, q, k, v, ctx, backend),
                                                                q), ctx)
                bar.update(1)
                if line := clock.estimate_note():
                    bar.note(line)
            bar.note(clock.scene_done(f"scene {i}"))
    finally:
        bar.close()
    profile = search.to_profile(adapter, model, {"description": description, "num_scenes": len(clock.scene_s)},
                                made_by="saf3r.profile_qkv", timing=clock.record())
    if (budget == "time") if measure_time is None else measure_time:
        search.measure(profile)
    return profile


def profile_model(model: nn.Module, calibration: Iterable, sparsity: float = 0.85,
                  candidates: CandidateSource | None = None, adapter: Adapter | str | None = None,
                  progress: bool = True, *, layout: TokenLayout | None = None, backend: str = "auto",
                  autocast_dtype: torch.dtype | None = None, description: str | None = None,
                  chunk_bytes: int = CHUNK_BYTES, time_candidates: bool = False, budget: str = AUTO_BUDGET,
                  latency: LatencyTable | None = None, qk_index_owner: tuple[int, int] = (0, 0),
                  measure_time: bool | None = None, lean_path: bool = True) -> Profile:
    """Profile the global-attention heads of ``model`` on calibration scenes.

    Args:
        model: an F3R model instance handled by an installed adapter (put in eval mode for the run).
        calibration: scenes, each a :class:`~saf3r_adapters.profiling.calibration.CalibrationScene`, an ``(args, kwargs)``
            pair for ``model(*args, **kwargs)``, or one tensor (``model(tensor)``, e.g. images ``[B, S, 3, H, W]``).
            Tensors are moved to the model's device.
        sparsity: target share of dense global-attention FLOPs skipped (0.75–0.95 typical).
        candidates: see :class:`HeadSearch`; by default the DINO-feature source is tried when the adapter has a
            DINO tap, the q·k source always.
        adapter: the adapter or its name; resolved from the model by default.
        progress: a progress bar (scene × global layer) on stderr.
        layout: the layout the FLOP budget and the sparsity are computed on; default the first scene's.
        backend: kernel backend for the candidates.
        autocast_dtype: run the forward under ``torch.autocast`` with this dtype (as inference would), e.g.
            ``torch.bfloat16`` on CUDA; None runs in the model's own precision.
        description: what the calibration set is, recorded in the profile.
        measure_time: time the chosen profile's global attention and the baseline's on the model's device
            afterwards, at the calibration layout (:meth:`HeadSearch.measure`, recorded in
            ``search["cost"]["measured"]``); default: with ``budget="time"``.
        budget: ``"flops"``, ``"time"``, or ``"auto"`` (default, :data:`AUTO_BUDGET`: time on a CUDA model,
            flops elsewhere); the one used is ``profile.search["budget"]``.
        chunk_bytes, time_candidates, latency, qk_index_owner: see :class:`HeadSearch`. Without ``latency`` the
            model's device's table is looked up (:func:`search_budget`).
        lean_path: run the forwards on the adapter's memory-lean path where it has one (:meth:`Adapter.lean_path`;
            why and what it saves: docs/design.md, "Head profiling"). Skipped where the model already runs one;
            ``search["timing"]["lean_path"]`` says whether it ran.
    Returns:
        A :class:`Profile` whose heads use the chosen kernels; ``profile.search`` records the calibration set, the
        target and achieved sparsity, the metric, the per-head NMSE of the chosen and baseline kernels (and of every
        candidate) and the candidate list. The forward outputs are exact (dense) during profiling.
    """
    registry = get_registry()
    if isinstance(adapter, str):
        adapter = registry.adapter(adapter)
    adapter = adapter or registry.resolve(model)
    sites = adapter.global_sites(model)
    if not sites:
        raise Saf3rError(f"{adapter.name}: the model has no global-attention layers")
    num_heads, head_dim = sites[0].num_heads, sites[0].head_dim
    dino_sources = ("dino", "qk") if adapter.dino_tap(model) is not None else ("qk",)
    device = next(model.parameters()).device
    budget, latency = search_budget(budget, device, latency, backend)
    search = HeadSearch(len(sites), num_heads, head_dim, sparsity, candidates, dino_sources, layout,
                        backend, chunk_bytes, time_candidates, budget, latency, qk_index_owner)
    dense = uniform_profile(model, "dense", adapter=adapter)
    clock = _Clock(search, calibration)
    bar = _progress(clock.steps(len(sites)), progress)

    def attend_factory(site, plan, context):
        def attend(q, k, v):
            ctx = context()
            out = search.timed_dense(lambda: run_layer(plan, q, k, v, ctx, backend), q)  # bitwise upstream's SDPA
            search.score(site.layer, q, k, v, out, ctx)
            bar.update(1)
            if line := clock.estimate_note():
                bar.note(line)
            return out
        return attend

    names = []
    was_training = model.training
    model.eval()
    handle = PatchHandle(model, adapter, dense, backend, attend_factory=attend_factory)
    lean = None
    try:
        if lean_path:
            lean = _lean_path(adapter, model)
        for i, scene in enumerate(calibration):
            name, args, kwargs = scene_call(scene, i, device)
            names.append(name)
            bar.set_description(f"profiling {name}")
            autocast = (torch.autocast(device.type, dtype=autocast_dtype) if autocast_dtype is not None
                        else contextlib.nullcontext())
            with torch.no_grad(), autocast:
                model(*args, **kwargs)
            del args, kwargs  # the scene's inputs are not kept past its forward
            bar.note(clock.scene_done(name))
    finally:
        if lean is not None:
            lean.remove()
        handle.remove()
        bar.close()
        model.train(was_training)
    if not names:
        raise Saf3rError("profile_model: the calibration set is empty")
    description = description or getattr(calibration, "description", None) or f"{len(names)} scene(s)"
    record = {"description": description, "num_scenes": len(names), "scenes": names}
    profile = search.to_profile(adapter.name, adapter.model_identity(model), record, made_by="saf3r.profile_model",
                                timing={**clock.record(), "lean_path": lean is not None})
    if (budget == "time") if measure_time is None else measure_time:
        search.measure(profile)
    return profile


def _lean_path(adapter: Adapter, model: nn.Module):
    """The adapter's lean-path handle on ``model``, or None where it has none or the model already runs one (or
    has the methods it replaces replaced): the profile is the same either way, only the memory differs."""
    try:
        return adapter.lean_path(model)
    except Saf3rError:
        return None


def scene_call(scene, index: int, device) -> tuple[str, tuple, dict]:
    """``(name, args, kwargs)`` of calibration scene number ``index`` (any form :func:`profile_model` takes), its
    tensors moved to ``device``: the call ``model(*args, **kwargs)``."""
    if isinstance(scene, CalibrationScene):
        name, args, kwargs = scene.name, scene.args, scene.kwargs
    elif isinstance(scene, torch.Tensor):
        name, args, kwargs = f"scene{index}", (scene,), {}
    elif (isinstance(scene, (tuple, list)) and len(scene) == 2 and isinstance(scene[0], (tuple, list))
          and isinstance(scene[1], dict)):
        name, args, kwargs = f"scene{index}", tuple(scene[0]), scene[1]
    else:
        raise Saf3rError(f"calibration scene {index}: expected a CalibrationScene, an (args, kwargs) pair or a "
                         f"tensor, got {type(scene).__name__}")
    def move(x):
        return x.to(device) if isinstance(x, torch.Tensor) else x

    return name, tuple(move(a) for a in args), {key: move(value) for key, value in kwargs.items()}


class _Clock:
    """Wall time per scene and in all, and the CUDA peak memory, for the search record's ``timing``; per scene also
    a line for stderr that splits the scene's time (so that a run stopped before the end still says where it went)."""

    def __init__(self, search: HeadSearch, scenes: Iterable):
        self.search = search
        self.num_scenes = len(scenes) if hasattr(scenes, "__len__") else None  # None: an iterator, not known ahead
        self.start = self.last = time.perf_counter()
        self.scene_s: list[float] = []
        self.scene_scoring_s: list[float] = []
        self._scored_s = self._dense_s = 0.0
        self._candidate_s: dict[str, float] = {}
        self._estimated = False
        if torch.cuda.is_available():
            torch.cuda.reset_peak_memory_stats()

    def steps(self, layers: int) -> int | None:
        """The progress bar's total, a step per layer and scene; None when the scenes are not counted ahead."""
        return self.num_scenes * layers if self.num_scenes is not None else None

    def estimate_note(self) -> str | None:
        """Once, as soon as the calibration layout is known: the table's estimate of the search's attention work
        (:meth:`HeadSearch.scoring_estimate`) as a line for stderr; None before, after, or without a table."""
        if self._estimated or self.search.layout is None:
            return None
        self._estimated = True
        estimate = self.search.scoring_estimate()
        if estimate is None:
            return None
        layers, scenes = self.search.num_layers, self.num_scenes
        total = (f"; about {estimate['layer_scene_s'] * scenes * layers / 60:.1f} min for {scenes} scenes x "
                 f"{layers} layers" if scenes else "")
        return (f"saf3r: estimated from {self.search.latency.describe()}: {estimate['layer_scene_s']:.2f} s a layer "
                f"and scene ({estimate['dense_layers']:.1f} dense layers of {estimate['dense_layer_s'] * 1e3:.0f} ms)"
                f"{total}, the model's forward and first-call compiles not included")

    def scene_done(self, name: str) -> str:
        """Close scene ``name``; returns its line: wall time, the share spent scoring candidates and, when the
        search times candidates, the dense attention they were scored against and the three slowest."""
        if torch.cuda.is_available():
            torch.cuda.synchronize()
        now = time.perf_counter()
        seconds, scoring = now - self.last, self.search.score_s - self._scored_s
        self.scene_s.append(round(seconds, 3))
        self.scene_scoring_s.append(round(scoring, 3))
        self.last, self._scored_s = now, self.search.score_s
        line = f"{name}: {seconds:.1f} s, {scoring:.1f} s of it scoring candidates"
        spent_in_all = self.search.candidate_seconds
        if spent_in_all:
            spent = {label: s - self._candidate_s.get(label, 0.0) for label, s in spent_in_all.items()}
            self._candidate_s = dict(spent_in_all)
            slowest = sorted(spent.items(), key=lambda item: -item[1])[:3]
            dense, self._dense_s = self.search.dense_s - self._dense_s, self.search.dense_s
            line += (f" (the dense attention they are scored against: {dense:.2f} s); slowest: "
                     + ", ".join(f"{label} {s:.2f} s" for label, s in slowest))
        return line

    def record(self) -> dict[str, Any]:
        record = {"total_s": round(time.perf_counter() - self.start, 3), "scene_s": self.scene_s,
                  "scene_scoring_s": self.scene_scoring_s}
        estimate = self.search.scoring_estimate()
        if estimate is not None:
            record["estimate"] = estimate
        if torch.cuda.is_available():
            record["peak_cuda_memory_gib"] = round(torch.cuda.max_memory_allocated() / 2 ** 30, 3)
            record["cuda_device"] = torch.cuda.get_device_name()
        return record


class _Progress:
    """A minimal stand-in when tqdm is not installed: one line per scene on stderr."""

    def __init__(self, total: int | None):
        self.total, self.done = total or "?", 0

    def update(self, n: int) -> None:
        self.done += n

    def set_description(self, text: str) -> None:
        print(f"{text} ({self.done}/{self.total} layers)", file=sys.stderr, flush=True)

    def note(self, text: str) -> None:
        print(text, file=sys.stderr, flush=True)

    def close(self) -> None:
        pass


class _Silent(_Progress):
    def set_description(self, text: str) -> None:
        pass

    def note(self, text: str) -> None:
        pass


def _progress(total: int | None, enabled: bool):
    if not enabled:
        return _Silent(total)
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return _Progress(total)

    class _Bar(tqdm):
        def note(self, text: str) -> None:
            self.write(text, file=sys.stderr)  # above the bar, which stays

    # Labelled from the start: the bar appears before the first scene's description is set.
    return _Bar(total=total, unit="layer", desc="profiling", file=sys.stderr, dynamic_ncols=True)
