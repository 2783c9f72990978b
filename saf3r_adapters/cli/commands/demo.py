"""``saf3r demo``: the built-in end-to-end example, offline. Renders a procedural room with exact ground truth, runs
a model (by default the adapters' demo model, DA3-small) dense and sparse, and writes exports, metrics and a
one-page report."""
from __future__ import annotations

NAME = "demo"
HELP = ("offline end-to-end demo: render a procedural multi-view scene with ground truth, run a model (default "
        "DA3-small) dense and sparse, write exports, metrics (JSON) and a one-page report (PNG)")

SPARSE_PROFILE = "uniform:stride,stride=4"


def add_arguments(parser) -> None:
    parser.add_argument("--model", default=None,
                        help="model name, as in `saf3r run` (default: the demo model an installed adapter declares, "
                             "da3-small with the bundled adapters; `saf3r adapters` lists it)")
    parser.add_argument("--out", default="saf3r_demo", metavar="DIR", help="output folder (default: saf3r_demo)")
    parser.add_argument("--overwrite", action="store_true", help="replace what an earlier saf3r run wrote in --out (other files there are kept)")
    parser.add_argument("--views", type=int, default=8, help="number of rendered views (default: 8)")
    parser.add_argument("--height", type=int, default=140, help="image height in pixels (default: 140)")
    parser.add_argument("--width", type=int, default=182, help="image width in pixels (default: 182)")
    parser.add_argument("--profile", default=SPARSE_PROFILE,
                        help=f"sparse profile, as in `saf3r run` (default: {SPARSE_PROFILE})")
    parser.add_argument("--weights", default=None,
                        help="the model's weights (default: its published weights if they are in the local Hugging "
                             "Face cache, else a seeded random init; the demo never downloads)")
    parser.add_argument("--device", default=None, help="torch device (default: cuda if available, else cpu)")
    parser.add_argument("--seed", type=int, default=None,
                        help="seed of the random init when the weights are not cached (default: 0)")
    parser.add_argument("--quiet", action="store_true", help="no progress messages on stderr")


def default_model() -> str:
    """The :attr:`~saf3r_adapters.Adapter.demo_model` of the first installed adapter (by name) that declares one."""
    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.core.registry import get_registry

    for _, adapter in sorted(get_registry().adapters.items()):
        if adapter.demo_model is not None:
            return adapter.demo_model
    raise Saf3rError("no installed adapter declares a demo model; pass --model NAME (`saf3r adapters` lists the "
                     "model names)")


def cached_weights(hub_id: str | None) -> str | None:
    """The local snapshot folder of Hub repo ``hub_id``'s weights, if the Hugging Face cache has them (no
    network)."""
    from pathlib import Path

    from huggingface_hub import try_to_load_from_cache

    if hub_id is None:
        return None
    found = try_to_load_from_cache(hub_id, "model.safetensors")
    return str(Path(found).parent) if isinstance(found, str) else None


def scene_metrics(pred, scene) -> dict[str, float]:
    """A prediction against the rendered ground truth: pose AUC (VGGT convention), ATE / ARE / RPE after Sim(3),
    depth AbsRel / δ<1.25 after median scaling."""
    from saf3r_adapters.evaluation import metrics as M
    return {**M.pose_auc_metrics(pred.cam_from_world, scene.cam_from_world, "vggt"),
            **M.trajectory_errors(pred.cam_from_world, scene.cam_from_world),
            **M.depth_metrics(pred.depth, scene.depth)}


def run(args) -> int:
    import json
    from pathlib import Path

    from saf3r_adapters.cli.common import announce_weights, deviation_parts, format_table, log, shows_progress
    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.core.registry import get_registry
    from saf3r_adapters.evaluation.demo_scene import render_demo_scene, write_scene
    from saf3r_adapters.running.exports import export_prediction
    from saf3r_adapters.running.inference import describe_weights
    from saf3r_adapters.running.outputs import output_folder
    from saf3r_adapters.running.report import write_report
    from saf3r_adapters.running.session import DenseComparison, RunSession

    if args.views < 3:
        raise Saf3rError(f"--views must be at least 3 (trajectory metrics need non-collinear cameras), "
                         f"got {args.views}")
    model_name = args.model or default_model()
    adapter = get_registry().adapter_for_model_name(model_name)  # an unknown model fails before anything is written
    weights = args.weights or cached_weights(adapter.hub_ids.get(model_name)) or "random"
    session = RunSession(model_name, weights, device=args.device, seed=args.seed)
    with output_folder(args.out, args.overwrite) as stage, session:
        log(args, f"rendering {args.views} views of {args.width}x{args.height} pixels")
        scene = render_demo_scene(args.views, args.height, args.width)
        paths = write_scene(scene, stage / "scene")
        log(args, f"building {model_name} on {session.device}")
        session.load()
        weights, seed = session.weights, session.seed
        announce_weights(args, weights, seed)
        profile = session.resolve_profile(args.profile)
        # the scene is rendered at the size it runs at, where the model's resolution setting can keep it
        resolution = None if adapter.resolution is None else adapter.resolution.for_image(args.height, args.width)
        inputs = session.preprocess(paths, resolution)
        results = {}
        for name, run_profile in (("dense", None), ("sparse", profile)):
            log(args, f"running {name}")
            results[name] = session.run(inputs, run_profile, label=name, progress=shows_progress(args))
        names = [p.name for p in paths]
        for name, result in results.items():
            (stage / name).mkdir()
            export_prediction(stage / name, result.prediction, names, seed=seed)
        comparison = DenseComparison.of(results["sparse"], results["dense"])
        dense, sparse = comparison.dense, comparison.sparse
        record = {
            "model": model_name, "weights": weights, "pretrained": weights != "random", "seed": seed,
            "profile": args.profile,
            "views": args.views, "image_size": [args.height, args.width],
            "vs_ground_truth": {name: scene_metrics(r.prediction, scene) for name, r in results.items()},
            "sparse_vs_dense": comparison.deviation,
            "runs": {name: r.stats.to_dict() for name, r in results.items()},
            "speedup": comparison.speedup, "speedup_measured": comparison.speedup_line,
        }
        (stage / "metrics.json").write_text(json.dumps(record, indent=1))
        profile.save(stage / "profile.yaml")
        table = format_table(record["vs_ground_truth"])
        note = (f"weights: RANDOM INIT (seed {seed}) - pretrained {model_name} weights are not in the local cache and "
                "the demo does not download, so depth and poses are not meaningful; the pipeline, sparsity and "
                "timing are real" if weights == "random" else f"weights: {weights}")
        write_report(stage / "report.png", f"saf3r demo: {model_name}, dense vs {args.profile}", note,
                     profile, scene.images, {"dense": dense.prediction.depth, "sparse": sparse.prediction.depth},
                     {"dense": dense.stats.seconds, "sparse": sparse.stats.seconds},
                     [f"sparsity {100 * sparse.stats.sparsity:.1f}% of global-attention FLOPs",
                      comparison.speedup_line, "", "vs ground truth:", table, "",
                      "sparse vs dense:", *(f"  {p}" for p in deviation_parts(comparison.deviation))],
                     ground_truth=scene.depth)
    print(f"saf3r demo: {model_name}, weights: {describe_weights(weights, seed)}")
    for result in results.values():
        print(f"  {result.stats.summary()}")
    print(f"  {comparison.speedup_line}")
    print(f"  sparse vs dense: {', '.join(deviation_parts(comparison.deviation))}")
    print("  vs ground truth:")
    print("\n".join(f"    {line}" for line in table.splitlines()))
    print(f"  wrote {Path(args.out)}/: report.png, metrics.json, profile.yaml, scene/, dense/, sparse/")
    return 0
