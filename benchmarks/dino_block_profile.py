"""A profile with every token-mode DINO Top-K head switched to block mode, everything else as it was.

For measuring the formulation ``benchmarks/dino_formulations.py`` found to keep token mode's NMSE (issue 9 item 3)
end to end, against the profile it came from: run both through ``e2e_bench.py --profile original=IN block=OUT``.
Takes what ``load_profile`` takes without a model: a saf3r YAML or original-SAF3R JSON path, a built-in name. Usage::

    python benchmarks/dino_block_profile.py .upstream/seed-profiles/da3-giant.json $R/da3-giant-block64.yaml --block 64
"""
from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from saf3r_adapters.core.loading import load_profile
from saf3r_adapters.core.profile import Profile
from saf3r_kernels import DinoTopK


def to_block_mode(profile: Profile, block: int) -> tuple[Profile, int]:
    """``(profile with its token-mode DinoTopK heads in block mode of ``block`` queries, heads switched)``."""
    switched = 0
    layers = []
    for heads in profile.layers:
        row = []
        for spec in heads:
            if isinstance(spec, DinoTopK) and spec.mode == "token":
                spec, switched = dataclasses.replace(spec, mode="block", block=block), switched + 1
            row.append(spec)
        layers.append(tuple(row))
    provenance = {**profile.provenance, "dino_block_profile": {"block": block, "heads_switched": switched}}
    return dataclasses.replace(profile, layers=layers, provenance=provenance), switched


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source", help="a saf3r YAML profile or an original-SAF3R JSON one (what load_profile takes)")
    parser.add_argument("out", type=Path, help="the YAML profile to write")
    parser.add_argument("--block", type=int, default=64, help="patch queries per block (default 64)")
    args = parser.parse_args(argv)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    profile, switched = to_block_mode(load_profile(args.source), args.block)
    profile.save(args.out)
    print(f"{args.out}: {switched} DINO Top-K heads in block mode (block {args.block})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
