"""The model knowledge each adapter declares (resolution setting, original-profile model, timing regions, lean path,
demo model, the HubAdapter io module), checked for every registered adapter against the model itself, and the
tools that read it: the original-profile importer, `saf3r adapters` and `saf3r demo --model`."""
import json

import pytest
import torch
from PIL import Image

import saf3r_adapters as saf3r
import toy_adapter
from saf3r_adapters import HubAdapter, OriginalModel, Saf3rError
from saf3r_adapters.cli import main as cli_main
from saf3r_adapters.core.registry import get_registry

ADAPTERS = sorted(get_registry().adapters)


def adapter_or_skip(name: str):
    adapter = get_registry().adapter(name)
    missing = adapter.missing_upstream()
    if missing:
        pytest.skip(f"{name}: upstream {', '.join(missing)} not installed ({adapter.install_advice()})")
    return adapter


class EncoderStandIn(torch.nn.Module):
    """What MapAnything preprocessing reads from a model: ``encoder.data_norm_type`` and ``encoder.patch_size``."""

    def __init__(self):
        super().__init__()
        self.encoder = torch.nn.Module()
        self.encoder.data_norm_type, self.encoder.patch_size = "dinov2", 14


def preprocess_or_skip(adapter, paths, resolution):
    try:
        return adapter.preprocess(EncoderStandIn(), paths, resolution)
    except ModuleNotFoundError as exc:  # MapAnything's normalizations live in uniception's encoders, which need timm
        pytest.skip(f"{adapter.name} preprocessing needs {exc.name}, not installed")


def processed_hw(adapter, paths, resolution) -> tuple[int, int]:
    (images,), _ = preprocess_or_skip(adapter, paths, resolution)
    if isinstance(images, list):  # MapAnything: one view dict per frame
        images = images[0]["img"][:, None]
    return tuple(images.shape[-2:])


@pytest.fixture
def photos(tmp_path):
    """Two 140×182 (H×W) images: the demo's default render size."""
    rng = torch.Generator().manual_seed(0)
    paths = []
    for i in range(2):
        pixels = (torch.rand(140, 182, 3, generator=rng) * 255).to(torch.uint8).numpy()
        paths.append(tmp_path / f"view_{i}.png")
        Image.fromarray(pixels).save(paths[-1])
    return paths


# ---- resolution ------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ADAPTERS)
def test_resolution_default_is_the_preprocessing_default(name, photos):
    adapter = adapter_or_skip(name)
    setting = adapter.resolution
    assert setting is not None and setting.meaning and str(setting.default) in setting.describe()
    assert processed_hw(adapter, photos, None) == processed_hw(adapter, photos, setting.default)


@pytest.mark.parametrize("name", ADAPTERS)
def test_resolution_for_an_image_keeps_its_size(name, photos):
    """What `saf3r demo` relies on: the resolution for 140×182 processes 140×182 images to within one patch."""
    adapter = adapter_or_skip(name)
    setting = adapter.resolution
    if setting.keeping is None:
        assert setting.for_image(140, 182) == setting.default
        return
    height, width = processed_hw(adapter, photos, setting.for_image(140, 182))
    assert abs(height - 140) < 14 and abs(width - 182) < 14


@pytest.mark.parametrize("name", ADAPTERS)
def test_a_bad_resolution_error_says_what_resolution_means(name, photos):
    adapter = adapter_or_skip(name)
    with pytest.raises(Saf3rError) as info:
        preprocess_or_skip(adapter, photos, 13)
    assert adapter.resolution.describe() in str(info.value)


def test_saf3r_adapters_lists_each_resolution_meaning(capsys):
    assert cli_main(["adapters"]) == 0
    out = capsys.readouterr().out
    for name in ADAPTERS:
        assert f"resolution: {get_registry().adapter(name).resolution.describe()}" in out
    assert "demo model: da3-small" in out


def test_run_help_points_to_saf3r_adapters_for_the_resolution(capsys):
    with pytest.raises(SystemExit):
        cli_main(["run", "--help"])
    assert "`saf3r adapters` lists them" in " ".join(capsys.readouterr().out.split())


# ---- original SAF3R profiles -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ADAPTERS)
def test_original_profile_model_has_the_declared_size(name):
    adapter = get_registry().adapter(name)
    original = adapter.original_profile
    if original is None:
        pytest.skip(f"{name}: the original SAF3R code profiled no {name} model")
    adapter_or_skip(name)
    model = adapter.build(original.model, "random", device="meta")
    sites = adapter.global_sites(model)
    assert adapter.model_identity(model) == original.model
    assert (len(sites), {s.num_heads for s in sites}) == (original.num_layers, {original.num_heads})


def test_original_profile_layer_counts_tell_the_models_apart():
    counts = [a.original_profile.num_layers for a in get_registry().adapters.values() if a.original_profile]
    assert len(counts) == len(set(counts)) == 3  # vggt, pi3, da3-giant


@pytest.mark.parametrize("name", [n for n in ADAPTERS if get_registry().adapter(n).original_profile])
def test_original_json_is_imported_for_the_adapter_declaring_its_layer_count(name, tmp_path):
    original = get_registry().adapter(name).original_profile
    path = tmp_path / "original.json"
    path.write_text(json.dumps({str(original.num_layers - 1): [{"mode": "skip", "head_ids": [0]}]}))
    prof = saf3r.load_profile(path)
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads) == (
        name, original.model, original.num_layers, original.num_heads)


class ToyWithOriginal(toy_adapter.ToyAdapter):
    name = "toy-original"
    original_profile = OriginalModel("toy-tiny", 2, 2)


class ToyWithOriginalPlugin:
    @saf3r.hookimpl
    def saf3r_register_adapters(register):
        register(ToyWithOriginal())


def test_the_importer_asks_the_registry(toy_registry, tmp_path):
    path = tmp_path / "original.json"
    path.write_text(json.dumps({"23": [{"mode": "skip", "head_ids": [0]}]}))
    with pytest.raises(Saf3rError, match=r"cannot tell which model .*\(24 layers\)"):  # no vggt adapter installed
        saf3r.load_profile(path)
    path.write_text(json.dumps({"1": [{"mode": "stride", "stride": 2, "head_ids": [1]}]}))
    with pytest.raises(Saf3rError, match=r"\(2 layers\)"):
        saf3r.load_profile(path)
    toy_registry.register_plugin(ToyWithOriginalPlugin, "toy-original")
    prof = saf3r.load_profile(path)
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads) == ("toy-original", "toy-tiny", 2, 2)
    assert prof.kinds() == [["dense", "dense"], ["dense", "stride"]]


# ---- timing regions and the lean path --------------------------------------------------------------------------------
def tiny_and_inputs(adapter):
    torch.manual_seed(0)
    model = adapter.tiny()
    args, kwargs = adapter.example_inputs(model, 2, adapter.tiny_image_hw)
    return model, args, kwargs


@pytest.mark.parametrize("name", ADAPTERS)
def test_timing_regions_are_disjoint_submodules_that_run(name):
    adapter = adapter_or_skip(name)
    model, args, kwargs = tiny_and_inputs(adapter)
    regions = adapter.timing_regions(model)
    assert regions, f"{name} declares no timing regions"
    path_of = {id(module): path for path, module in model.named_modules()}
    timed = [(region, path_of[id(module)]) for region, modules in regions.items() for module in modules]
    global_paths = [site.path for site in adapter.global_sites(model)]
    paths = [path for _, path in timed]
    assert len(set(paths)) == len(paths), "a module is in two regions"
    for region, path in timed:
        for other in paths + global_paths:
            assert not (other != path and (path + ".").startswith(other + ".")), f"{region}: {path} is inside {other}"
            assert not (other != path and other.startswith(path + ".") and other in global_paths), \
                f"{region}: {path} holds the global attention {other}"
    ran = set()
    hooks = [module.register_forward_hook(lambda m, a, o: ran.add(id(m)))
             for modules in regions.values() for module in modules]
    try:
        with torch.inference_mode():
            model(*args, **kwargs)
    finally:
        for hook in hooks:
            hook.remove()
    idle = [path for region, path in timed if id(dict(model.named_modules())[path]) not in ran]
    assert not idle, f"timed modules that never run: {idle}"


@pytest.mark.parametrize("name", ADAPTERS)
def test_lean_path_keeps_the_outputs_and_comes_off(name):
    adapter = adapter_or_skip(name)
    model, args, kwargs = tiny_and_inputs(adapter)
    handle = adapter.lean_path(model)
    if handle is None:
        pytest.skip(f"{name} has no lean path")
    try:
        with torch.inference_mode():
            lean = model(*args, **kwargs)
        assert handle.last_kept_bytes > 0 and handle.last_kept_dtype == torch.float32
        record = handle.describe([2, 3], adapter.tiny_image_hw)
        assert set(record["layer_output_bytes_fp32"]) == {"2", "3"} and record["keep_layers"]
        json.dumps(record)
    finally:
        handle.remove()
    assert not handle.active
    with torch.inference_mode():
        upstream = model(*args, **kwargs)
    for key, value in upstream.items():
        if isinstance(value, torch.Tensor):
            assert torch.equal(lean[key], value), key


@pytest.mark.parametrize("name", ADAPTERS)
def test_the_profiler_runs_on_the_lean_path_and_makes_the_same_profile(name, monkeypatch):
    # profile_model holds none of the outputs the lean path drops; with or without it the q/k/v scored, and so the
    # profile, are the same, and the model comes back as it was.
    adapter = adapter_or_skip(name)
    model, args, kwargs = tiny_and_inputs(adapter)
    probe = adapter.lean_path(model)
    if probe is None:
        pytest.skip(f"{name} has no lean path")
    probe.remove()
    entered = []
    lean_path = type(adapter).lean_path
    monkeypatch.setattr(type(adapter), "lean_path", lambda self, m, dtype=None: entered.append(m) or
                        lean_path(self, m, dtype))
    before = {path: dict(vars(module)) for path, module in model.named_modules()}
    scene = [(args, kwargs)]
    lean = saf3r.profile_model(model, scene, sparsity=0.5, adapter=adapter, progress=False)
    assert entered == [model] and lean.search["timing"]["lean_path"] is True
    assert {path: dict(vars(module)) for path, module in model.named_modules()} == before
    plain = saf3r.profile_model(model, scene, sparsity=0.5, adapter=adapter, progress=False, lean_path=False)
    assert len(entered) == 1 and plain.search["timing"]["lean_path"] is False
    assert lean.layers == plain.layers and lean.search["nmse"] == plain.search["nmse"]
    # A model already on its lean path is profiled as it is.
    with lean_path(adapter, model):
        again = saf3r.profile_model(model, scene, sparsity=0.5, adapter=adapter, progress=False)
    assert again.search["timing"]["lean_path"] is False and again.layers == lean.layers


# ---- HubAdapter ------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ADAPTERS)
def test_hub_adapters_read_their_resolution_from_their_io_module(name):
    adapter = get_registry().adapter(name)
    assert isinstance(adapter, HubAdapter)
    io = adapter.io()
    assert io.__name__ == type(adapter).__module__.rpartition(".")[0] + ".io"
    assert adapter.resolution is io.RESOLUTION
    with pytest.raises(Saf3rError, match=f"{name} adapter: unknown model 'no-such-model'"):
        adapter.build("no-such-model", "random")


class SmallHubModel(torch.nn.Module):
    def __init__(self, width: int = 4):
        super().__init__()
        self.linear = torch.nn.Linear(width, width)


class SmallHubAdapter(HubAdapter):
    name = "small"
    model_names = ("small-4", "small-8")
    model_class = f"{__name__}:SmallHubModel"
    io_module = "saf3r_da3.io"

    def init_kwargs(self, model_name, weights):
        return {"width": int(model_name.rpartition("-")[2])}


def test_hub_adapter_builds_its_model_class_with_its_init_kwargs(tmp_path):
    adapter = SmallHubAdapter()
    model = adapter.build("small-8", "random")
    assert isinstance(model, SmallHubModel) and model.linear.in_features == 8 and not model.training
    torch.save(model.state_dict(), tmp_path / "small.pt")
    assert torch.equal(adapter.build("small-8", str(tmp_path / "small.pt")).linear.weight, model.linear.weight)
    with pytest.raises(Saf3rError, match="does not fit SmallHubModel"):
        adapter.build("small-4", str(tmp_path / "small.pt"))
    assert adapter.io().__name__ == "saf3r_da3.io"


def test_hub_adapter_without_a_model_class_says_so():
    class NoModelClass(HubAdapter):
        name = "no-model-class"
        model_names = ("x",)

    with pytest.raises(Saf3rError, match="'no-model-class' sets no model_class"):
        NoModelClass().build("x", "random")


# ---- saf3r demo --model ----------------------------------------------------------------------------------------------
def test_demo_model_is_one_of_the_adapters_models():
    from saf3r_adapters.cli.commands.demo import default_model

    declared = {name: a.demo_model for name, a in get_registry().adapters.items() if a.demo_model is not None}
    assert declared == {"da3": "da3-small"}
    assert default_model() == "da3-small"
    for name, model_name in declared.items():
        assert model_name in get_registry().adapter(name).model_names


def test_demo_without_a_declared_demo_model_asks_for_one(toy_registry, tmp_path, capsys):
    assert cli_main(["demo", "--out", str(tmp_path / "demo"), "--quiet"]) == 2
    assert "no installed adapter declares a demo model; pass --model NAME" in capsys.readouterr().err
    assert not (tmp_path / "demo").exists()


def test_demo_refuses_an_unknown_model_before_writing(tmp_path, capsys):
    assert cli_main(["demo", "--model", "no-such-model", "--out", str(tmp_path / "demo"), "--quiet"]) == 2
    assert "unknown model 'no-such-model'" in capsys.readouterr().err
    assert not (tmp_path / "demo").exists()


def test_demo_runs_the_model_named(tmp_path, capsys):
    pytest.importorskip("depth_anything_3", reason="da3-base: pip install depth-anything-3 --no-deps")
    out = tmp_path / "demo"
    code = cli_main(["demo", "--model", "da3-base", "--weights", "random", "--out", str(out), "--device", "cpu",
                     "--views", "3", "--height", "42", "--width", "56", "--quiet"])
    assert code == 0, capsys.readouterr().err
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["model"] == "da3-base" and metrics["weights"] == "random"
    assert saf3r.load_profile(out / "profile.yaml").model == "da3-base"  # the profile was made for the model run
    assert capsys.readouterr().out.startswith("saf3r demo: da3-base, weights: ")
    assert (out / "sparse" / "depth.npz").is_file()
