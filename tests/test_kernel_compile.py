"""Every Triton launch of the GPU paths compiles for sm_90 (H100/H200) and fits its shared memory, and none is
specialized by the frame count (``benchmarks/kernel_compile.py``, run in a child: it replaces Triton's launch, and
Triton must not be in interpreter mode). Compiling needs no GPU: Triton's compiler and its bundled ptxas."""
from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "kernel_compile.py"

pytestmark = pytest.mark.skipif(importlib.util.find_spec("triton") is None, reason="Triton is not installed")


def _run(*args: str, **env: str) -> subprocess.CompletedProcess:
    """The script in a child, outside interpreter mode unless ``env`` sets it."""
    base = {key: value for key, value in os.environ.items() if key != "TRITON_INTERPRET"}
    return subprocess.run([sys.executable, str(SCRIPT), *args], env={**base, **env}, capture_output=True, text=True,
                          timeout=900)


def _load_script():
    spec = importlib.util.spec_from_file_location("kernel_compile", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_launch_compiles_for_hopper_once_for_every_frame_count(tmp_path):
    # S·P (P = 1036) is a multiple of 8 at 2 frames, of 4 at 3, of 16 at 4 and 16; the token count S·1041 is odd at
    # 3 and a multiple of 16 at 16: a count that kept its divisibility hint would specialize two ways.
    proc = _run("--out", str(tmp_path / "compile.json"), "--frames", "2", "3", "4", "16",
                TRITON_CACHE_DIR=str(tmp_path / "triton"))
    result = json.loads((tmp_path / "compile.json").read_text())
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert result["failures"] == []
    paths = set(result["paths"])
    module = _load_script()
    assert {f"dino/{name}" for name in module.DINO_SPECS if name.startswith("block")} <= paths
    assert {f"dino/token_qk_k4/{schedule}" for schedule in ("block_diagonal", "shared_keys", "shared_keys_64")} <= paths
    assert {"qk_prep/fp32_tables", "qk_prep/bf16_tables", "qk_prep/no_rope"} <= paths
    assert {f"sparse_sdpa_8bit/{keys}" for keys in ("stride", "gathered", "frames")} <= paths
    kernels = {row["kernel"] for row in result["kernels"]}
    assert kernels == {"_per_frame_topk_kernel", "_query_attention_kernel", "_tile_attention_kernel",
                       "_norm_rope_kernel", "_quantize_kernel", "_attention_kernel"}
    # 8-bit attention runs q·kᵀ on Hopper's int8 and p·v on its e4m3 tensor-core instruction
    rows = [row for row in result["kernels"] if row["kernel"] == "_attention_kernel"]
    assert len(rows) == 1, rows
    ops = rows[0]["tensor_core_ops"]
    assert all(op.startswith("wgmma.mma_async") for op in ops), ops
    # each op ends in its accumulator's and its two inputs' types
    assert sorted(op.split(".")[-3:] for op in ops) == [["f32", "e4m3", "e4m3"], ["s32", "s8", "s8"]], ops
    # its int32 scores become fp32 by the magic add, not a conversion a score beside the exponential's MUFU.EX2
    special = rows[0]["special_ops"]
    assert special.get("MUFU.EX2", 0) >= 32 and not any(op.startswith("I2FP") for op in special), special
    assert result["head_runs"] == [1, 3, 16]
    for row in result["kernels"]:
        assert row["frames"] == [2, 3, 4, 16], row
        assert row["heads"] == [1, 3, 16], row  # the run width a patch's head chunk gives compiles nothing new
        assert 0 <= row["shared_bytes"] <= result["shared_memory_limit"], row
        assert row["compile_s"] > 0
        assert 0 < row["registers"] <= 255 and row["stack_bytes"] >= 0 and row["blocks_per_sm"] >= 1, row
    defaults = [row for row in result["kernels"] if "dino/token_qk_k4/block_diagonal" in row["paths"]]
    assert [row["stack_bytes"] for row in defaults] == [0, 0]  # what an original profile runs spills nothing


def test_blocks_per_sm_by_registers_warps_and_shared_memory():
    module = _load_script()
    assert module.blocks_per_sm(120, 4, 38912) == 4  # 120 registers: 15 × 256 a warp, 61,440 of 65,536
    assert module.blocks_per_sm(255, 4, 0) == 2
    assert module.blocks_per_sm(32, 4, 0) == 16  # warps: 64 an SM
    assert module.blocks_per_sm(32, 1, 0) == 32  # blocks: 32 an SM
    assert module.blocks_per_sm(32, 4, 100_000) == 2  # shared memory: 2 × (100,000 + 1,024) of 233,472


def test_a_kernel_specialized_by_the_frame_count_is_named():
    module = _load_script()
    rows = [
        {"kernel": "_per_frame_topk_kernel", "paths": ["dino/a", "dino/b"], "frames": [2]},
        {"kernel": "_per_frame_topk_kernel", "paths": ["dino/a", "dino/b"], "frames": [4]},
        {"kernel": "_query_attention_kernel", "paths": ["dino/a"], "frames": [2, 4]},
        {"kernel": "_query_attention_kernel", "paths": ["dino/a"], "frames": [2, 4]},  # two launches of one path
    ]
    assert module.frame_dependent(rows, [2, 4]) == [
        "_per_frame_topk_kernel (dino/a, dino/b): specialized this way at frames [2] only, of [2, 4]: a new S "
        "compiles again",
        "_per_frame_topk_kernel (dino/a, dino/b): specialized this way at frames [4] only, of [2, 4]: a new S "
        "compiles again",
    ]
    assert module.frame_dependent(rows[2:], [2, 4]) == []


def test_a_kernel_specialized_by_the_heads_of_its_run_is_named():
    module = _load_script()
    rows = [{"kernel": "_query_attention_kernel", "paths": ["dino/a"], "frames": [2, 4], "heads": [1]},
            {"kernel": "_query_attention_kernel", "paths": ["dino/a"], "frames": [2, 4], "heads": [3, 16]},
            {"kernel": "_norm_rope_kernel", "paths": ["qk/a"], "frames": [2, 4], "heads": [1, 3, 16]}]
    assert module.frame_dependent(rows, [2, 4], (1, 3, 16)) == [
        "_query_attention_kernel (dino/a): specialized this way on runs of [1] heads only, of [1, 3, 16]: the head "
        "chunk shrinks as S grows, so a new S compiles again",
        "_query_attention_kernel (dino/a): specialized this way on runs of [3, 16] heads only, of [1, 3, 16]: the "
        "head chunk shrinks as S grows, so a new S compiles again",
    ]
    assert module.frame_dependent(rows[2:], [2, 4], (1, 3, 16)) == []


def test_an_argument_that_passes_two_to_the_31_before_max_frames_must_be_int64():
    import triton
    import triton.language as tl
    from triton.compiler import make_backend

    module = _load_script()

    @triton.jit
    def probe(X, stride_batch, stride_batch_int64: tl.int64, count, patches, BLOCK: tl.constexpr):
        tl.store(X + tl.arange(0, BLOCK), stride_batch + stride_batch_int64 + count + patches)

    backend = make_backend(module.HOPPER)
    x = torch.zeros(16)
    # At 17 frames: both strides grow with S and reach 2**31 by 2048 frames (160,000 · (2048/17)² ≈ 2.3e9), the
    # count grows but stays below it (1,600 · 14,513 ≈ 2.3e7), the patches are the same at every S.
    with module.recorded_launches(backend) as launches:
        probe[(1,)](x, 160_000, 160_000, 1_600, 1_036, BLOCK=16)
    earlier = [{"stride_batch": 16_000, "stride_batch_int64": 16_000, "count": 160, "patches": 1_036}]
    assert module.int32_overflows("probe/path", launches[0], 17, earlier, backend) == [
        "probe (probe/path): stride_batch passes 2**31 before 2048 frames, and its type changes with it: a new S "
        "compiles again (annotate it tl.int64)"]
    assert module.int32_overflows("probe/path", launches[0], 17, [], backend) == []  # one S: nothing grows


def test_frame_counts_below_two_are_refused(tmp_path):
    proc = _run("--out", str(tmp_path / "c.json"), "--frames", "1", "3")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines()[-1] == "kernel_compile.py: --frames must all be ≥ 2"
    assert not (tmp_path / "c.json").exists()


def test_a_bad_grid_is_refused(tmp_path):
    proc = _run("--out", str(tmp_path / "c.json"), "--grid", "0", "36")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines()[-1] == ("kernel_compile.py: --grid needs two positive counts and "
                                                    "--special-before one ≥ 0")
    assert not (tmp_path / "c.json").exists()


def test_interpreter_mode_is_refused(tmp_path):
    proc = _run("--out", str(tmp_path / "c.json"), TRITON_INTERPRET="1")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines()[-1].startswith("kernel_compile.py: unset TRITON_INTERPRET")
    assert not (tmp_path / "c.json").exists()
