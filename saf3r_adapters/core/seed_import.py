"""Importer for the original SAF3R head-assignment JSON (``configs/sparse_attn/<model>/*.json`` of jndeng/SAF3R).

Format: ``{"<global layer>": [{"mode": ..., <mode params>, "head_ids": [...]}, ...]}``; heads not listed are
dense. Mode semantics follow ``saf3r/patch/sparse_attention.py`` of that code (commit a1957b9):

==================  =============================================================================================
original mode       saf3r kernel
==================  =============================================================================================
``full``            ``dense``
``skip``            ``skip``
``stride``          ``stride(stride, offset = head % stride if shift)``; ``include_as`` (default **true**) keeps the
                    special tokens and frame 0
``q_probe_topk``    ``qprobe_topk(stride | topk)`` (neither: topk 1024); ``include_as`` (default **false**)
``all_to_first``    ``anchor_frame(keep_special=false)``
``global_to_frame`` ``own_frame``
``broadcast_first`` ``broadcast_anchor``
``dino_topk``       ``dino_topk(topk=4 per frame, source="qk", special_stride = dino_sp2sp_stride,
                    keep_special=false)`` — the shipped inference config (``lazy_dino_topk``, ``topk: 4``); the JSON's
                    own ``topk`` is a placeholder the original ignores
==================  =============================================================================================
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelSpec, OwnFrame, QProbeTopK, Skip,
                           Stride)

from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.profile import Profile, provenance

if TYPE_CHECKING:
    from saf3r_adapters.core.adapter import OriginalModel

_META_KEYS = {"mode", "head_ids", "is_base", "is_first_dino"}
_MODE_KEYS = {
    "full": set(), "skip": set(), "all_to_first": set(), "global_to_frame": set(), "broadcast_first": set(),
    "stride": {"stride", "shift", "include_as"},
    "q_probe_topk": {"stride", "topk", "include_as", "q_sample_ratio"},
    "dino_topk": {"topk", "dino_sp2sp_stride"},
}
DINO_TOPK_PER_FRAME = 4


def is_original_format(data: Any) -> bool:
    return (isinstance(data, dict) and bool(data) and all(str(k).isdigit() for k in data)
            and all(isinstance(v, list) for v in data.values()))


def import_original(data: dict, where: str, adapter: str | None = None, model: str | None = None,
                    num_layers: int | None = None, num_heads: int | None = None) -> Profile:
    """Convert an original SAF3R JSON dict. Unless ``adapter`` is given, the model is the installed adapter whose
    :attr:`~saf3r_adapters.Adapter.original_profile` has the JSON's layer count."""
    layer_ids = sorted(int(k) for k in data)
    if adapter is None:
        guess = num_layers or (layer_ids[-1] + 1)
        found = original_model_with(guess)
        if found is None:
            raise Saf3rError(f"{where}: cannot tell which model this original SAF3R profile is for "
                             f"({guess} layers); pass the model (load_profile(path, model=...))")
        adapter, original = found
        model = original.model
        num_layers = num_layers or guess
        num_heads = num_heads or original.num_heads
    if num_layers is None or num_heads is None:
        raise Saf3rError(f"{where}: importing needs the model's layer and head counts")
    if layer_ids[-1] >= num_layers:
        raise Saf3rError(f"{where}: layer {layer_ids[-1]} out of range ({model} has {num_layers} global layers)")
    layers: list[list[KernelSpec]] = [[Dense()] * num_heads for _ in range(num_layers)]
    for key, groups in data.items():
        layer = int(key)
        seen: dict[int, str] = {}
        for i, group in enumerate(groups):
            here = f"{where}: layer {key} group {i}"
            if not isinstance(group, dict) or "mode" not in group or not isinstance(group.get("head_ids"), list):
                raise Saf3rError(f"{here}: expected {{'mode': ..., 'head_ids': [...]}}, got {group!r}")
            mode = group["mode"]
            if mode not in _MODE_KEYS:
                raise Saf3rError(f"{here}: unknown mode {mode!r} (known: {', '.join(sorted(_MODE_KEYS))})")
            unknown = set(group) - _META_KEYS - _MODE_KEYS[mode]
            if unknown:
                raise Saf3rError(f"{here}: unknown key(s) {', '.join(sorted(unknown))} for mode {mode!r}")
            for head in group["head_ids"]:
                if not isinstance(head, int) or not 0 <= head < num_heads:
                    raise Saf3rError(f"{here}: head {head!r} out of range ({model} has {num_heads} heads)")
                if head in seen:
                    raise Saf3rError(f"{here}: head {head} already assigned to mode {seen[head]!r}")
                seen[head] = mode
                layers[layer][head] = _convert(mode, group, head, here)
    return Profile(adapter=adapter, model=model, num_heads=num_heads, layers=layers,
                   provenance=provenance("import of an original SAF3R profile", source=str(where)))


def original_model_with(num_layers: int) -> "tuple[str, OriginalModel] | None":
    """``(adapter name, original model)`` of the installed adapter whose original SAF3R profiles have
    ``num_layers`` global layers, or None."""
    from saf3r_adapters.core.registry import get_registry

    for name, adapter in sorted(get_registry().adapters.items()):
        if adapter.original_profile is not None and adapter.original_profile.num_layers == num_layers:
            return name, adapter.original_profile
    return None


def _convert(mode: str, group: dict, head: int, where: str) -> KernelSpec:
    try:
        if mode == "full":
            return Dense()
        if mode == "skip":
            return Skip()
        if mode == "all_to_first":
            return AnchorFrame(keep_special=False)
        if mode == "global_to_frame":
            return OwnFrame()
        if mode == "broadcast_first":
            return BroadcastAnchor()
        if mode == "stride":
            stride = group.get("stride", 4)
            keep = bool(group.get("include_as", True))
            offset = head % stride if group.get("shift", False) else 0
            return Stride(stride=stride, offset=offset, keep_special=keep, keep_anchor=keep)
        if mode == "q_probe_topk":
            if group.get("q_sample_ratio", 1) != 1:
                raise ValueError("q_sample_ratio < 1 is not supported: saf3r scores keys with the exact mean query")
            keep = bool(group.get("include_as", False))
            if "stride" in group:
                return QProbeTopK(stride=group["stride"], keep_special=keep, keep_anchor=keep)
            return QProbeTopK(topk=group.get("topk", 1024), keep_special=keep, keep_anchor=keep)
        if mode == "dino_topk":
            return DinoTopK(topk=DINO_TOPK_PER_FRAME, source="qk", special_stride=group.get("dino_sp2sp_stride", 1),
                            keep_special=False)
    except (TypeError, ValueError) as exc:
        raise Saf3rError(f"{where}: {exc}") from None
    raise AssertionError(mode)
