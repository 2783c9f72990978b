"""The adapter contract (saf3r_adapters.testing) for every registered adapter with a tiny model — built-in ones
(skipped with their install command when the upstream package is missing) and a third-party package, ``saf3r_toy``
(tests/thirdparty), found through its own ``saf3r.adapters`` entry point. Also checks that the contract fails
adapters that break it."""
import dataclasses
import sys
import textwrap
from pathlib import Path

import toy_adapter
from saf3r_adapters.registry import get_registry, reset_registry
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


MEASURED_CHANGE = {"da3": 1.78, "mapanything": 0.22, "pi3": 0.005, "toyscene": 0.139, "vggt": 0.31, "toy": 0.051}
"""Largest ``relative_change`` of any output of each case's tiny model under the contract's sparse kernel (stride 3),
measured on CPU with the contract's seeds. A case's bound is CHANGE_FACTOR above it: a sparse path that moves the
outputs much more than stride 3 does today fails; if a tiny model or the kernel changes, re-measure."""
CHANGE_FACTOR = 2.0


def _with_measured_bounds(cases):
    return [dataclasses.replace(c, max_relative_change=CHANGE_FACTOR * MEASURED_CHANGE[c.id])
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
