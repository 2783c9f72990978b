"""Kernel specs: what each sparse-attention kind computes, its parameters and its FLOP cost.

A spec is a small frozen dataclass. Equal specs are one head group: the dispatcher runs every head that shares a
spec in one batched call. ``flops(layout, head_dim)`` counts the multiply-adds of QKᵀ and PV (×2 each, so dense
attention costs ``4·N²·D``) for one head and one batch element; the profiler's FLOP budget and a profile's
sparsity are computed from it.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, ClassVar

from .layout import TokenLayout

@dataclass(frozen=True)
class KernelSpec:
    """Base class of the kernel specs: one sparse-attention kind with its parameters, for one head.

    A kernel maps a head's ``q, k, v`` ``[B, H, N, D]`` (``N = layout.num_tokens``) to its output ``[B, H, N, D]``.
    Subclasses are frozen dataclasses whose fields are the kind's parameters (int, bool, str or float, checked by
    :func:`spec_from_dict`); they set :attr:`kind`, implement :meth:`flops`, and are usable in profiles once their
    class is in the kind table (:func:`saf3r_kernels.kinds.register_kind`; plugins: the ``saf3r_register_kernels``
    hook, with a reference implementation and optionally a fast path).

    Attributes:
        kind: the kind's name in profiles, e.g. ``"stride"`` (a class attribute).
        needs_dino_index: the kind reads a per-input index cached in the :class:`KernelContext` (a class
            attribute): the patch keeps that index alive up to the last layer that reads it, and runs those
            layers' heads in chunks to make room for it.
    """

    kind: ClassVar[str]
    needs_dino_index: ClassVar[bool] = False

    @property
    def needs_dino_features(self) -> bool:
        """The kernel reads ``ctx.dino_features``, so the patch must install the adapter's DINO tap."""
        return False

    @property
    def index_key(self) -> tuple | None:
        """Which per-input index the head reads (None for kinds that read none): heads with equal keys share one
        index per input, at inference and when the profiler scores them."""
        return None

    def flops(self, layout: TokenLayout, head_dim: int) -> float:
        """Multiply-adds (×2) of QKᵀ and PV for one head and one batch element on ``layout``; dense attention
        costs ``4·N²·D``."""
        raise NotImplementedError

    def params(self) -> dict[str, Any]:
        """``{parameter: value}`` of every field."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def to_dict(self) -> dict[str, Any]:
        """``{"kind": ..., **params}``, what profiles store and :func:`spec_from_dict` reads."""
        return {"kind": self.kind, **self.params()}

    @property
    def label(self) -> str:
        """Short readable name from the parameters that differ from their defaults, e.g. ``stride-s4`` or
        ``qprobe_topk-s4-no_special-no_anchor``; profiles written by saf3r use it as the kernel's name."""
        parts = [self.kind]
        for name, value in self.params().items():
            if value == _default(type(self), name) or value is None:
                continue
            if isinstance(value, bool):
                parts.append(name.replace("keep_", "" if value else "no_"))
            elif isinstance(value, str):
                parts.append(value)
            else:
                parts.append(f"{_ABBREVIATIONS.get(name, name)}{value}")
        return "-".join(parts)


_ABBREVIATIONS = {"stride": "s", "topk": "k", "offset": "o", "block": "b", "special_stride": "ss"}


def built_from_qk(index_key: tuple | None) -> bool:
    """Whether the per-input index ``index_key`` (:attr:`KernelSpec.index_key`) is built from a head's own q·k
    (``dino_topk(source="qk")``: the input's first such head builds it, the later ones reuse it) rather than from
    the DINO features."""
    return index_key is not None and index_key[0] == "qk"


def _default(cls, name):
    f = {f.name: f for f in dataclasses.fields(cls)}[name]
    return f.default  # dataclasses.MISSING for required parameters, which therefore always show


def _check_positive(kind: str, **values):
    for name, value in values.items():
        if value is not None and value < 1:
            raise ValueError(f"{kind}: {name} must be >= 1, got {value}")


def _dense_flops(num_queries: float, num_keys: float, head_dim: int) -> float:
    return 4.0 * num_queries * num_keys * head_dim


@dataclass(frozen=True)
class Dense(KernelSpec):
    """Every query attends every key (the model's own attention)."""

    kind: ClassVar[str] = "dense"

    def flops(self, layout, head_dim):
        return _dense_flops(layout.num_tokens, layout.num_tokens, head_dim)


@dataclass(frozen=True)
class Skip(KernelSpec):
    """The head contributes zeros (its attention output is dropped before the output projection)."""

    kind: ClassVar[str] = "skip"

    def flops(self, layout, head_dim):
        return 0.0


@dataclass(frozen=True)
class _SharedKeys(KernelSpec):
    """Kinds where every query of a head attends the same key set (subclasses define ``keep_special`` and
    ``keep_anchor``)."""

    def num_extra_keys(self, layout: TokenLayout) -> int:
        """Upper bound of extra kept keys (special tokens, anchor frame) beyond the kind's own selection."""
        return (layout.num_special if self.keep_special else 0) + (layout.tokens_per_frame if self.keep_anchor else 0)

    def num_keys(self, layout: TokenLayout) -> int:
        raise NotImplementedError

    def flops(self, layout, head_dim):
        return _dense_flops(layout.num_tokens, self.num_keys(layout), head_dim)


@dataclass(frozen=True)
class Stride(_SharedKeys):
    """Keys ``offset, offset+stride, ...`` of the whole sequence, plus special tokens / anchor frame if kept."""

    kind: ClassVar[str] = "stride"
    stride: int
    offset: int = 0
    keep_special: bool = True
    keep_anchor: bool = True

    def __post_init__(self):
        _check_positive(self.kind, stride=self.stride)
        if not 0 <= self.offset < self.stride:
            raise ValueError(f"stride: offset must be in [0, stride), got offset={self.offset} stride={self.stride}")

    def num_keys(self, layout):
        return min(layout.num_tokens, math.ceil((layout.num_tokens - self.offset) / self.stride) + self.num_extra_keys(layout))


@dataclass(frozen=True)
class QProbeTopK(_SharedKeys):
    """Score keys by q̄·k (q̄ = mean query, i.e. the column mean of QKᵀ); every query attends the top keys.

    Exactly one of ``topk`` (a key count) and ``stride`` (keep ``max(1, N // stride)`` keys, as the original
    SAF3R code) is set. Kept special / anchor tokens come on top of the selected keys.
    """

    kind: ClassVar[str] = "qprobe_topk"
    topk: int = None  # type: ignore[assignment]
    stride: int = None  # type: ignore[assignment]
    keep_special: bool = True
    keep_anchor: bool = True

    def __post_init__(self):
        if (self.topk is None) == (self.stride is None):
            raise ValueError(f"qprobe_topk: set exactly one of topk and stride (got topk={self.topk}, stride={self.stride})")
        _check_positive(self.kind, topk=self.topk, stride=self.stride)

    def num_selected(self, layout: TokenLayout) -> int:
        k = self.topk if self.topk is not None else max(1, layout.num_tokens // self.stride)
        return min(k, layout.num_tokens)

    def num_keys(self, layout):
        return min(layout.num_tokens, self.num_selected(layout) + self.num_extra_keys(layout))

    def flops(self, layout, head_dim):
        scoring = 2.0 * layout.num_tokens * head_dim  # q̄·Kᵀ (the query mean is N·D adds, counted with it)
        return super().flops(layout, head_dim) + scoring


@dataclass(frozen=True)
class AnchorFrame(KernelSpec):
    """All queries attend the anchor frame's tokens (plus every special token if ``keep_special``)."""

    kind: ClassVar[str] = "anchor_frame"
    keep_special: bool = True

    def num_keys(self, layout: TokenLayout) -> int:
        extra = layout.num_special - layout.special_per_frame if self.keep_special else 0
        return layout.tokens_per_frame + extra

    def flops(self, layout, head_dim):
        return _dense_flops(layout.num_tokens, self.num_keys(layout), head_dim)


@dataclass(frozen=True)
class OwnFrame(KernelSpec):
    """Frame-local attention: each frame's queries attend their own frame (and the global tokens, if any);
    global-token queries attend everything."""

    kind: ClassVar[str] = "own_frame"

    def flops(self, layout, head_dim):
        frame_q = layout.num_frames * layout.tokens_per_frame
        return _dense_flops(frame_q, layout.tokens_per_frame + layout.global_tokens, head_dim) + _dense_flops(
            layout.global_tokens, layout.num_tokens, head_dim
        )


@dataclass(frozen=True)
class BroadcastAnchor(KernelSpec):
    """The anchor frame's own attention map A = softmax(q_a k_aᵀ) (T×T) is applied to every frame: O_f = A·V_f.
    Global-token queries attend everything."""

    kind: ClassVar[str] = "broadcast_anchor"

    def flops(self, layout, head_dim):
        t = layout.tokens_per_frame
        return (2.0 * t * t * head_dim  # anchor QKᵀ
                + 2.0 * layout.num_frames * t * t * head_dim  # A·V_f for every frame
                + _dense_flops(layout.global_tokens, layout.num_tokens, head_dim))


@dataclass(frozen=True)
class DinoTopK(KernelSpec):
    """Correspondence attention: each patch query attends, in every frame, the ``topk`` tokens most similar to it.

    Similarity comes from ``source``: ``"dino"`` (cosine of the adapter's DINO patch features, computed once per
    input and shared by every such head) or ``"qk"`` (the first ``dino_topk`` head's own q·k, per frame, shared by
    the later heads — what the original SAF3R code runs by default). ``mode="token"`` is exact per query;
    ``mode="block"`` lets ``block`` patch queries of a frame share the union of their key lists: a spatial tile
    (:meth:`~saf3r_kernels.layout.TokenLayout.patch_groups`: 4×4 patches for 16, 8×8 for 64), since neighbours in 2D
    share more correspondences than a strip of one row (before 2026-12-16, ``block`` consecutive patches).
    Special-token queries attend every ``special_stride``-th key (1 = dense); patch queries also attend every
    special token if ``keep_special``.
    """

    kind: ClassVar[str] = "dino_topk"
    needs_dino_index: ClassVar[bool] = True
    topk: int = 4
    mode: str = "token"
    block: int = 64
    source: str = "dino"
    special_stride: int = 1
    keep_special: bool = True

    def __post_init__(self):
        _check_positive(self.kind, topk=self.topk, block=self.block, special_stride=self.special_stride)
        if self.mode not in ("token", "block"):
            raise ValueError(f"dino_topk: mode must be 'token' or 'block', got {self.mode!r}")
        if self.source not in ("dino", "qk"):
            raise ValueError(f"dino_topk: source must be 'dino' or 'qk', got {self.source!r}")

    @property
    def needs_dino_features(self) -> bool:
        return self.source == "dino"

    @property
    def index_key(self) -> tuple[str, int]:
        """``(source, topk)``: every ``dino_topk`` head with the same source and Top-K reads one index (``"qk"``:
        built from the first such head's q·k of the input)."""
        return self.source, self.topk

    def keys_per_patch_query(self, layout: TokenLayout) -> int:
        """Keys per patch query; for ``mode="block"`` the worst case (no overlap inside a block)."""
        per_frame = min(self.topk, layout.num_patches)
        if self.mode == "block":
            per_frame = min(per_frame * min(self.block, layout.num_patches), layout.num_patches)
        return layout.num_frames * per_frame + (layout.num_special if self.keep_special else 0)

    def flops(self, layout, head_dim):
        patch_q = layout.num_frames * layout.num_patches
        special_q = layout.num_tokens - patch_q
        return _dense_flops(patch_q, self.keys_per_patch_query(layout), head_dim) + _dense_flops(
            special_q, math.ceil(layout.num_tokens / self.special_stride), head_dim
        )
