"""Multi-GPU benchmark: random-init VGGT-1B (``--model``: others), head-parallel global attention
(saf3r_adapters.running.parallel) over N GPUs.

Launched by torchrun, one process per GPU. Configurations, what each run records and usage: docs/design.md,
"Multi-GPU benchmark".
"""
from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import sys
import time
from contextlib import ExitStack, nullcontext
from datetime import timedelta
from pathlib import Path

import torch
import torch.distributed as dist

from bench_env import card  # benchmarks/ is on sys.path: these run as scripts

FRAMES_PER_GPU = 500
CONFIGS = ("saf3r", "dense", "dense-ring", "single-saf3r", "single-dense")
PROFILE_OF = {"saf3r": "saf3r", "dense": "dense", "dense-ring": "dense", "single-saf3r": "saf3r",
              "single-dense": "dense"}
TINY_IMAGE_HW = (28, 42)


def log(message: str) -> None:
    if dist.get_rank() == 0:
        print(message, file=sys.stderr, flush=True)


def synchronize(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def is_oom(exc: BaseException) -> bool:
    return isinstance(exc, torch.OutOfMemoryError) or "out of memory" in str(exc).lower()


def build(args, device: torch.device, parallel):
    """``(adapter, model)``: ``--model`` (or its adapter's tiny model), random init, rank 0's weights on every
    rank."""
    import saf3r_adapters as saf3r
    from saf3r_adapters.running.parallel import broadcast_module

    adapter = saf3r.get_registry().adapter_for_model_name(args.model)
    torch.manual_seed(0)
    model = (adapter.tiny().to(device) if args.tiny else adapter.build(args.model, "random", device=device)).eval()
    broadcast_module(model, parallel)
    return adapter, model


def measure(model, adapter, profile, frames: int, image_hw, args, parallel, repeats: int,
            dense: str = "heads") -> dict:
    """Timed forwards of ``model`` patched with ``profile`` on ``frames`` random host images; head-parallel over
    ``parallel``'s group (all-dense layers as ``dense`` says), or (``parallel`` None) on this rank alone. This
    rank's record."""
    import saf3r_adapters as saf3r

    device = args.device
    torch.manual_seed(frames)  # the same input on every rank
    (images,), kwargs = adapter.example_inputs(model, frames, image_hw)  # on the host
    if parallel is None:
        images = images.to(device)
    autocast = torch.autocast(device.type, dtype=args.dtype) if args.dtype != torch.float32 else nullcontext()
    record: dict = {"status": "ok"}
    seconds = []
    gc.collect()
    if device.type == "cuda":
        torch.cuda.empty_cache()
        torch.cuda.reset_peak_memory_stats(device)
        record["memory_before_bytes"] = torch.cuda.memory_allocated(device)
    runs = [(False, repeats)] + ([(True, 1)] if parallel is not None and dense != "ring" else [])
    for timed_comm, count in runs:
        head_parallel = (None if parallel is None else
                         saf3r.HeadParallel(parallel.group, outputs="shard", time_collectives=timed_comm, dense=dense))
        with ExitStack() as stack:
            handle = stack.enter_context(saf3r.patch(model, profile, adapter=adapter, backend=args.backend,
                                                     parallel=head_parallel))
            for _ in range(count):
                if parallel is not None:
                    dist.barrier(group=parallel.group)  # every rank starts together: the slowest sets the pace
                synchronize(device)
                start = time.perf_counter()
                with torch.inference_mode(), autocast:
                    output = model(images, **kwargs)
                synchronize(device)
                elapsed = time.perf_counter() - start
                del output
                if timed_comm:
                    record.update(comm_timed_latency_s=elapsed, comm_s=handle.comm_seconds,
                                  comm_share=handle.comm_seconds / elapsed)
                else:
                    seconds.append(elapsed)
            if parallel is not None and not timed_comm:
                record.update(shard=list(handle.last_shard.bounds), head_share=handle.assignment.share(),
                              head_imbalance=handle.assignment.imbalance())
            record["sparsity"] = profile.sparsity(handle.last_layout)  # the whole sequence's layout
    if device.type == "cuda":
        record["peak_memory_bytes"] = torch.cuda.max_memory_allocated(device)
        record["peak_reserved_bytes"] = torch.cuda.max_memory_reserved(device)
    record.update(seconds=seconds, latency_s=sorted(seconds)[(len(seconds) - 1) // 2])
    return record


def run_config(label: str, profile, frames: int, args, adapter, model, parallel, warmup: bool) -> dict:
    """One configuration at ``frames`` on every rank; returns rank 0's view: ``ranks`` (every rank's record) and
    the summary (slowest rank's latency, largest peak memory, largest all-to-all share)."""
    single = label.startswith("single-")
    record: dict = {"config": label, "frames": frames, "world": 1 if single else parallel.world}
    mine = None
    if not single or parallel.rank == 0:
        try:
            mine = measure(model, adapter, profile, frames, args.image_hw, args, None if single else parallel,
                           1 if warmup else args.repeats, dense="ring" if label == "dense-ring" else "heads")
        except Exception as exc:  # noqa: BLE001  (out of memory is a result; anything else raises)
            if not is_oom(exc):
                raise
            mine = {"status": "oom", "error": str(exc).splitlines()[0]}
            gc.collect()
            if args.device.type == "cuda":
                torch.cuda.empty_cache()
    ranks = [None] * parallel.world
    dist.all_gather_object(ranks, mine, group=parallel.group)
    ranks = [r for r in ranks if r is not None]
    record["ranks"] = ranks
    if all(r["status"] == "ok" for r in ranks):
        record.update(status="ok", latency_s=max(r["latency_s"] for r in ranks), sparsity=ranks[0]["sparsity"])
        if "peak_memory_bytes" in ranks[0]:
            record["peak_memory_bytes_max"] = max(r["peak_memory_bytes"] for r in ranks)
        if "comm_share" in ranks[0]:
            record["comm_share_max"] = max(r["comm_share"] for r in ranks)
            record["comm_share_mean"] = sum(r["comm_share"] for r in ranks) / len(ranks)
    else:
        record["status"] = "oom"
    return record


def add_efficiency(runs: list[dict]) -> None:
    """Scaling efficiency ``T_1 / (N · T_N)`` of each parallel run against the single-GPU run of the same S and
    profile, where that one ran."""
    for run in runs:
        if run["config"].startswith("single-") or run.get("status") != "ok":
            continue
        single = next((r for r in runs if r["config"] == f"single-{PROFILE_OF[run['config']]}"
                       and r["frames"] == run["frames"] and r.get("status") == "ok"), None)
        if single is not None:
            run["single_latency_s"] = single["latency_s"]
            run["speedup_vs_single"] = single["latency_s"] / run["latency_s"]
            run["scaling_efficiency"] = run["speedup_vs_single"] / run["world"]
    for run in runs:
        if run["config"] == "saf3r" and run.get("status") == "ok":
            for baseline in ("dense", "dense-ring"):
                dense = next((r for r in runs if r["config"] == baseline and r["frames"] == run["frames"]
                              and r.get("status") == "ok"), None)
                if dense is not None:
                    run[f"speedup_vs_{baseline.replace('-', '_')}"] = dense["latency_s"] / run["latency_s"]


def environment(args, parallel) -> dict:
    meta = {"world": parallel.world, "backend": parallel.backend, "torch": torch.__version__,
            "python": platform.python_version(), "argv": sys.argv[1:], "tiny": args.tiny,
            "kernel_backend": args.backend, "nccl_nvls_enable": os.environ.get("NCCL_NVLS_ENABLE"),
            "precision": ("fp32" if args.dtype == torch.float32 else
                          f"fp32 weights, {str(args.dtype).replace('torch.', '')} autocast"),
            "image_hw": list(args.image_hw), "nodes": int(os.environ.get("GROUP_WORLD_SIZE", "1"))}
    meta.update(card(args.device))
    if args.device.type == "cuda":
        meta["nccl"] = ".".join(map(str, torch.cuda.nccl.version()))
    return meta


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, required=True, help="JSON file (written by rank 0)")
    parser.add_argument("--frames", nargs="+", type=int,
                        help=f"frame counts (default {FRAMES_PER_GPU} per rank: 1000 on 2, 2000 on 4, 4000 on 8)")
    parser.add_argument("--model", default="vggt", help="model name (default vggt; e.g. pi3, da3-giant)")
    parser.add_argument("--profile", default=".upstream/seed-profiles/{model}.json",
                        help="the saf3r configuration's profile (file, built-in name, uniform:..., dense; "
                             "{model} is replaced by the adapter name)")
    parser.add_argument("--configs", nargs="+", default=list(CONFIGS), choices=CONFIGS)
    parser.add_argument("--single-max-frames", type=int, default=500,
                        help="largest S of the 1-GPU runs (VGGT-1B with the original profile ran out of 80 GB at "
                             "S=1000 in BENCHMARKS.md's e2e run)")
    parser.add_argument("--dense-max-frames", type=int, default=1000,
                        help="largest S of the dense runs (dense global attention grows with S²)")
    parser.add_argument("--warmup-frames", type=int, help="S of the warm-up forwards (default: 4 per rank)")
    parser.add_argument("--repeats", type=int, default=1, help="timed forwards per run (median reported)")
    parser.add_argument("--backend", choices=["auto", "fast", "reference"], help="kernel backend (default fast on "
                                                                                   "CUDA, reference on CPU)")
    parser.add_argument("--device", default="cuda")
    parser.add_argument("--dtype", choices=["bf16", "fp32"], help="autocast dtype (default bf16 on CUDA, fp32 on CPU)")
    parser.add_argument("--lean-dtype", choices=["bf16", "fp32"], default="bf16",
                        help="lean path (VGGT's): dtype of the kept layer outputs")
    parser.add_argument("--tiny", action="store_true", help="the adapter's tiny random model (CPU tests)")
    parser.add_argument("--upstream-path", nargs="+", default=[], metavar="DIR",
                        help="folders put first on sys.path (upstream sources that are not installed)")
    args = parser.parse_args(argv)
    args.device = torch.device(args.device)
    if args.device.type == "cuda" and not torch.cuda.is_available():
        parser.error("--device cuda: CUDA is not available here (use --device cpu --tiny)")
    args.backend = args.backend or ("fast" if args.device.type == "cuda" else "reference")
    args.dtype = {"bf16": torch.bfloat16, "fp32": torch.float32}[
        args.dtype or ("bf16" if args.device.type == "cuda" else "fp32")]
    args.lean_dtype = {"bf16": torch.bfloat16, "fp32": None}[args.lean_dtype]
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")
    return args


def main(argv=None) -> int:
    args = parse_args(argv)
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    from saf3r_adapters.running.inference import resolve_profile
    from saf3r_adapters.core.loading import uniform_profile
    from saf3r_adapters.running.parallel import HeadParallel


    timeout = timedelta(minutes=60)  # rank 0's 1-GPU runs keep the other ranks waiting in a collective
    if args.device.type == "cuda":
        args.device = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
        torch.cuda.set_device(args.device)
        dist.init_process_group("nccl", timeout=timeout, device_id=args.device)
    else:
        dist.init_process_group("gloo", timeout=timeout)
    parallel = HeadParallel()
    try:
        world = parallel.world
        frames = sorted(set(args.frames or [FRAMES_PER_GPU * world]))
        if min(frames) < world:
            raise SystemExit(f"--frames must be at least the number of ranks ({world})")
        started = time.perf_counter()
        adapter, model = build(args, args.device, parallel)
        # the model's own preprocessing of 4:3 photos (VGGT: 392×518)
        args.image_hw = TINY_IMAGE_HW if args.tiny else adapter.reference_image_hw[args.model]
        args.profile = args.profile.format(model=adapter.name)
        profiles = {"saf3r": resolve_profile(args.profile, model, adapter),
                    "dense": uniform_profile(model, "dense", adapter=adapter)}
        results = {"meta": environment(args, parallel), "model": args.model, "profile": args.profile, "frames": frames,
                   "kernel_counts": dict(profiles["saf3r"].counts()), "warmup": [], "runs": []}
        log(f"dist_bench: {results['meta']['card']} x {world}, {results['meta']['precision']}, frames {frames}")
        warmup_frames = args.warmup_frames or 4 * world
        lean = adapter.lean_path(model, args.lean_dtype)  # None where the model has none
        with lean if lean is not None else nullcontext():
            for s, warmup in [(warmup_frames, True), *((s, False) for s in frames)]:
                for label in args.configs:
                    if (label.startswith("single-") and s > args.single_max_frames
                            or PROFILE_OF[label] == "dense" and s > args.dense_max_frames
                            or label == "dense-ring" and s % parallel.world):
                        continue
                    record = run_config(label, profiles[PROFILE_OF[label]], s, args, adapter, model, parallel,
                                        warmup)
                    (results["warmup"] if warmup else results["runs"]).append(record)
                    add_efficiency(results["runs"])
                    log(f"S={s} {label}{' (warm-up)' if warmup else ''}: {record['status']} "
                        + (f"{record['latency_s']:.2f} s" if record["status"] == "ok" else ""))
                    if parallel.rank == 0:
                        args.out.parent.mkdir(parents=True, exist_ok=True)
                        results["meta"]["total_s"] = time.perf_counter() - started
                        args.out.write_text(json.dumps(results, indent=1))
        log(f"dist_bench: done in {time.perf_counter() - started:.0f} s -> {args.out}")
        dist.barrier()  # no rank tears its process group down while another still has collectives in flight
    finally:
        dist.destroy_process_group()
    return 0


if __name__ == "__main__":
    sys.exit(main())
