"""Where a forward's peak memory is: the tensors alive at the moment of ``torch.cuda.max_memory_allocated``.

Per configuration (``dense``; ``saf3r``, the shipped patch; ``lean``, ``patch(..., lean_attention=True)``) one
forward of a random-init full-size model on ``--frames`` random images, fp32 weights under bf16 autocast, on the
model's lean path as the e2e benchmark runs it, under the CUDA allocator's history recorder (Python stacks). The
trace is replayed to find the peak, and the allocations alive then (made during the forward) are grouped by the
innermost frame of saf3r or upstream code that made them. Usage, from the repo root on the GPU::

    python benchmarks/memory_peak.py --out $OUT/memory_peak.json --model vggt --frames 200 --upstream-path .upstream
"""
from __future__ import annotations

import argparse
import gc
import json
import sys
from contextlib import nullcontext
from pathlib import Path

OWN_CODE = ("saf3r_adapters", "saf3r_kernels", "adapters/", "/vggt/", "/pi3/", "depth_anything_3", "mapanything")


def site_of(frames: list[dict], depth: int = 4) -> list[str]:
    """The innermost ``depth`` frames of saf3r or upstream code (innermost first), as ``file:line name``."""
    sites = []
    for frame in frames:
        name = frame.get("filename", "")
        if any(part in name for part in OWN_CODE) and "memory_peak" not in name:
            sites.append(f"{'/'.join(Path(name).parts[-2:])}:{frame.get('line')} {frame.get('name')}")
            if len(sites) == depth:
                break
    return sites or ["(no saf3r or upstream frame)"]


def replay(trace: list[dict]) -> tuple[int, int, dict]:
    """``(peak bytes above the start, index of the event that reached it, {addr: event} alive then)``."""
    live, current, peak, peak_at = {}, 0, 0, -1
    frees = {"free_completed"} if any(e["action"] == "free_completed" for e in trace) else {"free_requested"}
    for i, event in enumerate(trace):
        if event["action"] == "alloc":
            live[event["addr"]] = event
            current += event["size"]
            if current > peak:
                peak, peak_at = current, i
        elif event["action"] in frees and event["addr"] in live:
            current -= live.pop(event["addr"])["size"]
    alive: dict = {}
    for event in trace[:peak_at + 1]:
        if event["action"] == "alloc":
            alive[event["addr"]] = event
        elif event["action"] in frees:
            alive.pop(event["addr"], None)
    return peak, peak_at, alive


def measure(model, inputs, kwargs, handle_factory) -> dict:
    import torch

    gc.collect()
    torch.cuda.empty_cache()
    torch.cuda.reset_peak_memory_stats()
    base = torch.cuda.memory_allocated()
    with handle_factory():
        torch.cuda.memory._record_memory_history(enabled="all", context="alloc", stacks="python",
                                                 max_entries=2_000_000)
        try:
            with torch.inference_mode(), torch.autocast("cuda", dtype=torch.bfloat16):
                output = model(*inputs, **kwargs)
            torch.cuda.synchronize()
            snapshot = torch.cuda.memory._snapshot()
        finally:
            torch.cuda.memory._record_memory_history(enabled=None)
        del output
    trace = snapshot["device_traces"][torch.cuda.current_device()]
    peak, peak_at, alive = replay(trace)
    groups: dict[str, dict] = {}
    for event in alive.values():
        key = " <- ".join(site_of(event.get("frames", [])))
        group = groups.setdefault(key, {"bytes": 0, "count": 0})
        group["bytes"] += event["size"]
        group["count"] += 1
    top = sorted(groups.items(), key=lambda kv: -kv[1]["bytes"])[:20]
    return {"base_bytes": base, "peak_memory_bytes": torch.cuda.max_memory_allocated(),
            "replayed_peak_above_base_bytes": peak, "events": len(trace),
            "peak_event": site_of(trace[peak_at].get("frames", []), depth=8) if peak_at >= 0 else None,
            "alive_at_peak": [{"site": k, **v} for k, v in top]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--model", default="vggt")
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--configs", nargs="+", default=["dense", "saf3r", "lean"], choices=["dense", "saf3r", "lean"])
    parser.add_argument("--profile", default=".upstream/seed-profiles/{model}.json")
    parser.add_argument("--upstream-path", nargs="*", default=[])
    args = parser.parse_args(argv)
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    import torch

    import saf3r_adapters as saf3r
    from saf3r_adapters.running.inference import resolve_profile

    device = torch.device("cuda")
    adapter = saf3r.get_registry().adapter_for_model_name(args.model)
    torch.manual_seed(0)
    model = adapter.build(args.model, "random", device=device).eval()
    adapter.lean_path(model, torch.bfloat16)
    profile = resolve_profile(args.profile.format(model=args.model), model, adapter)
    torch.manual_seed(args.frames)
    with torch.device(device):
        inputs, kwargs = adapter.example_inputs(model, args.frames, adapter.reference_image_hw[args.model])
    factories = {"dense": nullcontext,
                 "saf3r": lambda: saf3r.patch(model, profile, adapter=adapter),
                 "lean": lambda: saf3r.patch(model, profile, adapter=adapter, lean_attention=True)}
    result = {"model": args.model, "frames": args.frames, "card": torch.cuda.get_device_name(device),
              "torch": torch.__version__, "configs": {}}
    for label in args.configs:
        result["configs"][label] = record = measure(model, inputs, kwargs, factories[label])
        print(f"[{label}] peak {record['peak_memory_bytes'] / 2**30:.2f} GiB; at the peak: {record['peak_event'][:3]}",
              flush=True)
        for group in record["alive_at_peak"][:8]:
            print(f"    {group['bytes'] / 2**30:7.3f} GiB x{group['count']:<4} {group['site']}", flush=True)
        args.out.write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
