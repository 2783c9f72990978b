"""The per-input DINO Top-K index kernel (``triton_dino.per_frame_topk_rows``, ``source="qk"``: one head's q and k,
D = 64) at each model's token layout, timed against the same function of other implementations.

``--compare NAME=FILE`` loads FILE as a module (e.g. an earlier commit's ``saf3r_kernels/triton_dino.py``, from
``git show COMMIT:saf3r_kernels/triton_dino.py > FILE``) and times its ``per_frame_topk_rows`` on the same inputs;
the JSON records each one's first call (its compile, where the cache is empty), the median of ``--repeats`` timed
calls (CUDA events) and the share of its index entries that differ from saf3r's.

    python benchmarks/index_bench.py --out index.json --frames 500 --upstream-path .upstream --compare base=/tmp/base.py

Each model's layout is its adapter's ``reference_layout`` (the e2e benchmark's input size; ``--upstream-path`` as
there, for the upstream packages it builds on the meta device). ``--device cpu`` (under ``TRITON_INTERPRET=1``,
fp32, a few frames) is a smoke test of this script.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import statistics
import sys
import time
from pathlib import Path

import torch

from bench_env import card
from saf3r_kernels import triton_dino

MODELS = ("vggt", "pi3", "da3-giant")
TOPK = 4  # the original profiles' DINO heads


def load(spec: str):
    name, _, path = spec.partition("=")
    if not path:
        raise ValueError(f"--compare wants NAME=FILE, got {spec!r}")
    module_spec = importlib.util.spec_from_file_location(f"index_bench_{name}", path)
    module = importlib.util.module_from_spec(module_spec)
    module_spec.loader.exec_module(module)
    return name, module.per_frame_topk_rows


def time_calls(fn, repeats: int, device: torch.device) -> tuple[float, list[float], torch.Tensor]:
    """(first call's seconds, the timed calls' seconds, the output)."""
    start = time.perf_counter()
    out = fn()
    if device.type == "cuda":
        torch.cuda.synchronize()
    first = time.perf_counter() - start
    times = []
    for _ in range(repeats):
        if device.type == "cuda":
            begin, end = torch.cuda.Event(enable_timing=True), torch.cuda.Event(enable_timing=True)
            begin.record()
            out = fn()
            end.record()
            torch.cuda.synchronize()
            times.append(begin.elapsed_time(end) / 1e3)
        else:
            start = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - start)
    return first, times, out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--models", nargs="+", default=list(MODELS))
    parser.add_argument("--frames", type=int, default=500)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--compare", nargs="*", default=[], metavar="NAME=FILE")
    parser.add_argument("--device", type=torch.device, default=torch.device("cuda"))
    parser.add_argument("--upstream-path", nargs="*", default=[], metavar="DIR")
    args = parser.parse_args(argv)
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.core.registry import get_registry

    registry = get_registry()
    try:
        others = [load(spec) for spec in args.compare]
        layouts = {model: registry.adapter_for_model_name(model).reference_layout(model, args.frames)
                   for model in args.models}
    except (ValueError, OSError, Saf3rError) as exc:
        parser.error(str(exc))  # one line, exit status 2
    dtype = torch.bfloat16 if args.device.type == "cuda" else torch.float32  # interpreter: no bf16 tl.dot
    record = {"argv": sys.argv[1:], **card(args.device), "torch": torch.__version__, "frames": args.frames,
              "topk": TOPK, "dtype": str(dtype), "models": {}}
    for model, layout in layouts.items():
        frame_len, skip, patches = layout.tokens_per_frame, layout.special_before, layout.num_patches
        gen = torch.Generator(device=args.device).manual_seed(0)
        shape = (1, 16, layout.num_tokens, 64)  # [B, H, N, D]: head 0's q and k, as the kernels read them
        q = torch.randn(shape, generator=gen, device=args.device, dtype=dtype)
        k = torch.randn(shape, generator=gen, device=args.device, dtype=dtype)
        entries = args.frames * TOPK
        runs, saf3r_index = {}, None
        for name, fn in [("saf3r", triton_dino.per_frame_topk_rows), *others]:
            first, times, out = time_calls(
                lambda fn=fn: fn(q[:, 0], args.frames, patches, frame_len, skip, TOPK, keys=k[:, 0]),
                args.repeats, args.device)
            index = out[..., :entries]  # the rows' padding past S·K is not written
            saf3r_index = index if saf3r_index is None else saf3r_index
            runs[name] = {"first_s": first, "times_s": times, "median_s": statistics.median(times),
                          "differs_from_saf3r": (index != saf3r_index).float().mean().item()}
            print(f"[{model}] {name}: first {first:.3f} s, median {runs[name]['median_s']:.4f} s, "
                  f"differs from saf3r's {runs[name]['differs_from_saf3r']:.2e}", flush=True)
        record["models"][model] = {"tokens_per_frame": frame_len, "special_before": skip, "patches": patches,
                                   "tokens": layout.num_tokens, "runs": runs}
        del q, k, out, index, saf3r_index
        if args.device.type == "cuda":
            torch.cuda.empty_cache()
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(record, indent=1))  # after every model: a cut-off run keeps what it did
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
