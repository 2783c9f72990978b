"""Where one forward's device time goes, by kernel: the table that says which lever is worth building next.

Per model and configuration (``dense``, ``saf3r`` with the original profile), one warm-up forward, then one forward
under ``torch.profiler`` (device activity): every kernel's self device time, summed by kernel name (the top
``--top``) and by category (:data:`CATEGORIES`: saf3r's DINO kernels, its fused q/k preparation, other Triton,
attention, convolution, GEMM, normalization, index/gather, reduction/sort, copy, elementwise, other), with the
forward's wall time beside it.
Random-init full-size models, fp32 weights under bf16 autocast, on the lean path as the e2e benchmark runs them.
Usage, from the repo root on the GPU machine::

    python benchmarks/kernel_table.py --out $OUT/kernels.json --models vggt da3-giant --frames 200 --upstream-path .upstream

CPU smoke test (tiny VGGT; CPU operators in place of kernels)::

    python benchmarks/kernel_table.py --out /tmp/kernels.json --models vggt --frames 2 --device cpu --tiny
"""
from __future__ import annotations

import argparse
import json
import re
import sys
import time
from contextlib import nullcontext
from pathlib import Path

CATEGORIES = (  # first match wins; matched against the lower-cased kernel (or CPU operator) name
    ("saf3r dino (Triton)", r"_query_attention_kernel|_tile_attention_kernel|_per_frame_topk_kernel"),
    ("saf3r q/k prep (Triton)", r"_norm_rope_kernel"),
    ("compiled (Triton)", r"triton"),
    ("attention", r"flash|fmha|sdpa|attention"),
    ("convolution", r"conv|fprop|dgrad|wgrad"),
    ("gemm", r"gemm|xmma|cutlass|cublas|sm90_|sm80_|matmul|addmm|\bmm\b|bmm"),
    ("normalization", r"layer_norm|layernorm|rms_norm|group_norm|batch_norm"),
    ("index/gather", r"index|gather|scatter|embedding|take"),
    ("reduction/sort", r"reduce|sort|topk|radix|cub::|argmax|max|sum|mean|softmax"),
    ("copy", r"copy|cat|memcpy|memset|fill|transpose|permute|contiguous"),
    ("elementwise", r"elementwise|vectorized|unrolled|pointwise|mul|add|sub|div|neg|exp|cos|sin|gelu|silu|relu"),
)


def category(name: str) -> str:
    low = name.lower()
    return next((label for label, pattern in CATEGORIES if re.search(pattern, low)), "other")


def kernel_rows(prof, device_kind: str) -> list[dict]:
    """``[{name, category, count, self_s}]`` of the profiled events: device kernels on CUDA, CPU operators on the
    CPU (where no kernel exists), longest first."""
    rows = {}
    for event in prof.events():
        if device_kind == "cuda":
            if getattr(event, "device_type", None) is None or str(event.device_type).split(".")[-1] != "CUDA":
                continue
            seconds = event.self_device_time_total / 1e6
        else:
            seconds = event.self_cpu_time_total / 1e6
        row = rows.setdefault(event.name, {"name": event.name, "category": category(event.name), "count": 0,
                                           "self_s": 0.0})
        row["count"] += 1
        row["self_s"] += seconds
    return sorted(rows.values(), key=lambda r: -r["self_s"])


def profile_config(model, adapter, profile, inputs, kwargs, device, top: int) -> dict:
    import torch
    from torch.profiler import ProfilerActivity
    from torch.profiler import profile as torch_profile

    import saf3r_adapters as saf3r

    cuda = device.type == "cuda"
    autocast = torch.autocast(device.type, dtype=torch.bfloat16) if cuda else nullcontext()
    # CPU activity too on CUDA: the kernels are recorded under the operators that launch them (only kernels are summed)
    activities = [ProfilerActivity.CPU, ProfilerActivity.CUDA] if cuda else [ProfilerActivity.CPU]
    handle = saf3r.patch(model, profile, adapter=adapter) if profile is not None else nullcontext()
    with handle, torch.inference_mode(), autocast:
        model(*inputs, **kwargs)  # warm-up at the same S: compiles and plans what the first call does
        if cuda:
            torch.cuda.synchronize()
        started = time.perf_counter()
        with torch_profile(activities=activities) as prof:
            model(*inputs, **kwargs)
            if cuda:
                torch.cuda.synchronize()
        wall = time.perf_counter() - started
    rows = kernel_rows(prof, device.type)
    by_category: dict[str, float] = {}
    for row in rows:
        by_category[row["category"]] = by_category.get(row["category"], 0.0) + row["self_s"]
    return {"wall_s": wall, "kernel_s": sum(r["self_s"] for r in rows), "kernels": len(rows),
            "launches": sum(r["count"] for r in rows),
            "by_category_s": dict(sorted(by_category.items(), key=lambda kv: -kv[1])), "top": rows[:top]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="JSON file to write")
    parser.add_argument("--models", nargs="+", default=["vggt"])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--configs", nargs="+", default=["dense", "saf3r"], choices=["dense", "saf3r"])
    parser.add_argument("--profile", default=".upstream/seed-profiles/{model}.json",
                        help="the saf3r configuration's profile ({model} is replaced by the model name)")
    parser.add_argument("--top", type=int, default=40, help="kernels listed per configuration")
    parser.add_argument("--upstream-path", nargs="*", default=[])
    parser.add_argument("--device", default="cuda", help="cuda, or cpu with --tiny: a smoke test of this script")
    parser.add_argument("--tiny", action="store_true", help="the adapters' tiny random models (CPU tests)")
    args = parser.parse_args(argv)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    import torch

    from bench_env import random_model  # benchmarks/ is on sys.path: these run as scripts
    from saf3r_adapters.running.inference import resolve_profile

    device = torch.device(args.device)
    if device.type == "cuda" and not torch.cuda.is_available():
        raise SystemExit("kernel_table needs a CUDA GPU (--device cpu --tiny: a smoke test)")
    results = {"argv": sys.argv[1:], "frames": args.frames, "torch": torch.__version__,
               "card": torch.cuda.get_device_name(device) if device.type == "cuda" else "cpu", "models": {}}
    for name in args.models:
        adapter, model, image_hw = random_model(name, device, args.tiny)
        adapter.lean_path(model, torch.bfloat16)  # where the model has one, as the e2e benchmark runs it
        with torch.device(device):
            inputs, kwargs = adapter.example_inputs(model, args.frames, image_hw)
        entry = results["models"][name] = {}
        for config in args.configs:
            profile = (resolve_profile(args.profile.format(model=name), model, adapter) if config == "saf3r"
                       else None)
            entry[config] = profile_config(model, adapter, profile, inputs, kwargs, device, args.top)
            summary = ", ".join(f"{k} {v:.2f} s" for k, v in entry[config]["by_category_s"].items())
            print(f"[{name}] S={args.frames} {config}: wall {entry[config]['wall_s']:.2f} s; {summary}", flush=True)
            args.out.write_text(json.dumps(results, indent=1))
        del model, inputs, kwargs
        if device.type == "cuda":
            torch.cuda.empty_cache()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
