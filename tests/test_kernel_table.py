"""``benchmarks/kernel_table.py``: its kernel-name categories, and its CPU smoke-test mode (tiny VGGT)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import kernel_table  # noqa: E402


@pytest.mark.parametrize("name, expected", [
    ("_query_attention_kernel", "saf3r dino (Triton)"),  # before "attention": saf3r's own kernel
    ("triton_poi_fused_add_mul_0", "compiled (Triton)"),
    ("cudnn_generated_fort_native_sdpa_sm90_knob_7", "attention"),
    ("void pytorch_flash::flash_fwd_kernel<Flash_fwd_kernel_traits<64>>", "attention"),
    ("sm90_xmma_fprop_implicit_gemm_bf16bf16_bf16f32", "convolution"),
    ("sm90_xmma_gemm_bf16bf16_bf16f32_f32_tn_n", "gemm"),
    ("void at::native::(anonymous namespace)::vectorized_layer_norm_kernel<float>", "normalization"),
    ("void at::native::indexSelectLargeIndex<c10::BFloat16>", "index/gather"),
    ("void at::native::vectorized_elementwise_kernel<4, at::native::CUDAFunctor_add<float>>", "elementwise"),
    ("some_unknown_kernel", "other"),
])
def test_kernel_categories(name, expected):
    assert kernel_table.category(name) == expected


def test_kernel_table_cpu_smoke(tmp_path):
    pytest.importorskip("vggt", reason="the smoke test runs the tiny VGGT")
    out = tmp_path / "kernels.json"
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "kernel_table.py"), "--out", str(out),
                           "--models", "vggt", "--frames", "2", "--device", "cpu", "--tiny",
                           "--profile", "uniform:stride,stride=2", "--top", "5"],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    entry = json.loads(out.read_text())["models"]["vggt"]
    assert list(entry) == ["dense", "saf3r"]
    for config in entry.values():
        assert len(config["top"]) == 5 and config["launches"] > 0
        assert config["top"][0]["self_s"] >= config["top"][-1]["self_s"] > 0  # longest first
        assert abs(sum(config["by_category_s"].values()) - config["kernel_s"]) < 1e-6
