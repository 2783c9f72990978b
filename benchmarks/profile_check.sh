#!/usr/bin/env bash
# Issue 10 item 6: a profile made by `saf3r profile` (or profile_bench.py) against the uniform-stride baseline it was
# searched under and against the original SAF3R profile, end to end on the GPU: one e2e_bench.py process per S (each
# warmed up at its own S), the three saf3r configurations timed in it. From the repo root on the GPU machine:
#     bash benchmarks/profile_check.sh OUT_DIR PROFILE [MODEL] [S...]      # default vggt, S = 300 500
# Writes e2e_profiles_<S>.json (+ .png) and profile_check.log into OUT_DIR. PYTORCH_CUDA_ALLOC_CONF is left unset.
# $PROFILE_CHECK_OPTIONS goes to e2e_bench.py as more options (the CPU test: "--tiny --device cpu").
set -uo pipefail
out=${1:?usage: profile_check.sh OUT_DIR PROFILE [MODEL] [S...]}
profile=${2:?usage: profile_check.sh OUT_DIR PROFILE [MODEL] [S...]}
model=${3:-vggt}
shift $(( $# < 3 ? $# : 3 ))
sizes=("${@:-300 500}")
mkdir -p "$out"
export PYTHONUNBUFFERED=1
unset PYTORCH_CUDA_ALLOC_CONF
# The baseline the search priced every candidate against, as a uniform profile spec (search.candidates[0]).
baseline=$(python - "$profile" <<'PY'
import sys
from saf3r_adapters.core.profile import Profile
kernel = dict(Profile.load(sys.argv[1]).search["candidates"][0]["kernel"])
print("uniform:" + ",".join([kernel.pop("kind")] + [f"{k}={v}" for k, v in kernel.items()]))
PY
) || { echo "profile_check: cannot read the baseline of $profile" | tee -a "$out/profile_check.log"; exit 2; }
echo "profile_check: $profile, baseline $baseline" | tee -a "$out/profile_check.log"
for s in ${sizes[@]}; do
    python benchmarks/e2e_bench.py --out "$out/e2e_profiles_$s.json" --models "$model" --frames "$s" \
        --warmup-frames "$s" --configs saf3r --upstream-path .upstream --run-timeout 200 --budget 280 \
        ${PROFILE_CHECK_OPTIONS:-} \
        --profile "made=$profile" "original=.upstream/seed-profiles/$model.json" "baseline=$baseline" \
        2>&1 | tee -a "$out/profile_check.log"
done
