"""Compile every Triton launch of saf3r's GPU paths for sm_90 (H100, H200) on a machine without a GPU.

The launches are made on CPU tensors of VGGT's layout at 518×392 (28 × 37 patches, 5 special tokens a frame, 16
heads of 64, bf16; ``--grid``, ``--special-before`` for another), at each frame count given, through the functions
the GPU path calls (``fast.dino_local_index``, ``fast.dino_topk`` in token mode under each schedule and in block
mode, ``triton_qk.norm_rope``), with Triton's launch replaced by a recorder. Triton's own binder gives each launch
its specialization (argument types, divisibility by 16, constexprs): what its kernel cache is keyed on. Per distinct
specialization the script writes the frame counts that made it, the time Triton's compiler and ptxas take here (this
machine's CPU, not the device's), the shared memory the kernel needs against the card's limit, its registers and
stack (spills) per thread, and the blocks an SM holds at once by those. One specialization per launch at every frame
count means that a new S compiles nothing (issue 9 item 2). The launches are also made on the first 1, 3 and 16
heads (``--heads``): a patch hands a kernel runs of 1 to 16 heads, as many as its head chunk holds, and the chunk
shrinks as S grows, so a specialization by the run's width is one by S too. And every integer argument that grows
with S is bound again at the value it would have at :data:`MAX_FRAMES` frames (growing at most as S², as the
index's batch stride S·P·R does): where that passes 2**31, Triton types it int64 instead of int32, i.e. compiles
again (DA3-Giant's v batch stride N·3·H·D did at 500 frames, run 17), unless its parameter is annotated
``tl.int64``. Usage::

    python benchmarks/kernel_compile.py --out compile.json --frames 2 3 4 16 17
    python benchmarks/kernel_compile.py --out compile_da3.json --grid 27 36 --special-before 1   # DA3-Giant

Exits 1 if a launch's specialization depends on S or the heads of its run, or a kernel does not compile or does
not fit the card.
"""
from __future__ import annotations

import argparse
import functools
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from collections import Counter
from contextlib import contextmanager
from pathlib import Path

if os.environ.get("TRITON_INTERPRET") == "1":  # the interpreter has no compiler, and triton.jit reads it at import
    print("kernel_compile.py: unset TRITON_INTERPRET (this compiles for the GPU; nothing runs)", file=sys.stderr)
    sys.exit(2)

import torch  # noqa: E402
import triton  # noqa: E402
import triton.backends.nvidia as nvidia_backend  # noqa: E402
import triton.runtime.jit as triton_jit  # noqa: E402
from triton.backends.compiler import GPUTarget  # noqa: E402
from triton.compiler import ASTSource, make_backend  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from saf3r_adapters.profiling.latency import CUDA_LAYOUT, CUDA_SHAPE, DINO_FEATURE_DIM  # noqa: E402
from saf3r_kernels import DinoTopK, KernelContext, TokenLayout, fast, triton_8bit, triton_qk  # noqa: E402

sys.path.insert(0, str(ROOT / "benchmarks"))
import attention_8bit_bench  # noqa: E402  (the kept-key inputs of the 8-bit paths)

HOPPER = GPUTarget("cuda", 90, 32)
SHARED_MEMORY_LIMIT = 232_448
"""Bytes of shared memory one block may use on an H100 or H200 (227 KiB, with the opt-in the launcher makes)."""
SM_REGISTERS, SM_WARPS, SM_BLOCKS, SM_SHARED, BLOCK_SHARED_RESERVED = 65_536, 64, 32, 233_472, 1_024
"""What one Hopper SM holds (registers, warps, blocks, shared memory bytes; the driver reserves 1 KiB a block)."""
GRID, SPECIAL = CUDA_LAYOUT.grid, CUDA_LAYOUT.special_before
"""VGGT's layout at 518×392, the latency table's (the default of ``--grid`` and ``--special-before``)."""
(HEADS, HEAD_DIM), DINO_DIM = CUDA_SHAPE, DINO_FEATURE_DIM
HEAD_RUNS = (1, 3, HEADS)
"""Heads of the runs the launches are made on (``--heads``): Triton's three classes of an integer (1, a multiple of
16, another)."""
MAX_FRAMES = 2048
"""The frame count up to which an argument's type must not change (:func:`int32_overflows`)."""

DINO_SPECS = {
    "token_qk_k4": DinoTopK(topk=4, source="qk"),  # what the original profiles run
    "token_dino_k4": DinoTopK(topk=4, source="dino"),
    "token_dino_k16": DinoTopK(topk=16, source="dino"),  # the largest K the fused index kernel takes
    "token_qk_k4_no_special": DinoTopK(topk=4, source="qk", keep_special=False),
    "block16": DinoTopK(topk=4, source="qk", mode="block", block=16),  # union schedule
    "block64": DinoTopK(topk=4, source="qk", mode="block", block=64),  # union lists (tile_attention), 64 rows
    "block32": DinoTopK(topk=4, source="qk", mode="block", block=32),  # union lists, 32 rows
}


@functools.lru_cache(maxsize=None)
def binder_of(fn, backend):
    """Triton's binder of kernel ``fn`` for ``backend`` (arguments → bound params, specialization, options), made
    once: the recorder and :func:`int32_overflows` bind thousands of launches of a handful of kernels."""
    return triton_jit.create_function_from_signature(fn.signature, fn.params, backend)


@contextmanager
def recorded_launches(backend):
    """Replace Triton's launch by a recorder: ``(kernel, its launch options, bound args, specialization, options)``
    per launch, from Triton's own binder for ``backend``; nothing is compiled or run."""
    launches, run = [], triton_jit.JITFunction.run

    def record(self, *args, grid, warmup, **kwargs):
        launches.append((self, kwargs, *binder_of(self, backend)(*args, **kwargs)))

    triton_jit.JITFunction.run = record
    try:
        yield launches
    finally:
        triton_jit.JITFunction.run = run


def qkv(layout: TokenLayout, heads: int = HEADS, seed: int = 0):
    """q and k as the q/k preparation returns them (contiguous ``[B, H, N, D]``), v a view of the fused ``qkv``
    projection's output (``[B, N, 3, H, D]`` permuted), as upstream's attention hands them on; each as the run of
    its first ``heads`` heads that a patch hands a kernel (a view)."""
    q, k, v = _full_qkv(layout.num_tokens, seed)
    return q[:, :heads], k[:, :heads], v[:, :heads]


@functools.lru_cache(maxsize=1)
def _full_qkv(num_tokens: int, seed: int):
    # One draw per token count: the launches of every path and run width at one S share it (drawing it per launch
    # took most of the recording time).
    gen = torch.Generator().manual_seed(seed)
    fused = torch.randn(1, num_tokens, 3, HEADS, HEAD_DIM, generator=gen).to(torch.bfloat16).permute(2, 0, 3, 1, 4)
    return fused[0].contiguous(), fused[1].contiguous(), fused[2]


def launch_dino(spec: DinoTopK, layout: TokenLayout, schedule: str, heads: int = HEADS) -> None:
    q, k, v = qkv(layout, heads)
    features = torch.randn(1, layout.num_frames, layout.num_patches, DINO_DIM).to(torch.bfloat16)
    ctx = KernelContext(layout, dino_features=features)
    index = fast.dino_local_index(spec, q, k, ctx)
    # The recorder runs no kernel, so the index is garbage: block mode's union lists (built in PyTorch) need ids.
    index.random_(0, layout.num_patches)
    before = os.environ.get("SAF3R_DINO_SCHEDULE")
    os.environ["SAF3R_DINO_SCHEDULE"] = schedule  # what fast.token_schedule reads
    try:
        fast.dino_topk(spec, q, k, v, ctx)
    finally:
        if before is None:
            del os.environ["SAF3R_DINO_SCHEDULE"]
        else:
            os.environ["SAF3R_DINO_SCHEDULE"] = before


def launch_qk_prep(layout: TokenLayout, tables: torch.dtype | None, heads: int = HEADS) -> None:
    """``norm_rope`` as :func:`kit.attention.fused_qk_prep` calls it: LayerNorm with weight and bias, upstream's
    RoPE tables in ``tables`` (fp32 under CUDA's autocast; π³'s in bf16), or no RoPE (None)."""
    q, _, _ = qkv(layout, heads)
    norm = (torch.ones(HEAD_DIM), torch.zeros(HEAD_DIM), 1e-6)
    rope = None
    if tables is not None:
        side = max(layout.grid) + 1
        cos, sin = torch.randn(side, HEAD_DIM // 2).to(tables), torch.randn(side, HEAD_DIM // 2).to(tables)
        rope = (cos, sin, torch.randint(0, side, (1, layout.num_tokens, 2)))
    triton_qk.norm_rope(q, torch.bfloat16, norm, rope)


EIGHT_BIT_CASES = {"stride": "stride4", "gathered": "qprobe_every6", "frames": "own_frame"}
"""Path label → the ``attention_8bit_bench`` case whose kept keys it hands over: a stride-4 key view, gathered keys
(as q-probe Top-K), each frame over its own tokens."""


def launch_8bit(layout: TokenLayout, keys: str, heads: int = HEADS) -> None:
    """8-bit attention (``SAF3R_SPARSE_SDPA=8bit``) on the inputs :func:`fast.shared_keys` and :func:`fast.own_frame`
    hand over, built as the 8-bit benchmark builds them (:data:`EIGHT_BIT_CASES`)."""
    triton_8bit.attention(*attention_8bit_bench.case_inputs(EIGHT_BIT_CASES[keys], *qkv(layout, heads), layout))


def launches_at(num_frames: int, grid: tuple[int, int] = GRID, special_before: int = SPECIAL, heads: int = HEADS):
    """``(label, what makes the launches)`` of every GPU path at ``num_frames`` frames of ``grid`` patches, on runs
    of ``heads`` heads."""
    layout = TokenLayout(num_frames=num_frames, grid=grid, special_before=special_before)
    for name, spec in DINO_SPECS.items():
        schedules = fast.TOKEN_SCHEDULES if spec.mode == "token" else fast.TOKEN_SCHEDULES[:1]
        for schedule in schedules:
            label = f"dino/{name}" + (f"/{schedule}" if spec.mode == "token" else "")
            yield label, lambda spec=spec, schedule=schedule: launch_dino(spec, layout, schedule, heads)
    for label, tables in (("qk_prep/fp32_tables", torch.float32), ("qk_prep/bf16_tables", torch.bfloat16),
                          ("qk_prep/no_rope", None)):
        yield label, lambda tables=tables: launch_qk_prep(layout, tables, heads)
    for keys in EIGHT_BIT_CASES:
        yield f"sparse_sdpa_8bit/{keys}", lambda keys=keys: launch_8bit(layout, keys, heads)


def specializations(frames: list[int], backend, grid: tuple[int, int] = GRID, special_before: int = SPECIAL,
                    head_runs: tuple[int, ...] = (HEADS,)) -> tuple[dict, list[str]]:
    """``({(kernel, specialization, options): {"labels", "frames", "heads", "launch"}}, overflow lines)`` over
    every path, frame count and run width; the lines are :func:`int32_overflows`' for each path's launches at the
    largest frame count."""
    found: dict = {}
    earlier: dict = {}  # (label, heads, launch ordinal) -> the launch's integer arguments at the smaller frame counts
    overflows: set[str] = set()
    frames = sorted(frames)
    for s in frames:
        for heads in head_runs:
            for label, make in launches_at(s, grid, special_before, heads):
                with recorded_launches(backend) as launches:
                    make()
                for ordinal, launch in enumerate(launches):
                    fn, kwargs, bound, spec, options = launch
                    key = (fn.__name__, str(spec), str(options))
                    entry = found.setdefault(key, {"labels": set(), "frames": set(), "heads": set(),
                                                   "launch": launch})
                    entry["labels"].add(label)
                    entry["frames"].add(s)
                    entry["heads"].add(heads)
                    seen = earlier.setdefault((label, heads, ordinal), [])
                    if s == frames[-1]:  # checked here: keeping every launch's tensors would hold gigabytes
                        overflows.update(int32_overflows(label, launch, s, seen, backend))
                    seen.append({name: value for name, value in bound.items() if type(value) is int})
    return found, sorted(overflows)


def int32_overflows(label: str, launch: tuple, frames: int, earlier: list[dict], backend,
                    max_frames: int = MAX_FRAMES) -> list[str]:
    """One line per integer argument of ``launch`` (one path's launch at ``frames`` frames) whose type would change
    before ``max_frames`` frames.

    ``earlier``: the same launch's integer arguments at smaller frame counts. An argument whose value differs from
    one of them grows with S; taken to grow at most as S², at ``max_frames`` it is at most its value times
    ``(max_frames / frames)²``. Where that reaches 2**31, the launch is bound again with the argument at 2**31 or
    more (its residue mod 16 kept, so that only the type can change): a changed specialization means a recompile at
    some S below ``max_frames``."""
    fn, kwargs, bound, spec, _ = launch
    constexprs = {param.name for param in fn.params if param.is_constexpr}
    grows = [name for name, value in bound.items() if name not in constexprs and type(value) is int
             and any(ints.get(name) != value for ints in earlier)
             and value * (max_frames / frames) ** 2 >= 2 ** 31]
    if not grows:
        return []
    binder = binder_of(fn, backend)
    lines = []
    for name in grows:
        grown = bound[name] + (2 ** 31 // 16 + 1) * 16
        if str(binder(**{**kwargs, **bound, name: grown})[1]) != str(spec):
            lines.append(f"{fn.__name__} ({label}): {name} passes 2**31 before {max_frames} frames, and its type "
                         f"changes with it: a new S compiles again (annotate it tl.int64)")
    return lines


def frame_dependent(rows: list[dict], frames: list[int], head_runs: tuple[int, ...] = ()) -> list[str]:
    """One line per specialization made at only some of ``frames`` or of the run widths ``head_runs`` (``rows``:
    one per specialization, with its ``kernel``, ``paths``, ``frames`` and, with ``head_runs``, ``heads``): a
    kernel that one of those paths compiles again at a new S."""
    lines = [f"{row['kernel']} ({', '.join(row['paths'])}): specialized this way at frames {row['frames']} only, of "
             f"{frames}: a new S compiles again" for row in rows if row["frames"] != frames]
    if head_runs:
        lines += [f"{row['kernel']} ({', '.join(row['paths'])}): specialized this way on runs of {row['heads']} "
                  f"heads only, of {list(head_runs)}: the head chunk shrinks as S grows, so a new S compiles again"
                  for row in rows if row["heads"] != list(head_runs)]
    return lines


def compile_for(launch, backend, target=HOPPER):
    """Compile one recorded launch for ``target`` as Triton's launcher would: ``(seconds, compiled kernel)``."""
    fn, kwargs, bound, spec, options = launch
    options, signature, constexprs, attrs = fn._pack_args(backend, kwargs, bound, spec, options)
    start = time.perf_counter()
    kernel = triton.compile(ASTSource(fn, signature, constexprs, attrs), target=target, options=options.__dict__)
    return time.perf_counter() - start, kernel


def resource_usage(cubin: bytes) -> dict:
    """``{"registers", "stack_bytes", "special_ops"}`` of a compiled kernel, from the cuobjdump bundled with Triton:
    registers and stack per thread (``stack_bytes`` above 0: registers spilled), and the count of each SASS opcode
    of the special-function and conversion units (``MUFU.*``, ``I2F*``, ``F2I*``, ``F2F*``, ``F2FP*``) in the
    kernel, which at head dim 64 bound an attention as much as its tensor cores (docs/design.md); empty where the
    tool is missing."""
    tool = Path(nvidia_backend.__file__).parent / "bin" / "cuobjdump"
    if not tool.is_file():
        return {}
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "kernel.cubin"
        path.write_bytes(cubin)
        report = subprocess.run([str(tool), "-res-usage", str(path)], capture_output=True, text=True).stdout
        sass = subprocess.run([str(tool), "-sass", str(path)], capture_output=True, text=True).stdout
    found = re.search(r"REG:(\d+) STACK:(\d+)", report)
    if not found:
        return {}
    # An instruction line: /*0a10*/ [@P0] OPCODE operands ;
    opcodes = re.findall(r"/\*[0-9a-f]{4,}\*/\s+(?:@!?U?P\w+\s+)?((?:MUFU|I2F|F2I|F2F)[\w.]*)", sass)
    return {"registers": int(found[1]), "stack_bytes": int(found[2]),
            "special_ops": dict(sorted(Counter(opcodes).items()))}


def tensor_core_ops(ptx: str) -> list[str]:
    """The distinct tensor-core instructions of a kernel's PTX (Hopper's ``wgmma.mma_async`` with its shape and
    types, or ``mma.sync``), without their operands: which unit and input type its dots run on."""
    return sorted(set(re.findall(r"\b(wgmma\.mma_async[\w.]*|mma\.sync[\w.]*)", ptx)))


def blocks_per_sm(registers: int, num_warps: int, shared_bytes: int) -> int:
    """Blocks of the kernel one Hopper SM holds at once, by registers (allocated 256 a warp at a time), warps,
    blocks and shared memory: the static occupancy."""
    per_warp = -(-registers * 32 // 256) * 256
    return min(SM_REGISTERS // (per_warp * num_warps), SM_WARPS // num_warps, SM_BLOCKS,
               SM_SHARED // (shared_bytes + BLOCK_SHARED_RESERVED))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="JSON file to write")
    parser.add_argument("--frames", type=int, nargs="+", default=[2, 3, 4, 16, 17],
                        help="frame counts to make the launches at (≥ 2: Triton specializes an argument of 1)")
    parser.add_argument("--grid", type=int, nargs=2, default=list(GRID), metavar=("ROWS", "COLUMNS"),
                        help="patches a frame (default VGGT's at 518×392; DA3-Giant at 504×378: 27 36)")
    parser.add_argument("--special-before", type=int, default=SPECIAL,
                        help="special tokens before a frame's patches (VGGT, π³: 5; DA3: 1)")
    parser.add_argument("--heads", type=int, nargs="+", default=list(HEAD_RUNS),
                        help=f"heads of the runs the launches are made on, each 1 to {HEADS} (default: "
                             f"{' '.join(map(str, HEAD_RUNS))})")
    args = parser.parse_args(argv)
    if min(args.frames) < 2:
        print("kernel_compile.py: --frames must all be ≥ 2", file=sys.stderr)
        return 2
    if not all(1 <= heads <= HEADS for heads in args.heads):
        print(f"kernel_compile.py: --heads must all be 1 to {HEADS}", file=sys.stderr)
        return 2
    if min(args.grid) < 1 or args.special_before < 0:
        print("kernel_compile.py: --grid needs two positive counts and --special-before one ≥ 0", file=sys.stderr)
        return 2
    # A first-ever compile unless a cache is named (Triton reads both when it compiles): its on-disk cache would
    # make every time a cache hit. Fusion on is the default of the device's Triton 3.6 (3.9 warns when unset).
    os.environ.setdefault("TRITON_DEFAULT_FP_FUSION", "1")
    if os.environ.get("TRITON_CACHE_DIR"):
        return check(args)
    with tempfile.TemporaryDirectory(prefix="saf3r_kernel_compile_") as cache:
        os.environ["TRITON_CACHE_DIR"] = cache
        try:
            return check(args)
        finally:
            del os.environ["TRITON_CACHE_DIR"]


def check(args: argparse.Namespace) -> int:
    """:func:`main` once the cache is set: record, compile, write ``args.out``; 1 if anything failed."""
    backend = make_backend(HOPPER)
    grid = tuple(args.grid)
    frames = sorted(set(args.frames))
    head_runs = tuple(sorted(set(args.heads)))
    found, overflows = specializations(frames, backend, grid, args.special_before, head_runs)
    rows, failures = [], []
    labels = sorted({label for entry in found.values() for label in entry["labels"]})
    for (name, spec, options), entry in sorted(found.items(), key=lambda item: sorted(item[1]["labels"])):
        row = {"kernel": name, "paths": sorted(entry["labels"]), "frames": sorted(entry["frames"]),
               "heads": sorted(entry["heads"]), "specialization": spec, "options": options}
        try:
            seconds, kernel = compile_for(entry["launch"], backend)
            row.update(compile_s=round(seconds, 3), shared_bytes=kernel.metadata.shared,
                       num_warps=kernel.metadata.num_warps, num_stages=kernel.metadata.num_stages,
                       tensor_core_ops=tensor_core_ops(kernel.asm["ptx"]), **resource_usage(kernel.asm["cubin"]))
            if "registers" in row:
                row["blocks_per_sm"] = blocks_per_sm(row["registers"], row["num_warps"], row["shared_bytes"])
            if kernel.metadata.shared > SHARED_MEMORY_LIMIT:
                failures.append(f"{name} ({', '.join(row['paths'])}): {kernel.metadata.shared} B of shared memory, "
                                f"over the card's {SHARED_MEMORY_LIMIT}")
        except Exception as error:  # a compile error is a result here, written and counted
            # Triton's CompilationError puts the place first and the message last, with the source between.
            lines = [line for line in str(error).splitlines() if line.strip()]
            row["error"] = f"{type(error).__name__}: {' '.join(dict.fromkeys(lines[:1] + lines[-1:]))}"
            failures.append(f"{name} ({', '.join(row['paths'])}): does not compile: {row['error']}")
        rows.append(row)
        print(f"{name}: {row.get('compile_s', '-')} s, {row.get('shared_bytes', '-')} B shared, "
              f"{row.get('registers', '-')} registers, {row.get('stack_bytes', '-')} B stack, "
              f"{row.get('blocks_per_sm', '-')} blocks an SM; frames "
              f"{row['frames']}; {', '.join(row['paths'])}", file=sys.stderr)
    failures += frame_dependent(rows, frames, head_runs) + overflows
    result = {"target": f"{HOPPER.backend} sm_{HOPPER.arch}", "triton": triton.__version__,
              "torch": torch.__version__, "frames": frames, "head_runs": list(head_runs),
              "max_frames": MAX_FRAMES, "layout": {
                  "grid": grid, "special_before": args.special_before, "heads": HEADS, "head_dim": HEAD_DIM,
                  "dino_dim": DINO_DIM, "dtype": "bfloat16"},
              "shared_memory_limit": SHARED_MEMORY_LIMIT, "paths": labels,
              "compile_s_total": round(sum(row.get("compile_s", 0.0) for row in rows), 3),
              "kernels": rows, "failures": failures}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"kernel_compile: {len(rows)} specializations for {len(labels)} paths, "
          f"{result['compile_s_total']} s compiling; {len(failures)} failures", file=sys.stderr)
    for failure in failures:
        print(f"  {failure}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
