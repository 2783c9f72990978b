"""``benchmarks/memory_peak.py``'s trace replay (the GPU run itself needs CUDA): the peak and what is alive then,
on a hand-made allocator trace in the format of ``torch.cuda.memory._snapshot()["device_traces"]``."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import memory_peak  # noqa: E402

SAF3R = [{"filename": "/x/saf3r_kernels/dispatch.py", "line": 10, "name": "run_layer"},
         {"filename": "/usr/lib/python3/threading.py", "line": 1, "name": "run"}]
UPSTREAM = [{"filename": "/lib/torch/nn/functional.py", "line": 5, "name": "linear"},
            {"filename": "/src/vggt/layers/attention.py", "line": 60, "name": "forward"}]


def alloc(addr, size, frames):
    return {"action": "alloc", "addr": addr, "size": size, "frames": frames}


def free(addr, size, action="free_completed"):
    return {"action": action, "addr": addr, "size": size}


def test_replay_finds_the_peak_and_what_is_alive_then():
    trace = [alloc(1, 100, UPSTREAM), alloc(2, 50, SAF3R), free(1, 100), alloc(3, 120, SAF3R),
             free(99, 10),  # allocated before the recording: ignored
             free(2, 50), alloc(4, 10, UPSTREAM)]
    peak, at, alive = memory_peak.replay(trace)
    assert (peak, at) == (170, 3) and sorted(alive) == [2, 3]


def test_replay_counts_requested_frees_when_the_trace_has_no_completed_ones():
    trace = [alloc(1, 100, SAF3R), free(1, 100, "free_requested"), alloc(2, 60, SAF3R)]
    assert memory_peak.replay(trace)[:2] == (100, 0)


def test_sites_name_the_innermost_saf3r_or_upstream_frames():
    assert memory_peak.site_of(SAF3R) == ["saf3r_kernels/dispatch.py:10 run_layer"]
    assert memory_peak.site_of(UPSTREAM) == ["layers/attention.py:60 forward"]
    assert memory_peak.site_of([{"filename": "/lib/other.py", "line": 1, "name": "f"}]) == [
        "(no saf3r or upstream frame)"]
