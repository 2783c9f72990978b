#!/usr/bin/env bash
# One device run for BENCHMARKS.md's end-to-end table: dense and saf3r (original profiles) at 500 frames for VGGT,
# π³ and DA3-Giant in one process per model, each configuration warmed up first; saf3r alone at the long lengths
# (VGGT 1000 frames, DA3-Giant 700): their peak memory against an 80 GB card. From the repo root on the GPU
# machine, with the upstream sources and seed profiles in .upstream/ (see BENCHMARKS.md):
#     bash benchmarks/e2e_table.sh "$OUT"
# Writes e2e_<model>.json (+ .png) and e2e.log into the folder given. PYTORCH_CUDA_ALLOC_CONF is left unset.
set -uo pipefail
out=${1:?usage: e2e_table.sh OUT_DIR}
mkdir -p "$out"
export PYTHONUNBUFFERED=1
unset PYTORCH_CUDA_ALLOC_CONF
common=(--warmup-frames 500 --dense-warmup-frames 100 --configs dense saf3r --dense-max-frames 500
        --upstream-max-frames 0 --upstream-path .upstream --run-timeout 200)
python benchmarks/e2e_bench.py --out "$out/e2e_vggt.json" --models vggt --frames 500 1000 "${common[@]}" \
    --budget 200 2>&1 | tee -a "$out/e2e.log"
python benchmarks/e2e_bench.py --out "$out/e2e_da3.json" --models da3-giant --frames 500 700 "${common[@]}" \
    --budget 150 2>&1 | tee -a "$out/e2e.log"
python benchmarks/e2e_bench.py --out "$out/e2e_pi3.json" --models pi3 --frames 500 "${common[@]}" \
    --budget 165 2>&1 | tee -a "$out/e2e.log"
