"""The saf3r profile: YAML round trip, validation errors (each naming the file and the offending key), model checks,
sparsity; load_profile by built-in name and from hf:// offline."""
import copy
import json

import pytest
import yaml

import saf3r_adapters as saf3r
from saf3r_adapters import Profile, Saf3rError
from saf3r_adapters.core.adapter import AttnSite
from saf3r_kernels import AnchorFrame, Dense, DinoTopK, QProbeTopK, Skip, Stride, TokenLayout
from toy_adapter import ToyAdapter

SPECS = [Dense(), Stride(4), Stride(4, offset=2, keep_anchor=False), QProbeTopK(stride=4, keep_special=False),
         QProbeTopK(topk=64), AnchorFrame(keep_special=False), DinoTopK(source="qk", mode="block", block=16), Skip()]


def make_profile(**overrides) -> Profile:
    fields = dict(adapter="toy", model="toy-tiny", num_heads=3, head_dim=16,
                  layers=[SPECS[0:3], SPECS[3:6], [SPECS[6], SPECS[7], SPECS[1]]],
                  provenance={"made_by": "test", "calibration": ["a.jpg", "b.jpg"]},
                  search={"target_sparsity": 0.5, "achieved": 0.4812, "nmse": {0: [0.01, 0.02, 0.0]}})
    return Profile(**{**fields, **overrides})


def test_yaml_round_trip(tmp_path):
    prof = make_profile()
    path = prof.save(tmp_path / "sub" / "saf3r_profile.yaml")
    loaded = Profile.load(path)
    assert loaded == prof
    assert loaded.search == prof.search and loaded.provenance == prof.provenance
    data = yaml.safe_load(path.read_text())
    assert data["saf3r_profile"] == 1 and sorted(data["layers"]) == [0, 1, 2]
    assert data["layers"][0] == ["dense", "stride-s4", "stride-s4-o2-no_anchor"]
    assert data["kernels"]["stride-s4"] == {"kind": "stride", "stride": 4, "offset": 0, "keep_special": True,
                                           "keep_anchor": True}


def test_round_trip_without_search_or_head_dim(tmp_path):
    prof = make_profile(search=None, head_dim=None, provenance={})
    assert Profile.load(prof.save(tmp_path / "p.yaml")) == prof
    assert "search" not in prof.to_dict() and "head_dim" not in prof.to_dict()["model"]


def test_a_saf3r_profile_written_as_json_loads(tmp_path):
    """JSON has string keys only: layer "0" is layer 0."""
    prof = make_profile()
    path = tmp_path / "profile.json"
    path.write_text(json.dumps(prof.to_dict()))
    assert saf3r.load_profile(path) == Profile.from_dict(json.loads(json.dumps(prof.to_dict())))
    assert saf3r.load_profile(path).layers == prof.layers


def test_queries():
    prof = make_profile()
    assert prof.num_layers == 3
    assert prof.kinds()[2] == ["dino_topk", "skip", "stride"]
    assert prof.counts()["stride-s4"] == 2
    assert prof.uses(DinoTopK) and not make_profile(layers=[[Dense()] * 3]).uses(DinoTopK)


def test_heads_per_layer_are_checked_on_construction():
    with pytest.raises(Saf3rError, match="profile layer 1: 2 heads, expected 3"):
        make_profile(layers=[[Dense()] * 3, [Dense()] * 2])


# ---- validation -------------------------------------------------------------------------------------------------
def _set(path, value):
    def edit(data):
        *parents, last = path
        for key in parents:
            data = data[key]
        data[last] = value
    return edit


def _delete(*path):
    def edit(data):
        *parents, last = path
        for key in parents:
            data = data[key]
        del data[last]
    return edit


INVALID = {
    "unknown kernel name": (_set(("layers", 1, 2), "stride-s5"), r"layers\.1\[2\]: unknown kernel 'stride-s5'"),
    "unknown kind": (_set(("kernels", "dense"), {"kind": "sparse"}), r"kernels\.dense: unknown kernel kind 'sparse'"),
    "unknown kernel parameter": (_set(("kernels", "stride-s4", "step"), 2), "unknown parameter 'step'"),
    "bad kernel parameter type": (_set(("kernels", "stride-s4", "stride"), "4"),
                                  r"kernels\.stride-s4\.stride: expected int, got '4'"),
    "bad kernel parameter value": (_set(("kernels", "stride-s4", "offset"), 7), "offset must be in"),
    "unknown top-level key": (_set(("heads",), 3), r"unknown key\(s\) heads"),
    "unknown model key": (_set(("model", "depth"), 12), r"model: unknown key\(s\) depth"),
    "schema version": (_set(("saf3r_profile",), 2), "saf3r_profile version 2 is not supported"),
    "no schema version": (_delete("saf3r_profile"), "saf3r_profile version None is not supported"),
    "layer missing": (_delete("layers", 1), r"layers\.1 missing \(model.num_layers is 3\)"),
    "layer out of range": (_set(("layers", 3), ["dense"] * 3), r"layers\.3: layer out of range"),
    "too few heads": (_set(("layers", 0), ["dense"] * 2), r"layers\.0: expected a list of 3 kernel names"),
    "too many heads": (_set(("layers", 2), ["dense"] * 4), r"layers\.2: expected a list of 3 kernel names"),
    "layer not a list": (_set(("layers", 2), "dense"), r"layers\.2: expected a list of 3 kernel names"),
    "num_heads type": (_set(("model", "num_heads"), "3"), "num_heads must be int, got '3'"),
    "num_layers type": (_set(("model", "num_layers"), True), "num_layers must be int, got True"),
    "head_dim type": (_set(("model", "head_dim"), "16"), "head_dim must be int, got '16'"),
    "adapter type": (_set(("model", "adapter"), 7), "adapter must be str, got 7"),
    "model name missing": (_delete("model", "name"), "missing key 'name'"),
    "model not a mapping": (_set(("model",), "toy"), "model must be dict"),
    "kernels not a mapping": (_set(("kernels",), ["dense"]), "kernels must be dict"),
    "layers not a mapping": (_set(("layers",), [["dense"] * 3] * 3), "layers must be dict"),
    "kernel name not hashable": (_set(("layers", 0, 0), ["dense"]), r"layers\.0\[0\]: unknown kernel \['dense'\]"),
    "provenance type": (_set(("provenance",), "by hand"), "provenance must be dict"),
    "search type": (_set(("search",), [0.5]), "search must be dict"),
}


@pytest.mark.parametrize("case", INVALID)
def test_validation_errors_name_file_and_key(tmp_path, case):
    edit, message = INVALID[case]
    data = copy.deepcopy(make_profile().to_dict())
    edit(data)
    path = tmp_path / "bad_profile.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(Saf3rError, match=message) as info:
        Profile.load(path)
    assert str(info.value).startswith(str(path))


@pytest.mark.parametrize("text, message", [("- dense\n- stride\n", "expected a mapping at the top level"),
                                           ("layers: [0, 1\n", "not valid YAML/JSON")])
def test_unreadable_files(tmp_path, text, message):
    path = tmp_path / "p.yaml"
    path.write_text(text)
    with pytest.raises(Saf3rError, match=message) as info:
        Profile.load(path)
    assert str(path) in str(info.value)


# ---- fitting a model ----------------------------------------------------------------------------------------------
def toy_sites(num_layers=3, num_heads=3, head_dim=16):
    return [AttnSite(layer=i, path=f"global_blocks.{i}.attn", module=None, num_heads=num_heads, head_dim=head_dim)
            for i in range(num_layers)]


def test_check_model_accepts_a_fitting_model():
    make_profile().check_model(ToyAdapter(), toy_sites(), "toy-tiny")


def test_check_model_warns_for_another_model_of_the_same_shape():
    with pytest.warns(UserWarning, match="made for toy-tiny, applying it to toy-large"):
        make_profile().check_model(ToyAdapter(), toy_sites(), "toy-large")


@pytest.mark.parametrize("profile_kwargs, sites, message", [
    (dict(adapter="vggt"), toy_sites(), "profile is for adapter 'vggt'.*handled by 'toy'"),
    ({}, toy_sites(num_layers=4), "has 3 global layers, toy-tiny has 4"),
    ({}, toy_sites(num_heads=4), r"3 heads per layer, global layer 0 of toy-tiny \(global_blocks.0.attn\) has 4"),
    ({}, toy_sites(head_dim=8), "head_dim 16, global layer 0 of toy-tiny has 8"),
])
def test_check_model_errors(profile_kwargs, sites, message):
    with pytest.raises(Saf3rError, match=message):
        make_profile(**profile_kwargs).check_model(ToyAdapter(), sites, "toy-tiny")


# ---- sparsity -----------------------------------------------------------------------------------------------------
def test_sparsity():
    lay = TokenLayout(3, (4, 4), special_before=1)
    uniform = lambda spec: Profile("toy", "toy-tiny", 2, [[spec] * 2] * 2)  # noqa: E731
    assert uniform(Dense()).sparsity(lay) == 0.0
    assert uniform(Skip()).sparsity(lay) == 1.0
    half = Profile("toy", "toy-tiny", 2, [[Dense(), Skip()], [Skip(), Dense()]])
    assert half.sparsity(lay) == 0.5
    # anchor frame without special tokens: every query attends T of the N keys
    assert uniform(AnchorFrame(keep_special=False)).sparsity(lay, head_dim=32) == pytest.approx(
        1 - lay.tokens_per_frame / lay.num_tokens)
    mixed = Profile("toy", "toy-tiny", 2, [[Dense(), Stride(3, keep_special=False, keep_anchor=False)]])
    assert mixed.sparsity(lay, head_dim=8) == pytest.approx(0.5 * (1 - -(-lay.num_tokens // 3) / lay.num_tokens))


# ---- load_profile -------------------------------------------------------------------------------------------------
def test_builtin_profile_by_name_and_unknown_name(toy_registry, tmp_path, monkeypatch):
    path = make_profile().save(tmp_path / "toy_stride.yaml")
    monkeypatch.setattr(ToyAdapter, "builtin_profiles", lambda self: {"toy-mixed": str(path)})
    assert saf3r.builtin_profiles() == {"toy-mixed": str(path)}
    assert saf3r.load_profile("toy-mixed") == make_profile()
    with pytest.raises(Saf3rError, match=r"profile 'toy-sparse' is neither a file, a built-in profile name "
                                         r"\(toy-mixed\), original:NAME nor an hf:// URL"):
        saf3r.load_profile("toy-sparse")


def test_load_profile_passes_profiles_through_and_rejects_other_objects():
    prof = make_profile()
    assert saf3r.load_profile(prof) is prof
    with pytest.raises(Saf3rError, match="cannot load a profile from dict"):
        saf3r.load_profile(prof.to_dict())


def test_dense_by_name_needs_the_model(toy_registry, toy_model):
    prof = saf3r.load_profile("dense", model=toy_model)
    assert prof.adapter == "toy" and prof.num_layers == 2 and prof.kinds() == [["dense", "dense"]] * 2


@pytest.mark.parametrize("url, message", [
    ("hf://saf3r-test/no-such-repo/profiles/vggt.yaml", "not in the local Hugging Face cache"),
    ("hf://saf3r-test/no-such-repo", r"expected hf://<org>/<repo>/<file in repo>"),
])
def test_hf_offline_is_a_clear_error(monkeypatch, tmp_path, url, message):
    import huggingface_hub.constants

    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setattr(huggingface_hub.constants, "HF_HUB_OFFLINE", True)  # read once at import time
    monkeypatch.setattr(huggingface_hub.constants, "HF_HUB_CACHE", str(tmp_path))
    with pytest.raises(Saf3rError, match=message):
        saf3r.load_profile(url)
