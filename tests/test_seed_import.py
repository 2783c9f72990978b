"""Import of the original SAF3R head-assignment JSON: the published seed profiles, the mode → kernel mapping, errors,
and load_profile telling the formats apart by content."""
import collections
import json

import pytest
import yaml

import saf3r_adapters as saf3r
from saf3r_adapters import Profile, Saf3rError
from saf3r_adapters.core.seed_import import import_original, is_original_format
from saf3r_kernels import AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip, Stride
import shared_data

SEED_DIR = shared_data.SEED_PROFILES
# file → (adapter, model, global layers, heads per layer)
SEEDS = {"vggt.json": ("vggt", "vggt", 24, 16), "pi3.json": ("pi3", "pi3", 18, 16),
         "da3-giant.json": ("da3", "da3-giant", 14, 24), "da3-giant-adjusted.json": ("da3", "da3-giant", 14, 24)}
MODE_KIND = {"full": "dense", "skip": "skip", "stride": "stride", "q_probe_topk": "qprobe_topk",
             "all_to_first": "anchor_frame", "global_to_frame": "own_frame", "broadcast_first": "broadcast_anchor",
             "dino_topk": "dino_topk"}


def expected_spec(group: dict, head: int):
    """The saf3r kernel of one head of an original group, per the original code's semantics: include_as defaults
    to true for stride and false for q_probe_topk; shift gives head h the offset h % stride; dino_topk runs the
    shipped lazy q·k Top-K (4 per frame, patch queries without special keys), the JSON topk being unused."""
    mode = group["mode"]
    if mode == "stride":
        keep = group.get("include_as", True)
        offset = head % group["stride"] if group.get("shift", False) else 0
        return Stride(group["stride"], offset=offset, keep_special=keep, keep_anchor=keep)
    if mode == "q_probe_topk":
        keep = group.get("include_as", False)
        count = {"stride": group["stride"]} if "stride" in group else {"topk": group.get("topk", 1024)}
        return QProbeTopK(**count, keep_special=keep, keep_anchor=keep)
    if mode == "dino_topk":
        return DinoTopK(topk=4, source="qk", special_stride=group.get("dino_sp2sp_stride", 1), keep_special=False)
    return {"full": Dense(), "skip": Skip(), "all_to_first": AnchorFrame(keep_special=False),
            "global_to_frame": OwnFrame(), "broadcast_first": BroadcastAnchor()}[mode]


@pytest.mark.parametrize("name", SEEDS)
def test_seed_profiles_import(name):
    path = SEED_DIR / name
    if not path.exists():
        pytest.skip(f"seed profiles not found at {SEED_DIR} (set SAF3R_TEST_DATA to a folder holding reference/seed-profiles)")
    adapter, model, num_layers, num_heads = SEEDS[name]
    prof = saf3r.load_profile(path)
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads) == (adapter, model, num_layers, num_heads)
    data = json.loads(path.read_text())
    tally = collections.Counter()
    for layer, groups in data.items():
        for group in groups:
            tally[MODE_KIND[group["mode"]]] += len(group["head_ids"])
            for head in group["head_ids"]:
                assert prof.layers[int(layer)][head] == expected_spec(group, head), (layer, head)
    tally["dense"] += num_layers * num_heads - sum(tally.values())  # heads not listed
    kinds = collections.Counter(kind for layer in prof.kinds() for kind in layer)
    assert kinds == +tally
    assert "import of an original SAF3R profile" in prof.provenance["made_by"]
    assert prof.provenance["source"] == str(path)


def test_mode_parameters():
    data = {"0": [
        {"mode": "stride", "stride": 8, "head_ids": [0]},
        {"mode": "q_probe_topk", "stride": 4, "head_ids": [1]},
        {"mode": "stride", "stride": 4, "shift": True, "include_as": False, "is_base": True, "head_ids": [2, 3, 6]},
        {"mode": "q_probe_topk", "topk": 32, "include_as": True, "q_sample_ratio": 1, "head_ids": [4]},
        {"mode": "dino_topk", "topk": 32768, "dino_sp2sp_stride": 2, "is_first_dino": True, "head_ids": [5]},
        {"mode": "q_probe_topk", "head_ids": [8]},
        {"mode": "full", "head_ids": [9]},
        {"mode": "dino_topk", "topk": 32768, "head_ids": [10]},
    ], "1": [{"mode": "skip", "head_ids": [0]}, {"mode": "broadcast_first", "head_ids": [1]},
             {"mode": "all_to_first", "head_ids": [2]}, {"mode": "global_to_frame", "head_ids": [3]}]}
    prof = import_original(data, "test.json", adapter="toy", model="toy-tiny", num_layers=3, num_heads=12)
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads) == ("toy", "toy-tiny", 3, 12)
    layer0 = prof.layers[0]
    assert layer0[0] == Stride(8, keep_special=True, keep_anchor=True)
    assert layer0[1] == QProbeTopK(stride=4, keep_special=False, keep_anchor=False)
    assert [layer0[h] for h in (2, 3, 6)] == [Stride(4, offset=o, keep_special=False, keep_anchor=False)
                                              for o in (2, 3, 2)]
    assert layer0[4] == QProbeTopK(topk=32, keep_special=True, keep_anchor=True)
    assert layer0[5] == DinoTopK(topk=4, source="qk", special_stride=2, keep_special=False)
    assert layer0[7] == Dense() and layer0[9] == Dense() and layer0[11] == Dense()
    assert layer0[8] == QProbeTopK(topk=1024, keep_special=False, keep_anchor=False)
    assert layer0[10] == DinoTopK(topk=4, source="qk", special_stride=1, keep_special=False)
    assert prof.layers[1][:4] == (Skip(), BroadcastAnchor(), AnchorFrame(keep_special=False), OwnFrame())
    assert prof.layers[2] == (Dense(),) * 12


@pytest.mark.parametrize("data, message", [
    ({"0": [{"mode": "sparse", "head_ids": [0]}]}, "layer 0 group 0: unknown mode 'sparse'"),
    ({"0": [{"mode": "stride", "stride": 4, "window": 2, "head_ids": [0]}]}, r"unknown key\(s\) window for mode 'stride'"),
    ({"0": [{"mode": "all_to_first", "include_as": True, "head_ids": [0]}]}, r"unknown key\(s\) include_as"),
    ({"1": [{"mode": "full", "head_ids": [4]}]}, r"layer 1 group 0: head 4 out of range \(toy-tiny has 4 heads\)"),
    ({"0": [{"mode": "full", "head_ids": [-1]}]}, "head -1 out of range"),
    ({"0": [{"mode": "full", "head_ids": ["2"]}]}, "head '2' out of range"),
    ({"0": [{"mode": "full", "head_ids": [1]}, {"mode": "skip", "head_ids": [2, 1]}]},
     "layer 0 group 1: head 1 already assigned to mode 'full'"),
    ({"0": [{"mode": "full", "head_ids": [1, 1]}]}, "head 1 already assigned"),
    ({"2": [{"mode": "full", "head_ids": [0]}]}, r"layer 2 out of range \(toy-tiny has 2 global layers\)"),
    ({"0": ["full"]}, "layer 0 group 0: expected {'mode': ..., 'head_ids': \\[...\\]}"),
    ({"0": [{"mode": "full"}]}, "layer 0 group 0: expected"),
    ({"0": [{"mode": "full", "head_ids": 3}]}, "layer 0 group 0: expected"),
    ({"0": [{"mode": "q_probe_topk", "stride": 4, "q_sample_ratio": 0.5, "head_ids": [0]}]},
     "q_sample_ratio < 1 is not supported"),
    ({"0": [{"mode": "stride", "stride": 0, "head_ids": [0]}]}, "stride must be >= 1"),
    ({"0": [{"mode": "stride", "stride": "4", "head_ids": [0]}]}, "layer 0 group 0"),
])
def test_import_errors(data, message):
    with pytest.raises(Saf3rError, match=message) as info:
        import_original(data, "where.json", adapter="toy", model="toy-tiny", num_layers=2, num_heads=4)
    assert str(info.value).startswith("where.json")


def test_unknown_layer_count_needs_the_model(tmp_path):
    path = tmp_path / "six_layers.json"
    path.write_text(json.dumps({"5": [{"mode": "skip", "head_ids": [0]}]}))
    with pytest.raises(Saf3rError, match=r"cannot tell which model .*\(6 layers\); pass the model"):
        saf3r.load_profile(path)


def test_the_model_gives_the_layer_and_head_counts(tmp_path, toy_registry, toy_model):
    path = tmp_path / "toy.json"
    path.write_text(json.dumps({"1": [{"mode": "stride", "stride": 2, "head_ids": [1]}]}))
    prof = saf3r.load_profile(path, model=toy_model)
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads) == ("toy", "toy-tiny", 2, 2)
    assert prof.kinds() == [["dense", "dense"], ["dense", "stride"]]


def test_format_is_detected_by_content_not_name(tmp_path):
    original = {str(layer): [{"mode": "skip", "head_ids": [0]}] for layer in range(18)}
    json_named_yaml = tmp_path / "pi3_profile.yaml"
    json_named_yaml.write_text(json.dumps(original))
    assert (saf3r.load_profile(json_named_yaml).adapter, saf3r.load_profile(json_named_yaml).num_layers) == ("pi3", 18)
    saf3r_profile = Profile("toy", "toy-tiny", 2, [[Skip(), Dense()]] * 18)
    yaml_named_json = tmp_path / "profile.json"
    yaml_named_json.write_text(yaml.safe_dump(saf3r_profile.to_dict()))
    assert saf3r.load_profile(yaml_named_json) == saf3r_profile


def test_is_original_format():
    assert is_original_format({"0": [], "13": [{"mode": "full", "head_ids": []}]})
    assert not is_original_format({})
    assert not is_original_format({"saf3r_profile": 1})
    assert not is_original_format({"0": {"mode": "full"}})
