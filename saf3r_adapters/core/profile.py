"""The saf3r profile: which kernel every head of every global layer uses.

On disk a profile is YAML (``saf3r_profile.yaml``)::

    saf3r_profile: 1                      # schema version
    model: {adapter: da3, name: da3-small, num_layers: 4, num_heads: 6, head_dim: 64}
    kernels:                              # named kernel specs, referenced by the layers
      dense: {kind: dense}
      stride(stride=8): {kind: stride, stride: 8}
    layers:                               # every global layer, one kernel name per head
      0: [dense, stride(stride=8), ...]
    provenance: {made_by: ..., saf3r_version: ..., created: ...}
    search: {...}                         # written by the profiler: sparsity, calibration, per-head NMSE

Layer indices count global layers only. Every layer and every head is listed: nothing is dense by omission.
"""
from __future__ import annotations

import collections
import collections.abc
import datetime
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import yaml

from saf3r_kernels import Dense, KernelSpec, TokenLayout, spec_from_dict

from saf3r_adapters.core.errors import Saf3rError

SCHEMA_VERSION = 1
_TOP_KEYS = {"saf3r_profile", "model", "kernels", "layers", "provenance", "search"}
_MODEL_KEYS = {"adapter", "name", "num_layers", "num_heads", "head_dim"}


@dataclass
class Profile:
    """Which kernel every head of every global-attention layer of one model uses; what :func:`saf3r_adapters.patch`
    applies and the profiler writes. Loaded with :func:`saf3r_adapters.load_profile`, made uniform with
    :func:`saf3r_adapters.uniform_profile`; saved as the YAML of the module docstring.

    A global layer of a model run on images ``[B, S, 3, H, W]`` attends over ``[B, H_heads, N, D]`` with
    ``N = S · tokens_per_frame + global tokens`` (:class:`saf3r_kernels.TokenLayout`); the profile gives each of
    its ``num_heads`` heads one :class:`~saf3r_kernels.KernelSpec`. Layers count global layers only (``0..L-1``,
    the order of :meth:`Adapter.global_sites`), and every head is listed: nothing is dense by omission.

    Attributes:
        adapter: name of the adapter the profile is for (e.g. ``da3``); :meth:`check_model` refuses a model
            handled by another.
        model: the model identity it was made for (:meth:`Adapter.model_identity`, e.g. ``da3-small``); another
            identity with the same layer and head counts is accepted with a warning.
        num_heads: heads per global layer H.
        layers: ``L`` tuples of ``H`` kernel specs; ``layers[l][h]`` is the kernel of head ``h`` of global layer
            ``l``. Equal specs within a layer run as one batched head group.
        head_dim: head dimension D, or None when not recorded (then not checked; :meth:`sparsity` assumes 64).
        provenance: how the profile was made: ``made_by`` (the tool), ``saf3r_version``, ``created`` (ISO time)
            and tool-specific keys (e.g. ``source``, ``kernel``).
        search: what :func:`saf3r_adapters.profile_model` recorded, None for other profiles: ``method``,
            ``metric``, ``budget`` (``flops`` or ``time``), ``tie_rule``, ``qk_index`` (owner head, Top-K used),
            ``sparsity_target`` and ``sparsity``, ``layout`` and ``head_dim`` of the calibration input,
            ``calibration``, ``baseline`` (the uniform stride), ``budget_flops_per_head``,
            ``dense_flops_per_head``, ``cost`` (profile vs baseline, in FLOPs and estimated time), ``candidates``
            (name, kernel, costs), ``over_budget``, ``unpriced``, ``choice`` (per head ``[L][H]``: ``reason``,
            ``best``, ``best_nmse``, ``cost``) and, where timed, ``candidate_seconds``.
    """

    adapter: str
    model: str
    num_heads: int
    layers: list[tuple[KernelSpec, ...]]
    """``layers[l][h]``: the kernel of head h of global layer l."""
    head_dim: int | None = None
    provenance: dict[str, Any] = field(default_factory=dict)
    search: dict[str, Any] | None = None

    def __post_init__(self):
        self.layers = [tuple(heads) for heads in self.layers]
        for layer, heads in enumerate(self.layers):
            if len(heads) != self.num_heads:
                raise Saf3rError(f"profile layer {layer}: {len(heads)} heads, expected {self.num_heads}")

    @property
    def num_layers(self) -> int:
        return len(self.layers)

    # ---- queries ----------------------------------------------------------------------------------------------
    def kinds(self) -> list[list[str]]:
        """``[L][H]`` kernel kind names."""
        return [[spec.kind for spec in heads] for heads in self.layers]

    def counts(self) -> collections.Counter:
        """How many heads use each kernel (by label)."""
        return collections.Counter(spec.label for heads in self.layers for spec in heads)

    def uses(self, spec_type: type) -> bool:
        return any(isinstance(spec, spec_type) for heads in self.layers for spec in heads)

    def resolved_head_dim(self, head_dim: int | None = None) -> int:
        """``head_dim`` if given, else the recorded one, else 64 (every supported model's; the original SAF3R
        profiles record none): the head dimension FLOPs and times of this profile are computed at."""
        return head_dim or self.head_dim or 64

    def sparsity(self, layout: TokenLayout, head_dim: int | None = None) -> float:
        """Share of dense global-attention FLOPs the profile skips on ``layout``."""
        d = self.resolved_head_dim(head_dim)
        dense = Dense().flops(layout, d) * self.num_layers * self.num_heads
        kept = sum(spec.flops(layout, d) for heads in self.layers for spec in heads)
        return 1.0 - kept / dense

    # ---- validation against a model -----------------------------------------------------------------------------
    def check_model(self, adapter, sites: Sequence, model_identity: str) -> None:
        """Raise :class:`Saf3rError` if this profile does not fit the model (adapter, layer/head counts)."""
        if self.adapter != adapter.name:
            raise Saf3rError(f"profile is for adapter {self.adapter!r} ({self.model}), the model is handled by "
                             f"{adapter.name!r} ({model_identity})")
        if self.num_layers != len(sites):
            raise Saf3rError(f"profile for {self.model} has {self.num_layers} global layers, {model_identity} "
                             f"has {len(sites)}")
        for site in sites:
            if site.num_heads != self.num_heads:
                raise Saf3rError(f"profile for {self.model} has {self.num_heads} heads per layer, global layer "
                                 f"{site.layer} of {model_identity} ({site.path}) has {site.num_heads}")
            if self.head_dim is not None and site.head_dim != self.head_dim:
                raise Saf3rError(f"profile for {self.model} has head_dim {self.head_dim}, global layer "
                                 f"{site.layer} of {model_identity} has {site.head_dim}")
        if self.model != model_identity:
            import warnings

            warnings.warn(f"profile was made for {self.model}, applying it to {model_identity} (same layer and "
                          "head counts)", stacklevel=3)

    # ---- serialization ------------------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        names: dict[KernelSpec, str] = {}
        for heads in self.layers:
            for spec in heads:
                names.setdefault(spec, spec.label)
        model = {"adapter": self.adapter, "name": self.model, "num_layers": self.num_layers,
                 "num_heads": self.num_heads}
        if self.head_dim is not None:
            model["head_dim"] = self.head_dim
        out: dict[str, Any] = {
            "saf3r_profile": SCHEMA_VERSION,
            "model": model,
            "kernels": {name: spec.to_dict() for spec, name in names.items()},
            "layers": {layer: [names[s] for s in heads] for layer, heads in enumerate(self.layers)},
            "provenance": dict(self.provenance),
        }
        if self.search is not None:
            out["search"] = self.search
        return out

    @classmethod
    def from_dict(cls, data: Any, where: str = "profile") -> "Profile":
        if not isinstance(data, dict):
            raise Saf3rError(f"{where}: expected a mapping at the top level")
        unknown = set(data) - _TOP_KEYS
        if unknown:
            raise Saf3rError(f"{where}: unknown key(s) {', '.join(sorted(map(str, unknown)))} "
                             f"(known: {', '.join(sorted(_TOP_KEYS))})")
        version = data.get("saf3r_profile")
        if version != SCHEMA_VERSION:
            raise Saf3rError(f"{where}: saf3r_profile version {version!r} is not supported (this saf3r reads "
                             f"version {SCHEMA_VERSION})")
        model = _need(data, "model", dict, where)
        unknown = set(model) - _MODEL_KEYS
        if unknown:
            raise Saf3rError(f"{where}: model: unknown key(s) {', '.join(sorted(unknown))}")
        num_layers = _need(model, "num_layers", int, f"{where}: model")
        num_heads = _need(model, "num_heads", int, f"{where}: model")
        head_dim = _need(model, "head_dim", int, f"{where}: model") if "head_dim" in model else None
        provenance = _need(data, "provenance", dict, where) if data.get("provenance") is not None else {}
        search = _need(data, "search", dict, where) if data.get("search") is not None else None
        kernels_raw = _need(data, "kernels", dict, where)
        kernels = {}
        for name, spec in kernels_raw.items():
            try:
                kernels[name] = spec_from_dict(spec, f"{where}: kernels.{name}")
            except ValueError as exc:
                raise Saf3rError(str(exc)) from None
        layers_raw = _need(data, "layers", dict, where)
        # JSON keys are strings: layer "3" is layer 3.
        layers_raw = {int(k) if isinstance(k, str) and k.isdigit() else k: v for k, v in layers_raw.items()}
        layers = []
        for layer in range(num_layers):
            if layer not in layers_raw:
                raise Saf3rError(f"{where}: layers.{layer} missing (model.num_layers is {num_layers})")
            heads = layers_raw[layer]
            if not isinstance(heads, list) or len(heads) != num_heads:
                raise Saf3rError(f"{where}: layers.{layer}: expected a list of {num_heads} kernel names "
                                 f"(model.num_heads), got {heads!r}")
            for head, name in enumerate(heads):
                if not isinstance(name, collections.abc.Hashable) or name not in kernels:
                    raise Saf3rError(f"{where}: layers.{layer}[{head}]: unknown kernel {name!r} "
                                     f"(defined: {', '.join(map(str, kernels))})")
            layers.append(tuple(kernels[name] for name in heads))
        extra = set(layers_raw) - set(range(num_layers))
        if extra:
            raise Saf3rError(f"{where}: layers.{sorted(map(str, extra))[0]}: layer out of range "
                             f"(model.num_layers is {num_layers})")
        return cls(adapter=_need(model, "adapter", str, f"{where}: model"),
                   model=_need(model, "name", str, f"{where}: model"), num_heads=num_heads, layers=layers,
                   head_dim=head_dim, provenance=dict(provenance), search=search)

    def save(self, path: str | os.PathLike) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(yaml.safe_dump(self.to_dict(), sort_keys=False, width=120, default_flow_style=None))
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Profile":
        return cls.from_dict(_read_yaml(path), where=str(path))


def _need(data: dict, key: str, typ: type, where: str):
    if key not in data:
        raise Saf3rError(f"{where}: missing key {key!r}")
    value = data[key]
    if not isinstance(value, typ) or (typ is int and isinstance(value, bool)):
        raise Saf3rError(f"{where}: {key} must be {typ.__name__}, got {value!r}")
    return value


def _read_yaml(path) -> Any:
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except yaml.YAMLError as exc:
        raise Saf3rError(f"{path}: not valid YAML/JSON: {exc}") from None


def provenance(made_by: str, **extra) -> dict[str, Any]:
    from saf3r_adapters import __version__

    return {"made_by": made_by, "saf3r_version": __version__,
            "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"), **extra}
