"""``saf3r eval``: a benchmark's metrics for the dense model and for a sparse profile, side by side."""
from __future__ import annotations

from saf3r_adapters.cli.commands.run import add_model_arguments, announce_weights, log, plural, seed_of

NAME = "eval"
HELP = ("evaluate a model on a benchmark layout (7scenes, eth3d, co3d, scannet), dense and with a sparse profile; "
        "prints a table and writes JSON")


def add_arguments(parser) -> None:
    from saf3r_adapters.evaluation.datasets import DATASETS

    parser.add_argument("--model", required=True, help="model name, e.g. da3-small (see `saf3r adapters`)")
    parser.add_argument("--dataset", required=True, choices=DATASETS, help="benchmark layout under --root")
    parser.add_argument("--root", required=True, metavar="DIR", help="the dataset's root folder")
    parser.add_argument("--frames", type=int, default=128,
                        help="at most this many frames per scene, spread uniformly (default: 128)")
    parser.add_argument("--scenes", default=None,
                        help="comma-separated scene names (co3d: categories or category/sequence; default: all)")
    parser.add_argument("--profile", default=None,
                        help="sparse profile to compare with the dense model (as in `saf3r run`; default: dense only)")
    parser.add_argument("--gt-samples", type=int, default=None,
                        help="points sampled from a ground-truth mesh (default: the benchmark's 1,000,000)")
    parser.add_argument("--out", default=None, metavar="FILE",
                        help="JSON results (default: eval_<model>_<dataset>.json; created with its parent folders)")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing --out file (never one of the inputs)")
    add_model_arguments(parser)


def format_table(columns: dict[str, dict[str, float]]) -> str:
    """Rows: the metrics of the first column; one column per run, then Δ (second minus first) when there are two."""
    names = list(columns)
    metrics = list(next(iter(columns.values())))
    header = ["metric", *names] + (["delta"] if len(names) == 2 else [])
    rows = [header]
    for metric in metrics:
        values = [columns[n].get(metric, float("nan")) for n in names]
        row = [metric, *(f"{v:.4f}" for v in values)]
        if len(values) == 2:
            row.append(f"{values[1] - values[0]:+.4f}")
        rows.append(row)
    widths = [max(len(r[c]) for r in rows) for c in range(len(header))]
    return "\n".join("  ".join(cell.rjust(w) if c else cell.ljust(w) for c, (cell, w) in enumerate(zip(r, widths)))
                     for r in rows)


def run(args) -> int:
    import json
    import sys
    from pathlib import Path

    from saf3r_adapters.running import inference as I
    from saf3r_adapters.evaluation.datasets import evaluate_scene, load_scenes, summarize
    from saf3r_adapters.running.outputs import output_file

    from saf3r_adapters.core.registry import get_registry

    out = Path(args.out or f"eval_{args.model}_{args.dataset}.json")
    with output_file(out, args.overwrite, inputs=[args.root]) as temp:
        get_registry().adapter_for_model_name(args.model)  # an unknown model fails before any progress line
        scenes = load_scenes(args.dataset, args.root, args.scenes.split(",") if args.scenes else None, args.frames)
        device = I.resolve_device(args.device)
        dtype = I.resolve_dtype(args.dtype, device)
        warmup = I.default_warmup(device) if args.warmup is None else args.warmup
        log(args, f"{plural(len(scenes), args.dataset + ' scene')}; building {args.model} on {device}")
        seed = seed_of(args)
        adapter, model, weights = I.load_model(args.model, args.weights, device, seed)
        announce_weights(args, weights, seed)
        runs = {"dense": None}  # the unpatched model
        if args.profile not in (None, "dense"):
            runs[args.profile] = I.resolve_profile(args.profile, model, adapter)
        per_scene: dict[str, dict[str, dict]] = {name: {} for name in runs}
        for index, scene in enumerate(scenes, start=1):
            log(args, f"[{index}/{len(scenes)}] {scene.name}: {len(scene)} frames")
            inputs = adapter.preprocess(model, scene.image_paths, args.resolution)
            for name, profile in runs.items():
                result = I.run_model(adapter, model, inputs, profile, dtype, label=f"{scene.name} {name}",
                                     progress=not args.quiet and sys.stderr.isatty(), backend=args.backend,
                                     warmup=warmup)
                scores = evaluate_scene(scene, result.prediction, args.gt_samples)
                scores["seconds"] = result.stats.seconds
                scores["sparsity"] = result.stats.sparsity
                per_scene[name][scene.name] = scores
        summary = {name: summarize(args.dataset, results) for name, results in per_scene.items()}
        print(f"saf3r eval: {args.model} (weights: {I.describe_weights(weights, seed)}) on {args.dataset}, "
              f"{plural(len(scenes), 'scene')}, at most {args.frames} frames each")
        print(format_table(summary))
        record = {"model": args.model, "weights": weights, "pretrained": weights != "random", "seed": seed,
                  "dataset": args.dataset, "root": str(args.root),
                  "frames": args.frames, "profile": args.profile, "gt_samples": args.gt_samples, "mean": summary,
                  "scenes": {name: {scene: {k: float(v) for k, v in scores.items() if not k.startswith("_")}
                                    for scene, scores in results.items()} for name, results in per_scene.items()}}
        temp.write_text(json.dumps(record, indent=1))
    print(f"wrote {out}")
    return 0
