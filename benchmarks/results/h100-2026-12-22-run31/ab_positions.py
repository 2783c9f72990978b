"""Ad-hoc A/B in one process: saf3r's forward with the position count read once per input (new) and per layer (old)."""
import json, sys
sys.path.insert(0, "benchmarks"); sys.path.insert(0, ".upstream")
import torch
import saf3r_adapters as saf3r
from saf3r_adapters.kit import attention
from saf3r_adapters.running.inference import resolve_profile
from bench_env import random_model

out, frames, order = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(",")
res = {}
for name in sys.argv[4:]:
    adapter, model, hw = random_model(name, torch.device("cuda"))
    adapter.lean_path(model, None)
    profile = resolve_profile(f".upstream/seed-profiles/{name}.json", model, adapter)
    new = attention.position_count
    rows = []
    with saf3r.patch(model, profile, adapter=adapter):
        torch.manual_seed(frames)
        with torch.device("cuda"):
            inputs, kwargs = adapter.example_inputs(model, frames, hw)
        for mode in ["new"] + order:
            attention.position_count = new if mode == "new" else attention.read_position_count
            torch.cuda.synchronize(); a = torch.cuda.Event(enable_timing=True); b = torch.cuda.Event(enable_timing=True)
            a.record()
            with torch.inference_mode(), torch.autocast("cuda", dtype=torch.bfloat16):
                o = model(*inputs, **kwargs)
            b.record(); torch.cuda.synchronize(); del o
            rows.append((mode, a.elapsed_time(b) / 1e3)); print(name, mode, rows[-1][1], flush=True)
    attention.position_count = new
    res[name] = {"frames": frames, "forwards": rows[1:], "warmup": rows[0]}
    del model, inputs; torch.cuda.empty_cache()
    json.dump(res, open(out, "w"), indent=1)
