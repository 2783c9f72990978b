saf3r_profile: 1
model: {adapter: vggt, name: vggt, num_layers: 24, num_heads: 16, head_dim: 64}
kernels:
  own_frame: {kind: own_frame}
  stride-s8: {kind: stride, stride: 8, offset: 0, keep_special: true, keep_anchor: true}
layers:
  0: [own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame,
    own_frame, own_frame, stride-s8, own_frame, stride-s8]
  1: [own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, stride-s8]
  2: [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, stride-s8, own_frame, stride-s8]
  3: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8,
    stride-s8, stride-s8, stride-s8, stride-s8, own_frame]
  4: [own_frame, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame,
    stride-s8, own_frame, stride-s8, own_frame, own_frame]
  5: [stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
    own_frame, stride-s8, stride-s8, stride-s8, own_frame]
  6: [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, own_frame, own_frame, own_frame]
  7: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, stride-s8, own_frame, own_frame]
  8: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame,
    stride-s8, own_frame, own_frame, stride-s8, stride-s8]
  9: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame,
    own_frame, own_frame, own_frame, own_frame, stride-s8]
  10: [stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  11: [own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
    own_frame, own_frame, stride-s8, stride-s8, stride-s8]
  12: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, own_frame]
  13: [own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame,
    stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
  14: [own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, own_frame, own_frame,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  15: [own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, stride-s8, stride-s8, own_frame]
  16: [own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  17: [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
    own_frame, stride-s8, own_frame, own_frame, own_frame]
  18: [own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame,
    own_frame, stride-s8, stride-s8, own_frame, own_frame]
  19: [own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  20: [own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame,
    stride-s8, own_frame, stride-s8, stride-s8, own_frame]
  21: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8,
    own_frame, own_frame, own_frame, own_frame, stride-s8]
  22: [stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8,
    stride-s8, own_frame, own_frame, stride-s8, stride-s8]
  23: [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
    own_frame, own_frame, own_frame, stride-s8, stride-s8]
provenance: {made_by: saf3r.profile_model, saf3r_version: 0.1.0, created: '2026-12-22T07:02:57+00:00'}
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
  sparsity: 0.912458
  layout:
    num_frames: 128
    grid: [37, 37]
    special_before: 5
    special_after: 0
    global_tokens: 0
    anchor_frame: 0
  head_dim: 64
  calibration:
    description: 10 scene(s)
    num_scenes: 10
    scenes: [scene0, scene1, scene2, scene3, scene4, scene5, scene6, scene7, scene8, scene9]
  baseline: stride-s8
  budget_flops_per_head: 1080467521536.0
  dense_flops_per_head: 7918325858304.0
  cost:
    unit: share of dense global attention on the calibration layout (all layers and heads)
    flops: {profile: 0.0875419, baseline: 0.136452}
    time: {profile: 0.0891729, baseline: 0.136335, index_builds: 0.0, latency_table: 'nvidia-h100-80gb-hbm3 (/work/main/saf3r_adapters/profiling/latency_tables/latency-nvidia-h100-80gb-hbm3.json;
        64 frames of 28x37, 16 heads x 64, bfloat16)'}
    measured: {unit: seconds of one forward's global attention on random q/k/v at the calibration layout (median of 3), profile: 0.6516,
      baseline: 1.009, ratio: 0.646, device: nvidia-h100-80gb-hbm3, backend: auto}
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
    - [clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, tie, tie, tie, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, tie, clear, tie, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, tie, clear, clear, clear]
    - [clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear]
    - [clear, clear, clear, clear, clear, tie, tie, clear, clear, clear, tie, clear, tie, tie, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear]
    - [clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, tie, clear, clear, clear, tie, tie, clear, clear, clear, clear, clear]
    - [tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie]
    - [clear, clear, clear, clear, clear, clear, clear, tie, tie, clear, tie, clear, clear, clear, clear, clear]
    - [tie, clear, clear, clear, clear, tie, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear]
    - [tie, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, tie, clear, clear]
    best:
    - [own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
      own_frame, stride-s8, stride-s8, own_frame, stride-s8]
    - [own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, own_frame, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, own_frame]
    - [own_frame, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, own_frame]
    - [stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
      own_frame, stride-s8, stride-s8, stride-s8, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, own_frame, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, own_frame, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame,
      own_frame, stride-s8, own_frame, own_frame, stride-s8]
    - [stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, own_frame]
    - [own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame,
      stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
    - [own_frame, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, own_frame]
    - [own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
      own_frame, stride-s8, own_frame, own_frame, stride-s8]
    - [own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame,
      own_frame, stride-s8, stride-s8, own_frame, own_frame]
    - [own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame,
      stride-s8, own_frame, stride-s8, stride-s8, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
      own_frame, own_frame, own_frame, own_frame, stride-s8]
    - [stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, own_frame, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      own_frame, own_frame, stride-s8, stride-s8, stride-s8]
    best_nmse:
    - [0.00569648, 0.00522127, 0.00216241, 0.00216842, 0.00405844, 0.00198861, 0.00132413, 0.00223163, 0.000890357, 0.00552844,
      0.00413147, 0.00449052, 0.00478558, 0.00163401, 0.00592446, 0.00180703]
    - [0.00544607, 0.00342565, 0.00602328, 0.00641003, 0.000699585, 0.00131235, 0.00375932, 0.00514168, 0.00504278, 0.00205987,
      0.000623198, 0.00125473, 0.00726595, 0.00501741, 0.00445278, 0.00222063]
    - [0.00627959, 0.0012351, 0.00128645, 0.00639794, 0.0022, 0.00579244, 0.000353356, 0.0013784, 0.00437717, 0.00220477,
      0.000838791, 0.00123667, 0.00362755, 0.00135392, 0.00730961, 0.0029573]
    - [0.00187722, 0.00202507, 0.00453028, 0.00451639, 0.00178757, 0.00583735, 0.00501466, 0.00529335, 0.00663357, 0.000463685,
      0.00133128, 0.00121765, 0.00361347, 0.00445493, 0.00396415, 0.00425671]
    - [0.007609, 0.00604651, 0.00555378, 0.000509646, 0.00270875, 0.00564171, 0.000910235, 0.00424793, 0.00550904, 0.00172063,
      0.00648731, 0.0012213, 0.00539808, 0.00230799, 0.0036599, 0.00505373]
    - [0.00213577, 0.00552563, 0.00412836, 0.00463411, 0.00119747, 0.00326819, 0.00614259, 0.00420717, 0.00204463, 0.00280599,
      0.00554027, 0.00554991, 0.00544267, 0.00293983, 0.00381373, 0.00714183]
    - [0.00333342, 0.00123625, 0.00451051, 0.00100711, 0.00494968, 0.0033646, 0.00287781, 0.00411516, 0.00388386, 0.00302583,
      0.00197115, 0.00234463, 0.00191162, 0.00514505, 0.0053074, 0.00579308]
    - [0.00181332, 0.00420769, 0.00424646, 0.00207294, 0.00119433, 0.000871768, 0.00484194, 0.00106318, 0.00160459, 0.00347234,
      0.00272679, 0.00314022, 0.00411105, 0.0029448, 0.00426007, 0.00626981]
    - [0.00276157, 0.0033528, 0.00528358, 0.000968917, 0.00176682, 0.0046966, 0.00653404, 0.00453907, 0.00213923, 0.00310843,
      0.00578252, 0.00233226, 0.00436012, 0.00464845, 0.00499627, 0.00336598]
    - [0.00201504, 0.00279647, 0.0041869, 0.00423274, 0.00399316, 0.00295974, 0.000752617, 0.00515663, 0.00511654, 0.0012786,
      0.00621172, 0.00670264, 0.00648258, 0.00705387, 0.00491992, 0.00245624]
    - [0.00289848, 0.00768634, 0.00572901, 0.0038994, 0.000489524, 0.00226849, 0.00570362, 0.00628459, 0.00309555, 0.00320122,
      0.00519252, 0.00310535, 0.00407456, 0.000755489, 0.00164672, 0.000467044]
    - [0.00531985, 0.00648693, 0.0042579, 0.00581563, 0.00383503, 0.00416645, 0.00496249, 0.00181284, 0.00270957, 0.00550681,
      0.00319166, 0.00486287, 0.00608882, 0.00324724, 0.00261707, 0.00137017]
    - [0.00166405, 0.00280382, 0.00472925, 0.00197271, 0.00309272, 0.00277521, 0.00592097, 0.00403796, 0.00439612, 0.00494682,
      0.0011074, 0.00199017, 0.0065359, 0.00169075, 0.00612625, 0.0045632]
    - [0.00529599, 0.00387044, 0.00460574, 0.00226307, 0.00173931, 0.00123695, 0.00336248, 0.00449535, 0.00487197, 0.00564922,
      0.00605118, 0.000990177, 0.00398554, 0.00528239, 0.00433119, 0.00237156]
    - [0.00412717, 0.00184229, 0.00501906, 0.00251687, 0.0052202, 0.00858611, 0.000977732, 0.00370488, 0.00404623, 0.00528274,
      0.00531463, 0.00254976, 0.00513617, 0.00143041, 0.00412123, 0.000925109]
    - [0.0056536, 0.00511974, 0.00376477, 0.000649632, 0.00741654, 0.00144713, 0.00372553, 0.00325159, 0.0037971, 0.00332174,
      0.00100453, 0.00234964, 0.00297757, 0.00208075, 0.00239215, 0.00484147]
    - [0.00480615, 0.00515262, 0.00441776, 0.00574228, 0.00315015, 0.00206319, 0.00380396, 0.00669245, 0.00454648, 0.00215581,
      0.00131697, 0.00524748, 0.00436625, 0.00271007, 0.00289317, 0.00185495]
    - [0.00493034, 0.00149865, 0.00246406, 0.00519238, 0.00153606, 0.00110439, 0.00185642, 0.00309583, 0.00151546, 0.00545963,
      0.00566685, 0.00319786, 0.00211012, 0.00511391, 0.00454411, 0.00513462]
    - [0.0050213, 0.00439662, 0.00635706, 0.00435258, 0.00452929, 0.00670601, 0.00262642, 0.00613913, 0.00427024, 0.00389738,
      0.00625636, 0.00503268, 0.00105258, 0.000943864, 0.00405014, 0.00484431]
    - [0.00470165, 0.0023369, 0.00298441, 0.00378289, 0.00640746, 0.00456121, 0.00231566, 0.00197162, 0.00615502, 0.00275586,
      0.00534761, 0.00228188, 0.00750484, 0.00451888, 0.00622047, 0.00198998]
    - [0.00437204, 0.00159616, 0.00419037, 0.00508723, 0.00139902, 0.00315199, 0.00305459, 0.00195813, 0.00454804, 0.00191929,
      0.0057561, 0.00150084, 0.0063344, 0.00100903, 0.00203644, 0.00614977]
    - [0.00205961, 0.0026424, 0.00290074, 0.00684031, 0.0026952, 0.00324009, 0.00217721, 0.00267361, 0.00534543, 0.00500765,
      0.00188902, 0.00380933, 0.00622407, 0.00565926, 0.00561714, 0.00429442]
    - [0.00293338, 0.00121508, 0.00468136, 0.00189223, 0.00409472, 0.00349309, 0.00607846, 0.00359139, 0.00353167, 0.00577569,
      0.00302083, 0.00358596, 0.00403244, 0.00819592, 0.00365402, 0.00064418]
    - [0.00476669, 0.00280819, 0.00533299, 0.00513712, 0.00331673, 0.00216204, 0.00725364, 0.0012784, 0.00319079, 0.00232587,
      0.00185053, 0.00567973, 0.00619863, 0.00394603, 0.00284601, 0.00456246]
    cost:
    - [0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.012293,
      0.012293, 0.136335, 0.012293, 0.136335]
    - [0.012293, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.136335, 0.136335, 0.012293, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335,
      0.136335, 0.136335, 0.136335, 0.012293]
    - [0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335,
      0.012293, 0.136335, 0.012293, 0.012293]
    - [0.136335, 0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.012293,
      0.136335, 0.136335, 0.136335, 0.012293]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335,
      0.136335, 0.012293, 0.012293, 0.012293]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.136335, 0.136335, 0.012293, 0.012293]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335,
      0.012293, 0.012293, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.012293, 0.012293,
      0.012293, 0.012293, 0.012293, 0.136335]
    - [0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.012293]
    - [0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.012293, 0.136335,
      0.136335, 0.012293, 0.136335, 0.136335]
    - [0.012293, 0.136335, 0.012293, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.012293, 0.012293, 0.136335,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.136335, 0.136335, 0.136335, 0.012293]
    - [0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293,
      0.136335, 0.012293, 0.012293, 0.012293]
    - [0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.012293, 0.012293,
      0.136335, 0.136335, 0.012293, 0.012293]
    - [0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.012293, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335,
      0.012293, 0.136335, 0.136335, 0.012293]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.012293,
      0.012293, 0.012293, 0.012293, 0.136335]
    - [0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335,
      0.012293, 0.012293, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293,
      0.012293, 0.012293, 0.136335, 0.136335]
  candidate_seconds: {stride-s8: 11.776, stride-s16: 6.547, stride-s32: 4.247, stride-s64: 3.08, stride-s128: 2.559, stride-s256: 2.116,
    qprobe_topk-s18: 6.956, qprobe_topk-s36: 4.828, qprobe_topk-s72: 3.865, qprobe_topk-s144: 3.382, qprobe_topk-s288: 3.089,
    anchor_frame: 2.0, own_frame: 1.732, broadcast_anchor: 1.9}
  dense_attention_s: 64.458
  timing:
    first_layer_s: 2.149
    scoring_s: 58.558
    total_s: 149.051
    scene_s: [16.553, 14.661, 14.675, 14.686, 14.694, 14.723, 14.75, 14.764, 14.772, 14.767]
    scene_scoring_s: [7.564, 5.658, 5.654, 5.656, 5.66, 5.664, 5.674, 5.673, 5.684, 5.67]
    estimate: {dense_layers: 1.66811, dense_layer_s: 0.293487, layer_scene_s: 0.489569}
    peak_cuda_memory_gib: 17.671
    cuda_device: NVIDIA H100 80GB HBM3
    lean_path: true
  nmse:
    chosen:
    - [0.00569648, 0.00522127, 0.00216241, 0.00216842, 0.00405844, 0.00198861, 0.00132413, 0.00223163, 0.000890357, 0.00552844,
      0.00453292, 0.00449052, 0.005002, 0.00163401, 0.00592446, 0.00180703]
    - [0.00544607, 0.00342565, 0.00602328, 0.00641003, 0.000699585, 0.00131235, 0.00375932, 0.00515038, 0.00504278, 0.00205987,
      0.000623198, 0.00125473, 0.00746637, 0.00501741, 0.00445278, 0.00222063]
    - [0.00627959, 0.0012351, 0.00128645, 0.00639794, 0.0022, 0.00579244, 0.000353356, 0.0013784, 0.00437717, 0.00220477,
      0.000838791, 0.00123667, 0.00362755, 0.00135392, 0.0078224, 0.0029573]
    - [0.00187722, 0.00202507, 0.00453028, 0.00451639, 0.00178757, 0.00583735, 0.00501466, 0.00529335, 0.00663357, 0.000463685,
      0.00133128, 0.00121765, 0.00361347, 0.00445493, 0.00396415, 0.00425671]
    - [0.007609, 0.00604651, 0.00555378, 0.000509646, 0.00270875, 0.00564171, 0.000910235, 0.00424793, 0.00550904, 0.00172063,
      0.00683082, 0.0012213, 0.00539808, 0.00230799, 0.0036599, 0.00505373]
    - [0.00213577, 0.00556433, 0.00412836, 0.00463411, 0.00119747, 0.00326819, 0.00614259, 0.00420717, 0.00204463, 0.00280599,
      0.00554027, 0.00554991, 0.00544267, 0.00293983, 0.00381373, 0.00714183]
    - [0.00333342, 0.00123625, 0.00451051, 0.00100711, 0.00494968, 0.0033646, 0.00287781, 0.00411516, 0.00388386, 0.00302583,
      0.00197115, 0.00234463, 0.00191162, 0.00514505, 0.0053074, 0.00579308]
    - [0.00181332, 0.00420769, 0.00424646, 0.00207294, 0.00119433, 0.000871768, 0.00484194, 0.00106318, 0.00160459, 0.00347234,
      0.00272679, 0.00314022, 0.00411105, 0.0029448, 0.00426007, 0.00626981]
    - [0.00276157, 0.0033528, 0.00528358, 0.000968917, 0.00176682, 0.00512262, 0.00673986, 0.00453907, 0.00213923, 0.00310843,
      0.00632638, 0.00233226, 0.00436012, 0.00469231, 0.00499627, 0.00336598]
    - [0.00201504, 0.00279647, 0.0041869, 0.00423274, 0.00399316, 0.00295974, 0.000752617, 0.00515663, 0.00511654, 0.0012786,
      0.00621172, 0.00670264, 0.00667307, 0.00705387, 0.00491992, 0.00245624]
    - [0.00289848, 0.00768634, 0.00595882, 0.0038994, 0.000489524, 0.00226849, 0.00570362, 0.00628459, 0.00309555, 0.00320122,
      0.00519252, 0.00310535, 0.00407456, 0.000755489, 0.00164672, 0.000467044]
    - [0.00531985, 0.00657454, 0.0042579, 0.00581563, 0.00383503, 0.00416645, 0.00496249, 0.00181284, 0.00270957, 0.00550681,
      0.00319166, 0.00522588, 0.00608882, 0.00324724, 0.00261707, 0.00137017]
    - [0.00166405, 0.00280382, 0.00472925, 0.00197271, 0.00309272, 0.00277521, 0.00592097, 0.00403796, 0.00439612, 0.00494682,
      0.0011074, 0.00199017, 0.0065359, 0.00169075, 0.00612625, 0.0045632]
    - [0.00529599, 0.00387044, 0.00460574, 0.00226307, 0.00173931, 0.00123695, 0.00336248, 0.00449535, 0.00487197, 0.00564922,
      0.00605118, 0.000990177, 0.00398554, 0.00528239, 0.00433119, 0.00237156]
    - [0.00412717, 0.00184229, 0.00501906, 0.00251687, 0.0052202, 0.00867663, 0.000977732, 0.00370488, 0.00404623, 0.00528274,
      0.00531463, 0.00254976, 0.00513617, 0.00143041, 0.00412123, 0.000925109]
    - [0.00605029, 0.00511974, 0.00376477, 0.000649632, 0.00741654, 0.00144713, 0.00372553, 0.00325159, 0.0037971, 0.00332174,
      0.00100453, 0.00234964, 0.00297757, 0.00208075, 0.00239215, 0.00484147]
    - [0.00480615, 0.00515262, 0.00441776, 0.00574228, 0.00315015, 0.00206319, 0.00380396, 0.00669245, 0.00454648, 0.00215581,
      0.00131697, 0.00524748, 0.00436625, 0.00271007, 0.00289317, 0.00185495]
    - [0.00493034, 0.00149865, 0.00246406, 0.00519238, 0.00153606, 0.00110439, 0.00185642, 0.00309583, 0.00151546, 0.00545963,
      0.00566685, 0.00319786, 0.00211012, 0.00511391, 0.00454411, 0.00526325]
    - [0.0050213, 0.00439662, 0.00635706, 0.00435258, 0.00452929, 0.00670601, 0.00262642, 0.00613913, 0.00427024, 0.00389738,
      0.00625636, 0.00503268, 0.00105258, 0.000943864, 0.00405014, 0.00484431]
    - [0.00470165, 0.0023369, 0.00298441, 0.00378289, 0.00640746, 0.00490899, 0.00231566, 0.00197162, 0.00615502, 0.00275586,
      0.00534761, 0.00228188, 0.00750484, 0.00451888, 0.00622047, 0.00198998]
    - [0.00458586, 0.00159616, 0.00419037, 0.00554828, 0.00139902, 0.00315199, 0.00305459, 0.00195813, 0.00454804, 0.00191929,
      0.0057561, 0.00150084, 0.0063344, 0.00100903, 0.00203644, 0.00614977]
    - [0.00205961, 0.0026424, 0.00290074, 0.00684031, 0.0026952, 0.00324009, 0.00217721, 0.00267361, 0.00534543, 0.00512741,
      0.00188902, 0.00380933, 0.00622407, 0.00565926, 0.00561714, 0.00429442]
    - [0.00293338, 0.00121508, 0.00468136, 0.00189223, 0.00409472, 0.00349309, 0.00607846, 0.00359139, 0.00353167, 0.00607249,
      0.00302083, 0.00358596, 0.00403244, 0.00819592, 0.00365402, 0.00064418]
    - [0.00476669, 0.00280819, 0.00533299, 0.00513712, 0.00331673, 0.00216204, 0.00725364, 0.0012784, 0.00319079, 0.00232587,
      0.00185053, 0.00567973, 0.00619863, 0.00430118, 0.00284601, 0.00456246]
    baseline:
    - [0.0216451, 0.00674896, 0.00216241, 0.00216842, 0.00431963, 0.00198861, 0.00132413, 0.00223163, 0.000890357, 0.00688491,
      0.00413147, 0.00456437, 0.00478558, 0.00163401, 0.00765842, 0.00180703]
    - [0.0137768, 0.00342565, 0.00933839, 0.00889543, 0.000699585, 0.00131235, 0.00375932, 0.00514168, 0.00658195, 0.00205987,
      0.000623198, 0.00125473, 0.00726595, 0.00501741, 0.00462013, 0.00222063]
    - [0.00627959, 0.0012351, 0.00128645, 0.00978264, 0.0022, 0.0114987, 0.000353356, 0.0013784, 0.00437717, 0.00220477, 0.000838791,
      0.00123667, 0.00362755, 0.00135392, 0.00730961, 0.0029573]
    - [0.00187722, 0.00202507, 0.00453028, 0.00451639, 0.00178757, 0.012061, 0.00671534, 0.00754593, 0.0142747, 0.000463685,
      0.00133128, 0.00121765, 0.00361347, 0.00445493, 0.00396415, 0.00558174]
    - [0.00828644, 0.0104804, 0.0145927, 0.000509646, 0.00270875, 0.0119805, 0.000910235, 0.00424793, 0.0100624, 0.00172063,
      0.00648731, 0.0012213, 0.00572838, 0.00230799, 0.00599911, 0.0113566]
    - [0.00213577, 0.00552563, 0.0110846, 0.0133749, 0.00119747, 0.00326819, 0.0182298, 0.0172285, 0.00204463, 0.00280599,
      0.00680367, 0.0107563, 0.00544267, 0.00293983, 0.00381373, 0.00728474]
    - [0.00333342, 0.00123625, 0.00451051, 0.00100711, 0.00904608, 0.0033646, 0.00287781, 0.00528591, 0.00388386, 0.00302583,
      0.00197115, 0.00234463, 0.00191162, 0.0107445, 0.0102892, 0.00600403]
    - [0.00181332, 0.00420769, 0.00424646, 0.00207294, 0.00119433, 0.000871768, 0.0122593, 0.00106318, 0.00160459, 0.00347234,
      0.00272679, 0.00314022, 0.00411105, 0.0029448, 0.00467889, 0.00713623]
    - [0.00276157, 0.0033528, 0.00528358, 0.000968917, 0.00176682, 0.0046966, 0.00653404, 0.00453907, 0.00213923, 0.00310843,
      0.00578252, 0.00233226, 0.00454854, 0.00464845, 0.00499627, 0.00336598]
    - [0.00201504, 0.00279647, 0.0041869, 0.00423274, 0.00399316, 0.00295974, 0.000752617, 0.0100721, 0.00894986, 0.0012786,
      0.00977473, 0.024521, 0.00648258, 0.016717, 0.0179511, 0.00245624]
    - [0.00289848, 0.0129125, 0.00572901, 0.0038994, 0.000489524, 0.00226849, 0.00696892, 0.00944697, 0.00309555, 0.00320122,
      0.0137134, 0.00310535, 0.00869257, 0.000755489, 0.00164672, 0.000467044]
    - [0.00654193, 0.00648693, 0.00529843, 0.00704094, 0.00383503, 0.00416645, 0.00496249, 0.00181284, 0.00270957, 0.00634854,
      0.00319166, 0.00486287, 0.0156983, 0.00324724, 0.00261707, 0.00137017]
    - [0.00166405, 0.00280382, 0.00472925, 0.00197271, 0.00309272, 0.00277521, 0.021159, 0.00403796, 0.0208044, 0.00494682,
      0.0011074, 0.00199017, 0.00984091, 0.00169075, 0.00694796, 0.00462432]
    - [0.0075526, 0.00387044, 0.00566678, 0.00226307, 0.00173931, 0.00123695, 0.00336248, 0.00449535, 0.00626991, 0.0133048,
      0.00697908, 0.000990177, 0.00398554, 0.0093819, 0.00433119, 0.00237156]
    - [0.0148126, 0.00184229, 0.0122772, 0.00251687, 0.0101716, 0.00858611, 0.000977732, 0.00370488, 0.00653125, 0.00565105,
      0.00542862, 0.00254976, 0.0103387, 0.00143041, 0.00412123, 0.000925109]
    - [0.0056536, 0.00684446, 0.00376477, 0.000649632, 0.00951691, 0.00144713, 0.00372553, 0.00325159, 0.0037971, 0.00332174,
      0.00100453, 0.00234964, 0.00297757, 0.00208075, 0.00239215, 0.0229895]
    - [0.00682952, 0.0256736, 0.013292, 0.0100266, 0.00315015, 0.00206319, 0.00380396, 0.00773396, 0.0097936, 0.00215581,
      0.00131697, 0.00524748, 0.0104346, 0.00271007, 0.00289317, 0.00185495]
    - [0.00493034, 0.00149865, 0.00246406, 0.0054402, 0.00153606, 0.00110439, 0.00185642, 0.00309583, 0.00151546, 0.00711509,
      0.00566685, 0.00670571, 0.00211012, 0.00708687, 0.00740942, 0.00513462]
    - [0.00554641, 0.00603802, 0.00752645, 0.00435258, 0.00452929, 0.00670601, 0.00262642, 0.00630966, 0.00457934, 0.00389738,
      0.00660722, 0.00916437, 0.00105258, 0.000943864, 0.00607068, 0.00678649]
    - [0.00489705, 0.0023369, 0.00298441, 0.00378289, 0.0124387, 0.00456121, 0.00231566, 0.00197162, 0.00661955, 0.00275586,
      0.00534761, 0.00228188, 0.00853569, 0.00451888, 0.00622047, 0.00198998]
    - [0.00437204, 0.00159616, 0.00466377, 0.00508723, 0.00139902, 0.00315199, 0.00305459, 0.00195813, 0.013504, 0.00191929,
      0.00715395, 0.00150084, 0.00659216, 0.00100903, 0.00203644, 0.00704517]
    - [0.00205961, 0.0026424, 0.00290074, 0.00684031, 0.0026952, 0.00324009, 0.00217721, 0.00267361, 0.00947016, 0.00500765,
      0.00188902, 0.0217964, 0.00809818, 0.00660056, 0.00925452, 0.00429442]
    - [0.00293338, 0.00121508, 0.0164726, 0.00189223, 0.00409472, 0.00349309, 0.0200802, 0.00359139, 0.00353167, 0.00577569,
      0.00302083, 0.00358596, 0.00483032, 0.0113264, 0.00365402, 0.00064418]
    - [0.00476669, 0.00280819, 0.00533299, 0.0133125, 0.00331673, 0.00216204, 0.0134572, 0.0012784, 0.00319079, 0.00232587,
      0.00185053, 0.0124514, 0.00678822, 0.00394603, 0.00284601, 0.00456246]
    candidates:
      stride-s8:
      - [0.0216451, 0.00674896, 0.00216241, 0.00216842, 0.00431963, 0.00198861, 0.00132413, 0.00223163, 0.000890357, 0.00688491,
        0.00413147, 0.00456437, 0.00478558, 0.00163401, 0.00765842, 0.00180703]
      - [0.0137768, 0.00342565, 0.00933839, 0.00889543, 0.000699585, 0.00131235, 0.00375932, 0.00514168, 0.00658195, 0.00205987,
        0.000623198, 0.00125473, 0.00726595, 0.00501741, 0.00462013, 0.00222063]
      - [0.00627959, 0.0012351, 0.00128645, 0.00978264, 0.0022, 0.0114987, 0.000353356, 0.0013784, 0.00437717, 0.00220477,
        0.000838791, 0.00123667, 0.00362755, 0.00135392, 0.00730961, 0.0029573]
      - [0.00187722, 0.00202507, 0.00453028, 0.00451639, 0.00178757, 0.012061, 0.00671534, 0.00754593, 0.0142747, 0.000463685,
        0.00133128, 0.00121765, 0.00361347, 0.00445493, 0.00396415, 0.00558174]
      - [0.00828644, 0.0104804, 0.0145927, 0.000509646, 0.00270875, 0.0119805, 0.000910235, 0.00424793, 0.0100624, 0.00172063,
        0.00648731, 0.0012213, 0.00572838, 0.00230799, 0.00599911, 0.0113566]
      - [0.00213577, 0.00552563, 0.0110846, 0.0133749, 0.00119747, 0.00326819, 0.0182298, 0.0172285, 0.00204463, 0.00280599,
        0.00680367, 0.0107563, 0.00544267, 0.00293983, 0.00381373, 0.00728474]
      - [0.00333342, 0.00123625, 0.00451051, 0.00100711, 0.00904608, 0.0033646, 0.00287781, 0.00528591, 0.00388386, 0.00302583,
        0.00197115, 0.00234463, 0.00191162, 0.0107445, 0.0102892, 0.00600403]
      - [0.00181332, 0.00420769, 0.00424646, 0.00207294, 0.00119433, 0.000871768, 0.0122593, 0.00106318, 0.00160459, 0.00347234,
        0.00272679, 0.00314022, 0.00411105, 0.0029448, 0.00467889, 0.00713623]
      - [0.00276157, 0.0033528, 0.00528358, 0.000968917, 0.00176682, 0.0046966, 0.00653404, 0.00453907, 0.00213923, 0.00310843,
        0.00578252, 0.00233226, 0.00454854, 0.00464845, 0.00499627, 0.00336598]
      - [0.00201504, 0.00279647, 0.0041869, 0.00423274, 0.00399316, 0.00295974, 0.000752617, 0.0100721, 0.00894986, 0.0012786,
        0.00977473, 0.024521, 0.00648258, 0.016717, 0.0179511, 0.00245624]
      - [0.00289848, 0.0129125, 0.00572901, 0.0038994, 0.000489524, 0.00226849, 0.00696892, 0.00944697, 0.00309555, 0.00320122,
        0.0137134, 0.00310535, 0.00869257, 0.000755489, 0.00164672, 0.000467044]
      - [0.00654193, 0.00648693, 0.00529843, 0.00704094, 0.00383503, 0.00416645, 0.00496249, 0.00181284, 0.00270957, 0.00634854,
        0.00319166, 0.00486287, 0.0156983, 0.00324724, 0.00261707, 0.00137017]
      - [0.00166405, 0.00280382, 0.00472925, 0.00197271, 0.00309272, 0.00277521, 0.021159, 0.00403796, 0.0208044, 0.00494682,
        0.0011074, 0.00199017, 0.00984091, 0.00169075, 0.00694796, 0.00462432]
      - [0.0075526, 0.00387044, 0.00566678, 0.00226307, 0.00173931, 0.00123695, 0.00336248, 0.00449535, 0.00626991, 0.0133048,
        0.00697908, 0.000990177, 0.00398554, 0.0093819, 0.00433119, 0.00237156]
      - [0.0148126, 0.00184229, 0.0122772, 0.00251687, 0.0101716, 0.00858611, 0.000977732, 0.00370488, 0.00653125, 0.00565105,
        0.00542862, 0.00254976, 0.0103387, 0.00143041, 0.00412123, 0.000925109]
      - [0.0056536, 0.00684446, 0.00376477, 0.000649632, 0.00951691, 0.00144713, 0.00372553, 0.00325159, 0.0037971, 0.00332174,
        0.00100453, 0.00234964, 0.00297757, 0.00208075, 0.00239215, 0.0229895]
      - [0.00682952, 0.0256736, 0.013292, 0.0100266, 0.00315015, 0.00206319, 0.00380396, 0.00773396, 0.0097936, 0.00215581,
        0.00131697, 0.00524748, 0.0104346, 0.00271007, 0.00289317, 0.00185495]
      - [0.00493034, 0.00149865, 0.00246406, 0.0054402, 0.00153606, 0.00110439, 0.00185642, 0.00309583, 0.00151546, 0.00711509,
        0.00566685, 0.00670571, 0.00211012, 0.00708687, 0.00740942, 0.00513462]
      - [0.00554641, 0.00603802, 0.00752645, 0.00435258, 0.00452929, 0.00670601, 0.00262642, 0.00630966, 0.00457934, 0.00389738,
        0.00660722, 0.00916437, 0.00105258, 0.000943864, 0.00607068, 0.00678649]
      - [0.00489705, 0.0023369, 0.00298441, 0.00378289, 0.0124387, 0.00456121, 0.00231566, 0.00197162, 0.00661955, 0.00275586,
        0.00534761, 0.00228188, 0.00853569, 0.00451888, 0.00622047, 0.00198998]
      - [0.00437204, 0.00159616, 0.00466377, 0.00508723, 0.00139902, 0.00315199, 0.00305459, 0.00195813, 0.013504, 0.00191929,
        0.00715395, 0.00150084, 0.00659216, 0.00100903, 0.00203644, 0.00704517]
      - [0.00205961, 0.0026424, 0.00290074, 0.00684031, 0.0026952, 0.00324009, 0.00217721, 0.00267361, 0.00947016, 0.00500765,
        0.00188902, 0.0217964, 0.00809818, 0.00660056, 0.00925452, 0.00429442]
      - [0.00293338, 0.00121508, 0.0164726, 0.00189223, 0.00409472, 0.00349309, 0.0200802, 0.00359139, 0.00353167, 0.00577569,
        0.00302083, 0.00358596, 0.00483032, 0.0113264, 0.00365402, 0.00064418]
      - [0.00476669, 0.00280819, 0.00533299, 0.0133125, 0.00331673, 0.00216204, 0.0134572, 0.0012784, 0.00319079, 0.00232587,
        0.00185053, 0.0124514, 0.00678822, 0.00394603, 0.00284601, 0.00456246]
      stride-s16:
      - [0.0615035, 0.0215809, 0.00749322, 0.00739675, 0.0139778, 0.00681306, 0.00449809, 0.00719688, 0.00310169, 0.0220653,
        0.013788, 0.014498, 0.0152537, 0.0055508, 0.0253648, 0.00630144]
      - [0.0422942, 0.0116144, 0.0293776, 0.0281224, 0.0024806, 0.00462193, 0.0127588, 0.0171304, 0.0214763, 0.00719902, 0.00216679,
        0.00441563, 0.0231344, 0.0170573, 0.0152224, 0.00779915]
      - [0.0213099, 0.00419734, 0.0045302, 0.0317012, 0.00755415, 0.036152, 0.00121631, 0.004887, 0.01475, 0.00767043, 0.00297177,
        0.0044053, 0.0124405, 0.00466235, 0.0249408, 0.00997945]
      - [0.00653794, 0.00722865, 0.0144462, 0.015218, 0.00626047, 0.0393803, 0.0219737, 0.023385, 0.0452266, 0.00158031, 0.00453183,
        0.00419631, 0.0125431, 0.0156251, 0.0133485, 0.0179609]
      - [0.0274296, 0.0328527, 0.0484681, 0.00177982, 0.00957129, 0.0391659, 0.00320489, 0.0145823, 0.032981, 0.00601544,
        0.0217655, 0.00429731, 0.0194145, 0.00824266, 0.0197626, 0.0367187]
      - [0.00745098, 0.0189805, 0.0354878, 0.0415327, 0.00426882, 0.0114612, 0.0567999, 0.0522368, 0.00695226, 0.00984152,
        0.0225087, 0.0341822, 0.0182689, 0.0103024, 0.0133769, 0.0243483]
      - [0.0115201, 0.00437635, 0.0150251, 0.00357194, 0.0294129, 0.011727, 0.0100053, 0.0175489, 0.0128388, 0.0106609, 0.00704325,
        0.0081013, 0.00667717, 0.0335155, 0.0325465, 0.0194994]
      - [0.00643403, 0.0145402, 0.0143085, 0.00746893, 0.00420504, 0.00307593, 0.0389995, 0.00367159, 0.00575888, 0.0122235,
        0.00946693, 0.0107044, 0.0137885, 0.0101741, 0.0158939, 0.0241275]
      - [0.00957903, 0.011277, 0.0177439, 0.00336466, 0.00628598, 0.0161053, 0.0217015, 0.0155195, 0.00738214, 0.0107743,
        0.0198805, 0.0081106, 0.015303, 0.0152861, 0.0171053, 0.0119679]
      - [0.00696451, 0.00962462, 0.014427, 0.0139135, 0.0138989, 0.0101301, 0.00248317, 0.031846, 0.0289621, 0.00451854, 0.0328151,
        0.0730781, 0.0211093, 0.0512745, 0.0528865, 0.00866553]
      - [0.00981743, 0.0405814, 0.0196061, 0.0134041, 0.00163738, 0.00796018, 0.0228899, 0.0305143, 0.0106361, 0.0112374,
        0.0434159, 0.0107582, 0.0283141, 0.00264915, 0.0057965, 0.00162009]
      - [0.0211202, 0.0219053, 0.017724, 0.0229265, 0.0131986, 0.0141417, 0.017091, 0.00645055, 0.00912291, 0.022017, 0.0111567,
        0.0168012, 0.0485076, 0.011171, 0.00913968, 0.00474663]
      - [0.00580346, 0.00973942, 0.0162992, 0.00709723, 0.0104194, 0.00948342, 0.0664634, 0.0136494, 0.0625987, 0.0169934,
        0.00391341, 0.00697622, 0.0318317, 0.00606505, 0.0236161, 0.0156069]
      - [0.0254511, 0.0126819, 0.0189048, 0.00762644, 0.00614071, 0.00441113, 0.011859, 0.015278, 0.0208364, 0.0428012, 0.0231526,
        0.00356561, 0.0137462, 0.0299512, 0.0149932, 0.00811238]
      - [0.0464884, 0.00649655, 0.0393548, 0.00871673, 0.0322726, 0.0285867, 0.00345356, 0.0126308, 0.0222505, 0.0192031,
        0.018482, 0.00896487, 0.0325639, 0.00514312, 0.0121825, 0.00315968]
      - [0.0188506, 0.0219351, 0.0131524, 0.00223846, 0.0320019, 0.00505577, 0.0125745, 0.0113235, 0.0131462, 0.0116227, 0.0035641,
        0.00845579, 0.0102964, 0.00724427, 0.00853632, 0.0666027]
      - [0.0230373, 0.076275, 0.0424722, 0.0332211, 0.0104754, 0.00728291, 0.0132075, 0.0253499, 0.0309583, 0.00749965, 0.00457445,
        0.0178209, 0.033602, 0.00942297, 0.00992689, 0.00651423]
      - [0.0164011, 0.00530865, 0.00859947, 0.0178177, 0.00544505, 0.0039577, 0.00678413, 0.0109568, 0.00510019, 0.0241108,
        0.0191475, 0.0217146, 0.00741679, 0.0230277, 0.0240599, 0.016984]
      - [0.0178734, 0.0197341, 0.0250177, 0.0151147, 0.015282, 0.0231866, 0.009113, 0.0213267, 0.0156418, 0.0132686, 0.021868,
        0.0294811, 0.00376896, 0.00341253, 0.0202256, 0.0230099]
      - [0.0167665, 0.00823004, 0.010438, 0.013236, 0.0391664, 0.0153515, 0.00781354, 0.00691631, 0.0226886, 0.00976896, 0.0183913,
        0.0077483, 0.0287969, 0.0152951, 0.0217548, 0.0070642]
      - [0.0149526, 0.00568803, 0.0156643, 0.0171573, 0.0049963, 0.0107565, 0.0105869, 0.00690446, 0.0424652, 0.00674931,
        0.0226769, 0.00527287, 0.0220218, 0.00359509, 0.00705976, 0.0240471]
      - [0.00727149, 0.00929225, 0.0103714, 0.0224193, 0.0092423, 0.0110288, 0.00757045, 0.0094828, 0.0313223, 0.016613, 0.00674193,
        0.0611996, 0.0268563, 0.0218822, 0.03112, 0.014125]
      - [0.0102573, 0.00421019, 0.0506324, 0.0068362, 0.0137249, 0.0121678, 0.0578531, 0.0124129, 0.0119624, 0.0191953, 0.00989507,
        0.0124793, 0.0163442, 0.0380269, 0.0125876, 0.00218226]
      - [0.0162297, 0.00867154, 0.0181357, 0.0428429, 0.0115294, 0.00765312, 0.0441491, 0.00448688, 0.0112034, 0.00808848,
        0.00666676, 0.0398205, 0.0226245, 0.0131815, 0.00986401, 0.0156288]
      stride-s32:
      - [0.137808, 0.054414, 0.0210047, 0.0202051, 0.0360302, 0.0187362, 0.0125816, 0.0186363, 0.00895066, 0.0556581, 0.0365798,
        0.0364981, 0.0383918, 0.0153299, 0.0658255, 0.0178357]
      - [0.101968, 0.0309864, 0.0727606, 0.0692967, 0.00734686, 0.0134208, 0.0345244, 0.045527, 0.0557072, 0.0202515, 0.00650752,
        0.0125266, 0.0589083, 0.0464146, 0.0396154, 0.0222126]
      - [0.0574458, 0.0119342, 0.0129766, 0.081602, 0.021083, 0.0890464, 0.00365674, 0.0141569, 0.0397888, 0.0212796, 0.00868879,
        0.0128382, 0.0338974, 0.013066, 0.0678012, 0.0268839]
      - [0.0184082, 0.0213711, 0.0367815, 0.0410887, 0.0180994, 0.101856, 0.0569786, 0.0569799, 0.112347, 0.00472721, 0.0126275,
        0.0118055, 0.0347882, 0.0440254, 0.0359207, 0.0457449]
      - [0.0715628, 0.0811882, 0.125416, 0.00530228, 0.0272122, 0.100484, 0.00944259, 0.0399965, 0.0853236, 0.0172126, 0.058322,
        0.0124979, 0.0520071, 0.0241452, 0.0516376, 0.0927045]
      - [0.0208622, 0.0513271, 0.0894375, 0.100904, 0.012547, 0.0326586, 0.139627, 0.123949, 0.0191931, 0.027765, 0.0591553,
        0.0858713, 0.0491183, 0.0288213, 0.0373534, 0.0639358]
      - [0.0315452, 0.0127539, 0.0400389, 0.0102232, 0.0748652, 0.0330161, 0.0279791, 0.0462993, 0.0335372, 0.0300125, 0.0202045,
        0.0227079, 0.0190308, 0.0819688, 0.0804382, 0.0503399]
      - [0.0187502, 0.039777, 0.0380488, 0.0217572, 0.01243, 0.00911661, 0.0970189, 0.0107053, 0.0168573, 0.0346733, 0.0261507,
        0.0289304, 0.0369091, 0.0280956, 0.0431004, 0.0644717]
      - [0.0265644, 0.0298771, 0.0475823, 0.0098764, 0.0180253, 0.0439517, 0.0576484, 0.0424587, 0.0205406, 0.0297663, 0.0543787,
        0.0225985, 0.040947, 0.040016, 0.0467959, 0.0342671]
      - [0.0195154, 0.0265379, 0.0397943, 0.0363614, 0.0384176, 0.0278134, 0.00704803, 0.0791795, 0.0747287, 0.0130069, 0.087017,
        0.170952, 0.0545473, 0.12339, 0.122063, 0.0244418]
      - [0.0265647, 0.100573, 0.0536403, 0.0365199, 0.00497681, 0.0224826, 0.0597277, 0.0773573, 0.0294818, 0.031428, 0.108438,
        0.0298785, 0.0726866, 0.00792483, 0.0167903, 0.00497361]
      - [0.0532484, 0.0592029, 0.0471116, 0.0593566, 0.0359377, 0.0381164, 0.0471703, 0.0186753, 0.0246906, 0.0603848, 0.0314699,
        0.0460727, 0.117781, 0.0304134, 0.0255979, 0.0135789]
      - [0.0164678, 0.0270193, 0.0454146, 0.0206213, 0.0279904, 0.0261087, 0.162931, 0.0375267, 0.146753, 0.0461052, 0.0112148,
        0.0200811, 0.0816314, 0.0174402, 0.0640889, 0.0418797]
      - [0.0678515, 0.0331928, 0.0497924, 0.0205572, 0.0176837, 0.0128709, 0.0332948, 0.041003, 0.0549947, 0.108244, 0.0612368,
        0.0106157, 0.0379099, 0.0753309, 0.0411177, 0.0224492]
      - [0.114593, 0.0183704, 0.0997077, 0.0239042, 0.0810752, 0.075182, 0.0100696, 0.0345754, 0.0598007, 0.0518686, 0.0498394,
        0.0257653, 0.0804055, 0.0151044, 0.0296903, 0.00910983]
      - [0.0499213, 0.0552451, 0.0364493, 0.00644414, 0.0853589, 0.0144923, 0.0341521, 0.0316896, 0.0359147, 0.0323234, 0.0104155,
        0.0244289, 0.0286124, 0.0203063, 0.0247594, 0.150884]
      - [0.0615807, 0.177986, 0.105651, 0.0868682, 0.0280745, 0.0207651, 0.0368805, 0.0659081, 0.0770356, 0.0210035, 0.0131235,
        0.0478338, 0.0849601, 0.0269218, 0.0273712, 0.0185063]
      - [0.0434192, 0.0153081, 0.0240806, 0.0464816, 0.0156169, 0.0116732, 0.0197356, 0.0311037, 0.0138394, 0.064786, 0.0510935,
        0.0556121, 0.0209909, 0.0585883, 0.0618734, 0.0445687]
      - [0.0459299, 0.0512713, 0.0659463, 0.0419402, 0.0414222, 0.0638129, 0.0255475, 0.0572634, 0.0425054, 0.0359427, 0.0574839,
        0.0751762, 0.0111089, 0.010191, 0.0531894, 0.0619121]
      - [0.045252, 0.0239245, 0.0293642, 0.0369786, 0.0973433, 0.0412755, 0.0210428, 0.0192543, 0.0615045, 0.0275351, 0.0504797,
        0.0212132, 0.0767176, 0.0411195, 0.0611417, 0.0203002]
      - [0.0407873, 0.0162369, 0.04167, 0.0459091, 0.0144842, 0.0297584, 0.0293563, 0.0193634, 0.104554, 0.0191688, 0.0564596,
        0.0153061, 0.0582616, 0.0103935, 0.0196623, 0.0653083]
      - [0.0209662, 0.0261596, 0.0297835, 0.0586558, 0.0254852, 0.0299281, 0.0214083, 0.0271935, 0.0819931, 0.0437538, 0.019813,
        0.1339, 0.0703015, 0.0570977, 0.0825952, 0.0368932]
      - [0.029226, 0.0122085, 0.121885, 0.0201683, 0.0366742, 0.0338414, 0.131728, 0.0344397, 0.0325107, 0.0505876, 0.0260185,
        0.0347976, 0.0436587, 0.100526, 0.0346772, 0.00633076]
      - [0.0437848, 0.0219936, 0.0491458, 0.108131, 0.0325334, 0.0218408, 0.114447, 0.0127537, 0.0316255, 0.0225213, 0.0196685,
        0.0998627, 0.0600982, 0.0349322, 0.0275174, 0.0429508]
      stride-s64:
      - [0.250126, 0.109965, 0.04681, 0.0443549, 0.0743436, 0.0411462, 0.0282401, 0.0393549, 0.0209446, 0.111717, 0.0768403,
        0.0738511, 0.076859, 0.0341505, 0.13625, 0.0403936]
      - [0.196187, 0.0668739, 0.14427, 0.136645, 0.0173109, 0.0313242, 0.075432, 0.095533, 0.114796, 0.0458, 0.01592, 0.0286947,
        0.11991, 0.0989403, 0.0823019, 0.0512164]
      - [0.123962, 0.0276429, 0.0297913, 0.168199, 0.0471362, 0.174991, 0.0091249, 0.0334776, 0.0866366, 0.0472801, 0.0207667,
        0.0306567, 0.0738009, 0.0294372, 0.146339, 0.0574783]
      - [0.0417917, 0.0498742, 0.0758363, 0.0893083, 0.0419685, 0.208984, 0.118156, 0.111831, 0.22294, 0.0116311, 0.0287115,
        0.0266371, 0.077476, 0.0991109, 0.0768225, 0.0938793]
      - [0.149556, 0.161224, 0.259468, 0.0128528, 0.062073, 0.204716, 0.0223735, 0.0877791, 0.176001, 0.0395948, 0.124863,
        0.0290376, 0.111094, 0.0575584, 0.107079, 0.18746]
      - [0.0470637, 0.111658, 0.179245, 0.196016, 0.0296288, 0.0741925, 0.273874, 0.235789, 0.0430319, 0.0623334, 0.124724,
        0.172264, 0.106159, 0.0646742, 0.0828636, 0.13366]
      - [0.0686591, 0.0300107, 0.0847514, 0.0240902, 0.151725, 0.0745527, 0.062567, 0.0972703, 0.0706771, 0.0681494, 0.0465017,
        0.0510379, 0.0432765, 0.160102, 0.158975, 0.10364]
      - [0.0442122, 0.0876348, 0.0811316, 0.0510284, 0.0298751, 0.021938, 0.194169, 0.0255524, 0.0399498, 0.0791955, 0.0578983,
        0.0630718, 0.0792363, 0.0625041, 0.0929732, 0.13671]
      - [0.0589421, 0.063897, 0.101601, 0.023607, 0.041661, 0.0960034, 0.120639, 0.0929059, 0.0465893, 0.0656196, 0.11871,
        0.0509599, 0.0876408, 0.0835001, 0.102072, 0.0784373]
      - [0.0435947, 0.0586763, 0.0880085, 0.0760567, 0.0848601, 0.0612267, 0.0166487, 0.157785, 0.153993, 0.0302402, 0.184323,
        0.321286, 0.112018, 0.239214, 0.227755, 0.0555305]
      - [0.0582165, 0.200084, 0.116533, 0.0795392, 0.0121835, 0.0511414, 0.124204, 0.157443, 0.0651737, 0.0715216, 0.216649,
        0.0663205, 0.148784, 0.0193201, 0.0395279, 0.0122759]
      - [0.107592, 0.12703, 0.0998997, 0.122597, 0.0785773, 0.0825824, 0.104425, 0.0436598, 0.0536924, 0.131539, 0.071449,
        0.100701, 0.22852, 0.0668652, 0.0570433, 0.031397]
      - [0.0375208, 0.0599259, 0.10067, 0.0482946, 0.0604183, 0.0584318, 0.316431, 0.0822484, 0.27524, 0.100671, 0.0261041,
        0.0458659, 0.166424, 0.0403443, 0.138143, 0.0902081]
      - [0.144597, 0.0693799, 0.104355, 0.0450549, 0.0405297, 0.0303885, 0.0752654, 0.0877632, 0.115567, 0.218819, 0.129455,
        0.0256827, 0.0833892, 0.15038, 0.0892929, 0.0496411]
      - [0.224797, 0.0415727, 0.201747, 0.0526188, 0.162337, 0.15824, 0.0238861, 0.0758452, 0.128443, 0.111584, 0.107388,
        0.0595914, 0.159288, 0.0355976, 0.0605877, 0.0216779]
      - [0.10515, 0.111245, 0.0811684, 0.015343, 0.180655, 0.0340926, 0.0737424, 0.0708592, 0.0778316, 0.0727185, 0.0248159,
        0.0571766, 0.064611, 0.0457216, 0.057484, 0.274809]
      - [0.13049, 0.332414, 0.20904, 0.180122, 0.0601438, 0.0478235, 0.081995, 0.137168, 0.153628, 0.0472559, 0.0301916, 0.1023,
        0.172031, 0.0612626, 0.0601763, 0.0421047]
      - [0.0918174, 0.0353432, 0.0541187, 0.0970821, 0.0359816, 0.0279085, 0.0465529, 0.0712345, 0.0306348, 0.13904, 0.10911,
        0.113469, 0.0483999, 0.119657, 0.127026, 0.0931218]
      - [0.0943958, 0.107663, 0.139482, 0.0931802, 0.0897204, 0.140541, 0.0570037, 0.122874, 0.0918823, 0.0779435, 0.120192,
        0.151901, 0.0266573, 0.0248676, 0.11125, 0.133686]
      - [0.0973878, 0.0551906, 0.0658574, 0.0827696, 0.195228, 0.0882492, 0.0461245, 0.0435061, 0.132762, 0.0621239, 0.1115,
        0.0468802, 0.162495, 0.0889337, 0.136451, 0.0468528]
      - [0.0886922, 0.0375028, 0.088259, 0.0981384, 0.0340163, 0.0661787, 0.0649601, 0.0437972, 0.204296, 0.0437959, 0.112879,
        0.0358975, 0.123424, 0.0242483, 0.0441928, 0.141077]
      - [0.0488521, 0.0592806, 0.0690431, 0.122346, 0.0563839, 0.0656282, 0.0480739, 0.0622311, 0.170521, 0.0920612, 0.0467952,
        0.237336, 0.146518, 0.119407, 0.175171, 0.0770793]
      - [0.0673227, 0.0284528, 0.234912, 0.0483473, 0.079322, 0.075588, 0.242935, 0.0764911, 0.0703862, 0.106731, 0.0547137,
        0.0769052, 0.0929544, 0.211929, 0.0765776, 0.015204]
      - [0.0951922, 0.0459671, 0.106728, 0.218734, 0.0731339, 0.0499919, 0.235783, 0.029417, 0.0710453, 0.0511743, 0.0469984,
        0.199557, 0.125771, 0.0741436, 0.0612751, 0.0943997]
      stride-s128:
      - [0.376233, 0.179221, 0.082956, 0.07799, 0.123735, 0.0718237, 0.0514115, 0.0673616, 0.0388528, 0.181019, 0.130384,
        0.121398, 0.125005, 0.0601698, 0.225161, 0.0729761]
      - [0.307437, 0.113892, 0.232655, 0.219416, 0.0327437, 0.0582039, 0.131587, 0.162164, 0.189504, 0.0822332, 0.0310881,
        0.0529773, 0.197327, 0.169797, 0.137427, 0.0936517]
      - [0.214001, 0.0513166, 0.054309, 0.279462, 0.0847865, 0.279145, 0.0180526, 0.0625951, 0.150997, 0.0837253, 0.0394926,
        0.0575838, 0.12888, 0.0531166, 0.252519, 0.0988123]
      - [0.0757163, 0.0925417, 0.126751, 0.155141, 0.0775697, 0.345438, 0.19694, 0.178334, 0.359485, 0.0228801, 0.0522278,
        0.0483315, 0.137163, 0.176969, 0.132119, 0.155213]
      - [0.250753, 0.260377, 0.431613, 0.0249215, 0.112444, 0.335873, 0.0423906, 0.153589, 0.291995, 0.0720414, 0.213727,
        0.0541053, 0.191653, 0.107947, 0.178673, 0.307224]
      - [0.0844104, 0.193433, 0.289367, 0.310536, 0.0557093, 0.134646, 0.436684, 0.364787, 0.0774131, 0.111173, 0.210949,
        0.281562, 0.183647, 0.116216, 0.145861, 0.225239]
      - [0.119727, 0.0564466, 0.143805, 0.0451457, 0.247666, 0.133075, 0.111884, 0.165128, 0.119959, 0.122153, 0.0853197,
        0.0912699, 0.0790539, 0.25448, 0.254941, 0.172554]
      - [0.0830299, 0.15322, 0.139472, 0.0947336, 0.0569009, 0.0422938, 0.315697, 0.048839, 0.0752381, 0.143426, 0.102102,
        0.110535, 0.136303, 0.110552, 0.160894, 0.231969]
      - [0.104281, 0.109499, 0.174736, 0.045143, 0.0764097, 0.167243, 0.20408, 0.161998, 0.0839047, 0.11547, 0.206542, 0.0912897,
        0.150022, 0.141547, 0.178184, 0.141893]
      - [0.0779106, 0.103859, 0.155367, 0.128533, 0.150216, 0.107422, 0.03111, 0.254282, 0.256563, 0.0561121, 0.312804, 0.497846,
        0.186416, 0.379394, 0.349246, 0.100045]
      - [0.102472, 0.323581, 0.203635, 0.138907, 0.0241416, 0.0924058, 0.20875, 0.25874, 0.114983, 0.12892, 0.350855, 0.11798,
        0.245941, 0.0377306, 0.0740537, 0.0240973]
      - [0.176223, 0.217984, 0.170632, 0.204903, 0.137598, 0.143145, 0.183377, 0.0823231, 0.0933871, 0.22761, 0.128195, 0.175515,
        0.359676, 0.117176, 0.102347, 0.0586407]
      - [0.067764, 0.106403, 0.177907, 0.089786, 0.10472, 0.104096, 0.499991, 0.144592, 0.425434, 0.176082, 0.048343, 0.0837965,
        0.273678, 0.0742027, 0.238712, 0.155932]
      - [0.247548, 0.116947, 0.177103, 0.078604, 0.0742208, 0.0569376, 0.135658, 0.150636, 0.195025, 0.357216, 0.218628, 0.0496095,
        0.147246, 0.24402, 0.155731, 0.0876464]
      - [0.360033, 0.0755819, 0.330125, 0.0932672, 0.264813, 0.265487, 0.0449987, 0.132527, 0.220221, 0.192707, 0.185907,
        0.108277, 0.256455, 0.0668236, 0.102602, 0.0414351]
      - [0.17877, 0.182731, 0.143771, 0.0290732, 0.30584, 0.0630504, 0.128334, 0.126645, 0.135443, 0.130059, 0.0467474, 0.105293,
        0.115924, 0.08286, 0.10571, 0.411309]
      - [0.22217, 0.505871, 0.335282, 0.301478, 0.103849, 0.0877366, 0.145346, 0.229864, 0.249537, 0.0854175, 0.0553423, 0.176652,
        0.281923, 0.111566, 0.106458, 0.0763358]
      - [0.156916, 0.0656934, 0.097092, 0.16335, 0.0657481, 0.0537026, 0.087214, 0.128728, 0.0546336, 0.240904, 0.186984,
        0.186665, 0.0887554, 0.197117, 0.210814, 0.157177]
      - [0.156749, 0.182013, 0.236116, 0.165199, 0.156147, 0.245921, 0.101358, 0.210271, 0.15904, 0.135329, 0.202006, 0.249158,
        0.0504917, 0.0481946, 0.186647, 0.230119]
      - [0.167467, 0.101308, 0.117447, 0.147115, 0.318033, 0.152017, 0.0808136, 0.0787711, 0.229374, 0.112026, 0.196971, 0.0833649,
        0.276905, 0.153609, 0.242842, 0.0858705]
      - [0.155095, 0.0686838, 0.150774, 0.167952, 0.0635531, 0.117351, 0.114566, 0.0788067, 0.325205, 0.0794141, 0.18293,
        0.0671297, 0.210058, 0.0448595, 0.0792307, 0.244908]
      - [0.0900509, 0.10628, 0.12656, 0.20821, 0.0998132, 0.115455, 0.0864929, 0.113103, 0.284679, 0.156182, 0.0873248, 0.34966,
        0.246434, 0.201194, 0.29745, 0.130593]
      - [0.122905, 0.0531008, 0.371392, 0.0916136, 0.137362, 0.133537, 0.370851, 0.136859, 0.122259, 0.180401, 0.0934911,
        0.13634, 0.15889, 0.35909, 0.134598, 0.0292585]
      - [0.165144, 0.0803693, 0.184731, 0.357007, 0.131311, 0.0903184, 0.392727, 0.0542988, 0.127334, 0.091753, 0.0886581,
        0.322264, 0.213245, 0.126016, 0.108975, 0.165543]
      stride-s256:
      - [0.485766, 0.244554, 0.12001, 0.11213, 0.172109, 0.103177, 0.0759153, 0.0958467, 0.0581696, 0.246503, 0.183555, 0.167133,
        0.170839, 0.0872656, 0.311005, 0.10748]
      - [0.408362, 0.160937, 0.314976, 0.297078, 0.0501215, 0.0879553, 0.18878, 0.228214, 0.261118, 0.121006, 0.0486157, 0.0793933,
        0.272395, 0.239683, 0.190664, 0.139249]
      - [0.303131, 0.0771927, 0.0807124, 0.387152, 0.123934, 0.375314, 0.0287272, 0.0949138, 0.21748, 0.121979, 0.0604204,
        0.0881128, 0.18435, 0.0782591, 0.3586, 0.14052]
      - [0.111537, 0.139146, 0.177298, 0.221974, 0.116917, 0.477591, 0.273095, 0.241021, 0.486034, 0.0361385, 0.0773932, 0.0713646,
        0.199667, 0.25712, 0.187596, 0.214563]
      - [0.350296, 0.354337, 0.594719, 0.0388906, 0.166022, 0.460894, 0.0651329, 0.222359, 0.403167, 0.107225, 0.303012, 0.0813845,
        0.27058, 0.163115, 0.248946, 0.420914]
      - [0.1243, 0.276611, 0.391355, 0.418867, 0.0849981, 0.198374, 0.586236, 0.479751, 0.113914, 0.162751, 0.296146, 0.386175,
        0.262874, 0.170637, 0.210908, 0.315022]
      - [0.171749, 0.085455, 0.202843, 0.0687704, 0.337696, 0.194921, 0.164012, 0.231985, 0.169579, 0.179087, 0.127512, 0.133721,
        0.116535, 0.341763, 0.344267, 0.239648]
      - [0.125463, 0.221599, 0.198394, 0.142402, 0.0870847, 0.0658188, 0.431208, 0.0753359, 0.114327, 0.211301, 0.148648,
        0.160156, 0.193972, 0.161118, 0.228688, 0.326639]
      - [0.15173, 0.15655, 0.24759, 0.0696652, 0.11447, 0.240283, 0.286472, 0.232156, 0.124326, 0.167178, 0.296698, 0.133837,
        0.213653, 0.198447, 0.255855, 0.209038]
      - [0.114138, 0.151656, 0.225981, 0.180762, 0.218047, 0.155395, 0.047098, 0.344318, 0.356738, 0.0849344, 0.439997, 0.655916,
        0.259147, 0.509503, 0.458311, 0.147546]
      - [0.148205, 0.441286, 0.292725, 0.199137, 0.0383744, 0.136647, 0.291783, 0.354869, 0.165911, 0.18976, 0.477013, 0.17242,
        0.339375, 0.0593975, 0.112855, 0.0378238]
      - [0.241973, 0.310067, 0.240804, 0.285359, 0.198063, 0.205512, 0.2652, 0.124663, 0.133984, 0.324247, 0.188041, 0.251891,
        0.47835, 0.16942, 0.149385, 0.0881778]
      - [0.100485, 0.154499, 0.257838, 0.135692, 0.150685, 0.152256, 0.666787, 0.20917, 0.558565, 0.252985, 0.0727909, 0.124452,
        0.378058, 0.11121, 0.339654, 0.22217]
      - [0.350418, 0.164209, 0.248745, 0.113157, 0.110248, 0.0854948, 0.199081, 0.214508, 0.273156, 0.488291, 0.306542, 0.0771307,
        0.214553, 0.332393, 0.222847, 0.127343]
      - [0.484418, 0.111767, 0.452515, 0.135717, 0.361916, 0.371643, 0.0684865, 0.190943, 0.312282, 0.274379, 0.264774, 0.160343,
        0.347364, 0.101425, 0.145831, 0.0636289]
      - [0.25221, 0.252023, 0.209665, 0.044812, 0.427549, 0.0945741, 0.183643, 0.18416, 0.194408, 0.190129, 0.0714968, 0.157961,
        0.170193, 0.122168, 0.157647, 0.530388]
      - [0.311615, 0.658752, 0.452152, 0.420267, 0.148015, 0.130347, 0.211584, 0.32096, 0.339425, 0.12653, 0.0821622, 0.251275,
        0.386017, 0.165284, 0.1546, 0.113934]
      - [0.221244, 0.0989641, 0.142642, 0.229048, 0.0985745, 0.082514, 0.132039, 0.190173, 0.0796493, 0.342944, 0.264772,
        0.25657, 0.132562, 0.270431, 0.292122, 0.221538]
      - [0.217955, 0.256208, 0.332144, 0.239814, 0.225022, 0.354731, 0.147011, 0.298375, 0.227596, 0.193744, 0.281791, 0.342907,
        0.0773006, 0.0757308, 0.25968, 0.327381]
      - [0.237595, 0.151315, 0.171222, 0.214397, 0.435836, 0.21684, 0.116909, 0.116798, 0.327668, 0.164118, 0.285929, 0.122121,
        0.391127, 0.219162, 0.352663, 0.128465]
      - [0.223175, 0.10277, 0.213001, 0.237875, 0.0965082, 0.170585, 0.166186, 0.116265, 0.435848, 0.118263, 0.249847, 0.101298,
        0.297284, 0.0676378, 0.116801, 0.350305]
      - [0.135916, 0.157279, 0.18847, 0.293219, 0.14526, 0.166254, 0.12674, 0.167587, 0.395191, 0.220014, 0.132188, 0.44633,
        0.343454, 0.2817, 0.417859, 0.183346]
      - [0.182557, 0.080123, 0.499646, 0.140174, 0.196773, 0.194387, 0.484896, 0.200377, 0.175802, 0.252463, 0.132217, 0.197967,
        0.223526, 0.505559, 0.195574, 0.0450866]
      - [0.237244, 0.116628, 0.264198, 0.487085, 0.193075, 0.133123, 0.54503, 0.0811658, 0.186198, 0.13484, 0.135295, 0.436731,
        0.298784, 0.177603, 0.15853, 0.23958]
      qprobe_topk-s18:
      - [0.0375563, 0.0173371, 0.0113226, 0.0180221, 0.0178285, 0.0147684, 0.0129881, 0.013005, 0.0110475, 0.0167533, 0.0184162,
        0.0200632, 0.0134519, 0.0142154, 0.0275955, 0.015038]
      - [0.0307455, 0.0142888, 0.0267863, 0.0238204, 0.00669631, 0.0114158, 0.01466, 0.0235379, 0.0144795, 0.00919028, 0.00555154,
        0.0106519, 0.0230809, 0.0190722, 0.0171013, 0.0158589]
      - [0.0240666, 0.00926473, 0.00795203, 0.0296491, 0.011083, 0.026722, 0.00856737, 0.0147896, 0.0217018, 0.0139792, 0.0134558,
        0.0127806, 0.0104919, 0.0103036, 0.0229459, 0.0119747]
      - [0.0136453, 0.0188004, 0.0190196, 0.0280935, 0.0141555, 0.0339222, 0.0186672, 0.0214349, 0.0360498, 0.0108233, 0.0129478,
        0.0167889, 0.0180156, 0.0158382, 0.0173375, 0.0170104]
      - [0.0262225, 0.0267659, 0.0293037, 0.00906988, 0.0184784, 0.0280296, 0.0116882, 0.0194317, 0.0312008, 0.0107579, 0.0247886,
        0.0137545, 0.0195967, 0.0223233, 0.0155393, 0.0295141]
      - [0.0137031, 0.0191995, 0.0217669, 0.0221304, 0.0143338, 0.0240654, 0.0385305, 0.0235033, 0.0121949, 0.0143587, 0.0193582,
        0.0336332, 0.0197282, 0.0155857, 0.0137323, 0.0230837]
      - [0.0122151, 0.0141713, 0.0174854, 0.0101077, 0.0224721, 0.0163856, 0.0144297, 0.0184625, 0.0120942, 0.0233106, 0.0136485,
        0.0164775, 0.0113826, 0.0288406, 0.0313286, 0.017724]
      - [0.0157749, 0.0151633, 0.0193189, 0.0125737, 0.0145306, 0.0125534, 0.033477, 0.0203629, 0.0116778, 0.024532, 0.0122118,
        0.0163049, 0.013367, 0.0182636, 0.0119074, 0.0209795]
      - [0.0161007, 0.0143521, 0.0251197, 0.0138383, 0.0131013, 0.0173895, 0.021643, 0.0231744, 0.0154213, 0.0172741, 0.0206279,
        0.0141495, 0.0150455, 0.0190278, 0.0152532, 0.015791]
      - [0.0114127, 0.0150469, 0.0158649, 0.018256, 0.0147603, 0.0131782, 0.0175134, 0.0263395, 0.0231879, 0.0132668, 0.0285308,
        0.0421807, 0.0198271, 0.0349756, 0.0369274, 0.0172022]
      - [0.0183801, 0.0375577, 0.0206877, 0.0142118, 0.0149331, 0.0132992, 0.0215538, 0.0237871, 0.0153085, 0.0180695, 0.0331968,
        0.0159806, 0.0211963, 0.0110773, 0.0122415, 0.00599935]
      - [0.0193208, 0.0313456, 0.017235, 0.0247972, 0.0145585, 0.0208977, 0.0159542, 0.0174112, 0.0143513, 0.017368, 0.0149765,
        0.0155079, 0.02969, 0.0144455, 0.0156338, 0.0121241]
      - [0.0116747, 0.0153475, 0.0196566, 0.011582, 0.0150974, 0.0209199, 0.0333883, 0.0176102, 0.0326302, 0.0163744, 0.0157606,
        0.0152501, 0.0236675, 0.0115015, 0.0181162, 0.0183177]
      - [0.021123, 0.0167856, 0.0179285, 0.0116729, 0.0126225, 0.00855402, 0.0184125, 0.0186747, 0.0235848, 0.0343387, 0.0228913,
        0.0129784, 0.0187336, 0.0226969, 0.0152652, 0.0110767]
      - [0.0319487, 0.0115203, 0.0260411, 0.0141721, 0.0240015, 0.029355, 0.0142024, 0.0161185, 0.0187728, 0.0208926, 0.0139265,
        0.0221276, 0.0244702, 0.016443, 0.0140349, 0.0152917]
      - [0.0194563, 0.0184545, 0.0228158, 0.0146096, 0.0290691, 0.0138975, 0.0156533, 0.0100782, 0.0125069, 0.0181084, 0.0109149,
        0.0177178, 0.021173, 0.0136484, 0.0145123, 0.0386227]
      - [0.0164978, 0.030658, 0.0188522, 0.0253276, 0.0138745, 0.0135594, 0.0113505, 0.0198108, 0.0205808, 0.0119194, 0.015251,
        0.0186304, 0.0238664, 0.0163203, 0.0151708, 0.0135054]
      - [0.0275342, 0.0114045, 0.0147119, 0.0174171, 0.0130349, 0.0109217, 0.0120209, 0.0169109, 0.0145409, 0.0187622, 0.0260272,
        0.0173587, 0.0192881, 0.0224011, 0.0176605, 0.018877]
      - [0.0210935, 0.0189372, 0.02212, 0.0163889, 0.0176714, 0.0249827, 0.0109666, 0.0215922, 0.0159548, 0.0197638, 0.0246748,
        0.0232148, 0.0120172, 0.0111654, 0.0185412, 0.0197647]
      - [0.0177645, 0.0156979, 0.0130727, 0.0208495, 0.0281423, 0.0184537, 0.0177934, 0.0132222, 0.0173185, 0.0134095, 0.0206845,
        0.0118566, 0.025165, 0.018248, 0.0288212, 0.0143741]
      - [0.0147997, 0.0126588, 0.0132362, 0.0206466, 0.011015, 0.0217469, 0.012187, 0.0116569, 0.0374165, 0.0179329, 0.023446,
        0.0163494, 0.0239943, 0.00789036, 0.010967, 0.0225895]
      - [0.0131693, 0.0149159, 0.0135281, 0.0266447, 0.014091, 0.0165092, 0.0181285, 0.0134025, 0.0243339, 0.0173372, 0.0116895,
        0.0330688, 0.0298372, 0.01781, 0.0266157, 0.012524]
      - [0.0159006, 0.0103334, 0.0278829, 0.016022, 0.0171978, 0.0176567, 0.0424327, 0.024594, 0.0163407, 0.022838, 0.0176336,
        0.012057, 0.0126277, 0.0393631, 0.0191928, 0.00785232]
      - [0.0197923, 0.0192108, 0.022925, 0.0269914, 0.0202387, 0.0115528, 0.0396548, 0.0148926, 0.0182946, 0.0145284, 0.0140792,
        0.0241749, 0.025716, 0.0114026, 0.0124771, 0.0183354]
      qprobe_topk-s36:
      - [0.0785593, 0.0355599, 0.0197615, 0.0262701, 0.0301518, 0.0229357, 0.0190645, 0.0203951, 0.0153552, 0.0317408, 0.0303444,
        0.0349593, 0.0235483, 0.0209961, 0.0513139, 0.0211834]
      - [0.0593991, 0.0245709, 0.0533777, 0.0438724, 0.00960509, 0.0168858, 0.0275551, 0.042059, 0.0287459, 0.0157285, 0.00782966,
        0.0161573, 0.0421536, 0.0334874, 0.0343813, 0.0255735]
      - [0.0442654, 0.0133569, 0.0121484, 0.0578695, 0.0188178, 0.053379, 0.0114538, 0.0218853, 0.0366561, 0.023023, 0.019008,
        0.0184735, 0.0215348, 0.0161858, 0.0431094, 0.020159]
      - [0.0212415, 0.0293147, 0.0325911, 0.0433027, 0.0216076, 0.0693185, 0.0366419, 0.0401827, 0.0756216, 0.0136201, 0.0187112,
        0.0239236, 0.0305096, 0.0303086, 0.0304504, 0.033099]
      - [0.0510264, 0.0550398, 0.0641395, 0.0124225, 0.0290207, 0.0587304, 0.0165529, 0.0313848, 0.062037, 0.018516, 0.045413,
        0.0197574, 0.0348691, 0.0327691, 0.0325449, 0.0582765]
      - [0.0216374, 0.0327098, 0.0500657, 0.0476101, 0.0198632, 0.0392471, 0.0778779, 0.0517278, 0.0210883, 0.0238129, 0.0376773,
        0.0645737, 0.0392844, 0.026268, 0.026528, 0.0414195]
      - [0.0196982, 0.019517, 0.0305625, 0.0150883, 0.0450298, 0.0280427, 0.0231158, 0.0349997, 0.0219402, 0.0371954, 0.020752,
        0.0269046, 0.0172807, 0.0558465, 0.0612632, 0.0352217]
      - [0.0229306, 0.0275412, 0.0323334, 0.0201299, 0.0208833, 0.0174466, 0.0683491, 0.0262469, 0.019099, 0.0385028, 0.0200117,
        0.0299152, 0.0243821, 0.0284954, 0.0231129, 0.0396924]
      - [0.0269848, 0.0257996, 0.045729, 0.019203, 0.0223311, 0.032707, 0.0387296, 0.0394531, 0.0256233, 0.0287337, 0.0379685,
        0.022649, 0.0302234, 0.035074, 0.0293942, 0.0264843]
      - [0.01892, 0.025813, 0.02861, 0.0293453, 0.0244857, 0.0220662, 0.023129, 0.0535157, 0.0481218, 0.0192337, 0.0552988,
        0.0921588, 0.0386795, 0.0738732, 0.0752852, 0.0274701]
      - [0.0300629, 0.074998, 0.0396456, 0.0242344, 0.0189807, 0.0200188, 0.0391509, 0.0475198, 0.0246787, 0.0276526, 0.0711029,
        0.0275458, 0.042559, 0.0154009, 0.0191854, 0.00820075]
      - [0.0371606, 0.0547994, 0.0329696, 0.045318, 0.0268867, 0.0351502, 0.0325322, 0.0232402, 0.0227612, 0.0319472, 0.0263523,
        0.0302543, 0.0623318, 0.02588, 0.0255944, 0.0174917]
      - [0.0185542, 0.0242086, 0.0344911, 0.0189627, 0.0251566, 0.03103, 0.0754612, 0.0293662, 0.0716831, 0.0315302, 0.0211066,
        0.0244216, 0.0486716, 0.0171561, 0.0357677, 0.0364855]
      - [0.0416299, 0.0287878, 0.0346284, 0.019742, 0.0197611, 0.0135605, 0.0293762, 0.0319918, 0.0444092, 0.0682454, 0.041797,
        0.0183969, 0.0317327, 0.0440903, 0.0304595, 0.0191073]
      - [0.0678773, 0.0182479, 0.0579887, 0.0237339, 0.047893, 0.0521175, 0.0197202, 0.0277601, 0.03672, 0.0393282, 0.0280547,
        0.0347576, 0.0497998, 0.0242274, 0.0224207, 0.0206959]
      - [0.0383636, 0.0349159, 0.0390547, 0.0195163, 0.0566824, 0.0191928, 0.0286567, 0.0180067, 0.0236353, 0.0303257, 0.0152269,
        0.0265246, 0.0329057, 0.0203308, 0.0234611, 0.0842495]
      - [0.0329151, 0.0694961, 0.0423298, 0.0551655, 0.0214659, 0.0220449, 0.0219759, 0.0380498, 0.0453599, 0.01917, 0.0202871,
        0.0365337, 0.0499738, 0.0251325, 0.0257143, 0.0218958]
      - [0.0453527, 0.0180509, 0.0239354, 0.0316674, 0.020359, 0.0165863, 0.0192221, 0.026989, 0.0198592, 0.0350432, 0.0464264,
        0.0359882, 0.0277216, 0.0437459, 0.0363386, 0.0328854]
      - [0.0393977, 0.0374247, 0.0449952, 0.0290575, 0.0345493, 0.0444049, 0.020113, 0.0410534, 0.0314184, 0.0334882, 0.0437289,
        0.0456594, 0.0169293, 0.0162708, 0.03692, 0.0432469]
      - [0.0318689, 0.0269095, 0.0215181, 0.0369117, 0.0558283, 0.0325785, 0.0266154, 0.0208023, 0.0343745, 0.0232171, 0.0381001,
        0.0190472, 0.0470695, 0.032854, 0.0461387, 0.0229433]
      - [0.0300768, 0.0206102, 0.0244667, 0.0375936, 0.0164835, 0.0357542, 0.0209736, 0.0190219, 0.0765611, 0.0262178, 0.0433914,
        0.0225829, 0.0436619, 0.0121052, 0.0180812, 0.0419083]
      - [0.0214796, 0.0242226, 0.0237232, 0.0476825, 0.0235783, 0.0285787, 0.0262543, 0.0236893, 0.0481586, 0.0323956, 0.0183607,
        0.0723377, 0.0572779, 0.0338036, 0.0541701, 0.0243917]
      - [0.0259463, 0.0156624, 0.0599556, 0.0274283, 0.0323901, 0.0299303, 0.0831234, 0.0376478, 0.0288617, 0.0404593, 0.0278106,
        0.024276, 0.0256579, 0.0752601, 0.033993, 0.0109856]
      - [0.0346096, 0.0293297, 0.0416151, 0.0613924, 0.0334568, 0.0199835, 0.0818365, 0.0203799, 0.033204, 0.024188, 0.0234826,
        0.0523379, 0.0475032, 0.0220226, 0.0231342, 0.032542]
      qprobe_topk-s72:
      - [0.147652, 0.0689026, 0.0345351, 0.0389598, 0.0512791, 0.0353684, 0.0279196, 0.0321451, 0.0218515, 0.0596, 0.0507253,
        0.0596384, 0.041458, 0.0311849, 0.0932361, 0.0310171]
      - [0.109706, 0.0432554, 0.100516, 0.0781251, 0.0144669, 0.0262039, 0.0512171, 0.0733632, 0.0565591, 0.0280776, 0.0118054,
        0.0251206, 0.0779147, 0.0607164, 0.0635734, 0.0422315]
      - [0.0814474, 0.0203348, 0.0194418, 0.108926, 0.0324577, 0.101185, 0.0151397, 0.0331377, 0.063179, 0.03744, 0.02612,
        0.0273276, 0.0420057, 0.0264174, 0.0823578, 0.0351808]
      - [0.0345188, 0.0458857, 0.0549816, 0.0672613, 0.0344105, 0.134782, 0.0707019, 0.0734102, 0.146351, 0.0167965, 0.0276109,
        0.0334254, 0.0527019, 0.0594111, 0.05423, 0.0615981]
      - [0.0965122, 0.105461, 0.132542, 0.0167741, 0.047089, 0.119143, 0.0236606, 0.0536168, 0.117285, 0.0323744, 0.0831604,
        0.0290511, 0.0633071, 0.0492198, 0.0644577, 0.11091]
      - [0.0352074, 0.0599684, 0.104142, 0.0949332, 0.0286518, 0.0642143, 0.150159, 0.105386, 0.0363304, 0.0415624, 0.072649,
        0.118847, 0.0757379, 0.0452415, 0.0511752, 0.0748029]
      - [0.0344966, 0.0279908, 0.0534296, 0.0228944, 0.0863044, 0.0504239, 0.0396445, 0.0642976, 0.0402856, 0.0598404, 0.0323934,
        0.0442821, 0.0275472, 0.102013, 0.112378, 0.0671729]
      - [0.0347374, 0.0514171, 0.0542519, 0.034147, 0.0305208, 0.024496, 0.129392, 0.033437, 0.0329302, 0.0609134, 0.0343084,
        0.053586, 0.0453496, 0.0461728, 0.0452802, 0.0744116]
      - [0.0458331, 0.0457114, 0.0813206, 0.0268884, 0.0383565, 0.0613015, 0.0693409, 0.0681908, 0.0427097, 0.0488634, 0.0711511,
        0.0385502, 0.0584129, 0.0632565, 0.0563359, 0.0465751]
      - [0.0315996, 0.0442027, 0.0529897, 0.0485986, 0.042752, 0.0385735, 0.0290382, 0.100851, 0.094421, 0.0285317, 0.106345,
        0.179955, 0.0736625, 0.142695, 0.141421, 0.0446943]
      - [0.0493913, 0.139543, 0.0755253, 0.0431416, 0.0227298, 0.0317129, 0.0704471, 0.0915458, 0.0415681, 0.0442819, 0.139894,
        0.0481189, 0.0832622, 0.0215302, 0.0310614, 0.0113672]
      - [0.0697919, 0.0953011, 0.0621311, 0.0823161, 0.0501877, 0.0588512, 0.0647375, 0.0327305, 0.0369426, 0.0624123, 0.0476793,
        0.0592539, 0.121693, 0.0466122, 0.0436784, 0.0269889]
      - [0.0303215, 0.0389287, 0.062768, 0.032893, 0.0429981, 0.0474424, 0.155432, 0.0511166, 0.142753, 0.0607452, 0.0283319,
        0.03999, 0.0961607, 0.0275411, 0.0710497, 0.0692732]
      - [0.0811476, 0.0494357, 0.0659031, 0.0337067, 0.0322773, 0.0230171, 0.0500798, 0.0561367, 0.0820508, 0.129762, 0.0757726,
        0.0259793, 0.0562137, 0.0835432, 0.0593048, 0.0339959]
      - [0.133661, 0.0300863, 0.118197, 0.040666, 0.0919252, 0.0947356, 0.0265948, 0.0495351, 0.0710979, 0.073724, 0.0573161,
        0.0553327, 0.0953, 0.0360252, 0.0364653, 0.0274195]
      - [0.0729861, 0.0648422, 0.0671586, 0.0250039, 0.108133, 0.0277096, 0.0519832, 0.0348669, 0.0451751, 0.0523631, 0.0215982,
        0.041069, 0.0519149, 0.0322543, 0.0397077, 0.16199]
      - [0.0652925, 0.142054, 0.0890622, 0.111635, 0.0355449, 0.0367512, 0.0440275, 0.073438, 0.0909532, 0.0317409, 0.027585,
        0.0691356, 0.0971335, 0.0399949, 0.0450082, 0.0363929]
      - [0.0747969, 0.0293148, 0.0405168, 0.0583153, 0.0319193, 0.0257976, 0.0331412, 0.0463995, 0.0279558, 0.0669889, 0.0816862,
        0.0703853, 0.0415045, 0.0809587, 0.0715093, 0.0578506]
      - [0.0709306, 0.0719846, 0.0879133, 0.0532352, 0.0658304, 0.0814652, 0.0379319, 0.0770793, 0.0613665, 0.0579694, 0.0782562,
        0.0863655, 0.0250894, 0.0239165, 0.0711806, 0.0878241]
      - [0.0580526, 0.0464294, 0.0375333, 0.0655538, 0.107085, 0.0575828, 0.0405453, 0.0337189, 0.0669897, 0.0421201, 0.0707503,
        0.0316395, 0.0902661, 0.0602935, 0.0772973, 0.0377337]
      - [0.0589533, 0.0337444, 0.0456475, 0.068334, 0.0258457, 0.0600382, 0.0380299, 0.031675, 0.143306, 0.0392928, 0.0767817,
        0.0322926, 0.0788727, 0.0194111, 0.0308869, 0.0789275]
      - [0.0367939, 0.0415272, 0.0436145, 0.0855213, 0.041015, 0.050043, 0.0392066, 0.0428924, 0.0942072, 0.0599538, 0.0314365,
        0.138734, 0.106026, 0.0657809, 0.106362, 0.0470783]
      - [0.0450522, 0.024756, 0.120109, 0.0475211, 0.0591793, 0.0519437, 0.151467, 0.0595062, 0.0505631, 0.0721645, 0.0449631,
        0.047776, 0.0505086, 0.140076, 0.0601257, 0.015269]
      - [0.0610411, 0.0436035, 0.0747326, 0.12763, 0.0573645, 0.0349319, 0.158825, 0.0288457, 0.0600643, 0.041886, 0.0395567,
        0.105936, 0.085981, 0.0429221, 0.0428457, 0.0594037]
      qprobe_topk-s144:
      - [0.244786, 0.120203, 0.0578603, 0.0588232, 0.0831569, 0.0541928, 0.0406128, 0.0498592, 0.0323385, 0.103721, 0.0827422,
        0.0949795, 0.0696532, 0.0467612, 0.156373, 0.0474185]
      - [0.185567, 0.0731713, 0.169217, 0.131078, 0.0223849, 0.0410728, 0.0882769, 0.119964, 0.102383, 0.0486325, 0.0191737,
        0.038971, 0.133724, 0.105201, 0.104361, 0.0687361]
      - [0.140369, 0.0323236, 0.0319318, 0.187346, 0.0544193, 0.173404, 0.0195398, 0.0509928, 0.105579, 0.0601618, 0.0359905,
        0.0417032, 0.0751001, 0.0425601, 0.148394, 0.0605671]
      - [0.0554522, 0.0724629, 0.088303, 0.103919, 0.0558632, 0.235586, 0.124514, 0.122329, 0.249361, 0.021407, 0.0413066,
        0.0463545, 0.0876394, 0.109172, 0.0908286, 0.104245]
      - [0.167029, 0.179589, 0.244293, 0.0234399, 0.0773831, 0.214752, 0.0348668, 0.0915445, 0.200634, 0.0547518, 0.142908,
        0.0433217, 0.110817, 0.0762224, 0.113855, 0.191779]
      - [0.0573925, 0.107065, 0.186838, 0.169354, 0.0435064, 0.101801, 0.261237, 0.189192, 0.0597744, 0.071387, 0.128511,
        0.198801, 0.131582, 0.0763344, 0.0922907, 0.128157]
      - [0.0615425, 0.0414771, 0.090133, 0.0355839, 0.150531, 0.0874919, 0.0686296, 0.108662, 0.0702479, 0.094355, 0.0517786,
        0.0707336, 0.0455823, 0.170003, 0.185303, 0.115566]
      - [0.0544011, 0.0913366, 0.0889567, 0.0577229, 0.0457386, 0.0351602, 0.219043, 0.043248, 0.0562115, 0.09713, 0.0586513,
        0.0894575, 0.0807244, 0.0742243, 0.0831744, 0.131761]
      - [0.0751116, 0.0762356, 0.134939, 0.0389162, 0.0628932, 0.107713, 0.119133, 0.113706, 0.0685676, 0.080809, 0.126627,
        0.0649689, 0.103011, 0.105566, 0.10117, 0.0818031]
      - [0.0520161, 0.0723707, 0.0947301, 0.0795145, 0.0755544, 0.0660561, 0.0364384, 0.170246, 0.166825, 0.0426943, 0.189277,
        0.308282, 0.128625, 0.244729, 0.235002, 0.0727883]
      - [0.0783688, 0.233419, 0.133379, 0.0756162, 0.0269404, 0.052052, 0.120896, 0.160369, 0.0694905, 0.0727674, 0.24246,
        0.0803943, 0.148387, 0.0314951, 0.0506196, 0.0170572]
      - [0.119888, 0.157871, 0.109464, 0.137771, 0.0886172, 0.094944, 0.117409, 0.0506155, 0.0598624, 0.116542, 0.0833636,
        0.107432, 0.211291, 0.0796539, 0.0731398, 0.0431193]
      - [0.0490374, 0.0621548, 0.110055, 0.0567933, 0.0715062, 0.0736886, 0.279326, 0.0881124, 0.249837, 0.109364, 0.0400059,
        0.0647946, 0.171426, 0.0455832, 0.131402, 0.118658]
      - [0.145999, 0.0811064, 0.115347, 0.0552285, 0.0527192, 0.0392043, 0.0846979, 0.0947542, 0.139416, 0.223849, 0.13056,
        0.0375078, 0.0968603, 0.145987, 0.105564, 0.0581866]
      - [0.23264, 0.0495883, 0.211411, 0.0680235, 0.16025, 0.164414, 0.0372011, 0.0861269, 0.127037, 0.12911, 0.106919, 0.0866811,
        0.164213, 0.0538311, 0.0585455, 0.0368785]
      - [0.126094, 0.111113, 0.109575, 0.0315967, 0.191315, 0.0425376, 0.0884995, 0.0662608, 0.0813017, 0.0889907, 0.032242,
        0.0656337, 0.0819458, 0.0522534, 0.0675863, 0.270276]
      - [0.119685, 0.254119, 0.166794, 0.199257, 0.0596559, 0.0609491, 0.0832496, 0.131599, 0.159898, 0.0529462, 0.0389963,
        0.118197, 0.169588, 0.0652778, 0.0762989, 0.058908]
      - [0.118433, 0.047482, 0.0673115, 0.101814, 0.0496456, 0.0410144, 0.0580785, 0.079962, 0.0404437, 0.121397, 0.135472,
        0.123481, 0.0635128, 0.135391, 0.127798, 0.0975922]
      - [0.116225, 0.125113, 0.15413, 0.0943205, 0.114786, 0.143564, 0.067388, 0.134456, 0.109204, 0.0957886, 0.132167, 0.149236,
        0.0386266, 0.035817, 0.123836, 0.157054]
      - [0.101138, 0.0775829, 0.0657059, 0.109878, 0.187325, 0.097564, 0.0623582, 0.0546748, 0.122829, 0.0739105, 0.124897,
        0.0523911, 0.161929, 0.104398, 0.133524, 0.0613394]
      - [0.10503, 0.0529558, 0.0812578, 0.116417, 0.041437, 0.0957568, 0.0669686, 0.0519956, 0.236935, 0.060412, 0.124855,
        0.0484967, 0.134526, 0.0317302, 0.0517249, 0.141346]
      - [0.0624993, 0.0716421, 0.0779716, 0.144708, 0.0686438, 0.0831023, 0.0608701, 0.0755727, 0.169795, 0.10333, 0.0542631,
        0.229795, 0.17833, 0.119917, 0.189282, 0.0836671]
      - [0.0771989, 0.0396114, 0.213512, 0.0794241, 0.10028, 0.0887474, 0.247469, 0.0942718, 0.084563, 0.121779, 0.0701575,
        0.0868294, 0.0912538, 0.240374, 0.100939, 0.0216088]
      - [0.103916, 0.0639074, 0.126742, 0.231273, 0.095258, 0.0596669, 0.275078, 0.0423144, 0.101416, 0.070522, 0.065062,
        0.189579, 0.144292, 0.076981, 0.074871, 0.103704]
      qprobe_topk-s288:
      - [0.354912, 0.181361, 0.0872318, 0.0849201, 0.123325, 0.0777734, 0.0584143, 0.0721915, 0.0467502, 0.161006, 0.125128,
        0.136205, 0.107471, 0.0676106, 0.233816, 0.0715944]
      - [0.279398, 0.112396, 0.247901, 0.198172, 0.0340593, 0.0619075, 0.136444, 0.17761, 0.163934, 0.0784925, 0.0309971,
        0.0576632, 0.202372, 0.164149, 0.150823, 0.104117]
      - [0.217017, 0.0503257, 0.050517, 0.283959, 0.084538, 0.262374, 0.0253836, 0.0755267, 0.160235, 0.0894775, 0.0491044,
        0.0619698, 0.118964, 0.0627999, 0.237754, 0.0951345]
      - [0.0840543, 0.107964, 0.13023, 0.153512, 0.0852799, 0.358018, 0.19252, 0.180472, 0.370226, 0.0284912, 0.0592665, 0.0622337,
        0.135168, 0.176882, 0.137823, 0.155982]
      - [0.255258, 0.267092, 0.390778, 0.0327711, 0.118362, 0.332521, 0.050523, 0.144991, 0.302073, 0.0836378, 0.219398, 0.0628763,
        0.176352, 0.114534, 0.175375, 0.293525]
      - [0.0870533, 0.173745, 0.285611, 0.265331, 0.0647263, 0.150289, 0.39964, 0.296937, 0.08912, 0.11262, 0.202055, 0.294777,
        0.200127, 0.117717, 0.146627, 0.200449]
      - [0.101191, 0.0609598, 0.138474, 0.0524353, 0.231283, 0.138325, 0.109369, 0.165507, 0.11105, 0.13871, 0.080591, 0.105161,
        0.0720555, 0.250156, 0.268976, 0.175242]
      - [0.0834177, 0.145008, 0.134703, 0.0919253, 0.0664534, 0.0496061, 0.325329, 0.0578959, 0.0875322, 0.146257, 0.0932488,
        0.132673, 0.128626, 0.112656, 0.13656, 0.209636]
      - [0.113213, 0.114737, 0.199135, 0.0561235, 0.0940058, 0.168844, 0.185778, 0.172577, 0.101675, 0.12249, 0.201215, 0.0997775,
        0.15828, 0.156274, 0.163172, 0.131831]
      - [0.0793993, 0.109142, 0.152279, 0.121465, 0.124636, 0.103588, 0.0455796, 0.254029, 0.257443, 0.0622912, 0.297561,
        0.460383, 0.195698, 0.366452, 0.343696, 0.109465]
      - [0.114782, 0.3419, 0.20833, 0.121864, 0.0327072, 0.0821703, 0.187739, 0.24777, 0.107937, 0.114932, 0.363227, 0.12332,
        0.232163, 0.0452673, 0.078706, 0.0255052]
      - [0.180689, 0.235435, 0.170079, 0.206703, 0.138683, 0.142866, 0.186951, 0.0795113, 0.0909395, 0.194323, 0.132258, 0.173354,
        0.321466, 0.122207, 0.112101, 0.0657408]
      - [0.0741878, 0.0954445, 0.173708, 0.0911672, 0.109325, 0.109578, 0.435708, 0.139412, 0.379826, 0.173988, 0.0566041,
        0.0968009, 0.266137, 0.0724038, 0.215108, 0.177755]
      - [0.232927, 0.121078, 0.178121, 0.0830488, 0.0809425, 0.0615369, 0.13325, 0.146065, 0.210284, 0.34041, 0.202154, 0.054348,
        0.150884, 0.225755, 0.164805, 0.0908984]
      - [0.351893, 0.0768541, 0.324642, 0.103583, 0.24649, 0.254852, 0.0518234, 0.134861, 0.202163, 0.199307, 0.174488, 0.127221,
        0.248153, 0.0773931, 0.0904062, 0.0505297]
      - [0.191365, 0.171103, 0.163892, 0.0405289, 0.298366, 0.0646722, 0.135286, 0.112257, 0.130222, 0.13769, 0.0481908, 0.10194,
        0.121357, 0.0808705, 0.107351, 0.392222]
      - [0.194154, 0.397044, 0.271145, 0.307114, 0.0937233, 0.0934737, 0.138095, 0.209159, 0.243013, 0.0827773, 0.0551965,
        0.180772, 0.260759, 0.102643, 0.116892, 0.0876929]
      - [0.172919, 0.0722585, 0.103124, 0.158806, 0.0736889, 0.0621321, 0.0935317, 0.12772, 0.0583394, 0.19878, 0.201288,
        0.18813, 0.0944338, 0.201287, 0.199327, 0.148766]
      - [0.170853, 0.191693, 0.238867, 0.152808, 0.174655, 0.229995, 0.106395, 0.20867, 0.170074, 0.144356, 0.200568, 0.229848,
        0.0580224, 0.0537404, 0.189501, 0.243825]
      - [0.158145, 0.118218, 0.106282, 0.166269, 0.290228, 0.149742, 0.090283, 0.0837913, 0.199564, 0.116755, 0.196716, 0.0814971,
        0.258292, 0.161453, 0.215534, 0.0928421]
      - [0.162985, 0.0785814, 0.130431, 0.176865, 0.0639847, 0.13994, 0.107185, 0.0799278, 0.343095, 0.0888174, 0.182034,
        0.0721685, 0.206938, 0.0491032, 0.0802638, 0.226293]
      - [0.0976846, 0.112882, 0.126985, 0.218824, 0.105645, 0.124703, 0.0908648, 0.119446, 0.268242, 0.158763, 0.087785, 0.331513,
        0.265671, 0.19075, 0.296261, 0.130243]
      - [0.121705, 0.0599992, 0.330781, 0.119982, 0.151236, 0.13821, 0.359108, 0.14158, 0.128145, 0.184975, 0.101818, 0.138683,
        0.145053, 0.367627, 0.153206, 0.0310024]
      - [0.161353, 0.0897845, 0.193683, 0.358595, 0.145816, 0.0932619, 0.415904, 0.0610129, 0.15269, 0.106924, 0.100437, 0.295753,
        0.21794, 0.12157, 0.116623, 0.164345]
      anchor_frame:
      - [0.666907, 0.361351, 0.194122, 0.180081, 0.260354, 0.163314, 0.125389, 0.151251, 0.0989201, 0.361158, 0.282264, 0.24902,
        0.252843, 0.141951, 0.466377, 0.177246]
      - [0.583418, 0.250262, 0.459576, 0.435118, 0.0880982, 0.149277, 0.299634, 0.35172, 0.391327, 0.199089, 0.0878378, 0.133984,
        0.410216, 0.370568, 0.287385, 0.231743]
      - [0.473118, 0.132545, 0.13392, 0.586424, 0.203826, 0.542974, 0.0531491, 0.163323, 0.347087, 0.19741, 0.10581, 0.153006,
        0.291782, 0.129836, 0.559082, 0.220887]
      - [0.186074, 0.236939, 0.273065, 0.355276, 0.1987, 0.716414, 0.414852, 0.352338, 0.710688, 0.0663882, 0.129199, 0.117763,
        0.321698, 0.416765, 0.293842, 0.323516]
      - [0.534725, 0.521287, 0.89127, 0.0701436, 0.273902, 0.682295, 0.114144, 0.356582, 0.60349, 0.1798, 0.472073, 0.139212,
        0.422537, 0.280275, 0.376929, 0.625067]
      - [0.205513, 0.434704, 0.572166, 0.607138, 0.146522, 0.330156, 0.850953, 0.674255, 0.189004, 0.264499, 0.454558, 0.575393,
        0.415815, 0.28049, 0.337322, 0.477519]
      - [0.271722, 0.14735, 0.311805, 0.119055, 0.499031, 0.31816, 0.268105, 0.357481, 0.261815, 0.293537, 0.214568, 0.219819,
        0.194391, 0.494935, 0.502896, 0.363799]
      - [0.214609, 0.354261, 0.309374, 0.241728, 0.151764, 0.11751, 0.640464, 0.132936, 0.197864, 0.348774, 0.239437, 0.258758,
        0.303448, 0.261184, 0.355431, 0.50108]
      - [0.245813, 0.245942, 0.387269, 0.124343, 0.192423, 0.383525, 0.440807, 0.368264, 0.20739, 0.26956, 0.469359, 0.220266,
        0.331523, 0.306058, 0.408595, 0.344247]
      - [0.187655, 0.246822, 0.363754, 0.279354, 0.350697, 0.249568, 0.0819233, 0.505225, 0.54241, 0.145806, 0.677274, 0.928905,
        0.392041, 0.735766, 0.645197, 0.241569]
      - [0.237761, 0.651634, 0.464506, 0.314235, 0.0713693, 0.226375, 0.446244, 0.53056, 0.266108, 0.311304, 0.700343, 0.280515,
        0.508342, 0.10778, 0.194886, 0.0699272]
      - [0.361259, 0.484749, 0.372895, 0.431279, 0.315652, 0.325642, 0.423884, 0.215119, 0.211986, 0.504724, 0.308673, 0.401875,
        0.679175, 0.27138, 0.243086, 0.149343]
      - [0.166422, 0.247362, 0.41751, 0.232176, 0.240614, 0.249312, 0.952382, 0.335282, 0.78472, 0.404298, 0.123124, 0.207853,
        0.568159, 0.187647, 0.534137, 0.350427]
      - [0.548336, 0.252434, 0.382177, 0.181744, 0.185314, 0.146207, 0.32479, 0.335289, 0.417964, 0.722831, 0.471527, 0.13577,
        0.348594, 0.489013, 0.351354, 0.205492]
      - [0.704534, 0.186866, 0.672931, 0.218937, 0.539062, 0.56832, 0.118995, 0.304436, 0.486652, 0.429457, 0.416649, 0.26704,
        0.507526, 0.174238, 0.231211, 0.1124]
      - [0.389906, 0.378192, 0.336552, 0.0793741, 0.651, 0.159787, 0.291535, 0.295391, 0.306206, 0.31148, 0.125595, 0.265344,
        0.280479, 0.200531, 0.26594, 0.722813]
      - [0.478356, 0.913366, 0.655783, 0.637252, 0.233315, 0.21975, 0.342076, 0.492822, 0.499367, 0.210561, 0.138287, 0.394076,
        0.576373, 0.275245, 0.250468, 0.191041]
      - [0.342963, 0.16932, 0.233481, 0.353455, 0.165743, 0.144826, 0.225277, 0.314407, 0.130868, 0.536568, 0.410585, 0.384198,
        0.222491, 0.405402, 0.442426, 0.33974]
      - [0.329419, 0.396947, 0.512518, 0.383896, 0.357651, 0.565311, 0.236395, 0.466291, 0.358244, 0.305706, 0.429065, 0.513587,
        0.135069, 0.136405, 0.394506, 0.512599]
      - [0.374633, 0.253628, 0.278996, 0.346478, 0.650259, 0.340282, 0.188437, 0.193254, 0.51314, 0.268296, 0.461912, 0.200502,
        0.604619, 0.347537, 0.568551, 0.216084]
      - [0.35587, 0.172415, 0.3299, 0.37124, 0.16552, 0.276059, 0.268219, 0.19305, 0.628721, 0.195376, 0.369169, 0.174458,
        0.462928, 0.115296, 0.191773, 0.551077]
      - [0.230799, 0.259719, 0.314565, 0.453789, 0.236115, 0.26634, 0.209416, 0.279469, 0.597925, 0.33903, 0.226822, 0.603156,
        0.525683, 0.429399, 0.645431, 0.282805]
      - [0.30506, 0.13692, 0.722668, 0.24593, 0.312555, 0.314431, 0.678902, 0.326748, 0.280253, 0.384564, 0.205616, 0.317111,
        0.346082, 0.778825, 0.317048, 0.0813382]
      - [0.378396, 0.189906, 0.416713, 0.722029, 0.315831, 0.220385, 0.825224, 0.137386, 0.30309, 0.221833, 0.233819, 0.639242,
        0.456718, 0.275183, 0.257705, 0.382632]
      own_frame:
      - [0.00569648, 0.00522127, 0.0052422, 0.00725362, 0.00405844, 0.00511187, 0.00552662, 0.0052666, 0.00480511, 0.00552844,
        0.00453292, 0.00449052, 0.005002, 0.00551009, 0.00592446, 0.00561436]
      - [0.00544607, 0.00393236, 0.00602328, 0.00641003, 0.0031362, 0.00479993, 0.00584477, 0.00515038, 0.00504278, 0.00436381,
        0.00459308, 0.00421981, 0.00746637, 0.00681925, 0.00445278, 0.00598312]
      - [0.00758286, 0.00734847, 0.00417873, 0.00639794, 0.00405768, 0.00579244, 0.00427098, 0.00508364, 0.00762436, 0.00446141,
        0.00545157, 0.00628047, 0.00519179, 0.00504275, 0.0078224, 0.00525066]
      - [0.0047266, 0.00677204, 0.00522332, 0.00728676, 0.00654498, 0.00583735, 0.00501466, 0.00529335, 0.00663357, 0.00494988,
        0.00418813, 0.00454038, 0.0064027, 0.00520328, 0.00483657, 0.00425671]
      - [0.007609, 0.00604651, 0.00555378, 0.00427634, 0.00606504, 0.00564171, 0.00555588, 0.00647824, 0.00550904, 0.00414175,
        0.00683082, 0.00394638, 0.00539808, 0.00688322, 0.0036599, 0.00505373]
      - [0.00549331, 0.00556433, 0.00412836, 0.00463411, 0.00515251, 0.00650465, 0.00614259, 0.00420717, 0.0053911, 0.00497949,
        0.00554027, 0.00554991, 0.00625605, 0.00551104, 0.00495956, 0.00714183]
      - [0.00485532, 0.005718, 0.00584825, 0.00501446, 0.00494968, 0.00595813, 0.00650333, 0.00411516, 0.00549784, 0.00606016,
        0.00423908, 0.00575091, 0.00539752, 0.00514505, 0.0053074, 0.00579308]
      - [0.00738247, 0.00560876, 0.00602018, 0.00554893, 0.00525686, 0.00572138, 0.00484194, 0.00779836, 0.0057996, 0.00630396,
        0.00523783, 0.00546232, 0.00462636, 0.00753485, 0.00426007, 0.00626981]
      - [0.00551072, 0.00453917, 0.00609226, 0.00699256, 0.0043286, 0.00512262, 0.00673986, 0.0061527, 0.00602199, 0.00495028,
        0.00632638, 0.00484393, 0.00436012, 0.00469231, 0.00632399, 0.00444412]
      - [0.00548518, 0.00549733, 0.00584863, 0.00526602, 0.00547086, 0.00527268, 0.00739836, 0.00515663, 0.00511654, 0.00488022,
        0.00621172, 0.00670264, 0.00667307, 0.00705387, 0.00491992, 0.00619306]
      - [0.0076468, 0.00768634, 0.00595882, 0.00481567, 0.00649748, 0.00620944, 0.00570362, 0.00628459, 0.00494816, 0.00575112,
        0.00519252, 0.00496128, 0.00407456, 0.00484659, 0.00712709, 0.00384597]
      - [0.00531985, 0.00657454, 0.0042579, 0.00581563, 0.00494113, 0.00557693, 0.00550389, 0.00866731, 0.00458235, 0.00550681,
        0.00530407, 0.00522588, 0.00608882, 0.00524862, 0.00583208, 0.00534719]
      - [0.00430257, 0.00496749, 0.00773703, 0.00500302, 0.00549946, 0.00706772, 0.00592097, 0.00611479, 0.00439612, 0.00660115,
        0.00402648, 0.00492595, 0.0065359, 0.00417307, 0.00612625, 0.0045632]
      - [0.00529599, 0.00454889, 0.00460574, 0.00448051, 0.00505898, 0.00450541, 0.006365, 0.00551141, 0.00487197, 0.00564922,
        0.00605118, 0.00525619, 0.00671236, 0.00528239, 0.00496614, 0.00374475]
      - [0.00412717, 0.00538775, 0.00501906, 0.00412758, 0.0052202, 0.00867663, 0.00536096, 0.0062317, 0.00404623, 0.00528274,
        0.00531463, 0.00704288, 0.00513617, 0.00587647, 0.00496715, 0.00638478]
      - [0.00605029, 0.00511974, 0.00585628, 0.00488354, 0.00741654, 0.00549971, 0.00481325, 0.00509315, 0.00523965, 0.00646489,
        0.00479568, 0.00648859, 0.00787995, 0.00546234, 0.00556168, 0.00484147]
      - [0.00480615, 0.00515262, 0.00441776, 0.00574228, 0.00635552, 0.00492567, 0.00599456, 0.00669245, 0.00454648, 0.0045485,
        0.00548019, 0.00643791, 0.00436625, 0.00621829, 0.00489929, 0.00605559]
      - [0.00671521, 0.00486481, 0.00606455, 0.00519238, 0.00452951, 0.0050463, 0.00546474, 0.00480162, 0.00615194, 0.00545963,
        0.00748826, 0.00319786, 0.00607855, 0.00511391, 0.00454411, 0.00526325]
      - [0.0050213, 0.00439662, 0.00635706, 0.0055834, 0.00506972, 0.0090317, 0.00471298, 0.00613913, 0.00427024, 0.00515334,
        0.00625636, 0.00503268, 0.00477034, 0.00605419, 0.00405014, 0.00484431]
      - [0.00470165, 0.00691576, 0.00463766, 0.00673881, 0.00640746, 0.00490899, 0.00452742, 0.00525563, 0.00615502, 0.00620829,
        0.00764391, 0.00556616, 0.00750484, 0.0066606, 0.00772714, 0.00555887]
      - [0.00458586, 0.00460662, 0.00419037, 0.00554828, 0.00582445, 0.0048922, 0.00439534, 0.00463381, 0.00454804, 0.0055304,
        0.0057561, 0.00585861, 0.0063344, 0.00448254, 0.0039394, 0.00614977]
      - [0.0055388, 0.00513524, 0.00555042, 0.00807917, 0.00493932, 0.00599856, 0.00624421, 0.00491594, 0.00534543, 0.00512741,
        0.00543584, 0.00380933, 0.00622407, 0.00565926, 0.00561714, 0.00498324]
      - [0.00654349, 0.00580974, 0.00468136, 0.00647909, 0.00588967, 0.00600807, 0.00607846, 0.00802169, 0.00576479, 0.00607249,
        0.00606464, 0.00536887, 0.00403244, 0.00819592, 0.00782384, 0.00547742]
      - [0.00675046, 0.00464396, 0.00710971, 0.00513712, 0.00667673, 0.00457651, 0.00725364, 0.00675113, 0.00449379, 0.00571078,
        0.00558877, 0.00567973, 0.00619863, 0.00430118, 0.00510976, 0.00670868]
      broadcast_anchor:
      - [0.00757074, 0.00654417, 0.00648472, 0.00900896, 0.00537475, 0.00651723, 0.00691078, 0.00651696, 0.00593737, 0.00716078,
        0.00598621, 0.00583201, 0.00648885, 0.00670866, 0.00744096, 0.00721809]
      - [0.00760303, 0.00506173, 0.00756237, 0.00850413, 0.0039688, 0.00612458, 0.00709722, 0.00648529, 0.00636153, 0.00559836,
        0.00570255, 0.00531345, 0.00940108, 0.00843564, 0.00547385, 0.00739859]
      - [0.00959708, 0.00897519, 0.00521016, 0.00797325, 0.0051525, 0.00765444, 0.00535625, 0.00621698, 0.00943729, 0.00566004,
        0.00668574, 0.00768567, 0.006427, 0.00603436, 0.00984289, 0.00653933]
      - [0.00571154, 0.00839562, 0.00681373, 0.00979862, 0.00788219, 0.00757467, 0.00637971, 0.00674453, 0.0083901, 0.00636894,
        0.00540532, 0.00572883, 0.00801302, 0.00661638, 0.00614376, 0.0053487]
      - [0.00980902, 0.00774163, 0.00740059, 0.00539923, 0.00789609, 0.00704779, 0.00668363, 0.00841892, 0.00707748, 0.00504823,
        0.00864665, 0.00499468, 0.00704179, 0.00868196, 0.00464834, 0.00681248]
      - [0.0068499, 0.00731537, 0.00533271, 0.00641818, 0.00637524, 0.00848229, 0.00856927, 0.00588965, 0.00642291, 0.00624447,
        0.00701237, 0.00734744, 0.00790472, 0.00698988, 0.00599725, 0.0093745]
      - [0.00632396, 0.00710437, 0.00737537, 0.0061435, 0.00636388, 0.00712202, 0.00809675, 0.00531981, 0.00697708, 0.00775482,
        0.00556224, 0.00702882, 0.00682203, 0.00676781, 0.00698083, 0.00721315]
      - [0.00938199, 0.00732338, 0.00774921, 0.00712524, 0.00651966, 0.00746425, 0.00639642, 0.00965993, 0.00693395, 0.00818913,
        0.00657654, 0.00667773, 0.00587719, 0.00916923, 0.00549129, 0.00820226]
      - [0.00668599, 0.00578534, 0.00769409, 0.00847498, 0.00519051, 0.00640085, 0.00885789, 0.00784433, 0.00750654, 0.00625329,
        0.00795007, 0.00595117, 0.00550167, 0.00577156, 0.00777559, 0.0057939]
      - [0.00705867, 0.00698441, 0.00726702, 0.00686134, 0.00702214, 0.00657259, 0.00898463, 0.00674763, 0.00650666, 0.00624354,
        0.00800687, 0.00905419, 0.00827811, 0.00917307, 0.00685778, 0.00757195]
      - [0.00908615, 0.00955031, 0.00732239, 0.00627526, 0.00839137, 0.00790878, 0.00753517, 0.0080223, 0.00616446, 0.00782751,
        0.00670155, 0.00627816, 0.00540266, 0.00605994, 0.00877828, 0.0047254]
      - [0.00645327, 0.00854798, 0.00550138, 0.0076325, 0.00611923, 0.00736887, 0.00682961, 0.0109842, 0.00584525, 0.00720635,
        0.00665164, 0.00637105, 0.00790363, 0.00634409, 0.00713854, 0.00670507]
      - [0.00543784, 0.0068934, 0.009428, 0.00635703, 0.00684178, 0.00889276, 0.0081223, 0.00775298, 0.00635776, 0.00827095,
        0.00502672, 0.00615827, 0.00834596, 0.00535142, 0.00750516, 0.00552179]
      - [0.00675084, 0.00565834, 0.00583343, 0.00560641, 0.00618327, 0.00549807, 0.00813633, 0.00706424, 0.00604626, 0.00747491,
        0.00773537, 0.00672001, 0.00856144, 0.00680309, 0.00609993, 0.00462289]
      - [0.00568357, 0.00655826, 0.00645999, 0.00503595, 0.00673567, 0.0112688, 0.00645145, 0.00776174, 0.00526129, 0.00653513,
        0.00657351, 0.00872233, 0.00659811, 0.00764841, 0.00628106, 0.00801853]
      - [0.00730257, 0.00658406, 0.00739892, 0.00652707, 0.0096082, 0.00692812, 0.00587376, 0.0060898, 0.00642644, 0.00803666,
        0.00590093, 0.00849619, 0.00988177, 0.00684367, 0.00690079, 0.00672764]
      - [0.00626925, 0.00733522, 0.00597009, 0.00714828, 0.00811447, 0.00617816, 0.00721946, 0.0085484, 0.00571958, 0.00571804,
        0.00713961, 0.00801561, 0.00568604, 0.00821998, 0.00607519, 0.0074755]
      - [0.00829015, 0.00606031, 0.00757143, 0.00676281, 0.00567831, 0.00611891, 0.00675512, 0.00604755, 0.00745591, 0.00716727,
        0.00935323, 0.00403145, 0.00772796, 0.00661753, 0.00580277, 0.00679239]
      - [0.00641938, 0.00562655, 0.00801822, 0.00719432, 0.00622695, 0.0112352, 0.00567001, 0.00773491, 0.0052095, 0.0065758,
        0.00820147, 0.00669182, 0.00589842, 0.00741039, 0.00520716, 0.00603044]
      - [0.00595645, 0.00829637, 0.00602894, 0.00817131, 0.0085367, 0.0064297, 0.00559226, 0.00640769, 0.00784941, 0.00753839,
        0.00949287, 0.0068598, 0.00963073, 0.00827768, 0.0103225, 0.007006]
      - [0.00566739, 0.00576142, 0.00532579, 0.00692517, 0.00741875, 0.00612357, 0.00559499, 0.00586934, 0.00606354, 0.00671137,
        0.00733689, 0.00733554, 0.00804235, 0.00531049, 0.00497335, 0.00793909]
      - [0.00689417, 0.00637674, 0.00670762, 0.00993957, 0.00618219, 0.00741251, 0.00764117, 0.00596417, 0.00716308, 0.00642067,
        0.00676986, 0.00548927, 0.00803853, 0.00695332, 0.00718281, 0.00599015]
      - [0.0083611, 0.00707092, 0.00648762, 0.00769687, 0.00728871, 0.00774769, 0.00844954, 0.0102059, 0.00709748, 0.00777383,
        0.00745925, 0.00647795, 0.00499431, 0.0104863, 0.00932811, 0.00695788]
      - [0.00869113, 0.00589139, 0.00869138, 0.006505, 0.00827007, 0.00565682, 0.00938056, 0.00840733, 0.00548689, 0.00683853,
        0.00684667, 0.00751621, 0.0077123, 0.00534251, 0.00641901, 0.00845483]
