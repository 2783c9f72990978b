"""Run time of the offline head profiler (``saf3r profile``) on one GPU, for a VGGT-size model at 128 frames.

Target (issue 10 item 1, first set by issue 3): 10 calibration scenes × 128 frames in under 15 minutes on one H100.
Run 5 (H200; BENCHMARKS.md) measured the model mode at 160.8 s.

Two modes:

- ``--synthetic`` (default when ``--model`` is not given): VGGT's global-attention shape, 24 layers × 16 heads of
  dim 64 on 128 frames of 5 special tokens + a 37×37 patch grid (518×518 input; N = 175,872 tokens), bf16 random
  q/k/v made on the GPU layer by layer, and 1024-channel DINO features; times the search alone (dense attention and
  every candidate's scoring), i.e. :func:`saf3r_adapters.profiling.profiler.profile_qkv`, after a one-layer warm-up that
  compiles and autotunes the Triton kernels (timed apart: ``warmup_s``).
- ``--model NAME --weights random|HUB_ID|PATH``: the real model built by its adapter, on random images (or
  ``--calib DIR ...``) at ``--resolution``; times :func:`saf3r_adapters.profile_model` on all scenes under bf16
  autocast and, for reference, the model's plain dense forward on each scene.

Both write ``profile_bench.json`` (seconds per scene, per candidate, peak memory, the card) and the profile into
``--out``. Usage, from the repo root on the GPU machine::

    PYTHONPATH=. python benchmarks/profile_bench.py --out DIR                      # synthetic, 10 × 128 frames
    PYTHONPATH=. python benchmarks/profile_bench.py --out DIR --model vggt --weights random --scenes 10

CPU smoke tests (tests/test_profile_bench.py)::

    PYTHONPATH=. python benchmarks/profile_bench.py --out DIR --device cpu --scenes 2 --frames 4 --grid 4 6 --layers 2
    PYTHONPATH=. python benchmarks/profile_bench.py --out DIR --device cpu --model vggt --tiny --scenes 2 --frames 4 \\
        --image-hw 56 84
"""
from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import torch

from saf3r_adapters.profiling.profiler import layout_from_dict, profile_model, profile_qkv, scene_call, search_budget
from saf3r_kernels import TokenLayout

VGGT_LAYERS, VGGT_HEADS, VGGT_HEAD_DIM, VGGT_SPECIAL, DINO_DIM = 24, 16, 64, 5, 1024


def synchronize() -> None:
    if torch.cuda.is_available():
        torch.cuda.synchronize()


def synthetic_scenes(count: int, frames: int, grid: tuple[int, int], layers_per_scene: int, device, dtype, seed: int,
                     seconds: list):
    """VGGT-shaped scenes: ``(layout, dino_features, layers)``, q/k/v drawn per layer so one layer is alive at a
    time. q and k get a shared low-rank component so that attention is not uniform. ``seconds`` receives the wall
    time of each scene (generation included, it is small next to the search)."""
    layout = TokenLayout(frames, grid, special_before=VGGT_SPECIAL)
    n = layout.num_tokens
    for scene in range(count):
        gen = torch.Generator(device=device).manual_seed(seed + scene)
        dino = torch.randn(1, frames, layout.num_patches, DINO_DIM, generator=gen, device=device, dtype=dtype)

        def layers():
            start = time.perf_counter()
            for _ in range(layers_per_scene):
                shared = torch.randn(1, VGGT_HEADS, 1, VGGT_HEAD_DIM, generator=gen, device=device, dtype=dtype)
                q = torch.randn(1, VGGT_HEADS, n, VGGT_HEAD_DIM, generator=gen, device=device, dtype=dtype) + shared
                k = torch.randn(1, VGGT_HEADS, n, VGGT_HEAD_DIM, generator=gen, device=device, dtype=dtype) + shared
                v = torch.randn(1, VGGT_HEADS, n, VGGT_HEAD_DIM, generator=gen, device=device, dtype=dtype)
                yield q, k, v
            synchronize()
            seconds.append(time.perf_counter() - start)

        yield layout, dino, layers()


def run_synthetic(args, device) -> dict:
    def profile(scenes: int, layers: int, seconds: list):
        return profile_qkv(synthetic_scenes(scenes, args.frames, tuple(args.grid), layers, device, args.dtype,
                                            args.seed, seconds),
                           layers, VGGT_HEADS, VGGT_HEAD_DIM, sparsity=args.sparsity, adapter="vggt", model="vggt",
                           description=f"{scenes} synthetic VGGT-shaped scenes", backend=args.backend,
                           time_candidates=args.time_candidates, budget=budget, latency=latency,
                           progress=True, measure_time=args.measure_time)

    budget, latency = search_budget(args.budget, device, backend=args.backend)  # one for warm-up and search

    # Warm-up: one layer at the full size compiles and autotunes the Triton kernels (per process, once).
    start = time.perf_counter()
    profile(1, 1, [])
    synchronize()
    warmup = time.perf_counter() - start
    seconds: list[float] = []
    start = time.perf_counter()
    result = profile(args.scenes, args.layers, seconds)
    synchronize()
    return {"profile": result, "warmup_s": warmup, "total_s": time.perf_counter() - start, "scene_s": seconds}


def run_model(args, device) -> dict:
    from saf3r_adapters.profiling.calibration import load_calibration
    from saf3r_adapters.core.registry import get_registry

    adapter = get_registry().adapter_for_model_name(args.model)
    model = adapter.tiny().to(device) if args.tiny else adapter.build(args.model, args.weights, device)
    if args.calib:
        scenes = list(load_calibration(adapter, model, args.calib, args.frames, args.resolution))
    else:
        height, width = args.image_hw
        scenes = [adapter.example_inputs(model, args.frames, (height, width)) for _ in range(args.scenes)]
    dense_s = []
    with torch.no_grad(), torch.autocast(device.type, dtype=torch.bfloat16, enabled=device.type == "cuda"):
        # Kept on the host (10 scenes of 128 frames: 4 GB), moved one at a time. The plain forward of the first
        # --dense-scenes scenes (all the same size; the first one warms up) is what a scene's profiling is read against.
        for i, scene in enumerate(scenes[:args.dense_scenes]):
            _, args_on, kwargs_on = scene_call(scene, i, device)
            synchronize()
            start = time.perf_counter()
            model(*args_on, **kwargs_on)
            synchronize()
            dense_s.append(time.perf_counter() - start)
            del args_on, kwargs_on
    start = time.perf_counter()
    profile = profile_model(model, scenes, sparsity=args.sparsity, adapter=adapter, progress=True,
                            backend=args.backend, autocast_dtype=torch.bfloat16 if device.type == "cuda" else None,
                            time_candidates=args.time_candidates, budget=args.budget,
                            measure_time=args.measure_time)
    synchronize()
    total = time.perf_counter() - start
    # The total includes compiling and autotuning the Triton kernels on their first call.
    return {"profile": profile, "total_s": total, "scene_s_mean": total / len(scenes), "dense_forward_s": dense_s}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder for profile_bench.json and the profile")
    parser.add_argument("--synthetic", action="store_true", help="VGGT-shaped random q/k/v (default without --model)")
    parser.add_argument("--model", help="a model name of an installed adapter, e.g. vggt")
    parser.add_argument("--weights", default="random")
    parser.add_argument("--calib", nargs="+", help="calibration folders (model mode; default: random images)")
    parser.add_argument("--scenes", type=int, default=10)
    parser.add_argument("--frames", type=int, default=128)
    parser.add_argument("--grid", type=int, nargs=2, default=[37, 37], help="synthetic patch grid")
    parser.add_argument("--layers", type=int, default=VGGT_LAYERS, help="synthetic global layers (fewer: a quick look)")
    parser.add_argument("--image-hw", type=int, nargs=2, default=[518, 518], help="random images (model mode)")
    parser.add_argument("--resolution", type=int, default=None, help="preprocessing size for --calib")
    parser.add_argument("--sparsity", type=float, default=0.85)
    parser.add_argument("--budget", default="auto", choices=["auto", "flops", "time"],
                        help="the profiler's budget (time: the card's latency table, measured first if none; "
                             "auto, the default: time on CUDA, flops elsewhere)")
    parser.add_argument("--backend", default="auto", choices=["auto", "fast", "reference"])
    parser.add_argument("--no-time-candidates", dest="time_candidates", action="store_false",
                        help="do not synchronize around each candidate to time it")
    parser.add_argument("--no-measure-time", dest="measure_time", action="store_false",
                        help="do not time the chosen profile's global attention against the baseline's afterwards")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--dense-scenes", type=int, default=2,
                        help="model mode: time the plain dense forward on this many scenes first (default 2)")
    parser.add_argument("--device", default="cuda", help="cuda, or cpu: a smoke test of this script")
    parser.add_argument("--tiny", action="store_true", help="model mode: the adapter's tiny random model")
    args = parser.parse_args(argv)
    device = torch.device(args.device)
    if device.type == "cuda" and not torch.cuda.is_available():
        raise SystemExit("profile_bench needs a CUDA GPU (--device cpu with a small --grid / --tiny: a smoke test)")
    cuda = device.type == "cuda"
    args.dtype = torch.bfloat16 if cuda else torch.float32
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if cuda:
        torch.cuda.reset_peak_memory_stats()
    result = run_model(args, device) if args.model and not args.synthetic else run_synthetic(args, device)
    profile = result.pop("profile")
    profile.save(out / "profile_bench_profile.yaml")
    search = profile.search
    report = {
        "mode": "model" if args.model and not args.synthetic else "synthetic",
        "model": args.model or "vggt-shaped", "scenes": search["calibration"]["num_scenes"],
        "frames": args.frames, "tokens": layout_from_dict(search["layout"]).num_tokens,
        "sparsity_target": args.sparsity, "sparsity": search["sparsity"], "baseline": search["baseline"],
        "budget": search["budget"],
        "num_candidates": len(search["candidates"]), **result,
        "candidate_s": search.get("candidate_seconds"), "cost": search["cost"],
        # Per scene and in all, with the latency table's estimate of a layer-scene beside them (where one is found).
        "timing": search["timing"],
        "peak_memory_gib": torch.cuda.max_memory_allocated() / 2 ** 30 if cuda else None,
        "device": torch.cuda.get_device_name(0) if cuda else "cpu", "torch": torch.__version__,
        "python": platform.python_version(),
        "kinds": dict(profile.counts()),
    }
    (out / "profile_bench.json").write_text(json.dumps(report, indent=2))
    print(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
