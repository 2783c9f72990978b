"""Ad-hoc: where saf3r's forward makes the host wait for the GPU (sync points), and the host's lead per global layer."""
import json, sys, time, warnings, collections
sys.path.insert(0, "benchmarks")
import torch
import saf3r_adapters as saf3r
from saf3r_adapters.running.inference import resolve_profile

name, frames_list, out = sys.argv[1], [int(x) for x in sys.argv[2].split(",")], sys.argv[3]
dev = torch.device("cuda")
adapter = saf3r.get_registry().adapter_for_model_name(name)
torch.manual_seed(0)
model = adapter.build(name, "random", device=dev).eval()
handle = adapter.lean_path(model, None)
image_hw = adapter.reference_image_hw[name]
profile = resolve_profile(f".upstream/seed-profiles/{name}.json", model, adapter)
sites = [s.module for s in adapter.global_sites(model)]
marks = []
def pre(mod, args):
    ev = torch.cuda.Event(enable_timing=True); ev.record(); marks.append((time.perf_counter(), ev))
hooks = [m.register_forward_pre_hook(pre) for m in sites]
res = {}
with saf3r.patch(model, profile, adapter=adapter):
    for i, frames in enumerate(frames_list):
        torch.manual_seed(frames)
        with torch.device(dev):
            inputs, kwargs = adapter.example_inputs(model, frames, image_hw)
        marks.clear()
        torch.cuda.synchronize()
        debug = i == len(frames_list) - 1
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            if debug:
                torch.cuda.set_sync_debug_mode("warn")
            start_ev = torch.cuda.Event(enable_timing=True); start_ev.record(); t0 = time.perf_counter()
            with torch.inference_mode(), torch.autocast("cuda", dtype=torch.bfloat16):
                o = model(*inputs, **kwargs)
            t_host = time.perf_counter() - t0
            end_ev = torch.cuda.Event(enable_timing=True); end_ev.record()
            torch.cuda.set_sync_debug_mode(0)
        torch.cuda.synchronize()
        total = start_ev.elapsed_time(end_ev) / 1e3
        lead = [round(start_ev.elapsed_time(ev) / 1e3 - (t - t0), 4) for t, ev in marks]
        places = collections.Counter(f"{w.filename}:{w.lineno}" for w in caught if "synchroniz" in str(w.message))
        res[f"{i}:S={frames}"] = {"gpu_s": total, "host_enqueue_s": t_host, "host_lead_at_global_layer_s": lead,
                                  "sync_points": dict(places.most_common(30)) if debug else None}
        print(name, frames, "gpu", round(total, 3), "host", round(t_host, 3), "lead", lead[:6], "...", lead[-3:], flush=True)
        if debug:
            print(json.dumps(dict(places.most_common(30)), indent=1), flush=True)
        del o
json.dump(res, open(out, "w"), indent=1)
