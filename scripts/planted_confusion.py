"""Planted-structure study: the profiler's confusion matrix (planted head type × chosen kernel kind) and the DINO
Top-K index-source comparison, on synthetic Q/K/V (saf3r_adapters.profiling.synthetic).

    python scripts/planted_confusion.py                      # sparsity 0.85, gaps 30 and 10
    python scripts/planted_confusion.py --sparsity 0.75 --gap 30 --seeds 0 1 2
    python scripts/planted_confusion.py --no-sources         # confusion matrices only
"""
from __future__ import annotations

import argparse
import collections

from saf3r_adapters.profiling.synthetic import (FAMILY_OF_KIND, FAMILY_OF_TYPE, HEAD_TYPES, confusion, family_accuracy,
                                      mixed_head_types, planted_scene, profile_planted, source_study)

KIND_ORDER = ("anchor_frame", "own_frame", "broadcast_anchor", "qprobe_topk", "dino_topk", "stride")


def print_confusion(table: dict[str, collections.Counter]) -> None:
    kinds = list(KIND_ORDER) + sorted({k for c in table.values() for k in c} - set(KIND_ORDER))
    width = max(len(k) for k in kinds)
    print(" " * 16 + " ".join(k.rjust(width) for k in kinds))
    for planted in HEAD_TYPES:
        if planted in table:
            row = table[planted]
            print(f"{planted:>15} " + " ".join(str(row.get(k, 0)).rjust(width) for k in kinds)
                  + f"   (family: {FAMILY_OF_TYPE[planted]})")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sparsity", type=float, default=0.85)
    parser.add_argument("--gap", type=float, nargs="+", default=[30.0, 10.0],
                        help="logit margin of the planted structure (smaller = leakier heads)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0], help="one scene per seed, profiled together")
    parser.add_argument("--layers", type=int, default=2)
    parser.add_argument("--heads-per-type", type=int, default=2)
    parser.add_argument("--frames", type=int, default=16)
    parser.add_argument("--grid", type=int, nargs=2, default=[8, 8])
    parser.add_argument("--no-sources", action="store_true", help="skip the DINO index-source comparison")
    args = parser.parse_args(argv)

    types = mixed_head_types(args.layers, args.heads_per_type)
    for gap in args.gap:
        scenes = [planted_scene(types, num_frames=args.frames, grid=tuple(args.grid), gap=gap, seed=seed)
                  for seed in args.seeds]
        profile = profile_planted(scenes, args.sparsity)
        search = profile.search
        print(f"\n== gap {gap}: sparsity target {args.sparsity}, achieved {search['sparsity']:.4f}, baseline "
              f"{search['baseline']}, {len(scenes)} scene(s) of {args.frames} frames {args.grid[0]}x{args.grid[1]}")
        print_confusion(confusion(profile, types))
        print(f"family accuracy: {family_accuracy(profile, types):.3f}   (families: "
              + ", ".join(f"{k}->{v}" for k, v in FAMILY_OF_KIND.items()) + ")")
        chosen, baseline = search["nmse"]["chosen"], search["nmse"]["baseline"]
        for layer, (c, b) in enumerate(zip(chosen, baseline)):
            print(f"layer {layer}: mean NMSE chosen {sum(c) / len(c):.3g} vs uniform baseline {sum(b) / len(b):.3g}")

    if not args.no_sources:
        print("\n== dino_topk(topk=4) index source on correspondence heads (mean NMSE; gap 12)")
        print(f"{'qk_noise':>9} {'dino_noise':>10} {'dino':>10} {'qk_first':>10} {'qk_own':>10}")
        corr = mixed_head_types(2, 2, types=("correspondence",))
        for qk_noise in (0.0, 1.5, 3.0):
            for dino_noise in (0.5, 1.0, 1.5, 2.0):
                scene = planted_scene(corr, num_frames=args.frames, grid=tuple(args.grid), gap=12.0,
                                      dino_noise=dino_noise, qk_noise=qk_noise, seed=args.seeds[0])
                r = source_study(scene)
                print(f"{qk_noise:>9} {dino_noise:>10} {r['dino']:>10.3g} {r['qk_first']:>10.3g} {r['qk_own']:>10.3g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
