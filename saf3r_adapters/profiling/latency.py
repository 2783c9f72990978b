"""Measured kernel latencies, the time cost model of the profiler (``saf3r profile --budget time``):
:class:`LatencyTable` and :func:`latency_table`. The model and where tables come from: docs/design.md, "Latency
tables".
"""
from __future__ import annotations

import contextlib
import datetime
import json
import math
import os
import platform
import re
import statistics
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Iterable, Sequence

import torch

from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelContext, KernelSpec, LayerPlan,
                           OwnFrame, QProbeTopK, Skip, Stride, TokenLayout, choices, run_layer, spec_from_dict)
from saf3r_kernels.attend import sparse_sdpa_choice

from saf3r_adapters.core.errors import Saf3rError

TABLE_VERSION = 1
SHIPPED_DIR = Path(__file__).resolve().parent / "latency_tables"
CUDA_LAYOUT = TokenLayout(64, (28, 37), special_before=5)
"""VGGT's token layout at 518×392 input (a 28×37 patch grid, 5 special tokens per frame), 64 frames: N = 66,624."""
CPU_LAYOUT = TokenLayout(8, (6, 6), special_before=1)
"""A small layout for CPU tables (N = 296): reference kernels on the CPU, for tests and CPU profiling."""
CUDA_SHAPE = (16, 64)
CPU_SHAPE = (4, 32)
"""Heads and head dim of the measured layer (VGGT, π³: 16 × 64)."""
DINO_FEATURE_DIM = 1024
"""Channels of the DINO features the ``source="dino"`` index is measured with (ViT-L, the VGGT/π³ backbone)."""
PARAM_POWERS = range(1, 10)
"""Strides of the measured ``stride`` / ``qprobe_topk`` entries: 2¹ … 2⁹."""
TABLE_TOPK = (4, 16, 64)
"""Per-frame Top-K of the measured ``dino_topk`` entries (the profiler's candidates)."""


# ---- which specs a table measures, and how a spec finds its entry ------------------------------------------------
def table_specs() -> list[KernelSpec]:
    """The spec grid every table measures: strides and q-probe at 2¹…2⁹, DINO Top-K (token mode, both index
    sources) at :data:`TABLE_TOPK`, anchor frame, own frame and broadcast anchor."""
    specs: list[KernelSpec] = [Stride(1 << j) for j in PARAM_POWERS]
    specs += [QProbeTopK(stride=1 << j) for j in PARAM_POWERS]
    specs += [DinoTopK(topk=k, source=source) for source in ("qk", "dino") for k in TABLE_TOPK]
    specs += [AnchorFrame(), OwnFrame(), BroadcastAnchor()]
    return specs


def variant_key(spec: KernelSpec) -> tuple[str, float | None]:
    """``(variant, parameter)``: entries of one variant differ by one numeric parameter (stride, Top-K), looked up
    nearest on a log scale; the variant is the kind plus what changes the kernel's code path (DINO mode / source)."""
    if isinstance(spec, (Stride, QProbeTopK)):
        if isinstance(spec, QProbeTopK) and spec.stride is None:
            return spec.kind + "-topk", float(spec.topk)
        return spec.kind, float(spec.stride)
    if isinstance(spec, DinoTopK):
        return f"{spec.kind}-{spec.mode}-{spec.source}", float(spec.topk)
    return spec.kind, None


@dataclass
class LatencyEntry:
    spec: dict[str, Any]
    time_ratio: float
    """Time of the spec on the measured layer / time of dense SDPA on it (same heads)."""
    flop_ratio: float
    """FLOPs of the spec / dense FLOPs at the table's layout."""
    build_heads: float = 0.0
    """Per-input cost (DINO index and key lists), in dense-head times at the table's layout."""
    first_call_s: float = 0.0
    """The first call (compile, autotune, caches), seconds; not part of the ratios."""

    @property
    def slowdown(self) -> float:
        return self.time_ratio / self.flop_ratio if self.flop_ratio > 0 else 1.0


@dataclass
class LatencyTable:
    device: str
    layout: dict[str, Any]
    num_heads: int
    head_dim: int
    dtype: str
    backend: str
    dense_s: float
    """Dense SDPA on the measured layer (all heads), seconds."""
    entries: dict[str, LatencyEntry]
    """By spec label."""
    measured: dict[str, Any] = field(default_factory=dict)
    """When and with what it was measured (torch version, timer, repetitions)."""
    source: str = ""
    """Where this table was read from (not saved)."""

    # ---- estimates ------------------------------------------------------------------------------------------
    def entry(self, spec: KernelSpec) -> LatencyEntry:
        """The spec's entry, or the nearest one of its variant (see the module docstring)."""
        if spec.label in self.entries:
            return self.entries[spec.label]
        variant, param = variant_key(spec)
        keys = [(variant_key(spec_from_dict(e.spec)), e) for e in self.entries.values()]
        same = [(key[1], e) for key, e in keys if key[0] == variant]
        if not same:
            known = sorted({key[0] for key, _ in keys})
            raise Saf3rError(f"latency table for {self.device}: no entry for kernel {spec.label} (variant "
                             f"{variant!r}; measured: {', '.join(known)})")
        if param is None:
            return same[0][1]
        return min(same, key=lambda pe: abs(math.log(pe[0]) - math.log(param)))[1]

    def prices(self, spec: KernelSpec) -> bool:
        """Whether :meth:`time_ratio` can estimate ``spec`` (an entry of its variant was measured)."""
        if isinstance(spec, (Dense, Skip)):
            return True
        try:
            self.entry(spec)
        except Saf3rError:
            return False
        return True

    def time_ratio(self, spec: KernelSpec, layout: TokenLayout, head_dim: int) -> float:
        """Estimated time of ``spec`` on ``layout`` as a multiple of dense attention's time there (per head)."""
        if isinstance(spec, (Dense, Skip)):  # dense is the unit; a skipped head runs nothing
            return 1.0 if isinstance(spec, Dense) else 0.0
        flops = spec.flops(layout, head_dim) / Dense().flops(layout, head_dim)
        return self.entry(spec).slowdown * flops

    def build_heads(self, spec: KernelSpec) -> float:
        """Per-input build cost of ``spec`` (its DINO index and lists), in dense-head times; 0 for other kinds."""
        return self.entry(spec).build_heads if spec.index_key is not None else 0.0

    def dense_time(self, layout: TokenLayout, num_heads: int, head_dim: int) -> float:
        """Estimated seconds of dense attention of ``num_heads`` heads on ``layout``: the measured dense layer
        (``dense_s``) scaled by heads and by dense FLOPs from the table's layout."""
        table_layout = layout_from_dict(self.layout)
        return (self.dense_s * num_heads / self.num_heads * Dense().flops(layout, head_dim)
                / Dense().flops(table_layout, self.head_dim))

    def index_builds(self, specs: Iterable[KernelSpec]) -> float:
        """Per-input builds of ``specs``, in dense-head times: each distinct index (``index_key``) once, as a
        forward builds it once and shares it with every later head that uses it."""
        builds: dict[tuple, float] = {}
        for spec in specs:
            if spec.index_key is not None:
                builds.setdefault(spec.index_key, self.build_heads(spec))
        return sum(builds.values())

    def forward_time(self, layers: Sequence[Sequence[KernelSpec]], layout: TokenLayout, head_dim: int) -> float:
        """Estimated seconds of one forward's global attention with the per-layer head kernels ``layers`` (a
        profile's ``layers``) on ``layout``: every head's :meth:`time_ratio` and each distinct per-input index
        build once, in dense-head times at :meth:`dense_time`'s rate. What :func:`measure_global_attention`
        measures, as the table predicts it."""
        heads = [spec for specs in layers for spec in specs]
        head_times = sum(self.time_ratio(spec, layout, head_dim) for spec in heads)
        return (head_times + self.index_builds(heads)) * self.dense_time(layout, 1, head_dim)

    # ---- files ----------------------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data.pop("source")
        return {"saf3r_latency_table": TABLE_VERSION, **data}

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "") -> "LatencyTable":
        if not isinstance(data, dict) or data.get("saf3r_latency_table") != TABLE_VERSION:
            raise Saf3rError(f"{source or 'latency table'}: not a saf3r latency table (version {TABLE_VERSION})")
        data = {k: v for k, v in data.items() if k != "saf3r_latency_table"}
        try:
            data["entries"] = {name: LatencyEntry(**e) for name, e in data["entries"].items()}
            return cls(**data, source=source)
        except (KeyError, TypeError) as exc:
            raise Saf3rError(f"{source or 'latency table'}: malformed ({exc})") from None

    def save(self, path: str | os.PathLike) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=1) + "\n")
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> "LatencyTable":
        path = Path(path)
        try:
            data = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise Saf3rError(f"latency table {path}: {exc}") from None
        return cls.from_dict(data, source=str(path))

    def describe(self) -> str:
        lay = self.layout
        return (f"{self.device} ({self.source or 'measured now'}; {lay['num_frames']} frames of "
                f"{lay['grid'][0]}x{lay['grid'][1]}, {self.num_heads} heads x {self.head_dim}, {self.dtype})")


def layout_to_dict(layout: TokenLayout) -> dict[str, Any]:
    """The record of ``layout`` in a table's ``layout`` and a profile's ``search.layout`` (plain JSON/YAML)."""
    data = asdict(layout)
    data["grid"] = list(layout.grid)
    return data


def layout_from_dict(data: dict[str, Any]) -> TokenLayout:
    """Inverse of :func:`layout_to_dict`."""
    return TokenLayout(**{**data, "grid": tuple(data["grid"])})


# ---- measuring ---------------------------------------------------------------------------------------------------
def device_name(device: torch.device | str) -> str:
    """A file-name slug of the device: the CUDA card's name (``nvidia-h100-80gb-hbm3``), or ``cpu-<machine>``."""
    device = torch.device(device)
    if device.type == "cuda":
        name = torch.cuda.get_device_name(device)
    else:
        name = f"{device.type}-{platform.machine() or 'unknown'}"
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")


class _Timer:
    """Seconds of one call: CUDA events on CUDA (after a synchronize), the host clock elsewhere."""

    def __init__(self, device: torch.device):
        self.cuda = device.type == "cuda"

    def __call__(self, fn) -> float:
        if self.cuda:
            start, end = torch.cuda.Event(enable_timing=True), torch.cuda.Event(enable_timing=True)
            torch.cuda.synchronize()
            start.record()
            fn()
            end.record()
            torch.cuda.synchronize()
            return start.elapsed_time(end) / 1e3
        begin = time.perf_counter()
        fn()
        return time.perf_counter() - begin


def random_layer(layout: TokenLayout, heads: int, head_dim: int, device: torch.device, dtype: torch.dtype,
                 seed: int = 0) -> tuple[torch.Tensor, ...]:
    """``(q, k, v [1, H, N, D], dino [1, S, P, C])`` random inputs of one global layer at ``layout``: q and k share
    a low-rank component so that attention is not uniform."""
    gen = torch.Generator(device=device).manual_seed(seed)

    def rand(*shape):
        return torch.randn(*shape, generator=gen, device=device, dtype=dtype)

    shared = rand(1, heads, 1, head_dim)
    n = layout.num_tokens
    q, k, v = rand(1, heads, n, head_dim) + shared, rand(1, heads, n, head_dim) + shared, rand(1, heads, n, head_dim)
    return q, k, v, rand(1, layout.num_frames, layout.num_patches, DINO_FEATURE_DIM)


def measure_latency_table(device: torch.device | str, layout: TokenLayout | None = None,
                          num_heads: int | None = None, head_dim: int | None = None,
                          dtype: torch.dtype | None = None, backend: str = "auto", repeats: int = 7,
                          specs: Sequence[KernelSpec] | None = None, progress: bool = False,
                          seed: int = 0) -> LatencyTable:
    """Measure a :class:`LatencyTable` on ``device``.

    Each spec runs on one global layer of random q/k/v (:func:`random_layer`) with the default layout and shape of
    the device type (see the module docstring) unless given. Per spec: one first call (timed apart), then the median
    of ``repeats`` calls with the per-input context kept (the steady state: DINO index and lists cached) and, for
    ``dino_topk``, the median of ``repeats`` calls on a fresh context; their difference is the per-input build.
    Dense SDPA is timed the same way, as the unit. The kept keys' SDPA runs as at the long sequences the table
    stands for: under ``$SAF3R_SPARSE_SDPA=default``, torch's choice, not the flash a layout this small would get
    (``saf3r_kernels.attend.SMALL_FORWARD_TOKENS``).
    """
    device = torch.device(device)
    cuda = device.type == "cuda"
    layout = layout or (CUDA_LAYOUT if cuda else CPU_LAYOUT)
    heads, dim = (num_heads or (CUDA_SHAPE if cuda else CPU_SHAPE)[0]), (head_dim or (CUDA_SHAPE if cuda else CPU_SHAPE)[1])
    dtype = dtype or (torch.bfloat16 if cuda else torch.float32)
    q, k, v, dino = random_layer(layout, heads, dim, device, dtype, seed)
    timer = _Timer(device)

    def context():
        return KernelContext(layout, dino)

    def run(spec, ctx):
        return lambda: run_layer(LayerPlan([spec] * heads), q, k, v, ctx, backend)

    def median(fn, make_ctx=None):
        return statistics.median(timer(fn if make_ctx is None else fn(make_ctx())) for _ in range(repeats))

    long_sequences = (choices.using({choices.SPARSE_SDPA: "torch"}) if sparse_sdpa_choice() == "default"
                      else contextlib.nullcontext())
    with long_sequences:
        dense_first = timer(run(Dense(), context()))
        dense_s = median(run(Dense(), context()))
        dense_flops = Dense().flops(layout, dim)
        entries = {}
        for spec in specs if specs is not None else table_specs():
            ctx = context()
            first = timer(run(spec, ctx))
            steady = median(run(spec, ctx))
            build = 0.0
            if isinstance(spec, DinoTopK):
                fresh = median(lambda c: run(spec, c), context)
                build = max(0.0, fresh - steady) / (dense_s / heads)
            entries[spec.label] = LatencyEntry(spec.to_dict(), steady / dense_s, spec.flops(layout, dim) / dense_flops,
                                               build, first)
            if progress:
                print(f"latency {spec.label}: {steady / dense_s:.3g}x dense"
                      + (f", build {build:.3g} dense heads" if build else "") + f" (first call {first:.2f} s)",
                      file=sys.stderr, flush=True)
    return LatencyTable(
        device=device_name(device), layout=layout_to_dict(layout), num_heads=heads, head_dim=dim,
        dtype=str(dtype).removeprefix("torch."), backend=backend, dense_s=dense_s, entries=entries,
        measured={"created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                  "torch": torch.__version__, "timer": "cuda events" if cuda else "perf_counter",
                  "repeats": repeats, "dense_first_call_s": dense_first,
                  "card": torch.cuda.get_device_name(device) if cuda else platform.processor() or platform.machine()})


def measure_global_attention(layers: Sequence[Sequence[KernelSpec]], layout: TokenLayout, head_dim: int,
                             device: torch.device | str, dtype: torch.dtype | None = None, backend: str = "auto",
                             repeats: int = 3, seed: int = 0) -> float:
    """Seconds of one forward's global attention with the per-layer head kernels ``layers`` (a profile's
    ``layers``) at ``layout``: every layer's plan on one :func:`random_layer` (bf16 on CUDA, fp32 elsewhere), one
    :class:`KernelContext` per forward (per-input indices built once, as at inference); the median of ``repeats``
    forwards after a first one (compiles, timed apart by the caller if needed). What a profile's measured time is
    compared on: the chosen profile against its uniform baseline."""
    device = torch.device(device)
    dtype = dtype or (torch.bfloat16 if device.type == "cuda" else torch.float32)
    q, k, v, dino = random_layer(layout, len(layers[0]), head_dim, device, dtype, seed)
    plans = [LayerPlan(specs) for specs in layers]
    timer = _Timer(device)

    def forward():
        ctx = KernelContext(layout, dino)
        for plan in plans:
            run_layer(plan, q, k, v, ctx, backend)

    forward()
    return statistics.median(timer(forward) for _ in range(repeats))


# ---- finding a table -----------------------------------------------------------------------------------------------
def cache_dir() -> Path:
    """``$SAF3R_CACHE_DIR``, else ``~/.cache/saf3r``."""
    return Path(os.environ.get("SAF3R_CACHE_DIR") or Path.home() / ".cache" / "saf3r")


def table_file(name: str) -> str:
    return f"latency-{name}.json"


def latency_table(device: torch.device | str, path: str | os.PathLike | None = None, measure: bool = True,
                  backend: str = "auto") -> LatencyTable | None:
    """The latency table for ``device``: ``path`` if given; else the shipped one, the cached one, or (``measure``)
    one measured now and cached (one line on stderr). None if there is none and ``measure`` is False."""
    if path is not None:
        return LatencyTable.load(path)
    name = device_name(device)
    for candidate in (SHIPPED_DIR / table_file(name), cache_dir() / table_file(name)):
        if candidate.is_file():
            return LatencyTable.load(candidate)
    if not measure:
        return None
    target = cache_dir() / table_file(name)
    print(f"saf3r: no latency table for {name}; measuring one now (cached in {target})", file=sys.stderr, flush=True)
    table = measure_latency_table(device, backend=backend)
    table.save(target)
    table.source = str(target)
    return table
