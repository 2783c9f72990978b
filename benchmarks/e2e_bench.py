"""End-to-end benchmark: random-init full-size VGGT-1B, π³ and DA3-Giant, dense vs saf3r, over the frame count.

Configurations, what each run records, guards and usage: docs/design.md, "End-to-end benchmark".
"""
from __future__ import annotations

import argparse
import dataclasses
import gc
import json
import os
import platform
import re
import sys
import time
from contextlib import ExitStack, contextmanager, nullcontext
from pathlib import Path

import torch
from torch import nn

from bench_env import card  # benchmarks/ is on sys.path: these run as scripts

MODELS = ("vggt", "pi3", "da3-giant")
"""Models benchmarked; each runs at its adapter's ``reference_image_hw`` (the model's preprocessing of 4:3 photos)."""
FULL_FRAMES = (100, 300, 500, 700, 1000)
QUICK_FRAMES = (100, 300)
TINY_FRAMES = (2, 3)


CONFIGS = ("dense", "upstream", "saf3r", "stride")
COMPILE_REGIONS = ("dino_encoder", "frame_blocks", "heads")
"""The timing regions ``--compile-regions`` can compile (``Adapter.timing_regions``' names)."""
SEED_PROFILE = ".upstream/seed-profiles/{model}.json"
"""The default ``--profile``: the original SAF3R seed profile of each model."""
PROFILE_LABEL = re.compile(r"[A-Za-z0-9_.-]+")
"""What a ``--profile LABEL=SPEC`` label may hold (it names the configuration ``saf3r-LABEL``)."""
INDEX_FUNCTIONS = (("saf3r_kernels.triton_dino", "per_frame_topk_rows"), ("saf3r_kernels.indices", "dino_topk_keys"))
"""The per-input DINO Top-K index builders of the fast and the reference kernels."""


# ---- timing -------------------------------------------------------------------------------------------------------
class Clock:
    """Marks in the device's stream: CUDA events on CUDA, host clock readings on CPU (where ops are synchronous)."""

    def __init__(self, device: torch.device):
        self.cuda = device.type == "cuda"

    def mark(self):
        if not self.cuda:
            return time.perf_counter()
        event = torch.cuda.Event(enable_timing=True)
        event.record()
        return event

    def seconds(self, start, end) -> float:
        """Call after synchronizing."""
        return start.elapsed_time(end) / 1e3 if self.cuda else end - start


class SpanTimer:
    """Summed time inside modules (forward pre/post hooks) and functions (wrapped), per named region."""

    def __init__(self, clock: Clock):
        self.clock = clock
        self.spans: dict[str, list] = {}
        self._open: dict[int, object] = {}
        self._hooks: list = []

    def time_modules(self, region: str, modules: list[nn.Module]) -> None:
        self.spans.setdefault(region, [])
        for module in modules:
            self._hooks.append(module.register_forward_pre_hook(self._start))
            self._hooks.append(module.register_forward_hook(lambda m, args, out, region=region: self._stop(m, region)))

    def _start(self, module, args):
        self._open[id(module)] = self.clock.mark()

    def _stop(self, module, region):
        self.spans[region].append((self._open.pop(id(module)), self.clock.mark()))

    @contextmanager
    def time_functions(self, region: str, targets):
        """Wrap ``getattr(module, name)`` for each ``(module, name)`` of ``targets`` while inside."""
        self.spans.setdefault(region, [])
        with ExitStack() as stack:
            for module, name in targets:
                original = getattr(module, name)

                def timed(*args, _original=original, **kwargs):
                    start = self.clock.mark()
                    result = _original(*args, **kwargs)
                    self.spans[region].append((start, self.clock.mark()))
                    return result

                setattr(module, name, timed)
                stack.callback(setattr, module, name, original)
            yield

    def reset(self) -> None:
        for spans in self.spans.values():
            spans.clear()

    def totals(self) -> dict[str, float]:
        """Seconds per region since the last :meth:`reset` (call after synchronizing)."""
        return {region: sum(self.clock.seconds(a, b) for a, b in spans) for region, spans in self.spans.items()}

    def remove(self) -> None:
        for hook in self._hooks:
            hook.remove()
        self._hooks.clear()


def synchronize(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def free_memory(device: torch.device) -> None:
    """Return cached CUDA blocks between runs, so each run's peak starts from the same state."""
    if device.type == "cuda":
        gc.collect()
        torch.cuda.empty_cache()


# ---- models and configurations ------------------------------------------------------------------------------------
@dataclasses.dataclass
class Config:
    """One way to run a model. ``profile``: None runs the unpatched model; ``lean``: VGGT's lean path on."""

    label: str
    lean: bool
    profile: object = None
    sparsity_target: float | None = None
    """Uniform-stride configurations: the profile is chosen per S (:func:`stride_for`)."""
    max_frames: int | None = None
    failed_at: int | None = None
    """Frame count at which it ran out of memory (larger ones are skipped)."""
    qk_prep: str = "upstream"
    """``$SAF3R_QK_PREP`` of its forwards (patched configurations; ``--qk-prep``)."""
    sparse_sdpa: str = "default"
    """``$SAF3R_SPARSE_SDPA`` of its forwards (patched configurations; ``--sparse-sdpa``)."""

    @property
    def all_dense(self) -> bool:
        """Dense attention everywhere (``dense``, ``upstream``, or a patch with an all-dense profile)."""
        return self.sparsity_target is None and (
            self.profile is None or {kind for layer in self.profile.kinds() for kind in layer} == {"dense"})


class LeanPath:
    """The model's lean path (:meth:`Adapter.lean_path`), switched per configuration (``upstream`` runs without
    it)."""

    def __init__(self, adapter, model: nn.Module, dtype: torch.dtype | None, handle):
        self._apply = lambda: adapter.lean_path(model, dtype)
        self.handle = handle

    @classmethod
    def of(cls, adapter, model: nn.Module, dtype: torch.dtype | None) -> "LeanPath | None":
        """The lean path switched on, or None where the model has none."""
        handle = adapter.lean_path(model, dtype)
        return None if handle is None else cls(adapter, model, dtype, handle)

    def set(self, on: bool) -> None:
        if on and not self.handle.active:
            self.handle = self._apply()
        elif not on:
            self.handle.remove()


def region_modules(adapter, model: nn.Module) -> dict[str, list[nn.Module]]:
    return {"global_attention": [site.module for site in adapter.global_sites(model)],
            **adapter.timing_regions(model)}


def compile_regions(adapter, model: nn.Module, regions: list[str], backend: str) -> dict:
    """``torch.compile`` the ``forward`` of every module of the named timing regions (issue 9's non-global lever),
    for every configuration alike: they are outside the global-attention modules saf3r patches. Instance
    attributes, so the timing hooks stay outside the compiled code. Dynamic shapes: one graph serves every S (a
    new S is not a recompile inside a timed run). Returns the record of what was compiled."""
    # VGGT's RoPE sizes its table by int(positions.max()): a graph break in every frame attention, unless dynamo
    # may trace the scalar (the compiled code then takes it as a runtime value; outputs unchanged, tested).
    torch._dynamo.config.capture_scalar_outputs = True
    available = adapter.timing_regions(model)
    compiled = [region for region in regions if region in available]
    for region in compiled:
        for module in available[region]:
            module.forward = torch.compile(module.forward, backend=backend, dynamic=True)
    return {"regions": compiled, "absent": [region for region in regions if region not in available],
            "modules": sum(len(available[region]) for region in compiled), "backend": backend, "dynamic": True}


def stride_for(model, adapter, layout, target: float):
    """``(stride, profile)``: the uniform ``stride`` profile of the profiler's baseline for ``target`` on ``layout``
    (:func:`saf3r_adapters.profiling.profiler.baseline_stride`: the smallest stride whose FLOP-model sparsity reaches it);
    None when no stride reaches it."""
    import saf3r_adapters as saf3r
    from saf3r_adapters.profiling.profiler import baseline_stride

    try:
        spec = baseline_stride(layout, adapter.global_sites(model)[0].head_dim, target)
    except saf3r.Saf3rError:
        return None
    return spec.stride, saf3r.uniform_profile(model, "stride", adapter=adapter, **spec.params())


def predicted_seconds(last: dict | None, frames: int) -> float | None:
    """Latency at ``frames`` from the latest run of the same configuration: global time ∝ S², the rest ∝ S."""
    if last is None:
        return None
    ratio = frames / last["frames"]
    return last["global_attention_s"] * ratio ** 2 + last["non_global_s"] * ratio


def skip_reason(config: Config, frames: int, last: dict | None, args, started: float, warmup: bool) -> str | None:
    if config.failed_at is not None:
        return f"out of memory at S={config.failed_at}"
    if config.max_frames is not None and frames > config.max_frames and not warmup:
        return f"S > {config.max_frames} (--{config.label}-max-frames)"
    predicted = predicted_seconds(last, frames)
    if predicted is None:
        return None
    repeats = 1 if warmup else args.repeats
    if predicted > args.run_timeout:
        return f"predicted {predicted:.0f} s > --run-timeout {args.run_timeout:.0f} s"
    left = args.budget - (time.perf_counter() - started)
    if predicted * repeats > left:
        return f"predicted {predicted * repeats:.0f} s > {left:.0f} s left of --budget {args.budget:.0f} s"
    return None


def is_oom(exc: BaseException) -> bool:
    return isinstance(exc, torch.OutOfMemoryError) or "out of memory" in str(exc).lower()


# ---- one measurement ----------------------------------------------------------------------------------------------
def measure(model, adapter, profile, frames: int, image_hw, args, timer: SpanTimer, repeats: int) -> dict:
    """``repeats`` timed forwards of ``model`` (patched with ``profile`` unless None) on ``frames`` random images
    ``[1, S, 3, H, W]``; the run's record (see the module doc). Raises what the forward raises (OOM included)."""
    import saf3r_adapters as saf3r

    device, clock = args.device, timer.clock
    torch.manual_seed(frames)
    with torch.device(device):
        inputs, kwargs = adapter.example_inputs(model, frames, image_hw)
    autocast = torch.autocast(device.type, dtype=args.dtype) if args.dtype != torch.float32 else nullcontext()
    record: dict = {"status": "ok"}
    seconds, totals = [], []
    with ExitStack() as stack:
        if profile is not None:
            stack.enter_context(saf3r.patch(model, profile, adapter=adapter, backend=args.backend))
        stack.enter_context(timer.time_functions("dino_index", index_functions()))
        free_memory(device)
        if device.type == "cuda":
            torch.cuda.reset_peak_memory_stats(device)
            record["memory_before_bytes"] = torch.cuda.memory_allocated(device)
        for _ in range(repeats):
            timer.reset()
            with torch.inference_mode(), autocast:
                start = clock.mark()
                output = model(*inputs, **kwargs)
                end = clock.mark()
            synchronize(device)
            seconds.append(clock.seconds(start, end))
            totals.append(timer.totals())
            del output
    if device.type == "cuda":
        record["peak_memory_bytes"] = torch.cuda.max_memory_allocated(device)
        record["peak_reserved_bytes"] = torch.cuda.max_memory_reserved(device)
    median = sorted(range(repeats), key=seconds.__getitem__)[(repeats - 1) // 2]
    regions = totals[median]
    other_s = untimed_seconds(seconds[median], regions)
    record.update(seconds=seconds, latency_s=seconds[median], global_attention_s=regions.pop("global_attention"))
    record["global_share"] = record["global_attention_s"] / record["latency_s"]
    record["non_global_s"] = record["latency_s"] - record["global_attention_s"]
    record["dino_index_s"] = regions.pop("dino_index")
    record["regions_s"] = regions
    record["other_s"] = other_s
    return record


INSIDE_GLOBAL_ATTENTION = ("dino_index",)
"""Timed regions that run inside the global-attention modules (their time is part of ``global_attention``)."""


def untimed_seconds(latency_s: float, totals: dict[str, float], inside=INSIDE_GLOBAL_ATTENTION) -> float:
    """The part of a forward's ``latency_s`` in none of the timed regions (``totals``, :meth:`SpanTimer.totals`),
    the regions in ``inside`` not counted twice: the global blocks' norms and MLPs, token preparation, output
    assembly."""
    return latency_s - sum(seconds for region, seconds in totals.items() if region not in inside)


def qk_prep_that_runs(mode: str, device: torch.device) -> str:
    """The q/k preparation a patched forward on ``device`` takes under ``SAF3R_QK_PREP=mode`` (set): the library's
    own rule (``kit.attention.fused_prep_wanted``), so that a CPU run does not record a fused prep it did not run."""
    from saf3r_adapters.kit.attention import fused_prep_wanted

    if mode == "fused" and not fused_prep_wanted(torch.empty(0, device=device)):
        return "upstream (the fused prep runs on CUDA tensors only)"
    return mode


def index_functions() -> list:
    import importlib

    targets = []
    for module_name, name in INDEX_FUNCTIONS:
        try:
            targets.append((importlib.import_module(module_name), name))
        except ImportError:  # no Triton: the fast DINO kernel is absent
            continue
    return targets


# ---- one model ----------------------------------------------------------------------------------------------------
def bench_model(name: str, args, results: dict, started: float) -> None:
    """Every configuration of ``name`` at every S into ``results["models"][name]``, written after each run."""
    import saf3r_adapters as saf3r
    from saf3r_adapters import Saf3rError
    from saf3r_adapters.running.inference import resolve_profile
    from saf3r_kernels import choices

    device = args.device
    adapter = saf3r.get_registry().adapter_for_model_name(name)
    build_start = time.perf_counter()
    torch.manual_seed(0)
    model = (adapter.tiny().to(device) if args.tiny else adapter.build(name, "random", device=device)).eval()
    synchronize(device)
    image_hw = adapter.tiny_image_hw if args.tiny else adapter.reference_image_hw[name]
    entry = results["models"][name] = {
        "identity": adapter.model_identity(model), "image_hw": list(image_hw),
        "parameters": sum(p.numel() for p in model.parameters()), "build_s": time.perf_counter() - build_start,
        "configs": {}, "warmup": [], "runs": []}
    log(f"[{name}] built {entry['identity']} ({entry['parameters'] / 1e9:.3f} B parameters) in "
        f"{entry['build_s']:.1f} s; input {image_hw[0]}x{image_hw[1]}")

    lean_path = None if args.no_lean else LeanPath.of(adapter, model, args.lean_dtype)
    if lean_path is not None:
        entry["lean"] = lean_path.handle.describe(args.frames, image_hw)
    on_lean = lean_path is not None
    configs = []
    if "dense" in args.configs:
        configs.append(Config("dense", on_lean, max_frames=args.dense_max_frames))
    if "upstream" in args.configs and on_lean and args.upstream_max_frames > 0:
        configs.append(Config("upstream", False, max_frames=args.upstream_max_frames))
    profiles = args.profiles if "saf3r" in args.configs else {}
    patched = []
    for label, spec in profiles.items():
        spec = spec.format(model=name)
        try:
            profile = resolve_profile(spec, model, adapter)
            patched.append(Config(label, on_lean, profile=profile))
            entry["configs"][label] = {"profile": spec, "kernel_counts": dict(profile.counts())}
        except Saf3rError as exc:
            entry["configs"][label] = {"profile": spec, "error": str(exc)}
            log(f"[{name}] {label} profile {spec}: {exc}")
    if "stride" in args.configs:
        patched += [Config(f"stride-{target:.2f}", on_lean, sparsity_target=target) for target in args.sparsity]
    for config in patched:  # once per --qk-prep and --sparse-sdpa mode; "+MODE" for each past its first
        for i, mode in enumerate(args.qk_prep):
            for j, sdpa in enumerate(args.sparse_sdpa):
                label = config.label + (f"+{mode}" if i else "") + (f"+{sdpa}" if j else "")
                configs.append(dataclasses.replace(config, label=label, qk_prep=mode, sparse_sdpa=sdpa))

    if args.compile_regions:
        entry["compiled"] = compile_regions(adapter, model, args.compile_regions, args.compile_backend)
        log(f"[{name}] compiled {entry['compiled']['modules']} modules of {', '.join(entry['compiled']['regions'])} "
            f"({args.compile_backend}, dynamic shapes; the warm-ups pay the compile)")
    timer = SpanTimer(Clock(device))
    for region, modules in region_modules(adapter, model).items():
        timer.time_modules(region, modules)
    layout = probe_layout(model, adapter, image_hw, args)
    entry["tokens_per_frame"] = layout.tokens_per_frame
    last: dict[str, dict] = {}
    try:
        for frames, warmup in [(args.warmup_frames, True), *((s, False) for s in args.frames)]:
            for config in configs:
                if warmup and config.all_dense and args.dense_warmup_frames:
                    frames = args.dense_warmup_frames
                elif warmup:
                    frames = args.warmup_frames
                record = {"frames": frames, "config": config.label}
                profile, reason = config.profile, skip_reason(config, frames, last.get(config.label), args,
                                                              started, warmup)
                if reason is None and config.sparsity_target is not None:
                    found = stride_for(model, adapter, layout_at(layout, frames), config.sparsity_target)
                    if found is None:
                        reason = f"no stride reaches sparsity {config.sparsity_target} at S={frames}"
                    else:
                        record["stride"], profile = found
                if reason is not None:
                    record.update(status="skipped", reason=reason)
                else:
                    if lean_path is not None:
                        lean_path.set(config.lean)
                    settings = {"SAF3R_QK_PREP": config.qk_prep, "SAF3R_SPARSE_SDPA": config.sparse_sdpa}
                    with choices.using(settings):  # this configuration's; the caller's again after it
                        record["qk_prep"] = qk_prep_that_runs(config.qk_prep, device) if profile is not None \
                            else "upstream (unpatched)"
                        record["sparse_sdpa"] = config.sparse_sdpa if profile is not None else "(unpatched)"
                        try:
                            record.update(measure(model, adapter, profile, frames, image_hw, args, timer,
                                                  1 if warmup else args.repeats))
                        except Exception as exc:  # noqa: BLE001  (out of memory is a result; anything else raises)
                            if not is_oom(exc):
                                raise
                            record.update(status="oom", error=str(exc).splitlines()[0])
                            config.failed_at = frames
                    free_memory(device)
                    record["lean"] = lean_path is not None and lean_path.handle.active
                    if record["lean"] and record["status"] == "ok":
                        record["lean_kept_bytes"] = lean_path.handle.last_kept_bytes
                        record["lean_kept_dtype"] = str(lean_path.handle.last_kept_dtype)
                    if profile is not None:
                        record["sparsity"] = profile.sparsity(layout_at(layout, frames))
                    # A warm-up that compiles (--compile-regions) is no estimate of the timed run: predicting
                    # from it would skip timed runs that fit.
                    if record["status"] == "ok" and not (warmup and args.compile_regions):
                        last[config.label] = record
                        if not warmup:
                            add_speedup(entry["runs"], record)
                (entry["warmup"] if warmup else entry["runs"]).append(record)
                log(f"[{name}] S={frames} {config.label}{' (warm-up)' if warmup else ''}: {summary(record)}")
                write_json(args.out, results)
    finally:
        timer.remove()
        if lean_path is not None:
            lean_path.set(False)


def profile_configs(entries: list[str]) -> dict[str, str]:
    """``{configuration: profile spec}`` of the ``--profile`` entries: ``SPEC`` is the configuration ``saf3r``,
    ``LABEL=SPEC`` the configuration ``saf3r-LABEL``. An entry is labelled when the text before its first ``=`` has
    none of ``:``, ``/``, ``,`` (a uniform spec's parameters, a path's or a URL's ``=`` come after one). Raises
    ValueError on a bad label, an empty spec or a configuration named twice."""
    configs: dict[str, str] = {}
    for entry in entries:
        label, sep, spec = entry.partition("=")
        if not sep or any(c in label for c in ":/,"):
            label, spec = "", entry
        elif not PROFILE_LABEL.fullmatch(label) or not spec:
            raise ValueError(f"--profile {entry!r}: expected SPEC or LABEL=SPEC with LABEL of letters, digits, "
                             "'_', '.', '-'")
        name = f"saf3r-{label}" if label else "saf3r"
        if name in configs:
            raise ValueError(f"--profile: two entries are the configuration {name} (give each its own LABEL=)")
        configs[name] = spec
    return configs


def probe_layout(model, adapter, image_hw, args):
    """The token layout of one frame, seen by the adapter at its layout module during a 1-frame forward (the
    layout at S frames differs in ``num_frames`` only)."""
    seen = []

    def note_layout(module, hook_args, hook_kwargs):
        seen.append(adapter.token_layout(model, hook_args, hook_kwargs))

    hook = adapter.layout_module(model).register_forward_pre_hook(note_layout, with_kwargs=True)
    autocast = torch.autocast(args.device.type, dtype=args.dtype) if args.dtype != torch.float32 else nullcontext()
    try:
        with torch.device(args.device):
            inputs, kwargs = adapter.example_inputs(model, 1, image_hw)
        with torch.inference_mode(), autocast:
            model(*inputs, **kwargs)
    finally:
        hook.remove()
    return seen[0]


def layout_at(layout, frames: int):
    return dataclasses.replace(layout, num_frames=frames)


def add_speedup(runs: list, record: dict) -> None:
    """Speedup over ``dense`` at the same S (dense runs first at each S)."""
    dense = next((r for r in runs if r["frames"] == record["frames"] and r["config"] == "dense"
                  and r["status"] == "ok"), None)
    if dense is not None and record["config"] not in ("dense", "upstream"):
        record["speedup_vs_dense"] = dense["latency_s"] / record["latency_s"]
        record["global_speedup_vs_dense"] = dense["global_attention_s"] / record["global_attention_s"]


def summary(record: dict) -> str:
    if record["status"] == "skipped":
        return f"skipped ({record['reason']})"
    if record["status"] != "ok":
        return f"{record['status']}: {record.get('error', '')}"
    text = (f"{record['latency_s']:.3f} s, global attention {record['global_attention_s']:.3f} s "
            f"({100 * record['global_share']:.0f} %), DINO index {record['dino_index_s']:.3f} s")
    if "peak_memory_bytes" in record:
        text += f", peak {record['peak_memory_bytes'] / 2**30:.1f} GiB"
    if "speedup_vs_dense" in record:
        text += f", {record['speedup_vs_dense']:.2f}x vs dense"
    return text


# ---- output -------------------------------------------------------------------------------------------------------
def log(message: str) -> None:
    print(message, flush=True)


def write_json(path: Path, results: dict) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(results, indent=1))
    os.replace(tmp, path)


def plot(results: dict, path: Path) -> None:
    """Per model (one row): latency (solid; time outside global attention dotted) and peak memory vs frames, one
    colour per configuration, an × where one ran out of memory; and where the time goes (global attention, frame
    blocks, DINO encoder, heads, the rest) for each configuration at the largest S that ran."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    models = [m for m, e in results["models"].items() if any(r["status"] == "ok" for r in e.get("runs", []))]
    if not models:
        return
    fig, axes = plt.subplots(len(models), 3, figsize=(16, 3.8 * len(models)), squeeze=False)
    for row, name in zip(axes, models):
        runs = results["models"][name]["runs"]
        labels = list(dict.fromkeys(r["config"] for r in runs))
        for i, label in enumerate(labels):
            colour = f"C{i}"
            ok = sorted((r for r in runs if r["config"] == label and r["status"] == "ok"), key=lambda r: r["frames"])
            frames = [r["frames"] for r in ok]
            row[0].plot(frames, [r["latency_s"] for r in ok], "o-", color=colour, label=label)
            row[0].plot(frames, [r["non_global_s"] for r in ok], ":", color=colour)
            if ok and "peak_memory_bytes" in ok[0]:
                row[1].plot(frames, [r["peak_memory_bytes"] / 2**30 for r in ok], "o-", color=colour, label=label)
            for r in runs:
                if r["config"] == label and r["status"] == "oom":
                    row[1].plot([r["frames"]], [0], "x", color=colour, markersize=9)
        largest = max(r["frames"] for r in runs if r["status"] == "ok")
        at_largest = [r for r in runs if r["frames"] == largest and r["status"] == "ok"]
        bottom = [0.0] * len(at_largest)
        parts = [("global attention", lambda r: r["global_attention_s"])]
        parts += [(region.replace("_", " "), lambda r, region=region: r["regions_s"].get(region, 0.0))
                  for region in at_largest[0]["regions_s"]]
        parts.append(("other", lambda r: r["other_s"]))
        for part, value in parts:
            heights = [value(r) for r in at_largest]
            row[2].bar([r["config"] for r in at_largest], heights, bottom=bottom, label=part)
            bottom = [b + h for b, h in zip(bottom, heights)]
        row[0].set(title=f"{name}: latency (dotted: outside global attention)", xlabel="frames", ylabel="s",
                   yscale="log")
        row[1].set(title=f"{name}: peak memory (x: out of memory)", xlabel="frames", ylabel="GiB")
        row[2].set(title=f"{name}: where the time goes at S={largest}", ylabel="s")
        for ax in row:
            ax.grid(alpha=0.3)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=8)
    fig.suptitle(results["meta"]["card"] + ", " + results["meta"]["precision"], fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def environment(args) -> dict:
    device = args.device
    meta = {"device": str(device), "torch": torch.__version__, "python": platform.python_version(),
            "argv": sys.argv[1:], "tiny": args.tiny, "backend": args.backend,
            "precision": ("fp32 weights and compute" if args.dtype == torch.float32 else
                          f"fp32 weights, {str(args.dtype).replace('torch.', '')} autocast"),
            "lean_dtype": None if args.no_lean else str(args.lean_dtype)}
    meta.update(card(device))
    return meta


# ---- command line -------------------------------------------------------------------------------------------------
def parse_args(argv=None):
    from saf3r_adapters.kit.attention import QK_PREPS
    from saf3r_kernels.attend import SPARSE_SDPA_CHOICES
    from saf3r_kernels import choices

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, help="JSON file to write (the PNG goes next to it)")
    parser.add_argument("--models", nargs="+", default=["vggt"], choices=sorted(MODELS))
    parser.add_argument("--frames", nargs="+", type=int, help=f"frame counts (default {FULL_FRAMES}; "
                        f"--quick {QUICK_FRAMES}; --tiny {TINY_FRAMES})")
    parser.add_argument("--configs", nargs="+", default=list(CONFIGS), choices=CONFIGS,
                        help="which configurations to run (default: all; upstream only for models with a lean path; "
                             "saf3r: one per --profile entry)")
    parser.add_argument("--profile", nargs="+", default=[SEED_PROFILE], metavar="[LABEL=]SPEC",
                        help="the saf3r configurations' profiles: SPEC a path ({model} is replaced by the model "
                             "name), a built-in name or uniform:KIND,param=value; SPEC runs as the configuration "
                             f"saf3r, LABEL=SPEC as saf3r-LABEL, all in one process (default: {SEED_PROFILE})")
    parser.add_argument("--qk-prep", nargs="+", choices=QK_PREPS,
                        help="q/k preparation of the patched configurations (SAF3R_QK_PREP); several: each patched "
                             "configuration once per mode, the later ones labelled LABEL+MODE (default: "
                             f"$SAF3R_QK_PREP, else {QK_PREPS[0]})")
    parser.add_argument("--sparse-sdpa", nargs="+", choices=SPARSE_SDPA_CHOICES,
                        help="attention on the kept keys of the patched configurations (SAF3R_SPARSE_SDPA, e.g. "
                             "8bit); several: as --qk-prep, labelled LABEL+MODE past the first (default: "
                             f"$SAF3R_SPARSE_SDPA, else {SPARSE_SDPA_CHOICES[0]})")
    parser.add_argument("--sparsity", nargs="*", type=float, help="uniform-stride sparsity targets (default "
                        "0.90 0.95; none with --quick)")
    parser.add_argument("--backend", choices=["auto", "fast", "reference"],
                        help="saf3r kernels (default: fast on CUDA, reference on CPU)")
    parser.add_argument("--dense-max-frames", type=int, default=300, help="largest S of the dense run")
    parser.add_argument("--upstream-max-frames", type=int, default=100,
                        help="largest S of a model with a lean path run without it (0: never)")
    parser.add_argument("--warmup-frames", type=int, help="S of the warm-up forwards (default: the smallest S)")
    parser.add_argument("--dense-warmup-frames", type=int,
                        help="S of the dense configuration's warm-up instead (dense compiles nothing per S: "
                             "benchmarks/cold_start.py measures its first forward in a new process within 2 %% "
                             "of its second), to spend less device time")
    parser.add_argument("--repeats", type=int, default=1, help="timed forwards per run (median reported)")
    parser.add_argument("--run-timeout", type=float, default=240.0,
                        help="skip a run predicted to take longer (seconds)")
    parser.add_argument("--budget", type=float, default=540.0, help="skip runs predicted to end past this many "
                        "seconds from the start (the device's command limit minus margin)")
    parser.add_argument("--lean-dtype", choices=["bf16", "fp32"], default="bf16",
                        help="lean path: storage dtype of what it keeps (VGGT: the kept layer outputs)")
    parser.add_argument("--no-lean", action="store_true", help="no lean path for any config")
    parser.add_argument("--compile-regions", nargs="+", default=[], choices=COMPILE_REGIONS, metavar="REGION",
                        help="torch.compile these timing regions of every configuration alike (dino_encoder, "
                             "frame_blocks, heads: what the adapter times apart); the warm-ups pay the compile")
    parser.add_argument("--compile-backend", default="inductor",
                        help="torch.compile backend for --compile-regions (default inductor; aot_eager / eager: "
                             "the CPU test of the plumbing)")
    parser.add_argument("--quick", action="store_true", help=f"S {QUICK_FRAMES}, no stride sweep")
    parser.add_argument("--device", default="cuda")
    parser.add_argument("--dtype", choices=["bf16", "fp32"], help="autocast dtype (default bf16 on CUDA, fp32 "
                        "on CPU)")
    parser.add_argument("--tiny", action="store_true", help="tiny random models of the same classes (CPU tests)")
    parser.add_argument("--upstream-path", nargs="+", default=[], metavar="DIR",
                        help="folders put first on sys.path (upstream sources that are not installed)")
    parser.add_argument("--plot-only", type=Path, metavar="JSON", help="redraw the PNG of a saved JSON and exit")
    args = parser.parse_args(argv)
    if args.plot_only is not None:
        return args
    try:
        args.profiles = profile_configs(args.profile)
    except ValueError as exc:
        parser.error(str(exc))
    if args.out is None:
        parser.error("--out is required")
    args.device = torch.device(args.device)
    if args.device.type == "cuda" and not torch.cuda.is_available():
        parser.error("--device cuda: CUDA is not available here (use --device cpu --tiny)")
    if args.frames is None:
        args.frames = list(TINY_FRAMES if args.tiny else QUICK_FRAMES if args.quick else FULL_FRAMES)
    args.frames = sorted(set(args.frames))
    if min(args.frames) < 1:
        parser.error("--frames must be positive")
    if args.sparsity is None:
        args.sparsity = [] if args.quick else [0.90, 0.95]
    if any(not 0 < s < 1 for s in args.sparsity):
        parser.error("--sparsity targets must be in (0, 1)")
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")
    # The environment's setting is the default (each patched forward sets the variable to its mode: a value the
    # user exported must not be silently replaced by the first choice).
    for option, variable, values in (("qk_prep", "SAF3R_QK_PREP", QK_PREPS),
                                     ("sparse_sdpa", "SAF3R_SPARSE_SDPA", SPARSE_SDPA_CHOICES)):
        if getattr(args, option) is None:
            try:
                setattr(args, option, [choices.read(variable, values)])
            except ValueError as exc:
                parser.error(str(exc))
    if len(set(args.qk_prep)) != len(args.qk_prep):
        parser.error("--qk-prep: each mode once")
    if len(set(args.sparse_sdpa)) != len(args.sparse_sdpa):
        parser.error("--sparse-sdpa: each mode once")
    args.warmup_frames = args.warmup_frames or args.frames[0]
    args.backend = args.backend or ("fast" if args.device.type == "cuda" else "reference")
    dtype = args.dtype or ("bf16" if args.device.type == "cuda" else "fp32")
    args.dtype = {"bf16": torch.bfloat16, "fp32": torch.float32}[dtype]
    args.lean_dtype = {"bf16": torch.bfloat16, "fp32": None}[args.lean_dtype]
    return args


def main(argv=None) -> int:
    args = parse_args(argv)
    if args.plot_only is not None:
        plot(json.loads(args.plot_only.read_text()), args.plot_only.with_suffix(".png"))
        return 0
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    started = time.perf_counter()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    results = {"meta": environment(args), "models": {}}
    log(f"e2e_bench: {results['meta']['card']}, {results['meta']['precision']}, frames {args.frames}, "
        f"models {args.models}")
    for name in args.models:
        try:
            bench_model(name, args, results, started)
        except Exception as exc:  # noqa: BLE001  (one model failing must not lose the others' results)
            if args.tiny:
                raise
            results["models"].setdefault(name, {})["error"] = f"{type(exc).__name__}: {exc}"
            log(f"[{name}] failed: {type(exc).__name__}: {exc}")
        free_memory(args.device)  # the model is gone: hand its blocks back before the next one is built
        write_json(args.out, results)
        try:
            plot(results, args.out.with_suffix(".png"))
        except ImportError as exc:  # no matplotlib here: the JSON is what counts; --plot-only draws it elsewhere
            log(f"e2e_bench: no plot ({exc}); redraw with --plot-only {args.out}")
    results["meta"]["total_s"] = time.perf_counter() - started
    write_json(args.out, results)
    log(f"e2e_bench: done in {results['meta']['total_s']:.0f} s -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
