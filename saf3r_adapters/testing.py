"""The saf3r adapter contract: standard checks every adapter must pass, as an opt-in pytest plugin
(``pytest_plugins = ["saf3r_adapters.testing"]`` and a subclass of :class:`AdapterContract`). Usage and what it
checks: docs/design.md, "Adapter contract".

The checks carry their own messages, so pytest's assertion rewriting is off: PYTEST_DONT_REWRITE.
"""
from __future__ import annotations

import contextlib
import dataclasses
import itertools
from typing import Any, Callable, Sequence

import pytest
import torch
from torch import nn

from saf3r_kernels import spec_from_dict

from saf3r_adapters.core.adapter import Adapter
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.loading import uniform_profile
from saf3r_adapters.core.patching import patch
from saf3r_adapters.core.profile import Profile
from saf3r_adapters.kit.nested import flatten_outputs

__all__ = ["AdapterContract", "ContractCase", "PreparedCase", "assert_layout_matches_positions",
           "assert_outputs_equal", "flatten_outputs", "recording_calls", "registered_cases", "relative_change"]

ALL_KINDS: tuple[dict[str, Any], ...] = (
    {"kind": "dense"},
    {"kind": "stride", "stride": 3},
    {"kind": "stride", "stride": 2, "offset": 1, "keep_special": False, "keep_anchor": False},
    {"kind": "qprobe_topk", "stride": 4},
    {"kind": "qprobe_topk", "topk": 5, "keep_special": False, "keep_anchor": False},
    {"kind": "anchor_frame"},
    {"kind": "own_frame"},
    {"kind": "broadcast_anchor"},
    {"kind": "dino_topk", "topk": 2, "source": "qk"},
    {"kind": "dino_topk", "topk": 2, "source": "dino", "mode": "block", "block": 2},
    {"kind": "skip"},
)
"""The kernels of the mixed-profile check (every built-in kind; DINO-sourced ones only where the adapter has a
DINO tap), assigned round-robin over the tiny model's (layer, head) slots."""


@dataclasses.dataclass
class ContractCase:
    """One adapter under the contract.

    Args:
        adapter: the adapter instance.
        make_model: a factory for a small random-init model (default ``adapter.tiny``).
        image_hw: (H, W) of the main test input; a non-square size whose grid is at least 2×2.
        other_image_hw: (H, W) of the second input (batch 2), a different non-square grid.
        num_frames: frames per input (3 lets anchor-, frame- and correspondence-kernels differ).
        sparse_kernel: the kernel of the uniform sparse profile.
        max_relative_change: bound on ``‖sparse − dense‖ / ‖dense‖`` under ``sparse_kernel`` (and some output
            must change): one bound for every output, or one per output key. Set it a small factor above the
            changes measured for the case's tiny model (tests/test_contract.py does, per output, for the built-in
            adapters: from 3e-7 for a tiny VGGT's depth up to 1.8 for a tiny DA3's ill-conditioned intrinsics);
            the default, 1.0 (an output moved by its own size), only fails a sparse path that turns outputs into
            noise.
        skip_reason: set when the case cannot run here (upstream package missing).
    """

    adapter: Adapter
    make_model: Callable[[], nn.Module] | None = None
    image_hw: tuple[int, int] = (28, 42)
    other_image_hw: tuple[int, int] = (42, 28)
    num_frames: int = 3
    sparse_kernel: dict[str, Any] = dataclasses.field(default_factory=lambda: {"kind": "stride", "stride": 3})
    max_relative_change: float | dict[str, float] = 1.0
    skip_reason: str | None = None

    @property
    def id(self) -> str:
        return self.adapter.name


def registered_cases() -> list[ContractCase]:
    """A case for every registered adapter that overrides :meth:`Adapter.tiny`; adapters whose upstream package
    is missing get a case that skips with the install command."""
    from saf3r_adapters.core.registry import get_registry

    cases = []
    for name, adapter in sorted(get_registry().adapters.items()):
        if type(adapter).tiny is Adapter.tiny:
            continue
        try:
            adapter.require_upstream()
            reason = None
        except Saf3rError as exc:
            reason = str(exc)
        cases.append(ContractCase(adapter, skip_reason=reason))
    return cases


# ---- output helpers -------------------------------------------------------------------------------------------
def assert_outputs_equal(actual: dict[str, torch.Tensor], expected: dict[str, torch.Tensor], what: str) -> None:
    """Same keys, and every tensor bitwise equal (shape, dtype, values)."""
    assert actual.keys() == expected.keys(), f"{what}: output keys {sorted(actual)} != {sorted(expected)}"
    for key in expected:
        a, e = actual[key], expected[key]
        assert a.shape == e.shape and a.dtype == e.dtype, f"{what}: {key} is {a.dtype}{list(a.shape)}, " \
                                                           f"expected {e.dtype}{list(e.shape)}"
        if not torch.equal(a, e):
            diff = (a.double() - e.double()).abs().max().item() if a.is_floating_point() else "n/a"
            raise AssertionError(f"{what}: {key} differs (max abs diff {diff})")


def relative_change(actual: dict[str, torch.Tensor], expected: dict[str, torch.Tensor]) -> dict[str, float]:
    """``‖actual − expected‖ / ‖expected‖`` of every floating-point output."""
    change = {}
    for key, e in expected.items():
        if e.is_floating_point():
            e64, a64 = e.double(), actual[key].double()
            change[key] = ((a64 - e64).norm() / e64.norm().clamp_min(1e-30)).item()
    return change


def assert_layout_matches_positions(layout, pos: torch.Tensor) -> None:
    """For RoPE models that give special tokens position (0, 0) and the patch at grid cell (y, x) position
    (y + 1, x + 1) (VGGT, π³): check a layout against the ``pos [B, N, 2]`` a global-attention module receives."""
    assert pos.shape[1] == layout.num_tokens, f"pos covers {pos.shape[1]} tokens, layout {layout.num_tokens}"
    h, w = layout.grid
    grid = torch.stack(torch.meshgrid(torch.arange(h), torch.arange(w), indexing="ij"), -1).reshape(h * w, 2) + 1
    expected = grid.expand(layout.num_frames, -1, -1).to(pos)  # [S, P, 2]
    patch, special = layout.patch_index(pos.device), layout.special_index(pos.device)
    for b in range(pos.shape[0]):
        assert torch.equal(pos[b, patch], expected), "patch tokens of the layout do not carry their grid positions"
        assert (pos[b, special] == 0).all(), "special tokens of the layout carry nonzero positions"


# ---- the prepared model of a case ------------------------------------------------------------------------------
class PreparedCase:
    """A case's tiny model in eval mode, its main input and the unpatched reference output."""

    def __init__(self, case: ContractCase):
        self.case, self.adapter = case, case.adapter
        with torch.random.fork_rng():  # the same weights every time, without touching the caller's RNG
            torch.manual_seed(0)
            self.model = (case.make_model or case.adapter.tiny)().eval()
        self.sites = self.adapter.global_sites(self.model)
        self.inputs = self.make_inputs(case.image_hw, batch=1, seed=1)
        self.reference = self.run(self.inputs)

    def make_inputs(self, image_hw: tuple[int, int], batch: int, seed: int,
                    num_frames: int | None = None) -> tuple[tuple, dict]:
        with torch.random.fork_rng():
            torch.manual_seed(seed)
            return self.adapter.example_inputs(self.model, num_frames or self.case.num_frames, image_hw, batch)

    def run(self, inputs: tuple[tuple, dict]) -> dict[str, torch.Tensor]:
        args, kwargs = inputs
        with torch.no_grad():
            flat = flatten_outputs(self.model(*args, **kwargs))
        assert flat, f"{self.adapter.name}: the model output holds no tensors"
        return flat

    def patch(self, profile: Profile | str = "dense", **kernel):
        """Patch the model with a profile, or with a uniform profile of kernel kind ``profile``."""
        if isinstance(profile, str):
            profile = uniform_profile(self.model, profile, adapter=self.adapter, **kernel)
        return patch(self.model, profile, adapter=self.adapter, backend="reference")

    def profile_of(self, specs: list[dict[str, Any]]) -> Profile:
        """A profile whose heads take ``specs`` round-robin over (layer, head)."""
        heads = self.sites[0].num_heads
        cycle = itertools.cycle([spec_from_dict(s) for s in specs])
        return Profile(adapter=self.adapter.name, model=self.adapter.model_identity(self.model), num_heads=heads,
                       layers=[[next(cycle) for _ in range(heads)] for _ in self.sites],
                       head_dim=self.sites[0].head_dim)

    def mixed_profiles(self) -> list[Profile]:
        """Profiles that together give every kind of :data:`ALL_KINDS` to at least one head."""
        kinds = [k for k in ALL_KINDS if k.get("source") != "dino" or self.adapter.dino_tap(self.model)]
        slots = len(self.sites) * self.sites[0].num_heads
        return [self.profile_of(kinds[start:] + kinds[:start]) for start in range(0, len(kinds), slots)]


@contextlib.contextmanager
def recording_calls(modules: Sequence[nn.Module]):
    """Record every call of ``modules`` as ``(index in modules, args, kwargs)`` (forward pre-hooks, removed on
    exit)."""
    calls: list[tuple[int, tuple, dict]] = []
    hooks = [module.register_forward_pre_hook(lambda m, args, kwargs, i=i: calls.append((i, args, kwargs)),
                                              with_kwargs=True)
             for i, module in enumerate(modules)]
    try:
        yield calls
    finally:
        for hook in hooks:
            hook.remove()


def _attention_input_shapes(calls) -> list[tuple[int, torch.Size]]:
    """``(layer, x.shape)`` of recorded global-attention calls (``forward(x, ...)``)."""
    return [(layer, (args[0] if args else kwargs["x"]).shape) for layer, args, kwargs in calls]


def _model_state(model: nn.Module) -> dict[str, Any]:
    """What patching may touch: instance attributes, hooks of every module, the state dict."""
    from torch.nn.modules import module as module_globals

    modules = dict(model.named_modules())
    return {
        "attributes": {name: sorted(vars(m)) for name, m in modules.items()},
        "hooks": {name: (len(m._forward_hooks), len(m._forward_pre_hooks), len(m._backward_hooks))
                  for name, m in modules.items()},
        "global_hooks": (len(module_globals._global_forward_hooks), len(module_globals._global_forward_pre_hooks)),
        "state_dict": {k: v.clone() for k, v in model.state_dict().items()},
    }


# ---- pytest plugin ---------------------------------------------------------------------------------------------
def pytest_generate_tests(metafunc):
    if "saf3r_case" not in metafunc.fixturenames:
        return
    cases = getattr(metafunc.cls, "saf3r_contract_cases", None)
    if cases is None:
        cases = getattr(metafunc.module, "saf3r_contract_cases", None)
    if cases is None:
        cases = registered_cases()
    params = [pytest.param(c, id=c.id, marks=[pytest.mark.skip(reason=c.skip_reason)] if c.skip_reason else [])
              for c in cases]
    if not params:
        params = [pytest.param(None, marks=pytest.mark.skip(reason="no adapter with a tiny() model is registered"))]
    metafunc.parametrize("saf3r_case", params, indirect=True)


@pytest.fixture(scope="session")
def saf3r_prepared_cases() -> dict[int, PreparedCase]:
    """Tiny models and reference outputs, built once per case and session."""
    return {}


@pytest.fixture
def saf3r_case(request, saf3r_prepared_cases) -> PreparedCase:
    case: ContractCase = request.param
    if id(case) not in saf3r_prepared_cases:
        saf3r_prepared_cases[id(case)] = PreparedCase(case)
    return saf3r_prepared_cases[id(case)]


# ---- the contract ----------------------------------------------------------------------------------------------
class AdapterContract:
    """The contract checks; subclass it in a test module (see the module docstring)."""

    def test_global_sites(self, saf3r_case: PreparedCase):
        adapter, model, sites = saf3r_case.adapter, saf3r_case.model, saf3r_case.sites
        assert adapter.matches(model), f"{adapter.name}.matches() is False for its own tiny model"
        assert sites, "no global-attention sites found"
        assert [s.layer for s in sites] == list(range(len(sites))), "site layers must be 0..L-1 in order"
        modules = dict(model.named_modules())
        for site in sites:
            assert modules.get(site.path) is site.module, f"{site.path} does not name the site's module"
            assert site.num_heads >= 1 and site.head_dim >= 1, f"{site.path}: bad head count/dim"
        assert len({id(s.module) for s in sites}) == len(sites), "two sites share one module"

    def test_layout_matches_global_attention_input(self, saf3r_case: PreparedCase):
        modules = [site.module for site in saf3r_case.sites]
        for inputs, batch in ((saf3r_case.inputs, 1),
                              (saf3r_case.make_inputs(saf3r_case.case.other_image_hw, batch=2, seed=2), 2)):
            with recording_calls(modules) as calls, saf3r_case.patch("dense") as handle:
                saf3r_case.run(inputs)
                layout = handle.last_layout
            assert layout is not None and layout.num_frames == saf3r_case.case.num_frames
            shapes = _attention_input_shapes(calls)
            assert {layer for layer, _ in shapes} == set(range(len(modules))), \
                "not every global-attention site ran in the forward"
            for layer, shape in shapes:
                assert shape[0] == batch and shape[1] == layout.num_tokens, \
                    f"global layer {layer} receives {tuple(shape)}, the layout says [{batch}, {layout.num_tokens}, " \
                    f"C] ({layout})"

    def test_first_frames(self, saf3r_case: PreparedCase):
        """``first_frames`` (what a short warm-up runs on) gives inputs of that many frames, as many as there are at
        most, of other shapes than the scene's exactly when they have fewer frames (``run_model`` runs such a warm-up's
        kept keys on flash), and leaves the scene's inputs as they were."""
        from saf3r_adapters.running.inference import input_shapes

        total = saf3r_case.case.num_frames
        before = flatten_outputs(saf3r_case.inputs)
        for frames in sorted({1, max(1, total - 1), total, total + 1}):
            first = saf3r_case.adapter.first_frames(saf3r_case.inputs, frames)
            with saf3r_case.patch("dense") as handle:
                saf3r_case.run(first)
                layout = handle.last_layout
            assert layout is not None and layout.num_frames == min(frames, total), \
                f"first_frames(inputs, {frames}) of {total} frames ran {layout}"
            assert (input_shapes(*first) != input_shapes(*saf3r_case.inputs)) == (frames < total), \
                f"first_frames(inputs, {frames}) of {total} frames: input_shapes cannot tell it from the scene"
        assert_outputs_equal(flatten_outputs(saf3r_case.inputs), before, "the inputs after first_frames")

    def test_dense_profile_is_bitwise_identical(self, saf3r_case: PreparedCase):
        with recording_calls([site.module for site in saf3r_case.sites]) as calls, saf3r_case.patch("dense"):
            assert all("forward" in vars(s.module) for s in saf3r_case.sites)
            out = saf3r_case.run(saf3r_case.inputs)
        assert len(calls) >= len(saf3r_case.sites)
        assert_outputs_equal(out, saf3r_case.reference, "dense profile vs unpatched")

    def test_sparse_profile_changes_outputs_by_bounded_amount(self, saf3r_case: PreparedCase):
        params = dict(saf3r_case.case.sparse_kernel)
        with saf3r_case.patch(params.pop("kind"), **params):
            out = saf3r_case.run(saf3r_case.inputs)
        assert out.keys() == saf3r_case.reference.keys()
        change = relative_change(out, saf3r_case.reference)
        bounds = saf3r_case.case.max_relative_change
        for key, value in change.items():
            assert torch.isfinite(out[key]).all() or not torch.isfinite(saf3r_case.reference[key]).all(), \
                f"{key}: non-finite values under the sparse profile"
            bound = bounds.get(key) if isinstance(bounds, dict) else bounds
            assert bound is not None, f"{key}: no bound for this output in the case's max_relative_change"
            assert value <= bound, f"{key} changed by {value:.3g} (relative), bound {bound:.3g}"
        assert max(change.values()) > 0, "the sparse profile did not change any output: is the patch applied?"

    def test_every_kernel_kind_runs(self, saf3r_case: PreparedCase):
        for profile in saf3r_case.mixed_profiles():
            with saf3r_case.patch(profile):
                out = saf3r_case.run(saf3r_case.inputs)
            for key, ref in saf3r_case.reference.items():
                assert out[key].shape == ref.shape, f"{key}: shape {tuple(out[key].shape)} != {tuple(ref.shape)}"
                if ref.is_floating_point() and torch.isfinite(ref).all():
                    assert torch.isfinite(out[key]).all(), f"{key}: non-finite values under {profile.counts()}"

    def test_head_chunked_attention_matches_the_whole_layer(self, saf3r_case: PreparedCase, monkeypatch):
        """saf3r's forwards prepare q/k and attend a chunk of heads at a time on long inputs; forcing one head
        per chunk on this tiny input must give the outputs of the whole-layer pass, dense and sparse."""
        from saf3r_adapters.kit import attention
        for profile in ["dense", *saf3r_case.mixed_profiles()]:
            outputs = []
            for chunk_bytes in (1 << 62, 1):
                monkeypatch.setattr(attention, "HEAD_CHUNK_BYTES", chunk_bytes)
                with saf3r_case.patch(profile):
                    outputs.append(saf3r_case.run(saf3r_case.inputs))
            change = relative_change(outputs[1], outputs[0])
            assert max(change.values()) <= 1e-5, f"one head per chunk changed {change} ({profile})"

    def test_dino_tap(self, saf3r_case: PreparedCase):
        model, adapter = saf3r_case.model, saf3r_case.adapter
        tap = adapter.dino_tap(model)
        if tap is None:
            pytest.skip(f"adapter {adapter.name!r} has no DINO tap")
        captured = []
        hooks = [adapter.layout_module(model).register_forward_pre_hook(
            lambda m, a, k: captured.append(("layout", adapter.token_layout(model, a, k))), with_kwargs=True)]
        hooks.append(tap.module.register_forward_hook(lambda m, a, output: captured.append(("dino", output))))
        try:
            saf3r_case.run(saf3r_case.inputs)
        finally:
            for hook in hooks:
                hook.remove()
        assert [kind for kind, _ in captured] == ["layout", "dino"], \
            f"expected the layout module, then the DINO tap once per forward; got {[k for k, _ in captured]}"
        layout, output = captured[0][1], captured[1][1]
        features = tap.select(output, layout)
        expected = (1, layout.num_frames, layout.num_patches)  # the main input has batch 1
        assert features.dim() == 4 and tuple(features.shape[:3]) == expected, \
            f"DINO features {tuple(features.shape)}, expected [{', '.join(map(str, expected))}, C]"
        assert torch.isfinite(features).all()

    def test_remove_restores_exactly(self, saf3r_case: PreparedCase):
        model = saf3r_case.model
        before = _model_state(model)
        profile = saf3r_case.mixed_profiles()[0]
        handle = saf3r_case.patch(profile)
        try:
            assert handle.active
            saf3r_case.run(saf3r_case.inputs)
        finally:
            handle.remove()
        handle.remove()  # harmless twice
        assert not handle.active
        with pytest.raises(RuntimeError, match="inside"):
            with saf3r_case.patch(profile):
                raise RuntimeError("raised inside the with block")
        after = _model_state(model)
        assert after["attributes"] == before["attributes"], "instance attributes differ after remove()"
        assert after["hooks"] == before["hooks"], "module hooks left behind after remove()"
        assert after["global_hooks"] == before["global_hooks"], "global module hooks left behind"
        assert after["state_dict"].keys() == before["state_dict"].keys(), "state_dict keys changed"
        for key, value in before["state_dict"].items():
            assert torch.equal(after["state_dict"][key], value), f"state_dict[{key!r}] changed"
        assert_outputs_equal(saf3r_case.run(saf3r_case.inputs), saf3r_case.reference, "after remove()")

    def test_profile_for_another_model_is_rejected(self, saf3r_case: PreparedCase):
        base = uniform_profile(saf3r_case.model, "dense", adapter=saf3r_case.adapter)
        heads = base.num_heads
        wrong = {
            "one global layer too many": Profile(base.adapter, base.model, heads, base.layers + base.layers[:1]),
            "a different head count": Profile(base.adapter, base.model, heads + 1,
                                              [layer + layer[:1] for layer in base.layers]),
            "another adapter": Profile(base.adapter + "-other", base.model, heads, base.layers),
        }
        before = _model_state(saf3r_case.model)
        for what, profile in wrong.items():
            with pytest.raises(Saf3rError):
                saf3r_case.patch(profile)
            assert _model_state(saf3r_case.model)["hooks"] == before["hooks"], f"{what}: left hooks behind"
        assert not any("forward" in vars(s.module) for s in saf3r_case.sites)

    def test_batch_and_non_square_grid(self, saf3r_case: PreparedCase):
        batch2 = saf3r_case.make_inputs(saf3r_case.case.other_image_hw, batch=2, seed=3)
        reference = saf3r_case.run(batch2)
        with saf3r_case.patch("dense"):
            assert_outputs_equal(saf3r_case.run(batch2), reference, "dense profile, batch 2")
        first = _first_of_batch(batch2)
        for profile in saf3r_case.mixed_profiles():
            with saf3r_case.patch(profile):
                both, alone = saf3r_case.run(batch2), saf3r_case.run(first)
            for key, value in alone.items():
                if both[key].shape[:1] != (2,) or not value.is_floating_point():
                    continue
                change = relative_change({key: both[key][:1]}, {key: value})[key]
                assert change < 1e-4, f"{key}: batch element 0 differs from the same input alone ({change:.3g}); " \
                                      "do the kernels or the layout mix batch elements?"

    def test_unsupported_input_is_rejected_clearly(self, saf3r_case: PreparedCase):
        h, w = saf3r_case.case.image_hw
        with recording_calls([site.module for site in saf3r_case.sites]) as calls, \
                saf3r_case.patch("dense") as handle:
            try:
                saf3r_case.run(saf3r_case.make_inputs((h + 1, w), batch=1, seed=4))
            except Saf3rError:
                return
            except Exception as exc:
                raise AssertionError(f"an input of {h + 1}×{w} failed inside the model with {type(exc).__name__}: "
                                     f"{exc}; token_layout should reject it with Saf3rError") from exc
            layout = handle.last_layout
        assert all(shape[1] == layout.num_tokens for _, shape in _attention_input_shapes(calls)), \
            f"an input of {h + 1}×{w} ran, but its layout does not match the global-attention input"

    def test_build_reports_bad_names_and_weights_clearly(self, saf3r_case: PreparedCase, tmp_path):
        adapter = saf3r_case.adapter
        if type(adapter).build is Adapter.build:
            pytest.skip(f"adapter {adapter.name!r} builds no models")
        with pytest.raises(Saf3rError):
            adapter.build("no-such-model", "random")
        for name in adapter.model_names:
            with pytest.raises(Saf3rError, match="no-such-checkpoint"):
                adapter.build(name, str(tmp_path / "no-such-checkpoint.safetensors"))


def _first_of_batch(value: Any) -> Any:
    """The inputs of batch element 0: every tensor, also inside lists, tuples, dicts and dataclasses, sliced to
    ``[:1]``."""
    if isinstance(value, torch.Tensor):
        return value[:1]
    if isinstance(value, (list, tuple)):
        return type(value)(_first_of_batch(v) for v in value)
    if isinstance(value, dict):
        return {k: _first_of_batch(v) for k, v in value.items()}
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.replace(value, **{f.name: _first_of_batch(getattr(value, f.name))
                                             for f in dataclasses.fields(value) if f.init})
    return value
