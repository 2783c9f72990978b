"""Writes the built-in profiles: the uniform-stride baseline at sparsity 0.85 for each released architecture.

These are the SAF3R profiler's starting point (uniform stride keeping special tokens and the anchor frame), not
profiled plans: saf3r cannot download weights or calibration data where it is built, and the original SAF3R
profiles carry no license to redistribute them. The stride is chosen on a reference input of 128 frames at each
model's reference input size (``Adapter.reference_image_hw``); architectures are built on the meta device (no weights).

    python scripts/make_builtin_profiles.py          # needs the upstream packages of the models it writes
"""
from __future__ import annotations

import sys
from pathlib import Path

import saf3r_adapters as saf3r
from saf3r_adapters.core.profile import provenance
from saf3r_adapters.profiling.profiler import baseline_stride
from saf3r_adapters.core.registry import get_registry

SPARSITY = 0.85
FRAMES = 128
MODELS = {"vggt": "vggt", "pi3": "pi3", "da3-small": "da3", "da3-base": "da3", "da3-large": "da3", "da3-giant": "da3"}
"""Model name → adapter of the profiles written."""
ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    registry = get_registry()
    for name, adapter_name in MODELS.items():
        adapter = registry.adapter(adapter_name)
        try:
            adapter.require_upstream()
        except saf3r.Saf3rError as exc:
            print(f"skip {name}: {exc}", file=sys.stderr)
            continue
        model = adapter.build(name, "random", device="meta")
        layout = adapter.reference_layout(name, FRAMES)
        image_hw = adapter.reference_image_hw[name]
        sites = adapter.global_sites(model)
        stride = baseline_stride(layout, sites[0].head_dim, SPARSITY)
        profile = saf3r.uniform_profile(model, "stride", adapter=adapter, **stride.params())
        profile.provenance = provenance(
            "scripts/make_builtin_profiles.py: uniform-stride baseline (not a profiled plan)",
            target_sparsity=SPARSITY, reference_input=f"{FRAMES} frames of {image_hw[0]}x{image_hw[1]}",
            sparsity_at_reference=round(profile.sparsity(layout, sites[0].head_dim), 4))
        package_dir = Path(sys.modules[type(adapter).__module__].__file__).parent
        path = profile.save(package_dir / "profiles" / f"{name}-stride-{SPARSITY:.2f}.yaml")
        print(f"{path.relative_to(ROOT)}: stride {stride.stride}, sparsity {profile.provenance['sparsity_at_reference']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
