"""patch() failing part-way leaves the model untouched."""
import pytest

import saf3r_adapters as saf3r
from toy_adapter import ToyAdapter


class FailingOnSecondSite(ToyAdapter):
    """An adapter whose replacement forward cannot be built for global layer 1."""

    def attention_forward(self, site, attend):
        if site.layer == 1:
            raise RuntimeError("cannot build the forward of layer 1")
        return super().attention_forward(site, attend)


def test_failed_patch_restores_already_patched_sites(toy_registry, toy_model):
    adapter = FailingOnSecondSite()
    sites = adapter.global_sites(toy_model)
    assert len(sites) >= 2
    hooks_before = {name: (dict(m._forward_hooks), dict(m._forward_pre_hooks)) for name, m in toy_model.named_modules()}
    with pytest.raises(RuntimeError, match="layer 1"):
        saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, "stride", adapter=adapter, stride=2), adapter=adapter)
    assert all("forward" not in site.module.__dict__ for site in sites)
    assert hooks_before == {name: (dict(m._forward_hooks), dict(m._forward_pre_hooks))
                            for name, m in toy_model.named_modules()}
    handle = saf3r.patch(toy_model, "dense")  # the model is not left marked as patched either
    handle.remove()


def test_the_per_input_index_is_released_after_the_last_layer_that_reads_it(toy_registry, toy_model, monkeypatch):
    """The DINO Top-K index lives only from the first to the last dino_topk layer, not through the rest."""
    import torch

    from saf3r_kernels import KernelContext

    from saf3r_adapters.core import patching
    from saf3r_adapters.core.profile import Profile
    from saf3r_kernels import DinoTopK, Stride

    cache_sizes = []
    real_run_layer = patching.run_layer

    def spy(plan, q, k, v, ctx, backend, **chunk):
        out = real_run_layer(plan, q, k, v, ctx, backend, **chunk)
        cache_sizes.append(len(ctx._cache))
        return out

    monkeypatch.setattr(patching, "run_layer", spy)
    released = []
    monkeypatch.setattr(KernelContext, "release", lambda self: (released.append(len(self._cache)),
                                                                self._cache.clear()))
    profile = Profile(adapter="toy", model="toy-tiny", num_heads=2,
                      layers=[[DinoTopK(topk=2, source="qk"), Stride(stride=2)], [Stride(stride=2)] * 2])
    with saf3r.patch(toy_model, profile):
        toy_model(torch.randn(1, 3, 3, 8, 12))
    # released after layer 0 (the last reader, holding the index), then closed after the last layer (nothing left)
    assert cache_sizes == [1, 0] and released == [1, 0]


def test_head_groups_run_on_views_of_consecutive_heads():
    from saf3r_kernels import Stride
    from saf3r_kernels.dispatch import HeadGroup

    group = HeadGroup(Stride(stride=2), (0, 1, 2, 5, 7, 8))
    assert group.runs == (slice(0, 3), slice(5, 6), slice(7, 9))
    assert HeadGroup(Stride(stride=2), (4,)).runs == (slice(4, 5),)


def test_lean_attention_chunks_every_layer_and_changes_no_output(toy_registry, toy_model, monkeypatch):
    import torch

    from saf3r_adapters.core import patching
    from saf3r_adapters.kit import attention

    images = torch.randn(1, 3, 3, 8, 12)
    profile = saf3r.uniform_profile(toy_model, "stride", stride=2)
    with saf3r.patch(toy_model, profile):
        whole = toy_model(images)
    monkeypatch.setattr(attention, "HEAD_CHUNK_BYTES", 1)  # one head per chunk
    calls = []
    real = patching.run_layer
    monkeypatch.setattr(patching, "run_layer", lambda *a, **kw: calls.append(kw["heads"]) or real(*a, **kw))
    with saf3r.patch(toy_model, profile, lean_attention=True):
        lean = toy_model(images)
    assert calls == [slice(0, 1), slice(1, 2)] * 2  # every layer, a head at a time
    assert torch.allclose(lean, whole, rtol=1e-6, atol=1e-6)


def test_nothing_of_saf3r_stays_alive_after_the_last_global_layer(toy_registry, toy_model, monkeypatch):
    """Index, key sets and DINO features are dropped after the last global layer: a model's peak can come later
    (DA3's backbone gathers its layer outputs after its last global block)."""
    import torch

    from saf3r_adapters.core import patching
    from saf3r_adapters.core.profile import Profile
    from saf3r_kernels import DinoTopK, Stride

    contexts, held = [], []
    real_run_layer = patching.run_layer

    def spy(plan, q, k, v, ctx, backend, **chunk):
        contexts.append(ctx)
        return real_run_layer(plan, q, k, v, ctx, backend, **chunk)

    monkeypatch.setattr(patching, "run_layer", spy)
    profile = Profile(adapter="toy", model="toy-tiny", num_heads=2,
                      layers=[[DinoTopK(topk=2, source="dino"), Stride(stride=2, keep_anchor=True)],
                              [Stride(stride=2, keep_anchor=True)] * 2])
    handle = saf3r.patch(toy_model, profile)
    last = handle.sites[-1].module
    last.register_forward_hook(lambda m, a, o: held.append((dict(contexts[-1]._keys), contexts[-1].dino_features,
                                                            dict(contexts[-1]._cache))))
    with handle:
        toy_model(torch.randn(1, 3, 3, 8, 12))
    assert len(set(map(id, contexts))) == 1
    assert held == [({}, None, {})]
    assert contexts[0].layout is not None  # the layout stays: the patch reads it after the forward


def test_saf3r_state_is_parked_after_every_global_layer_but_the_last(toy_registry, toy_model, monkeypatch):
    """Between global layers (frame blocks, MLPs: where a model can peak) nothing of saf3r's stays on the device,
    index or not: the context is parked after each global layer and closed after the last."""
    import torch

    from saf3r_kernels import KernelContext, Stride

    from saf3r_adapters.core.profile import Profile

    calls = []
    monkeypatch.setattr(KernelContext, "park", lambda self: calls.append("park"))
    real_close = KernelContext.close
    monkeypatch.setattr(KernelContext, "close", lambda self: calls.append("close") or real_close(self))
    handle = saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, "stride", stride=2))
    with handle:
        toy_model(torch.randn(1, 3, 3, 8, 12))
    assert calls == ["park"] * (len(handle.sites) - 1) + ["close"]


@pytest.mark.parametrize("variable, value", [("SAF3R_SPARSE_SDPA", "fast"), ("SAF3R_DINO_SCHEDULE", "sorted"),
                                             ("SAF3R_DINO_BLOCK_KERNEL", "tiles")])
def test_a_bad_kernel_setting_fails_at_patch_time(variable, value, monkeypatch, toy_registry, toy_model):
    """Every variable of ``saf3r_kernels.choices`` is read when the patch is made: one line naming it, before any
    forward, and nothing left patched."""
    import saf3r_adapters as saf3r
    from saf3r_adapters import Saf3rError
    from saf3r_kernels import choices

    monkeypatch.setenv(variable, value)
    expected = ", ".join(choices.VALUES[variable])
    with pytest.raises(Saf3rError, match=rf"^{variable}='{value}': expected one of {expected}$"):
        saf3r.patch(toy_model, "dense")
    assert not any("forward" in m.__dict__ for m in toy_model.modules())
