"""Measure the latency table of this GPU for ``saf3r profile --budget time`` (:mod:`saf3r_adapters.profiling.latency`).

Every spec of :func:`saf3r_adapters.profiling.latency.table_specs` runs on one global layer of VGGT size (16 heads of dim
64, bf16, 64 frames of a 28×37 patch grid + 5 special tokens: N = 66,624) with the fast kernels, timed with CUDA
events after a first call (Triton compile and autotune, recorded apart as ``first_call_s``): the median of
``--repeats`` calls, as a multiple of dense SDPA's time on the same q/k/v, and for ``dino_topk`` the per-input
index and key-list build. Progress goes to stderr, one line per spec. Usage, from the repo root on the GPU::

    PYTHONPATH=. python benchmarks/latency_table.py --out latency.json

The table for a card saf3r ships goes to ``saf3r_adapters/profiling/latency_tables/latency-<device>.json`` (the name this
script prints); elsewhere, ``saf3r profile --budget time`` measures and caches one on first use.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import torch

from saf3r_adapters.profiling import latency
from saf3r_adapters.profiling.latency import SHIPPED_DIR, device_name, measure_latency_table, table_file


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="the JSON table to write")
    parser.add_argument("--repeats", type=int, default=7, help="timed calls per spec (median; default 7)")
    parser.add_argument("--backend", default="auto", choices=["auto", "fast", "reference"])
    parser.add_argument("--kinds", nargs="+", default=None, metavar="KIND",
                        help="measure only these kernel kinds (default: all of table_specs()); kinds left out are "
                             "left out of time-budgeted searches, e.g. dino_topk while its first compile stalls")
    parser.add_argument("--device", default="cuda",
                        help="cuda (default), or cpu: the small CPU table, a smoke test of this script")
    args = parser.parse_args(argv)
    if args.device.startswith("cuda") and not torch.cuda.is_available():
        raise SystemExit("latency_table.py measures a GPU and there is none here (--device cpu: a smoke test)")
    start = time.perf_counter()
    specs = [spec for spec in latency.table_specs() if args.kinds is None or spec.kind in args.kinds]
    if not specs:
        raise SystemExit(f"--kinds {' '.join(args.kinds)}: none of the measured kinds "
                         f"({', '.join(sorted({s.kind for s in latency.table_specs()}))})")
    table = measure_latency_table(args.device, repeats=args.repeats, backend=args.backend, specs=specs,
                                  progress=True)
    path = table.save(args.out)
    seconds = time.perf_counter() - start
    print(f"wrote {path} ({len(table.entries)} specs, dense {table.dense_s * 1e3:.2f} ms, {seconds:.0f} s in all); "
          f"to ship it: {SHIPPED_DIR.relative_to(Path.cwd()) if SHIPPED_DIR.is_relative_to(Path.cwd()) else SHIPPED_DIR}"
          f"/{table_file(device_name(args.device))}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
