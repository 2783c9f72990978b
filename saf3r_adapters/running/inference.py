"""The steps of running a model on image files, patched or not: inputs, device and dtype, the model and its
profile, the timed forward. :class:`~saf3r_adapters.running.session.RunSession` chains them once for ``saf3r run``,
``eval``, ``demo`` and ``profile``.

    adapter, model, weights = load_model("da3-small", "random", resolve_device("cpu"))
    inputs = adapter.preprocess(model, list_images("photos/"), None)
    profile = resolve_profile("uniform:stride,stride=4", model, adapter)
    result = run_model(adapter, model, inputs, profile)
    result.prediction.depth, result.stats.summary()
"""
from __future__ import annotations

import glob
import os
import sys
import time
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import torch
from torch import nn

from saf3r_kernels import TokenLayout, choices
from saf3r_kernels.attend import short_warmup_choice

from saf3r_adapters.core.adapter import Adapter, AttnSite
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.kit.image_files import IMAGE_SUFFIXES, images_in_folder
from saf3r_adapters.kit.nested import flatten_outputs
from saf3r_adapters.core.loading import load_profile, uniform_profile
from saf3r_adapters.core.patching import PatchHandle, patch
from saf3r_adapters.kit.prediction import Prediction
from saf3r_adapters.core.profile import Profile
from saf3r_adapters.core.registry import get_registry

DTYPES = {"fp32": torch.float32, "bf16": torch.bfloat16, "fp16": torch.float16}
UNIFORM_PREFIX = "uniform:"


# ---- inputs -----------------------------------------------------------------------------------------------------
def list_images(spec: str | os.PathLike) -> list[Path]:
    """The image files of ``spec``: a folder (its files with an image suffix, sorted by name), a glob pattern
    (matches sorted) or one file. Raises :class:`Saf3rError` when that gives no file."""
    text = os.fspath(spec)
    path = Path(text).expanduser()
    if path.is_dir():
        found = images_in_folder(path)
        if not found:
            raise Saf3rError(f"{text}: no image files ({', '.join(IMAGE_SUFFIXES)}) in this folder")
        return found
    if glob.has_magic(text):
        found = sorted(Path(p) for p in glob.glob(os.path.expanduser(text)) if Path(p).is_file())
        if not found:
            raise Saf3rError(f"{text}: the pattern matches no file")
        return found
    if path.is_file():
        return [path]
    raise Saf3rError(f"{text}: no such folder, file or glob pattern")


def resolve_device(name: str | None) -> torch.device:
    """``name`` as a device; None → ``cuda`` if available, else ``cpu``."""
    try:
        device = torch.device(name or ("cuda" if torch.cuda.is_available() else "cpu"))
    except RuntimeError as exc:
        raise Saf3rError(f"--device {name!r}: {exc}") from None
    if device.type == "cuda" and not torch.cuda.is_available():
        raise Saf3rError(f"--device {name}: CUDA is not available on this machine (use --device cpu)")
    return device


def resolve_dtype(name: str, device: torch.device) -> torch.dtype:
    """``auto`` → bf16 on CUDA where supported (else fp16), fp32 on CPU; otherwise ``fp32`` / ``bf16`` / ``fp16``."""
    if name == "auto":
        if device.type != "cuda":
            return torch.float32
        return torch.bfloat16 if torch.cuda.is_bf16_supported() else torch.float16
    if name not in DTYPES:
        raise Saf3rError(f"unknown dtype {name!r} (use auto, {', '.join(DTYPES)})")
    return DTYPES[name]


def dtype_name(dtype: torch.dtype) -> str:
    return {v: k for k, v in DTYPES.items()}[dtype]


# ---- model and profile ---------------------------------------------------------------------------------------------
DEFAULT_SEED = 0
"""The seed of every command's random draws (random-init weights, sampling) unless ``--seed`` says otherwise."""


def seed_everything(seed: int) -> None:
    """Seed Python's, NumPy's and torch's global generators (CPU and every CUDA device).

    On CPU the same seed gives the same numbers run after run. On CUDA the weights drawn are the same, but some
    kernels are not bitwise deterministic (atomics in cuBLAS/cuDNN reductions and in the Triton kernels' splits),
    so outputs may differ in the last bits between runs; saf3r does not switch on
    ``torch.use_deterministic_algorithms``, which would slow attention down.
    """
    import random

    import numpy as np

    random.seed(seed)
    np.random.seed(seed % 2**32)
    torch.manual_seed(seed)


def describe_weights(weights: str, seed: int | None = None) -> str:
    """How summaries name ``weights``: the Hub id or path as given, or a loud note for a random init."""
    if weights != "random":
        return weights
    return ("RANDOM INIT" + (f" (seed {seed})" if seed is not None else "")
            + ": not the published model, so the reconstruction is not meaningful")


def load_model(model_name: str, weights: str | None, device: torch.device,
               seed: int = DEFAULT_SEED) -> tuple[Adapter, nn.Module, str]:
    """``(adapter, model in eval mode, weights used)``. ``weights`` None means the adapter's Hub id for the model
    (:attr:`Adapter.hub_ids`). The global generators are seeded with ``seed`` (:func:`seed_everything`) before the
    model is built, so a random init is the same for the same seed."""
    adapter = get_registry().adapter_for_model_name(model_name)
    adapter.require_upstream()
    if weights is None:
        weights = adapter.hub_ids.get(model_name)
        if weights is None:
            raise Saf3rError(f"{model_name}: no published weights known to adapter {adapter.name!r}; pass "
                             "--weights HUB_ID|PATH|random")
    seed_everything(seed)
    return adapter, adapter.build(model_name, weights, device).eval(), weights


def resolve_profile(spec: str, model: nn.Module, adapter: Adapter) -> Profile:
    """The profile ``spec`` names (:func:`profile_from_spec`), checked against ``model``: a profile for another model
    raises :class:`Saf3rError`."""
    profile = profile_from_spec(spec, model, adapter)
    profile.check_model(adapter, adapter.global_sites(model), adapter.model_identity(model))
    return profile


def profile_from_spec(spec: str, model: nn.Module, adapter: Adapter) -> Profile:
    """The profile ``spec`` names, not yet checked against ``model`` (:func:`patch` checks what it applies):
    ``dense``; ``uniform:KIND[,param=value...]`` (e.g. ``uniform:stride,stride=4``: every head the same kernel); a
    built-in profile name; a YAML / original-SAF3R JSON path; or an ``hf://`` URL."""
    if spec.startswith(UNIFORM_PREFIX):
        kind, *params = spec[len(UNIFORM_PREFIX):].split(",")
        values = {}
        for item in params:
            key, sep, value = item.partition("=")
            if not sep or not key:
                raise Saf3rError(f"profile {spec!r}: expected uniform:KIND,param=value,..., got {item!r}")
            values[key.strip()] = _parse_value(value.strip())
        return uniform_profile(model, kind.strip(), adapter=adapter, **values)
    return load_profile(spec, model)


def _parse_value(text: str) -> Any:
    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text


def is_dense(profile: Profile) -> bool:
    return all(spec.kind == "dense" for heads in profile.layers for spec in heads)


def sparsity_note(profile: Profile, layout: TokenLayout | None) -> str | None:
    """Why a profile's sparsity at ``layout`` is below the one its provenance states at its reference input
    (built-in profiles record ``sparsity_at_reference``), or None when it is not."""
    stated = (profile.provenance or {}).get("sparsity_at_reference")
    if stated is None or layout is None:
        return None
    here = profile.sparsity(layout, profile.head_dim)
    if here >= stated - 0.01:
        return None
    return (f"sparsity {100 * here:.1f}% here, {100 * stated:.1f}% at the profile's reference input "
            f"({profile.provenance.get('reference_input', '?')}): kept tokens (special tokens, the anchor frame) "
            f"are a larger share of {layout.num_frames} frames")


# ---- running ------------------------------------------------------------------------------------------------------
@dataclass
class RunStats:
    """What one forward cost. ``peak_memory_bytes``: CUDA ``max_memory_allocated`` during the forward, or on CPU
    the process's peak resident set size so far (``memory_kind`` says which)."""

    label: str
    num_frames: int
    layout: TokenLayout | None
    sparsity: float
    seconds: float
    peak_memory_bytes: int
    memory_kind: str
    dtype: str
    device: str
    kernel_counts: dict[str, int] = field(default_factory=dict)
    warmup: int = 0  # untimed forwards before the timed one
    warmup_frames: int | None = None
    """Frames of each warm-up forward: the scene's first ones; None: the whole scene."""
    head_share: list[float] | None = None
    """Head-parallel runs: each rank's share of the global-attention FLOPs (its heads)."""

    def summary(self) -> str:
        layout = self.layout
        tokens = (f"{layout.tokens_per_frame} tokens/frame (grid {layout.grid[0]}x{layout.grid[1]} + "
                  f"{layout.special_per_frame} special), {layout.num_tokens} in the global sequence"
                  if layout is not None else "token layout not seen")
        return (f"{self.label}: {self.num_frames} frames, {tokens}, sparsity {100 * self.sparsity:.1f}% of "
                f"global-attention FLOPs, {self.seconds:.2f} s, peak memory {self.peak_memory_bytes / 2**20:.0f} MiB "
                f"({self.memory_kind}), {self.dtype} on {self.device}")

    def to_dict(self) -> dict[str, Any]:
        layout = self.layout
        return {"label": self.label, "num_frames": self.num_frames, "sparsity": self.sparsity,
                "seconds": self.seconds, "peak_memory_bytes": self.peak_memory_bytes,
                "memory_kind": self.memory_kind, "dtype": self.dtype, "device": self.device,
                "kernel_counts": self.kernel_counts, "warmup": self.warmup,
                "warmup_frames": self.warmup_frames,
                **({"head_share": self.head_share} if self.head_share else {}),
                "layout": None if layout is None else {
                    "num_frames": layout.num_frames, "grid": list(layout.grid),
                    "tokens_per_frame": layout.tokens_per_frame, "num_tokens": layout.num_tokens}}


@dataclass
class RunResult:
    prediction: Prediction
    stats: RunStats


def _to_device(value, device: torch.device):
    if isinstance(value, torch.Tensor):
        return value.to(device)
    if isinstance(value, (tuple, list)):
        return type(value)(_to_device(v, device) for v in value)
    if isinstance(value, dict):
        return {k: _to_device(v, device) for k, v in value.items()}
    return value


def input_shapes(*values) -> dict[str, tuple[int, ...]]:
    """The shape of every tensor in ``values`` by its path (:func:`~saf3r_adapters.kit.nested.flatten_outputs`):
    equal for two inputs with the same frames, whatever the adapter's input form; how :func:`run_model` tells a
    warm-up on fewer frames (:meth:`Adapter.first_frames`) from one on the whole scene."""
    return {path: tuple(tensor.shape) for path, tensor in flatten_outputs(values).items()}


@contextmanager
def _layer_progress(sites: list[AttnSite], label: str, enabled: bool) -> Iterator[None]:
    """A progress bar on stderr advancing once per global-attention layer (``sites``) of the forward."""
    if not enabled:
        yield
        return
    from tqdm.auto import tqdm

    bar = tqdm(total=len(sites), desc=label, unit="global layer", file=sys.stderr, leave=False)
    hooks = [site.module.register_forward_hook(lambda *_: bar.update(1)) for site in sites]
    try:
        yield
    finally:
        for hook in hooks:
            hook.remove()
        bar.close()


def default_warmup(device: torch.device) -> int:
    """Untimed forwards before the timed one: 1 on every device. The first forward pays one-time costs (CUDA
    kernel selection and Triton compilation, CPU allocator growth and thread-pool start-up) that would otherwise
    be charged to whichever path runs first."""
    return 1


DEFAULT_WARMUP_FRAMES = 2
"""Frames of a command's warm-up forward unless told otherwise: the scene's first two. What a process pays once
(loading CUDA's, cuDNN's and saf3r's kernels, library handles, Triton's cache) does not grow with the frame count,
so a two-frame forward pays it in a fraction of a second of GPU time instead of a second full-size forward; the
timed forward then still pays what is new at its frame count (cuDNN's plans for its attention shapes, the caching
allocators growing), which BENCHMARKS.md measures. Two, not one: one frame would make cross-view attention
degenerate and take other kernel variants."""


def warmup_words(stats: RunStats) -> str:
    """How ``stats``' warm-up is described: ``1 untimed warm-up forward(s) on the first 2 frame(s)`` or ``... on the
    whole scene``."""
    frames = stats.warmup_frames
    where = ("the whole scene" if frames is None or frames >= stats.num_frames
             else f"the first {frames} frame(s)")
    return f"{stats.warmup} untimed warm-up forward(s) on {where}"


def speedup(dense: RunStats, sparse: RunStats) -> float:
    """Dense over sparse seconds of the timed forwards."""
    return dense.seconds / sparse.seconds


def speedup_line(dense: RunStats, sparse: RunStats) -> str:
    """``speed-up 1.33x (...)`` saying how it was measured: the timed forwards, warm-up, device and dtype."""
    warm = (f"after {warmup_words(sparse)} each" if sparse.warmup and dense.warmup
            else "WITHOUT warm-up on at least one path: one-time start-up costs are included")
    return (f"speed-up {speedup(dense, sparse):.2f}x (dense {dense.seconds:.3g} s / sparse {sparse.seconds:.3g} s, "
            f"one timed forward each {warm}, {sparse.dtype} on {sparse.device})")


def run_model(adapter: Adapter, model: nn.Module, inputs: tuple[tuple, dict], profile: Profile | None,
              dtype: torch.dtype = torch.float32, label: str | None = None, progress: bool = False,
              backend: str = "auto", warmup: int = 0, parallel=None, patched: PatchHandle | None = None,
              sites: list[AttnSite] | None = None, warmup_frames: int | None = None) -> RunResult:
    """The timed forward of ``model`` on ``inputs`` (from :meth:`Adapter.preprocess`), after ``warmup`` untimed
    ones, patched with ``profile`` (None: the unpatched upstream model), under autocast to ``dtype`` unless fp32,
    in inference mode. The warm-up forwards run on the first ``warmup_frames`` frames of ``inputs``
    (:meth:`Adapter.first_frames`; :data:`DEFAULT_WARMUP_FRAMES` says why few are enough), None: on all of them;
    a warm-up on fewer frames than ``inputs`` runs the kept keys' SDPA on flash where the choice would plan cuDNN
    (:func:`saf3r_kernels.attend.short_warmup_choice`: its shapes are of no use to the scene).

    Returns the :class:`Prediction` and :class:`RunStats` of the timed forward (CUDA synchronized; peak memory of
    the timed forward on CUDA).

    ``parallel`` (a :class:`~saf3r_adapters.running.parallel.HeadParallel`): run head-parallel over its process group; the
    unpatched model cannot, so ``profile=None`` then runs the all-dense profile (the same SDPA per head).

    ``patched``: a live patch of ``model`` with ``profile`` to run under instead of patching here; it is left in
    place (a :class:`~saf3r_adapters.running.session.RunSession` keeps its patch across runs). ``sites``: the
    model's global sites where the caller has them, for the progress bar (else a patch's, else read here).
    """
    if warmup < 0:
        raise Saf3rError(f"warm-up runs must be >= 0, got {warmup}")
    if warmup_frames is not None and warmup_frames < 1:
        raise Saf3rError(f"warm-up frames must be >= 1, got {warmup_frames}")
    if patched is not None and patched.profile is not profile:
        raise ValueError("run_model: `patched` must be a patch with `profile`")
    device = next(model.parameters()).device
    if parallel is not None and profile is None:
        from saf3r_adapters.core.loading import uniform_profile

        profile = uniform_profile(model, "dense", adapter=adapter)
        label = label or "dense (all-dense profile, head-parallel)"
    label = label or ("dense (unpatched)" if profile is None else f"profile {profile.model}")
    args, kwargs = _to_device(inputs, device)
    warm_args, warm_kwargs = (args, kwargs) if warmup_frames is None else adapter.first_frames((args, kwargs),
                                                                                                  warmup_frames)
    layout: list[TokenLayout] = []
    handle = patched
    if handle is None and profile is not None:
        handle = patch(model, profile, adapter=adapter, backend=backend, parallel=parallel)
    layout_hook = None
    if handle is None:  # the patch records the layout itself; unpatched, ask the adapter from the same hook point
        layout_hook = adapter.layout_module(model).register_forward_pre_hook(
            lambda m, a, kw: layout.append(adapter.token_layout(model, a, kw)), with_kwargs=True)
    autocast = (torch.autocast(device_type=device.type, dtype=dtype) if dtype != torch.float32 else nullcontext())
    # A warm-up on fewer frames calls SDPA at shapes the scene never does: its kept keys skip cuDNN's planning.
    short = handle is not None and input_shapes(warm_args, warm_kwargs) != input_shapes(args, kwargs)
    warm_sdpa = choices.using({choices.SPARSE_SDPA: short_warmup_choice()}) if short else nullcontext()
    try:
        with torch.inference_mode(), autocast, warm_sdpa:
            for _ in range(warmup):
                model(*warm_args, **warm_kwargs)
        if device.type == "cuda":
            torch.cuda.synchronize(device)
            torch.cuda.reset_peak_memory_stats(device)
        start = time.perf_counter()
        if progress and sites is None:
            sites = handle.sites if handle is not None else adapter.global_sites(model)
        with torch.inference_mode(), autocast, _layer_progress(sites, label, progress):
            outputs = model(*args, **kwargs)
        if device.type == "cuda":
            torch.cuda.synchronize(device)
        seconds = time.perf_counter() - start
        if handle is not None:
            layout.append(handle.last_layout)
        head_share = handle.assignment.share() if parallel is not None else None
        prediction = adapter.predictions(model, outputs, (args, kwargs))
    finally:
        if handle is not None and handle is not patched:
            handle.remove()
        if layout_hook is not None:
            layout_hook.remove()
    if device.type == "cuda":
        peak, kind = torch.cuda.max_memory_allocated(device), "CUDA allocated"
    else:
        import resource  # Unix; ru_maxrss is in KiB on Linux

        peak, kind = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024, "process peak RSS"
    seen = layout[-1] if layout else None
    sparsity = profile.sparsity(seen, profile.head_dim) if profile is not None and seen is not None else 0.0
    counts = dict(profile.counts()) if profile is not None else {}
    stats = RunStats(label, prediction.num_frames, seen, sparsity, seconds, int(peak), kind, dtype_name(dtype),
                     str(device), counts, warmup, warmup_frames, head_share)
    return RunResult(prediction, stats)
