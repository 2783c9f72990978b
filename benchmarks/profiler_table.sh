#!/usr/bin/env bash
# One device run for BENCHMARKS.md's profiler section: this card's latency table (for --budget time; shipped under
# saf3r_adapters/profiling/latency_tables/), then `saf3r profile`'s search on the random-init VGGT, SCENES scenes of
# 128 frames at 518x518 (default 10), timed by benchmarks/profile_bench.py. From the repo root on the GPU machine:
#     bash benchmarks/profiler_table.sh "$OUT" [SCENES] [SECONDS_FOR_THE_PROFILER]
set -uo pipefail
out=${1:?usage: profiler_table.sh OUT_DIR [SCENES] [SECONDS]}
scenes=${2:-10}
limit=${3:-480}
mkdir -p "$out"
export PYTHONUNBUFFERED=1 PYTHONPATH=.:.upstream
timeout 100 python benchmarks/latency_table.py --out "$out/latency-card.json" 2>&1 | tee -a "$out/profiler.log"
timeout "$limit" python benchmarks/profile_bench.py --out "$out/vggt" --model vggt --weights random \
    --scenes "$scenes" --frames 128 2>&1 | grep -v '^ ' | tee -a "$out/profiler.log"
