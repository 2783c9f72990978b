"""The kernel-kind table: every kind saf3r knows, built-in or from a plugin, is one :class:`Kind` entry here.

An entry ties a kind name to its spec class (parameters, FLOPs, what it needs from the patch), its PyTorch
reference implementation, its optional fast path for CUDA tensors, and how displays draw it (short code, colour).
Profiles, the dispatcher, the profiler and ``saf3r inspect`` / the run report all read this table.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Callable

import torch

from . import reference
from .context import KernelContext
from .specs import AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelSpec, OwnFrame, QProbeTopK, Skip, Stride

KernelFn = Callable[[KernelSpec, torch.Tensor, torch.Tensor, torch.Tensor, KernelContext], torch.Tensor]
"""``fn(spec, q, k, v, ctx) -> out`` on one head group ``[B, Hg, N, D]``, output in v's dtype."""

UNKNOWN_COLOUR = "#bbbbbb"
"""Colour of a kind registered without one (plugin kinds)."""


@dataclass(frozen=True)
class Kind:
    """One kernel kind.

    Attributes:
        spec: the frozen :class:`KernelSpec` subclass; ``spec.kind`` is the name profiles use.
        reference: the PyTorch implementation, run on the CPU and wherever no fast path exists.
        fast: the implementation for CUDA tensors, or None (the reference runs there too). The built-in kinds'
            fast paths are filled in when :mod:`saf3r_kernels.fast` is imported, which the dispatcher does on the
            first CUDA call (so Triton is imported only when it can run).
        code: short name in the layer × head tables of ``saf3r inspect``.
        colour: its colour in ``saf3r inspect``'s PNG and the run report.
        dark: the colour is dark enough for white labels.
        per_query: the reference gives each query its own keys and holds an fp32 score block of one query chunk
            per head (:func:`bytes_per_head`); False where it calls SDPA on shared keys, O(N·D) per head like a
            fast path. Unknown kinds (plugins) are assumed per-query: the larger bound.
    """

    spec: type[KernelSpec]
    reference: KernelFn
    fast: KernelFn | None = None
    code: str = ""
    colour: str = UNKNOWN_COLOUR
    dark: bool = False
    per_query: bool = True

    @property
    def name(self) -> str:
        return self.spec.kind


KINDS: dict[str, Kind] = {}
"""kind name → :class:`Kind`; fill it through :func:`register_kind` (plugins: the ``saf3r_register_kernels`` hook)."""


def register_kind(spec: type[KernelSpec], reference: KernelFn, fast: KernelFn | None = None, *,
                  code: str | None = None, colour: str | None = None, dark: bool = False,
                  per_query: bool = True) -> Kind:
    """Add a kind to the table. ``code`` defaults to the kind name, ``colour`` to :data:`UNKNOWN_COLOUR`;
    ``per_query``: see :class:`Kind`. A name already taken by another spec class is an error (the same class again
    replaces its entry, e.g. on a reload)."""
    if not (isinstance(spec, type) and issubclass(spec, KernelSpec) and dataclasses.is_dataclass(spec)
            and isinstance(getattr(spec, "kind", None), str) and spec.kind):
        raise TypeError(f"register_kind expects a KernelSpec dataclass with a 'kind' name, got {spec!r}")
    for name, fn in (("reference", reference), ("fast", fast)):
        if not (callable(fn) or (name == "fast" and fn is None)):
            raise TypeError(f"register_kind({spec.kind!r}): {name} must be a function, got {fn!r}")
    if spec.kind in KINDS and KINDS[spec.kind].spec is not spec:
        raise ValueError(f"kernel kind {spec.kind!r} is already registered by {KINDS[spec.kind].spec.__module__}")
    entry = Kind(spec, reference, fast, code or spec.kind, colour or UNKNOWN_COLOUR, dark, per_query)
    KINDS[spec.kind] = entry
    return entry


def register_fast(kind: str, fn: KernelFn) -> None:
    """Give a registered kind its fast path (``saf3r_kernels.fast`` does this for the built-in kinds)."""
    KINDS[kind] = dataclasses.replace(lookup(kind), fast=fn)


def lookup(kind: str) -> Kind:
    """The entry of ``kind``; a ValueError naming the known kinds when there is none."""
    if kind not in KINDS:
        raise ValueError(f"unknown kernel kind {kind!r} (known: {', '.join(sorted(KINDS))})")
    return KINDS[kind]


def bytes_per_head(kind: str, fn: KernelFn, batch: int, num_tokens: int, head_dim: int) -> int:
    """Working memory one head of a call of ``fn`` (the implementation the dispatcher chose for ``kind``) holds,
    for callers that size head chunks (the profiler): a fast path, or the reference of a kind that is not
    :attr:`Kind.per_query`, O(N·D) (output and its fp32 error); the reference of a per-query kind an fp32 score
    block of one query chunk."""
    entry = lookup(kind)
    if fn is not entry.reference or not entry.per_query:
        return 3 * 4 * batch * num_tokens * head_dim
    return 2 * 4 * batch * min(num_tokens, reference.QUERY_CHUNK) * num_tokens


# The built-in kinds. Codes and a categorical palette (seaborn "deep"); skip is white: nothing is computed.
# Only dino_topk's reference is per-query; the others call SDPA on shared keys (broadcast_anchor: one frame's scores).
register_kind(Dense, reference.dense, code="dense", colour="#4d4d4d", dark=True, per_query=False)
register_kind(Skip, reference.skip, code="skip", colour="#ffffff", per_query=False)
register_kind(Stride, reference.shared_keys, code="S", colour="#4c72b0", dark=True, per_query=False)
register_kind(QProbeTopK, reference.qprobe_topk, code="Q", colour="#55a868", per_query=False)
register_kind(DinoTopK, reference.dino_topk, code="D", colour="#c44e52", dark=True)
register_kind(AnchorFrame, reference.shared_keys, code="anchor", colour="#8172b2", dark=True, per_query=False)
register_kind(OwnFrame, reference.own_frame, code="frame", colour="#ccb974", per_query=False)
register_kind(BroadcastAnchor, reference.broadcast_anchor, code="bcast", colour="#64b5cd", per_query=False)


# ---- specs from profiles ----------------------------------------------------------------------------------------
_PARAM_TYPES = {"int": (int,), "bool": (bool,), "str": (str,), "float": (float, int)}
"""Parameter annotations ``spec_from_dict`` checks, and the value types each accepts (an int is a valid float)."""


def spec_from_dict(data: dict[str, Any], where: str = "kernel") -> KernelSpec:
    """Build a spec from ``{"kind": ..., <params>}``; errors name ``where`` and the offending key."""
    if not isinstance(data, dict) or "kind" not in data:
        raise ValueError(f"{where}: expected a mapping with a 'kind' key, got {data!r}")
    kind = data["kind"]
    if kind not in KINDS:
        raise ValueError(f"{where}: unknown kernel kind {kind!r} (known: {', '.join(sorted(KINDS))})")
    cls = KINDS[kind].spec
    fields = {f.name: f for f in dataclasses.fields(cls)}
    params = {k: v for k, v in data.items() if k != "kind"}
    for key, value in params.items():
        if key not in fields:
            raise ValueError(f"{where}: unknown parameter {key!r} for kind {kind!r} (known: {', '.join(fields) or 'none'})")
        field = fields[key]
        # Annotations are strings under `from __future__ import annotations`, classes otherwise (plugin kinds).
        type_name = field.type if isinstance(field.type, str) else getattr(field.type, "__name__", "")
        if type_name not in _PARAM_TYPES:
            continue  # an annotation not checked here; the spec's __post_init__ may check the value
        expected = _PARAM_TYPES[type_name]
        type_ok = isinstance(value, expected) and not (isinstance(value, bool) and bool not in expected)
        if not type_ok and not (value is None and field.default is None):
            raise ValueError(f"{where}.{key}: expected {type_name}, got {value!r}")
    missing = [name for name, f in fields.items() if f.default is dataclasses.MISSING and name not in params]
    if missing:
        raise ValueError(f"{where}: kind {kind!r} needs parameter(s) {', '.join(missing)}")
    try:
        return cls(**params)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
