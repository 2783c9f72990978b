"""Head-plan dispatcher: one global layer's heads, grouped by kernel spec, one batched call per group."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import torch
import torch.nn.functional as F

from .context import KernelContext
from .kinds import KernelFn, lookup
from .specs import Dense, KernelSpec


@dataclass(frozen=True)
class HeadGroup:
    spec: KernelSpec
    heads: tuple[int, ...]

    @property
    def runs(self) -> tuple[slice, ...]:
        """The heads as maximal runs of consecutive heads: each run is a view of q/k/v, so no copy is made."""
        runs, start = [], self.heads[0]
        for prev, head in zip(self.heads, self.heads[1:]):
            if head != prev + 1:
                runs.append(slice(start, prev + 1))
                start = head
        runs.append(slice(start, self.heads[-1] + 1))
        return tuple(runs)


class LayerPlan:
    """The kernel of every head of one global layer, as head groups (heads sharing one spec)."""

    def __init__(self, specs: Sequence[KernelSpec]):
        self.specs = tuple(specs)
        by_spec: dict[KernelSpec, list[int]] = {}
        for head, spec in enumerate(self.specs):
            by_spec.setdefault(spec, []).append(head)
        self.groups = tuple(HeadGroup(spec, tuple(heads)) for spec, heads in by_spec.items())
        self._sub: dict[tuple, LayerPlan] = {}

    @property
    def num_heads(self) -> int:
        return len(self.specs)

    def heads(self, heads: slice) -> "LayerPlan":
        """The plan of the heads ``heads`` (a slice of this layer's heads), cached."""
        if heads == slice(None) or heads.indices(self.num_heads) == (0, self.num_heads, 1):
            return self
        key = heads.indices(self.num_heads)
        if key not in self._sub:
            self._sub[key] = LayerPlan(self.specs[heads])
        return self._sub[key]

    @property
    def is_dense(self) -> bool:
        return all(isinstance(s, Dense) for s in self.specs)


def implementation(kind: str, tensor: torch.Tensor, backend: str) -> KernelFn:
    """The function that runs ``kind`` on ``tensor``'s device under ``backend``: the kind's fast path on CUDA
    (``"auto"`` / ``"fast"``) where it has one, else its reference; ``"fast"`` off CUDA or without a fast path is
    an error."""
    if backend not in ("auto", "reference", "fast"):
        raise ValueError(f"backend must be 'auto', 'reference' or 'fast', got {backend!r}")
    if backend != "reference" and tensor.is_cuda:
        from . import fast  # noqa: F401  (registers the fast kernels on first CUDA use; Triton is optional)
    if backend == "fast" and not tensor.is_cuda:
        raise ValueError("backend 'fast' needs CUDA tensors (the fast kernels are GPU kernels); use 'auto' or "
                         "'reference' on the CPU")
    entry = lookup(kind)
    if backend != "reference" and tensor.is_cuda and entry.fast is not None:
        return entry.fast
    if backend == "fast":
        raise ValueError(f"no fast implementation for kernel kind {kind!r} (is Triton installed?)")
    return entry.reference


def run_layer(plan: LayerPlan, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, ctx: KernelContext,
              backend: str = "auto", heads: slice = slice(None)) -> torch.Tensor:
    """Attention output of one global layer, or of the chunk ``heads`` of its heads.

    Args:
        q, k, v: ``[B, H, N, D]`` after the model's own q/k norm and RoPE; H = the number of heads in ``heads``.
        heads: which of the layer's heads q, k, v hold (default: all); attention forwards that prepare q and k a
            chunk of heads at a time (see ``saf3r_adapters.kit.attention``) call this once per chunk, in head order.
    Returns:
        ``[B, H, N, D]`` in v's dtype, head h computed by ``plan.specs[heads][h]``.

    An all-dense plan calls SDPA exactly as the upstream attention does (bitwise the same output). Otherwise each
    group runs on views of q/k/v, one run of consecutive heads at a time (at most half the heads,
    :func:`split_runs`), with q and k cast to v's dtype per run: under autocast, LayerNorm q/k norms return fp32, and
    run-sized casts (instead of SDPA's whole-tensor ones) keep the peak memory below the dense layer's.
    """
    plan = plan.heads(heads)
    if q.shape[1] != plan.num_heads:
        raise ValueError(f"layer plan has {plan.num_heads} heads, the attention input has {q.shape[1]}")
    if q.shape[2] != ctx.layout.num_tokens:
        raise ValueError(f"attention input has {q.shape[2]} tokens, the token layout expects "
                         f"{ctx.layout.num_tokens} ({ctx.layout})")
    if plan.is_dense:
        return F.scaled_dot_product_attention(q, k, v)
    out = torch.empty_like(v)
    widest = max(1, -(-plan.num_heads // 2))
    for group in plan.groups:
        fn = implementation(group.spec.kind, q, backend)
        for run in split_runs(group.runs, widest):
            out[:, run] = fn(group.spec, q[:, run].to(v.dtype), k[:, run].to(v.dtype), v[:, run], ctx)
    return out


def split_runs(runs: Sequence[slice], widest: int) -> list[slice]:
    """``runs`` cut into runs of at most ``widest`` heads.

    Why: while a run is computed, ``out`` (one bf16 q's worth), the run's q/k casts and its result are alive, i.e.
    1 + 3·w of a q for a run of a share w of the heads; dense SDPA holds 3 (its q/k casts and output). Runs of at
    most half the heads keep a patched layer at 2.5 or less, where a whole-layer run would hold 4.
    """
    cut = []
    for run in runs:
        cut += [slice(start, min(run.stop, start + widest)) for start in range(run.start, run.stop, widest)]
    return cut
