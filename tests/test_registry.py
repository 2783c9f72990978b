"""Plugins and adapter resolution, and a third-party adapter (tests/toy_adapter.py) patched end to end, with the
core untouched."""
import importlib.metadata
import inspect
import sys
import types
from dataclasses import dataclass
from typing import ClassVar

import pytest
import torch
import torch.nn.functional as F

import saf3r_adapters as saf3r
import toy_adapter
from saf3r_adapters import Saf3rError, hookimpl
from saf3r_adapters.core import hookspecs
from saf3r_adapters.core import registry
from saf3r_adapters.core.registry import ENTRY_POINT_GROUP, Registry
from saf3r_kernels import KernelContext, KernelSpec, LayerPlan, TokenLayout, run_layer, spec_from_dict
from saf3r_kernels import kinds
from saf3r_kernels.dispatch import implementation
from saf3r_kernels.kinds import KINDS


def entry_point(name, value):
    return importlib.metadata.EntryPoint(name=name, value=value, group=ENTRY_POINT_GROUP)


@pytest.fixture
def fake_entry_points(monkeypatch, tmp_path):
    """Replace the installed ``saf3r.adapters`` entry points: ``install(*entry_points)``. Also provides a plugin
    module on sys.path whose hook raises (``broken_hook_plugin``)."""
    (tmp_path / "broken_hook_plugin.py").write_text(
        "from saf3r_adapters import hookimpl\n\n\n@hookimpl\ndef saf3r_register_adapters(register):\n"
        "    raise RuntimeError('no adapter today')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delenv("SAF3R_DISABLE_PLUGIN_AUTOLOAD", raising=False)
    monkeypatch.delenv("SAF3R_PLUGINS", raising=False)
    monkeypatch.delenv("SAF3R_DISABLED_PLUGINS", raising=False)

    def install(*eps):
        def entry_points(**selection):
            assert selection == {"group": ENTRY_POINT_GROUP}
            return list(eps)
        monkeypatch.setattr(importlib.metadata, "entry_points", entry_points)

    yield install
    sys.modules.pop("broken_hook_plugin", None)


class NamedAdapter(toy_adapter.ToyAdapter):
    def __init__(self, name):
        self.name = name


class Plugin:
    """An in-process plugin registering the given adapters."""

    def __init__(self, *adapters):
        self.adapters = adapters

    @hookimpl
    def saf3r_register_adapters(self, register):
        for adapter in self.adapters:
            register(adapter)


# ---- registration -------------------------------------------------------------------------------------------------
def test_in_process_plugin(recwarn):
    reg = Registry()
    reg.register_plugin(toy_adapter, "toy")
    assert isinstance(reg.adapter("toy"), toy_adapter.ToyAdapter) and reg.adapter_source == {"toy": "toy"}
    assert reg.adapter_for_model_name("toy-tiny").name == "toy"
    assert not reg.failures and not reg.duplicates and not recwarn.list
    reg.unregister_plugin("toy")
    assert not reg.adapters and not reg.pm.has_plugin("toy")


def test_entry_points_broken_plugins_are_reported_and_others_load(fake_entry_points):
    fake_entry_points(entry_point("missing", "saf3r_no_such_plugin_module"), entry_point("toy", "toy_adapter"),
                      entry_point("raises", "broken_hook_plugin"))
    reg = Registry()
    with pytest.warns(RuntimeWarning) as warned:
        reg.load_entry_points()
    assert list(reg.adapters) == ["toy"] and reg.adapter_source == {"toy": "toy"}
    problems = {p.plugin: p.message for p in reg.failures}
    assert set(problems) == {"missing", "raises"}
    assert "import of 'saf3r_no_such_plugin_module' failed: ModuleNotFoundError" in problems["missing"]
    assert problems["raises"] == "saf3r_register_adapters raised RuntimeError: no adapter today"
    messages = [str(w.message) for w in warned]
    assert any(m.startswith("saf3r plugin 'missing'") for m in messages)
    assert any(m.startswith("saf3r plugin 'raises'") for m in messages)


def test_duplicate_adapter_names_are_reported(recwarn):
    reg = Registry()
    first, second = NamedAdapter("toy"), NamedAdapter("toy")
    reg.register_plugin(Plugin(first), "first")
    with pytest.warns(RuntimeWarning, match="adapter name 'toy' is already registered by plugin 'first'"):
        reg.register_plugin(Plugin(second), "second")
    assert reg.adapter("toy") is first
    assert [(p.plugin, "ignored" in p.message) for p in reg.duplicates] == [("second", True)]


def test_duplicate_entry_point_names_are_reported(fake_entry_points):
    fake_entry_points(entry_point("toy", "toy_adapter"), entry_point("toy", "toy_adapter"))
    reg = Registry()
    with pytest.warns(RuntimeWarning, match="has the name of a plugin already loaded"):
        reg.load_entry_points()
    assert list(reg.adapters) == ["toy"] and [p.plugin for p in reg.duplicates] == ["toy"]


def test_register_accepts_only_named_adapters():
    reg = Registry()
    with pytest.warns(RuntimeWarning, match="register\\(\\) expects a named saf3r_adapters.Adapter"):
        reg.register_plugin(Plugin(object()), "junk")
    with pytest.warns(RuntimeWarning, match="expects a named"):
        reg.register_plugin(Plugin(NamedAdapter("")), "nameless")
    assert not reg.adapters and [p.plugin for p in reg.failures] == ["junk", "nameless"]


def test_unknown_hook_is_an_invalid_plugin():
    class Typo:
        @hookimpl
        def saf3r_register_adapter(self, register):  # missing "s"
            register(toy_adapter.ToyAdapter())

    reg = Registry()
    with pytest.warns(RuntimeWarning, match="invalid plugin: PluginValidationError"):
        reg.register_plugin(Typo(), "typo")
    assert not reg.pm.has_plugin("typo") and not reg.adapters


def test_hookimpl_with_a_default_argument_is_rejected():
    """pluggy does not pass arguments that have defaults, so such a hookimpl would silently get its default."""
    class Defaulted:
        @hookimpl
        def saf3r_register_adapters(self, register=None):
            register(toy_adapter.ToyAdapter())

    reg = Registry()
    with pytest.warns(RuntimeWarning, match=r"saf3r_register_adapters has argument\(s\) with a default \(register\)"):
        reg.register_plugin(Defaulted(), "defaulted")
    assert not reg.adapters and not reg.pm.has_plugin("defaulted")


@pytest.mark.parametrize("env, loaded, skipped", [
    ({"SAF3R_DISABLE_PLUGIN_AUTOLOAD": "1"}, [], []),
    ({"SAF3R_PLUGINS": "toy"}, ["toy"], ["other"]),
    ({"SAF3R_PLUGINS": " toy , other "}, ["toy", "other"], []),
    ({"SAF3R_DISABLED_PLUGINS": "toy"}, ["other"], ["toy"]),
    ({"SAF3R_PLUGINS": "toy,other", "SAF3R_DISABLED_PLUGINS": "other"}, ["toy"], ["other"]),
])
def test_environment_variables(fake_entry_points, monkeypatch, env, loaded, skipped):
    other = types.ModuleType("other_plugin")
    other.plugin = Plugin(NamedAdapter("other"))
    monkeypatch.setitem(sys.modules, "other_plugin", other)
    fake_entry_points(entry_point("toy", "toy_adapter"), entry_point("other", "other_plugin:plugin"))
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    reg = Registry()
    reg.load_entry_points()
    assert list(reg.adapters) == loaded and reg.skipped == skipped
    reg.register_plugin(Plugin(NamedAdapter("in-process")), "in-process")  # works whatever the environment says
    assert "in-process" in reg.adapters


def test_process_registry_honours_autoload_switch(monkeypatch):
    def no_entry_points(**selection):
        raise AssertionError("entry points were read although autoload is off")

    monkeypatch.setattr(importlib.metadata, "entry_points", no_entry_points)
    monkeypatch.setenv("SAF3R_DISABLE_PLUGIN_AUTOLOAD", "1")
    registry.reset_registry()
    try:
        assert registry.get_registry() is registry.get_registry() and not registry.get_registry().adapters
    finally:
        registry.reset_registry()


# ---- resolution ---------------------------------------------------------------------------------------------------
def test_resolve(toy_model):
    reg = Registry()
    with pytest.raises(Saf3rError, match=r"no saf3r adapter handles toy_adapter.ToyReconstructor \(installed "
                                         r"adapters: none\)"):
        reg.resolve(toy_model)
    reg.register_plugin(toy_adapter, "toy")
    assert reg.resolve(toy_model).name == "toy"
    with pytest.raises(Saf3rError, match="no saf3r adapter handles torch.nn.modules.linear.Linear"):
        reg.resolve(torch.nn.Linear(2, 2))
    reg.register_plugin(Plugin(NamedAdapter("toy-fork")), "fork")
    with pytest.raises(Saf3rError, match="several adapters claim ToyReconstructor: toy, toy-fork; pass adapter="):
        reg.resolve(toy_model)


def test_a_raising_matches_does_not_break_resolution(toy_model):
    class Picky(NamedAdapter):
        def matches(self, model):
            raise ImportError("upstream not installed")

    reg = Registry()
    reg.register_plugin(Plugin(Picky("picky")), "picky")
    reg.register_plugin(toy_adapter, "toy")
    assert reg.resolve(toy_model).name == "toy"


def test_unknown_adapter_and_model_names():
    reg = Registry()
    reg.register_plugin(toy_adapter, "toy")
    with pytest.raises(Saf3rError, match=r"unknown adapter 'vggt' \(installed: toy"):
        reg.adapter("vggt")
    with pytest.raises(Saf3rError, match=r"unknown model 'vggt-1b' \(known: toy-tiny"):
        reg.adapter_for_model_name("vggt-1b")


# ---- hooks --------------------------------------------------------------------------------------------------------
def test_hooks_are_documented():
    specs = [fn for _, fn in inspect.getmembers(hookspecs, inspect.isfunction) if hasattr(fn, "saf3r_spec")]
    assert {fn.__name__ for fn in specs} == {"saf3r_register_adapters", "saf3r_register_kernels"}
    for fn in specs:
        assert fn.__doc__ and len(fn.__doc__.split()) > 10, f"{fn.__name__} has no docstring"
        assert list(inspect.signature(fn).parameters) == ["register"]
    assert "no defaults" in hookspecs.__doc__


@dataclass(frozen=True)
class Tempered(KernelSpec):
    """A plugin kind: dense attention with softmax temperature ``temperature``."""

    kind: ClassVar[str] = "toy_tempered"
    temperature: float = 1.0

    def flops(self, layout, head_dim):
        return 4.0 * layout.num_tokens ** 2 * head_dim


def tempered(spec, q, k, v, ctx):
    return F.scaled_dot_product_attention(q, k, v, scale=q.shape[-1] ** -0.5 / spec.temperature)


@pytest.fixture
def restore_kinds():
    saved = set(KINDS)
    yield
    for name in set(KINDS) - saved:  # only the test's own kinds: entries the test did not add stay as they are now
        del KINDS[name]


def test_plugin_kernel_kind(restore_kinds):
    class KernelPlugin:
        @hookimpl
        def saf3r_register_kernels(self, register):
            register(Tempered, tempered)

    reg = Registry()
    reg.register_plugin(KernelPlugin(), "tempered")
    assert not reg.failures and KINDS["toy_tempered"].spec is Tempered and KINDS["toy_tempered"].fast is None
    spec = spec_from_dict({"kind": "toy_tempered", "temperature": 0.5})
    assert spec == Tempered(0.5) and spec_from_dict({"kind": "toy_tempered", "temperature": 2}) == Tempered(2)
    with pytest.raises(ValueError, match=r"kernel\.temperature: expected float, got 'hot'"):
        spec_from_dict({"kind": "toy_tempered", "temperature": "hot"})
    lay = TokenLayout(2, (2, 3), special_before=1)
    q, k, v = torch.randn(3, 1, 2, lay.num_tokens, 8).unbind(0)
    out = run_layer(LayerPlan([spec, spec_from_dict({"kind": "skip"})]), q, k, v, KernelContext(lay))
    torch.testing.assert_close(out[:, :1], F.scaled_dot_product_attention(q[:, :1], k[:, :1], v[:, :1], scale=8 ** -0.5 * 2))
    assert torch.equal(out[:, 1:], torch.zeros_like(v[:, 1:]))


def test_a_kind_name_cannot_be_taken_twice(restore_kinds):
    @dataclass(frozen=True)
    class Impostor(Tempered):
        kind: ClassVar[str] = "stride"

    class KernelPlugin:
        @hookimpl
        def saf3r_register_kernels(self, register):
            register(Impostor, tempered)

    reg = Registry()
    with pytest.warns(RuntimeWarning, match="kernel kind 'stride' is already registered"):
        reg.register_plugin(KernelPlugin(), "impostor")
    assert KINDS["stride"].spec.__module__ == "saf3r_kernels.specs"


def tempered_fast(spec, q, k, v, ctx):
    return tempered(spec, q, k, v, ctx)


def test_plugin_kernel_kind_with_fast_path_and_display(restore_kinds):
    class KernelPlugin:
        @hookimpl
        def saf3r_register_kernels(self, register):
            register(Tempered, tempered, tempered_fast, code="T", colour="#123456")

    Registry().register_plugin(KernelPlugin(), "tempered")
    entry = KINDS["toy_tempered"]
    assert (entry.reference, entry.fast, entry.code, entry.colour) == (tempered, tempered_fast, "T", "#123456")
    from saf3r_adapters.core.kind_style import kind_code, kind_colour

    assert kind_code("toy_tempered") == "T" and kind_colour("toy_tempered") == "#123456"
    # On the CPU the reference runs; "fast" there is an error, as for the built-in kinds.
    cpu = torch.zeros(1)
    assert implementation("toy_tempered", cpu, "auto") is tempered
    with pytest.raises(ValueError, match="needs CUDA"):
        implementation("toy_tempered", cpu, "fast")
    if torch.cuda.is_available():
        assert implementation("toy_tempered", cpu.cuda(), "auto") is tempered_fast


@dataclass(frozen=True)
class FeatureReader(KernelSpec):
    """A plugin kind that reads the DINO features: dense attention, recording what the context held."""

    kind: ClassVar[str] = "toy_feature_reader"
    seen: ClassVar[list] = []

    @property
    def needs_dino_features(self):
        return True

    def flops(self, layout, head_dim):
        return 4.0 * layout.num_tokens ** 2 * head_dim


def feature_reader(spec, q, k, v, ctx):
    FeatureReader.seen.append(ctx.dino_features)
    return F.scaled_dot_product_attention(q, k, v)


@torch.no_grad()
def test_a_plugin_kind_that_needs_dino_features_gets_the_tap(restore_kinds, toy_registry, toy_model):
    kinds.register_kind(FeatureReader, feature_reader)
    FeatureReader.seen.clear()
    with saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, "toy_feature_reader")):
        toy_model(IMAGES)
    layers = len(toy_registry.resolve(toy_model).global_sites(toy_model))
    # once per layer and run of heads (at most half a layer's heads per call: saf3r_kernels.dispatch.split_runs)
    assert len(FeatureReader.seen) == 2 * layers and all(f is not None for f in FeatureReader.seen)
    # and no tap without a spec that asks for one
    FeatureReader.seen.clear()
    with saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, "dense")):
        assert hooks_of(toy_model) and not hooks_of(toy_model.patch_embed)


# ---- the toy third-party adapter, patched end to end ----------------------------------------------------------------
IMAGES = torch.rand(2, 3, 3, 12, 16)  # [B, S, 3, H, W]: 3 × 4 patches per frame, 2 special tokens → N = 42


def hooks_of(model):
    return [(name, kind) for name, module in model.named_modules()
            for kind in ("_forward_hooks", "_forward_pre_hooks", "_forward_hooks_with_kwargs",
                         "_forward_pre_hooks_with_kwargs", "_backward_hooks")
            if getattr(module, kind)]


@torch.no_grad()
def test_dense_patch_is_bitwise_and_remove_restores(toy_registry, toy_model):
    before = toy_model(IMAGES)
    keys = list(toy_model.state_dict())
    handle = saf3r.patch(toy_model, "dense")
    assert handle.active and handle.adapter.name == "toy" and len(handle.sites) == 2
    assert torch.equal(toy_model(IMAGES), before)
    assert handle.last_layout == TokenLayout(3, (3, 4), special_before=2)
    handle.remove()
    assert not handle.active
    assert list(toy_model.state_dict()) == keys
    assert not any("forward" in module.__dict__ for module in toy_model.modules())
    assert hooks_of(toy_model) == []
    assert torch.equal(toy_model(IMAGES), before)
    handle.remove()  # twice is harmless


@torch.no_grad()
@pytest.mark.parametrize("kind, params", [("stride", {"stride": 3}), ("dino_topk", {"topk": 2}),
                                          ("dino_topk", {"topk": 2, "source": "qk"}),
                                          ("qprobe_topk", {"topk": 8}), ("broadcast_anchor", {})])
def test_sparse_profile_changes_output(toy_registry, toy_model, kind, params):
    before = toy_model(IMAGES)
    with saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, kind, **params)) as handle:
        assert handle.active
        sparse = toy_model(IMAGES)
    assert not handle.active and hooks_of(toy_model) == []
    assert sparse.shape == before.shape and torch.isfinite(sparse).all()
    assert not torch.allclose(sparse, before, atol=1e-4)
    assert torch.equal(toy_model(IMAGES), before)


@torch.no_grad()
def test_patched_output_is_the_kernels_output(toy_registry, toy_model):
    """The patched global attention computes the module's own q, k, v and replaces only SDPA: capture q, k, v of
    global layer 1 and compare its output with run_layer on them."""
    captured = {}
    attn = toy_model.global_blocks[1].attn
    hook = attn.register_forward_hook(lambda module, args, out: captured.update(x=args[0], out=out))
    prof = saf3r.uniform_profile(toy_model, "stride", stride=3)
    with saf3r.patch(toy_model, prof) as handle:
        toy_model(IMAGES)
    hook.remove()
    x = captured["x"]
    b, n, c = x.shape
    q, k, v = attn.qkv(x).reshape(b, n, 3, attn.num_heads, attn.head_dim).permute(2, 0, 3, 1, 4).unbind(0)
    q, k = attn.q_norm(q), attn.k_norm(k)
    heads = run_layer(LayerPlan(prof.layers[1]), q, k, v, KernelContext(handle.last_layout))
    torch.testing.assert_close(captured["out"], attn.proj(heads.transpose(1, 2).reshape(b, n, c)), rtol=0, atol=0)


def test_patching_twice_is_an_error(toy_registry, toy_model):
    with saf3r.patch(toy_model, "dense"):
        with pytest.raises(Saf3rError, match="already patched"):
            saf3r.patch(toy_model, "dense")
    saf3r.patch(toy_model, "dense").remove()  # after removal it can be patched again


def test_forward_replaced_by_someone_else_is_detected(toy_registry, toy_model):
    attn = toy_model.global_blocks[1].attn
    attn.forward = lambda x, pos=None: x
    with pytest.raises(Saf3rError, match=r"global_blocks.1.attn: its forward is already replaced"):
        saf3r.patch(toy_model, "dense")
    assert "forward" not in toy_model.global_blocks[0].attn.__dict__ and hooks_of(toy_model) == []


def test_a_patched_layer_outside_the_models_forward_is_an_error(toy_registry, toy_model):
    with saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, "stride", stride=2)):
        with pytest.raises(Saf3rError, match="ran outside a forward of ToyReconstructor"):
            toy_model.global_blocks[0].attn(torch.randn(1, 42, 32))


def test_profile_for_another_model_is_rejected(toy_registry, toy_model):
    prof = saf3r.uniform_profile(toy_model, "dense")
    prof.layers.append(prof.layers[0])
    with pytest.raises(Saf3rError, match="has 3 global layers, toy-tiny has 2"):
        saf3r.patch(toy_model, prof)
    assert hooks_of(toy_model) == []


def test_input_the_layout_cannot_take(toy_registry, toy_model):
    with saf3r.patch(toy_model, "dense"):
        with pytest.raises(Saf3rError, match="not a multiple of 4"):
            toy_model(torch.rand(1, 2, 3, 12, 14))


def test_adapter_by_name_and_instance(toy_registry, toy_model):
    with saf3r.patch(toy_model, "dense", adapter="toy") as handle:
        assert handle.adapter.name == "toy"
    with saf3r.patch(toy_model, "dense", adapter=toy_adapter.ToyAdapter()) as handle:
        assert isinstance(handle.adapter, toy_adapter.ToyAdapter)
    with pytest.raises(Saf3rError, match="unknown adapter 'vggt'"):
        saf3r.patch(toy_model, "dense", adapter="vggt")
