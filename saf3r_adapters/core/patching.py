"""Config-driven patching: replace the attention of a model instance's global-attention modules, reversibly."""
from __future__ import annotations

import weakref
from typing import Any, Callable

import torch
from torch import nn

from saf3r_kernels import KernelContext, LayerPlan, TokenLayout, choices, pinned, run_layer

from saf3r_adapters.core.adapter import Adapter, Attend, AttnSite
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.loading import load_profile
from saf3r_adapters.core.overrides import InstanceOverrides
from saf3r_adapters.core.profile import Profile
from saf3r_adapters.core.registry import get_registry
from saf3r_adapters.kit.attention import begin_input_positions, end_input_positions, prep_switched_forward, sdpa

_PATCHED: "weakref.WeakKeyDictionary[nn.Module, PatchHandle]" = weakref.WeakKeyDictionary()

AttendFactory = Callable[[AttnSite, LayerPlan, Callable[[], KernelContext]], Attend]
"""``factory(site, plan, context) -> attend``: builds the ``attend`` of one site; ``context()`` returns the current
input's :class:`KernelContext` (layout, DINO features, index cache). The profiler uses it to score candidates."""


class PatchHandle(InstanceOverrides):
    """A live patch of one model instance, returned by :func:`patch`. ``remove()`` (or leaving the ``with`` block)
    restores the model exactly: the patched modules' own ``forward`` and no hooks.

    While active, each global-attention module's forward runs its own projections, norms and RoPE and hands
    ``q, k, v`` ``[B, H, N, D]`` to the kernels of its profile layer, with ``N`` the tokens of ``last_layout``
    (e.g. ``S · (1 + 4 + h·w)`` for VGGT on images ``[B, S, 3, H, W]``).

    Attributes:
        model: the patched instance.
        adapter: the :class:`Adapter` that handles it.
        profile: the applied :class:`Profile` (checked against the model when the patch was made).
        backend: ``"auto"``, ``"reference"`` or ``"fast"``, as passed to :func:`patch`.
        lean_attention: whether every global layer attends a chunk of heads at a time.
        sites: the patched :class:`AttnSite` list, ordered by global layer.
        frame_sites: the frame-local attention modules (:meth:`Adapter.frame_sites`): dense attention as upstream
            runs it, their q/k preparation fused on CUDA tensors unless ``SAF3R_QK_PREP=upstream``.
        last_layout: the :class:`TokenLayout` of the latest input (None before the first forward).
        last_anchor: ``[B]`` input-frame index of the anchor the model chose for the latest input (models whose
            anchor is chosen per input), else None.
        active: True until :meth:`remove`.
    """

    def __init__(self, model: nn.Module, adapter: Adapter, profile: Profile, backend: str,
                 attend_factory: AttendFactory | None = None, lean_attention: bool = False):
        self.model, self.adapter, self.profile, self.backend = model, adapter, profile, backend
        self.lean_attention = lean_attention
        self.sites = adapter.global_sites(model)
        self.frame_sites = adapter.frame_sites(model)
        profile.check_model(adapter, self.sites, adapter.model_identity(model))
        self.last_layout: TokenLayout | None = None
        self.last_anchor: torch.Tensor | None = None
        self._context: KernelContext | None = None
        self._positions = None  # the input's position counts (kit.attention.PositionCounts), open during its forward
        super().__init__(_PATCHED, model)
        try:
            self._install(attend_factory)
        except BaseException:
            self.undo_overrides()  # a failure part-way must not leave some sites patched
            raise
        self.claim()

    def _install(self, attend_factory: AttendFactory | None) -> None:
        # The per-input index (DINO Top-K) lives from the first layer that builds it to the last one that reads it;
        # dropping it there keeps it out of the rest of the forward (the later layers and the heads).
        index_layers = [site.layer for site in self.sites
                        if any(spec.needs_dino_index for spec in self.profile.layers[site.layer])]
        self._last_index_layer = max(index_layers, default=None)
        self._last_layer = max(site.layer for site in self.sites)
        for site in self.sites:
            plan = LayerPlan(self.profile.layers[site.layer])
            attend = (self._attend_fn(plan, site) if attend_factory is None
                      else attend_factory(site, plan, self._require_context))
            self._replace_forward(site, self.adapter.attention_forward(site, attend))
        for site in self.frame_sites:  # dense attention, the fused q/k preparation where it runs
            self._replace_forward(site, prep_switched_forward(site.module, self.adapter.attention_forward(site, sdpa)))
        layout_module = self.adapter.layout_module(self.model)
        self._hooks.append(layout_module.register_forward_pre_hook(self._begin_input, with_kwargs=True))
        self._hooks.append(layout_module.register_forward_hook(self._end_input))
        # The specs say whether they read DINO features (KernelSpec.needs_dino_features), plugin kinds included.
        dino_readers = sorted({s.label for heads in self.profile.layers for s in heads if s.needs_dino_features})
        # A custom attend factory may use DINO features whatever the profile says: capture them when there is a tap.
        tap = self.adapter.dino_tap(self.model) if dino_readers or attend_factory is not None else None
        if dino_readers and tap is None:
            raise Saf3rError(f"profile uses kernels that read DINO features ({', '.join(dino_readers)}) but adapter "
                             f"{self.adapter.name!r} has no DINO tap (for dino_topk, use source='qk')")
        if tap is not None:
            self._hooks.append(tap.module.register_forward_hook(
                lambda module, args, output: self._set_dino(tap.select(output, self._frames_layout()))))
        anchor = self.adapter.anchor(self.model)
        if anchor.kind == "per_input" and anchor.capture is not None:
            module, read = anchor.capture
            self._hooks.append(module.register_forward_hook(
                lambda m, args, kwargs, output: self._set_anchor(read(args, kwargs, output)), with_kwargs=True))

    def _replace_forward(self, site: AttnSite, forward: Callable) -> None:
        if "forward" in site.module.__dict__:
            raise Saf3rError(f"{site.path}: its forward is already replaced on this instance (another patch?)")
        self.override(site.module, "forward", forward)

    # ---- per-input state --------------------------------------------------------------------------------------
    def _begin_input(self, module, args, kwargs):
        self.last_layout = self.adapter.token_layout(self.model, args, kwargs)
        self.last_anchor = None
        self._context = KernelContext(self.last_layout)
        self._end_positions()  # a forward that raised never reached _end_input
        self._positions = begin_input_positions()

    def _end_input(self, module, args, output):
        self._context = None  # frees the per-input indices
        self._end_positions()

    def _end_positions(self) -> None:
        if self._positions is not None:
            end_input_positions(self._positions)
            self._positions = None

    def _require_context(self) -> KernelContext:
        if self._context is None:
            raise Saf3rError(f"a patched global-attention layer ran outside a forward of "
                             f"{type(self.adapter.layout_module(self.model)).__name__}, so saf3r does not know the "
                             "token layout; call the patched model itself")
        return self._context

    def _frames_layout(self) -> TokenLayout:
        """The layout of the frames this process runs (all of them here; a shard under head parallelism)."""
        return self._require_context().layout

    def _set_dino(self, features: torch.Tensor) -> None:
        self._require_context().dino_features = features

    def _set_anchor(self, index: torch.Tensor | None) -> None:
        self.last_anchor = index

    def _attend_fn(self, plan: LayerPlan, site):
        reads_index = any(spec.needs_dino_index for spec in plan.specs)
        last_index_layer = site.layer == self._last_index_layer
        last_layer = site.layer == self._last_layer

        def attend(q, k, v, heads: slice = slice(None)):
            context = self._require_context()
            try:
                out = run_layer(plan, q, k, v, context, self.backend, heads=heads)
            except ValueError as exc:
                raise Saf3rError(f"{site.path} (global layer {site.layer}): {exc}") from None
            if heads.stop in (None, plan.num_heads):  # the layer's last head chunk has run
                if last_layer:
                    context.close()
                else:  # nothing of saf3r's on the device until the next global layer
                    if last_index_layer:
                        context.release()
                    context.park()
            return out

        # The layers that read the per-input index hold more than the dense layer would: they prepare and attend
        # their heads in chunks to make room for it (saf3r_adapters.kit.attention); with lean_attention every layer does.
        attend.takes_head_chunks = reads_index or self.lean_attention
        return attend

    # ---- removal ----------------------------------------------------------------------------------------------
    def undo_overrides(self) -> None:
        """The modules' own forwards back and no hooks (:meth:`remove` calls it); the input's context dropped."""
        super().undo_overrides()
        self._context = None
        self._end_positions()

    def __repr__(self):
        state = "active" if self.active else "removed"
        return f"<PatchHandle {self.adapter.name} {self.profile.model}: {len(self.sites)} global layers, {state}>"


def patch(model: nn.Module, profile: Any, *, adapter: Adapter | str | None = None,
          backend: str = "auto", parallel: "HeadParallel | None" = None,
          lean_attention: bool = False) -> PatchHandle:
    """Patch the global attention of ``model`` (this instance only) with ``profile``.

    Args:
        model: an upstream F3R model instance handled by an installed adapter.
        profile: a :class:`Profile` or anything :func:`load_profile` takes.
        adapter: the adapter (or its name) to use instead of resolving it from the model.
        backend: ``"auto"`` (fast kernels on CUDA where available, else the PyTorch reference), ``"reference"``,
            or ``"fast"`` (CUDA only; error where a kind has no fast kernel).
        parallel: a :class:`~saf3r_adapters.running.parallel.HeadParallel` to run the global attention head-parallel over
            its process group (every rank calls the model with the same full input; see :mod:`.parallel`).
        lean_attention: prepare q/k and attend a chunk of heads at a time in every global layer, not only in those
            that hold the per-input DINO index: the lowest peak memory (at or below the unpatched model's in every
            measured case, BENCHMARKS.md), for some speed (VGGT at 500 frames on an H200: 21.0 s against 18.2 s,
            measured with an earlier build whose index kernel was 1.4 s slower).
    Returns:
        A :class:`PatchHandle`; ``handle.remove()`` or ``with patch(...):`` restores the model.
    """
    if model in _PATCHED:
        raise Saf3rError("this model instance is already patched; remove() the existing patch first")
    try:  # a bad kernel setting ($SAF3R_PINNED_HOST_REGISTER, $SAF3R_SPARSE_SDPA, ...) fails here, not in a forward
        pinned.wanted()
        choices.check()
    except ValueError as exc:
        raise Saf3rError(str(exc)) from None
    registry = get_registry()
    if isinstance(adapter, str):
        adapter = registry.adapter(adapter)
    adapter = adapter or registry.resolve(model)
    if parallel is not None:
        return parallel.patch_handle(model, adapter, load_profile(profile, model), backend)
    return PatchHandle(model, adapter, load_profile(profile, model), backend, lean_attention=lean_attention)
