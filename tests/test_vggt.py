"""The VGGT adapter on the real upstream classes (facebookresearch/vggt): a tiny random-init VGGT on CPU, and
VGGT-1B's architecture on the meta device. (The adapter contract runs in test_contract.py.)"""
import pytest
import torch

from saf3r_vggt.adapter import HUB_ID, VGGTAdapter

pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")

import saf3r_adapters as saf3r  # noqa: E402
from saf3r_adapters import Anchor, Saf3rError  # noqa: E402
from saf3r_adapters.testing import assert_outputs_equal  # noqa: E402
from shared_data import RUN5  # noqa: E402
from upstream_checks import UpstreamModelChecks  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore:`torch.cuda.amp.autocast:FutureWarning")


class TestVGGT(UpstreamModelChecks):
    adapter = VGGTAdapter()
    model_name = "vggt"
    hub_id = HUB_ID
    pos_kwarg = "pos"
    output_keys = {"pose_enc", *(f"pose_enc_list.{i}" for i in range(4)), "depth", "depth_conf", "world_points",
                   "world_points_conf", "images"}
    full_size = (24, 16, 64)
    seed_profile = "vggt.json"

    @staticmethod
    def first_frame_block(model):
        return model.aggregator.frame_blocks[0]

    def test_global_blocks_are_the_sites_and_frame_blocks_the_frame_sites(self, tiny):
        assert [s.path for s in tiny.sites] == [f"aggregator.global_blocks.{i}.attn" for i in range(4)]
        with tiny.patch("stride", stride=3) as handle:
            patched = {name for name, m in tiny.model.named_modules() if "forward" in vars(m)}
        # the frame blocks' attention: dense, for the fused q/k preparation (Adapter.frame_sites)
        assert patched == {s.path for s in handle.sites} | {f"aggregator.frame_blocks.{i}.attn" for i in range(4)}

    def test_anchor_is_frame_0(self, tiny):
        assert self.adapter.anchor(tiny.model) == Anchor("static", 0)
        with tiny.patch("dense") as handle:
            tiny.run(tiny.inputs)
        assert (handle.last_layout.special_before, handle.last_layout.anchor_frame) == (5, 0)

    def test_unbatched_images(self, tiny):
        (images,), _ = tiny.inputs
        with tiny.patch("dense") as handle:
            out = tiny.run(((images[0],), {}))  # [S, 3, H, W]: VGGT adds the batch axis before the aggregator
        assert handle.last_layout.num_frames == images.shape[1]
        assert_outputs_equal(out, tiny.reference, "unbatched input, dense profile")

    def test_image_size_not_a_multiple_of_14_is_rejected(self, tiny):
        with tiny.patch("dense"), pytest.raises(Saf3rError, match="multiple of the patch size 14"):
            tiny.run(tiny.make_inputs((28, 41), batch=1, seed=5))

    def test_fp32_qk_norms_under_autocast(self, tiny):
        """CUDA autocast runs LayerNorm in fp32, so VGGT's q/k reach attention in fp32 while v is bf16: emulated
        on CPU by making q_norm/k_norm return fp32 under CPU bf16 autocast."""
        hooks = [norm.register_forward_hook(lambda module, args, output: output.float())
                 for site in tiny.sites for norm in (site.module.q_norm, site.module.k_norm)]
        try:
            with torch.autocast("cpu", dtype=torch.bfloat16):
                reference = tiny.run(tiny.inputs)
                with tiny.patch("dense"):
                    dense = tiny.run(tiny.inputs)
                with tiny.patch("qprobe_topk", stride=4):
                    sparse = tiny.run(tiny.inputs)
        finally:
            for hook in hooks:
                hook.remove()
        assert reference["depth"].dtype == torch.bfloat16
        assert_outputs_equal(dense, reference, "dense profile under autocast")
        assert all(torch.isfinite(v).all() for v in sparse.values())

    def test_build_rejects_unknown_models(self):
        with pytest.raises(Saf3rError, match="unknown model"):
            self.adapter.build("vggt-2b", "random")


def test_the_registry_resolves_vggt_models_to_this_adapter():
    model = VGGTAdapter().tiny()
    assert saf3r.get_registry().resolve(model).name == "vggt"
    assert not VGGTAdapter().matches(torch.nn.Linear(2, 2))


def test_the_profile_run_5_made_patches_vggt_1b_and_comes_off_exactly():
    # BENCHMARKS.md's call 3 checks this committed profile end to end on the device without searching again; it
    # must keep fitting the full-size architecture as the code changes.
    path = RUN5 / "profile_bench_profile.yaml"
    model = VGGTAdapter().build("vggt", "random", device="meta")
    forwards = [site.module.forward for site in VGGTAdapter().global_sites(model)]
    handle = saf3r.patch(model, path)
    assert handle.active and len(forwards) == 24
    assert [site.module.forward for site in VGGTAdapter().global_sites(model)] != forwards
    handle.remove()
    assert [site.module.forward for site in VGGTAdapter().global_sites(model)] == forwards
