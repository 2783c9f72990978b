"""Layer-level benchmark of saf3r's fast kernels on one GPU: H=16 heads, D=64, bf16, VGGT's token layout
(518×392 input: a 28×37 patch grid + 5 special tokens = 1041 tokens per frame).

Sections (each writes into ``layer_bench.json`` as soon as it is measured, so a run cut short keeps what it did):

- ``ceilings``: bf16 GEMM and device-to-device copy rates of the card.
- ``kinds``: per kernel kind and frame count S, the fast path's time, TFLOP/s on the FLOPs the kind keeps
  (``spec.flops``), its fraction of dense SDPA's rate at the same S, and its error on sampled query rows against a
  float64 oracle next to the error of bf16 dense SDPA on the same rows (pass: at most 2×). ``dino_topk`` also on
  *planted* inputs (q/k from smooth per-frame positional features, so neighbouring queries have neighbouring
  correspondences, as DINO features do) and with the per-input index and key-list build timed apart.
- ``index``: the per-input per-frame Top-K index (fused Triton kernel) and, if given, the original SAF3R kernel.
- ``profile``: the 24 global layers of the original VGGT profile, run dense, with saf3r (fast backend; reference
  backend where affordable) and with the original per-head implementation (``--original``: a folder holding the
  original ``saf3r/patch/sparse_attention.py`` and ``saf3r/triton/*``, never committed here).

Usage, from the repo root on the GPU machine::

    PYTHONPATH=. python benchmarks/layer_bench.py --out DIR --profile vggt.json --original ORIG_DIR

``--plot-only DIR/layer_bench.json`` redraws the PNG plots from a saved JSON.
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import subprocess
import sys
import time
from pathlib import Path

import torch
import torch.nn.functional as F

from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelContext, LayerPlan, OwnFrame,
                           QProbeTopK, Stride, TokenLayout, indices, run_layer)
from saf3r_kernels import choices
from saf3r_kernels import oracle as kind_oracle
from saf3r_kernels.kinds import lookup

from saf3r_adapters.profiling.latency import CUDA_LAYOUT, CUDA_SHAPE

(HEADS, HEAD_DIM), GRID, SPECIAL = CUDA_SHAPE, CUDA_LAYOUT.grid, CUDA_LAYOUT.special_before  # VGGT's, the table's
DEVICE, DTYPE = "cuda", torch.bfloat16
"""``--device cpu --dtype float16`` under TRITON_INTERPRET=1 is a slow smoke test of this script, not a benchmark
(the interpreter's bf16 ``tl.dot`` is wrong)."""
KINDS = {
    "stride-s4": Stride(stride=4),
    "stride-s128": Stride(stride=128),
    "qprobe-s4": QProbeTopK(stride=4, keep_special=False, keep_anchor=False),
    "anchor_frame": AnchorFrame(keep_special=False),
    "own_frame": OwnFrame(),
    "broadcast_anchor": BroadcastAnchor(),
    "dino-token": DinoTopK(topk=4, source="qk", keep_special=False),
    "dino-token-shared": DinoTopK(topk=4, source="qk", keep_special=False),
    "dino-token-shared64": DinoTopK(topk=4, source="qk", keep_special=False),
    "dino-block16": DinoTopK(topk=4, mode="block", block=16, source="qk", keep_special=False),
    "dino-block64": DinoTopK(topk=4, mode="block", block=64, source="qk", keep_special=False),
    "dino-block64-lists": DinoTopK(topk=4, mode="block", block=64, source="qk", keep_special=False),
    "dino-block64-union": DinoTopK(topk=4, mode="block", block=64, source="qk", keep_special=False),
}
TOKEN_SCHEDULE = {"dino-token-shared": "shared_keys", "dino-token-shared64": "shared_keys_64"}
"""Kinds timed with another token-mode schedule than the default (``fast.token_schedule``)."""
BLOCK_KERNEL = {"dino-block64-lists": "lists", "dino-block64-union": "union"}
"""Block-mode kinds timed on a named kernel whatever their block size runs by default (``fast.block_kernel``):
``lists``, the union-list kernel (``triton_dino.tile_attention``), or ``union``, the token kernel's union schedule:
the two block-mode kernels side by side."""
ORACLE_ROWS = (48, 16)  # sampled patch and special query rows per check


def layout_for(frames: int) -> TokenLayout:
    return TokenLayout(num_frames=frames, grid=GRID, special_before=SPECIAL)


# ---- timing -----------------------------------------------------------------------------------------------------
class Mark:
    """A point in the device's stream (a CUDA event; a host clock reading on CPU)."""

    def __init__(self):
        self.event = torch.cuda.Event(enable_timing=True) if DEVICE == "cuda" else None
        self.time = 0.0

    def record(self) -> "Mark":
        if self.event is not None:
            self.event.record()
        else:
            self.time = time.perf_counter()
        return self

    def seconds_since(self, start: "Mark") -> float:
        """Call after :func:`sync`."""
        return start.event.elapsed_time(self.event) / 1e3 if self.event is not None else self.time - start.time


def sync() -> None:
    if DEVICE == "cuda":
        torch.cuda.synchronize()


def timed(fn, budget_s: float = 1.5, max_reps: int = 10) -> float:
    """Median seconds of ``fn()`` over repetitions timed with CUDA events, after one warm-up call. On the CPU (the
    smoke test) one call, neither warmed up nor repeated: the interpreter's times say nothing of the card's."""
    if DEVICE != "cuda":
        start = time.perf_counter()
        fn()
        return time.perf_counter() - start
    fn()
    sync()
    times = []
    while True:
        start = Mark().record()
        fn()
        end = Mark().record()
        sync()
        times.append(end.seconds_since(start))
        if len(times) >= max_reps or times[0] > 3.0 or (len(times) >= 2 and sum(times) >= budget_s):
            return statistics.median(times)


def ceilings() -> dict:
    size = 8192 if DEVICE == "cuda" else 512
    a, b = (torch.randn(size, size, device=DEVICE, dtype=torch.bfloat16) for _ in range(2))
    t_gemm = timed(lambda: a @ b)
    src = torch.randn(1 << (30 if DEVICE == "cuda" else 20), device=DEVICE, dtype=torch.float32)
    dst = torch.empty_like(src)
    t_copy = timed(lambda: dst.copy_(src))
    result = {"bf16_gemm_tflops": 2 * size ** 3 / t_gemm / 1e12, "d2d_copy_tbps": 2 * src.numel() * 4 / t_copy / 1e12}
    if DEVICE == "cuda":  # which SDPA backend is fastest for dense attention here (S=128)
        from torch.nn.attention import SDPBackend, sdpa_kernel

        layout = layout_for(128)
        q, k, v = random_qkv(layout, HEADS, torch.Generator(device=DEVICE).manual_seed(1))
        flops = Dense().flops(layout, HEAD_DIM) * HEADS
        result["sdpa_default_tflops_s128"] = flops / timed(lambda: F.scaled_dot_product_attention(q, k, v)) / 1e12
        for backend in (SDPBackend.FLASH_ATTENTION, SDPBackend.CUDNN_ATTENTION, SDPBackend.EFFICIENT_ATTENTION):
            try:
                with sdpa_kernel([backend]):
                    t = timed(lambda: F.scaled_dot_product_attention(q, k, v))
                result[f"sdpa_{backend.name.lower()}_tflops_s128"] = flops / t / 1e12
            except RuntimeError as exc:
                result[f"sdpa_{backend.name.lower()}_tflops_s128"] = f"unavailable: {str(exc).splitlines()[0]}"
    return result


# ---- inputs -----------------------------------------------------------------------------------------------------
def random_qkv(layout: TokenLayout, heads: int, gen: torch.Generator):
    shape = (1, heads, layout.num_tokens, HEAD_DIM)
    return [torch.randn(shape, device=DEVICE, dtype=DTYPE, generator=gen) for _ in range(3)]


def planted_qkv(layout: TokenLayout, heads: int, gen: torch.Generator):
    """q, k whose patch rows are smooth positional features of a per-frame shifted grid (k of frame g at patch
    (r, c) ≈ q of frame f at (r + d_f - d_g, c + ...)), so a patch's Top-K keys in every frame are a small
    neighbourhood of its correspondence and neighbouring queries share them; special tokens and v random."""
    q, k, v = random_qkv(layout, heads, gen)
    rows, cols = layout.grid
    half = HEAD_DIM // 2
    freq = torch.randn(heads, half, 2, device=DEVICE, generator=gen) * 0.6
    phase = torch.rand(heads, half, 1, device=DEVICE, generator=gen) * 2 * math.pi
    shift = torch.randint(-3, 4, (layout.num_frames, 1, 2), device=DEVICE, generator=gen).float()
    grid = torch.stack(torch.meshgrid(torch.arange(rows, device=DEVICE), torch.arange(cols, device=DEVICE),
                                      indexing="ij"), -1).view(1, -1, 2).float()
    pos = (grid + shift).view(-1, 2)  # [S·P, 2]
    angle = torch.einsum("hcx,nx->hcn", freq, pos) + phase  # [H, half, S·P]
    feat = torch.cat([angle.cos(), angle.sin()], dim=1).transpose(1, 2) * 1.5  # [H, S·P, D]
    patch = layout.patch_index(DEVICE).flatten()
    noise = torch.randn(feat.shape, device=DEVICE, generator=gen) * 0.05
    q[0, :, patch] = (feat + noise).to(q.dtype)
    k[0, :, patch] = feat.to(k.dtype)
    return q, k, v


# ---- float64 oracle on sampled query rows ----------------------------------------------------------------------
def sample_rows(layout: TokenLayout, gen: torch.Generator) -> torch.Tensor:
    patch = layout.patch_index(DEVICE).flatten()
    special = layout.special_index(DEVICE)
    pick = lambda x, n: x[torch.randperm(x.numel(), device=DEVICE, generator=gen)[:n]]
    return torch.cat([pick(patch, ORACLE_ROWS[0]), pick(special, ORACLE_ROWS[1])]).sort().values


def oracle(spec, layout: TokenLayout, rows, q, k, v, local_index=None) -> torch.Tensor:
    """``[H, R, D]`` float64 attention output of the sampled rows, by the kinds' definitions
    (:mod:`saf3r_kernels.oracle`, which shares no index code with the kernels; ``local_index``: the per-frame Top-K
    index the fast path used, for dino_topk). One head at a time, to hold one ``[R, N]`` float64 score block."""
    return torch.cat([kind_oracle.attention(spec, layout, q[:, h:h + 1], k[:, h:h + 1], v[:, h:h + 1], rows,
                                            local_index)[0] for h in range(q.shape[1])])


def rel_err(out_rows: torch.Tensor, ref: torch.Tensor) -> float:
    return ((out_rows.double() - ref).norm() / ref.norm()).item()


# ---- sections ---------------------------------------------------------------------------------------------------
class Bench:
    def __init__(self, out_dir: Path, budget_s: float):
        self.out_dir = out_dir
        self.deadline = time.time() + budget_s
        self.results: dict = {"env": env_info(), "kinds": [], "index": [], "profile": [], "skipped": []}
        self.dense: dict[int, dict] = {}

    def save(self):
        (self.out_dir / "layer_bench.json").write_text(json.dumps(self.results, indent=1))

    def record(self, section: str, row: dict) -> None:
        self.results[section].append(row)
        self.save()
        print(json.dumps({key: val for key, val in row.items() if not isinstance(val, list)}), flush=True)

    def has_time(self, what: str, need_s: float) -> bool:
        if time.time() + need_s > self.deadline:
            self.results["skipped"].append(f"{what}: out of time budget")
            print(f"skip {what}: out of time budget", flush=True)
            return False
        return True


def env_info() -> dict:
    import triton

    if DEVICE != "cuda":
        return {"gpu": "cpu (smoke test)", "torch": torch.__version__, "triton": triton.__version__}
    smi = subprocess.run(["nvidia-smi", "--query-gpu=name,memory.total,driver_version,clocks.max.sm,power.limit",
                          "--format=csv,noheader"], capture_output=True, text=True).stdout.strip()
    return {"gpu": torch.cuda.get_device_name(), "nvidia_smi": smi, "torch": torch.__version__,
            "triton": triton.__version__, "cuda": torch.version.cuda, "heads": HEADS, "head_dim": HEAD_DIM,
            "grid": GRID, "special_per_frame": SPECIAL}


def dense_rate(bench: Bench, frames: int, gen) -> dict:
    """Dense SDPA at S frames (measured once per run; the profile section reuses it)."""
    if frames in bench.dense:
        return bench.dense[frames]
    layout = layout_for(frames)
    q, k, v = random_qkv(layout, HEADS, gen)
    t = timed(lambda: F.scaled_dot_product_attention(q, k, v))
    flops = Dense().flops(layout, HEAD_DIM) * HEADS
    out = F.scaled_dot_product_attention(q, k, v)
    rows = sample_rows(layout, gen)
    err = rel_err(out[0][:, rows], oracle(Dense(), layout, rows, q, k, v))
    row = {"kind": "dense", "frames": frames, "tokens": layout.num_tokens, "heads": HEADS, "time_s": t,
           "tflops": flops / t / 1e12, "kept_flops": flops, "rel_err": err}
    bench.record("kinds", row)
    bench.dense[frames] = row
    return row


def kind_row(bench: Bench, name: str, spec, frames: int, dense: dict, gen, inputs: str = "random",
             heads: int | None = None) -> None:
    from saf3r_kernels import fast

    heads = heads or HEADS
    layout = layout_for(frames)
    q, k, v = (planted_qkv if inputs == "planted" else random_qkv)(layout, heads, gen)
    ctx = KernelContext(layout)
    fn = lookup(spec.kind).fast
    token_mode = isinstance(spec, DinoTopK) and spec.mode == "token"
    block_mode = isinstance(spec, DinoTopK) and spec.mode == "block"
    row = {"kind": name, "spec": spec.label, "inputs": inputs, "frames": frames, "tokens": layout.num_tokens,
           "heads": heads}
    choice = {}  # this row's kernel, by the variable the kernels read
    if block_mode:
        row["schedule"] = BLOCK_KERNEL.get(name) or fast.block_kernel(spec, layout)
        choice[choices.DINO_BLOCK_KERNEL] = row["schedule"]
    if token_mode:
        row["schedule"] = TOKEN_SCHEDULE.get(name, fast.TOKEN_SCHEDULES[0])
        row["tile"] = fast.TOKEN_SCHEDULE_TILES[row["schedule"]]
        choice[choices.DINO_SCHEDULE] = row["schedule"]
    with choices.using(choice):  # the kernel is this row's: later rows and the profile section run the caller's
        try:
            if isinstance(spec, DinoTopK):
                row["index_s"] = timed(lambda: fast.dino_local_index(spec, q, k, KernelContext(layout)), max_reps=3)
                local = fast.dino_local_index(spec, q, k, ctx)
                row["index_mbytes"] = local.numel() * local.element_size() / 1e6
                row["keys_per_query_kept"] = spec.keys_per_patch_query(layout)
                if token_mode and row["schedule"] == "block_diagonal":  # each 16-query tile scores 16x its own keys
                    row["processed_patch_flops"] = (4.0 * layout.num_frames * layout.num_patches * HEAD_DIM * heads
                                                    * row["tile"]
                                                    * (spec.keys_per_patch_query(layout)))
                elif token_mode:  # shared keys: a step scores the tile's distinct keys of its frames
                    row["distinct_keys_per_tile_frame"] = distinct_keys_per_tile_frame(local, layout, gen, row["tile"])
                elif row["schedule"] == "union":  # every query of a block scores the block's distinct keys
                    distinct = distinct_keys_per_tile_frame(local, layout, gen, min(spec.block, layout.num_patches))
                    row["distinct_keys_per_tile_frame"] = distinct
                    row["processed_patch_flops"] = (4.0 * layout.num_frames * layout.num_patches * HEAD_DIM * heads
                                                    * layout.num_frames * distinct)
                else:
                    row["index_and_lists_s"] = timed(
                        lambda: fast.dino_lists(spec, q, k, KernelContext(layout)), max_reps=3)
                    tile_rows, start, stop, keys = fast.dino_lists(spec, q, k, ctx)
                    queries_per_tile = (tile_rows >= 0).sum(1).double()
                    processed = (queries_per_tile[None] * (stop - start).double()).sum().item() * 4 * HEAD_DIM * heads
                    row["mean_keys_per_tile"] = (stop - start).double().mean().item()
                    row["processed_patch_flops"] = processed
                    row["list_mbytes"] = keys.numel() * 4 / 1e6
            last = {}  # the last timed call's output is the one checked: on the CPU a shared-key call takes seconds
            t = timed(lambda: last.update(out=fn(spec, q, k, v, ctx)))
            out = last.pop("out")
            rows = sample_rows(layout, gen)
            local = fast.dino_local_index(spec, q, k, ctx) if isinstance(spec, DinoTopK) else None
            err = rel_err(out[0][:, rows], oracle(spec, layout, rows, q, k, v, local))
        except torch.cuda.OutOfMemoryError as exc:
            row["error"] = f"out of memory: {str(exc).splitlines()[0]}"
            bench.record("kinds", row)
            return
        except Exception as exc:  # e.g. a kernel that does not compile on this card: recorded, the run goes on
            row["error"] = f"{type(exc).__name__}: {(str(exc).splitlines() or [''])[0][:300]}"
            bench.record("kinds", row)
            return
    flops = spec.flops(layout, HEAD_DIM) * heads
    ideal = flops / (dense["tflops"] * 1e12)
    row.update({"time_s": t, "time_per_head_s": t / heads, "kept_flops": flops, "tflops": flops / t / 1e12,
                "fraction_of_dense_rate": flops / t / 1e12 / dense["tflops"], "ideal_s": ideal,
                "time_over_ideal": t / ideal, "rel_err": err, "dense_bf16_rel_err": dense["rel_err"],
                "err_ratio": err / dense["rel_err"], "err_ok": err <= 2 * dense["rel_err"]})
    if "processed_patch_flops" in row:
        special_q = layout.num_tokens - layout.num_frames * layout.num_patches
        special_flops = 4.0 * special_q * math.ceil(layout.num_tokens / spec.special_stride) * HEAD_DIM * heads
        row["tflops_on_processed"] = (row["processed_patch_flops"] + special_flops) / t / 1e12
    bench.record("kinds", row)


def distinct_keys_per_tile_frame(local_index: torch.Tensor, layout: TokenLayout, gen, tile: int,
                                 tiles: int = 256) -> float:
    """Mean number of distinct keys among a query tile's per-frame Top-K lists (out of tile·K), over a sample of
    ``tiles`` tiles of ``tile`` queries and every frame: what the shared-key schedule loads and scores per tile
    and frame."""
    from saf3r_kernels import fast

    tile_rows = fast._query_tiles(layout, local_index.device, tile).long()
    pick = tile_rows[torch.randperm(tile_rows.shape[0], device=local_index.device, generator=gen)[:tiles]]
    keys = local_index[0][pick.clamp(min=0)].long()  # [tiles, tile, S, K]
    keys = torch.where((pick >= 0)[:, :, None, None], keys, -1).transpose(1, 2).flatten(2)  # [tiles, S, tile·K]
    ordered = keys.sort(-1).values
    distinct = (ordered[..., 1:] != ordered[..., :-1]).sum(-1) + 1 - (ordered[..., 0] < 0).long()
    return distinct.double().mean().item()


def index_rows(bench: Bench, frames: int, original: Path | None, gen) -> None:
    from saf3r_kernels import triton_dino

    layout = layout_for(frames)
    s, p = layout.num_frames, layout.num_patches
    q, k, _ = random_qkv(layout, 1, gen)
    t_fast = timed(lambda: triton_dino.per_frame_topk(q[:, 0], s, p, layout.tokens_per_frame, SPECIAL, 4,
                                                      keys=k[:, 0]), max_reps=5)
    got = triton_dino.per_frame_topk(q[:, 0], s, p, layout.tokens_per_frame, SPECIAL, 4, keys=k[:, 0])
    patch = layout.patch_index(DEVICE).flatten()
    sample = torch.randperm(s * p, device=DEVICE, generator=gen)[:256]
    want = indices.per_frame_topk(q[:, 0, patch[sample]].float(), k[:, 0, patch].float().view(1, s, p, -1), 4)
    recall = (got[:, sample].long().unsqueeze(-1) == want.unsqueeze(-2)).any(-1).float().mean().item()
    # Top-1 needs one selection round instead of four: the difference is the cost of the selection rounds.
    t_top1 = timed(lambda: triton_dino.per_frame_topk(q[:, 0], s, p, layout.tokens_per_frame, SPECIAL, 1,
                                                      keys=k[:, 0]), max_reps=5)
    row = {"frames": frames, "fused_index_s": t_fast, "fused_index_top1_s": t_top1, "recall_vs_fp32_reference": recall,
           "index_mbytes": got.numel() * got.element_size() / 1e6}
    if original is not None:
        from saf3r.triton.fused_qk_topk import compute_qk_topk_indices_fused

        q_img, k_img = q[:, 0, patch], k[:, 0, patch]
        row["original_index_s"] = timed(lambda: compute_qk_topk_indices_fused(q_img, k_img, 4, num_toks_per_img=p),
                                        max_reps=3)
    bench.record("index", row)


def original_head_cfgs(raw: dict, layer: int, heads: int) -> list[dict]:
    """Per-head config dicts of one layer, as the original wrapper builds them."""
    cfgs = [{"mode": "full"} for _ in range(heads)]
    for group in raw.get(str(layer), []):
        for head in group["head_ids"]:
            cfgs[head] = {key: value for key, value in group.items() if key != "head_ids"}
    return cfgs


def original_layer(raw: dict, layer: int, q, k, v, layout: TokenLayout, state: dict) -> torch.Tensor:
    """One layer of the original per-head loop (``compute_multihead_attention`` of its wrapper); the lazy DINO
    index is computed at the head marked ``is_first_dino`` and kept in ``state`` for later layers, as there."""
    from saf3r.patch.sparse_attention import get_separate_indices, sparse_attention
    from saf3r.triton.fused_qk_topk import compute_qk_topk_indices_fused

    outs = []
    for h, cfg in enumerate(original_head_cfgs(raw, layer, q.shape[1])):
        qh, kh, vh = q[:, h:h + 1], k[:, h:h + 1], v[:, h:h + 1]
        if cfg["mode"] == "full":
            outs.append(F.scaled_dot_product_attention(qh, kh, vh))
            continue
        if cfg["mode"] == "dino_topk" and cfg.get("is_first_dino", False):
            _, img_idx = get_separate_indices(layout.num_frames, layout.tokens_per_frame, SPECIAL)
            state["est_topk_idx"] = compute_qk_topk_indices_fused(
                qh.squeeze(1)[:, img_idx], kh.squeeze(1)[:, img_idx], 4, num_toks_per_img=layout.num_patches).squeeze()
        outs.append(sparse_attention(qh, kh, vh, state.get("est_topk_idx"), dict(cfg), GRID[0], GRID[1], SPECIAL, h))
    return torch.cat(outs, dim=1)


def layer_times(run_one, num_layers: int) -> list[float]:
    """Seconds of each ``run_one(layer)`` of one pass over the layers (CUDA events, one sync at the end)."""
    marks = []
    for layer in range(num_layers):
        start = Mark().record()
        run_one(layer)
        marks.append((start, Mark().record()))
    sync()
    return [end.seconds_since(start) for start, end in marks]


def timed_passes(make_run_one, num_layers: int, frames: int) -> list[float]:
    """Median per-layer seconds over timed passes after one warm-up pass (``make_run_one()`` starts a pass)."""
    passes = [layer_times(make_run_one(), num_layers) for _ in range(3 if frames <= 300 else 2)]
    return [statistics.median(times) for times in zip(*passes[1:])]


def profile_rows(bench: Bench, frames: int, profile, raw: dict, original: Path | None, backends: list[str],
                 gen, inputs: str = "random") -> None:
    """The whole profile on one input (one q, k, v for every layer); ``inputs="planted"``: see :func:`planted_qkv`."""
    layout = layout_for(frames)
    plans = [LayerPlan(specs) for specs in profile.layers]
    dense = dense_rate(bench, frames, gen)
    q, k, v = (planted_qkv if inputs == "planted" else random_qkv)(layout, HEADS, gen)
    dense_layer, dense_rate_tflops = dense["time_s"], dense["tflops"]
    kept = sum(spec.flops(layout, HEAD_DIM) for heads in profile.layers for spec in heads)
    row = {"frames": frames, "inputs": inputs, "tokens": layout.num_tokens, "layers": len(plans),
           "dense_s": dense_layer * len(plans), "dense_tflops": dense_rate_tflops, "kept_flops": kept,
           "ideal_s": kept / (dense_rate_tflops * 1e12), "sparsity": profile.sparsity(layout, HEAD_DIM)}
    for backend in backends:
        def saf3r_run(backend=backend):
            ctx = KernelContext(layout)  # per input: the DINO index and key lists are built once per pass
            return lambda layer: run_layer(plans[layer], q, k, v, ctx, backend=backend)
        row[f"saf3r_{backend}_per_layer_s"] = timed_passes(saf3r_run, len(plans), frames)
        row[f"saf3r_{backend}_s"] = sum(row[f"saf3r_{backend}_per_layer_s"])
    if original is not None:
        def original_run():
            state: dict = {}
            return lambda layer: original_layer(raw, layer, q, k, v, layout, state)
        row["original_per_layer_s"] = timed_passes(original_run, len(plans), frames)
        row["original_s"] = sum(row["original_per_layer_s"])
        if frames <= 128:  # same semantics: per-layer deviation of saf3r (fast) from the original
            ctx, state = KernelContext(layout), {}
            row["fast_vs_original_rel_err"] = [
                rel_err(run_layer(plan, q, k, v, ctx, backend="fast"),
                        original_layer(raw, layer, q, k, v, layout, state).double())
                for layer, plan in enumerate(plans)]
    for key in ("saf3r_fast_s", "saf3r_reference_s", "original_s"):
        if key in row:
            row[key.replace("_s", "_speedup_vs_dense")] = row["dense_s"] / row[key]
            row[key.replace("_s", "_over_ideal")] = row[key] / row["ideal_s"]
    if "original_s" in row and "saf3r_fast_s" in row:
        row["fast_speedup_vs_original"] = row["original_s"] / row["saf3r_fast_s"]
    bench.record("profile", row)


# ---- plots ------------------------------------------------------------------------------------------------------
def plot(results: dict, out_dir: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gpu = results["env"]["gpu"]
    fig, ax = plt.subplots(figsize=(8, 5))
    by_kind: dict = {}
    for row in results["kinds"]:
        if "tflops" in row:
            label = row["kind"] + ("" if row.get("inputs", "random") == "random" else f" ({row['inputs']})")
            label += "" if row.get("heads", HEADS) == HEADS else f" (H={row['heads']})"
            by_kind.setdefault(label, []).append((row["frames"], row["tflops"]))
    colors = plt.get_cmap("tab20").colors
    for i, (label, points) in enumerate(sorted(by_kind.items())):
        xs, ys = zip(*sorted(points))
        ax.plot(xs, ys, marker="o", label=label, color=colors[i % len(colors)],
                linewidth=2.5 if label == "dense" else 1.2, linestyle=":" if "planted" in label else "-")
    ax.set(xscale="log", yscale="log", xlabel="frames S (1041 tokens each)", ylabel="TFLOP/s on kept FLOPs",
           title=f"saf3r fast kernels, H=16 D=64 bf16 — {gpu}")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_dir / "layer_bench_kinds.png", dpi=120)
    plt.close(fig)

    rows = results["profile"]
    if rows:
        fig, ax = plt.subplots(figsize=(8, 5))
        for key, label in (("dense_s", "dense SDPA"), ("saf3r_fast_s", "saf3r (fast)"),
                           ("saf3r_reference_s", "saf3r (reference)"), ("original_s", "original SAF3R"),
                           ("ideal_s", "ideal: kept FLOPs at dense rate")):
            for inputs in ("random", "planted"):
                points = [(r["frames"], r[key]) for r in rows if key in r and r.get("inputs", "random") == inputs]
                if points and not (inputs == "planted" and key in ("dense_s", "ideal_s")):
                    xs, ys = zip(*sorted(points))
                    ax.plot(xs, ys, marker="o" if inputs == "random" else "x",
                            label=label + (" (planted q/k)" if inputs == "planted" else ""),
                            linestyle="--" if key == "ideal_s" else (":" if inputs == "planted" else "-"))
        ax.set(xscale="log", yscale="log", xlabel="frames S", ylabel="seconds, 24 global layers",
               title=f"VGGT original profile, global attention only — {gpu}")
        ax.legend()
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(out_dir / "layer_bench_profile.png", dpi=120)
        plt.close(fig)


# ---- main -------------------------------------------------------------------------------------------------------
def main(argv=None) -> int:
    global DEVICE, DTYPE, HEADS, GRID
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, required=False, default=Path("out"))
    parser.add_argument("--sizes", default="32,128,300,500,1000", help="frame counts of the per-kind section")
    parser.add_argument("--profile-sizes", default="32,100,300,500", help="frame counts of the profile section")
    parser.add_argument("--reference-sizes", default="32,100", help="profile sizes that also run the reference backend")
    parser.add_argument("--planted-profile-sizes", default="300,500",
                        help="profile sizes also run (fast backend) on planted inputs")
    parser.add_argument("--kinds", default=",".join(KINDS), help="kinds measured at S < 1000")
    parser.add_argument("--large-kinds", default=",".join(KINDS), help="kinds measured at S >= 1000")
    parser.add_argument("--profile", type=Path, help="original VGGT profile JSON (seed-profiles/vggt.json)")
    parser.add_argument("--original", type=Path, help="folder with the original saf3r/patch and saf3r/triton sources")
    parser.add_argument("--budget-s", type=float, default=520.0, help="stop starting new measurements after this")
    parser.add_argument("--plot-only", type=Path, help="redraw the plots from this layer_bench.json")
    parser.add_argument("--device", default="cuda", help="cpu: smoke-test this script (TRITON_INTERPRET=1)")
    parser.add_argument("--dtype", default="bfloat16", choices=["bfloat16", "float16"])
    parser.add_argument("--heads", type=int, default=HEADS)
    parser.add_argument("--grid", default="28x37", help="patch grid per frame, ROWSxCOLS")
    args = parser.parse_args(argv)
    DEVICE, DTYPE, HEADS = args.device, getattr(torch, args.dtype), args.heads
    GRID = tuple(int(x) for x in args.grid.split("x"))
    if args.plot_only:
        plot(json.loads(args.plot_only.read_text()), args.plot_only.parent)
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    if args.original:
        sys.path.insert(0, str(args.original.resolve()))
    bench = Bench(args.out, args.budget_s)
    gen = torch.Generator(device=DEVICE).manual_seed(0)
    bench.results["ceilings"] = ceilings()
    print(json.dumps(bench.results["env"]), json.dumps(bench.results["ceilings"]), flush=True)
    sizes = [int(x) for x in args.sizes.split(",")]
    kinds = [n for n in args.kinds.split(",") if n]
    large = [s for s in sizes if s >= 1000]
    try:
        for frames in [s for s in sizes if s < 1000]:
            dense = dense_rate(bench, frames, gen)
            for name in kinds:
                kind_row(bench, name, KINDS[name], frames, dense, gen)
                if isinstance(KINDS[name], DinoTopK):
                    kind_row(bench, name, KINDS[name], frames, dense, gen, inputs="planted")
            for name in ("dino-token", "dino-token-shared", "dino-token-shared64"):
                if name in kinds:
                    kind_row(bench, name, KINDS[name], frames, dense, gen, heads=1)
        if 500 in sizes:
            index_rows(bench, 500, args.original, gen)
        if args.profile:
            from saf3r_adapters.core.seed_import import import_original

            raw = json.loads(args.profile.read_text())
            profile = import_original(raw, where=str(args.profile))
            ref_sizes = {int(x) for x in args.reference_sizes.split(",") if x}
            for frames in [int(x) for x in args.profile_sizes.split(",") if x]:
                if bench.has_time(f"profile S={frames}", 10 + frames * 0.25):
                    profile_rows(bench, frames, profile, raw, args.original,
                                 ["fast"] + (["reference"] if frames in ref_sizes else []), gen)
        for frames in large:  # planted inputs for dino_topk: random ones make key lists too large at S=1000
            if not bench.has_time(f"kinds S={frames}", 60):
                continue
            dense = dense_rate(bench, frames, gen)
            for name in [n for n in args.large_kinds.split(",") if n]:
                if bench.has_time(f"{name} S={frames}", 15):
                    kind_row(bench, name, KINDS[name], frames, dense, gen,
                             inputs="planted" if "dino" in name else "random")
            if bench.has_time(f"index S={frames}", 20):
                index_rows(bench, frames, None, gen)
        if args.profile:
            for frames in [int(x) for x in args.planted_profile_sizes.split(",") if x]:
                if bench.has_time(f"planted profile S={frames}", 5 + frames * 0.1):
                    profile_rows(bench, frames, profile, raw, None, ["fast"], gen, inputs="planted")
    finally:
        bench.save()
        plot(bench.results, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
