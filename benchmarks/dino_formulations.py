"""DINO Top-K formulations side by side: their error against dense attention and the keys each patch query attends.

Issue 9 item 3 allows replacing token mode (each patch query attends exactly its own per-frame Top-K keys) by a
formulation that keeps token mode's NMSE and runs near its ideal. This script gives the first half of that
comparison, which needs no GPU: per formulation (token mode, and block mode with 4×4 and 8×8 blocks of patch queries
attending the union of their lists), the per-head NMSE ``‖O − O_dense‖² / ‖O_dense‖²`` against dense attention and
the mean number of keys a patch query attends (the work a kernel that uses no mask would do); for token mode also
the distinct keys a query tile of 16 or 64 loads per frame (the deduplicated schedules' work). All formulations
build their index from the first head's q·k (``source="qk"``, K = 4: what the original profiles run), computed with
the PyTorch reference kernels in fp32.

Inputs: ``planted`` (``layer_bench.planted_qkv``: smooth per-frame shifted positional features, so a patch's Top-K
keys are a neighbourhood of its correspondence, as DINO features give) on VGGT's token layout, and ``model`` (the
q/k/v of a random-init model's global layers on random images, captured as the profiler captures them). Usage::

    python benchmarks/dino_formulations.py --out OUT/dino_formulations.json --frames 8 --model vggt --model-frames 4
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
import layer_bench  # noqa: E402  (the planted q/k generator and VGGT's layout)

from saf3r_kernels import DinoTopK, KernelContext, LayerPlan, TokenLayout, reference, run_layer  # noqa: E402

FORMULATIONS = {
    "token": DinoTopK(topk=4, source="qk", keep_special=False),
    "block16": DinoTopK(topk=4, mode="block", block=16, source="qk", keep_special=False),
    "block64": DinoTopK(topk=4, mode="block", block=64, source="qk", keep_special=False),
}


def keys_per_patch_query(spec: DinoTopK, q, k, ctx: KernelContext) -> float:
    """Mean number of keys a patch query attends under ``spec`` (block mode: its block's union)."""
    layout = ctx.layout
    index = reference.dino_index(spec, q, k, ctx)  # [B, S·P, S·K]
    if spec.mode == "token":
        return float(index.shape[-1])
    members, block_of = reference.block_members(index, layout, spec.block)
    return members[0].sum(-1).double()[block_of].mean().item()


def distinct_keys_per_tile(q, k, ctx: KernelContext) -> dict:
    """``{tile: mean distinct keys per (tile, frame)}`` of token mode's lists over query tiles of 16 and 64 (out of
    tile · K): the key rows the deduplicated token-mode schedules (``shared_keys``, ``shared_keys_64``) load."""
    layout, spec = ctx.layout, FORMULATIONS["token"]
    index = reference.dino_index(spec, q, k, ctx)  # [B, S·P, S·K] sequence positions, frame by frame
    frame_start = layout.patch_index(q.device)[:, 0].view(1, 1, -1, 1)
    local = index.unflatten(2, (layout.num_frames, spec.topk)) - frame_start  # [B, S·P, S, K] patch ids per frame
    return {tile: layer_bench.distinct_keys_per_tile_frame(local, layout, torch.Generator().manual_seed(0), tile)
            for tile in (16, 64)}


def score_layer(q, k, v, layout: TokenLayout) -> dict:
    """``{formulation: {"nmse": [per head], "keys_per_patch_query": float}}`` for one layer's q, k, v, and under
    ``"distinct_keys_per_tile"`` :func:`distinct_keys_per_tile`."""
    dense = torch.nn.functional.scaled_dot_product_attention(q, k, v).double()
    ref = dense.square().sum(dim=(0, 2, 3))
    ctx = KernelContext(layout)  # one per layer: every formulation reads the same index (one index_key), built once
    scores = {}
    for label, spec in FORMULATIONS.items():
        out = run_layer(LayerPlan([spec] * q.shape[1]), q, k, v, ctx, backend="reference")
        nmse = (out.double() - dense).square().sum(dim=(0, 2, 3)) / ref
        scores[label] = {"nmse": nmse.tolist(), "keys_per_patch_query": keys_per_patch_query(spec, q, k, ctx)}
    scores["distinct_keys_per_tile"] = distinct_keys_per_tile(q, k, ctx)
    return scores


def planted_layers(frames: int, heads: int, layers: int, seed: int):
    layer_bench.DEVICE, layer_bench.DTYPE = "cpu", torch.float32  # the generator's device and dtype
    layout = layer_bench.layout_for(frames)
    for layer in range(layers):
        q, k, v = layer_bench.planted_qkv(layout, heads, torch.Generator().manual_seed(seed + layer))
        yield layout, q.float(), k.float(), v.float()


def model_layers(name: str, frames: int, layers: int, tiny: bool, device):
    """The q, k, v of the first ``layers`` global layers of a random-init ``name`` on random images."""
    from bench_env import random_model
    from saf3r_adapters.core.loading import uniform_profile
    from saf3r_adapters.core.patching import PatchHandle

    adapter, model, image_hw = random_model(name, device, tiny)
    with torch.device(device):
        inputs, kwargs = adapter.example_inputs(model, frames, image_hw)
    captured = []

    def attend_factory(site, plan, context):
        def attend(q, k, v):
            if site.layer < layers:
                captured.append((context().layout, site.layer, q.float().cpu(), k.float().cpu(), v.float().cpu()))
            return run_layer(plan, q, k, v, context(), "reference")
        return attend

    handle = PatchHandle(model, adapter, uniform_profile(model, "dense", adapter=adapter), "reference",
                         attend_factory=attend_factory)
    try:
        with torch.no_grad():
            model(*inputs, **kwargs)
    finally:
        handle.remove()
    for layout, _, q, k, v in sorted(captured, key=lambda c: c[1]):
        yield layout, q, k, v


def summarize(per_layer: list[dict]) -> dict:
    out = {}
    for label in FORMULATIONS:
        nmse = torch.tensor([h for layer in per_layer for h in layer[label]["nmse"]], dtype=torch.float64)
        keys = [layer[label]["keys_per_patch_query"] for layer in per_layer]
        out[label] = {"nmse_mean": nmse.mean().item(), "nmse_median": nmse.median().item(),
                      "keys_per_patch_query": sum(keys) / len(keys)}
    token = out["token"]
    for label, row in out.items():
        row["nmse_over_token"] = row["nmse_mean"] / token["nmse_mean"]
        row["keys_over_token"] = row["keys_per_patch_query"] / token["keys_per_patch_query"]
    k = FORMULATIONS["token"].topk
    token["distinct_keys_per_tile"] = {
        tile: {"distinct": sum(layer["distinct_keys_per_tile"][tile] for layer in per_layer) / len(per_layer),
               "of": tile * k} for tile in (16, 64)}
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--frames", type=int, default=8, help="frames of the planted inputs")
    parser.add_argument("--model-frames", type=int, default=4, help="frames of the model inputs")
    parser.add_argument("--heads", type=int, default=4, help="planted heads per layer")
    parser.add_argument("--layers", type=int, default=3, help="layers per input kind")
    parser.add_argument("--model", default="vggt", help="model of the 'model' inputs ('' to skip them)")
    parser.add_argument("--upstream-path", nargs="*", default=[])
    parser.add_argument("--tiny", action="store_true", help="the adapter's tiny model (tests)")
    parser.add_argument("--device", default="cpu", help="where the model runs; the formulations run on the CPU")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    sys.path[:0] = [str(Path(p).resolve()) for p in args.upstream_path]
    results = {"argv": sys.argv[1:], "torch": torch.__version__, "formulations":
               {label: spec.to_dict() for label, spec in FORMULATIONS.items()}, "inputs": {}}
    sources = {"planted": lambda: planted_layers(args.frames, args.heads, args.layers, args.seed)}
    if args.model:
        sources["model"] = lambda: model_layers(args.model, args.model_frames, args.layers, args.tiny,
                                                torch.device(args.device))
    for kind, layers in sources.items():
        started = time.perf_counter()
        per_layer, layout = [], None
        for layout, q, k, v in layers():
            per_layer.append(score_layer(q, k, v, layout))
        results["inputs"][kind] = {"layout": str(layout), "layers": per_layer, "summary": summarize(per_layer),
                                   "seconds": time.perf_counter() - started}
        print(kind, json.dumps(results["inputs"][kind]["summary"]), flush=True)
        args.out.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
