"""The built-in profiles load by name and fit the architectures they name."""
import pytest

import saf3r_adapters as saf3r
from saf3r_adapters.core.registry import get_registry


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
    profile.check_model(adapter, adapter.global_sites(model), adapter.model_identity(model))
    assert profile.provenance["sparsity_at_reference"] >= profile.provenance["target_sparsity"]
