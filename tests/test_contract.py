"""The adapter contract (saf3r_adapters.testing) for every registered adapter with a tiny model — built-in ones
(skipped with their install command when the upstream package is missing) and a third-party package, ``saf3r_toy``
(tests/thirdparty), found through its own ``saf3r.adapters`` entry point. Also checks that the contract fails
adapters that break it."""
import dataclasses
import sys
import textwrap
from pathlib import Path

import toy_adapter
from saf3r_adapters.core.registry import get_registry, reset_registry
from saf3r_adapters.testing import AdapterContract, ContractCase, registered_cases

pytest_plugins = ["saf3r_adapters.testing", "pytester"]

THIRDPARTY = Path(__file__).parent / "thirdparty"


def _registered_with_thirdparty():
    """Registry contents as a session with the ``saf3r-toy`` distribution installed sees them (its dist-info sits
    in tests/thirdparty; putting that folder on sys.path installs it for importlib.metadata)."""
    sys.path.insert(0, str(THIRDPARTY))
    reset_registry()
    try:
        return registered_cases()
    finally:
        sys.path.remove(str(THIRDPARTY))
        reset_registry()


MEASURED_CHANGE = {
    "da3": {"depth": 0.000137, "depth_conf": 0.00014, "extrinsics": 0.049, "intrinsics": 1.78},
    "mapanything": {
        "0.features.0": 0.167, "0.features.1": 0.207, "0.features.2": 0.216, "0.additional_token_features": 0.208,
        "0.additional_token_features_per_view.0": 0.172, "0.additional_token_features_per_view.1": 0.208,
        "0.additional_token_features_per_view.2": 0.22, "1.0.features.0": 0.119, "1.0.features.1": 0.13,
        "1.0.features.2": 0.13, "1.0.additional_token_features": 0.113,
        "1.0.additional_token_features_per_view.0": 0.125, "1.0.additional_token_features_per_view.1": 0.0969,
        "1.0.additional_token_features_per_view.2": 0.132, "1.1.features.0": 0.167, "1.1.features.1": 0.186,
        "1.1.features.2": 0.193, "1.1.additional_token_features": 0.208,
        "1.1.additional_token_features_per_view.0": 0.172, "1.1.additional_token_features_per_view.1": 0.168,
        "1.1.additional_token_features_per_view.2": 0.204
    },
    "pi3": {"points": 0.00236, "local_points": 0.00194, "conf": 0.00501, "camera_poses": 0.00108},
    "toyscene": {"depth": 0.0407, "pose": 0.139, "scene": 0.0577},
    "vggt": {
        "pose_enc": 0.306, "pose_enc_list.0": 0.309, "pose_enc_list.1": 0.308, "pose_enc_list.2": 0.307,
        "pose_enc_list.3": 0.306, "depth": 2.95e-07, "depth_conf": 3.15e-07, "world_points": 1.58e-05,
        "world_points_conf": 1.18e-06, "images": 0.0
    },
    "toy": {"output": 0.0508},
}
"""``relative_change`` of every output of each case's tiny model under the contract's sparse kernel (stride 3),
measured on CPU with the contract's seeds. An output's bound is CHANGE_FACTOR × its change + 1e-6 (float noise: some
outputs move by ~1e-7): a sparse path that moves an output much more than stride 3 does today fails (skipping every
global head does, for every case but MapAnything's); if a tiny model or the kernel changes, re-measure."""
CHANGE_FACTOR = 2.0


def _with_measured_bounds(cases):
    return [dataclasses.replace(c, max_relative_change={key: CHANGE_FACTOR * change + 1e-6
                                                         for key, change in MEASURED_CHANGE[c.id].items()})
            if c.id in MEASURED_CHANGE else c for c in cases]


CASES = _with_measured_bounds(_registered_with_thirdparty() + [
    ContractCase(toy_adapter.ToyAdapter(), image_hw=(16, 24), other_image_hw=(24, 12))])


def test_every_contract_case_has_a_measured_bound():
    assert {c.id for c in CASES} <= set(MEASURED_CHANGE), "measure the new case's change and add it"


class TestContract(AdapterContract):
    saf3r_contract_cases = CASES


def test_thirdparty_adapter_comes_from_its_entry_point(monkeypatch):
    monkeypatch.syspath_prepend(str(THIRDPARTY))
    reset_registry()
    try:
        registry = get_registry()
        assert registry.adapter_source.get("toyscene") == "toyscene"
        assert type(registry.adapter("toyscene")).__module__ == "saf3r_toy.adapter"
    finally:
        reset_registry()


def test_builtin_adapters_are_in_the_contract():
    names = {case.id for case in TestContract.saf3r_contract_cases}
    assert {"toy", "toyscene", "vggt", "pi3"} <= names


CONTRACT_FILE = """
    pytest_plugins = ["saf3r_adapters.testing"]
    from saf3r_adapters.testing import AdapterContract, ContractCase
    from saf3r_kernels import TokenLayout
    from saf3r_toy.adapter import SceneTokenAdapter

    {adapter}

    class TestThirdParty(AdapterContract):
        saf3r_contract_cases = [ContractCase(Adapter())]
"""


def _run_contract(pytester, adapter_source: str, *args: str) -> tuple[set[str], set[str], set[str]]:
    """Run the contract as a third-party test file would; returns the names of the passed, skipped and failed
    checks."""
    pytester.syspathinsert(THIRDPARTY)
    pytester.makepyfile(test_thirdparty_contract=textwrap.dedent(CONTRACT_FILE).format(adapter=textwrap.indent(
        textwrap.dedent(adapter_source), "    ").strip()))
    outcomes = pytester.inline_run("-p", "no:cacheprovider", *args).listoutcomes()
    return tuple({report.nodeid.split("::")[-1].split("[")[0] for report in reports} for reports in outcomes)


CHECKS = {name for name in dir(AdapterContract) if name.startswith("test_")}


def test_thirdparty_package_runs_the_contract_with_pytest_plugins(pytester):
    passed, skipped, failed = _run_contract(pytester, "Adapter = SceneTokenAdapter")
    assert (passed, skipped, failed) == (CHECKS - {"test_build_reports_bad_names_and_weights_clearly"},
                                         {"test_build_reports_bad_names_and_weights_clearly"}, set())


def test_contract_catches_a_wrong_token_layout(pytester):
    passed, _, failed = _run_contract(pytester, """
        class Adapter(SceneTokenAdapter):
            def token_layout(self, model, args, kwargs):  # forgets the scene token
                layout = super().token_layout(model, args, kwargs)
                return TokenLayout(layout.num_frames, layout.grid, special_after=1)
    """, "-k", "sites or layout")
    assert (passed, failed) == ({"test_global_sites"}, {"test_layout_matches_global_attention_input"})


def test_contract_catches_a_forward_that_is_not_the_model_math(pytester):
    passed, _, failed = _run_contract(pytester, """
        class Adapter(SceneTokenAdapter):
            def attention_forward(self, site, attend):  # drops the q/k norms
                attn = site.module

                def forward(x, pos=None):
                    b, n, c = x.shape
                    q, k, v = attn.qkv(x).reshape(b, n, 3, attn.num_heads, -1).permute(2, 0, 3, 1, 4).unbind(0)
                    return attn.proj(attend(q, k, v).transpose(1, 2).reshape(b, n, c))
                return forward
    """, "-k", "dense or sparse")
    assert (passed, failed) == ({"test_sparse_profile_changes_outputs_by_bounded_amount"},
                                {"test_dense_profile_is_bitwise_identical"})


def test_contract_catches_a_leftover_patch(pytester):
    passed, _, failed = _run_contract(pytester, """
        class Adapter(SceneTokenAdapter):
            def layout_module(self, model):  # a hook the patch handle does not know about stays behind
                model.patch_embed.register_forward_hook(lambda *args: None)
                return model
    """, "-k", "remove")
    assert (passed, failed) == (set(), {"test_remove_restores_exactly"})
