"""Head-parallel (Ulysses-style) global attention across processes through ``torch.distributed``: frames sharded over
the ranks, one all-to-all to heads and one back per global layer (``saf3r.patch(model, prof,
parallel=HeadParallel())``). How it works: docs/design.md, "Head parallelism".
"""
from __future__ import annotations

import dataclasses
import os
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import torch
import torch.distributed as dist
from torch import nn

from saf3r_kernels import KernelContext, LayerPlan, TokenLayout, built_from_qk, run_layer

from saf3r_adapters.core.adapter import Adapter
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.patching import PatchHandle
from saf3r_adapters.core.profile import Profile

# NVLink SHARP multicast (NVLS) buffers cost GPU memory and have hung all-to-alls on some drivers; saf3r's
# collectives never need it. Set before NCCL initializes (a user's explicit value wins).
os.environ.setdefault("NCCL_NVLS_ENABLE", "0")


# ---- frames -------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FrameShard:
    """The contiguous frames ``[start, stop)`` of rank ``rank`` out of ``num_frames``, split over ``world`` ranks.

    ``bounds`` are the ``world + 1`` shard boundaries: rank r holds ``bounds[r]:bounds[r+1]``; the first
    ``num_frames % world`` ranks hold one frame more.
    """

    rank: int
    world: int
    num_frames: int
    bounds: tuple[int, ...] = field(init=False)

    def __post_init__(self):
        if self.num_frames < self.world:
            raise Saf3rError(f"head parallelism over {self.world} ranks needs at least {self.world} frames (one per "
                             f"rank), got {self.num_frames}")
        base, extra = divmod(self.num_frames, self.world)
        bounds = [0]
        for r in range(self.world):
            bounds.append(bounds[-1] + base + (r < extra))
        object.__setattr__(self, "bounds", tuple(bounds))

    @property
    def start(self) -> int:
        return self.bounds[self.rank]

    @property
    def stop(self) -> int:
        return self.bounds[self.rank + 1]

    @property
    def size(self) -> int:
        return self.stop - self.start

    @property
    def sizes(self) -> list[int]:
        return [b - a for a, b in zip(self.bounds[:-1], self.bounds[1:])]

    def local(self, x: torch.Tensor, dim: int = 1) -> torch.Tensor:
        """This rank's frames of ``x`` (full frames along ``dim``)."""
        return x.narrow(dim, self.start, self.size)


# ---- head assignment ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class HeadAssignment:
    """Which heads of every global layer each rank computes, for one token layout.

    ``heads[layer][rank]``: sorted head indices; ``flops[layer][rank]``: their summed ``spec.flops``.
    """

    layout: TokenLayout
    heads: tuple[tuple[tuple[int, ...], ...], ...]
    flops: tuple[tuple[float, ...], ...]

    @property
    def world(self) -> int:
        return len(self.heads[0])

    def share(self) -> list[float]:
        """Each rank's fraction of the attention FLOPs of all layers."""
        per_rank = [sum(layer[r] for layer in self.flops) for r in range(self.world)]
        total = sum(per_rank)
        return [f / total if total else 1.0 / self.world for f in per_rank]

    def imbalance(self) -> float:
        """Max over mean of the per-layer rank loads, averaged over layers (1.0 = every layer perfectly even); the
        slowest rank sets the pace of each layer."""
        ratios = [max(layer) / (sum(layer) / len(layer)) for layer in self.flops if sum(layer)]
        return sum(ratios) / len(ratios) if ratios else 1.0

    def to_dict(self) -> dict[str, Any]:
        return {"world": self.world, "share": self.share(), "imbalance": self.imbalance(),
                "layers": [{"heads": [list(h) for h in heads], "flops": list(flops)}
                           for heads, flops in zip(self.heads, self.flops)]}


def assign_heads(profile: Profile, layout: TokenLayout, head_dim: int, world: int) -> HeadAssignment:
    """Longest-processing-time-first assignment of every layer's heads to ``world`` ranks.

    Heads are taken by decreasing ``spec.flops(layout, head_dim)`` (ties: lower head first) and each goes to the
    rank with the least load so far (ties: lower rank). Deterministic, so every rank computes the same assignment.
    """
    heads, flops = [], []
    for specs in profile.layers:
        costs = [spec.flops(layout, head_dim) for spec in specs]
        load = [0.0] * world
        owned: list[list[int]] = [[] for _ in range(world)]
        for head in sorted(range(len(specs)), key=lambda h: (-costs[h], h)):
            rank = min(range(world), key=lambda r: (load[r], r))
            owned[rank].append(head)
            load[rank] += costs[head]
        heads.append(tuple(tuple(sorted(h)) for h in owned))
        flops.append(tuple(load))
    return HeadAssignment(layout, tuple(heads), tuple(flops))


def qk_index_sources(profile: Profile) -> dict[int, tuple[int, int]]:
    """``{topk: (layer, head)}``: for every ``dino_topk(source="qk")`` Top-K size, the head whose q·k the single-
    process run builds the shared index from — the lowest such head of the first layer that has one (the
    kernels cache it per input under ``("dino_index", "qk", topk)``)."""
    sources: dict[int, tuple[int, int]] = {}
    for layer, specs in enumerate(profile.layers):
        for head, spec in enumerate(specs):
            if built_from_qk(spec.index_key):
                sources.setdefault(spec.topk, (layer, head))
    return sources


# ---- the per-model part ---------------------------------------------------------------------------------------------
class FramePlan:
    """How one model runs on a shard of its frames (returned by ``Adapter.frame_parallel``).

    The default splits the image tensor (argument ``images_arg``, positional index ``images_pos``; ``[B, S, ...]``,
    or ``[S, ...]`` when the model accepts unbatched input) along S and all-gathers every output tensor along
    dim 1 (every output of the built-in models is ``[B, S, ...]``). Subclasses add what is not frame-local.
    """

    images_arg: str = "images"
    images_pos: int = 0

    def images(self, args: tuple, kwargs: dict) -> torch.Tensor:
        images = args[self.images_pos] if len(args) > self.images_pos else kwargs.get(self.images_arg)
        if not isinstance(images, torch.Tensor) or images.ndim not in (4, 5):
            got = tuple(images.shape) if isinstance(images, torch.Tensor) else type(images).__name__
            raise Saf3rError(f"head parallelism: expected images [B, S, 3, H, W], got {got}")
        return images

    def frame_dim(self, images: torch.Tensor) -> int:
        return 1 if images.ndim == 5 else 0

    def num_frames(self, args: tuple, kwargs: dict) -> int:
        images = self.images(args, kwargs)
        return images.shape[self.frame_dim(images)]

    def check(self, args: tuple, kwargs: dict) -> None:
        """Refuse inputs whose effect is not frame-local (raise :class:`Saf3rError`)."""

    def split(self, args: tuple, kwargs: dict, run: "ParallelRun") -> tuple[tuple, dict]:
        """The model's arguments for this rank's frames."""
        images = self.images(args, kwargs)
        # Images may stay on the host (the full input on every GPU costs S·3·H·W·4 bytes each): only the shard moves.
        local = run.shard.local(images, self.frame_dim(images)).to(run.device)
        if len(args) > self.images_pos:
            return args[:self.images_pos] + (local,) + args[self.images_pos + 1:], kwargs
        return args, {**kwargs, self.images_arg: local}

    def install(self, model: nn.Module, run: "ParallelRun") -> list[Any]:
        """Hooks for what is not frame-local (per forward, they read ``run.shard``); returns their handles."""
        return []

    def gather(self, output: Any, run: "ParallelRun") -> Any:
        """The full-frame outputs from this rank's: every tensor all-gathered along dim 1, in input frame order."""
        return map_tensors(output, lambda x: run.gather_frames(x, 1, inverse_order=True))


def map_tensors(value: Any, fn: Callable[[torch.Tensor], torch.Tensor]) -> Any:
    """``fn`` applied to every tensor in nested dicts (dict subclasses are updated in place, keeping their type),
    lists and tuples."""
    if isinstance(value, torch.Tensor):
        return fn(value)
    if isinstance(value, dict):
        for key in list(value):
            value[key] = map_tensors(value[key], fn)
        return value
    if isinstance(value, (list, tuple)):
        mapped = [map_tensors(v, fn) for v in value]
        return type(value)(mapped) if not hasattr(value, "_fields") else type(value)(*mapped)
    return value


# ---- the process group ----------------------------------------------------------------------------------------------
class HeadParallel:
    """Head parallelism over a ``torch.distributed`` process group (default: the whole world).

    Args:
        group: the process group; every rank of it runs the same model on the same input.
        outputs: ``"all"``: every rank returns the outputs of all frames (all-gathered, in input order);
            ``"shard"``: each rank returns its own frames' outputs only (no gather; at thousands of frames the
            full dense outputs cost tens of GB per GPU), ``handle.last_frames`` ``[B, S_r]`` says which input
            frames they are.
        time_collectives: measure the wall time of the attention all-to-alls (``handle.comm_seconds``); on CUDA
            this synchronizes around each one, so use it to measure, not to run fast.
        dense: how an all-dense layer runs: ``"heads"`` (the all-to-alls, like every other layer) or ``"ring"``
            (torch's context-parallel ring attention on the frame shards, :func:`ring_attention`; needs equal
            shards, i.e. S divisible by the ranks) — the baseline of torch's own context parallelism.
    """

    def __init__(self, group: dist.ProcessGroup | None = None, outputs: str = "all", time_collectives: bool = False,
                 dense: str = "heads"):
        if outputs not in ("all", "shard"):
            raise Saf3rError(f"HeadParallel: outputs must be 'all' or 'shard', got {outputs!r}")
        if dense not in ("heads", "ring"):
            raise Saf3rError(f"HeadParallel: dense must be 'heads' or 'ring', got {dense!r}")
        self.outputs, self.dense = outputs, dense
        if not dist.is_available() or not dist.is_initialized():
            raise Saf3rError("HeadParallel needs an initialized torch.distributed process group: call "
                             "torch.distributed.init_process_group() (e.g. under torchrun) first")
        self.group = group if group is not None else dist.group.WORLD
        self.rank = dist.get_rank(self.group)
        self.world = dist.get_world_size(self.group)
        self.time_collectives = time_collectives

    def patch_handle(self, model: nn.Module, adapter: Adapter, profile: Profile, backend: str) -> "PatchHandle":
        """The live patch :func:`saf3r_adapters.patch` returns for ``parallel=self`` (so the core needs no import
        of this module)."""
        return ParallelPatchHandle(model, adapter, profile, backend, self)

    @property
    def backend(self) -> str:
        return str(dist.get_backend(self.group))

    def __repr__(self):
        return f"HeadParallel(rank {self.rank} of {self.world}, {self.backend})"


class ParallelRun:
    """The per-input state of a head-parallel forward: the frame shard and the collectives over frames.

    ``frame_order``: ``[B, S]`` input frame at each sequence position when the model reorders frames before its
    global blocks (DA3), else None; outputs gathered with ``inverse_order=True`` are put back in input order.
    """

    def __init__(self, parallel: HeadParallel, shard: FrameShard, device: torch.device):
        self.parallel, self.shard, self.device = parallel, shard, device
        self.frame_order: torch.Tensor | None = None
        self.anchor: torch.Tensor | None = None

    def local_frames(self) -> torch.Tensor:
        """``[B, S_r]`` input frame index of each of this rank's sequence positions (``B`` = 1 unless the model
        reorders frames per batch element)."""
        if self.frame_order is not None:
            return self.frame_order[:, self.shard.start:self.shard.stop].cpu()
        return torch.arange(self.shard.start, self.shard.stop)[None]

    def gather_frames(self, x: torch.Tensor, dim: int = 1, inverse_order: bool = False) -> torch.Tensor:
        """All ranks' frames of ``x`` (this rank's along ``dim``), concatenated in sequence order; with
        ``inverse_order`` and a ``frame_order``, back in input order (``dim`` must then be 1, after batch)."""
        if x.shape[dim] != self.shard.size:
            raise Saf3rError(f"head parallelism: a tensor {tuple(x.shape)} has {x.shape[dim]} frames along dim "
                             f"{dim}, this rank holds {self.shard.size}")
        sizes, group = self.shard.sizes, self.parallel.group
        longest = max(sizes)
        x = x.contiguous()
        if x.shape[dim] < longest:  # all_gather takes equal sizes: pad the shorter shards
            pad = list(x.shape)
            pad[dim] = longest - x.shape[dim]
            x = torch.cat([x, x.new_zeros(pad)], dim)
        parts = [torch.empty_like(x) for _ in sizes]
        dist.all_gather(parts, x, group=group)
        full = torch.cat([p.narrow(dim, 0, s) for p, s in zip(parts, sizes)], dim)
        if inverse_order and self.frame_order is not None:
            if dim != 1:
                raise ValueError("inverse_order needs frames on dim 1")
            in_input_order = torch.empty_like(full)
            batch = torch.arange(full.shape[0], device=full.device)[:, None]
            in_input_order[batch, self.frame_order.to(full.device)] = full  # position j holds frame order[b, j]
            return in_input_order
        return full

    def exchange_frames(self, x: torch.Tensor, order: torch.Tensor) -> torch.Tensor:
        """This rank's frames of the reordered sequence: ``x [B, S_r, ...]`` holds input frames of this rank's
        shard; returns ``[B, S_r, ...]`` whose position j is input frame ``order[b, start + j]`` (``order`` ``[B,
        S]``, the same on every rank). Sends each rank only the frames it needs (one ``all_to_all_single``)."""
        shard, group = self.shard, self.parallel.group
        order = order.to("cpu")
        b = x.shape[0]
        owner = torch.bucketize(order, torch.tensor(shard.bounds[1:-1]), right=True)  # [B, S] rank holding frame
        # send[dst]: (batch, local frame) pairs this rank holds that dst needs, in dst's position order
        send_index, send_counts, recv_counts = [], [], []
        for dst in range(shard.world):
            lo, hi = shard.bounds[dst], shard.bounds[dst + 1]
            mine = owner[:, lo:hi] == shard.rank
            bi, pos = torch.nonzero(mine, as_tuple=True)
            send_index.append(bi * shard.size + (order[bi, lo + pos] - shard.start))
            send_counts.append(bi.numel())
        lo, hi = shard.start, shard.stop
        need_owner = owner[:, lo:hi]  # [B, S_r]
        for src in range(shard.world):
            recv_counts.append(int((need_owner == src).sum()))
        flat = x.reshape(b * shard.size, -1)
        row = flat.shape[1]
        send = flat.index_select(0, torch.cat(send_index).to(x.device)) if send_index else flat[:0]
        recv = flat.new_empty(sum(recv_counts), row)
        dist.all_to_all_single(recv.view(-1), send.reshape(-1), [c * row for c in recv_counts],
                               [c * row for c in send_counts], group=group)
        # recv holds, source by source, this rank's needed frames in (batch, position) order per source
        out = torch.empty_like(flat)
        offset = 0
        for src in range(shard.world):
            bi, pos = torch.nonzero(need_owner == src, as_tuple=True)
            out[(bi * shard.size + pos).to(x.device)] = recv[offset:offset + bi.numel()]
            offset += bi.numel()
        return out.view_as(x)


# ---- the patch handle -------------------------------------------------------------------------------------------------
class ParallelPatchHandle(PatchHandle):
    """A :class:`PatchHandle` whose global attention is head-parallel over ``parallel``'s process group.

    The patched model takes the full input on every rank and returns the full outputs on every rank; inside, each
    rank runs its shard of the frames (``last_shard``). Attributes beyond :class:`PatchHandle`'s:

    - ``assignment``: the :class:`HeadAssignment` of the latest input (``assignment.share()``: each rank's share);
    - ``last_frames``: with ``HeadParallel(outputs="shard")``, ``[B, S_r]`` input frames of this rank's outputs;
    - ``comm_seconds``: wall time of the attention all-to-alls of the latest forward (``time_collectives``).
    """

    def __init__(self, model: nn.Module, adapter: Adapter, profile: Profile, backend: str, parallel: HeadParallel):
        self.parallel = parallel
        self.frame_plan = adapter.frame_parallel(model)
        self.assignment: HeadAssignment | None = None
        self.last_shard: FrameShard | None = None
        self.last_frames: torch.Tensor | None = None
        self.comm_seconds = 0.0
        self._run: ParallelRun | None = None
        self._local_layout: TokenLayout | None = None
        self._assignments: dict[TokenLayout, HeadAssignment] = {}
        self._qk_sources = qk_index_sources(profile)
        self._extras: dict[tuple, list[tuple[int, ...]]] = {}
        self._head_indices: dict[tuple, torch.Tensor] = {}
        super().__init__(model, adapter, profile, backend)
        try:
            # Prepended: the split must run before every other pre-hook on the model (π³'s layout hook is on it).
            self._hooks.append(model.register_forward_pre_hook(self._split_input, prepend=True, with_kwargs=True))
            self._hooks.append(model.register_forward_hook(self._gather_output, always_call=True))
            self._hooks.extend(self.frame_plan.install(model, _RunView(self)))
        except BaseException:
            self.remove()
            raise

    # ---- per input ----------------------------------------------------------------------------------------------
    def _split_input(self, module, args, kwargs):
        self.frame_plan.check(args, kwargs)
        shard = FrameShard(self.parallel.rank, self.parallel.world, self.frame_plan.num_frames(args, kwargs))
        device = next(self.model.parameters()).device
        self.last_shard, self._run, self.comm_seconds = shard, ParallelRun(self.parallel, shard, device), 0.0
        return self.frame_plan.split(args, kwargs, self._run)

    def _gather_output(self, module, args, output):
        run, self._run = self._run, None
        if run is None or output is None:  # the forward failed: always_call hooks still run
            return None
        self.last_anchor = run.anchor if run.anchor is not None else self.last_anchor
        if self.parallel.outputs == "shard":
            self.last_frames = run.local_frames()
            return output
        self.last_frames = None
        return self.frame_plan.gather(output, run)

    def _require_run(self) -> ParallelRun:
        if self._run is None:
            raise Saf3rError("a head-parallel layer ran outside a forward of the patched model; call the model itself")
        return self._run

    def _begin_input(self, module, args, kwargs):
        super()._begin_input(module, args, kwargs)  # the layout of this rank's frames
        self._local_layout = self.last_layout
        layout = dataclasses.replace(self.last_layout, num_frames=self._require_run().shard.num_frames)
        if layout.global_tokens:
            raise Saf3rError(f"{self.adapter.name}: head parallelism does not support global tokens "
                             "(tokens of no frame)")
        self.last_layout = layout
        self._context = KernelContext(layout)
        if layout not in self._assignments:
            head_dim = self.sites[0].head_dim
            self._assignments[layout] = assign_heads(self.profile, layout, head_dim, self.parallel.world)
        self.assignment = self._assignments[layout]

    def _frames_layout(self) -> TokenLayout:
        self._require_context()
        return self._local_layout

    def _set_dino(self, features: torch.Tensor) -> None:
        self._require_context().dino_features = self._require_run().gather_frames(features, 1)

    def _set_anchor(self, index: torch.Tensor | None) -> None:
        # The adapter's anchor capture reads this rank's frames only; a frame plan that moves frames sets the
        # whole-sequence anchor on the run instead (see _gather_output).
        if self._run is None or self._run.anchor is None:
            self.last_anchor = index

    # ---- attention --------------------------------------------------------------------------------------------------
    def _attend_fn(self, plan: LayerPlan, site):
        local_plans: dict[tuple, LayerPlan] = {}

        def attend(q, k, v):
            try:
                return self._attend(plan, site, local_plans, q, k, v)
            except ValueError as exc:
                raise Saf3rError(f"{site.path} (global layer {site.layer}): {exc}") from None

        return attend

    def _extra_heads(self, layer: int, assignment: HeadAssignment) -> list[tuple[int, ...]]:
        """Per rank, heads it computes at ``layer`` only to build a shared ``source="qk"`` Top-K index from the
        same head as the single-process run (prepended, so that head is the first of its group)."""
        extra: list[list[int]] = [[] for _ in range(assignment.world)]
        for topk, (src_layer, src_head) in self._qk_sources.items():
            if src_layer != layer:
                continue
            for rank in range(assignment.world):
                uses = any(built_from_qk((spec := self.profile.layers[lay][h]).index_key) and spec.topk == topk
                           for lay in range(layer, len(self.profile.layers)) for h in assignment.heads[lay][rank])
                if uses and src_head not in assignment.heads[layer][rank] and src_head not in extra[rank]:
                    extra[rank].append(src_head)
        return [tuple(e) for e in extra]

    def _attend(self, plan, site, local_plans, q, k, v):
        """``q, k, v [B, H, N_r, D]`` of this rank's tokens → attention output ``[B, H, N_r, D]``."""
        run = self._require_run()
        if self.parallel.dense == "ring" and plan.is_dense:
            if len(set(run.shard.sizes)) != 1:
                raise Saf3rError(f"HeadParallel(dense='ring') needs equal frame shards; {run.shard.num_frames} "
                                 f"frames do not divide over {run.shard.world} ranks")
            return ring_attention(q, k, v, self.parallel.group)
        ctx = self._require_context()
        assignment = self.assignment
        shard, world, rank, group = run.shard, self.parallel.world, self.parallel.rank, self.parallel.group
        per_frame = ctx.layout.tokens_per_frame
        tokens = [s * per_frame for s in shard.sizes]
        owned = assignment.heads[site.layer]
        key = (site.layer, assignment.layout)
        if key not in self._extras:
            self._extras[key] = self._extra_heads(site.layer, assignment)
        extra = self._extras[key]
        sent = [extra[r] + owned[r] for r in range(world)]  # what rank r computes: extra heads first
        b, _, n_local, d = q.shape
        if n_local != tokens[rank]:
            raise ValueError(f"attention input has {n_local} tokens, this rank's {shard.size} frames have "
                             f"{tokens[rank]}")
        # One dtype for the exchange: run_layer casts q, k to v's dtype (autocast q/k norms return fp32) and an
        # all-dense plan's SDPA does the same under autocast.
        q, k = q.to(v.dtype), k.to(v.dtype)
        timer = _Timer(self.parallel.time_collectives, q.device)

        # frames → heads: one send buffer, rank r's part [3, B, |sent[r]|, N_r, D], filled by one gather per tensor
        send_sizes = [3 * b * len(h) * n_local * d for h in sent]
        send = v.new_empty(sum(send_sizes))
        for part, heads in zip(send.split(send_sizes), sent):
            if heads:
                part = part.view(3, b, len(heads), n_local, d)
                index = self._head_index(heads, q.device)
                for i, x in enumerate((q, k, v)):
                    torch.index_select(x, 1, index, out=part[i])
        mine = sent[rank]
        recv_sizes = [3 * b * len(mine) * t * d for t in tokens]
        recv = v.new_empty(sum(recv_sizes))
        with timer:
            dist.all_to_all_single(recv, send, recv_sizes, send_sizes, group=group)
        del send
        if mine:
            # sources hold consecutive frames: their token ranges, concatenated in rank order, are the sequence
            full = torch.cat([p.view(3, b, len(mine), t, d) for p, t in zip(recv.split(recv_sizes), tokens)], dim=3)
            del recv
            key = tuple(mine)
            if key not in local_plans:
                local_plans[key] = LayerPlan([plan.specs[h] for h in mine])
            out = run_layer(local_plans[key], full[0], full[1], full[2], ctx, self.backend)  # [B, |mine|, N, D]
            del full
            out = out[:, len(extra[rank]):]
        else:
            out = v.new_empty(b, 0, sum(tokens), d)

        # heads → frames: rank r's part is this rank's heads at r's tokens, [B, |owned|, N_r, D]
        kept = owned[rank]
        send_sizes = [b * len(kept) * t * d for t in tokens]
        send = v.new_empty(sum(send_sizes))
        if kept:
            bounds = [sum(tokens[:r]) for r in range(world + 1)]
            for r, part in enumerate(send.split(send_sizes)):
                part.view(b, len(kept), tokens[r], d).copy_(out[:, :, bounds[r]:bounds[r + 1]])
        del out
        recv_sizes = [b * len(owned[r]) * n_local * d for r in range(world)]
        recv = v.new_empty(sum(recv_sizes))
        with timer:
            dist.all_to_all_single(recv, send, recv_sizes, send_sizes, group=group)
        self.comm_seconds += timer.seconds
        result = torch.empty_like(v)
        for r, part in enumerate(recv.split(recv_sizes)):
            if owned[r]:
                result.index_copy_(1, self._head_index(owned[r], q.device), part.view(b, len(owned[r]), n_local, d))
        return result

    def _head_index(self, heads: tuple[int, ...], device) -> torch.Tensor:
        key = (heads, str(device))
        if key not in self._head_indices:
            self._head_indices[key] = torch.tensor(heads, dtype=torch.long, device=device)
        return self._head_indices[key]

    def __repr__(self):
        return super().__repr__()[:-1] + f", {self.parallel}>"


class _RunView:
    """What a :class:`FramePlan`'s hooks see: the current input's :class:`ParallelRun` (``run``; an error outside
    a forward of the patched model) and the :class:`HeadParallel`."""

    def __init__(self, handle: ParallelPatchHandle):
        self._handle = handle

    @property
    def run(self) -> ParallelRun:
        return self._handle._require_run()

    @property
    def parallel(self) -> HeadParallel:
        return self._handle.parallel


class _Timer:
    def __init__(self, enabled: bool, device: torch.device):
        self.enabled, self.cuda, self.seconds = enabled, device.type == "cuda", 0.0

    def __enter__(self):
        if self.enabled:
            if self.cuda:
                torch.cuda.synchronize()
            self._start = time.perf_counter()

    def __exit__(self, *exc):
        if self.enabled:
            if self.cuda:
                torch.cuda.synchronize()
            self.seconds += time.perf_counter() - self._start


# ---- torch's ring attention ------------------------------------------------------------------------------------------
def ring_attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, group: dist.ProcessGroup) -> torch.Tensor:
    """Dense attention over the whole sequence from sequence shards: ``q, k, v [B, H, N_r, D]`` of consecutive
    token ranges, equal ``N_r`` on every rank of ``group`` (rank order = sequence order) → ``[B, H, N_r, D]``.

    It is torch's context-parallel ring attention (``torch.distributed.tensor.experimental``'s
    ``_templated_ring_attention``, private: the public ``context_parallel`` context manager re-dispatches *every*
    SDPA call inside it, the frame-local ones included), non-causal, without its causal load balancing, with the
    SDPA kernel that returns the log-sum-exp it merges: flash for fp16/bf16 on CUDA, memory-efficient for fp32 on
    CUDA, the CPU flash kernel on the CPU.
    """
    from torch.distributed.tensor.experimental._context_parallel import _attention as cp

    aten = torch.ops.aten
    q, k = q.to(v.dtype), k.to(v.dtype)
    if not v.is_cuda:
        op, kwargs = aten._scaled_dot_product_flash_attention_for_cpu, {}
    elif v.dtype in (torch.float16, torch.bfloat16):
        op, kwargs = aten._scaled_dot_product_flash_attention, {}
    else:
        op, kwargs = aten._scaled_dot_product_efficient_attention, {"attn_bias": None, "compute_log_sumexp": True}
    balance = cp._cp_options.enable_load_balance
    cp._cp_options.enable_load_balance = False  # load balancing is for causal masks only (and refuses others)
    try:
        out = cp._templated_ring_attention(group, 2, op, q, k, v, is_causal=False, **kwargs)[0]
    finally:
        cp._cp_options.enable_load_balance = balance
    return out.to(v.dtype)


# ---- launching ------------------------------------------------------------------------------------------------------
def init_from_env(device: torch.device) -> tuple[HeadParallel, torch.device]:
    """The process group of a ``torchrun`` launch (``RANK``, ``WORLD_SIZE``, ``LOCAL_RANK``, the rendezvous in the
    environment): NCCL with this process's GPU (``cuda:LOCAL_RANK``) when ``device`` is CUDA, else gloo. Returns
    the :class:`HeadParallel` over the world and the device this process uses."""
    if device.type == "cuda":
        device = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
        torch.cuda.set_device(device)
    if not dist.is_initialized():
        if device.type == "cuda":
            dist.init_process_group("nccl", device_id=device)
        else:
            dist.init_process_group("gloo")
    return HeadParallel(), device


def broadcast_module(module: nn.Module, parallel: HeadParallel, src: int = 0) -> None:
    """Copy rank ``src``'s parameters and buffers to every rank (e.g. randomly initialized weights, which differ
    per process)."""
    root = dist.get_global_rank(parallel.group, src) if parallel.group is not dist.group.WORLD else src
    with torch.no_grad():
        for tensor in list(module.parameters()) + list(module.buffers()):
            dist.broadcast(tensor.data, root, group=parallel.group)


def torchrun_command(nproc: int, argv: list[str]) -> list[str]:
    """The command that runs ``saf3r <argv>`` head-parallel over ``nproc`` local processes (``torchrun
    --standalone``)."""
    import sys

    return [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc-per-node={nproc}",
            "-m", "saf3r_adapters.cli", *argv]
