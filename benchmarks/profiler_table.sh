#!/usr/bin/env bash
# One device run for BENCHMARKS.md's profiler section: this card's latency table (for the time budget; shipped under
# saf3r_adapters/profiling/latency_tables/), then `saf3r profile`'s search on the random-init VGGT, SCENES scenes of
# 128 frames at 518x518 (default 10), timed by benchmarks/profile_bench.py under its default budget (auto: time on
# the GPU). The table measured here is the one the search uses (put where saf3r caches tables), unless saf3r ships
# one for the card. From the repo root on the GPU machine:
#     bash benchmarks/profiler_table.sh "$OUT" [SCENES] [SECONDS_FOR_THE_PROFILER] [profile_bench.py options...]
set -uo pipefail
out=${1:?usage: profiler_table.sh OUT_DIR [SCENES] [SECONDS] [OPTIONS...]}
scenes=${2:-10}
limit=${3:-480}
shift $(( $# < 3 ? $# : 3 ))
mkdir -p "$out"
export PYTHONUNBUFFERED=1 PYTHONPATH=.:.upstream SAF3R_CACHE_DIR="$out/cache"
# One Python start (torch and CUDA) for both paths: where the search caches this card's table, and the shipped one.
IFS=$'\t' read -r table shipped < <(python -c "from saf3r_adapters.profiling.latency import SHIPPED_DIR, cache_dir, device_name, table_file
name = table_file(device_name('cuda'))
print(cache_dir() / name, SHIPPED_DIR / name if (SHIPPED_DIR / name).is_file() else '', sep='\t')")
mkdir -p "$SAF3R_CACHE_DIR"
if [ -n "$shipped" ]; then  # the search uses the shipped table whatever is measured: do not spend the time
    echo "profiler_table: saf3r ships $shipped for this card; not measuring one" | tee -a "$out/profiler.log"
else
    timeout 100 python benchmarks/latency_table.py --out "$table" 2>&1 | tee -a "$out/profiler.log"
fi
# The log keeps the progress and the per-scene lines: warnings' source lines (indented) and the summary JSON printed
# to stdout (indented, between lone braces; profile_bench.json has it) are left out.
timeout "$limit" python benchmarks/profile_bench.py --out "$out/vggt" --model vggt --weights random \
    --scenes "$scenes" --frames 128 "$@" 2>&1 | grep -v -e '^ ' -e '^[{}]$' | tee -a "$out/profiler.log"
