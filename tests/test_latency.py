"""Measured latency tables (saf3r_adapters.profiling.latency) and the profiler's time budget: a CPU table measured here,
its estimates and lookup, where tables are found, the time-budgeted search and `saf3r profile --budget time`."""
import dataclasses
import json
import math
import re
from pathlib import Path

import pytest

from saf3r_adapters import Profile
from saf3r_adapters.profiling import latency as latency_module
from saf3r_adapters.cli import main as cli_main
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.profiling.latency import LatencyTable, device_name, latency_table, measure_latency_table
from saf3r_adapters.profiling.profiler import HeadSearch, layout_from_dict, profile_qkv
from saf3r_adapters.profiling.synthetic import planted_scene
from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip, Stride,
                           TokenLayout)
from shared_data import RUN4, RUN5, RUN6, RUN8

# One spec of every variant the default candidates use, so that a table of these prices every candidate.
EVERY_VARIANT = [Stride(4), Stride(64), QProbeTopK(stride=8), DinoTopK(topk=4, source="qk"),
                 DinoTopK(topk=4, source="dino"), AnchorFrame(), OwnFrame(), BroadcastAnchor()]


@pytest.fixture(scope="module")
def cpu_table():
    return measure_latency_table("cpu", specs=EVERY_VARIANT, repeats=3)


def test_a_table_times_the_kept_keys_as_long_sequences_run_them(monkeypatch):
    """Under ``$SAF3R_SPARSE_SDPA=default`` the table's kept-key SDPA is torch's choice, as at the long sequences the
    table prices (its small layout would get flash); another choice is timed as named; the setting is back after."""
    from saf3r_kernels import attend as attend_module

    chosen = []
    real = attend_module.backend_choice
    monkeypatch.setattr(attend_module, "backend_choice", lambda tokens=None: chosen.append(real(tokens)) or chosen[-1])
    for setting, expected in ((None, "torch"), ("flash", "flash")):
        if setting is None:
            monkeypatch.delenv("SAF3R_SPARSE_SDPA", raising=False)
        else:
            monkeypatch.setenv("SAF3R_SPARSE_SDPA", setting)
        chosen.clear()
        measure_latency_table("cpu", specs=[Stride(4)], repeats=1)
        assert chosen and set(chosen) == {expected}, setting
        assert attend_module.sparse_sdpa_choice() == (setting or "default")


def test_a_cpu_table_is_measured_and_estimates_by_slowdown(cpu_table, tmp_path):
    table = cpu_table
    assert table.device == device_name("cpu") and table.device.startswith("cpu-")
    assert set(table.entries) == {spec.label for spec in EVERY_VARIANT}
    assert table.dense_s > 0 and table.measured["timer"] == "perf_counter"
    layout = TokenLayout(16, (6, 6), special_before=2)
    dense = Dense().flops(layout, 16)
    for spec in EVERY_VARIANT:
        entry = table.entry(spec)
        assert entry.time_ratio > 0 and entry.first_call_s > 0
        assert math.isclose(table.time_ratio(spec, layout, 16), entry.slowdown * spec.flops(layout, 16) / dense)
    assert table.time_ratio(Dense(), layout, 16) == 1.0 and table.time_ratio(Skip(), layout, 16) == 0.0
    # Unmeasured parameters take the nearest entry of the variant on a log scale; other flags are ignored.
    assert table.entry(Stride(7)) is table.entries["stride-s4"]
    assert table.entry(Stride(40, keep_anchor=False)) is table.entries["stride-s64"]
    assert table.entry(DinoTopK(topk=16, source="qk")) is table.entries["dino_topk-qk"]
    with pytest.raises(Saf3rError, match="no entry for kernel dino_topk-block-qk"):
        table.entry(DinoTopK(mode="block", source="qk"))
    # The per-input build belongs to dino_topk only.
    assert table.build_heads(Stride(4)) == 0.0 and table.build_heads(DinoTopK(topk=4, source="qk")) >= 0.0
    loaded = LatencyTable.load(table.save(tmp_path / "t.json"))
    assert loaded.to_dict() == table.to_dict() and loaded.source == str(tmp_path / "t.json")
    (tmp_path / "bad.json").write_text(json.dumps({"entries": {}}))
    with pytest.raises(Saf3rError, match="not a saf3r latency table"):
        LatencyTable.load(tmp_path / "bad.json")


def test_tables_are_found_given_shipped_cached_or_measured_now(cpu_table, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("SAF3R_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(latency_module, "SHIPPED_DIR", tmp_path / "shipped")
    monkeypatch.setattr(latency_module, "table_specs", lambda: [Stride(4)])
    name = f"latency-{device_name('cpu')}.json"
    assert latency_table("cpu", measure=False) is None
    measured = latency_table("cpu")  # none anywhere: measured now, one line on stderr, cached
    assert f"no latency table for {device_name('cpu')}; measuring one now" in capsys.readouterr().err
    assert set(measured.entries) == {"stride-s4"} and (tmp_path / "cache" / name).is_file()
    assert latency_table("cpu", measure=False).source == str(tmp_path / "cache" / name)
    cpu_table.save(tmp_path / "shipped" / name)  # a shipped table comes before the cache
    assert latency_table("cpu").source == str(tmp_path / "shipped" / name)
    assert latency_table("cpu", path=tmp_path / "cache" / name).source == str(tmp_path / "cache" / name)


def planted():
    types = [["correspondence", "anchor", "vertical", "scanning"], ["own_frame", "correspondence", "anchor",
                                                                    "fixed_position"]]
    return planted_scene(types, num_frames=8, grid=(6, 6), seed=2)


def test_time_budget_keeps_every_head_and_the_total_within_the_baseline(cpu_table):
    scene = planted()
    prof = profile_qkv([scene.as_profiler_scene()], 2, 4, 64, sparsity=0.75, backend="reference", budget="time",
                       latency=cpu_table)
    search = prof.search
    assert search["budget"] == "time"
    times = {c["name"]: c["time"] for c in search["candidates"]}
    budget = times[search["baseline"]]
    assert all(t <= budget for t in times.values())
    cost = search["cost"]["time"]
    assert cost["profile"] <= cost["baseline"] == budget
    heads = [spec for layer in prof.layers for spec in layer]
    builds = {(s.source, s.topk): cpu_table.build_heads(s) for s in heads if isinstance(s, DinoTopK)}
    total = sum(times[s.label] for s in heads) + sum(builds.values())
    assert math.isclose(cost["profile"], total / len(heads), rel_tol=1e-4)
    assert cost["index_builds"] == pytest.approx(sum(builds.values()) / len(heads), rel=1e-4)
    assert search["choice"]["cost"] == [[times[s.label] for s in layer] for layer in prof.layers]
    # Over the time budget: recorded, not scored.
    assert all(label not in times for label in search["over_budget"])
    # Both costs are reported, and the time budget measures the chosen profile against the baseline afterwards.
    assert search["cost"]["flops"]["profile"] == pytest.approx(1 - search["sparsity"], abs=1e-5)
    measured = search["cost"]["measured"]
    assert measured["profile"] > 0 and measured["baseline"] > 0 and measured["device"] == device_name("cpu")
    assert measured["ratio"] == pytest.approx(measured["profile"] / measured["baseline"], rel=2e-3)


def test_a_profile_is_measured_on_the_layers_it_runs(monkeypatch):
    """HeadSearch.measure times the chosen layers and the all-baseline layers at the calibration layout."""
    from saf3r_adapters.profiling import latency as latency_module

    timed = []

    def fake(layers, layout, head_dim, device, **kwargs):
        timed.append(([[s.label for s in row] for row in layers], layout.num_frames, head_dim, str(device)))
        return 2.0 if len(timed) == 1 else 4.0

    monkeypatch.setattr(latency_module, "measure_global_attention", fake)
    scene = planted()
    prof = profile_qkv([scene.as_profiler_scene()], 2, 4, 64, sparsity=0.75, backend="reference",
                       measure_time=True)  # also with the FLOP budget when asked
    chosen, baseline = timed
    assert chosen[0] == [[s.label for s in row] for row in prof.layers]
    assert baseline[0] == [[prof.search["baseline"]] * 4] * 2 and chosen[1:] == baseline[1:] == (8, 64, "cpu")
    assert prof.search["cost"]["measured"]["ratio"] == 0.5
    flops_default = profile_qkv([scene.as_profiler_scene()], 2, 4, 64, sparsity=0.75, backend="reference")
    assert "measured" not in flops_default.search["cost"] and len(timed) == 2  # the FLOP budget: not by default


def test_time_budget_drops_index_groups_whose_build_exceeds_the_total(cpu_table):
    """A DINO index whose per-input build costs more than the whole saving is not used, however good its heads."""
    entries = {name: dataclasses.replace(e, build_heads=1e6 if e.spec["kind"] == "dino_topk" else 0.0)
               for name, e in cpu_table.entries.items()}
    costly = dataclasses.replace(cpu_table, entries=entries)
    prof = profile_qkv([planted().as_profiler_scene()], 2, 4, 64, sparsity=0.75, backend="reference",
                       budget="time", latency=costly)
    assert not prof.uses(DinoTopK)
    assert prof.search["cost"]["time"]["profile"] <= prof.search["cost"]["time"]["baseline"]
    with pytest.raises(Saf3rError, match="needs a latency table"):
        profile_qkv([planted().as_profiler_scene()], 2, 4, 64, budget="time")


def test_kernels_a_table_cannot_price_are_left_out_of_the_time_budget_and_the_table_out_of_the_flop_one(
        cpu_table, capsys):
    partial = dataclasses.replace(cpu_table, entries={k: e for k, e in cpu_table.entries.items()
                                                      if e.spec["kind"] != "own_frame"})
    assert not partial.prices(OwnFrame()) and partial.prices(Stride(5)) and partial.prices(Dense())
    prof = profile_qkv([planted().as_profiler_scene()], 2, 4, 64, sparsity=0.75, budget="time", latency=partial)
    assert prof.search["unpriced"] == ["own_frame"] and not prof.uses(OwnFrame)
    assert "no entry for own_frame; left out of the time-budgeted search" in capsys.readouterr().err
    prof = profile_qkv([planted().as_profiler_scene()], 2, 4, 64, sparsity=0.75, latency=partial)
    assert prof.search["cost"]["time"] is None and "profile without time estimates" in capsys.readouterr().err
    assert prof.uses(OwnFrame)  # the planted own_frame head gets its kernel under the FLOP budget
    strides_only = dataclasses.replace(cpu_table, entries={"stride-s4": cpu_table.entries["stride-s4"]})
    assert profile_qkv([planted().as_profiler_scene()], 2, 4, 64, sparsity=0.75, budget="time",
                       latency=strides_only).kinds() == [["stride"] * 4] * 2


def test_cli_profile_budget_time_measures_on_the_cpu_and_inspect_shows_both_costs(toy_registry, tmp_path,
                                                                                  monkeypatch, capsys):
    from test_profiler import vggt_crop_preprocess, write_images
    from toy_adapter import ToyAdapter

    monkeypatch.setattr(ToyAdapter, "build", lambda self, name, weights, device="cpu": self.tiny(), raising=False)
    monkeypatch.setattr(ToyAdapter, "preprocess", vggt_crop_preprocess, raising=False)
    monkeypatch.setenv("SAF3R_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(latency_module, "SHIPPED_DIR", tmp_path / "shipped")
    monkeypatch.setattr(latency_module, "table_specs", lambda: EVERY_VARIANT)
    write_images(tmp_path / "a", 16, size=(64, 64))
    out = tmp_path / "toy.yaml"
    args = ["profile", "--model", "toy-tiny", "--weights", "random", "--calib", str(tmp_path / "a"), "--frames", "16",
            "--resolution", "28", "--sparsity", "0.8", "--no-progress", "--budget", "time", "--out", str(out)]
    assert cli_main(args) == 0
    captured = capsys.readouterr()
    assert "measuring one now" in captured.err and "time budget" in captured.out and "estimated time" in captured.out
    assert "measured global attention" in captured.out
    search = Profile.load(out).search
    assert search["budget"] == "time" and search["cost"]["time"]["profile"] <= search["cost"]["time"]["baseline"]
    assert search["cost"]["measured"]["baseline"] > 0
    assert cli_main(["inspect", str(out)]) == 0
    text = capsys.readouterr().out
    assert "budget: time; FLOPs" in text and "estimated time" in text and "choices:" in text
    assert "measured global attention:" in text
    # The cached table is used from then on, and --latency-table names one explicitly.
    table = tmp_path / "cache" / f"latency-{device_name('cpu')}.json"
    assert cli_main([*args[:-1], str(tmp_path / "again.yaml"), "--latency-table", str(table)]) == 0
    assert "measuring" not in capsys.readouterr().err
    # A FLOP-budgeted profile reports the time estimate too when the device has a table.
    flops = [a if a != "time" else "flops" for a in args[:-1]] + [str(tmp_path / "flops.yaml")]
    assert cli_main(flops) == 0 and "estimated time" in capsys.readouterr().out
    search = Profile.load(tmp_path / "flops.yaml").search
    assert search["budget"] == "flops" and search["cost"]["time"]["latency_table"].startswith(device_name("cpu"))


def test_the_latency_table_script_runs_end_to_end(tmp_path, monkeypatch, capsys):
    import importlib.util

    script = Path(__file__).resolve().parents[1] / "benchmarks" / "latency_table.py"
    spec = importlib.util.spec_from_file_location("latency_table_script", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    monkeypatch.setattr(latency_module, "table_specs", lambda: [Stride(8), DinoTopK(topk=4, source="qk")])
    assert module.main(["--out", str(tmp_path / "t.json"), "--device", "cpu", "--repeats", "2"]) == 0
    err = capsys.readouterr().err
    assert "latency stride-s8" in err and f"latency_tables/latency-{device_name('cpu')}.json" in err
    assert set(LatencyTable.load(tmp_path / "t.json").entries) == {"stride-s8", "dino_topk-qk"}
    assert module.main(["--out", str(tmp_path / "s.json"), "--device", "cpu", "--repeats", "1", "--kinds",
                        "stride"]) == 0
    assert set(LatencyTable.load(tmp_path / "s.json").entries) == {"stride-s8"}


@pytest.mark.parametrize("path", sorted(latency_module.SHIPPED_DIR.glob("latency-*.json")), ids=lambda p: p.name)
def test_shipped_tables_load_and_price_every_default_candidate(path):
    table = LatencyTable.load(path)
    assert path.name == f"latency-{table.device}.json" and table.measured.get("card")
    layout = TokenLayout(64, (28, 37), special_before=5)
    for spec in EVERY_VARIANT:
        ratio = table.time_ratio(spec, layout, table.head_dim)
        assert 0 < ratio < table.time_ratio(Dense(), layout, table.head_dim) * 5, spec.label


H200_TABLE = latency_module.SHIPPED_DIR / "latency-nvidia-h200.json"
H100_TABLE = latency_module.SHIPPED_DIR / "latency-nvidia-h100-80gb-hbm3.json"


@pytest.mark.parametrize("shipped, run", [(H200_TABLE, RUN4), (H100_TABLE, RUN6)], ids=["h200", "h100"])
def test_a_shipped_table_is_its_device_runs_measurement_byte_for_byte(shipped, run):
    assert shipped.read_bytes() == (run / "latency-card.json").read_bytes()


def run4_rate() -> float:
    """The steady seconds per layer and scene of run 4's profiler run (H200, FLOP budget, the default then): the
    progress bar's last rate in its committed log."""
    rates = re.findall(r"([0-9.]+)s/layer", (RUN4 / "profiler.log").read_text())
    return float(rates[-1])


def test_the_search_estimate_matches_run_4s_measured_rate():
    # Run 4 scored VGGT's 24 x 16 heads at 128 frames of 37x37 under the FLOP budget with this table (the shipped
    # H200 one is run 4's, byte for byte), at 2.93 s a layer and scene.
    table = LatencyTable.load(H200_TABLE)
    layout = TokenLayout(128, (37, 37), special_before=5)
    flop_search = HeadSearch(24, 16, 64, 0.85, budget="flops", latency=table, layout=layout)
    estimate = flop_search.scoring_estimate()
    assert len(flop_search.candidates) == 21
    assert estimate["layer_scene_s"] == pytest.approx(run4_rate(), rel=0.10)
    table_tokens = layout_from_dict(table.layout).num_tokens  # 64 frames of 5 + 28x37
    assert estimate["dense_layer_s"] == pytest.approx(table.dense_s * (layout.num_tokens / table_tokens) ** 2,
                                                      rel=1e-4)
    # What it is made of: the dense reference, every candidate on every head (the q.k index's owner is head 0 of
    # layer 0), the six index builds once per scene.
    scored = sum(flop_search.time_costs)
    builds = sum(flop_search.build_costs)
    assert estimate["dense_layers"] == pytest.approx(1 + scored + builds / (16 * 24), rel=1e-5)
    # The time budget leaves the DINO candidates out: under a fifth of the work.
    time_estimate = HeadSearch(24, 16, 64, 0.85, budget="time", latency=table, layout=layout).scoring_estimate()
    assert time_estimate["dense_layer_s"] == estimate["dense_layer_s"]
    assert 1 < time_estimate["dense_layers"] < estimate["dense_layers"] / 5
    # No table, or no layout yet: no estimate.
    assert HeadSearch(24, 16, 64, 0.85, layout=layout).scoring_estimate() is None
    assert HeadSearch(24, 16, 64, 0.85, latency=table).scoring_estimate() is None


@pytest.mark.parametrize("made, shipped", [(RUN5 / "profile_bench_profile.yaml", H200_TABLE),
                                           (RUN8 / "vggt" / "profile_bench_profile.yaml", H100_TABLE)],
                         ids=["h200-run5", "h100-run8"])
def test_the_time_budget_estimate_matches_a_completed_search(made, shipped):
    # Runs 5 (H200, 2026-12-21) and 8 (H100, 2026-12-22) ran the whole 10 x 128-frame search on random-init VGGT
    # under the time budget, the GPU default, with the card's shipped table. The estimate this code makes is the one
    # that run printed and kept, and it is within 10 % of the attention work the run measured (the dense reference
    # and every candidate's scoring, summed over its 10 scenes x 24 layers).
    search = Profile.load(made).search
    assert search["budget"] == "time" and search["layout"]["grid"] == [37, 37]
    table = LatencyTable.load(shipped)
    assert search["cost"]["time"]["latency_table"].startswith(f"{table.device} (")  # the search priced with it
    layout = layout_from_dict(search["layout"])
    estimate = HeadSearch(24, 16, 64, 0.85, budget="time", latency=table, layout=layout).scoring_estimate()
    assert estimate == search["timing"]["estimate"]
    layer_scenes = 24 * search["calibration"]["num_scenes"]
    measured = (search["dense_attention_s"] + search["timing"]["scoring_s"]) / layer_scenes
    assert estimate["layer_scene_s"] == pytest.approx(measured, rel=0.10)
    # The chosen profile ran faster than its baseline on the card, as issue 10 item 3 asks.
    assert search["cost"]["measured"]["profile"] <= search["cost"]["measured"]["baseline"]


def test_the_shipped_h100_table_prices_a_search_like_the_h200s():
    # Run 6 (H100 80GB HBM3, 2026-12-22) measured the H100's table, the shipped one. The two cards' dense layers
    # differ by 4 % (42.1 and 43.7 ms), so the 10 x 128 search's estimate under the time budget is near the H200's:
    # 0.49 s a layer-scene against 0.50 s (run 8's search on the H100 measured 0.513 s).
    h100 = LatencyTable.load(H100_TABLE)
    assert h100.measured["card"] == "NVIDIA H100 80GB HBM3"
    layout = TokenLayout(128, (37, 37), special_before=5)
    estimates = [HeadSearch(24, 16, 64, 0.85, budget="time", latency=table, layout=layout).scoring_estimate()
                 for table in (h100, LatencyTable.load(H200_TABLE))]
    assert estimates[0]["layer_scene_s"] == pytest.approx(0.4896, rel=1e-3)
    assert estimates[0]["layer_scene_s"] == pytest.approx(estimates[1]["layer_scene_s"], rel=0.05)


def test_a_later_qk_index_owner_scores_fewer_heads_in_the_estimate(cpu_table):
    layout = TokenLayout(8, (6, 6), special_before=2)
    first = HeadSearch(4, 4, 64, 0.75, budget="flops", latency=cpu_table, layout=layout)
    later = HeadSearch(4, 4, 64, 0.75, budget="flops", latency=cpu_table, layout=layout, qk_index_owner=(2, 1))
    qk = [c for c, spec in enumerate(first.candidates) if getattr(spec, "source", None) == "qk"]
    assert qk
    # Owner (2, 1): layers 0-1 score no q.k head, layer 2 three, layer 3 four: 7 of 16.
    missing = sum(first.time_costs[c] for c in qk) * (1 - 7 / 16)
    assert later.scoring_estimate()["dense_layers"] == pytest.approx(
        first.scoring_estimate()["dense_layers"] - missing, rel=1e-4)


def test_the_search_says_its_estimate_once_on_stderr_and_records_it(cpu_table, capsys):
    scenes = [planted().as_profiler_scene(), planted().as_profiler_scene()]
    prof = profile_qkv(scenes, 2, 4, 64, sparsity=0.75, budget="time", latency=cpu_table, progress=True,
                       measure_time=False)
    lines = [line for line in capsys.readouterr().err.splitlines() if line.startswith("saf3r: estimated from ")]
    estimate = prof.search["timing"]["estimate"]
    assert len(lines) == 1 and f"{estimate['layer_scene_s']:.2f} s a layer and scene" in lines[0]
    assert "for 2 scenes x 2 layers" in lines[0] and cpu_table.device in lines[0]
    assert set(estimate) == {"dense_layers", "dense_layer_s", "layer_scene_s"}
    silent = profile_qkv(scenes, 2, 4, 64, sparsity=0.75, budget="time", latency=cpu_table, measure_time=False)
    assert capsys.readouterr().err == "" and silent.search["timing"]["estimate"] == estimate
    untabled = profile_qkv(scenes, 2, 4, 64, sparsity=0.75, progress=True)
    assert "estimated from" not in capsys.readouterr().err and "estimate" not in untabled.search["timing"]


def test_dense_and_forward_time_scale_the_measured_dense_layer(cpu_table):
    table_layout = layout_from_dict(cpu_table.layout)
    assert cpu_table.dense_time(table_layout, cpu_table.num_heads, cpu_table.head_dim) == pytest.approx(
        cpu_table.dense_s)
    layout = TokenLayout(32, (6, 6), special_before=1)  # 4x the tokens: 16x the FLOPs; twice the heads
    assert cpu_table.dense_time(layout, 2 * cpu_table.num_heads, cpu_table.head_dim) == pytest.approx(
        cpu_table.dense_s * 2 * Dense().flops(layout, cpu_table.head_dim)
        / Dense().flops(table_layout, cpu_table.head_dim))
    qk4, qk4_b = DinoTopK(topk=4, source="qk"), DinoTopK(topk=4, source="qk", keep_special=False)
    layers = [[Stride(4), qk4], [qk4_b, Dense()]]
    head = cpu_table.dense_time(layout, 1, 64)
    ratios = sum(cpu_table.time_ratio(s, layout, 64) for s in (Stride(4), qk4, qk4_b, Dense()))
    # Both q.k Top-K heads share one per-input index: its build is counted once.
    assert qk4.index_key == qk4_b.index_key
    assert cpu_table.forward_time(layers, layout, 64) == pytest.approx(
        (ratios + cpu_table.build_heads(qk4)) * head)


def test_profile_model_says_its_estimate_once_too(cpu_table, capsys):
    from saf3r_adapters import profile_model
    from test_profiler import toy_scenes
    from toy_adapter import ToyAdapter

    toy = ToyAdapter().tiny()
    prof = profile_model(toy, toy_scenes(), sparsity=0.75, adapter=ToyAdapter(), budget="time", latency=cpu_table,
                         measure_time=False)
    lines = [line for line in capsys.readouterr().err.splitlines() if "saf3r: estimated from " in line]
    layers = len(prof.layers)
    assert len(lines) == 1 and f"for 2 scenes x {layers} layers" in lines[0]
    assert f"{prof.search['timing']['estimate']['layer_scene_s']:.2f} s a layer and scene" in lines[0]
