"""``saf3r profile``: search each global-attention head's kernel on calibration images and write a profile."""
from __future__ import annotations

NAME = "profile"
HELP = ("profile a model's global-attention heads on calibration images (per-head NMSE under the FLOP or measured-"
        "time budget of a uniform stride at the target sparsity) and write a saf3r profile")

def add_arguments(parser) -> None:
    parser.add_argument("--model", required=True, help="model name, e.g. vggt, pi3, da3-small (see `saf3r adapters`)")
    parser.add_argument("--weights", default=None,
                        help="Hugging Face Hub id, local checkpoint path, or 'random' (default: the model's "
                             "published weights, as in `saf3r run`)")
    parser.add_argument("--seed", type=int, default=None,
                        help="seed of random-init weights (default: 0); the same command chooses the same heads")
    parser.add_argument("--calib", nargs="+", required=True, metavar="DIR",
                        help="calibration directories: image folders, ETH3D scenes or an ETH3D root")
    parser.add_argument("--sparsity", type=float, default=0.85, help="target sparsity (default: 0.85)")
    parser.add_argument("--budget", choices=["auto", "flops", "time"], default="auto",
                        help="what no head may exceed the uniform-stride baseline in: FLOPs, or run time estimated "
                             "from the device's measured latency table (measured and cached on first use if saf3r "
                             "ships none for the device); auto: time on a CUDA device, flops elsewhere "
                             "(default: auto)")
    parser.add_argument("--latency-table", metavar="FILE", default=None,
                        help="latency table to use instead of the device's (JSON from benchmarks/latency_table.py)")
    parser.add_argument("--frames", type=int, default=128,
                        help="at most this many frames per scene, sampled uniformly (default: 128)")
    parser.add_argument("--resolution", type=int, default=None,
                        help="processing resolution of the model's preprocessing, as in `saf3r run` (what it "
                             "means: `saf3r adapters`; default: the model's own)")
    parser.add_argument("--out", required=True, help="output profile (YAML; created with its parent folders)")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing --out file (never one of the inputs)")
    parser.add_argument("--device", default=None, help="torch device (default: cuda if available, else cpu)")
    parser.add_argument("--dtype", choices=["auto", "fp32", "bf16", "fp16"], default="auto",
                        help="autocast dtype of the forward (default: bf16 on CUDA, fp32 on CPU)")
    parser.add_argument("--backend", choices=["auto", "reference", "fast"], default="auto",
                        help="kernel backend for the candidates (default: auto)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args) -> int:
    import torch

    from saf3r_adapters.cli.common import announce_weights
    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.core.registry import get_registry
    from saf3r_adapters.profiling.calibration import load_calibration
    from saf3r_adapters.profiling.latency import LatencyTable
    from saf3r_adapters.profiling.profiler import profile_model
    from saf3r_adapters.running.inference import describe_weights, dtype_name
    from saf3r_adapters.running.outputs import output_file
    from saf3r_adapters.running.session import RunSession

    if args.frames < 1:
        raise Saf3rError(f"--frames must be >= 1, got {args.frames}")
    with output_file(args.out, args.overwrite, inputs=args.calib) as temp:
        session = RunSession(args.model, args.weights, device=args.device, dtype=args.dtype, backend=args.backend,
                             seed=args.seed)
        get_registry().adapter_for_model_name(args.model)  # an unknown model fails first
        session.load()
        adapter, model, weights, seed = session.adapter, session.model, session.weights, session.seed
        announce_weights(args, weights, seed)
        scenes = load_calibration(adapter, model, args.calib, args.frames, args.resolution)
        latency = LatencyTable.load(args.latency_table) if args.latency_table else None
        autocast = None if session.dtype == torch.float32 else session.dtype
        profile = profile_model(model, scenes, sparsity=args.sparsity, adapter=adapter, progress=not args.no_progress,
                                backend=session.backend, autocast_dtype=autocast, description=scenes.description,
                                budget=args.budget, latency=latency)
        profile.provenance.update(weights=weights, pretrained=weights != "random", seed=seed,
                                  device=str(session.device), dtype=dtype_name(session.dtype), command="saf3r profile")
        profile.save(temp)
    path = args.out
    search = profile.search
    cost = search["cost"]
    time_cost = (f", estimated time {cost['time']['profile']:.3f} of dense (baseline {cost['time']['baseline']:.3f})"
                 if cost["time"] else ", no time estimate (no latency table for this device)")
    measured = cost.get("measured")
    if measured:
        time_cost += (f", measured global attention {measured['profile']:.3g} s (baseline {measured['baseline']:.3g} "
                      "s)")
    print(f"wrote {path}: {profile.model}, {profile.num_layers} global layers x {profile.num_heads} heads, "
          f"sparsity {search['sparsity']:.3f} (target {search['sparsity_target']}) on "
          f"{search['layout']['num_frames']} frames, {search['budget']} budget: "
          f"FLOPs {cost['flops']['profile']:.3f} of dense (baseline {cost['flops']['baseline']:.3f}){time_cost}; "
          f"weights: {describe_weights(weights, seed)}")
    return 0
