"""The π³ adapter on the real upstream classes (yyfz/Pi3): a tiny random-init Pi3 on CPU, and Pi3's architecture on
the meta device. (The adapter contract runs in test_contract.py.)"""
import pytest
import torch

from saf3r_pi3.adapter import HUB_ID, Pi3Adapter

pytest.importorskip("pi3", reason=f"upstream π³ is not installed: {Pi3Adapter.install_hint}")

import saf3r_adapters as saf3r  # noqa: E402
from saf3r_adapters import Anchor, Saf3rError  # noqa: E402
from upstream_checks import UpstreamModelChecks  # noqa: E402


class TestPi3(UpstreamModelChecks):
    adapter = Pi3Adapter()
    model_name = "pi3"
    hub_id = HUB_ID
    pos_kwarg = "xpos"
    output_keys = {"points", "local_points", "conf", "camera_poses"}
    full_size = (18, 16, 64)
    seed_profile = "pi3.json"

    @staticmethod
    def first_frame_block(model):
        return model.decoder[0]

    def test_sites_are_the_odd_decoder_blocks(self, tiny):
        assert [(s.layer, s.path) for s in tiny.sites] == [(0, "decoder.1.attn"), (1, "decoder.3.attn"),
                                                           (2, "decoder.5.attn")]
        with tiny.patch("stride", stride=3) as handle:
            patched = {name for name, m in tiny.model.named_modules() if "forward" in vars(m)}
        # and the even (frame-wise) blocks' attention, dense, for the fused q/k preparation (Adapter.frame_sites)
        assert patched == {s.path for s in handle.sites} | {f"decoder.{i}.attn" for i in (0, 2, 4)}

    def test_no_anchor_and_five_registers(self, tiny):
        assert self.adapter.anchor(tiny.model) == Anchor("none")
        with tiny.patch("dense") as handle:
            tiny.run(tiny.inputs)
        assert (handle.last_layout.special_before, handle.last_layout.special_after) == (5, 0)

    def test_attn_bias_is_refused(self, tiny):
        site = tiny.sites[0]
        x = torch.zeros(1, 4, site.num_heads * site.head_dim)
        with tiny.patch("dense"), pytest.raises(Saf3rError, match="attn_bias"):
            site.module(x, attn_bias=torch.zeros(1, 4, 4))

    def test_image_size_not_a_multiple_of_14_is_rejected(self, tiny):
        with tiny.patch("dense"), pytest.raises(Saf3rError, match="multiple of the patch size 14"):
            tiny.run(tiny.make_inputs((27, 42), batch=1, seed=5))

    def test_kept_keys_get_every_sdpa_backend_and_the_dense_call_keeps_upstreams(self, tiny, monkeypatch):
        """Upstream allows flash alone for bf16 (``FlashAttentionRope``). A patched layer's all-dense call keeps that;
        the kernels' calls on their kept keys get saf3r's choice: every backend back under ``torch`` (cuDNN first on
        Hopper, faster than flash at the kept keys' shapes), flash with its fallbacks under ``default`` for a
        forward this small; the upstream state is back after each call."""
        import sys

        seen = {"run_layer": [], "attend": []}  # by the function that called SDPA
        real = torch.nn.functional.scaled_dot_product_attention

        def recording(q, k, v, *args, **kwargs):
            caller = sys._getframe(1).f_code.co_name
            seen.setdefault(caller, []).append((q.dtype, torch.backends.cuda.cudnn_sdp_enabled(),
                                                torch.backends.cuda.flash_sdp_enabled()))
            return real(q, k, v, *args, **kwargs)

        monkeypatch.setattr(torch.nn.functional, "scaled_dot_product_attention", recording)
        camera_head = tiny.model.camera_head.forward

        def camera_head_in_fp32(*args, **kwargs):  # its SVD and det have no bf16 kernel on the CPU
            with torch.autocast("cpu", enabled=False):
                return camera_head(*(a.float() if torch.is_tensor(a) else a for a in args), **kwargs)

        monkeypatch.setattr(tiny.model.camera_head, "forward", camera_head_in_fp32)
        for choice, kept_keys_on_cudnn in (("torch", True), ("default", False)):
            monkeypatch.setenv("SAF3R_SPARSE_SDPA", choice)
            seen.update(run_layer=[], attend=[])
            for kind in ("dense", "stride"):
                with tiny.patch(kind, stride=3) if kind == "stride" else tiny.patch(kind):
                    with torch.autocast("cpu", dtype=torch.bfloat16):
                        tiny.run(tiny.inputs)
            assert seen["run_layer"] and set(seen["run_layer"]) == {(torch.bfloat16, False, True)}  # the dense plan
            assert seen["attend"] and set(seen["attend"]) == {(torch.bfloat16, kept_keys_on_cudnn, True)}, choice
            assert torch.backends.cuda.cudnn_sdp_enabled()

    def test_build_rejects_unknown_models(self):
        with pytest.raises(Saf3rError, match="unknown model"):
            self.adapter.build("pi3x", "random")


def test_the_registry_resolves_pi3_models_to_this_adapter():
    model = Pi3Adapter().tiny()
    assert saf3r.get_registry().resolve(model).name == "pi3"
