"""How far a measured end-to-end speed-up is from what its profile's arithmetic allows (issue 9, item 4).

For every model and S of ``e2e_bench.py`` JSON files where dense and saf3r ran in the same file, the *kept-FLOP
bound* is the speed-up saf3r would reach if its global-attention modules ran at dense's measured time scaled by
the profile's kept FLOP share, the rest of the forward and the DINO index as measured::

    bound = dense latency / (saf3r's non-global time + DINO index + dense's global-attention time x (1 - sparsity))

An upper bound for kernels that run at dense SDPA's per-FLOP rate: it also scales the q/k/v and output
projections, which sparsity does not reduce. Where a target speed-up is above the bound, the same profile with the
same non-global path cannot reach it at that rate. The script also gives what would: the non-global time (in dense
and saf3r alike) and the kept share (with the measured rest) at which the bound equals the target. Arithmetic on
measured numbers, no GPU; usage::

    python benchmarks/speedup_bound.py --out bound.json --target vggt=5.5 --target pi3=7.5 --target da3-giant=4.5 \\
        benchmarks/results/h200-2026-12-16-run1/e2e_vggt.json benchmarks/results/h200-2026-12-16-run4/e2e_*.json
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def bound_row(dense: dict, sparse: dict, target: float | None = None) -> dict:
    """The bound of one model at one S from its dense and saf3r run records (``e2e_bench.py``'s ``runs``)."""
    kept = 1.0 - sparse["sparsity"]
    index = sparse.get("dino_index_s") or 0.0
    rest = sparse["non_global_s"]
    dense_global = dense["global_attention_s"]
    ideal_global = dense_global * kept
    bound = dense["latency_s"] / (rest + index + ideal_global)
    measured = dense["latency_s"] / sparse["latency_s"]
    row = {"frames": sparse["frames"], "dense_s": dense["latency_s"], "saf3r_s": sparse["latency_s"],
           "speedup": measured, "kept_share": kept, "dense_global_s": dense_global,
           "saf3r_global_s": sparse["global_attention_s"], "ideal_global_s": ideal_global, "dino_index_s": index,
           "non_global_dense_s": dense["non_global_s"], "non_global_saf3r_s": rest,
           "bound": bound, "share_of_bound": measured / bound, "target": target}
    if target is not None:
        # (G + r) / (G k + i + r) = T, the non-global time r taken equal in dense and saf3r
        row["non_global_for_target_s"] = (dense_global - target * (ideal_global + index)) / (target - 1.0)
        # (G + r_d) / (G k + i + r_s) = T with the measured rests: the kept share k
        row["kept_share_for_target"] = (dense["latency_s"] / target - rest - index) / dense_global
        row["target_within_bound"] = bound >= target
    return row


def bound_rows(documents: list[dict], targets: dict[str, float]) -> list[dict]:
    """One :func:`bound_row` per model and S that has an ``ok`` dense and saf3r run in the same document."""
    rows = []
    for document in documents:
        card = document.get("meta", {}).get("card")
        for model, entry in document["models"].items():
            by_config: dict[tuple, dict] = {}
            for run in entry.get("runs", []):
                if run.get("status") == "ok":
                    by_config[(run["config"], run["frames"])] = run
            for (config, frames), sparse in sorted(by_config.items(), key=lambda item: item[0][1]):
                dense = by_config.get(("dense", frames))
                if config == "dense" or dense is None or sparse.get("sparsity") is None:
                    continue
                rows.append({"model": model, "config": config, "card": card,
                             **bound_row(dense, sparse, targets.get(model))})
    return rows


def table(rows: list[dict]) -> str:
    """The rows as a Markdown table (what BENCHMARKS.md quotes)."""
    lines = ["| model | configuration | S | dense | saf3r | speed-up | kept share | bound | reached | target | "
             "non-global for target | kept share for target |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        target = "–" if r["target"] is None else f"{r['target']:g}×"
        need_rest = "–" if r["target"] is None else (
            f"{r['non_global_for_target_s']:.2f} s" if r["non_global_for_target_s"] > 0 else "none (< 0)")
        need_kept = "–" if r["target"] is None else f"{r['kept_share_for_target']:.3f}"
        lines.append(f"| {r['model']} | {r['config']} | {r['frames']} | {r['dense_s']:.2f} s | {r['saf3r_s']:.2f} s | "
                     f"{r['speedup']:.2f}× | {r['kept_share']:.3f} | {r['bound']:.2f}× | {r['share_of_bound']:.0%} | "
                     f"{target} | {need_rest} | {need_kept} |")
    return "\n".join(lines)


def parse_target(text: str) -> tuple[str, float]:
    model, sep, value = text.partition("=")
    try:
        if not sep or not model:
            raise ValueError
        return model, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--target {text!r}: expected MODEL=SPEEDUP, e.g. vggt=5.5") from None


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+", type=Path, help="e2e_bench.py JSON files")
    parser.add_argument("--out", type=Path, help="write the rows as JSON here")
    parser.add_argument("--target", type=parse_target, action="append", default=[], metavar="MODEL=SPEEDUP",
                        help="a target speed-up to compare with the bound (repeatable)")
    args = parser.parse_args(argv)
    documents = []
    for path in args.files:
        try:
            documents.append(json.loads(path.read_text()))
        except (OSError, json.JSONDecodeError) as exc:
            print(f"speedup_bound: {path}: not a readable e2e_bench.py JSON ({exc})", file=sys.stderr)
            return 2
        if "models" not in documents[-1]:
            print(f"speedup_bound: {path}: not an e2e_bench.py JSON (no 'models')", file=sys.stderr)
            return 2
    rows = bound_rows(documents, dict(args.target))
    if not rows:
        print("speedup_bound: no model has a dense and a saf3r run at the same S in one file", file=sys.stderr)
        return 2
    print(table(rows))
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"inputs": [str(p) for p in args.files], "rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
