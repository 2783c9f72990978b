"""The built-in profiles load by name and fit the architectures they name."""
import re

import pytest
import torch

import saf3r_adapters as saf3r
from saf3r_adapters.core.registry import get_registry
from saf3r_kernels import Dense, Skip, oracle


def builtin_names():
    return sorted(saf3r.builtin_profiles())


def test_every_installed_adapter_ships_its_baselines():
    names = builtin_names()
    for adapter_name, expected in {"vggt": "vggt-stride-0.85", "pi3": "pi3-stride-0.85", "da3": "da3-small-stride-0.85"}.items():
        if adapter_name in get_registry().adapters:
            assert expected in names


@pytest.mark.parametrize("name", builtin_names())
def test_builtin_profile_fits_its_architecture(name):
    profile = saf3r.load_profile(name)
    adapter = get_registry().adapter(profile.adapter)
    try:
        adapter.require_upstream()
    except saf3r.Saf3rError as exc:
        pytest.skip(str(exc))
    model = adapter.build(profile.model, "random", device="meta")
    sites = adapter.global_sites(model)
    profile.check_model(adapter, sites, adapter.model_identity(model))
    # The stated reference input is the model's reference layout; at it, recompute the sparsity two ways.
    stated = re.fullmatch(r"(\d+) frames of (\d+)x(\d+)", profile.provenance["reference_input"])
    frames, h, w = map(int, stated.groups())
    assert adapter.reference_image_hw[profile.model] == (h, w)
    layout = adapter.reference_layout(profile.model, frames)
    # From the kernels' FLOP counts (what the script records, rounded to 4 decimals) ...
    assert profile.sparsity(layout, sites[0].head_dim) == pytest.approx(profile.provenance["sparsity_at_reference"],
                                                                        abs=5e-5)
    # ... and from the keys every head attends by the kinds' definitions (the oracle's masks; the FLOP count may
    # only overstate the kept keys), which must reach the target.
    assert exact_sparsity(profile, layout) >= profile.provenance["target_sparsity"]


def exact_sparsity(profile, layout) -> float:
    """Share of the dense query·key pairs the profile's heads skip on ``layout``."""
    rows = torch.zeros(1, dtype=torch.long)
    kept, cache = 0.0, {}
    for spec in (s for heads in profile.layers for s in heads):
        if spec not in cache:
            if isinstance(spec, Skip):
                cache[spec] = 0.0
            elif isinstance(spec, Dense) or spec.kind in ("stride", "anchor_frame"):
                # every query attends the same keys: one row's mask (all rows would be N² bools)
                cache[spec] = oracle.allowed_keys(spec, layout, None, None, rows).sum().item() / layout.num_tokens
            else:
                pytest.fail(f"built-in profile uses {spec.kind}, which this test cannot count (input-dependent keys)")
        kept += cache[spec]
    return 1.0 - kept / (profile.num_layers * profile.num_heads)
