#!/usr/bin/env bash
# Builds .upstream/, the folder the device benchmarks put on sys.path (`--upstream-path .upstream`) and `run` carries
# (`carry: [".upstream"]`): the device machine cannot download, and only the checkout travels. It holds the upstream
# packages the benchmarks import (vggt and pi3 from their source trees, depth_anything_3 with omegaconf and addict
# from .venv, where scripts/setup.sh installed them) and the paper's seed profiles. About 3 MB.
#     bash benchmarks/make_carry.sh [SHARED]      # SHARED: the folder with upstream/ and reference/ (default: ../shared beside the checkout)
set -euo pipefail
shared=${1:-}
if [[ -d "$shared" ]]; then shared=$(cd "$shared" && pwd); fi  # named from the caller's folder, used from the checkout
cd "$(dirname "$0")/.."
shared=${shared:-../shared}
dest=.upstream
fail() { echo "make_carry: $*" >&2; exit 2; }
[[ -d "$shared/upstream" ]] || fail "$shared/upstream not found (name the folder that holds upstream/ and reference/)"
compgen -G "$shared/reference/seed-profiles/*.json" >/dev/null || fail "no $shared/reference/seed-profiles/*.json found"
[[ -x .venv/bin/python ]] || fail ".venv not found: run scripts/setup.sh first (it installs depth-anything-3)"
sources=()
for package in vggt/vggt pi3/pi3; do
    [[ -d "$shared/upstream/$package" ]] || fail "$shared/upstream/$package not found"
    sources+=("$shared/upstream/$package")
done
# The installed packages' folders, found by import (no network here or on the device).
for module in depth_anything_3 omegaconf addict; do
    folder=$(.venv/bin/python -c "import $module; print(list($module.__path__)[0])" 2>/dev/null) \
        || fail "$module is not installed in .venv: run scripts/setup.sh first"
    sources+=("$folder")
done
rm -rf "$dest.part" && mkdir -p "$dest.part/seed-profiles"  # built aside and swapped in: a failure leaves the old one
for source in "${sources[@]}"; do
    cp -r "$source" "$dest.part/"
done
cp "$shared"/reference/seed-profiles/*.json "$dest.part/seed-profiles/"
find "$dest.part" -name __pycache__ -prune -exec rm -rf {} +
rm -rf "$dest" && mv "$dest.part" "$dest"
echo "make_carry: $dest/ holds $(ls "$dest" | tr '\n' ' ')($(du -sh "$dest" | cut -f1))"
