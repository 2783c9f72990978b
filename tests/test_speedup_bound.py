"""``benchmarks/speedup_bound.py``: the kept-FLOP bound on an end-to-end speed-up, and what would reach a target,
on hand-made ``e2e_bench.py`` records whose answers are worked out by hand."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import speedup_bound  # noqa: E402

DENSE = {"frames": 500, "config": "dense", "status": "ok", "latency_s": 100.0, "global_attention_s": 90.0,
         "non_global_s": 10.0, "dino_index_s": 0}
SAF3R = {"frames": 500, "config": "saf3r", "status": "ok", "latency_s": 25.0, "global_attention_s": 14.0,
         "non_global_s": 10.0, "dino_index_s": 1.0, "sparsity": 0.9}


def document(*runs):
    return {"meta": {"card": "NVIDIA H200"}, "models": {"vggt": {"runs": list(runs)}}}


def test_bound_and_what_reaches_the_target():
    row = speedup_bound.bound_row(DENSE, SAF3R, target=6.0)
    # kept global 90 x 0.1 = 9 s: bound 100 / (10 + 1 + 9) = 5; measured 100 / 25 = 4
    assert row["ideal_global_s"] == pytest.approx(9.0)
    assert row["bound"] == pytest.approx(5.0) and row["speedup"] == pytest.approx(4.0)
    assert row["share_of_bound"] == pytest.approx(0.8) and row["target_within_bound"] is False
    # (90 + 6) / (9 + 1 + 6) = 6: a 6 s non-global rest in both would allow 6x
    assert row["non_global_for_target_s"] == pytest.approx(6.0)
    # 100 / (10 + 1 + 90 k) = 6 at k = (100/6 - 11) / 90
    assert row["kept_share_for_target"] == pytest.approx((100 / 6 - 11) / 90)


def test_rows_pair_dense_and_saf3r_of_one_size_and_skip_the_rest():
    failed = {**SAF3R, "frames": 700, "status": "oom"}
    alone = {**SAF3R, "frames": 300}  # no dense run at S=300
    rows = speedup_bound.bound_rows([document(DENSE, SAF3R, failed, alone)], {"vggt": 6.0})
    assert [(r["model"], r["frames"], r["config"], r["card"]) for r in rows] == [("vggt", 500, "saf3r",
                                                                                  "NVIDIA H200")]
    assert "| vggt | saf3r | 500 | 100.00 s | 25.00 s | 4.00× | 0.100 | 5.00× | 80% | 6× | 6.00 s |" in \
        speedup_bound.table(rows)


def test_cli_writes_json_and_refuses_bad_input(tmp_path):
    good = tmp_path / "e2e.json"
    good.write_text(json.dumps(document(DENSE, SAF3R)))
    out = tmp_path / "bound.json"
    script = str(ROOT / "benchmarks" / "speedup_bound.py")
    proc = subprocess.run([sys.executable, script, "--target", "vggt=6", "--out", str(out), str(good)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text())["rows"][0]["bound"] == pytest.approx(5.0)
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    proc = subprocess.run([sys.executable, script, str(bad)], capture_output=True, text=True)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "bad.json" in proc.stderr
    dense_only = tmp_path / "dense.json"
    dense_only.write_text(json.dumps(document(DENSE)))
    proc = subprocess.run([sys.executable, script, str(dense_only)], capture_output=True, text=True)
    assert proc.returncode == 2 and "no model has a dense and a saf3r run" in proc.stderr


COMMITTED = sorted((ROOT / "benchmarks" / "results").glob("*-bound/speedup_bound*.json"))


@pytest.mark.parametrize("path", COMMITTED, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_a_committed_bound_is_what_its_committed_runs_give(path):
    """BENCHMARKS.md's bound tables are the script's arithmetic on the committed run JSON it names: recomputed from
    those files with the same targets, every row is the committed one."""
    committed = json.loads(path.read_text())
    documents = [json.loads((ROOT / name).read_text()) for name in committed["inputs"]]
    targets = {row["model"]: row["target"] for row in committed["rows"] if row["target"] is not None}
    rows = speedup_bound.bound_rows(documents, targets)
    assert len(rows) == len(committed["rows"]) > 0
    for row, expected in zip(rows, committed["rows"]):
        assert row == pytest.approx(expected), (path.name, expected.get("model"), expected.get("config"))
