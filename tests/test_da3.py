"""The Depth Anything 3 adapter against the real ``depth_anything_3`` package, on CPU with random-init models:
da3-small (4 global layers) and the adapter's tiny model (6-block ViT-S, global blocks 3 and 5)."""
import importlib.util
import json
import subprocess
import sys
import warnings

import pytest
import torch

import saf3r_adapters as saf3r
from saf3r_adapters import Profile, Saf3rError
from saf3r_adapters.core.registry import get_registry
from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip, Stride,
                           TokenLayout)
import shared_data

ADAPTER = get_registry().adapters.get("da3")
if ADAPTER is None:
    pytest.skip("the da3 adapter is not registered (pip install -e . to install saf3r's entry points)",
                allow_module_level=True)
_missing = [m for m in ADAPTER.requires if importlib.util.find_spec(m) is None]
if _missing:
    pytest.skip(f"{', '.join(_missing)} not installed; install with: {ADAPTER.install_hint}", allow_module_level=True)

OUTPUT_KEYS = ("depth", "depth_conf", "extrinsics", "intrinsics")
FRAMES, IMAGE_HW, GRID = 4, (56, 70), (4, 5)  # non-square grid
SEED_PROFILES = shared_data.SEED_PROFILES
# Max |Δ| / max |dense| of depth and depth confidence under the sparse profiles below: measured on these seeded
# random-init models at 0.0004 .. 0.0017; the bound leaves headroom for BLAS differences across machines.
MAX_RELATIVE_CHANGE = 0.02


@pytest.fixture(autouse=True)
def _no_grad():
    with torch.no_grad():
        yield


@pytest.fixture(scope="module")
def tiny():
    torch.manual_seed(0)
    return ADAPTER.tiny()


@pytest.fixture(scope="module")
def small():
    torch.manual_seed(0)
    return ADAPTER.build("da3-small", "random")


def images(model, batch=1, frames=FRAMES, hw=IMAGE_HW, seed=1):
    torch.manual_seed(seed)
    (x,), _ = ADAPTER.example_inputs(model, frames, hw, batch=batch)
    return x


@pytest.fixture(scope="module")
def tiny_ref(tiny):
    x = images(tiny, batch=2)
    with torch.no_grad():
        return x, tiny(x)


def mixed_profile(model):
    """Every kernel kind, DINO Top-K from both sources, over the tiny model's 2 global layers × 6 heads."""
    layers = [[DinoTopK(topk=2, source="dino"), DinoTopK(topk=2, source="qk"), AnchorFrame(), BroadcastAnchor(),
               OwnFrame(), QProbeTopK(stride=4)],
              [Stride(stride=4), Dense(), Skip(), DinoTopK(topk=2, mode="block", block=4),
               AnchorFrame(keep_special=False), QProbeTopK(topk=8)]]
    return Profile(adapter="da3", model=ADAPTER.model_identity(model), num_heads=6, layers=layers, head_dim=64)


def relative_change(ref, out, key):
    return ((ref[key] - out[key]).abs().max() / ref[key].abs().max()).item()


def hook_counts(model):
    return sum(len(m._forward_hooks) + len(m._forward_pre_hooks) for m in model.modules())


# ---- structure ------------------------------------------------------------------------------------------------------
def test_sites_and_identity(small, tiny):
    sites = ADAPTER.global_sites(small)
    assert [s.path for s in sites] == [f"backbone.pretrained.blocks.{i}.attn" for i in (5, 7, 9, 11)]
    assert [s.layer for s in sites] == [0, 1, 2, 3]
    assert all(s.num_heads == 6 and s.head_dim == 64 for s in sites)
    modules = dict(small.named_modules())
    assert all(modules[s.path] is s.module for s in sites)
    assert ADAPTER.model_identity(small) == "da3-small"
    assert [s.path for s in ADAPTER.global_sites(tiny)] == [f"backbone.pretrained.blocks.{i}.attn" for i in (3, 5)]
    assert ADAPTER.model_identity(tiny) == "da3-custom-d6-384-alt2"
    assert get_registry().resolve(small).name == get_registry().resolve(tiny).name == "da3"
    assert not ADAPTER.matches(torch.nn.Linear(2, 2))


def test_depth_anything_3_wrapper(small):
    try:
        from depth_anything_3.api import DepthAnything3
    except ImportError as exc:
        pytest.skip(f"the DepthAnything3 wrapper (depth_anything_3.api) does not import: {exc}; it needs the "
                    "package's full dependencies (pip install depth-anything-3)")
    wrapper = DepthAnything3(model_name="da3-small")
    wrapper.model.load_state_dict(small.state_dict())
    assert get_registry().resolve(wrapper).name == "da3"
    assert ADAPTER.model_identity(wrapper) == "da3-small"
    assert [s.path for s in ADAPTER.global_sites(wrapper)] == [
        f"model.backbone.pretrained.blocks.{i}.attn" for i in (5, 7, 9, 11)]
    x = images(small)
    ref = small(x)
    with saf3r.patch(wrapper, "dense"):
        out = wrapper.model(x)
    for key in OUTPUT_KEYS:
        assert torch.equal(ref[key], out[key]), key


def test_matches_does_not_import_upstream():
    code = ("import sys, torch; from saf3r_adapters.core.registry import get_registry; "
            "a = get_registry().adapter('da3'); assert not a.matches(torch.nn.Linear(2, 2)); "
            "assert 'depth_anything_3' not in sys.modules, 'matches() imported depth_anything_3'")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_example_inputs_are_imagenet_normalized(tiny):
    x = images(tiny, batch=2, frames=3)
    assert x.shape == (2, 3, 3, *IMAGE_HW)
    mean = torch.tensor([0.485, 0.456, 0.406]).view(3, 1, 1)
    std = torch.tensor([0.229, 0.224, 0.225]).view(3, 1, 1)
    rgb = x * std + mean
    assert rgb.min() >= -1e-6 and rgb.max() <= 1 + 1e-6


# ---- exactness of the dense profile, removal -----------------------------------------------------------------------
def test_dense_profile_is_bitwise_exact_da3_small(small):
    x = images(small)
    ref = small(x)
    with saf3r.patch(small, saf3r.uniform_profile(small, "dense")) as handle:
        out = small(x)
    assert handle.last_layout == TokenLayout(num_frames=FRAMES, grid=GRID, special_before=1)
    for key in OUTPUT_KEYS:
        assert torch.equal(ref[key], out[key]), key


def test_dense_profile_is_bitwise_exact_batch2(tiny, tiny_ref):
    x, ref = tiny_ref
    with saf3r.patch(tiny, "dense") as handle:
        out = tiny(x)
    assert handle.last_anchor.shape == (2,)
    for key in OUTPUT_KEYS:
        assert torch.equal(ref[key], out[key]), key


def test_remove_restores_exactly(tiny, tiny_ref):
    x, ref = tiny_ref
    keys = list(tiny.state_dict())
    hooks = hook_counts(tiny)
    handle = saf3r.patch(tiny, mixed_profile(tiny))
    assert hook_counts(tiny) > hooks
    assert all("forward" in s.module.__dict__ for s in handle.sites)
    tiny(x)
    handle.remove()
    handle.remove()  # twice is harmless
    assert not handle.active
    assert hook_counts(tiny) == hooks
    assert not any("forward" in m.__dict__ for m in tiny.modules())
    assert list(tiny.state_dict()) == keys
    out = tiny(x)
    for key in OUTPUT_KEYS:
        assert torch.equal(ref[key], out[key]), key


def test_context_manager(tiny):
    hooks = hook_counts(tiny)
    with saf3r.patch(tiny, saf3r.uniform_profile(tiny, "stride", stride=4)) as handle:
        assert handle.active and hook_counts(tiny) > hooks
        with pytest.raises(Saf3rError, match="already patched"):
            saf3r.patch(tiny, "dense")
    assert not handle.active and hook_counts(tiny) == hooks
    assert not any("forward" in m.__dict__ for m in tiny.modules())


# ---- sparse profiles ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("profile", ["stride4", "mixed"])
def test_sparse_profile_changes_outputs_boundedly(tiny, tiny_ref, profile):
    x, ref = tiny_ref
    prof = saf3r.uniform_profile(tiny, "stride", stride=4) if profile == "stride4" else mixed_profile(tiny)
    with saf3r.patch(tiny, prof) as handle:
        out = tiny(x)
    assert handle.last_layout == TokenLayout(num_frames=FRAMES, grid=GRID, special_before=1)
    for key in OUTPUT_KEYS:
        assert out[key].shape == ref[key].shape and torch.isfinite(out[key]).all(), key
    for key in ("depth", "depth_conf"):
        change = relative_change(ref, out, key)
        assert 0 < change < MAX_RELATIVE_CHANGE, (key, change)


def test_sparse_profile_da3_small(small):
    x = images(small)
    ref = small(x)
    with saf3r.patch(small, saf3r.uniform_profile(small, "stride", stride=4)):
        out = small(x)
    for key in ("depth", "depth_conf"):
        change = relative_change(ref, out, key)
        assert 0 < change < MAX_RELATIVE_CHANGE, (key, change)


# ---- anchor (reference view) and DINO tap -------------------------------------------------------------------------
@pytest.fixture
def selection_spy(monkeypatch):
    """Records the ``b_idx`` that the upstream ViT's own reference-view selection returns (test-only wrapper)."""
    from depth_anything_3.model.dinov2 import vision_transformer

    chosen = []
    real = vision_transformer.select_reference_view

    def spy(x, strategy="saddle_balanced"):
        chosen.append(real(x, strategy=strategy))
        return chosen[-1]

    monkeypatch.setattr(vision_transformer, "select_reference_view", spy)
    return chosen


def test_anchor_capture_matches_upstream_reorder(tiny, selection_spy):
    x = images(tiny, batch=2, seed=3)
    with saf3r.patch(tiny, "dense") as handle:
        for strategy in ("saddle_balanced", "saddle_sim_range", "middle"):
            selection_spy.clear()
            tiny(x, ref_view_strategy=strategy)
            assert len(selection_spy) == 1
            assert torch.equal(handle.last_anchor, selection_spy[0]), strategy
        assert handle.last_anchor.tolist() == [FRAMES // 2] * 2  # "middle": the anchor is not input frame 0
        # DepthAnything3.forward passes everything positionally; the strategy still reaches the capture
        tiny(x, None, None, [], False, False, "middle")
        assert handle.last_anchor.tolist() == [FRAMES // 2] * 2
        tiny(x)  # default strategy
        assert torch.equal(handle.last_anchor, selection_spy[-1])


def test_anchor_is_frame_0_without_reordering(tiny, selection_spy):
    x = images(tiny, batch=2)
    with saf3r.patch(tiny, "dense") as handle:
        selection_spy.clear()
        tiny(x[:, :2], ref_view_strategy="middle")  # fewer than THRESH_FOR_REF_SELECTION frames
        assert handle.last_anchor.tolist() == [0, 0] and not selection_spy
        extrinsics = torch.eye(4).expand(2, FRAMES, 4, 4).clone()
        extrinsics[..., :3, 3] = torch.randn(2, FRAMES, 3)
        intrinsics = torch.tensor([[60.0, 0, 35], [0, 60.0, 28], [0, 0, 1]]).expand(2, FRAMES, 3, 3)
        tiny(x, extrinsics=extrinsics, intrinsics=intrinsics, ref_view_strategy="middle")  # poses: no reordering
        assert handle.last_anchor.tolist() == [0, 0] and not selection_spy


def test_dino_tap_is_in_global_block_frame_order(tiny):
    x = images(tiny, batch=2)
    tap = ADAPTER.dino_tap(tiny)
    layout = TokenLayout(num_frames=FRAMES, grid=GRID, special_before=1)
    captured = []
    hook = tap.module.register_forward_hook(lambda m, a, out: captured.append(tap.select(out, layout).clone()))
    try:
        tiny(x, ref_view_strategy="first")
        tiny(x, ref_view_strategy="middle")  # reference view 2 moves to sequence position 0: order [2, 0, 1, 3]
    finally:
        hook.remove()
    in_input_order, reordered = captured
    assert reordered.shape == (2, FRAMES, GRID[0] * GRID[1], 384)
    torch.testing.assert_close(reordered, in_input_order[:, [2, 0, 1, 3]], rtol=1e-5, atol=1e-5)


# ---- errors ---------------------------------------------------------------------------------------------------------
def test_input_size_not_multiple_of_14(tiny):
    with saf3r.patch(tiny, "dense"):
        with pytest.raises(Saf3rError, match="56x64"):
            tiny(images(tiny, hw=(56, 64)))
        with pytest.raises(Saf3rError, match=r"\[B, S, 3, H, W\]"):
            tiny.backbone(torch.zeros(FRAMES, 3, *IMAGE_HW))


def test_attn_mask_is_refused(tiny):
    with saf3r.patch(tiny, "dense") as handle:
        n = FRAMES * (1 + GRID[0] * GRID[1])
        with pytest.raises(Saf3rError, match="attn_mask"):
            handle.sites[0].module(torch.zeros(1, n, 384), None, attn_mask=torch.ones(1, n, n, dtype=torch.bool))


def test_profile_for_another_model(small, tiny):
    with pytest.raises(Saf3rError, match="4 global layers"):
        saf3r.patch(tiny, saf3r.uniform_profile(small, "stride", stride=4))
    other = Profile(adapter="vggt", model="vggt", num_heads=6, layers=[[Dense()] * 6] * 2)
    with pytest.raises(Saf3rError, match="adapter 'vggt'"):
        saf3r.patch(tiny, other)
    vggt_seed = SEED_PROFILES / "vggt.json"
    if not vggt_seed.exists():
        pytest.skip(f"{vggt_seed} not present")
    with pytest.raises(Saf3rError, match="out of range"):
        saf3r.patch(small, vggt_seed)
    assert not any("forward" in m.__dict__ for m in small.modules())


# ---- released architectures on the meta device, seed profiles ------------------------------------------------------
def build_on_meta(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # evo missing: the 3D-Gaussian branch is left out, with a warning
        model = ADAPTER.build(name, "random", device="meta")
    assert next(model.parameters()).device.type == "meta"
    return model


@pytest.mark.parametrize("name, prefix", [("da3-giant", ""), ("da3nested-giant-large", "da3.")])
def test_giant_seed_profiles_fit_the_giant_architecture(name, prefix):
    model = build_on_meta(name)
    assert ADAPTER.model_identity(model) == name
    sites = ADAPTER.global_sites(model)
    assert [s.path for s in sites] == [f"{prefix}backbone.pretrained.blocks.{i}.attn" for i in range(13, 40, 2)]
    assert all(s.num_heads == 24 and s.head_dim == 64 for s in sites)
    seeds = [SEED_PROFILES / "da3-giant.json", SEED_PROFILES / "da3-giant-adjusted.json"]
    if not all(p.exists() for p in seeds):
        pytest.skip(f"seed profiles not present under {SEED_PROFILES}")
    for path in seeds:
        profile = saf3r.load_profile(path, model)
        assert (profile.adapter, profile.num_layers, profile.num_heads) == ("da3", 14, 24)
        assert any(kind != "dense" for heads in profile.kinds() for kind in heads)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # nested: "profile was made for da3-giant"
            with saf3r.patch(model, profile) as handle:
                assert len(handle.sites) == 14
    if prefix:
        with pytest.raises(Saf3rError, match="no cross-view attention"):
            ADAPTER.global_sites(model.da3_metric)


def test_giant_gaussian_branch(monkeypatch):
    """Kept when its code imports (needs evo); else left out with a warning, the rest of the model unchanged."""
    from saf3r_da3 import adapter as da3_adapter

    if da3_adapter._gaussian_branch_importable():
        model = ADAPTER.build("da3-giant", "random", device="meta")
        assert model.gs_head is not None and model.gs_adapter is not None
    monkeypatch.setattr(da3_adapter, "_gaussian_branch_importable", lambda: False)
    with pytest.warns(UserWarning, match="evo"):
        model = ADAPTER.build("da3-giant", "random", device="meta")
    assert model.gs_head is None and model.gs_adapter is None
    assert len(ADAPTER.global_sites(model)) == 14


# ---- building from weights ----------------------------------------------------------------------------------------
def test_build_from_local_weights(small, tiny, tmp_path):
    from safetensors.torch import save_file

    folder = tmp_path / "DA3-SMALL"
    folder.mkdir()
    # As the Hub checkpoints are saved: keys of the DepthAnything3 wrapper ("model."), tied tensors stored once.
    state = {}
    for key, tensor in small.state_dict().items():
        if not any(tensor.data_ptr() == kept.data_ptr() for kept in state.values()):
            state[f"model.{key}"] = tensor
    assert len(state) < len(small.state_dict())  # DualDPT ties its aux output convs
    save_file(state, str(folder / "model.safetensors"))
    (folder / "config.json").write_text(json.dumps({"model_name": "da3-small"}))
    built = ADAPTER.build("da3-small", str(folder))
    assert not built.training
    reference = small.state_dict()
    assert all(torch.equal(v, reference[k]) for k, v in built.state_dict().items())
    built_from_file = ADAPTER.build("da3-small", str(folder / "model.safetensors"))
    assert torch.equal(built_from_file.backbone.pretrained.cls_token, small.backbone.pretrained.cls_token)

    with pytest.raises(Saf3rError, match="holds da3-small weights, not da3-base"):
        ADAPTER.build("da3-base", str(folder))
    torch.save(tiny.state_dict(), tmp_path / "tiny.pt")
    with pytest.raises(Saf3rError, match="does not fit"):
        ADAPTER.build("da3-small", str(tmp_path / "tiny.pt"))
    with pytest.raises(Saf3rError, match="no model.safetensors"):
        ADAPTER.build("da3-small", str(tmp_path))
    with pytest.raises(Saf3rError, match="not a file, a folder, a Hub id"):
        ADAPTER.build("da3-small", str(tmp_path / "missing" / "weights.pt"))
    with pytest.raises(Saf3rError, match="da3 adapter: unknown model"):
        ADAPTER.build("da3-tiny", "random")


def test_build_offline_hub_weights(monkeypatch, tmp_path):
    import huggingface_hub.constants

    monkeypatch.setattr(huggingface_hub.constants, "HF_HUB_OFFLINE", True)
    monkeypatch.setattr(huggingface_hub.constants, "HF_HUB_CACHE", str(tmp_path))
    with pytest.raises(Saf3rError, match="depth-anything/DA3-SMALL.*cannot be reached"):
        ADAPTER.build("da3-small", "depth-anything/DA3-SMALL")


# ---- lean path ------------------------------------------------------------------------------------------------------
def test_lean_path_changes_no_output_and_restores_exactly(tiny, tiny_ref):
    x, ref = tiny_ref
    vit = tiny.backbone.pretrained
    handle = ADAPTER.lean_path(tiny)
    assert handle.active and "get_intermediate_layers" in vars(vit)
    with pytest.raises(Saf3rError, match="already runs the lean path"):
        ADAPTER.lean_path(tiny)
    with handle:
        out = tiny(x)
        with saf3r.patch(tiny, mixed_profile(tiny)):  # combines with a patch
            sparse = tiny(x)
    for key in OUTPUT_KEYS:
        assert torch.equal(ref[key], out[key]), key
    assert not handle.active and "get_intermediate_layers" not in vars(vit)
    with saf3r.patch(tiny, mixed_profile(tiny)):
        sparse_ref = tiny(x)
    for key in OUTPUT_KEYS:
        assert torch.equal(sparse_ref[key], sparse[key]), key
    # what it keeps: the normalized features of the layers the heads read, [B, S, P, 2C] fp32 each
    layers, p, c = len(tiny.backbone.out_layers), GRID[0] * GRID[1], vit.embed_dim
    assert handle.last_kept_bytes == layers * x.shape[0] * x.shape[1] * p * 2 * c * 4


def test_lean_path_drops_the_raw_layer_outputs(tiny):
    """Upstream returns camera tokens that are views of the raw outputs, which keeps them alive through the heads;
    the lean path's camera tokens own their memory."""
    x = images(tiny)
    vit = tiny.backbone.pretrained
    seen = {}
    hook = tiny.head.register_forward_pre_hook(lambda m, args: seen.setdefault("feats", args[0]) and None)
    try:
        tiny(x)
        upstream = [cam.untyped_storage().nbytes() for _, cam in seen.pop("feats")]
        with ADAPTER.lean_path(tiny):
            tiny(x)
        lean = [cam.untyped_storage().nbytes() for _, cam in seen.pop("feats")]
    finally:
        hook.remove()
    tokens = 1 + vit.num_register_tokens + GRID[0] * GRID[1]
    assert all(n == x.shape[1] * tokens * 2 * vit.embed_dim * 4 for n in upstream)  # the whole raw output
    assert all(n == x.shape[1] * 2 * vit.embed_dim * 4 for n in lean)  # the camera tokens alone


def cpu_peak_bytes(fn) -> int:
    """Peak of live CPU allocations during ``fn()`` above its start, from the profiler's memory events (each op's
    own allocations at its start, frees where they happen; transients inside one op are not seen)."""
    from torch.profiler import ProfilerActivity, profile

    with profile(activities=[ProfilerActivity.CPU], profile_memory=True) as prof:
        fn()
    current = peak = 0
    for event in sorted(prof.events(), key=lambda e: e.time_range.start):
        current += event.self_cpu_memory_usage
        peak = max(peak, current)
    return peak


def test_lean_path_lowers_the_peak_by_the_raw_layer_outputs(tiny):
    x = images(tiny, frames=6)
    vit = tiny.backbone.pretrained
    upstream = cpu_peak_bytes(lambda: tiny(x))
    with ADAPTER.lean_path(tiny):
        lean = cpu_peak_bytes(lambda: tiny(x))
    raw = len(tiny.backbone.out_layers) * 6 * (1 + vit.num_register_tokens + GRID[0] * GRID[1]) * 2 * vit.embed_dim * 4
    # measured: 1.48 MB lower for 1.55 MB of raw outputs (the heads' own buffers move the peak a little)
    assert upstream - lean >= 0.8 * raw, (upstream, lean, raw)


def test_lean_path_runs_the_mlps_in_token_chunks(tiny, tiny_ref, monkeypatch):
    """Forced to a few tokens per chunk, every block's MLP runs chunked, and the outputs stay those of upstream."""
    from saf3r_da3 import lean as lean_module

    x, ref = tiny_ref
    vit = tiny.backbone.pretrained
    monkeypatch.setattr(lean_module, "MLP_CHUNK_BYTES", 1)  # one token per chunk
    calls = []
    first_linear = next(m for m in vit.blocks[0].mlp.modules() if isinstance(m, torch.nn.Linear))
    hook = first_linear.register_forward_hook(lambda m, args, out: calls.append(args[0].shape[0]))
    try:
        with ADAPTER.lean_path(tiny):
            assert all("forward" in vars(block.mlp) for block in vit.blocks)
            out = tiny(x)
    finally:
        hook.remove()
    assert calls and set(calls) == {1}, calls[:5]
    assert all("forward" not in vars(block.mlp) for block in vit.blocks)
    for key in OUTPUT_KEYS:  # the same rows; a BLAS may pick another kernel for a chunk's shape: the last bits
        torch.testing.assert_close(out[key], ref[key], rtol=1e-5, atol=1e-5, msg=key)
