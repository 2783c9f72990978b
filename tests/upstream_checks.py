"""Checks shared by the tests of adapters for real upstream models whose global attention gets RoPE positions
(VGGT, π³): tiny random-init models of the upstream classes, and the full-size architecture on the meta device.

A test module subclasses :class:`UpstreamModelChecks` and sets the class attributes.
"""
from __future__ import annotations


import pytest
import torch
from torch import nn

import saf3r_adapters as saf3r
from saf3r_adapters import Adapter, Saf3rError
from saf3r_adapters.testing import (ContractCase, PreparedCase, assert_layout_matches_positions,
                                    assert_outputs_equal, recording_calls, relative_change)
import shared_data

SEED_PROFILES = shared_data.SEED_PROFILES
"""The original SAF3R profiles (not shipped: they carry no license); tests that need them skip without them."""


class UpstreamModelChecks:
    adapter: Adapter
    model_name: str
    hub_id: str
    pos_kwarg: str
    """Name of the RoPE position argument the global attention receives."""
    output_keys: set[str]
    """Every tensor of the model output, flattened (``saf3r_adapters.testing.flatten_outputs``)."""
    full_size: tuple[int, int, int]
    """(global layers, heads, head dim) of the released model."""
    seed_profile: str

    @staticmethod
    def first_frame_block(model: nn.Module) -> nn.Module:
        """The first frame-wise block: its input ``[B·S, T, C]`` holds each frame's special tokens, then the DINO
        patch tokens as they are."""
        raise NotImplementedError

    @pytest.fixture(scope="class")
    @classmethod
    def tiny(cls) -> PreparedCase:
        return PreparedCase(ContractCase(cls.adapter))

    @pytest.fixture(scope="class")
    @classmethod
    def full_size_model(cls) -> nn.Module:
        return cls.adapter.build(cls.model_name, "random", device="meta")

    def test_output_keys(self, tiny):
        assert set(tiny.reference) == self.output_keys

    def test_layout_matches_rope_positions(self, tiny):
        for inputs in (tiny.inputs, tiny.make_inputs(tiny.case.other_image_hw, batch=2, seed=2)):
            with recording_calls([s.module for s in tiny.sites]) as calls, tiny.patch("dense") as handle:
                tiny.run(inputs)
            assert len(calls) == len(tiny.sites)
            for _, args, kwargs in calls:
                assert_layout_matches_positions(handle.last_layout, kwargs[self.pos_kwarg])

    def test_dino_tap_gives_the_patch_tokens_the_model_uses(self, tiny):
        tap = self.adapter.dino_tap(tiny.model)
        outputs = []
        hook = tap.module.register_forward_hook(lambda module, args, output: outputs.append(output))
        try:
            with recording_calls([self.first_frame_block(tiny.model)]) as calls, tiny.patch("dense") as handle:
                tiny.run(tiny.inputs)
        finally:
            hook.remove()
        layout = handle.last_layout
        features = tap.select(outputs[0], layout)  # [B, S, P, C]
        _, args, kwargs = calls[0]
        tokens = (args[0] if args else kwargs["x"]).reshape(*features.shape[:2], layout.tokens_per_frame, -1)
        assert torch.equal(features, tokens[:, :, layout.special_before:])

    def test_mixed_profile_with_both_dino_topk_sources(self, tiny):
        def profile(dino_source: str):
            return tiny.profile_of([{"kind": "dino_topk", "topk": 2, "source": dino_source},
                                    {"kind": "dino_topk", "topk": 2, "source": "qk"},
                                    {"kind": "stride", "stride": 3}, {"kind": "qprobe_topk", "stride": 4}])

        with tiny.patch(profile("dino")):
            with_dino = tiny.run(tiny.inputs)
        with tiny.patch(profile("qk")):
            qk_only = tiny.run(tiny.inputs)
        change = relative_change(with_dino, tiny.reference)
        assert 0 < max(change.values()) <= tiny.case.max_relative_change
        assert all(torch.isfinite(v).all() for v in with_dino.values())
        assert max(relative_change(with_dino, qk_only).values()) > 0, "DINO-sourced heads ignored the DINO tap"
        assert_outputs_equal(tiny.run(tiny.inputs), tiny.reference, "after the patches were removed")

    def test_full_size_architecture_on_the_meta_device(self, full_size_model):
        sites = self.adapter.global_sites(full_size_model)
        assert (len(sites), sites[0].num_heads, sites[0].head_dim) == self.full_size
        assert self.adapter.model_identity(full_size_model) == self.model_name
        assert self.adapter.matches(full_size_model)
        tensors = [*full_size_model.parameters(), *full_size_model.buffers()]
        assert all(t.is_meta for t in tensors), "build(device=...) left tensors on another device"

    def test_seed_profile_fits_the_full_size_model_only(self, full_size_model, tiny):
        path = SEED_PROFILES / self.seed_profile
        if not path.exists():
            pytest.skip(f"the original SAF3R profile {path} is not here (download it from jndeng/SAF3R)")
        profile = saf3r.load_profile(path, model=full_size_model)
        assert (profile.adapter, profile.model, profile.num_layers, profile.num_heads) == \
               (self.adapter.name, self.model_name, *self.full_size[:2])
        handle = saf3r.patch(full_size_model, profile)
        assert len(handle.sites) == self.full_size[0]
        handle.remove()
        assert not any("forward" in vars(site.module) for site in handle.sites)
        with pytest.raises(Saf3rError, match="global layers"):
            saf3r.patch(tiny.model, saf3r.load_profile(path))

    def test_hub_weights_offline_is_one_clear_error(self, monkeypatch, tmp_path):
        from huggingface_hub import constants

        monkeypatch.setattr(constants, "HF_HUB_OFFLINE", True)
        monkeypatch.setattr(constants, "HF_HUB_CACHE", str(tmp_path))
        with pytest.raises(Saf3rError, match="offline"):
            self.adapter.build(self.model_name, self.hub_id)
