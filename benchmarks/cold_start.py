"""Cold-process cost of saf3r's kernels: what a user's first forward pays, in fresh processes.

Per model, seventeen child processes (or those `--processes` names) share one Triton cache folder
(``TRITON_CACHE_DIR``):

1. ``empty_cache``: the folder is new. saf3r forward at ``--frames[0]`` twice (the first compiles every kernel),
   then dense twice.
2. ``warm_cache_new_s``: a new process at ``--frames[1]``, the cache filled by process 1: saf3r twice, dense twice.
3. ``warm_cache_saf3r_only``: a new process at ``--frames[1]``: saf3r twice and nothing else, what a user's
   ``saf3r run`` is. Cheap at the frame counts users run (no dense forward), e.g. ``--frames 100 500``.
4. ``warm_cache_dense_first``: a new process at ``--frames[1]``: dense twice, then saf3r twice. Its dense pays
   what any first forward in a process pays (CUDA module loading, cuBLAS/cuDNN handles, the allocator growing its
   pool); its saf3r's first/second is then what saf3r itself adds in a new process.
5. ``warm_cache_dense_first_flash``: the same with SDPA restricted to the flash and memory-efficient backends
   (``torch.nn.attention.sdpa_kernel``), which plan nothing per shape. A suspect of saf3r's own first-forward cost
   is the default cuDNN backend building one execution plan per new SDPA shape: saf3r calls SDPA at many shapes
   (one per kept-key count and run width), dense at one. If saf3r's first/second is near 1 here and not in 4, that
   is it (the flash backend is slower per call, so this is a diagnosis, not a setting).
6. ``warm_cache_dense_first_sparse_flash``: as 4, with only saf3r's own SDPA calls on kept keys restricted so
   (``SAF3R_SPARSE_SDPA=flash``, :mod:`saf3r_kernels.attend`): the model's frame attention keeps cuDNN. Its warm
   (second) forward against 4's says what the setting costs once planned.
7. ``warm_cache_dense_first_sparse_per_head``: as 4, with saf3r's SDPA calls on kept keys made one head at a time
   (``SAF3R_SPARSE_SDPA=per_head``): cuDNN kept, and planning as many shapes as the layer has kept-key counts, not
   each times every run width. Against 4 and 6: whether fewer shapes is enough, at no loss in the warm forward.
8. ``warm_cache_dense_first_sparse_per_head_avoid_recompile``: as 7, with torch's
   ``TORCH_CUDNN_SDPA_AVOID_RECOMPILE=1`` (:data:`AVOID_RECOMPILE`): the per-head calls on BSHD views
   (``saf3r_kernels.attend.one_head``) then plan once per power-of-two class of kept-key counts, not per count.
9. ``warm_cache_saf3r_only_host_register``: as 3, with the pinned host allocator set to page-lock by
   ``cudaHostRegister`` over memory that 8 threads touch first (``saf3r_kernels.pinned.HOST_REGISTER``) through
   ``PYTORCH_CUDA_ALLOC_CONF`` (appended to the user's), instead of ``cudaHostAlloc``: the first ``park`` of a process
   allocates the parked index's pinned memory (2–2.5 GB at 500 frames). Run 18 measured it against 3 when saf3r
   left torch's default; saf3r now sets the same itself at its first park (``saf3r_kernels.pinned``), so against 3
   this says whether saf3r's runtime setting does what the environment's does.
10. ``warm_cache_saf3r_only_cuda_host_alloc``: as 3 with ``SAF3R_PINNED_HOST_REGISTER=0``: torch's default pinned
   allocator, what 3 was before saf3r set it.
11. ``warm_cache_saf3r_only_sparse_flash``: as 3 with ``SAF3R_SPARSE_SDPA=flash`` (6 without dense's forwards
   first): at 500 frames a first forward at a new S pays about 0.8 s in global attention even in a process that
   already ran saf3r at another S (runs 25, 26), where cuDNN's plans for saf3r's new shapes are the suspect; against
   3 this is the first/second with none of them, and its second forward what flash costs warm.
12. ``warm_cache_saf3r_only_op_diff``: as 3, both forwards under torch's profiler (:data:`OP_DIFF`, which slows
   them: its first / second say nothing of 3's), recording the ops whose self time (host and device) the first
   forward spends beyond the second (``op_diff``), and what no op accounts for (``unattributed_first_minus_second_s``:
   Python, e.g. Triton's launch path). Where a new process's excess goes, op by op.
13. ``warm_cache_saf3r_only_short_warmup``: as 3, after one saf3r forward on the first :data:`WARMUP_FRAMES`
   frames of the same inputs (``Adapter.first_frames``), what ``saf3r run`` did by default up to 2026-12-25
   (``--warmup-frames``; it now runs 16's warm-up): whether a process's one-time costs are paid by a short
   forward, and what a new frame count still costs its first full forward. The short forward's own time is
   recorded (``warmup``).
14. ``warm_cache_saf3r_only_short_warmup_op_diff``: 13 with 12's profiler: what a new frame count still costs, op
   by op, once the process's one-time costs are paid.
15. ``warm_cache_saf3r_only_short_warmup_sparse_flash``: 13 with 11's ``SAF3R_SPARSE_SDPA=flash`` (no cuDNN plan per
   kept-key shape): what is left without cuDNN's plans, and what flash costs warm at this S.
16. ``warm_cache_saf3r_only_short_warmup_flash_warmup``: 13 with only its warm-up forward's kept keys on flash
   (:data:`WARMUP_SPARSE_SDPA`), the timed forwards on the default (cuDNN at every S when runs 35–36 measured it;
   since then flash up to ``saf3r_kernels.attend.SMALL_FORWARD_TOKENS``): what ``saf3r run`` does. Run 34 found
   1.1–1.5 s of the two-frame warm-up to be cuDNN planning kept-key shapes of two frames, which a scene of other S
   never uses; against 13: whether a warm-up that plans none of them is that much shorter and leaves the first full
   forward as it was (VGGT's and DA3's own frame attention still load cuDNN's attention in the warm-up; π³'s is
   upstream's flash, so its first forward may pay cuDNN's first use).
17. ``warm_cache_saf3r_only_short_warmup_flash_warmup_sparse_torch``: 16 with the timed forwards on torch's choice
   (``SAF3R_SPARSE_SDPA=torch``, cuDNN on Hopper) at every S: 16 as runs 35–36 measured it, against 15 (flash) at
   the frame counts where the default now takes flash.

Reported per process and configuration: the first and second forward's latency (CUDA events, after a
synchronize), their ratio, and for process 1 the compile overhead ``first - second`` of saf3r; each forward's time
by region (``regions_s``: the e2e benchmark's regions, i.e. the global-attention modules, the adapter's timing
regions and the DINO index builders, plus ``park``, saf3r moving its per-input tensors to pinned host memory, whose
first call at a new size allocates it), so that a first forward's excess over the second has a place; each
forward's Triton launches by kernel (``triton_launches``: calls, host seconds of the first call and of all, by
:class:`LaunchTimer`; a process's first calls find each kernel in the disk cache and load it); the number of
kernels in the cache; the SDPA calls of a first forward and their distinct shapes (q, k, v), which cuDNN plans one
each; of those, the calls in the BSHD layout the AVOID_RECOMPILE path takes and their distinct keys with the
sequence lengths rounded up to powers of two (what that path plans; the model's own dense calls are not BSHD).
Random-init full-size models, fp32 weights under bf16 autocast, VGGT on the lean path.

Usage, from the repo root on the GPU machine::

    python benchmarks/cold_start.py --out $OUT/cold_start.json --models vggt pi3 da3-giant --frames 100 150 \\
        --profile .upstream/seed-profiles/{model}.json --upstream-path .upstream

CPU smoke test (tiny VGGT; no Triton kernels, so nothing is compiled)::

    python benchmarks/cold_start.py --out /tmp/cold.json --models vggt --frames 2 3 \\
        --profile uniform:stride,stride=2 --device cpu --tiny
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from contextlib import contextmanager, nullcontext
from pathlib import Path

from saf3r_adapters.running.inference import DEFAULT_WARMUP_FRAMES
from saf3r_kernels.pinned import OPT_OUT, with_host_register


OP_DIFF = "SAF3R_COLD_START_OP_DIFF"
"""A child process's variable: profile both forwards and record the top this-many ops of the first's excess."""
WARMUP = "SAF3R_COLD_START_WARMUP_FRAMES"
"""A child process's variable: before saf3r's first forward, one on the inputs' first this-many frames."""
WARMUP_FRAMES = DEFAULT_WARMUP_FRAMES
"""Frames of process 13's warm-up forward: ``saf3r run``'s default."""
WARMUP_SPARSE_SDPA = "SAF3R_COLD_START_WARMUP_SPARSE_SDPA"
"""A child process's variable: ``$SAF3R_SPARSE_SDPA`` of the warm-up forward alone (the timed ones keep the
process's)."""
AVOID_RECOMPILE = {"TORCH_CUDNN_SDPA_AVOID_RECOMPILE": "1"}
"""torch's opt-in (pytorch/pytorch#155958, experimental): cuDNN plans keyed on sequence lengths rounded up to powers
of two, for SDPA calls whose q, k, v and output are BSHD in memory; read once per process, at its first such call."""

PROCESSES = (  # name, at the first S (else the second), forward order, SDPA backends, $SAF3R_SPARSE_SDPA, more env
    ("empty_cache", True, "saf3r,dense", "default", "default", {}),
    ("warm_cache_new_s", False, "saf3r,dense", "default", "default", {}),
    ("warm_cache_saf3r_only", False, "saf3r", "default", "default", {}),
    ("warm_cache_dense_first", False, "dense,saf3r", "default", "default", {}),
    ("warm_cache_dense_first_flash", False, "dense,saf3r", "flash", "default", {}),
    ("warm_cache_dense_first_sparse_flash", False, "dense,saf3r", "default", "flash", {}),
    ("warm_cache_dense_first_sparse_per_head", False, "dense,saf3r", "default", "per_head", {}),
    ("warm_cache_dense_first_sparse_per_head_avoid_recompile", False, "dense,saf3r", "default", "per_head",
     AVOID_RECOMPILE),
    ("warm_cache_saf3r_only_host_register", False, "saf3r", "default", "default",
     {"PYTORCH_CUDA_ALLOC_CONF": with_host_register(os.environ.get("PYTORCH_CUDA_ALLOC_CONF"))}),
    ("warm_cache_saf3r_only_cuda_host_alloc", False, "saf3r", "default", "default", {OPT_OUT: "0"}),
    ("warm_cache_saf3r_only_sparse_flash", False, "saf3r", "default", "flash", {}),
    ("warm_cache_saf3r_only_op_diff", False, "saf3r", "default", "default", {OP_DIFF: "40"}),
    ("warm_cache_saf3r_only_short_warmup", False, "saf3r", "default", "default", {WARMUP: str(WARMUP_FRAMES)}),
    ("warm_cache_saf3r_only_short_warmup_op_diff", False, "saf3r", "default", "default",
     {WARMUP: str(WARMUP_FRAMES), OP_DIFF: "40"}),
    ("warm_cache_saf3r_only_short_warmup_sparse_flash", False, "saf3r", "default", "flash",
     {WARMUP: str(WARMUP_FRAMES)}),
    ("warm_cache_saf3r_only_short_warmup_flash_warmup", False, "saf3r", "default", "default",
     {WARMUP: str(WARMUP_FRAMES), WARMUP_SPARSE_SDPA: "flash"}),
    ("warm_cache_saf3r_only_short_warmup_flash_warmup_sparse_torch", False, "saf3r", "default", "torch",
     {WARMUP: str(WARMUP_FRAMES), WARMUP_SPARSE_SDPA: "flash"}),
)


def child(args) -> dict:
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    import torch

    import saf3r_adapters as saf3r
    from bench_env import random_model
    from saf3r_adapters.running.inference import resolve_profile
    from e2e_bench import INSIDE_GLOBAL_ATTENTION, Clock, SpanTimer, index_functions, region_modules, untimed_seconds
    from saf3r_kernels import choices
    from saf3r_kernels.attend import sparse_sdpa_choice
    from saf3r_kernels.context import KernelContext

    device = torch.device(args.device)
    cuda = device.type == "cuda"
    adapter, model, image_hw = random_model(args.model, device, args.tiny)
    adapter.lean_path(model, torch.bfloat16)  # where the model has one, as the e2e benchmark runs it
    profile = resolve_profile(args.profile.format(model=args.model), model, adapter)
    with torch.device(device):
        inputs, kwargs = adapter.example_inputs(model, args.child_frames, image_hw)
    record = {"model": args.model, "frames": args.child_frames}
    # Every SDPA call's shapes in a first forward (upstream's and saf3r's both call through the module attribute):
    # cuDNN plans once per new shape, so the distinct shapes are what a new S costs it.
    import torch.nn.functional as F

    real_sdpa, sdpa_seen, bshd_seen = F.scaled_dot_product_attention, [], []

    def counted_sdpa(q, k, v, *rest, **kw):
        sdpa_seen.append((tuple(q.shape), tuple(k.shape), tuple(v.shape)))
        # The layout torch's AVOID_RECOMPILE path takes (MHA.cpp's use_ragged_in_dense), with its rounded key.
        if all(x.dim() == 4 and x.transpose(1, 2).is_contiguous() for x in (q, k, v)):
            bshd_seen.append(tuple((*x.shape[:2], _round_up_power2(x.shape[2]), x.shape[3], *x.stride()[1:])
                                   for x in (q, k, v)))
        return real_sdpa(q, k, v, *rest, **kw)

    F.scaled_dot_product_attention = counted_sdpa
    timer = SpanTimer(Clock(device))
    for region, modules in region_modules(adapter, model).items():
        timer.time_modules(region, modules)

    launches = triton_launch_timer()

    def forward(batch=(inputs, kwargs)):
        timer.reset()
        if launches is not None:
            launches.take()
        if cuda:
            torch.cuda.synchronize()
            start, end = torch.cuda.Event(enable_timing=True), torch.cuda.Event(enable_timing=True)
        host = time.perf_counter()
        with torch.inference_mode(), torch.autocast(device.type, dtype=torch.bfloat16, enabled=cuda):
            if cuda:
                start.record()
            model(*batch[0], **batch[1])
            if cuda:
                end.record()
        if cuda:
            torch.cuda.synchronize()
        # Host time too: compilation happens on the host while the GPU waits, and events measure it as well.
        host_s = time.perf_counter() - host
        regions = timer.totals()
        event_s = start.elapsed_time(end) / 1e3 if cuda else host_s
        regions["other"] = untimed_seconds(event_s, regions, (*INSIDE_GLOBAL_ATTENTION, "park"))  # park: inside too
        result = {"event_s": event_s, "host_s": host_s, "regions_s": regions}
        if launches is not None:
            result["triton_launches"] = launches.take()
        return result

    op_diff = int(os.environ.get(OP_DIFF) or 0)
    warmup_frames = int(os.environ.get(WARMUP) or 0)
    warmup_sparse_sdpa = os.environ.get(WARMUP_SPARSE_SDPA) or sparse_sdpa_choice()
    backends = nullcontext()
    if args.sdpa == "flash":
        from torch.nn.attention import SDPBackend, sdpa_kernel

        backends = sdpa_kernel([SDPBackend.FLASH_ATTENTION, SDPBackend.EFFICIENT_ATTENTION])
    record["sdpa"] = args.sdpa
    record["sparse_sdpa"] = sparse_sdpa_choice()  # as this process reads it
    with backends, timer.time_functions("dino_index", index_functions()), \
            timer.time_functions("park", [(KernelContext, "park")]), \
            (launches.installed() if launches is not None else nullcontext()):
        for label in args.order.split(","):
            handle = saf3r.patch(model, profile, adapter=adapter) if label == "saf3r" else nullcontext()
            with handle:
                warmup = None
                if warmup_frames and label == "saf3r":
                    with choices.using({choices.SPARSE_SDPA: warmup_sparse_sdpa}):
                        warmup = forward(adapter.first_frames((inputs, kwargs), warmup_frames))
                        warmup.update(frames=warmup_frames, sparse_sdpa=sparse_sdpa_choice())  # as its kernels read it
                sdpa_seen.clear()
                bshd_seen.clear()
                first, first_ops = profiled(forward, op_diff)
                calls, shapes = len(sdpa_seen), len(set(sdpa_seen))
                bshd_calls, bshd_keys = len(bshd_seen), len(set(bshd_seen))
                second, second_ops = profiled(forward, op_diff)
            record[label] = {"first": first, "second": second,
                             "first_over_second": first["host_s"] / second["host_s"],
                             "first_minus_second_by_region_s": {
                                 region: first["regions_s"][region] - second["regions_s"][region]
                                 for region in first["regions_s"]},
                             "sdpa_calls": calls, "sdpa_shapes": shapes,
                             "sdpa_bshd_calls": bshd_calls, "sdpa_bshd_rounded_keys": bshd_keys,
                             **({"warmup": warmup} if warmup is not None else {})}
            if op_diff:
                record[label].update(excess_by_op(first_ops, second_ops, op_diff,
                                                  first["host_s"] - second["host_s"]))
    record["card"] = torch.cuda.get_device_name(device) if cuda else "cpu"
    return record


def profiled(forward, op_diff: int):
    """``forward()`` and, with ``op_diff``, its ops' self times ``{op: (host_s, device_s, calls)}`` under torch's
    profiler (host only off CUDA); ``{}`` without."""
    if not op_diff:
        return forward(), {}
    import torch
    from torch.profiler import ProfilerActivity, profile

    activities = [ProfilerActivity.CPU] + ([ProfilerActivity.CUDA] if torch.cuda.is_available() else [])
    with profile(activities=activities) as prof:
        result = forward()
    ops = {}
    for event in prof.key_averages():
        device_us = getattr(event, "self_device_time_total", None)
        if device_us is None:  # older torch
            device_us = getattr(event, "self_cuda_time_total", 0)
        ops[event.key] = (event.self_cpu_time_total / 1e6, device_us / 1e6, event.count)
    return result, ops


def excess_by_op(first: dict, second: dict, top: int, excess_s: float) -> dict:
    """The ``top`` ops by the first forward's self time beyond the second's (the larger of host and device), and
    the excess host time no op's self host time accounts for."""
    rows = []
    for op in set(first) | set(second):
        (host1, dev1, calls1), (host2, dev2, calls2) = first.get(op, (0, 0, 0)), second.get(op, (0, 0, 0))
        rows.append({"op": op, "host_first_s": host1, "host_second_s": host2, "device_first_s": dev1,
                     "device_second_s": dev2, "calls_first": calls1, "calls_second": calls2,
                     "excess_s": max(host1 - host2, dev1 - dev2)})
    rows.sort(key=lambda row: row["excess_s"], reverse=True)
    host_excess = sum(row["host_first_s"] - row["host_second_s"] for row in rows)
    return {"op_diff": rows[:top], "unattributed_first_minus_second_s": excess_s - host_excess}


class LaunchTimer:
    """Host seconds of every call of ``cls.<method>`` by the callee's name while installed (:meth:`installed`):
    ``{name: {"calls", "first_call_s", "host_s"}}``, cleared by :meth:`take`. On Triton's ``JITFunction.run`` this
    is each kernel's launch path, whose first call in a process finds the kernel in the disk cache and loads it."""

    def __init__(self, cls, method: str = "run", name=lambda fn: getattr(getattr(fn, "fn", fn), "__name__", "?")):
        self.cls, self.method, self.name = cls, method, name
        self.calls: dict[str, dict] = {}

    @contextmanager
    def installed(self):
        real = getattr(self.cls, self.method)

        def timed(instance, *args, **kwargs):
            start = time.perf_counter()
            try:
                return real(instance, *args, **kwargs)
            finally:
                seconds = time.perf_counter() - start
                entry = self.calls.setdefault(self.name(instance), {"calls": 0, "first_call_s": seconds, "host_s": 0.0})
                entry["calls"] += 1
                entry["host_s"] += seconds

        setattr(self.cls, self.method, timed)
        try:
            yield self
        finally:
            setattr(self.cls, self.method, real)

    def take(self) -> dict:
        calls, self.calls = self.calls, {}
        return calls


def triton_launch_timer():
    """A :class:`LaunchTimer` on Triton's kernel launch path, or None without Triton."""
    try:
        from triton.runtime.jit import JITFunction
    except ImportError:
        return None
    return LaunchTimer(JITFunction)


def _round_up_power2(n: int) -> int:
    return 1 << max(0, n - 1).bit_length()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path)
    parser.add_argument("--models", nargs="+", default=["vggt"])
    parser.add_argument("--frames", nargs=2, type=int, default=[100, 150], metavar=("S_EMPTY", "S_WARM"))
    parser.add_argument("--profile", default=".upstream/seed-profiles/{model}.json")
    parser.add_argument("--upstream-path", nargs="*", default=[])
    parser.add_argument("--model", help=argparse.SUPPRESS)
    parser.add_argument("--child-frames", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--order", default="saf3r,dense", help=argparse.SUPPRESS)
    parser.add_argument("--sdpa", default="default", choices=["default", "flash"], help=argparse.SUPPRESS)
    names = [p[0] for p in PROCESSES]
    parser.add_argument("--processes", nargs="+", default=names, choices=names, metavar="NAME",
                        help="which of the processes to run, in their fixed order (default: all; the later ones "
                             "find the Triton cache empty unless empty_cache runs first)")
    parser.add_argument("--device", default="cuda", help="cuda, or cpu with --tiny: a smoke test of this script")
    parser.add_argument("--tiny", action="store_true", help="the adapters' tiny random models (CPU tests)")
    args = parser.parse_args(argv)
    if args.model:
        print(json.dumps(child(args)), flush=True)
        return 0
    results = {"argv": sys.argv[1:], "env": {"PYTORCH_CUDA_ALLOC_CONF": os.environ.get("PYTORCH_CUDA_ALLOC_CONF")},
               "models": {}}
    for model in args.models:
        cache = tempfile.mkdtemp(prefix=f"triton-cache-{model}-")
        env = {**os.environ, "TRITON_CACHE_DIR": cache}
        runs = {}
        for name, first_size, order, sdpa, sparse_sdpa, more_env in PROCESSES:
            if name not in args.processes:
                continue
            frames = args.frames[0] if first_size else args.frames[1]
            started = time.perf_counter()
            proc = subprocess.run([sys.executable, __file__, "--model", model, "--child-frames", str(frames),
                                   "--order", order, "--sdpa", sdpa, "--profile", args.profile,
                                   "--device", args.device, *(["--tiny"] if args.tiny else []),
                                   "--upstream-path", *args.upstream_path],
                                  env={**env, "SAF3R_SPARSE_SDPA": sparse_sdpa, **more_env}, capture_output=True,
                                  text=True)
            if proc.returncode != 0:
                runs[name] = {"error": proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else "failed"}
                print(proc.stderr[-3000:], file=sys.stderr)
                break
            runs[name] = json.loads(proc.stdout.strip().splitlines()[-1])
            runs[name]["process_s"] = time.perf_counter() - started
            runs[name]["order"] = order
            runs[name]["env"] = more_env
            runs[name]["cached_kernels"] = sum(1 for p in Path(cache).rglob("*.cubin"))
        if "saf3r" in runs.get("empty_cache", {}):
            first = runs["empty_cache"]["saf3r"]
            runs["compile_overhead_s"] = first["first"]["host_s"] - first["second"]["host_s"]
        results["models"][model] = runs
        print(json.dumps({model: runs}), flush=True)
        if args.out:
            args.out.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
