"""How well a latency table predicts measured end-to-end global-attention time (issue 10 item 3: a cost model that
matches run time). Arithmetic on measured numbers, no GPU.

For every model and S of ``e2e_bench.py`` JSON files where dense and saf3r ran in the same file, with the profile
saf3r ran (the path the run recorded, or ``--profile MODEL=PATH``; checked against the kernel counts the run
recorded) and the model's token layout at the JSON's image size::

    dense kernels   = layers x LatencyTable.dense_time(layout, heads, head_dim)
    module rest     = dense's measured global-attention time - dense kernels     (projections, q/k norms, RoPE)
    saf3r predicted = LatencyTable.forward_time(profile.layers, layout, head_dim) + module rest

and ``measured / predicted`` for saf3r. The rest is taken from dense, so the check is only as good as the table's
dense rate for that model: a model whose upstream attention does not run at the table's dense rate (π³ pins
torch's flash backend, the table times torch's default, cuDNN on Hopper) gets a rest that is not projections alone,
which the output flags by ``dense_kernels / dense measured`` far from 1 minus the projections' share. Usage::

    python benchmarks/cost_model_check.py --out check.json benchmarks/results/h200-2026-12-16-run4/e2e_*.json
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_TABLE = ROOT / "saf3r_adapters" / "profiling" / "latency_tables" / "latency-nvidia-h200.json"


def check_row(table, profile, layout, dense: dict, sparse: dict) -> dict:
    """The prediction for one model at one S from its dense and saf3r run records (``e2e_bench.py``'s ``runs``)."""
    heads, dim = profile.num_heads, profile.resolved_head_dim()
    dense_kernels = len(profile.layers) * table.dense_time(layout, heads, dim)
    rest = dense["global_attention_s"] - dense_kernels
    kernels = table.forward_time(profile.layers, layout, dim)
    predicted = kernels + rest
    return {"frames": sparse["frames"], "tokens": layout.num_tokens, "dense_measured_s": dense["global_attention_s"],
            "dense_kernels_s": dense_kernels, "module_rest_s": rest,
            "dense_kernels_share": dense_kernels / dense["global_attention_s"],
            "saf3r_kernels_s": kernels, "saf3r_predicted_s": predicted,
            "saf3r_measured_s": sparse["global_attention_s"],
            "measured_over_predicted": sparse["global_attention_s"] / predicted}


def rows(data: dict, profile_for, table, layout_for) -> list[dict]:
    """One row per saf3r configuration and S with a dense run at the same S in the same file."""
    out = []
    for name, entry in data.get("models", {}).items():
        runs = [r for r in entry.get("runs", []) if r.get("status") == "ok"]
        for sparse in runs:
            recorded = entry.get("configs", {}).get(sparse["config"], {})
            dense = next((r for r in runs if r["config"] == "dense" and r["frames"] == sparse["frames"]), None)
            if "profile" not in recorded or dense is None:
                continue
            profile = profile_for(name, recorded)
            layout = layout_for(name, entry["image_hw"], sparse["frames"])
            out.append({"model": name, "config": sparse["config"],
                        **check_row(table, profile, layout, dense, sparse)})
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="+", help="e2e_bench.py JSON files")
    parser.add_argument("--out", help="JSON file to write the rows to")
    parser.add_argument("--table", default=str(DEFAULT_TABLE), help="latency table (default: the shipped H200 one)")
    parser.add_argument("--profile", action="append", default=[], metavar="MODEL=PATH",
                        help="where the profile saf3r ran for MODEL is here (default: the path the run recorded, "
                             "from the repo root)")
    args = parser.parse_args(argv)

    from saf3r_adapters import load_profile
    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.core.registry import get_registry
    from saf3r_adapters.profiling.latency import LatencyTable

    try:
        given = dict(item.split("=", 1) for item in args.profile)
    except ValueError:
        print(f"cost_model_check: --profile takes MODEL=PATH, got {args.profile}", file=sys.stderr)
        return 2
    registry = get_registry()

    def profile_for(model: str, recorded: dict):
        # The run's own profile (its path as the device saw it, from the repo root) unless --profile names where
        # it is here; the kernel counts the run recorded must match, or it is not the profile that ran.
        path = given.get(model) or str(ROOT / recorded["profile"])
        profile = load_profile(path)
        if "kernel_counts" in recorded and dict(profile.counts()) != recorded["kernel_counts"]:
            raise Saf3rError(f"{model}: {path} is not the profile the run used (its kernel counts differ)")
        return profile

    def layout_for(model: str, image_hw, frames: int):
        adapter = registry.adapter_for_model_name(model)
        if tuple(image_hw) != tuple(adapter.reference_image_hw[model]):
            raise Saf3rError(f"{model}: the run's images are {image_hw}, the reference layout's "
                             f"{adapter.reference_image_hw[model]}")
        return adapter.reference_layout(model, frames)

    try:
        table = LatencyTable.load(args.table)
        found = []
        for path in args.results:
            try:
                data = json.loads(Path(path).read_text())
            except (OSError, json.JSONDecodeError) as exc:
                raise Saf3rError(f"{path}: {exc}") from None
            card, table_card = data.get("meta", {}).get("card"), table.measured.get("card")
            if card and table_card and card != table_card:  # a table prices the card it was measured on only
                raise Saf3rError(f"{path}: the run was on {card}, the table {args.table} was measured on "
                                 f"{table_card}")
            found += [{"file": str(path), **row} for row in rows(data, profile_for, table, layout_for)]
    except Saf3rError as exc:
        print(f"cost_model_check: {exc}", file=sys.stderr)
        return 2
    if not found:
        print("cost_model_check: no model with both a dense and a saf3r run at the same S", file=sys.stderr)
        return 2
    for row in found:
        print(f"{row['model']} {row['config']} S={row['frames']}: dense measured {row['dense_measured_s']:.2f} s, "
              f"its kernels by the table {row['dense_kernels_s']:.2f} s ({row['dense_kernels_share']:.0%}); "
              f"saf3r predicted {row['saf3r_predicted_s']:.2f} s ({row['saf3r_kernels_s']:.2f} s kernels and index "
              f"+ {row['module_rest_s']:.2f} s rest), measured {row['saf3r_measured_s']:.2f} s: "
              f"{row['measured_over_predicted']:.2f}x")
    if args.out:
        table_path = Path(args.table).resolve()
        shown = table_path.relative_to(ROOT) if table_path.is_relative_to(ROOT) else table_path
        Path(args.out).write_text(json.dumps({"table": str(shown), "rows": found}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
