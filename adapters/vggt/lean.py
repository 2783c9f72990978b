"""A memory-lean inference path for VGGT: the aggregator keeps only the layer outputs its heads read (:func:`lean`;
outputs bitwise those of the unpatched model). Why, how, and the memory it saves: docs/design.md, "VGGT's lean
path". It combines with :func:`saf3r_adapters.patch` in either order::

    with lean(model, dtype=torch.bfloat16), saf3r.patch(model, profile):
        predictions = model(images)
"""
from __future__ import annotations

from typing import Any, Iterable

import torch
from torch import nn

from saf3r_adapters import Saf3rError
from saf3r_adapters.kit.lean_path import LeanPathHandle

_OVERRIDES = ("forward", "_process_frame_attention", "_process_global_attention")


def head_layers(model: nn.Module, track: bool = True) -> dict[str, tuple[int, ...]]:
    """The aggregator layers each present head reads, from the heads' own configuration: ``{head name: layers}``
    with layer indices in ``[0, depth)``. ``track=False`` leaves the track head out."""
    depth = model.aggregator.depth
    reads: dict[str, Iterable[int]] = {}
    if getattr(model, "camera_head", None) is not None:
        reads["camera_head"] = [-1]  # CameraHead.forward reads aggregated_tokens_list[-1]
    for name in ("depth_head", "point_head"):
        head = getattr(model, name, None)
        if head is not None:
            reads[name] = head.intermediate_layer_idx
    track_head = getattr(model, "track_head", None)
    if track and track_head is not None:
        reads["track_head"] = track_head.feature_extractor.intermediate_layer_idx
    return {name: tuple(sorted({_layer_index(i, depth, name) for i in layers})) for name, layers in reads.items()}


def layer_output_bytes(model: nn.Module, num_frames: int, image_hw: tuple[int, int], element_size: int) -> int:
    """Bytes of one aggregator layer output ``[1, S, P, 2C]`` for ``num_frames`` images of ``image_hw`` (H, W):
    ``P = (H/14)(W/14) + 5``; ``element_size`` 4 for fp32, 2 for bf16."""
    agg = model.aggregator
    height, width = image_hw
    tokens = (height // agg.patch_size) * (width // agg.patch_size) + agg.patch_start_idx
    return num_frames * tokens * 2 * agg.camera_token.shape[-1] * element_size


class LeanHandle(LeanPathHandle):
    """A live lean path on one VGGT instance; ``remove()`` (or leaving the ``with`` block) restores it exactly.

    Attributes:
        keep_layers: the aggregator layers whose outputs are kept (sorted).
        dtype: the dtype kept outputs are stored in, or None for the dtype the blocks produce.
        last_kept_bytes: bytes of the kept layer outputs of the latest forward (None before the first).
        last_kept_dtype: their dtype (None before the first forward).
    """

    def __init__(self, model: nn.Module, keep_layers: tuple[int, ...], dtype: torch.dtype | None,
                 guard_track_head: bool):
        self.model, self.keep_layers, self.dtype = model, keep_layers, dtype
        agg = model.aggregator
        self._keep = frozenset(keep_layers)
        agg_class = type(agg)
        super().__init__(agg, {
            "_process_frame_attention": self._keeping(agg_class._process_frame_attention.__get__(agg)),
            "_process_global_attention": self._keeping(agg_class._process_global_attention.__get__(agg)),
            "forward": self._forward(agg_class.forward.__get__(agg))}, owner_name="aggregator")
        if dtype is not None:
            for norm in _head_input_norms(model):
                self._hooks.append(norm.register_forward_pre_hook(_cast_to_parameters))
        if guard_track_head:
            self._hooks.append(model.track_head.register_forward_pre_hook(_refuse_track_head))

    def _keeping(self, process):
        """``process`` (a bound ``_process_*_attention``) with the intermediates of unkept layers replaced by an
        empty placeholder and kept ones cast to ``self.dtype``."""
        def run(tokens, B, S, P, C, idx, pos=None):
            first = idx
            tokens, idx, intermediates = process(tokens, B, S, P, C, idx, pos=pos)
            placeholder = tokens.new_empty(0)
            kept = [(x if self.dtype is None else x.to(self.dtype)) if first + i in self._keep else placeholder
                    for i, x in enumerate(intermediates)]
            return tokens, idx, kept
        return run

    def _forward(self, upstream_forward):
        def forward(images: torch.Tensor):
            """Upstream ``Aggregator.forward(images [B, S, 3, H, W])`` → ``(outputs, patch_start_idx)``; outputs
            has one entry per layer: ``[B, S, P, 2C]`` at :attr:`keep_layers`, None elsewhere."""
            outputs, patch_start_idx = upstream_forward(images)
            outputs = [x if i in self._keep else None for i, x in enumerate(outputs)]
            self.note_kept(x for x in outputs if x is not None)
            return outputs, patch_start_idx
        return forward

    def describe(self, frame_counts: Iterable[int], image_hw: tuple[int, int]) -> dict[str, Any]:
        """What a benchmark records of this lean path: ``keep_layers``, the aggregator ``depth``, the storage
        ``dtype`` and, per frame count, the fp32 bytes of one layer output (:func:`layer_output_bytes`)."""
        return {"keep_layers": list(self.keep_layers), "depth": self._owner.depth,
                "dtype": "as produced" if self.dtype is None else str(self.dtype),
                "layer_output_bytes_fp32": {str(s): layer_output_bytes(self.model, s, image_hw, 4)
                                            for s in frame_counts}}

    def __repr__(self):
        state = "active" if self.active else "removed"
        dtype = "as produced" if self.dtype is None else str(self.dtype).replace("torch.", "")
        return f"<LeanHandle keeps layers {list(self.keep_layers)} ({dtype}), {state}>"


def lean(model: nn.Module, keep_layers: Iterable[int] | None = None, *, dtype: torch.dtype | None = None,
         track: bool = True) -> LeanHandle:
    """Make ``model`` (a ``vggt.models.vggt.VGGT`` instance) keep only the aggregator layer outputs it needs.

    Args:
        model: the VGGT instance (patched by saf3r or not).
        keep_layers: the layers to keep (negative indices count from the end); None: those the present heads
            read (:func:`head_layers`). Must cover every head that will run.
        dtype: store kept outputs in this dtype (``torch.bfloat16`` halves them; the heads upcast each chunk to
            their parameter dtype); None keeps the blocks' dtype and the outputs bitwise.
        track: False leaves the track head's layers out; the track head (run only when ``query_points`` are
            given) then raises :class:`Saf3rError` instead of running.
    Returns:
        A :class:`LeanHandle`; ``handle.remove()`` or ``with lean(model):`` restores the model.
    """
    agg = getattr(model, "aggregator", None)
    if agg is None or not all(hasattr(type(agg), name) for name in _OVERRIDES):
        raise Saf3rError(f"lean: expected a VGGT model (an aggregator with {', '.join(_OVERRIDES)}), got "
                         f"{type(model).__name__}")
    if dtype is not None and not (isinstance(dtype, torch.dtype) and dtype.is_floating_point):
        raise Saf3rError(f"lean: dtype must be a floating-point torch.dtype or None, got {dtype!r}")
    needed = head_layers(model, track)
    if keep_layers is None:
        keep = tuple(sorted({i for layers in needed.values() for i in layers}))
    else:
        keep = tuple(sorted({_layer_index(i, agg.depth, "keep_layers") for i in keep_layers}))
        for name, layers in needed.items():
            missing = sorted(set(layers) - set(keep))
            if missing:
                raise Saf3rError(f"lean: keep_layers {list(keep)} leaves out layer(s) {missing} that {name} reads")
    guard_track_head = not track and getattr(model, "track_head", None) is not None
    return LeanHandle(model, keep, dtype, guard_track_head)


def _layer_index(index: Any, depth: int, what: str) -> int:
    if isinstance(index, bool) or not isinstance(index, int) or not -depth <= index < depth:
        raise Saf3rError(f"lean: {what} refers to layer {index!r}; the aggregator has {depth} layers")
    return index % depth


def _head_input_norms(model: nn.Module) -> list[nn.Module]:
    """The LayerNorm each head applies first to the aggregated tokens it reads."""
    norms = []
    if getattr(model, "camera_head", None) is not None:
        norms.append(model.camera_head.token_norm)
    for name in ("depth_head", "point_head"):
        if getattr(model, name, None) is not None:
            norms.append(getattr(model, name).norm)
    if getattr(model, "track_head", None) is not None:
        norms.append(model.track_head.feature_extractor.norm)
    return norms


def _cast_to_parameters(module: nn.Module, args: tuple):
    x, *rest = args
    return (x.to(module.weight.dtype), *rest)


def _refuse_track_head(module: nn.Module, args: tuple):
    raise Saf3rError("lean(model, track=False) dropped the layers the track head reads; call the model without "
                     "query_points, or apply lean with track=True")
