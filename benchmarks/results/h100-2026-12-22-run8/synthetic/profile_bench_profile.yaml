saf3r_profile: 1
model: {adapter: vggt, name: vggt, num_layers: 24, num_heads: 16, head_dim: 64}
kernels:
  qprobe_topk-s18: {kind: qprobe_topk, topk: null, stride: 18, keep_special: true, keep_anchor: true}
layers:
  0: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  1: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  2: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  3: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  4: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  5: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  6: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  7: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  8: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  9: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  10: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  11: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  12: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  13: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  14: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  15: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  16: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  17: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  18: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  19: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  20: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  21: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  22: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
  23: [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
    qprobe_topk-s18, qprobe_topk-s18]
provenance: {made_by: saf3r.profile_qkv, saf3r_version: 0.1.0, created: '2026-12-22T07:07:52+00:00'}
search:
  method: per-head lowest NMSE among kernels within the time budget of the uniform-stride baseline
  metric: nmse = |O_full - O_kernel|^2 / |O_full|^2 per head, mean over calibration scenes
  budget: time
  tie_rule: 'candidates with NMSE <= best + max(0.1 * best, 1e-05) tie; the lowest time cost wins. reason: clear (no other
    candidate within the tolerance), tie (several), near_exact (best NMSE <= 1e-05: exact up to bf16 output rounding), qk_index_owner
    (the head that builds the shared q.k index runs it)'
  qk_index:
    owner: [0, 0]
    topk_used: []
    rule: dino_topk(source=qk) is scored from the owner head on, with the owner's q.k index, which inference builds at the
      owner (the first such head)
  sparsity_target: 0.85
  sparsity: 0.932994
  layout:
    num_frames: 128
    grid: [37, 37]
    special_before: 5
    special_after: 0
    global_tokens: 0
    anchor_frame: 0
  head_dim: 64
  calibration: {description: 10 synthetic VGGT-shaped scenes, num_scenes: 10}
  baseline: stride-s8
  budget_flops_per_head: 1080467521536.0
  dense_flops_per_head: 7918325858304.0
  cost:
    unit: share of dense global attention on the calibration layout (all layers and heads)
    flops: {profile: 0.0670061, baseline: 0.136452}
    time: {profile: 0.0953925, baseline: 0.136335, index_builds: 0.0, latency_table: 'nvidia-h100-80gb-hbm3 (/work/main/saf3r_adapters/profiling/latency_tables/latency-nvidia-h100-80gb-hbm3.json;
        64 frames of 28x37, 16 heads x 64, bfloat16)'}
    measured: {unit: seconds of one forward's global attention on random q/k/v at the calibration layout (median of 3), profile: 0.5517,
      baseline: 1.004, ratio: 0.55, device: nvidia-h100-80gb-hbm3, backend: auto}
  candidates:
  - name: stride-s8
    kernel: {kind: stride, stride: 8, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.136452
    time: 0.136335
  - name: stride-s16
    kernel: {kind: stride, stride: 16, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0739515
    time: 0.0768146
  - name: stride-s32
    kernel: {kind: stride, stride: 32, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0427015
    time: 0.0465585
  - name: stride-s64
    kernel: {kind: stride, stride: 64, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0270765
    time: 0.0314192
  - name: stride-s128
    kernel: {kind: stride, stride: 128, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.019264
    time: 0.0234486
  - name: stride-s256
    kernel: {kind: stride, stride: 256, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0153578
    time: 0.0193821
  - name: qprobe_topk-s18
    kernel: {kind: qprobe_topk, topk: null, stride: 18, keep_special: true, keep_anchor: true}
    flops: 0.0670061
    time: 0.0953925
  - name: qprobe_topk-s36
    kernel: {kind: qprobe_topk, topk: null, stride: 36, keep_special: true, keep_anchor: true}
    flops: 0.0392302
    time: 0.0641374
  - name: qprobe_topk-s72
    kernel: {kind: qprobe_topk, topk: null, stride: 72, keep_special: true, keep_anchor: true}
    flops: 0.0253395
    time: 0.0484185
  - name: qprobe_topk-s144
    kernel: {kind: qprobe_topk, topk: null, stride: 144, keep_special: true, keep_anchor: true}
    flops: 0.0183969
    time: 0.0398734
  - name: qprobe_topk-s288
    kernel: {kind: qprobe_topk, topk: null, stride: 288, keep_special: true, keep_anchor: true}
    flops: 0.0149228
    time: 0.0350528
  - name: anchor_frame
    kernel: {kind: anchor_frame, keep_special: true}
    flops: 0.0114231
    time: 0.0151536
  - name: own_frame
    kernel: {kind: own_frame}
    flops: 0.0078125
    time: 0.012293
  - name: broadcast_anchor
    kernel: {kind: broadcast_anchor}
    flops: 0.00393677
    time: 0.023831
  over_budget: [qprobe_topk-s9, dino_topk, dino_topk-k16, dino_topk-k64, dino_topk-qk, dino_topk-k16-qk, dino_topk-k64-qk]
  unpriced: []
  choice:
    reason:
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    best:
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    - [qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18, qprobe_topk-s18,
      qprobe_topk-s18, qprobe_topk-s18]
    best_nmse:
    - [4.16146, 4.24185, 4.67549, 4.49819, 4.59043, 4.20873, 4.52209, 4.40215, 4.50609, 4.22612, 4.6269, 4.49717, 4.30715,
      4.23349, 4.0045, 4.2377]
    - [4.20727, 4.12345, 4.55471, 4.21736, 4.20971, 4.15713, 4.67144, 4.78206, 4.0695, 4.3651, 4.47633, 4.05221, 4.41511,
      3.70831, 4.5995, 4.25379]
    - [4.29852, 4.09712, 4.28835, 4.77863, 4.46686, 4.02898, 4.04573, 4.6388, 4.85704, 3.74092, 4.49209, 4.46267, 4.12324,
      4.45589, 4.23473, 4.56212]
    - [4.50881, 4.27142, 4.37371, 4.3749, 4.41763, 4.26402, 4.18168, 4.08104, 4.66999, 4.84107, 4.39082, 4.41923, 4.54686,
      4.06853, 4.46287, 4.17242]
    - [4.82288, 4.4275, 4.14329, 4.16145, 4.02105, 4.4938, 4.35535, 4.45789, 4.26919, 3.79497, 4.22444, 3.84254, 4.62282,
      4.0519, 4.52348, 4.0069]
    - [4.63277, 4.25883, 4.05884, 4.40443, 4.25128, 4.50844, 4.11428, 3.98973, 4.68022, 4.34872, 4.10024, 4.5336, 4.66737,
      4.3884, 4.24931, 4.12045]
    - [4.24492, 4.89964, 4.56762, 4.85064, 4.5051, 4.48779, 4.84822, 4.45194, 4.64287, 4.35974, 4.47237, 4.6681, 4.36614,
      4.11716, 3.54961, 4.37074]
    - [4.85992, 4.10883, 4.78404, 4.87815, 4.25506, 4.57925, 4.09152, 4.72968, 4.62212, 4.4053, 4.32384, 4.28883, 4.57339,
      4.61926, 4.88899, 4.57181]
    - [4.17421, 4.07832, 4.80311, 4.51591, 4.68939, 4.43829, 4.5692, 3.94052, 4.58548, 3.94537, 4.52611, 4.38046, 4.13894,
      4.19381, 4.58538, 3.99059]
    - [4.53971, 4.52978, 4.6236, 4.27064, 4.14551, 4.33156, 4.40238, 4.05968, 4.90587, 4.39965, 4.19134, 4.60876, 3.97664,
      3.90411, 3.99552, 4.60342]
    - [4.65404, 4.25884, 4.11556, 4.52015, 4.45409, 4.58358, 4.02993, 4.16985, 4.86026, 4.51616, 4.23977, 4.27159, 4.20724,
      4.17785, 4.05049, 4.38765]
    - [4.26477, 4.9921, 3.97075, 4.27801, 4.52733, 4.47412, 4.35246, 4.68369, 4.14823, 4.22787, 4.88779, 4.20184, 4.02862,
      4.30258, 4.57533, 3.55843]
    - [4.56822, 4.04937, 4.44101, 5.02037, 4.1438, 4.29147, 3.94689, 4.29696, 4.57498, 4.6913, 4.17067, 4.12333, 3.96582,
      4.45413, 4.54574, 4.41391]
    - [4.28082, 4.56661, 4.24053, 4.1446, 4.34277, 4.24381, 4.537, 3.72594, 4.18427, 4.3338, 4.17706, 4.46044, 4.50155, 4.16446,
      4.35253, 4.02946]
    - [4.2443, 4.22884, 4.60575, 4.84345, 4.27703, 4.07326, 4.2469, 4.32357, 3.92667, 4.81613, 4.21223, 4.61181, 4.77683,
      4.48505, 4.13677, 4.59132]
    - [4.14284, 4.23289, 4.26414, 4.5273, 4.34065, 4.21805, 4.03867, 4.24416, 4.52332, 4.03248, 4.77414, 3.9803, 4.56364,
      4.45178, 4.62402, 4.09544]
    - [4.6642, 3.95935, 3.9221, 4.69315, 4.67766, 4.35157, 4.79913, 4.46774, 4.33673, 4.49145, 4.42558, 4.61813, 4.01175,
      4.36872, 4.18457, 4.45417]
    - [4.28054, 4.01016, 4.13172, 3.65603, 4.39244, 4.23464, 4.39203, 4.36066, 4.38157, 4.31909, 4.39213, 4.21594, 4.58268,
      4.36406, 4.74686, 4.48673]
    - [4.25238, 4.16192, 4.17085, 4.33909, 4.1924, 3.95436, 4.41637, 4.37507, 4.47703, 4.64325, 4.44792, 4.21665, 4.51329,
      3.96363, 4.46953, 4.00986]
    - [4.54201, 3.71381, 4.4552, 4.24789, 4.50035, 4.54213, 4.21513, 4.26154, 4.84685, 3.94446, 3.76385, 4.23789, 4.98305,
      4.24519, 4.4275, 4.46066]
    - [4.30152, 3.89921, 4.40203, 4.39574, 4.32265, 4.29561, 4.39306, 4.58836, 4.401, 4.00824, 4.81011, 4.45664, 4.41336,
      3.85154, 4.36634, 4.53486]
    - [4.34244, 4.99846, 4.08803, 3.3619, 3.97311, 4.86392, 4.35218, 3.98214, 4.32408, 4.32127, 5.093, 4.61319, 4.21368, 3.84369,
      4.5119, 4.68469]
    - [4.62577, 4.60756, 3.73101, 4.55153, 4.54817, 4.63202, 4.16737, 4.14299, 4.55665, 4.18157, 4.86707, 4.28658, 4.68942,
      4.05063, 4.38879, 5.08364]
    - [4.33072, 4.33906, 4.429, 4.24738, 4.79299, 3.92384, 4.21503, 4.39776, 4.51142, 3.80346, 3.60166, 4.08931, 4.67174,
      4.60569, 4.21591, 4.72832]
    cost:
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
    - [0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925,
      0.0953925, 0.0953925, 0.0953925, 0.0953925, 0.0953925]
  candidate_seconds: {stride-s8: 11.211, stride-s16: 6.268, stride-s32: 3.988, stride-s64: 2.808, stride-s128: 2.271, stride-s256: 1.81,
    qprobe_topk-s18: 6.43, qprobe_topk-s36: 4.384, qprobe_topk-s72: 3.406, qprobe_topk-s144: 2.884, qprobe_topk-s288: 2.628,
    anchor_frame: 1.661, own_frame: 1.408, broadcast_anchor: 1.677}
  dense_attention_s: 64.841
  timing:
    first_layer_s: 0.223
    scoring_s: 53.263
    total_s: 118.679
    scene_s: [11.876, 11.886, 11.879, 11.872, 11.882, 11.854, 11.872, 11.86, 11.847, 11.851]
    scene_scoring_s: [5.321, 5.315, 5.327, 5.325, 5.334, 5.334, 5.329, 5.33, 5.327, 5.319]
    estimate: {dense_layers: 1.66811, dense_layer_s: 0.293487, layer_scene_s: 0.489569}
    peak_cuda_memory_gib: 3.053
    cuda_device: NVIDIA H100 80GB HBM3
  nmse:
    chosen:
    - [4.16146, 4.24185, 4.67549, 4.49819, 4.59043, 4.20873, 4.52209, 4.40215, 4.50609, 4.22612, 4.6269, 4.49717, 4.30715,
      4.23349, 4.0045, 4.2377]
    - [4.20727, 4.12345, 4.55471, 4.21736, 4.20971, 4.15713, 4.67144, 4.78206, 4.0695, 4.3651, 4.47633, 4.05221, 4.41511,
      3.70831, 4.5995, 4.25379]
    - [4.29852, 4.09712, 4.28835, 4.77863, 4.46686, 4.02898, 4.04573, 4.6388, 4.85704, 3.74092, 4.49209, 4.46267, 4.12324,
      4.45589, 4.23473, 4.56212]
    - [4.50881, 4.27142, 4.37371, 4.3749, 4.41763, 4.26402, 4.18168, 4.08104, 4.66999, 4.84107, 4.39082, 4.41923, 4.54686,
      4.06853, 4.46287, 4.17242]
    - [4.82288, 4.4275, 4.14329, 4.16145, 4.02105, 4.4938, 4.35535, 4.45789, 4.26919, 3.79497, 4.22444, 3.84254, 4.62282,
      4.0519, 4.52348, 4.0069]
    - [4.63277, 4.25883, 4.05884, 4.40443, 4.25128, 4.50844, 4.11428, 3.98973, 4.68022, 4.34872, 4.10024, 4.5336, 4.66737,
      4.3884, 4.24931, 4.12045]
    - [4.24492, 4.89964, 4.56762, 4.85064, 4.5051, 4.48779, 4.84822, 4.45194, 4.64287, 4.35974, 4.47237, 4.6681, 4.36614,
      4.11716, 3.54961, 4.37074]
    - [4.85992, 4.10883, 4.78404, 4.87815, 4.25506, 4.57925, 4.09152, 4.72968, 4.62212, 4.4053, 4.32384, 4.28883, 4.57339,
      4.61926, 4.88899, 4.57181]
    - [4.17421, 4.07832, 4.80311, 4.51591, 4.68939, 4.43829, 4.5692, 3.94052, 4.58548, 3.94537, 4.52611, 4.38046, 4.13894,
      4.19381, 4.58538, 3.99059]
    - [4.53971, 4.52978, 4.6236, 4.27064, 4.14551, 4.33156, 4.40238, 4.05968, 4.90587, 4.39965, 4.19134, 4.60876, 3.97664,
      3.90411, 3.99552, 4.60342]
    - [4.65404, 4.25884, 4.11556, 4.52015, 4.45409, 4.58358, 4.02993, 4.16985, 4.86026, 4.51616, 4.23977, 4.27159, 4.20724,
      4.17785, 4.05049, 4.38765]
    - [4.26477, 4.9921, 3.97075, 4.27801, 4.52733, 4.47412, 4.35246, 4.68369, 4.14823, 4.22787, 4.88779, 4.20184, 4.02862,
      4.30258, 4.57533, 3.55843]
    - [4.56822, 4.04937, 4.44101, 5.02037, 4.1438, 4.29147, 3.94689, 4.29696, 4.57498, 4.6913, 4.17067, 4.12333, 3.96582,
      4.45413, 4.54574, 4.41391]
    - [4.28082, 4.56661, 4.24053, 4.1446, 4.34277, 4.24381, 4.537, 3.72594, 4.18427, 4.3338, 4.17706, 4.46044, 4.50155, 4.16446,
      4.35253, 4.02946]
    - [4.2443, 4.22884, 4.60575, 4.84345, 4.27703, 4.07326, 4.2469, 4.32357, 3.92667, 4.81613, 4.21223, 4.61181, 4.77683,
      4.48505, 4.13677, 4.59132]
    - [4.14284, 4.23289, 4.26414, 4.5273, 4.34065, 4.21805, 4.03867, 4.24416, 4.52332, 4.03248, 4.77414, 3.9803, 4.56364,
      4.45178, 4.62402, 4.09544]
    - [4.6642, 3.95935, 3.9221, 4.69315, 4.67766, 4.35157, 4.79913, 4.46774, 4.33673, 4.49145, 4.42558, 4.61813, 4.01175,
      4.36872, 4.18457, 4.45417]
    - [4.28054, 4.01016, 4.13172, 3.65603, 4.39244, 4.23464, 4.39203, 4.36066, 4.38157, 4.31909, 4.39213, 4.21594, 4.58268,
      4.36406, 4.74686, 4.48673]
    - [4.25238, 4.16192, 4.17085, 4.33909, 4.1924, 3.95436, 4.41637, 4.37507, 4.47703, 4.64325, 4.44792, 4.21665, 4.51329,
      3.96363, 4.46953, 4.00986]
    - [4.54201, 3.71381, 4.4552, 4.24789, 4.50035, 4.54213, 4.21513, 4.26154, 4.84685, 3.94446, 3.76385, 4.23789, 4.98305,
      4.24519, 4.4275, 4.46066]
    - [4.30152, 3.89921, 4.40203, 4.39574, 4.32265, 4.29561, 4.39306, 4.58836, 4.401, 4.00824, 4.81011, 4.45664, 4.41336,
      3.85154, 4.36634, 4.53486]
    - [4.34244, 4.99846, 4.08803, 3.3619, 3.97311, 4.86392, 4.35218, 3.98214, 4.32408, 4.32127, 5.093, 4.61319, 4.21368, 3.84369,
      4.5119, 4.68469]
    - [4.62577, 4.60756, 3.73101, 4.55153, 4.54817, 4.63202, 4.16737, 4.14299, 4.55665, 4.18157, 4.86707, 4.28658, 4.68942,
      4.05063, 4.38879, 5.08364]
    - [4.33072, 4.33906, 4.429, 4.24738, 4.79299, 3.92384, 4.21503, 4.39776, 4.51142, 3.80346, 3.60166, 4.08931, 4.67174,
      4.60569, 4.21591, 4.72832]
    baseline:
    - [6.47567, 6.31369, 6.13925, 6.21865, 6.60256, 6.78142, 6.34426, 6.52489, 6.23847, 5.97947, 6.22526, 6.5233, 6.25053,
      6.47685, 6.59361, 6.14604]
    - [6.34292, 6.64547, 6.71816, 6.31759, 6.3081, 6.17016, 6.53926, 6.43116, 6.63853, 6.36875, 6.2026, 6.36139, 6.7046, 6.39421,
      6.46392, 6.44116]
    - [6.26941, 6.04524, 6.65293, 6.36235, 6.45794, 6.32517, 6.64263, 6.16878, 6.34659, 6.27236, 6.48898, 6.49291, 6.49642,
      6.51802, 6.28663, 6.52395]
    - [6.4638, 6.37363, 6.29728, 5.98667, 6.70353, 6.35037, 6.32488, 6.28981, 6.24221, 6.27161, 6.36085, 6.17683, 6.36065,
      6.59006, 6.48706, 6.20643]
    - [6.46642, 6.45249, 6.71169, 6.36978, 6.26876, 6.84741, 6.65931, 6.22931, 6.17608, 6.2566, 6.45536, 6.84437, 6.34968,
      6.58901, 6.36286, 6.40171]
    - [6.57672, 6.50053, 6.06878, 6.37352, 6.30833, 6.72842, 6.48307, 6.22733, 6.48734, 6.38094, 6.30121, 6.35464, 6.92666,
      6.38585, 6.79348, 6.18367]
    - [6.47468, 6.34162, 6.49606, 6.44939, 6.19642, 6.40205, 6.55836, 6.31572, 6.42995, 6.2328, 6.01177, 6.1427, 6.36614,
      6.23284, 6.19121, 6.44695]
    - [6.41171, 6.40895, 6.19863, 6.53102, 6.31017, 6.29972, 6.2486, 6.13159, 6.29486, 6.41064, 6.39151, 6.56221, 6.70571,
      6.38365, 6.51727, 6.39991]
    - [6.35565, 6.28492, 6.17415, 6.52459, 6.4197, 6.33972, 6.34934, 6.01642, 6.82161, 6.19101, 6.82712, 6.46433, 6.75287,
      6.60898, 6.66898, 6.44916]
    - [6.4565, 6.56732, 6.58538, 6.28407, 5.99742, 6.49859, 6.61216, 6.74936, 6.2992, 6.17614, 5.97968, 6.30771, 6.51125,
      6.80781, 6.12016, 6.72656]
    - [6.21527, 6.65591, 6.33079, 6.06964, 6.45854, 6.55768, 6.31321, 6.37416, 6.5947, 6.42083, 6.2623, 6.27121, 6.48891,
      6.51129, 6.77839, 6.42408]
    - [6.35941, 6.37943, 6.37259, 6.21288, 6.48311, 6.36734, 6.61895, 6.23639, 6.51327, 6.21753, 6.51664, 6.39983, 6.24958,
      6.48276, 6.62987, 6.4213]
    - [6.27469, 6.18114, 6.45929, 6.62951, 6.24771, 6.12414, 6.60879, 6.46119, 6.38225, 6.74287, 6.27005, 6.18846, 6.37188,
      6.57955, 6.5655, 6.46362]
    - [6.5359, 6.83023, 6.29633, 6.21643, 6.27679, 6.76718, 6.06291, 6.63689, 6.50659, 6.13221, 6.26057, 6.40689, 6.56708,
      6.3815, 6.51233, 6.19219]
    - [6.33215, 6.36711, 6.24769, 6.40334, 6.42511, 6.27238, 6.66048, 6.11435, 6.42878, 6.52192, 6.30166, 6.46624, 6.54005,
      6.57054, 6.11518, 6.3909]
    - [6.34709, 6.31723, 6.31295, 6.54626, 6.21997, 6.22034, 6.12589, 6.33156, 6.27893, 6.40864, 6.45077, 6.56951, 6.66194,
      6.60474, 6.6504, 6.50193]
    - [6.72141, 6.53312, 6.08819, 6.41166, 6.67975, 6.02268, 5.93546, 6.18131, 6.43951, 6.11941, 6.5291, 6.19553, 6.38205,
      6.38022, 6.26858, 6.20043]
    - [5.97194, 6.07553, 6.16725, 6.17193, 6.77778, 6.49622, 6.51839, 6.37935, 6.27495, 6.57368, 6.27467, 6.121, 6.27015,
      6.29393, 6.35922, 6.56803]
    - [6.3823, 6.5792, 6.22835, 6.20365, 6.67223, 6.20601, 6.59104, 6.59517, 6.63316, 6.45207, 6.06126, 6.46797, 6.62011,
      6.45168, 6.60059, 6.50532]
    - [6.24878, 6.15115, 6.17362, 6.56078, 6.61156, 6.659, 6.43828, 5.96712, 6.20667, 6.36343, 6.34032, 6.50695, 6.37422,
      6.25581, 6.62578, 6.65051]
    - [6.01355, 6.6815, 6.42851, 6.30909, 6.295, 6.19662, 6.45349, 6.38993, 6.56329, 6.02199, 6.47523, 6.34946, 6.41828, 6.63851,
      6.44797, 6.5808]
    - [6.83299, 6.54079, 6.35815, 6.23492, 6.37271, 6.16862, 6.2642, 6.28275, 6.40595, 6.52493, 6.59554, 6.28364, 6.38069,
      6.329, 6.2413, 6.43927]
    - [6.52101, 6.09308, 6.28079, 6.2499, 6.54571, 6.65386, 6.87919, 6.14113, 6.19936, 6.33055, 6.37185, 6.65881, 6.5641,
      6.06708, 6.37464, 6.64222]
    - [6.58827, 6.27048, 6.1431, 6.567, 6.172, 6.23536, 6.25782, 6.39584, 6.72249, 5.75051, 6.54424, 6.21471, 6.49238, 6.15978,
      6.07265, 6.225]
    candidates:
      stride-s8:
      - [6.47567, 6.31369, 6.13925, 6.21865, 6.60256, 6.78142, 6.34426, 6.52489, 6.23847, 5.97947, 6.22526, 6.5233, 6.25053,
        6.47685, 6.59361, 6.14604]
      - [6.34292, 6.64547, 6.71816, 6.31759, 6.3081, 6.17016, 6.53926, 6.43116, 6.63853, 6.36875, 6.2026, 6.36139, 6.7046,
        6.39421, 6.46392, 6.44116]
      - [6.26941, 6.04524, 6.65293, 6.36235, 6.45794, 6.32517, 6.64263, 6.16878, 6.34659, 6.27236, 6.48898, 6.49291, 6.49642,
        6.51802, 6.28663, 6.52395]
      - [6.4638, 6.37363, 6.29728, 5.98667, 6.70353, 6.35037, 6.32488, 6.28981, 6.24221, 6.27161, 6.36085, 6.17683, 6.36065,
        6.59006, 6.48706, 6.20643]
      - [6.46642, 6.45249, 6.71169, 6.36978, 6.26876, 6.84741, 6.65931, 6.22931, 6.17608, 6.2566, 6.45536, 6.84437, 6.34968,
        6.58901, 6.36286, 6.40171]
      - [6.57672, 6.50053, 6.06878, 6.37352, 6.30833, 6.72842, 6.48307, 6.22733, 6.48734, 6.38094, 6.30121, 6.35464, 6.92666,
        6.38585, 6.79348, 6.18367]
      - [6.47468, 6.34162, 6.49606, 6.44939, 6.19642, 6.40205, 6.55836, 6.31572, 6.42995, 6.2328, 6.01177, 6.1427, 6.36614,
        6.23284, 6.19121, 6.44695]
      - [6.41171, 6.40895, 6.19863, 6.53102, 6.31017, 6.29972, 6.2486, 6.13159, 6.29486, 6.41064, 6.39151, 6.56221, 6.70571,
        6.38365, 6.51727, 6.39991]
      - [6.35565, 6.28492, 6.17415, 6.52459, 6.4197, 6.33972, 6.34934, 6.01642, 6.82161, 6.19101, 6.82712, 6.46433, 6.75287,
        6.60898, 6.66898, 6.44916]
      - [6.4565, 6.56732, 6.58538, 6.28407, 5.99742, 6.49859, 6.61216, 6.74936, 6.2992, 6.17614, 5.97968, 6.30771, 6.51125,
        6.80781, 6.12016, 6.72656]
      - [6.21527, 6.65591, 6.33079, 6.06964, 6.45854, 6.55768, 6.31321, 6.37416, 6.5947, 6.42083, 6.2623, 6.27121, 6.48891,
        6.51129, 6.77839, 6.42408]
      - [6.35941, 6.37943, 6.37259, 6.21288, 6.48311, 6.36734, 6.61895, 6.23639, 6.51327, 6.21753, 6.51664, 6.39983, 6.24958,
        6.48276, 6.62987, 6.4213]
      - [6.27469, 6.18114, 6.45929, 6.62951, 6.24771, 6.12414, 6.60879, 6.46119, 6.38225, 6.74287, 6.27005, 6.18846, 6.37188,
        6.57955, 6.5655, 6.46362]
      - [6.5359, 6.83023, 6.29633, 6.21643, 6.27679, 6.76718, 6.06291, 6.63689, 6.50659, 6.13221, 6.26057, 6.40689, 6.56708,
        6.3815, 6.51233, 6.19219]
      - [6.33215, 6.36711, 6.24769, 6.40334, 6.42511, 6.27238, 6.66048, 6.11435, 6.42878, 6.52192, 6.30166, 6.46624, 6.54005,
        6.57054, 6.11518, 6.3909]
      - [6.34709, 6.31723, 6.31295, 6.54626, 6.21997, 6.22034, 6.12589, 6.33156, 6.27893, 6.40864, 6.45077, 6.56951, 6.66194,
        6.60474, 6.6504, 6.50193]
      - [6.72141, 6.53312, 6.08819, 6.41166, 6.67975, 6.02268, 5.93546, 6.18131, 6.43951, 6.11941, 6.5291, 6.19553, 6.38205,
        6.38022, 6.26858, 6.20043]
      - [5.97194, 6.07553, 6.16725, 6.17193, 6.77778, 6.49622, 6.51839, 6.37935, 6.27495, 6.57368, 6.27467, 6.121, 6.27015,
        6.29393, 6.35922, 6.56803]
      - [6.3823, 6.5792, 6.22835, 6.20365, 6.67223, 6.20601, 6.59104, 6.59517, 6.63316, 6.45207, 6.06126, 6.46797, 6.62011,
        6.45168, 6.60059, 6.50532]
      - [6.24878, 6.15115, 6.17362, 6.56078, 6.61156, 6.659, 6.43828, 5.96712, 6.20667, 6.36343, 6.34032, 6.50695, 6.37422,
        6.25581, 6.62578, 6.65051]
      - [6.01355, 6.6815, 6.42851, 6.30909, 6.295, 6.19662, 6.45349, 6.38993, 6.56329, 6.02199, 6.47523, 6.34946, 6.41828,
        6.63851, 6.44797, 6.5808]
      - [6.83299, 6.54079, 6.35815, 6.23492, 6.37271, 6.16862, 6.2642, 6.28275, 6.40595, 6.52493, 6.59554, 6.28364, 6.38069,
        6.329, 6.2413, 6.43927]
      - [6.52101, 6.09308, 6.28079, 6.2499, 6.54571, 6.65386, 6.87919, 6.14113, 6.19936, 6.33055, 6.37185, 6.65881, 6.5641,
        6.06708, 6.37464, 6.64222]
      - [6.58827, 6.27048, 6.1431, 6.567, 6.172, 6.23536, 6.25782, 6.39584, 6.72249, 5.75051, 6.54424, 6.21471, 6.49238, 6.15978,
        6.07265, 6.225]
      stride-s16:
      - [12.5566, 12.3414, 11.904, 12.491, 13.0866, 12.868, 12.5591, 12.6683, 12.1306, 11.8652, 12.6684, 12.9639, 12.289,
        12.597, 13.124, 12.629]
      - [12.3287, 12.714, 12.9159, 12.3612, 12.1429, 12.438, 12.9448, 12.2223, 13.5942, 12.6659, 11.9861, 13.1835, 13.2214,
        12.4158, 12.409, 12.2841]
      - [12.3325, 12.348, 12.4062, 12.8468, 12.7596, 12.959, 13.2376, 12.1826, 12.4395, 11.622, 12.64, 13.0215, 12.2541, 12.9253,
        12.3328, 12.8947]
      - [12.5233, 12.6439, 12.6166, 11.809, 13.1779, 12.1458, 12.8509, 12.8518, 11.952, 12.1626, 12.1169, 12.5048, 12.3419,
        12.9592, 13.1853, 12.0563]
      - [12.7265, 13.014, 13.3222, 12.6784, 11.8858, 14.1931, 12.7701, 12.4505, 12.1386, 12.1764, 12.52, 13.9442, 12.2813,
        13.0265, 12.8743, 12.1113]
      - [12.596, 12.9966, 12.1757, 12.4799, 12.7393, 13.2379, 13.1018, 12.7988, 12.8246, 12.8463, 12.2673, 12.7078, 12.3739,
        12.6085, 13.751, 12.833]
      - [13.0626, 12.1877, 12.076, 13.1843, 12.4451, 13.17, 12.8561, 12.7065, 12.6494, 11.8174, 11.7079, 12.2315, 12.3189,
        12.2479, 12.0109, 12.5085]
      - [12.4327, 12.0095, 11.9933, 12.1571, 12.8782, 12.2412, 12.8115, 12.2475, 12.6761, 12.3576, 12.3546, 12.7874, 12.9449,
        12.5257, 12.8686, 12.637]
      - [12.7268, 12.3623, 12.1922, 12.5796, 12.5556, 12.5855, 12.5613, 11.8723, 13.3014, 12.4499, 13.0985, 12.0119, 13.2434,
        12.6047, 13.6136, 12.2228]
      - [12.3611, 13.2911, 12.6863, 11.9437, 11.7402, 12.5078, 13.1442, 13.6353, 12.2235, 11.8323, 11.9612, 12.3564, 12.7245,
        13.108, 11.823, 13.4775]
      - [12.5461, 13.2528, 12.0698, 11.7522, 12.8067, 12.7318, 11.887, 12.2691, 13.273, 13.016, 12.4891, 12.6776, 12.7901,
        13.2815, 13.7394, 12.7231]
      - [12.2501, 12.3235, 12.2964, 12.7577, 12.1323, 12.3166, 12.8535, 12.106, 12.6148, 12.2165, 12.8557, 12.6839, 12.4571,
        12.7503, 12.9153, 12.4812]
      - [12.1395, 12.8262, 12.4862, 12.9358, 11.8132, 12.2449, 13.1106, 12.7315, 12.4601, 13.0029, 12.4696, 12.4724, 12.2841,
        12.9992, 12.5248, 12.6711]
      - [13.1695, 13.3763, 12.7972, 12.3036, 12.1091, 13.2485, 12.0241, 12.9852, 12.3971, 11.7146, 12.3958, 12.6975, 12.8406,
        12.7706, 13.0617, 12.3693]
      - [12.0438, 12.6581, 12.537, 12.9291, 12.9042, 12.7443, 13.3178, 12.0762, 12.6298, 12.8598, 11.9015, 12.1941, 12.6344,
        13.1719, 12.4138, 12.7871]
      - [12.6875, 12.4661, 13.0717, 13.2837, 12.6735, 12.1603, 11.7671, 12.843, 12.8772, 12.6823, 12.1896, 13.2356, 13.9885,
        12.18, 12.9958, 13.0545]
      - [13.5839, 12.4072, 12.0313, 13.1967, 13.4573, 12.2272, 11.7435, 11.7885, 12.2646, 11.4387, 12.7966, 12.4176, 12.026,
        12.5359, 12.3605, 12.3009]
      - [11.532, 11.6726, 12.1493, 12.4859, 12.7228, 12.7785, 12.7163, 12.5716, 12.3375, 13.604, 12.2281, 12.5645, 12.5704,
        12.1891, 12.0128, 12.9148]
      - [12.6521, 12.7244, 12.0304, 12.1367, 12.8941, 12.7706, 12.1342, 12.909, 13.4202, 12.7719, 12.2404, 12.8634, 13.1497,
        12.7643, 12.9651, 12.5234]
      - [12.4849, 12.0449, 11.8027, 13.9582, 12.9023, 13.5719, 11.7135, 12.1517, 11.9205, 12.2274, 12.8141, 12.9285, 12.5956,
        12.3373, 12.9048, 12.9773]
      - [11.7905, 13.3778, 12.356, 12.6385, 12.3204, 12.2125, 12.8013, 12.9347, 12.8021, 12.2439, 13.0129, 12.4304, 12.8218,
        13.1736, 12.7641, 13.4404]
      - [14.2001, 12.5812, 12.7803, 12.2222, 12.2472, 12.3958, 12.8512, 12.1024, 12.0016, 11.9511, 12.9122, 12.5857, 11.9681,
        11.7134, 12.1113, 12.4713]
      - [13.025, 11.9793, 12.2958, 12.218, 13.1835, 12.886, 13.198, 12.175, 12.134, 12.5961, 12.2088, 13.1833, 12.6467, 11.9972,
        13.007, 12.6919]
      - [12.6939, 12.6691, 12.071, 12.7084, 11.9636, 12.6869, 12.7696, 12.3887, 12.8075, 11.6181, 12.7567, 12.1839, 12.8039,
        12.2797, 12.3626, 12.5078]
      stride-s32:
      - [23.0728, 21.9181, 21.6511, 22.1337, 23.3018, 22.1863, 22.9445, 22.391, 21.0727, 20.9798, 22.0743, 23.1436, 22.5455,
        22.4443, 22.1361, 21.9547]
      - [21.8386, 22.2153, 23.021, 21.2556, 21.3819, 22.1753, 22.6299, 21.4766, 24.6407, 22.5714, 21.1495, 20.821, 23.1739,
        21.7155, 21.0745, 22.5038]
      - [21.1298, 21.8698, 21.6579, 22.8261, 22.8253, 23.0227, 21.8493, 21.4081, 21.8029, 20.1889, 21.8284, 23.0841, 22.0108,
        23.4112, 21.3604, 23.0313]
      - [21.8237, 22.2092, 21.9326, 20.951, 22.8493, 20.9333, 22.4272, 23.7129, 21.3879, 21.2381, 22.0817, 21.6779, 22.3096,
        22.9591, 23.7378, 21.9241]
      - [23.0148, 23.8731, 23.4828, 23.0562, 21.6336, 24.8748, 22.9807, 22.1565, 21.8824, 21.3873, 22.9295, 24.2363, 22.2284,
        22.3494, 22.0045, 21.5334]
      - [21.9137, 22.7046, 22.2945, 22.2165, 23.3952, 22.5732, 24.201, 22.6239, 23.4273, 22.4135, 22.3882, 21.1556, 22.3982,
        22.4256, 26.3947, 22.6444]
      - [22.5786, 21.368, 21.0086, 23.7267, 22.4894, 24.8828, 23.3597, 22.433, 22.1302, 21.068, 21.5374, 21.6476, 20.1648,
        22.2223, 20.6884, 23.545]
      - [21.9888, 21.7146, 21.3739, 22.4015, 23.3677, 21.3685, 22.6567, 21.1991, 23.0765, 22.9771, 21.4185, 23.1758, 23.0917,
        22.1952, 22.1607, 21.9078]
      - [22.8442, 21.4913, 21.9182, 21.8054, 21.4921, 21.8474, 23.0721, 21.032, 24.1173, 22.4474, 24.2165, 21.2805, 22.782,
        23.1126, 24.8368, 21.7571]
      - [21.4759, 23.9272, 23.0521, 20.8707, 20.667, 22.1316, 24.0909, 24.0035, 21.8338, 20.6157, 21.3873, 22.2108, 22.6274,
        22.9579, 21.213, 24.2217]
      - [21.8851, 23.1157, 21.9593, 21.6512, 21.9699, 22.0969, 22.146, 22.1131, 23.1977, 22.5568, 21.5658, 22.3628, 22.5476,
        24.7946, 23.342, 21.5024]
      - [21.3811, 22.3508, 21.668, 23.5322, 21.6121, 22.6846, 23.1804, 21.9361, 23.0354, 22.0284, 22.2368, 23.1791, 22.1335,
        22.6966, 22.7292, 22.1545]
      - [20.8049, 23.31, 21.1471, 22.4429, 20.5486, 22.0159, 23.4479, 23.5584, 21.5164, 22.3014, 21.8881, 21.5609, 22.3154,
        23.1494, 21.5677, 22.2929]
      - [23.2132, 24.0199, 22.4283, 22.0411, 21.6031, 24.2159, 21.3857, 22.5564, 22.137, 21.5835, 21.2979, 22.5308, 22.4341,
        21.9035, 23.4098, 21.9226]
      - [22.6896, 22.472, 22.2938, 22.6417, 23.353, 21.8692, 22.5788, 22.3517, 23.1881, 24.0729, 21.7635, 22.0557, 21.5293,
        22.4403, 21.3382, 22.9795]
      - [22.5906, 22.1035, 22.6613, 23.4372, 22.2022, 21.3806, 21.4401, 23.0417, 21.9347, 21.5549, 22.0667, 24.1867, 23.753,
        21.7394, 22.755, 22.7081]
      - [23.9675, 22.5411, 21.5308, 23.545, 24.0994, 22.0917, 20.5846, 21.0778, 20.9777, 21.3274, 22.2721, 22.3299, 21.1672,
        22.3126, 21.276, 22.3947]
      - [20.1167, 21.0327, 21.3747, 21.1051, 22.541, 23.167, 22.9146, 24.0372, 22.1166, 21.1994, 21.5962, 21.6526, 22.526,
        21.4067, 21.477, 22.7347]
      - [22.0615, 22.5871, 21.5545, 20.3234, 22.7455, 23.285, 21.1328, 22.576, 23.8575, 23.4243, 22.475, 23.6936, 22.6303,
        23.5301, 21.8552, 22.9171]
      - [22.9723, 21.3641, 21.1165, 23.7367, 22.2008, 24.3954, 21.5916, 20.2944, 21.979, 21.3379, 21.992, 22.8955, 22.7512,
        22.2985, 23.062, 21.9419]
      - [20.8354, 22.8783, 22.5732, 22.949, 22.3376, 21.9071, 22.6198, 23.0913, 23.0413, 21.9598, 23.6873, 22.6521, 22.5319,
        22.0739, 22.1862, 23.4734]
      - [27.6898, 21.6676, 21.9531, 21.9856, 21.9411, 22.2633, 24.3631, 21.5301, 21.6115, 21.7302, 23.7627, 23.1707, 22.2628,
        19.455, 21.672, 22.7474]
      - [23.0657, 21.4748, 22.2903, 22.1542, 24.6403, 23.172, 23.6059, 21.3145, 22.4019, 22.677, 22.5218, 23.8581, 20.9999,
        22.2193, 25.1633, 22.3413]
      - [22.3367, 22.9518, 21.7556, 22.7092, 21.0499, 22.8477, 22.2497, 23.237, 23.2464, 20.7156, 22.9559, 21.684, 22.7381,
        21.7747, 22.8498, 22.9782]
      stride-s64:
      - [37.3299, 33.4224, 34.3483, 35.0906, 37.9782, 35.442, 36.2349, 34.837, 34.0433, 34.2759, 34.6588, 37.2631, 37.3626,
        35.7433, 35.3268, 34.9646]
      - [34.1715, 35.5272, 36.7748, 33.367, 33.995, 36.3944, 34.7857, 33.8827, 39.2347, 36.6508, 34.4473, 32.9939, 37.2308,
        33.8911, 34.0485, 34.7137]
      - [34.7097, 35.0728, 34.0277, 36.5084, 35.0887, 35.0598, 34.927, 33.1343, 36.2805, 32.2632, 36.6851, 35.7509, 34.6482,
        37.7995, 34.1629, 36.5675]
      - [34.8515, 34.9116, 36.3289, 33.2834, 36.1896, 32.5815, 36.0244, 36.7192, 33.7781, 34.924, 35.8675, 33.3979, 36.9677,
        36.1256, 38.1352, 36.9427]
      - [36.2628, 35.7701, 37.568, 38.7115, 33.6198, 39.5472, 35.672, 35.4334, 34.8042, 33.7072, 35.5175, 38.6087, 34.9666,
        35.9029, 34.6318, 34.4914]
      - [37.0448, 35.2739, 33.2511, 35.6519, 36.1116, 36.9988, 37.4376, 35.4507, 37.5595, 35.8635, 34.7942, 33.8218, 36.3924,
        36.2681, 43.6286, 35.339]
      - [34.2919, 34.1426, 34.6237, 35.9733, 35.9453, 36.9824, 36.5013, 35.4426, 34.892, 33.8706, 33.4449, 34.8582, 32.2709,
        34.7344, 33.0713, 37.6982]
      - [33.799, 34.1263, 34.988, 34.6484, 36.5653, 33.1748, 34.7419, 33.9379, 35.9147, 37.0434, 35.0049, 36.2207, 37.1684,
        35.3986, 35.4692, 35.4651]
      - [36.8871, 32.1427, 33.6035, 33.6498, 35.0571, 34.4412, 37.1224, 34.9773, 37.951, 36.2269, 39.309, 33.5491, 35.171,
        36.4392, 37.7731, 34.1971]
      - [33.6483, 36.9665, 37.7557, 33.819, 33.5737, 35.0663, 39.4788, 37.4148, 34.7063, 32.6595, 34.9467, 37.2605, 34.7741,
        36.3042, 34.3344, 38.5401]
      - [35.3418, 37.6066, 35.4411, 34.2488, 35.1671, 35.408, 33.8079, 35.481, 35.954, 36.9064, 35.0643, 35.4258, 36.2433,
        39.7072, 38.285, 34.8431]
      - [34.7864, 35.8563, 34.4388, 37.8921, 33.9655, 37.24, 36.7736, 32.8373, 35.7168, 33.5154, 36.9645, 39.5112, 34.7203,
        35.5825, 35.9232, 33.5526]
      - [31.9293, 36.2577, 33.9873, 36.3905, 33.8621, 34.954, 35.304, 36.9662, 33.8589, 36.9328, 35.3596, 35.3968, 34.8726,
        35.7368, 35.2561, 36.3705]
      - [37.7533, 38.175, 36.4978, 35.0501, 34.8869, 37.6109, 35.4386, 35.5928, 35.681, 33.9986, 34.7773, 36.0556, 35.3207,
        34.2222, 37.3992, 34.8708]
      - [35.1215, 35.7617, 33.618, 33.43, 38.399, 34.8048, 35.6576, 36.3574, 34.4214, 36.766, 34.543, 35.9319, 34.2682, 36.0927,
        34.8523, 37.4123]
      - [35.9693, 35.0226, 34.3258, 36.615, 35.3113, 33.1668, 33.6833, 36.1617, 34.9002, 32.7953, 35.1356, 39.9384, 39.1064,
        35.6676, 36.7326, 34.9844]
      - [37.6142, 36.8038, 35.5092, 37.9616, 37.5174, 34.5235, 33.1688, 34.1472, 35.2319, 35.046, 35.5324, 36.1938, 34.5516,
        35.0305, 33.3617, 35.165]
      - [32.1268, 33.7812, 33.976, 33.9353, 35.8794, 37.2495, 35.542, 36.6756, 35.0022, 33.7394, 33.5835, 34.1055, 35.4355,
        34.2014, 34.7346, 35.0091]
      - [35.5931, 36.8148, 34.679, 32.7698, 36.3155, 37.6125, 33.711, 34.7838, 37.5741, 36.8593, 36.8085, 37.0384, 36.786,
        38.8245, 34.1323, 35.9296]
      - [34.9991, 33.2998, 35.2827, 37.5628, 34.2163, 38.3416, 33.8504, 33.1955, 35.9357, 34.9628, 35.387, 34.6366, 36.3566,
        36.4575, 36.3435, 34.8768]
      - [33.8214, 36.3823, 35.887, 35.8128, 36.3211, 33.8732, 35.4279, 34.707, 36.7819, 34.1576, 37.602, 35.3524, 36.4697,
        36.2515, 35.5728, 36.6837]
      - [46.9091, 34.94, 34.5567, 35.3996, 35.7345, 35.2779, 39.8244, 33.6628, 34.0995, 34.8821, 36.2749, 37.4529, 34.0873,
        32.6282, 34.5373, 35.5035]
      - [35.1238, 34.5892, 34.5086, 35.8916, 41.7672, 36.5814, 37.8015, 33.8862, 33.963, 35.4282, 37.0416, 37.2306, 34.2379,
        34.8522, 41.5466, 36.1981]
      - [35.6622, 36.5312, 33.1676, 37.3204, 33.6538, 35.8711, 36.6268, 37.3644, 36.2829, 33.7204, 35.7493, 35.274, 34.1936,
        35.0411, 35.4181, 34.0783]
      stride-s128:
      - [51.1624, 47.5087, 49.9143, 49.9412, 54.4723, 51.6785, 51.0051, 47.2882, 47.645, 48.6216, 49.9722, 52.1871, 51.3841,
        53.8145, 49.7386, 47.7395]
      - [47.112, 51.345, 51.0233, 45.8631, 47.8973, 49.7501, 50.5001, 48.7921, 55.8169, 51.6631, 49.8186, 45.967, 51.6035,
        47.7493, 49.7647, 48.15]
      - [47.8624, 50.3544, 47.5939, 51.6072, 50.4021, 49.3071, 49.1961, 46.8492, 50.5676, 45.5158, 52.1741, 49.8078, 48.3776,
        52.5743, 49.4315, 52.7506]
      - [51.7227, 49.1504, 49.7808, 46.6259, 52.1785, 46.9239, 51.4792, 52.6399, 47.245, 49.8382, 49.6936, 49.3089, 53.7688,
        50.2713, 52.1202, 47.7758]
      - [49.5976, 49.6386, 53.5799, 53.1256, 49.286, 51.0206, 50.891, 48.9018, 49.0759, 48.7489, 51.1101, 55.2569, 47.8117,
        50.74, 47.6828, 48.4437]
      - [50.4963, 49.5606, 46.3461, 47.9544, 49.2666, 52.9011, 53.6587, 49.3818, 53.7086, 50.5532, 50.2669, 46.0322, 50.9586,
        49.9533, 65.5013, 50.7747]
      - [46.8475, 48.4803, 48.335, 50.9402, 49.6939, 52.9557, 51.6979, 51.0266, 48.8108, 48.215, 48.2509, 48.6379, 44.0529,
        48.8636, 45.0391, 51.0761]
      - [46.248, 47.5075, 49.0419, 48.6347, 50.9047, 47.6803, 49.9363, 48.4396, 49.5956, 52.6541, 48.1167, 51.3173, 52.642,
        49.8431, 49.8394, 49.2673]
      - [49.2216, 44.0781, 50.1814, 47.2463, 50.4912, 48.4587, 51.9754, 48.7942, 53.7688, 48.6717, 55.9266, 47.1099, 48.3146,
        51.0268, 52.6168, 45.6266]
      - [47.5302, 52.3815, 53.3615, 48.7325, 48.7314, 47.7511, 56.5584, 51.1372, 46.4388, 46.4532, 48.4184, 53.863, 50.7397,
        51.1673, 47.1849, 54.4347]
      - [50.4036, 49.9775, 48.6615, 48.135, 50.2105, 48.4031, 48.0071, 49.8794, 51.8393, 52.0333, 46.4861, 51.5943, 52.5516,
        51.9017, 52.342, 49.6506]
      - [49.2228, 50.6148, 49.474, 49.3697, 48.6472, 51.9935, 51.9114, 47.0857, 53.0114, 47.5407, 51.6185, 52.845, 48.6429,
        50.2635, 49.0301, 47.608]
      - [46.1993, 50.1947, 48.6566, 51.5878, 48.3818, 48.7712, 50.5559, 50.1328, 48.0158, 51.1571, 46.5993, 49.0381, 49.5779,
        49.9108, 50.9406, 52.6489]
      - [55.1386, 55.0925, 50.3694, 50.1541, 48.6156, 50.3192, 48.4604, 51.0676, 50.4683, 47.3108, 49.236, 50.2779, 49.545,
        46.862, 51.9431, 48.8577]
      - [48.3925, 49.154, 46.3507, 47.7899, 53.8731, 49.8624, 51.0985, 51.861, 48.0679, 53.211, 49.4392, 50.2668, 47.5029,
        52.0644, 48.5576, 51.8239]
      - [50.9236, 48.5558, 48.0069, 51.1509, 50.4287, 46.6305, 45.1441, 51.1584, 49.6623, 47.0823, 48.12, 59.4797, 55.5685,
        51.0558, 52.784, 49.8003]
      - [52.1121, 52.6377, 48.6265, 57.049, 53.4344, 47.7635, 46.9343, 47.6034, 48.9633, 50.3083, 50.2141, 48.8936, 46.7963,
        48.0531, 47.7995, 48.0688]
      - [44.8469, 47.5079, 48.2168, 47.6837, 48.3499, 52.2799, 48.7167, 50.173, 48.3667, 46.9089, 47.1804, 48.4669, 52.6786,
        48.2302, 48.4681, 49.0159]
      - [48.4643, 51.1693, 48.1856, 46.0507, 52.183, 52.0533, 46.7874, 49.0322, 54.4526, 52.4816, 52.4372, 53.5212, 50.2232,
        53.5974, 48.5539, 49.26]
      - [48.6521, 46.8482, 51.3354, 50.4795, 48.821, 54.0721, 46.4845, 47.525, 50.903, 47.8267, 51.1112, 48.5458, 51.5805,
        52.2997, 47.6124, 47.9385]
      - [47.6104, 50.8699, 51.7995, 51.2551, 49.8704, 47.248, 50.6853, 49.0597, 50.4065, 47.8661, 52.8373, 49.4501, 49.2407,
        51.3089, 50.5634, 52.4669]
      - [65.9249, 49.2913, 48.1716, 49.6872, 48.0925, 50.2314, 56.504, 48.0836, 48.1547, 49.3603, 49.9715, 51.662, 48.7777,
        48.6733, 46.4525, 48.2221]
      - [50.3798, 48.9454, 49.4247, 49.1892, 62.1566, 50.8028, 51.8697, 48.7938, 48.6438, 47.7397, 51.9316, 51.5543, 48.0808,
        47.6886, 61.9421, 50.8582]
      - [49.2601, 51.1511, 47.2472, 51.9914, 47.7417, 49.3424, 52.2996, 52.2226, 50.9509, 46.3582, 49.7122, 48.3688, 46.727,
        47.485, 51.292, 48.8018]
      stride-s256:
      - [63.7259, 58.3869, 64.2285, 63.9714, 67.6049, 62.0728, 62.4312, 59.99, 59.7757, 61.5789, 60.9117, 65.2543, 63.8258,
        65.4716, 62.5026, 60.8573]
      - [58.7363, 64.1159, 66.1488, 59.2891, 57.5333, 61.7297, 62.0751, 59.7825, 70.3867, 66.0003, 63.4788, 58.1192, 63.8908,
        58.9713, 60.3831, 60.2063]
      - [59.5915, 60.713, 61.1406, 62.9415, 62.052, 62.4296, 63.7269, 58.0074, 62.3252, 57.247, 63.3221, 62.3928, 61.6824,
        64.1506, 59.2818, 67.8574]
      - [65.0984, 59.9701, 61.8972, 57.5358, 61.1978, 59.6188, 65.3066, 60.756, 60.9078, 62.0617, 60.5545, 61.2098, 64.4207,
        61.9323, 65.6385, 58.68]
      - [62.6685, 63.8862, 66.5903, 67.5849, 60.8869, 63.5688, 63.7198, 61.4334, 60.5835, 62.2632, 62.8656, 66.357, 58.4232,
        61.4875, 60.0712, 57.0596]
      - [61.4984, 59.7539, 57.3322, 59.8675, 61.6898, 65.228, 67.5787, 62.6301, 65.4798, 62.5872, 61.5031, 57.6922, 63.519,
        62.0718, 59.8548, 64.4514]
      - [61.7294, 61.9256, 61.3018, 63.7762, 62.825, 65.8271, 63.9965, 65.3493, 60.3509, 59.6407, 57.964, 61.0995, 54.7219,
        63.8637, 56.2972, 63.1274]
      - [58.3311, 60.836, 61.1445, 62.3148, 64.2904, 59.4752, 63.6235, 59.7565, 63.3397, 65.5732, 60.7931, 64.4684, 66.7721,
        63.3203, 62.6863, 60.5515]
      - [61.9693, 57.3195, 61.5346, 58.7625, 63.0562, 62.1924, 59.7736, 60.9834, 64.9049, 60.082, 68.6911, 58.0904, 61.9397,
        63.3864, 63.9258, 57.7393]
      - [59.576, 65.9292, 66.6808, 61.1126, 60.2085, 59.9711, 72.7855, 65.7126, 58.0356, 60.3425, 60.609, 68.3208, 64.4787,
        62.9603, 57.3651, 68.6798]
      - [64.5158, 65.7004, 59.2358, 61.8759, 63.8241, 60.3696, 62.0291, 63.4887, 64.8404, 66.3514, 59.2495, 64.004, 67.6928,
        64.7681, 64.9378, 63.9743]
      - [62.8759, 65.2187, 62.144, 61.1884, 60.6572, 64.8995, 62.6536, 57.4642, 66.3808, 59.1643, 66.5426, 64.6165, 62.0964,
        63.2386, 63.2974, 56.1125]
      - [58.772, 64.0845, 60.3058, 63.8575, 59.6217, 59.7584, 63.7414, 61.4083, 62.3859, 64.093, 58.2774, 63.4199, 62.8185,
        62.2023, 63.4556, 66.3777]
      - [68.5872, 69.943, 63.2511, 61.29, 60.9009, 61.3295, 62.1272, 63.988, 63.6102, 60.2186, 61.5516, 62.0178, 64.1835,
        59.4243, 64.2826, 59.5432]
      - [59.0683, 63.122, 58.0374, 62.1027, 66.1681, 62.0941, 63.8052, 66.9676, 60.5211, 65.6351, 62.6229, 62.4856, 59.9062,
        66.1357, 60.4243, 66.4601]
      - [64.6331, 60.2548, 61.5824, 62.6455, 58.6483, 57.0343, 55.0238, 64.8368, 61.7338, 58.2537, 58.9128, 77.3131, 68.6523,
        64.0893, 66.6929, 63.6381]
      - [65.9134, 65.3519, 56.3959, 64.9604, 65.4827, 59.4103, 58.6602, 59.9359, 60.5321, 62.6768, 61.0947, 61.7886, 57.9834,
        59.8845, 59.296, 60.4078]
      - [57.4975, 60.096, 62.3284, 60.6999, 61.7058, 66.6379, 59.0527, 63.3858, 60.7702, 59.343, 60.8562, 61.8008, 61.1295,
        61.9387, 59.6573, 62.2719]
      - [59.194, 65.5473, 60.2534, 58.2794, 66.9347, 66.1135, 58.3057, 61.0811, 66.3995, 65.3377, 66.6069, 64.4002, 65.1636,
        67.2431, 60.5788, 60.8511]
      - [60.718, 58.9613, 63.2352, 63.8176, 60.1489, 66.2997, 56.822, 59.6827, 64.912, 58.694, 64.3551, 61.5591, 61.5, 64.2241,
        61.5347, 60.9612]
      - [60.7391, 62.465, 65.4631, 64.3116, 61.9284, 59.0868, 63.8193, 62.243, 64.3006, 60.8724, 66.3606, 62.8029, 62.4008,
        63.048, 64.7862, 65.8525]
      - [85.1888, 63.1073, 58.6256, 61.4792, 61.7352, 61.3284, 69.0248, 62.3003, 59.981, 60.5083, 62.6923, 66.2416, 61.2177,
        61.8968, 58.9555, 59.2579]
      - [63.2133, 61.2307, 60.1884, 62.6249, 79.8685, 62.8526, 66.1785, 59.3624, 60.1697, 58.5203, 65.5499, 63.3979, 59.4925,
        60.0346, 79.6616, 64.1893]
      - [62.13, 62.3273, 59.1866, 62.8147, 59.6291, 62.338, 63.262, 65.7539, 59.3408, 57.8452, 60.8339, 61.5263, 56.5207,
        60.1117, 65.0141, 62.4202]
      qprobe_topk-s18:
      - [4.16146, 4.24185, 4.67549, 4.49819, 4.59043, 4.20873, 4.52209, 4.40215, 4.50609, 4.22612, 4.6269, 4.49717, 4.30715,
        4.23349, 4.0045, 4.2377]
      - [4.20727, 4.12345, 4.55471, 4.21736, 4.20971, 4.15713, 4.67144, 4.78206, 4.0695, 4.3651, 4.47633, 4.05221, 4.41511,
        3.70831, 4.5995, 4.25379]
      - [4.29852, 4.09712, 4.28835, 4.77863, 4.46686, 4.02898, 4.04573, 4.6388, 4.85704, 3.74092, 4.49209, 4.46267, 4.12324,
        4.45589, 4.23473, 4.56212]
      - [4.50881, 4.27142, 4.37371, 4.3749, 4.41763, 4.26402, 4.18168, 4.08104, 4.66999, 4.84107, 4.39082, 4.41923, 4.54686,
        4.06853, 4.46287, 4.17242]
      - [4.82288, 4.4275, 4.14329, 4.16145, 4.02105, 4.4938, 4.35535, 4.45789, 4.26919, 3.79497, 4.22444, 3.84254, 4.62282,
        4.0519, 4.52348, 4.0069]
      - [4.63277, 4.25883, 4.05884, 4.40443, 4.25128, 4.50844, 4.11428, 3.98973, 4.68022, 4.34872, 4.10024, 4.5336, 4.66737,
        4.3884, 4.24931, 4.12045]
      - [4.24492, 4.89964, 4.56762, 4.85064, 4.5051, 4.48779, 4.84822, 4.45194, 4.64287, 4.35974, 4.47237, 4.6681, 4.36614,
        4.11716, 3.54961, 4.37074]
      - [4.85992, 4.10883, 4.78404, 4.87815, 4.25506, 4.57925, 4.09152, 4.72968, 4.62212, 4.4053, 4.32384, 4.28883, 4.57339,
        4.61926, 4.88899, 4.57181]
      - [4.17421, 4.07832, 4.80311, 4.51591, 4.68939, 4.43829, 4.5692, 3.94052, 4.58548, 3.94537, 4.52611, 4.38046, 4.13894,
        4.19381, 4.58538, 3.99059]
      - [4.53971, 4.52978, 4.6236, 4.27064, 4.14551, 4.33156, 4.40238, 4.05968, 4.90587, 4.39965, 4.19134, 4.60876, 3.97664,
        3.90411, 3.99552, 4.60342]
      - [4.65404, 4.25884, 4.11556, 4.52015, 4.45409, 4.58358, 4.02993, 4.16985, 4.86026, 4.51616, 4.23977, 4.27159, 4.20724,
        4.17785, 4.05049, 4.38765]
      - [4.26477, 4.9921, 3.97075, 4.27801, 4.52733, 4.47412, 4.35246, 4.68369, 4.14823, 4.22787, 4.88779, 4.20184, 4.02862,
        4.30258, 4.57533, 3.55843]
      - [4.56822, 4.04937, 4.44101, 5.02037, 4.1438, 4.29147, 3.94689, 4.29696, 4.57498, 4.6913, 4.17067, 4.12333, 3.96582,
        4.45413, 4.54574, 4.41391]
      - [4.28082, 4.56661, 4.24053, 4.1446, 4.34277, 4.24381, 4.537, 3.72594, 4.18427, 4.3338, 4.17706, 4.46044, 4.50155,
        4.16446, 4.35253, 4.02946]
      - [4.2443, 4.22884, 4.60575, 4.84345, 4.27703, 4.07326, 4.2469, 4.32357, 3.92667, 4.81613, 4.21223, 4.61181, 4.77683,
        4.48505, 4.13677, 4.59132]
      - [4.14284, 4.23289, 4.26414, 4.5273, 4.34065, 4.21805, 4.03867, 4.24416, 4.52332, 4.03248, 4.77414, 3.9803, 4.56364,
        4.45178, 4.62402, 4.09544]
      - [4.6642, 3.95935, 3.9221, 4.69315, 4.67766, 4.35157, 4.79913, 4.46774, 4.33673, 4.49145, 4.42558, 4.61813, 4.01175,
        4.36872, 4.18457, 4.45417]
      - [4.28054, 4.01016, 4.13172, 3.65603, 4.39244, 4.23464, 4.39203, 4.36066, 4.38157, 4.31909, 4.39213, 4.21594, 4.58268,
        4.36406, 4.74686, 4.48673]
      - [4.25238, 4.16192, 4.17085, 4.33909, 4.1924, 3.95436, 4.41637, 4.37507, 4.47703, 4.64325, 4.44792, 4.21665, 4.51329,
        3.96363, 4.46953, 4.00986]
      - [4.54201, 3.71381, 4.4552, 4.24789, 4.50035, 4.54213, 4.21513, 4.26154, 4.84685, 3.94446, 3.76385, 4.23789, 4.98305,
        4.24519, 4.4275, 4.46066]
      - [4.30152, 3.89921, 4.40203, 4.39574, 4.32265, 4.29561, 4.39306, 4.58836, 4.401, 4.00824, 4.81011, 4.45664, 4.41336,
        3.85154, 4.36634, 4.53486]
      - [4.34244, 4.99846, 4.08803, 3.3619, 3.97311, 4.86392, 4.35218, 3.98214, 4.32408, 4.32127, 5.093, 4.61319, 4.21368,
        3.84369, 4.5119, 4.68469]
      - [4.62577, 4.60756, 3.73101, 4.55153, 4.54817, 4.63202, 4.16737, 4.14299, 4.55665, 4.18157, 4.86707, 4.28658, 4.68942,
        4.05063, 4.38879, 5.08364]
      - [4.33072, 4.33906, 4.429, 4.24738, 4.79299, 3.92384, 4.21503, 4.39776, 4.51142, 3.80346, 3.60166, 4.08931, 4.67174,
        4.60569, 4.21591, 4.72832]
      qprobe_topk-s36:
      - [9.52084, 9.51772, 10.3725, 10.0795, 10.1424, 9.70988, 10.2177, 9.83786, 10.0492, 9.51492, 10.356, 10.186, 9.99729,
        9.85681, 9.20993, 9.91692]
      - [9.63173, 9.48865, 10.3058, 9.82874, 9.6233, 9.52863, 10.8547, 10.8506, 9.14246, 9.87414, 10.0015, 9.02202, 10.0909,
        8.66764, 10.5886, 9.54281]
      - [9.87357, 9.67087, 9.74104, 10.7903, 10.0452, 9.29079, 9.26726, 10.5057, 10.9065, 8.70635, 10.1076, 10.1464, 9.38482,
        10.088, 9.89335, 10.4613]
      - [10.1375, 9.88544, 10.0722, 9.98513, 10.2661, 9.71133, 9.44971, 9.4058, 10.3475, 10.7221, 9.93653, 9.99557, 10.3545,
        9.34643, 10.0239, 9.8239]
      - [10.5502, 9.99456, 9.16081, 9.60564, 9.35301, 10.3368, 9.90953, 9.95429, 9.54819, 8.62956, 9.54018, 8.97256, 10.2015,
        9.22799, 10.1113, 9.28993]
      - [10.4963, 9.87873, 9.38292, 10.2511, 9.61336, 10.1559, 9.72217, 9.28858, 10.6112, 10.0978, 9.4807, 10.2254, 10.4973,
        9.98437, 9.66599, 9.39974]
      - [9.84806, 10.5697, 10.603, 11.1543, 10.3336, 10.0923, 10.8232, 10.1794, 10.6619, 9.7927, 10.011, 10.4887, 10.1241,
        9.4892, 8.23655, 10.1909]
      - [11.0184, 9.67946, 10.6185, 10.9266, 9.62356, 10.5102, 9.52712, 10.5084, 10.3628, 10.2878, 9.63681, 9.5358, 10.405,
        10.5508, 11.0995, 10.2591]
      - [9.47373, 9.17503, 10.8568, 10.1464, 10.5704, 9.96022, 10.3106, 9.15112, 10.1327, 9.04285, 10.2395, 9.76339, 9.38046,
        9.74597, 10.2051, 9.04127]
      - [10.3482, 10.1723, 10.5739, 9.89976, 9.48218, 9.87358, 10.2574, 9.15378, 11.1081, 9.85705, 9.59136, 10.4391, 9.08766,
        9.29146, 9.20051, 10.59]
      - [10.106, 10.113, 9.35601, 10.2015, 10.2615, 10.1306, 9.39739, 9.51162, 10.9478, 10.1944, 9.43904, 9.84713, 9.55135,
        9.50814, 9.27517, 9.99285]
      - [9.46223, 11.3752, 9.00611, 9.78091, 10.059, 9.84866, 10.1437, 10.2392, 9.76894, 9.61985, 10.8189, 9.58311, 9.22054,
        9.9096, 10.4223, 8.38702]
      - [10.3757, 9.15636, 9.93798, 11.24, 9.5828, 9.45029, 9.1634, 9.67239, 10.4072, 10.7019, 9.52703, 9.09804, 8.97096,
        10.0759, 10.3613, 9.9027]
      - [9.53828, 10.3583, 9.27741, 9.25889, 9.57761, 9.65519, 10.3822, 8.68133, 9.80344, 9.76116, 9.63496, 10.1826, 9.8858,
        9.36026, 9.82102, 9.19061]
      - [9.77908, 9.51842, 10.2313, 11.2494, 9.72955, 9.21468, 9.50834, 10.0136, 8.9775, 11.0058, 9.70128, 10.5129, 10.638,
        10.1854, 9.31556, 10.2978]
      - [9.61245, 9.52619, 9.74378, 10.2238, 9.79957, 9.41332, 9.38539, 9.97935, 10.1719, 9.04635, 10.6975, 9.35779, 10.6064,
        9.85699, 10.5777, 9.57914]
      - [10.705, 9.16449, 9.03036, 10.5405, 10.782, 9.46977, 10.8508, 10.2637, 9.85761, 10.2773, 10.0283, 10.4175, 9.15345,
        9.92184, 9.39852, 9.87757]
      - [9.89208, 9.29039, 9.57924, 8.40929, 9.82067, 9.71503, 9.93224, 9.67209, 10.1942, 9.65837, 9.97671, 9.68055, 10.6041,
        10.2522, 10.548, 10.2147]
      - [9.74914, 9.7215, 9.51512, 9.79774, 9.71204, 8.92862, 10.1232, 9.94859, 10.1455, 10.4289, 10.0724, 9.51534, 10.1727,
        8.97512, 10.2697, 9.32774]
      - [10.1826, 8.24635, 9.96239, 9.70401, 10.0953, 10.3273, 9.67754, 9.59865, 10.8812, 9.13913, 8.85641, 9.60533, 11.1545,
        9.65779, 10.0308, 10.1962]
      - [9.76402, 9.02442, 10.0678, 10.0772, 9.96577, 9.96635, 10.1548, 10.2311, 10.0681, 9.0228, 10.9505, 9.99942, 10.1747,
        9.07156, 10.2576, 10.1431]
      - [9.82929, 10.9385, 9.46776, 7.73657, 8.94731, 11.1032, 9.81667, 9.10437, 9.85096, 9.92989, 11.4169, 10.6896, 9.68865,
        8.75645, 10.1055, 10.6403]
      - [10.5491, 10.3613, 8.50755, 10.2008, 10.1127, 10.6303, 9.60769, 9.41741, 10.2756, 9.22795, 10.8324, 9.58102, 10.3172,
        9.28844, 9.90366, 11.3932]
      - [9.70226, 9.88325, 10.0995, 9.43766, 10.8055, 9.05115, 9.61882, 9.8079, 9.85454, 8.78975, 8.31022, 9.23624, 10.5652,
        10.4759, 9.54779, 10.5216]
      qprobe_topk-s72:
      - [19.4937, 20.135, 21.1593, 20.3889, 21.2605, 19.9733, 20.9875, 19.9891, 21.0014, 20.0772, 20.7293, 21.1552, 20.727,
        19.8509, 19.3965, 20.9415]
      - [20.6107, 19.7773, 21.5005, 20.3682, 20.1728, 20.0442, 22.6854, 22.3939, 19.1995, 20.703, 20.3367, 18.8806, 21.0558,
        18.2916, 21.3039, 19.5584]
      - [20.7444, 19.6574, 20.5833, 22.5232, 20.799, 19.63, 19.2168, 22.0501, 22.5118, 18.1652, 20.9149, 20.8812, 19.2519,
        20.608, 20.2426, 22.3704]
      - [20.7659, 20.4075, 20.9131, 20.2502, 21.1919, 19.7426, 19.8772, 19.2679, 21.5037, 22.063, 20.6321, 20.7887, 21.2548,
        19.7705, 20.3979, 20.5681]
      - [22.0376, 20.3732, 18.9465, 20.532, 19.6726, 21.2762, 20.9611, 20.5103, 19.8715, 17.7775, 20.054, 18.5796, 20.8581,
        19.1676, 20.7785, 19.3991]
      - [21.6183, 20.5329, 19.449, 21.0456, 19.9338, 20.7433, 20.1216, 19.6022, 21.2413, 20.9163, 19.1571, 21.0353, 22.1149,
        20.2608, 19.7588, 19.4406]
      - [20.4604, 22.0496, 21.3108, 22.6426, 20.7661, 20.9616, 22.184, 20.8435, 22.0607, 20.0371, 20.5846, 20.7688, 20.3583,
        19.4558, 17.6196, 20.9139]
      - [22.4098, 19.9651, 22.3477, 22.3487, 20.3358, 20.9063, 19.7187, 21.5155, 21.2466, 21.7384, 20.4052, 19.9818, 21.1126,
        21.1524, 22.965, 21.2876]
      - [19.5784, 19.3575, 21.6164, 20.7536, 21.2308, 20.9648, 21.3034, 18.644, 21.3726, 18.5985, 20.8086, 20.2896, 19.217,
        20.5148, 21.4475, 18.9024]
      - [20.8813, 21.2123, 21.9425, 20.6529, 19.7365, 20.4027, 20.8335, 18.9738, 22.7021, 19.9298, 19.3596, 21.0062, 18.4047,
        19.0355, 19.1561, 21.6824]
      - [20.3454, 20.8276, 19.5833, 20.603, 21.0044, 20.6823, 19.2743, 19.5096, 22.2167, 21.1146, 19.084, 20.0978, 19.5017,
        19.624, 19.3741, 20.4948]
      - [19.8521, 23.0156, 18.8883, 20.3397, 20.598, 20.1914, 20.8042, 20.779, 19.7195, 20.2854, 22.017, 19.6543, 19.8399,
        21.1634, 21.335, 17.5678]
      - [21.8265, 19.3593, 20.6802, 23.0943, 20.026, 19.7206, 18.8554, 20.1489, 21.0053, 22.1836, 19.8344, 18.6563, 18.7829,
        20.9747, 20.9763, 20.5141]
      - [19.0821, 21.8405, 18.987, 19.8174, 19.9541, 20.0055, 21.585, 18.3621, 20.8671, 20.0641, 20.0104, 20.9921, 20.7026,
        19.674, 20.0021, 19.601]
      - [19.9484, 20.0553, 20.8163, 22.6968, 20.2834, 19.6303, 20.373, 20.8635, 18.7512, 22.8536, 19.9314, 21.306, 21.8002,
        21.6056, 19.4379, 21.7475]
      - [19.908, 20.2156, 20.0161, 21.2624, 19.6183, 19.5289, 19.8932, 20.2818, 20.7909, 18.7749, 21.7544, 19.4526, 21.3058,
        20.7546, 22.2853, 19.7798]
      - [22.1278, 19.2395, 18.3646, 21.4517, 21.8223, 19.5443, 21.9754, 20.6215, 20.142, 21.998, 20.7493, 21.1175, 19.7946,
        20.4505, 19.3997, 20.1448]
      - [20.2755, 19.5555, 19.8964, 17.5983, 20.2932, 19.6631, 21.0315, 20.4636, 21.2963, 19.7302, 20.7119, 19.7358, 21.3247,
        21.2142, 21.7131, 20.8507]
      - [20.5436, 20.0642, 20.3335, 20.4317, 20.5386, 19.0195, 21.6958, 20.6276, 20.9586, 21.081, 20.6012, 19.9239, 20.7192,
        19.1868, 20.8593, 19.5247]
      - [20.7743, 17.4093, 21.0168, 19.7328, 20.9814, 21.4328, 20.1724, 19.8813, 22.4223, 18.9544, 18.4998, 19.7586, 22.6537,
        20.0353, 20.6694, 20.8884]
      - [20.6195, 18.6257, 20.5949, 20.9085, 20.4114, 20.5794, 20.6818, 21.0684, 20.9804, 18.7256, 22.4654, 20.3897, 20.8918,
        18.3045, 21.0676, 20.6194]
      - [20.1095, 22.4844, 19.2509, 16.3149, 19.171, 22.119, 20.4041, 19.076, 20.2296, 20.6847, 22.9269, 21.7618, 20.4199,
        18.0734, 20.7436, 22.5601]
      - [21.7009, 21.0879, 18.2285, 21.4154, 20.7655, 22.1708, 20.0781, 19.6354, 20.6403, 19.0137, 21.7724, 19.7425, 21.2905,
        19.1999, 20.5066, 22.8066]
      - [20.5518, 20.4746, 20.6905, 19.6158, 21.4754, 18.7744, 19.5458, 20.7133, 21.3624, 18.4561, 17.4256, 19.0426, 21.06,
        21.2646, 19.6197, 21.5507]
      qprobe_topk-s144:
      - [37.5145, 37.9719, 39.4937, 37.1927, 39.8719, 37.1804, 40.094, 39.0911, 39.4735, 39.2621, 39.9078, 41.414, 39.4357,
        38.4067, 36.6767, 39.6107]
      - [39.3776, 38.7616, 41.3768, 38.0391, 37.8379, 38.864, 40.7065, 42.2809, 37.3067, 38.2617, 38.4317, 36.632, 40.0247,
        36.1985, 39.9896, 37.8992]
      - [39.3059, 38.1061, 39.1386, 41.0893, 39.0744, 37.5752, 36.005, 41.5804, 42.0044, 35.0809, 39.4091, 39.1504, 36.9633,
        39.1816, 38.7547, 42.4127]
      - [39.3545, 38.4551, 39.7519, 37.5956, 39.7992, 37.8403, 38.1996, 36.531, 40.6731, 41.3544, 39.1967, 40.3602, 39.4872,
        38.2884, 39.8056, 39.3071]
      - [41.6067, 38.5219, 35.7452, 38.6016, 37.8591, 40.8983, 39.61, 39.2216, 38.0938, 34.2834, 38.7396, 36.7431, 39.6639,
        36.5706, 39.8668, 36.1076]
      - [40.6773, 39.8174, 37.358, 40.0453, 37.8089, 39.5768, 38.0531, 36.9314, 40.0589, 38.9379, 36.9148, 40.089, 41.6985,
        37.8217, 37.8826, 37.2932]
      - [38.3918, 41.3494, 40.2912, 41.7371, 39.2953, 39.4676, 42.489, 38.5472, 40.1923, 37.2943, 38.79, 39.3114, 39.2703,
        37.7305, 33.71, 40.5649]
      - [42.9738, 37.348, 41.6865, 43.1979, 38.7581, 39.6923, 38.0345, 40.7539, 40.0412, 40.9384, 37.8222, 38.0179, 40.2161,
        40.4747, 41.0118, 39.0727]
      - [36.9625, 36.8015, 40.4074, 39.4963, 39.958, 39.4556, 40.1069, 35.7108, 41.8509, 34.8919, 40.0771, 39.6492, 36.8825,
        38.924, 39.9107, 37.0407]
      - [39.6575, 40.1944, 41.5412, 38.8973, 38.0484, 39.0149, 40.3502, 37.0478, 41.9082, 37.9366, 37.4681, 40.2807, 36.5411,
        36.9982, 36.6426, 41.0891]
      - [40.2553, 38.7505, 37.4602, 39.2814, 39.9985, 39.3378, 36.789, 36.8333, 41.8842, 41.1001, 37.2567, 38.2292, 37.7991,
        36.8939, 36.7622, 38.7662]
      - [36.8931, 42.0912, 35.6872, 38.3756, 39.5102, 39.2624, 39.0195, 39.1932, 36.8733, 39.7061, 42.2292, 39.184, 38.0092,
        40.7054, 41.2182, 34.0946]
      - [41.0921, 35.7999, 39.1058, 42.403, 37.3744, 37.3654, 35.9698, 38.4067, 39.499, 41.328, 37.2681, 36.4913, 35.8621,
        40.1969, 40.219, 39.298]
      - [36.1062, 40.9601, 37.6052, 37.4249, 37.9253, 38.1822, 40.4972, 35.3011, 39.02, 38.0513, 38.0254, 40.7492, 39.6497,
        37.1988, 38.3709, 37.8245]
      - [38.7849, 38.3393, 39.4482, 42.0085, 38.7103, 37.4479, 37.9025, 40.1825, 36.4453, 41.8215, 38.0886, 39.5204, 40.7783,
        41.5554, 36.7162, 40.6206]
      - [38.6821, 39.0092, 37.3797, 40.3105, 37.9936, 37.5661, 38.5347, 39.101, 38.9882, 35.7226, 41.7309, 36.1127, 40.3685,
        39.9194, 42.7365, 38.0246]
      - [42.5469, 35.6545, 35.7784, 41.8055, 40.8329, 36.7364, 40.7014, 38.9833, 38.0559, 40.8436, 39.5673, 39.2772, 37.9597,
        38.7096, 37.5809, 37.2869]
      - [37.9434, 37.0028, 37.5991, 33.8666, 38.8321, 38.4791, 40.2274, 38.3095, 40.6247, 38.128, 39.5077, 38.23, 40.8453,
        39.0353, 40.9765, 39.4638]
      - [38.6892, 37.8482, 37.8766, 39.1789, 39.1369, 37.1071, 42.0409, 39.2532, 39.8557, 40.5224, 39.0062, 37.9141, 39.1837,
        37.0571, 40.3128, 37.5207]
      - [38.9044, 34.5691, 39.5103, 37.7219, 39.5572, 41.3447, 38.2539, 38.2717, 41.7165, 37.2211, 35.3421, 36.925, 43.4303,
        38.7018, 38.7399, 38.6665]
      - [38.5537, 35.7079, 39.6692, 41.1387, 38.9158, 38.8409, 40.2868, 40.485, 40.6242, 36.5057, 42.9606, 38.5498, 38.823,
        35.4056, 40.0498, 38.6988]
      - [39.46, 42.4517, 36.9779, 31.3553, 36.9318, 41.1744, 38.2867, 36.5932, 39.2745, 39.7535, 43.0361, 39.964, 38.8055,
        34.5803, 39.0878, 42.3781]
      - [42.2989, 40.1226, 34.5371, 39.6087, 39.9814, 42.0146, 37.6885, 37.7763, 38.8913, 36.8178, 40.6449, 38.2661, 40.7555,
        37.1172, 38.7985, 43.1535]
      - [39.5401, 39.0188, 40.1656, 37.159, 40.2091, 36.6143, 37.5136, 39.3637, 41.8093, 35.4852, 34.2245, 37.5166, 39.8809,
        40.2484, 37.4765, 40.6884]
      qprobe_topk-s288:
      - [67.6518, 66.6742, 67.9434, 65.8623, 69.1447, 64.73, 69.5269, 68.9262, 67.9951, 69.4014, 68.4475, 71.9246, 70.546,
        67.444, 65.4421, 68.1077]
      - [68.9729, 68.2259, 71.13, 66.9852, 66.2916, 67.9068, 71.5824, 71.0475, 67.8001, 67.9016, 67.7326, 64.3511, 68.5884,
        63.9413, 69.2186, 65.2246]
      - [70.2524, 67.0318, 68.4786, 70.4174, 68.6606, 64.151, 62.446, 70.988, 74.2191, 62.0976, 68.3437, 69.0124, 65.9326,
        70.1307, 67.8553, 73.2551]
      - [67.9203, 67.1093, 69.1943, 66.5756, 70.1556, 65.3506, 66.4804, 65.0522, 70.2999, 70.8009, 69.5454, 69.7733, 69.0975,
        68.5508, 70.4194, 70.3328]
      - [72.6691, 68.7158, 64.3044, 68.3748, 67.7726, 73.3146, 68.2109, 68.5523, 68.96, 60.1263, 69.0548, 67.5614, 67.9547,
        64.5298, 67.4985, 65.2705]
      - [72.833, 69.3739, 65.5924, 70.5039, 67.2802, 69.5463, 66.0659, 64.3706, 69.9831, 67.8736, 65.405, 69.3594, 71.7421,
        65.7393, 66.8085, 65.9146]
      - [68.6566, 71.3506, 68.1532, 72.3418, 67.7641, 67.5229, 74.2171, 67.8946, 67.875, 65.6057, 68.674, 68.4941, 67.6438,
        66.5568, 61.3927, 69.8845]
      - [72.2586, 65.9343, 71.4507, 74.4611, 68.3019, 69.1567, 66.1664, 69.0946, 70.3421, 69.9912, 65.5496, 65.5005, 69.6111,
        71.0324, 70.4506, 68.9686]
      - [64.3566, 64.2349, 70.9255, 69.8752, 66.9829, 71.0785, 70.7263, 62.6531, 72.7474, 62.5533, 69.4289, 67.9139, 65.0544,
        68.62, 72.3403, 66.0706]
      - [68.2187, 70.2292, 73.2906, 67.3213, 64.7659, 68.8851, 70.3921, 66.0522, 71.837, 66.4021, 67.4313, 71.132, 64.9289,
        65.9668, 63.7424, 72.3684]
      - [70.2973, 68.2969, 69.076, 68.727, 70.3392, 68.5706, 64.6932, 65.7552, 72.8452, 71.3638, 66.3426, 68.2695, 67.0261,
        65.2436, 64.8146, 67.2925]
      - [63.3124, 71.8532, 63.6055, 67.4179, 70.2245, 69.2201, 67.8553, 68.7744, 64.7461, 71.8136, 71.8096, 70.761, 65.7707,
        70.37, 69.8251, 62.5553]
      - [70.6496, 64.6119, 68.5586, 72.4765, 66.1194, 64.6233, 62.1318, 67.8672, 68.7774, 73.0904, 64.49, 64.4871, 65.2313,
        70.9018, 71.5895, 67.7049]
      - [63.6419, 73.4501, 67.107, 65.4719, 67.4012, 67.7536, 70.0323, 61.8023, 69.056, 67.7478, 65.4181, 70.5767, 68.5243,
        66.0116, 67.0076, 65.6801]
      - [66.612, 67.4645, 69.5278, 72.6997, 67.7317, 66.5284, 65.5234, 71.4906, 64.2137, 71.3268, 68.6426, 67.8513, 69.5434,
        71.8232, 67.2321, 68.7986]
      - [66.2978, 68.5336, 64.6286, 69.5358, 67.8451, 66.0997, 68.3594, 70.9081, 69.0485, 63.3194, 72.4444, 64.9494, 71.5938,
        70.8256, 73.0581, 66.8395]
      - [74.563, 63.9427, 65.5851, 74.3062, 70.994, 63.4382, 69.5264, 67.6661, 67.6899, 71.9401, 69.2334, 69.17, 66.9314,
        70.3144, 66.2504, 65.1461]
      - [64.5623, 65.809, 66.897, 60.8843, 68.2324, 67.3023, 69.6764, 65.9496, 69.2783, 69.2239, 67.6284, 67.0787, 70.0927,
        69.2149, 70.1015, 68.019]
      - [68.079, 66.4216, 66.377, 68.1708, 70.1693, 63.7455, 72.5631, 70.0831, 69.9378, 72.9084, 68.39, 66.0112, 65.9932,
        65.2752, 69.8073, 66.9768]
      - [66.2049, 61.0512, 69.5314, 66.1342, 68.7065, 71.7266, 67.5809, 66.2885, 70.7255, 66.0792, 62.1329, 66.6807, 73.821,
        68.3772, 66.2497, 68.789]
      - [66.9126, 65.1331, 69.7252, 72.6923, 65.9281, 67.5318, 70.8455, 69.9402, 70.9769, 64.7813, 75.4781, 66.1654, 68.4877,
        63.1771, 69.2259, 69.2359]
      - [69.8208, 74.2678, 65.7694, 56.7327, 63.9697, 71.8088, 66.5134, 64.6593, 68.9192, 70.4178, 73.6432, 69.3468, 68.6192,
        62.4949, 67.459, 75.4558]
      - [73.8651, 70.2867, 61.3496, 68.3223, 69.8436, 73.3013, 68.9393, 67.7383, 69.3183, 62.4054, 70.0353, 67.2463, 71.6002,
        65.8856, 65.6263, 74.3832]
      - [69.913, 68.7378, 71.4852, 66.5144, 69.6297, 63.3762, 67.4376, 70.0801, 71.8257, 64.7888, 61.929, 66.2172, 68.5068,
        69.6926, 65.5862, 71.0107]
      anchor_frame:
      - [83.2576, 79.311, 84.6339, 85.7502, 86.9697, 82.9931, 82.3693, 79.2088, 80.318, 81.229, 82.9317, 84.9631, 85.8772,
        88.8697, 82.8087, 82.0542]
      - [77.4539, 87.5327, 83.8631, 80.6944, 76.6189, 81.0793, 84.0049, 82.0308, 94.9273, 90.0188, 85.3572, 78.4354, 83.903,
        76.0013, 81.5197, 78.7607]
      - [79.6264, 80.0405, 81.1887, 84.717, 83.8737, 80.7277, 85.1714, 78.0475, 82.5994, 78.6285, 85.3794, 82.1855, 80.3881,
        81.5485, 78.2183, 91.4978]
      - [84.434, 80.0008, 82.9535, 79.7909, 82.2818, 79.7323, 88.2415, 82.2798, 80.8136, 83.0121, 79.9215, 77.0177, 82.8916,
        81.4895, 85.1142, 77.3562]
      - [80.3333, 85.4356, 82.2833, 92.0556, 83.8776, 83.8368, 86.6894, 83.0812, 80.7471, 84.644, 86.6549, 85.3006, 77.0023,
        79.54, 78.2579, 74.7738]
      - [81.85, 82.5002, 74.9473, 78.1281, 78.9272, 89.8983, 91.0194, 81.1284, 89.2186, 84.3155, 82.0241, 76.3381, 88.2334,
        79.1162, 78.0424, 85.9575]
      - [80.2581, 81.7945, 82.1926, 84.5942, 84.9295, 86.5314, 86.969, 90.7091, 77.9228, 78.7103, 75.5351, 80.6513, 70.4791,
        83.643, 76.3685, 81.2189]
      - [78.7105, 80.0322, 76.8385, 81.2545, 86.255, 79.4775, 82.2414, 79.4195, 84.2007, 85.4591, 80.8487, 87.1652, 89.2803,
        86.2732, 83.8067, 80.7209]
      - [82.9392, 76.518, 85.4632, 76.5204, 81.5439, 81.1748, 78.1371, 81.9481, 88.9388, 80.3852, 93.5259, 75.4647, 83.4925,
        82.2718, 83.5059, 77.9421]
      - [79.2534, 81.4177, 85.6851, 82.6633, 77.4553, 82.0824, 93.5042, 84.2046, 77.7567, 80.9778, 79.8087, 89.7579, 82.8604,
        81.1354, 77.9487, 92.4387]
      - [85.4637, 86.9044, 78.173, 83.9745, 88.0813, 79.2513, 79.9412, 83.2316, 79.7488, 90.1503, 78.9491, 82.2305, 93.1544,
        84.6815, 90.0691, 86.3526]
      - [83.4517, 88.4969, 83.1436, 82.109, 78.9104, 88.459, 84.4092, 76.1573, 89.5875, 79.8455, 86.4656, 88.2502, 81.897,
        82.6505, 81.3088, 74.132]
      - [78.6877, 79.6222, 81.1429, 82.1571, 79.5667, 80.9884, 87.668, 84.9338, 83.4233, 87.0535, 76.8479, 84.4553, 82.6357,
        84.2351, 80.8838, 88.1436]
      - [90.304, 95.8643, 83.4353, 82.4726, 79.2801, 80.4077, 81.766, 83.4067, 84.6488, 82.4892, 77.0381, 84.6283, 84.2462,
        76.4282, 87.0708, 77.8949]
      - [78.2875, 83.4928, 76.5929, 84.4151, 80.4922, 80.9771, 83.7611, 91.3553, 78.1984, 88.0143, 82.9081, 84.8749, 78.3722,
        89.3762, 75.6443, 84.9792]
      - [83.9639, 79.3228, 84.0059, 81.9572, 79.6639, 76.9084, 72.5259, 89.2775, 83.7058, 81.2122, 78.4539, 106.833, 88.7619,
        86.6179, 86.4272, 82.3792]
      - [86.2133, 83.2328, 75.9313, 89.2676, 91.0017, 78.5366, 75.127, 79.4929, 80.0677, 83.36, 82.2145, 83.0544, 76.185,
        79.4027, 79.1925, 81.6581]
      - [79.6106, 80.4343, 83.8537, 80.0973, 82.3425, 88.7047, 78.1582, 85.7739, 79.9157, 80.3947, 83.0041, 81.5182, 82.2172,
        78.3552, 81.8059, 82.7716]
      - [76.623, 87.5117, 77.5885, 76.7107, 90.8492, 85.0048, 79.4476, 82.767, 87.1648, 86.2304, 86.7115, 87.1343, 88.7048,
        90.8448, 79.5982, 77.0187]
      - [78.9757, 78.2365, 83.5783, 84.5265, 77.7763, 85.9157, 74.7676, 75.4858, 84.7418, 78.4502, 83.5748, 80.9209, 81.8393,
        86.2504, 80.8682, 79.097]
      - [80.2933, 83.4394, 85.9172, 84.3183, 83.381, 80.1517, 84.5153, 86.3158, 88.5103, 82.2983, 82.8355, 84.0406, 81.6968,
        87.9366, 87.0387, 90.3761]
      - [114.677, 84.345, 80.9852, 85.7528, 79.7144, 80.574, 89.9556, 83.6098, 81.5469, 81.7062, 83.8441, 89.4162, 82.8746,
        79.5583, 77.9293, 77.6508]
      - [79.4276, 82.0334, 82.0563, 81.6333, 109.482, 82.6814, 89.1099, 80.7675, 78.6998, 76.8247, 88.2517, 85.7979, 81.224,
        79.5107, 74.3311, 88.1419]
      - [79.7957, 84.2478, 77.9414, 79.9788, 78.2496, 85.3079, 79.6833, 86.9817, 77.1025, 80.5604, 81.4328, 82.1918, 76.2743,
        82.0107, 86.8689, 82.8966]
      own_frame:
      - [118.933, 118.933, 114.564, 113.527, 124.558, 117.463, 121.561, 118.366, 118.127, 116.824, 118.04, 122.684, 122.819,
        118.102, 121.392, 120.926]
      - [121.049, 123.888, 125.259, 116.166, 115.373, 117.825, 123.031, 118.418, 123.415, 122.466, 116.109, 118.201, 121.882,
        116.923, 120.417, 118.562]
      - [121.882, 115.779, 120.802, 119.452, 122.152, 118.426, 116.791, 116.385, 123.263, 114.925, 117.875, 118.218, 116.627,
        120.079, 118.22, 123.289]
      - [118.855, 119.609, 119.039, 116.801, 121.443, 115.864, 120.842, 114.864, 117.612, 119.001, 119.02, 118.455, 120.147,
        122.738, 120.734, 119.117]
      - [121.19, 119.218, 120.097, 118.506, 116.197, 123.245, 122.504, 118.56, 117.726, 115.494, 119.957, 124.893, 116.879,
        116.21, 118.841, 119.352]
      - [121.213, 122.875, 115.649, 122.896, 121.063, 121.868, 118.57, 115.771, 122.868, 119.959, 116.595, 118.179, 121.63,
        118.872, 113.454, 121.537]
      - [117.128, 116.734, 120.862, 124.557, 119.347, 123.155, 122.855, 117.417, 118.648, 114.221, 117.378, 118.588, 116.847,
        117.34, 113.269, 120.297]
      - [120.472, 115.937, 120.545, 122.885, 117.782, 118.06, 118.468, 115.844, 118.964, 121.166, 120.186, 120.343, 123.067,
        121.753, 124.224, 118.381]
      - [116.656, 115.705, 119.576, 121.413, 119.355, 122.013, 121.626, 112.413, 121.722, 115.203, 121.653, 116.496, 121.187,
        121.115, 122.904, 119.62]
      - [118.773, 122.746, 122.209, 118.391, 115.101, 120.69, 120.92, 123.241, 118.308, 115.86, 118.045, 121.013, 117.647,
        122.384, 115.818, 126.067]
      - [119.833, 121.459, 118.146, 116.718, 119.009, 119.979, 116.139, 115.745, 121.637, 121.567, 116.404, 119.929, 120.556,
        119.579, 121.817, 120.465]
      - [118.258, 120.002, 117.309, 120.171, 117.46, 119.173, 120.635, 117.537, 119.564, 119.395, 119.235, 117.939, 115.814,
        123.181, 119.619, 113.631]
      - [115.24, 116.073, 118.805, 126.012, 118.472, 118.066, 120.107, 121.84, 120.547, 124.218, 118.082, 116.55, 116.066,
        120.674, 117.131, 118.623]
      - [117.694, 121.352, 120.245, 115.901, 120.028, 121.783, 116.327, 118.271, 121.641, 112.527, 116.762, 120.17, 121.494,
        118.031, 120.086, 118.411]
      - [119.165, 121.155, 120.638, 118.238, 120.026, 116.035, 119.947, 121.037, 118.53, 122.538, 119.67, 120.811, 119.801,
        121.113, 115.772, 123.91]
      - [119.094, 120.478, 113.041, 124.526, 117.326, 115.95, 115.481, 119.561, 119.709, 114.864, 120.097, 116.059, 121.534,
        120.895, 124.026, 120.679]
      - [126.115, 119.728, 115.631, 125.021, 122.679, 114.297, 116.146, 116.096, 116.629, 117.188, 122.395, 117.828, 116.037,
        121.035, 117.085, 117.05]
      - [114.563, 114.493, 115.761, 116.831, 119.121, 119.313, 120.885, 117.443, 119.782, 118.239, 116.936, 114.871, 121.675,
        119.028, 117.71, 120.312]
      - [118.595, 120.465, 118.341, 116.959, 119.183, 118.583, 122.668, 124.631, 121.062, 123.51, 118.826, 120.449, 121.279,
        118.574, 120.391, 121.054]
      - [117.139, 116.401, 116.089, 121.508, 118.66, 124.732, 112.897, 115.714, 123.948, 118.291, 113.641, 118.306, 122.445,
        116.613, 121.448, 118.754]
      - [115.077, 121.627, 120.853, 118.458, 116.529, 118.178, 122.258, 120.507, 122.931, 114.753, 123.935, 119.69, 120.025,
        118.988, 121.54, 122.108]
      - [120.609, 123.911, 118.514, 113.833, 116.727, 117.095, 120.39, 115.995, 122.197, 122.708, 121.196, 121.86, 119.123,
        113.593, 117.405, 119.817]
      - [122.513, 117.769, 116.585, 121.129, 121.086, 125.739, 125.393, 118.352, 116.351, 116.266, 120.729, 124.034, 120.237,
        117.452, 114.542, 122.577]
      - [120.716, 120.64, 117.999, 123.228, 118.346, 122.252, 116.179, 121.634, 120.649, 112.718, 118.747, 117.718, 119.568,
        120.819, 118.437, 115.862]
      broadcast_anchor:
      - [120.18, 117.336, 120.186, 126.616, 122.159, 123.78, 121.773, 113.749, 115.701, 114.266, 121.545, 122.891, 131.813,
        115.402, 122.611, 124.061]
      - [115.024, 125.41, 123.296, 115.299, 112.423, 121.829, 118.122, 117.829, 128.473, 129.294, 136.029, 113.859, 124.165,
        115.611, 125.218, 116.503]
      - [118.785, 106.469, 123.602, 114.294, 121.402, 122.204, 122.098, 112.715, 121.897, 116.275, 123.763, 117.983, 119.472,
        120.488, 116.544, 130.475]
      - [120.682, 115.151, 118.431, 113.965, 117.177, 109.743, 130.885, 121.255, 122.39, 118.563, 116.351, 116.228, 114.223,
        114.011, 122.655, 115.933]
      - [116.56, 118.416, 118.354, 120.781, 121.301, 125.824, 127.931, 124.173, 120.179, 131.615, 127.942, 129.69, 115.379,
        117.9, 123.382, 107.687]
      - [121.056, 117.49, 108.037, 120.836, 117.324, 129.289, 129.834, 125.276, 131.934, 116.475, 114.491, 111.856, 124.754,
        112.889, 111.083, 121.394]
      - [113.875, 124.755, 129.029, 123.001, 118.25, 128.554, 124.748, 129.79, 117.092, 109.545, 113.094, 118.604, 106.908,
        125.279, 112.841, 127.689]
      - [115.827, 114.842, 111.881, 120.353, 131.714, 120.581, 126.214, 120.799, 122.099, 129.326, 121.342, 130.191, 125.249,
        119.661, 127.338, 121.677]
      - [125.461, 114.772, 122.369, 120.213, 120.882, 128.861, 118.132, 117.716, 133.21, 124.724, 126.193, 115.279, 122.481,
        117.819, 119.689, 114.31]
      - [121.65, 117.532, 117.769, 124.453, 107.829, 121.442, 126.131, 124.304, 120.417, 117.641, 115.748, 123.803, 115.918,
        119.082, 112.703, 136.244]
      - [117.768, 122.216, 119.276, 123.315, 123.2, 117.846, 117.65, 122.775, 118.218, 128.386, 116.115, 115.659, 132.28,
        117.245, 129.111, 122.043]
      - [121.962, 135.727, 112.201, 119.59, 115.911, 118.497, 122.733, 113.016, 124.54, 117.718, 124.884, 148.81, 115.691,
        120.046, 121.007, 107.031]
      - [114.792, 114.862, 118.931, 124.405, 122.825, 121.465, 128.937, 122.207, 119.769, 129.616, 116.661, 112.222, 121.764,
        123.849, 122.505, 125.523]
      - [138.667, 123.351, 127.454, 131.117, 113.451, 118.12, 116.773, 124.69, 119.145, 113.161, 114.816, 128.403, 126.437,
        118.705, 127.387, 112.878]
      - [117.423, 120.013, 116.231, 125.572, 120.924, 114.318, 119.511, 125.069, 113.959, 125.337, 117.687, 131.763, 117.487,
        122.271, 113.049, 124.668]
      - [113.981, 121.64, 122.219, 120.392, 121.031, 117.956, 112.766, 133.218, 119.762, 120.084, 117.567, 113.522, 132.224,
        116.612, 130.512, 124.392]
      - [124.1, 123.029, 110.336, 126.867, 133.699, 117.579, 111.647, 119.405, 118.923, 122.328, 121.371, 119.4, 111.682,
        120.657, 118.713, 117.72]
      - [115.612, 116.432, 119.04, 117.848, 121.577, 134.274, 117.295, 122.84, 122.768, 119.708, 119.893, 111.914, 115.532,
        114.776, 116.125, 123.198]
      - [111.471, 124.442, 117.916, 114.358, 128.975, 123.015, 123.288, 120.936, 129.951, 121.3, 121.417, 121.058, 132.922,
        137.848, 115.952, 118.46]
      - [117.984, 113.081, 120.498, 128.294, 119.319, 126.154, 110.984, 112.208, 128.148, 116.354, 126.081, 113.314, 117.139,
        125.849, 121.763, 122.679]
      - [113.664, 119.738, 121.054, 125.366, 115.083, 115.881, 127.676, 119.177, 119.299, 122.204, 120.017, 123.342, 122.605,
        134.97, 127.837, 125.985]
      - [171.013, 123.578, 113.907, 121.679, 114.563, 112.572, 120.54, 117.695, 120.766, 119.199, 133.485, 134.103, 124.085,
        119.204, 115.784, 113.513]
      - [114.492, 118.507, 118.437, 119.289, 163.048, 127.361, 133.348, 112.225, 120.772, 116.717, 123.204, 121.815, 121.987,
        120.321, 110.461, 127.472]
      - [119.112, 123.405, 114.804, 122.952, 116.817, 121.726, 125.451, 125.909, 112.203, 115.608, 120.151, 120.686, 115.279,
        116.203, 132.931, 116.818]
