#!/usr/bin/env bash
# Creates .venv with a CPU torch, saf3r (editable, dev extras) and the upstream packages that come from PyPI.
# Upstream depth-anything-3 and uniception are installed --no-deps: their declared dependencies pull a CUDA torch,
# xformers and open3d, none of which the model code needs.
#
# SAF3R_UPSTREAM=DIR also installs the upstream packages that are not on PyPI from local source trees, --no-deps:
# DIR/vggt, DIR/pi3 and DIR/map-anything (clones of facebookresearch/vggt, yyfz/Pi3, facebookresearch/map-anything
# at the commits the README names); a missing one is skipped with a note.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m venv .venv
PIP=".venv/bin/python -m pip"
$PIP install -q --upgrade pip
$PIP install -q "torch==2.13.0"          # CPU build (the device machines bring their own CUDA torch)
$PIP install -q -e ".[dev]"
# MapAnything's multi-view transformer lives in uniception (on PyPI); --no-deps keeps torchvision, torchaudio,
# rerun-sdk, timm etc. out: the transformer needs only jaxtyping.
$PIP install -q --no-deps "uniception==0.1.7" jaxtyping wadler-lindig

if [[ -n "${SAF3R_UPSTREAM:-}" ]]; then
    # Built from a writable copy: setuptools writes egg-info into the source tree, which may be read-only or shared.
    copy="$(mktemp -d)"
    trap 'rm -rf "$copy"' EXIT
    for name in vggt pi3 map-anything; do
        if [[ -d "$SAF3R_UPSTREAM/$name" ]]; then
            cp -r "$SAF3R_UPSTREAM/$name" "$copy/$name" && chmod -R u+w "$copy/$name"
            echo "setup: installing $name from $SAF3R_UPSTREAM/$name (--no-deps)"
            # Upstream packaging prints setuptools warnings of its own; only errors are shown.
            $PIP install -q --no-deps "$copy/$name" 2>/dev/null || $PIP install -q --no-deps "$copy/$name"
        else
            echo "setup: $SAF3R_UPSTREAM/$name not found; the $name adapter's tests will skip"
        fi
    done
fi
# Last: pip checks the installed set after each install, and depth-anything-3 (--no-deps) would make every later one
# print a page of "requires ... which is not installed".
$PIP install -q --no-deps "depth-anything-3==0.1.1"
