saf3r_profile: 1
model: {adapter: vggt, name: vggt, num_layers: 24, num_heads: 16, head_dim: 64}
kernels:
  stride-s8: {kind: stride, stride: 8, offset: 0, keep_special: true, keep_anchor: true}
  own_frame: {kind: own_frame}
layers:
  0: [stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    own_frame, stride-s8, stride-s8, own_frame, stride-s8]
  1: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, stride-s8]
  2: [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, own_frame, stride-s8, own_frame,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  3: [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
    own_frame, own_frame, own_frame, own_frame, stride-s8]
  4: [own_frame, own_frame, own_frame, own_frame, own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    own_frame, own_frame, stride-s8, stride-s8, own_frame]
  5: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  6: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame,
    own_frame, stride-s8, stride-s8, stride-s8, stride-s8]
  7: [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame,
    own_frame, own_frame, stride-s8, stride-s8, own_frame]
  8: [own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  9: [stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  10: [stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, own_frame,
    stride-s8, own_frame, stride-s8, stride-s8, own_frame]
  11: [own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, own_frame]
  12: [own_frame, own_frame, own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, own_frame, own_frame, own_frame]
  13: [own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
    own_frame, own_frame, stride-s8, stride-s8, stride-s8]
  14: [own_frame, own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8,
    own_frame, stride-s8, stride-s8, own_frame, stride-s8]
  15: [stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    own_frame, stride-s8, own_frame, own_frame, own_frame]
  16: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, stride-s8]
  17: [own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
  18: [own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, own_frame, stride-s8, stride-s8]
  19: [stride-s8, own_frame, own_frame, own_frame, own_frame, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, own_frame]
  20: [stride-s8, own_frame, own_frame, own_frame, own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, own_frame, own_frame, stride-s8]
  21: [own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, own_frame]
  22: [own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  23: [stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, own_frame, own_frame, stride-s8]
provenance: {made_by: saf3r.profile_model, saf3r_version: 0.1.0, created: '2026-12-22T07:08:20+00:00'}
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
  sparsity: 0.910448
  layout:
    num_frames: 128
    grid: [37, 37]
    special_before: 5
    special_after: 0
    global_tokens: 0
    anchor_frame: 0
  head_dim: 64
  calibration:
    description: 1 scene(s)
    num_scenes: 1
    scenes: [scene0]
  baseline: stride-s8
  budget_flops_per_head: 1080467521536.0
  dense_flops_per_head: 7918325858304.0
  cost:
    unit: share of dense global attention on the calibration layout (all layers and heads)
    flops: {profile: 0.0895519, baseline: 0.136452}
    time: {profile: 0.0911111, baseline: 0.136335, index_builds: 0.0, latency_table: 'nvidia-h100-80gb-hbm3 (/work/main/saf3r_adapters/profiling/latency_tables/latency-nvidia-h100-80gb-hbm3.json;
        64 frames of 28x37, 16 heads x 64, bfloat16)'}
    measured: {unit: seconds of one forward's global attention on random q/k/v at the calibration layout (median of 3), profile: 0.6722,
      baseline: 1.003, ratio: 0.67, device: nvidia-h100-80gb-hbm3, backend: auto}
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
    - [clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, tie, clear, tie, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear]
    - [clear, clear, clear, clear, tie, tie, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear]
    - [clear, clear, tie, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, tie, clear, clear, clear]
    - [clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, tie, clear, clear, tie, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear]
    - [clear, clear, tie, clear, clear, clear, tie, tie, clear, clear, clear, clear, clear, clear, clear, tie]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, tie, clear]
    - [clear, clear, clear, clear, clear, tie, clear, clear, tie, clear, clear, clear, clear, clear, clear, tie]
    - [tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear]
    best:
    - [stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      own_frame, stride-s8, stride-s8, own_frame, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
      own_frame, own_frame, own_frame, own_frame, stride-s8]
    - [own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      own_frame, own_frame, stride-s8, stride-s8, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame,
      own_frame, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8,
      own_frame, own_frame, stride-s8, stride-s8, own_frame]
    - [own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, own_frame,
      stride-s8, own_frame, stride-s8, stride-s8, own_frame]
    - [own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, own_frame, own_frame]
    - [own_frame, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, own_frame, own_frame, own_frame]
    - [own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8,
      own_frame, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      own_frame, stride-s8, own_frame, own_frame, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, stride-s8]
    - [own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
    - [own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, own_frame, stride-s8, stride-s8]
    - [stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, own_frame]
    - [stride-s8, own_frame, own_frame, own_frame, own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, own_frame, own_frame, stride-s8]
    - [own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, own_frame, stride-s8]
    best_nmse:
    - [0.00280163, 0.00358409, 0.00598885, 0.00126271, 0.00464356, 0.00210124, 0.00126627, 0.00410096, 0.00421353, 0.00544232,
      0.00102844, 0.00650454, 0.00272432, 0.000628539, 0.00423614, 0.00353572]
    - [0.00239215, 0.00130403, 0.00308559, 0.00512805, 0.00129366, 0.00355169, 0.00231215, 0.00698943, 0.00246679, 0.00272522,
      0.00455108, 0.00337533, 0.00613429, 0.00119177, 0.00568774, 0.00366687]
    - [0.00175831, 0.00273061, 0.00322836, 0.00223702, 0.00615366, 0.00262368, 0.00513469, 0.0016962, 0.00402095, 0.00298818,
      0.00410219, 0.00226572, 0.00547311, 0.00575607, 0.00124297, 0.00408516]
    - [0.00457241, 0.00117302, 0.00310467, 0.00474065, 0.00283715, 0.00276412, 0.00317963, 0.00302748, 0.000744975, 0.00765851,
      0.00383571, 0.00806277, 0.00643135, 0.00464405, 0.00555849, 0.000803496]
    - [0.00430704, 0.00592821, 0.00761367, 0.0073552, 0.00552886, 0.00575873, 0.00586991, 0.00658282, 0.0024792, 0.00620956,
      0.00290798, 0.00497125, 0.00692501, 0.00271175, 0.00655165, 0.00505638]
    - [0.00184152, 0.00732316, 0.00474549, 0.00332224, 0.00118748, 0.00561429, 0.00221798, 0.00298158, 0.0021822, 0.00669375,
      0.00483653, 0.00370233, 0.00108593, 0.00507156, 0.00246045, 0.00316456]
    - [0.00208592, 0.00396305, 0.00240052, 0.00314377, 0.00187439, 0.00252893, 0.00220908, 0.00281563, 0.00522626, 0.00142776,
      0.00547103, 0.00578438, 0.00241048, 0.00090669, 0.00306798, 0.00136751]
    - [0.00196608, 0.00291455, 0.00528898, 0.00579551, 0.00289559, 0.00125737, 0.00292286, 0.00198545, 0.00473997, 0.00579816,
      0.00455792, 0.00665185, 0.00827055, 0.00171493, 0.00280746, 0.0055868]
    - [0.00641582, 0.00504687, 0.00522574, 0.0047737, 0.00552352, 0.00245717, 0.00286003, 0.00550556, 0.00232666, 0.000666382,
      0.00313245, 0.0035366, 0.00510532, 0.00605172, 0.0015973, 0.002675]
    - [0.000695079, 0.00528099, 0.00254368, 0.00320357, 0.00413804, 0.00448102, 0.0048474, 0.00541174, 0.00248765, 0.00230667,
      0.00431365, 0.00316602, 0.00285608, 0.00126681, 0.00245511, 0.00701626]
    - [0.00215378, 0.0052367, 0.00189445, 0.002862, 0.00404382, 0.00434156, 0.00195529, 0.00600243, 0.00369449, 0.00670771,
      0.00569313, 0.00295319, 0.00582068, 0.00384869, 0.00331967, 0.00550983]
    - [0.00622374, 0.00461735, 0.00284225, 0.00464281, 0.00261162, 0.0059208, 0.00612758, 0.00578521, 0.00451093, 0.00147632,
      0.00264283, 0.00390644, 0.00529666, 0.00618465, 0.00702489, 0.00651823]
    - [0.00494044, 0.00513746, 0.00499313, 0.00691756, 0.00306327, 0.00694993, 0.00300447, 0.000644195, 0.00531485, 0.00424458,
      0.00583357, 0.00158223, 0.00138787, 0.00574787, 0.00515488, 0.0051113]
    - [0.00401201, 0.00548413, 0.00669624, 0.0015039, 0.00215058, 0.00110633, 0.00324126, 0.000861854, 0.000488937, 0.00756275,
      0.00326639, 0.006654, 0.00485037, 0.00146542, 0.003792, 0.0030478]
    - [0.00459101, 0.00529541, 0.00317794, 0.00572638, 0.00486384, 0.00509521, 0.00652059, 0.00580954, 0.00267125, 0.00440608,
      0.00425914, 0.00371785, 0.00175086, 0.00421752, 0.00477091, 0.00263849]
    - [0.00170593, 0.00307698, 0.00635421, 0.00495322, 0.00340581, 0.00214666, 0.00208537, 0.00579812, 0.00270039, 0.00227222,
      0.00140222, 0.00966542, 0.00401772, 0.00699034, 0.00555555, 0.00541371]
    - [0.000846766, 0.00163898, 0.00449229, 0.00200274, 0.00303004, 0.00662815, 0.00653574, 0.00182157, 0.00406034, 0.00329901,
      0.00462861, 0.00451959, 0.00744426, 0.00222812, 0.00487651, 0.00400608]
    - [0.00477361, 0.000969136, 0.00359783, 0.000919248, 0.00613741, 0.00370332, 0.00752376, 0.000969066, 0.00175583, 0.00494414,
      0.00246642, 0.00161828, 0.00322365, 0.0057706, 0.00240916, 0.00211871]
    - [0.00435664, 0.00519525, 0.00379035, 0.000713911, 0.00352596, 0.00273292, 0.00261718, 0.000993483, 0.000911597, 0.00213533,
      0.00172113, 0.000859582, 0.00577487, 0.00684775, 0.00448041, 0.00331441]
    - [0.00476653, 0.00438846, 0.00447307, 0.00710667, 0.00697365, 0.00117906, 0.00636313, 0.009008, 0.00372465, 0.00563334,
      0.00205806, 0.00146724, 0.00487912, 0.00379718, 0.0057492, 0.00610125]
    - [0.00131986, 0.00564392, 0.00605163, 0.00437448, 0.00414234, 0.00526593, 0.0033109, 0.00975443, 0.00180913, 0.00313661,
      0.0046914, 0.00412695, 0.000748877, 0.00459971, 0.00562138, 0.00375539]
    - [0.0045779, 0.00610203, 0.00107393, 0.0032512, 0.0041439, 0.00725031, 0.00160385, 0.00470197, 0.0055646, 0.00302401,
      0.00129091, 0.0014719, 0.00450222, 0.00457548, 0.00478388, 0.00412171]
    - [0.00459173, 0.00198806, 0.000499831, 0.00542854, 0.00144401, 0.00352653, 0.00280206, 0.00373901, 0.0017164, 0.00137859,
      0.00213325, 0.00486133, 0.00376875, 0.00528951, 0.00304335, 0.00165502]
    - [0.00222778, 0.00526967, 0.00162385, 0.00179332, 0.0067453, 0.00475312, 0.00486631, 0.00131348, 0.00120566, 0.00283803,
      0.00182788, 0.00235489, 0.00524017, 0.00555108, 0.00670618, 0.00467374]
    cost:
    - [0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293,
      0.136335, 0.136335, 0.012293, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335,
      0.136335, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293,
      0.012293, 0.012293, 0.012293, 0.136335]
    - [0.012293, 0.012293, 0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293,
      0.012293, 0.136335, 0.136335, 0.012293]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335,
      0.136335, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.012293,
      0.136335, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.012293, 0.012293,
      0.012293, 0.136335, 0.136335, 0.012293]
    - [0.012293, 0.136335, 0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335,
      0.136335, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.012293, 0.136335,
      0.012293, 0.136335, 0.136335, 0.012293]
    - [0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.012293]
    - [0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335,
      0.136335, 0.012293, 0.012293, 0.012293]
    - [0.012293, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293,
      0.012293, 0.136335, 0.136335, 0.136335]
    - [0.012293, 0.012293, 0.136335, 0.012293, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293,
      0.136335, 0.136335, 0.012293, 0.136335]
    - [0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293,
      0.136335, 0.012293, 0.012293, 0.012293]
    - [0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.136335]
    - [0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.136335, 0.012293, 0.136335, 0.136335]
    - [0.012293, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.012293, 0.012293, 0.136335, 0.136335]
    - [0.136335, 0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.012293, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.012293]
    - [0.136335, 0.012293, 0.012293, 0.012293, 0.012293, 0.012293, 0.136335, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335,
      0.136335, 0.012293, 0.012293, 0.136335]
    - [0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335,
      0.012293, 0.136335, 0.012293, 0.012293]
    - [0.012293, 0.136335, 0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.136335, 0.136335, 0.136335, 0.136335]
    - [0.136335, 0.012293, 0.136335, 0.136335, 0.136335, 0.012293, 0.012293, 0.136335, 0.136335, 0.136335, 0.136335, 0.136335,
      0.012293, 0.012293, 0.012293, 0.136335]
  candidate_seconds: {stride-s8: 1.406, stride-s16: 0.75, stride-s32: 0.521, stride-s64: 0.406, stride-s128: 0.354, stride-s256: 0.31,
    qprobe_topk-s18: 0.828, qprobe_topk-s36: 0.584, qprobe_topk-s72: 0.487, qprobe_topk-s144: 0.46, qprobe_topk-s288: 0.41,
    anchor_frame: 0.299, own_frame: 0.272, broadcast_anchor: 0.202}
  dense_attention_s: 6.458
  timing:
    first_layer_s: 1.903
    scoring_s: 7.342
    total_s: 16.97
    scene_s: [16.964]
    scene_scoring_s: [7.342]
    estimate: {dense_layers: 1.66811, dense_layer_s: 0.293487, layer_scene_s: 0.489569}
    peak_cuda_memory_gib: 17.672
    cuda_device: NVIDIA H100 80GB HBM3
    lean_path: true
  nmse:
    chosen:
    - [0.00280163, 0.00358409, 0.00598885, 0.00126271, 0.00464356, 0.00210124, 0.00126627, 0.00410096, 0.00421353, 0.00544232,
      0.00102844, 0.00650454, 0.00272432, 0.000628539, 0.00423614, 0.00353572]
    - [0.00239215, 0.00130403, 0.00308559, 0.00512805, 0.00129366, 0.00355169, 0.00231215, 0.00698943, 0.00246679, 0.00272522,
      0.00455108, 0.00337533, 0.00613429, 0.00119177, 0.00568774, 0.00366687]
    - [0.00175831, 0.00273061, 0.00322836, 0.00223702, 0.00644833, 0.00262368, 0.00520474, 0.0016962, 0.00402095, 0.00298818,
      0.00450417, 0.00226572, 0.00547311, 0.00575607, 0.00124297, 0.00408516]
    - [0.00457241, 0.00117302, 0.00310467, 0.00474065, 0.00283715, 0.00276412, 0.00317963, 0.00302748, 0.000744975, 0.00765851,
      0.00383571, 0.00806277, 0.00643135, 0.00464405, 0.00555849, 0.000803496]
    - [0.00430704, 0.00592821, 0.00761367, 0.0073552, 0.00607239, 0.00626881, 0.00586991, 0.00658282, 0.0024792, 0.00620956,
      0.00290798, 0.00497125, 0.00692501, 0.00271175, 0.00655165, 0.00505638]
    - [0.00184152, 0.00732316, 0.00474549, 0.00332224, 0.00118748, 0.00561429, 0.00221798, 0.00298158, 0.0021822, 0.00669375,
      0.00483653, 0.00370233, 0.00108593, 0.00507156, 0.00246045, 0.00316456]
    - [0.00208592, 0.00396305, 0.00240052, 0.00314377, 0.00187439, 0.00252893, 0.00220908, 0.00281563, 0.00522626, 0.00142776,
      0.00547103, 0.00578438, 0.00241048, 0.00090669, 0.00306798, 0.00136751]
    - [0.00196608, 0.00291455, 0.00528898, 0.00579551, 0.00289559, 0.00125737, 0.00292286, 0.00198545, 0.00473997, 0.00579816,
      0.00465556, 0.00665185, 0.00827055, 0.00171493, 0.00280746, 0.0055868]
    - [0.00641582, 0.00504687, 0.00522574, 0.0047737, 0.00552352, 0.00245717, 0.00286003, 0.00550556, 0.00232666, 0.000666382,
      0.00313245, 0.0035366, 0.00510532, 0.00605172, 0.0015973, 0.002675]
    - [0.000695079, 0.00528099, 0.00254368, 0.00320357, 0.00413804, 0.00461468, 0.0048474, 0.00541174, 0.00248765, 0.00230667,
      0.00431365, 0.00316602, 0.00285608, 0.00126681, 0.00245511, 0.00701626]
    - [0.00215378, 0.00562415, 0.00189445, 0.002862, 0.00404382, 0.00434156, 0.00195529, 0.00600243, 0.00369449, 0.00670771,
      0.00569313, 0.00295319, 0.00582068, 0.00384869, 0.00331967, 0.00550983]
    - [0.00622374, 0.00461735, 0.00284225, 0.00464281, 0.00261162, 0.0059208, 0.00612758, 0.00578521, 0.00451093, 0.00147632,
      0.00264283, 0.00390644, 0.00579519, 0.00618465, 0.00702489, 0.00651823]
    - [0.00494044, 0.00513746, 0.00499313, 0.00691756, 0.00306327, 0.00697178, 0.00300447, 0.000644195, 0.00531485, 0.00424458,
      0.00583357, 0.00158223, 0.00138787, 0.00574787, 0.00515488, 0.0051113]
    - [0.00401201, 0.00548413, 0.00669624, 0.0015039, 0.00215058, 0.00110633, 0.00324126, 0.000861854, 0.000488937, 0.00756275,
      0.00326639, 0.00714567, 0.00508047, 0.00146542, 0.003792, 0.0030478]
    - [0.00459101, 0.00529541, 0.00317794, 0.00572638, 0.00486384, 0.00555705, 0.00652059, 0.00580954, 0.00267125, 0.00440608,
      0.00425914, 0.00371785, 0.00175086, 0.00421752, 0.00498012, 0.00263849]
    - [0.00170593, 0.00307698, 0.00635421, 0.00495322, 0.00340581, 0.00214666, 0.00208537, 0.00579812, 0.00270039, 0.00227222,
      0.00140222, 0.00966542, 0.00401772, 0.00699034, 0.00555555, 0.00541371]
    - [0.000846766, 0.00163898, 0.00449229, 0.00200274, 0.00303004, 0.00662815, 0.00653574, 0.00182157, 0.00406034, 0.00329901,
      0.00462861, 0.00451959, 0.00744426, 0.00222812, 0.00487651, 0.00400608]
    - [0.00477361, 0.000969136, 0.00359783, 0.000919248, 0.00613741, 0.00370332, 0.00752376, 0.000969066, 0.00175583, 0.00494414,
      0.00246642, 0.00161828, 0.00322365, 0.0057706, 0.00240916, 0.00211871]
    - [0.00435664, 0.00519525, 0.00379035, 0.000713911, 0.00352596, 0.00273292, 0.00261718, 0.000993483, 0.000911597, 0.00213533,
      0.00172113, 0.000859582, 0.00577487, 0.00684775, 0.00448041, 0.00331441]
    - [0.00476653, 0.00438846, 0.00476227, 0.00710667, 0.00697365, 0.00117906, 0.00636313, 0.009008, 0.00372465, 0.00563334,
      0.00205806, 0.00146724, 0.00487912, 0.00379718, 0.0057492, 0.00610125]
    - [0.00131986, 0.00564392, 0.00605163, 0.00437448, 0.00414234, 0.00526593, 0.0033109, 0.00975443, 0.00180913, 0.00313661,
      0.0046914, 0.00412695, 0.000748877, 0.00459971, 0.00562138, 0.00375539]
    - [0.0045779, 0.00610203, 0.00107393, 0.0032512, 0.0041439, 0.00795282, 0.00160385, 0.00470197, 0.00561885, 0.00302401,
      0.00129091, 0.0014719, 0.00450222, 0.00457548, 0.00478388, 0.00429952]
    - [0.00464111, 0.00198806, 0.000499831, 0.00542854, 0.00144401, 0.00352653, 0.00280206, 0.00373901, 0.0017164, 0.00137859,
      0.00213325, 0.00486133, 0.00376875, 0.00528951, 0.00304335, 0.00165502]
    - [0.00222778, 0.00526967, 0.00162385, 0.00179332, 0.0067453, 0.00475312, 0.00486631, 0.00131348, 0.00120566, 0.00283803,
      0.00182788, 0.00235489, 0.00557295, 0.00555108, 0.00670618, 0.00467374]
    baseline:
    - [0.00280163, 0.00358409, 0.0152182, 0.00126271, 0.00467314, 0.00210124, 0.00126627, 0.00410096, 0.00421353, 0.00544232,
      0.00102844, 0.00994884, 0.00272432, 0.000628539, 0.00541638, 0.00353572]
    - [0.00239215, 0.00130403, 0.00308559, 0.00512805, 0.00129366, 0.00355169, 0.00231215, 0.00893253, 0.00246679, 0.00272522,
      0.00455108, 0.00337533, 0.00878797, 0.00119177, 0.00916759, 0.00366687]
    - [0.00175831, 0.00273061, 0.00322836, 0.00223702, 0.00615366, 0.00262368, 0.00513469, 0.0016962, 0.00577113, 0.00298818,
      0.00410219, 0.00226572, 0.00547311, 0.00575607, 0.00124297, 0.00408516]
    - [0.00457241, 0.00117302, 0.00310467, 0.0092927, 0.00283715, 0.00276412, 0.00317963, 0.00302748, 0.000744975, 0.00845652,
      0.00383571, 0.0117504, 0.0125134, 0.00485374, 0.00646635, 0.000803496]
    - [0.00803683, 0.0103741, 0.00922321, 0.0145371, 0.00552886, 0.00575873, 0.00586991, 0.00780159, 0.0024792, 0.00620956,
      0.00290798, 0.00793191, 0.00708931, 0.00271175, 0.00655165, 0.012892]
    - [0.00184152, 0.00732316, 0.00474549, 0.00332224, 0.00118748, 0.00660054, 0.00221798, 0.00298158, 0.0021822, 0.00901598,
      0.00483653, 0.00370233, 0.00108593, 0.00507156, 0.00246045, 0.00316456]
    - [0.00208592, 0.00396305, 0.00240052, 0.00314377, 0.00187439, 0.00252893, 0.00220908, 0.00281563, 0.0136049, 0.00142776,
      0.00720881, 0.00752431, 0.00241048, 0.00090669, 0.00306798, 0.00136751]
    - [0.00196608, 0.00291455, 0.00528898, 0.0384267, 0.00289559, 0.00125737, 0.00292286, 0.00198545, 0.0149551, 0.0178912,
      0.00455792, 0.0161812, 0.0125154, 0.00171493, 0.00280746, 0.0132649]
    - [0.021719, 0.00504687, 0.00538512, 0.00556897, 0.00720733, 0.00245717, 0.00286003, 0.00723257, 0.00232666, 0.000666382,
      0.00313245, 0.0035366, 0.00629727, 0.00605172, 0.0015973, 0.002675]
    - [0.000695079, 0.01638, 0.00254368, 0.00320357, 0.00413804, 0.00448102, 0.00590332, 0.00874778, 0.00248765, 0.00230667,
      0.0131991, 0.00316602, 0.00285608, 0.00126681, 0.00245511, 0.00701626]
    - [0.00215378, 0.0052367, 0.00189445, 0.002862, 0.00404382, 0.00434156, 0.00195529, 0.0138064, 0.00369449, 0.010537, 0.0062614,
      0.00295319, 0.00951819, 0.00384869, 0.00331967, 0.00626855]
    - [0.00623324, 0.0172773, 0.00284225, 0.00464281, 0.00261162, 0.0059208, 0.0125347, 0.00728501, 0.00451093, 0.00147632,
      0.00264283, 0.00390644, 0.00529666, 0.00618465, 0.00899925, 0.00955327]
    - [0.00732037, 0.00642888, 0.00514174, 0.0128875, 0.00306327, 0.00694993, 0.00300447, 0.000644195, 0.00531485, 0.00424458,
      0.0142225, 0.00158223, 0.00138787, 0.00596521, 0.00985934, 0.00783287]
    - [0.00652511, 0.0197259, 0.00748419, 0.0015039, 0.00215058, 0.00110633, 0.00324126, 0.000861854, 0.000488937, 0.00988091,
      0.00326639, 0.006654, 0.00485037, 0.00146542, 0.003792, 0.0030478]
    - [0.0152183, 0.0109293, 0.00317794, 0.0104318, 0.00486384, 0.00509521, 0.00864044, 0.00580954, 0.00267125, 0.00926725,
      0.00425914, 0.00385845, 0.00175086, 0.00421752, 0.00477091, 0.00263849]
    - [0.00170593, 0.00307698, 0.00877679, 0.0182027, 0.00340581, 0.00214666, 0.00208537, 0.0107005, 0.00270039, 0.00227222,
      0.00140222, 0.0117693, 0.00401772, 0.0103009, 0.0105631, 0.00700446]
    - [0.000846766, 0.00163898, 0.00449229, 0.00200274, 0.00303004, 0.010612, 0.00950604, 0.00182157, 0.00406034, 0.00329901,
      0.00462861, 0.00451959, 0.0240793, 0.00222812, 0.00849937, 0.00400608]
    - [0.0057545, 0.000969136, 0.00359783, 0.000919248, 0.00852751, 0.00370332, 0.00794568, 0.000969066, 0.00175583, 0.00494414,
      0.00246642, 0.00161828, 0.00322365, 0.012624, 0.00240916, 0.00211871]
    - [0.0197399, 0.0120167, 0.00379035, 0.000713911, 0.00687213, 0.00273292, 0.00261718, 0.000993483, 0.000911597, 0.00213533,
      0.00172113, 0.000859582, 0.00620488, 0.00899413, 0.00448041, 0.00331441]
    - [0.00476653, 0.00826894, 0.00447307, 0.0153276, 0.0102468, 0.00117906, 0.00660637, 0.00968122, 0.00372465, 0.0114212,
      0.00205806, 0.00146724, 0.00630981, 0.00379718, 0.0103396, 0.00653506]
    - [0.00131986, 0.0331759, 0.0114924, 0.00724971, 0.00665715, 0.0110644, 0.0033109, 0.0197049, 0.00180913, 0.00313661,
      0.00573156, 0.00412695, 0.000748877, 0.00486912, 0.00610752, 0.00375539]
    - [0.00872359, 0.0120045, 0.00107393, 0.0032512, 0.0041439, 0.00725031, 0.00160385, 0.00470197, 0.0055646, 0.00302401,
      0.00129091, 0.0014719, 0.0309753, 0.00457548, 0.0122162, 0.00412171]
    - [0.00459173, 0.00198806, 0.000499831, 0.00602911, 0.00144401, 0.00352653, 0.00280206, 0.00373901, 0.0017164, 0.00137859,
      0.00213325, 0.00486133, 0.00376875, 0.00528951, 0.00304335, 0.00165502]
    - [0.00222778, 0.0223017, 0.00162385, 0.00179332, 0.0067453, 0.00683325, 0.0105784, 0.00131348, 0.00120566, 0.00283803,
      0.00182788, 0.00235489, 0.00524017, 0.00694828, 0.00917083, 0.00467374]
    candidates:
      stride-s8:
      - [0.00280163, 0.00358409, 0.0152182, 0.00126271, 0.00467314, 0.00210124, 0.00126627, 0.00410096, 0.00421353, 0.00544232,
        0.00102844, 0.00994884, 0.00272432, 0.000628539, 0.00541638, 0.00353572]
      - [0.00239215, 0.00130403, 0.00308559, 0.00512805, 0.00129366, 0.00355169, 0.00231215, 0.00893253, 0.00246679, 0.00272522,
        0.00455108, 0.00337533, 0.00878797, 0.00119177, 0.00916759, 0.00366687]
      - [0.00175831, 0.00273061, 0.00322836, 0.00223702, 0.00615366, 0.00262368, 0.00513469, 0.0016962, 0.00577113, 0.00298818,
        0.00410219, 0.00226572, 0.00547311, 0.00575607, 0.00124297, 0.00408516]
      - [0.00457241, 0.00117302, 0.00310467, 0.0092927, 0.00283715, 0.00276412, 0.00317963, 0.00302748, 0.000744975, 0.00845652,
        0.00383571, 0.0117504, 0.0125134, 0.00485374, 0.00646635, 0.000803496]
      - [0.00803683, 0.0103741, 0.00922321, 0.0145371, 0.00552886, 0.00575873, 0.00586991, 0.00780159, 0.0024792, 0.00620956,
        0.00290798, 0.00793191, 0.00708931, 0.00271175, 0.00655165, 0.012892]
      - [0.00184152, 0.00732316, 0.00474549, 0.00332224, 0.00118748, 0.00660054, 0.00221798, 0.00298158, 0.0021822, 0.00901598,
        0.00483653, 0.00370233, 0.00108593, 0.00507156, 0.00246045, 0.00316456]
      - [0.00208592, 0.00396305, 0.00240052, 0.00314377, 0.00187439, 0.00252893, 0.00220908, 0.00281563, 0.0136049, 0.00142776,
        0.00720881, 0.00752431, 0.00241048, 0.00090669, 0.00306798, 0.00136751]
      - [0.00196608, 0.00291455, 0.00528898, 0.0384267, 0.00289559, 0.00125737, 0.00292286, 0.00198545, 0.0149551, 0.0178912,
        0.00455792, 0.0161812, 0.0125154, 0.00171493, 0.00280746, 0.0132649]
      - [0.021719, 0.00504687, 0.00538512, 0.00556897, 0.00720733, 0.00245717, 0.00286003, 0.00723257, 0.00232666, 0.000666382,
        0.00313245, 0.0035366, 0.00629727, 0.00605172, 0.0015973, 0.002675]
      - [0.000695079, 0.01638, 0.00254368, 0.00320357, 0.00413804, 0.00448102, 0.00590332, 0.00874778, 0.00248765, 0.00230667,
        0.0131991, 0.00316602, 0.00285608, 0.00126681, 0.00245511, 0.00701626]
      - [0.00215378, 0.0052367, 0.00189445, 0.002862, 0.00404382, 0.00434156, 0.00195529, 0.0138064, 0.00369449, 0.010537,
        0.0062614, 0.00295319, 0.00951819, 0.00384869, 0.00331967, 0.00626855]
      - [0.00623324, 0.0172773, 0.00284225, 0.00464281, 0.00261162, 0.0059208, 0.0125347, 0.00728501, 0.00451093, 0.00147632,
        0.00264283, 0.00390644, 0.00529666, 0.00618465, 0.00899925, 0.00955327]
      - [0.00732037, 0.00642888, 0.00514174, 0.0128875, 0.00306327, 0.00694993, 0.00300447, 0.000644195, 0.00531485, 0.00424458,
        0.0142225, 0.00158223, 0.00138787, 0.00596521, 0.00985934, 0.00783287]
      - [0.00652511, 0.0197259, 0.00748419, 0.0015039, 0.00215058, 0.00110633, 0.00324126, 0.000861854, 0.000488937, 0.00988091,
        0.00326639, 0.006654, 0.00485037, 0.00146542, 0.003792, 0.0030478]
      - [0.0152183, 0.0109293, 0.00317794, 0.0104318, 0.00486384, 0.00509521, 0.00864044, 0.00580954, 0.00267125, 0.00926725,
        0.00425914, 0.00385845, 0.00175086, 0.00421752, 0.00477091, 0.00263849]
      - [0.00170593, 0.00307698, 0.00877679, 0.0182027, 0.00340581, 0.00214666, 0.00208537, 0.0107005, 0.00270039, 0.00227222,
        0.00140222, 0.0117693, 0.00401772, 0.0103009, 0.0105631, 0.00700446]
      - [0.000846766, 0.00163898, 0.00449229, 0.00200274, 0.00303004, 0.010612, 0.00950604, 0.00182157, 0.00406034, 0.00329901,
        0.00462861, 0.00451959, 0.0240793, 0.00222812, 0.00849937, 0.00400608]
      - [0.0057545, 0.000969136, 0.00359783, 0.000919248, 0.00852751, 0.00370332, 0.00794568, 0.000969066, 0.00175583, 0.00494414,
        0.00246642, 0.00161828, 0.00322365, 0.012624, 0.00240916, 0.00211871]
      - [0.0197399, 0.0120167, 0.00379035, 0.000713911, 0.00687213, 0.00273292, 0.00261718, 0.000993483, 0.000911597, 0.00213533,
        0.00172113, 0.000859582, 0.00620488, 0.00899413, 0.00448041, 0.00331441]
      - [0.00476653, 0.00826894, 0.00447307, 0.0153276, 0.0102468, 0.00117906, 0.00660637, 0.00968122, 0.00372465, 0.0114212,
        0.00205806, 0.00146724, 0.00630981, 0.00379718, 0.0103396, 0.00653506]
      - [0.00131986, 0.0331759, 0.0114924, 0.00724971, 0.00665715, 0.0110644, 0.0033109, 0.0197049, 0.00180913, 0.00313661,
        0.00573156, 0.00412695, 0.000748877, 0.00486912, 0.00610752, 0.00375539]
      - [0.00872359, 0.0120045, 0.00107393, 0.0032512, 0.0041439, 0.00725031, 0.00160385, 0.00470197, 0.0055646, 0.00302401,
        0.00129091, 0.0014719, 0.0309753, 0.00457548, 0.0122162, 0.00412171]
      - [0.00459173, 0.00198806, 0.000499831, 0.00602911, 0.00144401, 0.00352653, 0.00280206, 0.00373901, 0.0017164, 0.00137859,
        0.00213325, 0.00486133, 0.00376875, 0.00528951, 0.00304335, 0.00165502]
      - [0.00222778, 0.0223017, 0.00162385, 0.00179332, 0.0067453, 0.00683325, 0.0105784, 0.00131348, 0.00120566, 0.00283803,
        0.00182788, 0.00235489, 0.00524017, 0.00694828, 0.00917083, 0.00467374]
      stride-s16:
      - [0.00947215, 0.0120563, 0.0445072, 0.00429652, 0.0155484, 0.00730024, 0.00418857, 0.0130813, 0.0140379, 0.017774,
        0.00366129, 0.0320742, 0.00959694, 0.00210515, 0.0183994, 0.0118734]
      - [0.00818813, 0.00438504, 0.0101129, 0.017001, 0.004504, 0.0121108, 0.00792969, 0.0282718, 0.00860757, 0.0093957, 0.0148921,
        0.011365, 0.0283644, 0.00406063, 0.0289724, 0.0123588]
      - [0.0058871, 0.00953753, 0.0110593, 0.0079339, 0.0199862, 0.00926808, 0.0175786, 0.00596984, 0.0187768, 0.0101837,
        0.0134737, 0.00791283, 0.0180045, 0.0194277, 0.00428634, 0.013724]
      - [0.0148809, 0.00430064, 0.0108014, 0.028642, 0.00978756, 0.00935312, 0.0111557, 0.0102925, 0.0025919, 0.0273405, 0.0131194,
        0.0394429, 0.0393862, 0.0162296, 0.0214831, 0.00284827]
      - [0.0248169, 0.0342192, 0.0294829, 0.0447349, 0.0189005, 0.0190532, 0.0184526, 0.0257863, 0.00866676, 0.0208929, 0.0100112,
        0.0251555, 0.0236105, 0.00943992, 0.0224598, 0.0408715]
      - [0.00629938, 0.023923, 0.0165531, 0.0112719, 0.00439505, 0.0221439, 0.00785177, 0.0105497, 0.00747185, 0.029151, 0.0160039,
        0.0123639, 0.00375702, 0.0170222, 0.00860614, 0.010667]
      - [0.00734966, 0.0129722, 0.00822732, 0.010786, 0.00650557, 0.00832999, 0.00798304, 0.00977449, 0.0431004, 0.00495782,
        0.0223104, 0.0243923, 0.00847845, 0.00318257, 0.0109135, 0.00485821]
      - [0.00686081, 0.0101601, 0.0172693, 0.112053, 0.0100097, 0.00459577, 0.0103613, 0.00687593, 0.0471185, 0.0557142, 0.0155864,
        0.0522453, 0.0404967, 0.00584435, 0.00955393, 0.0418034]
      - [0.0659824, 0.0171616, 0.0184548, 0.0188584, 0.0236884, 0.00885747, 0.00968337, 0.0238989, 0.00804198, 0.00242456,
        0.0110023, 0.0122707, 0.0207194, 0.0205712, 0.00601222, 0.00885088]
      - [0.00249694, 0.0515068, 0.00872441, 0.0110574, 0.0143817, 0.0150124, 0.0207941, 0.0290563, 0.00919799, 0.00812092,
        0.0377076, 0.0108003, 0.00940909, 0.00465879, 0.00842475, 0.0232926]
      - [0.00757987, 0.01782, 0.00663845, 0.0100523, 0.013643, 0.0147326, 0.00684798, 0.0455851, 0.0119432, 0.0341895, 0.0213471,
        0.0103088, 0.030693, 0.0131147, 0.0116516, 0.0207544]
      - [0.0205418, 0.0499079, 0.009829, 0.0161362, 0.00889885, 0.0207457, 0.039131, 0.0233866, 0.0155456, 0.00514918, 0.00906525,
        0.0131382, 0.0176862, 0.0196353, 0.0291445, 0.0301886]
      - [0.024411, 0.0212834, 0.017954, 0.0399607, 0.0105303, 0.021938, 0.0107728, 0.00226304, 0.0182156, 0.0142385, 0.0433957,
        0.00574507, 0.00482068, 0.019901, 0.0317326, 0.0260246]
      - [0.0216462, 0.0601257, 0.0243602, 0.00550081, 0.00757482, 0.00396426, 0.0108916, 0.003075, 0.00166782, 0.03202, 0.0111705,
        0.0213762, 0.0166911, 0.00511547, 0.0133679, 0.0109576]
      - [0.0451695, 0.0338013, 0.0105237, 0.0354828, 0.0163837, 0.0169816, 0.0286645, 0.0193208, 0.00892315, 0.0293984, 0.0151903,
        0.0134281, 0.00626482, 0.0142764, 0.0154976, 0.00926722]
      - [0.00633434, 0.0106444, 0.0284982, 0.0548291, 0.0116066, 0.00749729, 0.00727495, 0.0347986, 0.00939648, 0.00793725,
        0.00496324, 0.0385819, 0.013518, 0.033328, 0.0336779, 0.0229218]
      - [0.00306589, 0.00581131, 0.015324, 0.0069629, 0.0107513, 0.034828, 0.0318519, 0.00628212, 0.0139379, 0.0116267, 0.0159289,
        0.0155433, 0.0726906, 0.00750309, 0.0288495, 0.013591]
      - [0.0190347, 0.00342588, 0.0118772, 0.00341925, 0.0289685, 0.0131054, 0.0258291, 0.00349607, 0.006289, 0.0171339, 0.00871901,
        0.00584023, 0.0113753, 0.0392997, 0.00842312, 0.00725588]
      - [0.0615879, 0.0382353, 0.0126276, 0.00255569, 0.0226901, 0.00987196, 0.00902404, 0.00344398, 0.00332015, 0.00723831,
        0.00615439, 0.00294433, 0.0210702, 0.0294602, 0.0151213, 0.0116972]
      - [0.0165785, 0.0259719, 0.0149241, 0.0485042, 0.0333264, 0.0040496, 0.022325, 0.0316462, 0.012843, 0.0370589, 0.00760571,
        0.00531276, 0.0214358, 0.0137915, 0.0335382, 0.0218846]
      - [0.00489315, 0.0999427, 0.0365109, 0.0246265, 0.0228163, 0.0368638, 0.0115544, 0.0638249, 0.00650785, 0.0111223, 0.0185144,
        0.0140566, 0.00261411, 0.016356, 0.0209044, 0.0132417]
      - [0.0284504, 0.0388803, 0.00383058, 0.0115546, 0.0142588, 0.0241411, 0.0058695, 0.016331, 0.0184753, 0.0103844, 0.00467012,
        0.005272, 0.0881409, 0.0155584, 0.0381462, 0.0140714]
      - [0.015654, 0.00686173, 0.00168532, 0.0197611, 0.00498003, 0.0125716, 0.0094217, 0.0129049, 0.00619877, 0.00496673,
        0.00807301, 0.0168978, 0.0134082, 0.0175328, 0.0105051, 0.00567258]
      - [0.00788784, 0.0650211, 0.00558578, 0.00630924, 0.0229784, 0.0232213, 0.0336031, 0.004431, 0.00434023, 0.00976534,
        0.00650003, 0.00818915, 0.0183788, 0.0233523, 0.0311241, 0.0158139]
      stride-s32:
      - [0.025385, 0.0317554, 0.101646, 0.0118435, 0.0412632, 0.0200041, 0.011813, 0.0328884, 0.0360148, 0.0453345, 0.0106123,
        0.0794934, 0.0256669, 0.00580167, 0.0475626, 0.0309222]
      - [0.0222368, 0.0126124, 0.0273088, 0.0467164, 0.0124567, 0.0337157, 0.0217383, 0.0719045, 0.023259, 0.0269217, 0.0390039,
        0.0303017, 0.0721151, 0.0114146, 0.0725267, 0.032151]
      - [0.0166042, 0.026722, 0.0302981, 0.022485, 0.0521173, 0.0261713, 0.0480583, 0.0168056, 0.0485779, 0.0281323, 0.0358845,
        0.0220223, 0.0469887, 0.0524518, 0.0121837, 0.0361632]
      - [0.0391828, 0.0132633, 0.03068, 0.0709031, 0.027054, 0.0257122, 0.0313066, 0.027406, 0.00771516, 0.0690479, 0.0339284,
        0.105317, 0.0987439, 0.0421374, 0.0560808, 0.00806145]
      - [0.0608209, 0.0898685, 0.0734511, 0.10946, 0.0501175, 0.0508382, 0.0472302, 0.067971, 0.0242496, 0.0558885, 0.0276994,
        0.0632307, 0.0626639, 0.0264807, 0.0618359, 0.098793]
      - [0.0177692, 0.0611627, 0.0455751, 0.0301551, 0.0133954, 0.0580308, 0.0218245, 0.0290523, 0.0201802, 0.0743551, 0.0440496,
        0.0326972, 0.0105373, 0.0471204, 0.024822, 0.0298511]
      - [0.0207175, 0.0336708, 0.0228743, 0.0295471, 0.0182797, 0.0236943, 0.0226525, 0.0275471, 0.106678, 0.0138105, 0.0529708,
        0.0619677, 0.0238167, 0.00889311, 0.0305778, 0.0135999]
      - [0.0194484, 0.029129, 0.0447474, 0.254953, 0.0277792, 0.0138411, 0.0284499, 0.01961, 0.116628, 0.136371, 0.0415051,
        0.130704, 0.10463, 0.0160008, 0.0254207, 0.10393]
      - [0.162025, 0.0460082, 0.0505416, 0.0499582, 0.0618354, 0.0254317, 0.0272985, 0.0621283, 0.0228369, 0.00729273, 0.0308201,
        0.0336608, 0.0542511, 0.0536639, 0.0181469, 0.0234652]
      - [0.00746475, 0.128894, 0.0245616, 0.0297495, 0.0393155, 0.0395941, 0.0578854, 0.0763965, 0.0264239, 0.0238218, 0.085133,
        0.0307095, 0.0253835, 0.0137477, 0.0239263, 0.0627388]
      - [0.0221733, 0.0478008, 0.0189123, 0.0283119, 0.0373306, 0.0387958, 0.0199309, 0.115924, 0.031204, 0.0870811, 0.0571984,
        0.0285264, 0.0784453, 0.0356155, 0.0318843, 0.0545514]
      - [0.0549228, 0.114635, 0.0267998, 0.0442707, 0.0245385, 0.0576793, 0.0976502, 0.0589309, 0.0417695, 0.0146606, 0.0261878,
        0.0355833, 0.0453886, 0.0506346, 0.0737439, 0.0743099]
      - [0.0642526, 0.0549368, 0.0490384, 0.0977251, 0.0297491, 0.0559444, 0.0301485, 0.00655605, 0.0484694, 0.0382217, 0.101517,
        0.0164107, 0.0140038, 0.0532292, 0.079097, 0.0681736]
      - [0.0551297, 0.142994, 0.0629289, 0.0160513, 0.0216007, 0.011281, 0.0318058, 0.00897772, 0.00487061, 0.0824953, 0.0302269,
        0.0543385, 0.0441203, 0.0141153, 0.0369606, 0.0305274]
      - [0.103753, 0.0842536, 0.0278252, 0.0954613, 0.0435163, 0.0452782, 0.0755655, 0.0512995, 0.0251733, 0.0737125, 0.0425198,
        0.0367002, 0.0180405, 0.0383516, 0.0402557, 0.0258915]
      - [0.0178364, 0.0294457, 0.0738844, 0.127946, 0.0305153, 0.0213791, 0.0203316, 0.0906886, 0.0264565, 0.0230383, 0.0138478,
        0.0997899, 0.0376331, 0.0841104, 0.0849494, 0.0587756]
      - [0.00966513, 0.0169677, 0.0414535, 0.0194071, 0.029688, 0.089019, 0.0841665, 0.0178023, 0.0376535, 0.0316038, 0.0434331,
        0.0432492, 0.174364, 0.0202961, 0.0753881, 0.0356088]
      - [0.0498817, 0.00996189, 0.0314239, 0.0100029, 0.0762823, 0.0362988, 0.0648724, 0.00996072, 0.0182021, 0.04708, 0.026361,
        0.0170332, 0.03258, 0.095374, 0.024521, 0.0207028]
      - [0.15062, 0.0967605, 0.0341559, 0.00761208, 0.0599815, 0.0282334, 0.0246787, 0.0101322, 0.00981057, 0.0205907, 0.0174465,
        0.00873065, 0.0569713, 0.077396, 0.0432811, 0.0325242]
      - [0.0457608, 0.0654716, 0.0388478, 0.118324, 0.0854768, 0.0120103, 0.0594356, 0.0841629, 0.0362238, 0.0935285, 0.0218891,
        0.015225, 0.057265, 0.0391269, 0.0851417, 0.0564086]
      - [0.0142327, 0.234159, 0.0918225, 0.0669204, 0.0606895, 0.0959644, 0.0329262, 0.161009, 0.0189122, 0.0316199, 0.0466868,
        0.038646, 0.00752104, 0.0429441, 0.0571149, 0.0370486]
      - [0.0724483, 0.100468, 0.0111786, 0.0333501, 0.0390587, 0.0632678, 0.0173367, 0.0463761, 0.0486799, 0.0294461, 0.0139198,
        0.0150883, 0.197529, 0.0429426, 0.0922506, 0.0370963]
      - [0.0424944, 0.0194015, 0.00497752, 0.0525171, 0.0142045, 0.0351259, 0.0257371, 0.0352312, 0.018183, 0.0149043, 0.0238214,
        0.0460176, 0.0385906, 0.0463491, 0.0293281, 0.0160135]
      - [0.0227822, 0.150287, 0.0156182, 0.0180108, 0.062489, 0.0605715, 0.0861803, 0.0125264, 0.0124014, 0.0277644, 0.0182471,
        0.0236843, 0.0493587, 0.0620491, 0.0801177, 0.0429366]
      stride-s64:
      - [0.0549613, 0.0650044, 0.184875, 0.0261164, 0.0854514, 0.0437773, 0.0262862, 0.0671251, 0.0746288, 0.0925265, 0.0242454,
        0.157416, 0.0563561, 0.0137156, 0.0986122, 0.0646103]
      - [0.0497366, 0.0305757, 0.0590576, 0.0997858, 0.0284457, 0.0742284, 0.0482623, 0.145728, 0.0511053, 0.060737, 0.081498,
        0.0670562, 0.147743, 0.026001, 0.145381, 0.0687259]
      - [0.0374999, 0.0591083, 0.0677276, 0.052784, 0.108483, 0.0593095, 0.103965, 0.0389005, 0.100694, 0.0633515, 0.0771371,
        0.0509565, 0.0982385, 0.114649, 0.0274342, 0.0784633]
      - [0.0817558, 0.0325622, 0.0689834, 0.137337, 0.0595306, 0.0576777, 0.0704888, 0.0585012, 0.018654, 0.142493, 0.0727489,
        0.220503, 0.19514, 0.0879871, 0.116541, 0.0190187]
      - [0.118513, 0.186002, 0.149773, 0.214781, 0.107243, 0.109579, 0.0953702, 0.143149, 0.0542565, 0.120455, 0.0616422,
        0.126778, 0.131306, 0.0601946, 0.135909, 0.191798]
      - [0.0408683, 0.124853, 0.101643, 0.0659852, 0.0331341, 0.123636, 0.0487968, 0.0654967, 0.0444361, 0.152152, 0.095429,
        0.0693921, 0.0248081, 0.10406, 0.0567843, 0.068617]
      - [0.0468313, 0.0696977, 0.0515564, 0.0651936, 0.0419429, 0.0529372, 0.0515181, 0.0632019, 0.21363, 0.0311927, 0.102141,
        0.124347, 0.0550782, 0.0211313, 0.0689862, 0.0315465]
      - [0.0440658, 0.0653149, 0.0928124, 0.462495, 0.0613418, 0.0319202, 0.0622641, 0.0438966, 0.228361, 0.262064, 0.0891009,
        0.261769, 0.214925, 0.0370047, 0.0559334, 0.206139]
      - [0.313015, 0.0980552, 0.108721, 0.104749, 0.130703, 0.058906, 0.061039, 0.129398, 0.0528816, 0.0182152, 0.0681622,
        0.0734152, 0.113328, 0.116685, 0.0428009, 0.0502296]
      - [0.0179512, 0.253242, 0.0546847, 0.0652505, 0.0865416, 0.0822436, 0.124169, 0.158366, 0.0603826, 0.0543654, 0.155188,
        0.0687596, 0.056812, 0.0331735, 0.0546003, 0.130965]
      - [0.0522052, 0.100226, 0.044604, 0.0657176, 0.0829373, 0.0817327, 0.0462396, 0.235972, 0.0659938, 0.175772, 0.126136,
        0.062824, 0.161601, 0.076983, 0.0704495, 0.11549]
      - [0.115726, 0.210335, 0.0592032, 0.0980327, 0.054118, 0.124339, 0.192127, 0.118525, 0.091147, 0.0344114, 0.0597997,
        0.0761511, 0.0955929, 0.106859, 0.150384, 0.148252]
      - [0.132694, 0.112099, 0.107337, 0.193045, 0.0678991, 0.112204, 0.0672333, 0.0151023, 0.103905, 0.0836521, 0.192529,
        0.0384397, 0.0326776, 0.113601, 0.156574, 0.141888]
      - [0.114892, 0.274415, 0.131163, 0.039031, 0.0507903, 0.0261317, 0.0719157, 0.0213637, 0.012352, 0.172153, 0.0660454,
        0.112179, 0.0961572, 0.0325251, 0.0829378, 0.0684797]
      - [0.192609, 0.168069, 0.0587775, 0.198401, 0.0933288, 0.096117, 0.157387, 0.109961, 0.0561727, 0.15062, 0.0940983,
        0.0792248, 0.042572, 0.0823531, 0.0820654, 0.0584006]
      - [0.0412916, 0.0643335, 0.155438, 0.241152, 0.0651964, 0.0470109, 0.0454213, 0.187742, 0.0585841, 0.0521326, 0.0320445,
        0.205213, 0.0837633, 0.169081, 0.172761, 0.12101]
      - [0.0234807, 0.0393568, 0.0898789, 0.0440858, 0.0659726, 0.180616, 0.180391, 0.0408406, 0.0816276, 0.0679746, 0.0951598,
        0.0939572, 0.332016, 0.0434249, 0.1582, 0.0763159]
      - [0.105148, 0.0242453, 0.0687644, 0.0247731, 0.161083, 0.0811574, 0.132855, 0.0237978, 0.0424285, 0.101403, 0.0627796,
        0.0401135, 0.0754745, 0.183624, 0.0569041, 0.0459793]
      - [0.292742, 0.192649, 0.0735452, 0.0183384, 0.124276, 0.0653734, 0.0549617, 0.023683, 0.0233537, 0.0471596, 0.0402882,
        0.0210769, 0.123824, 0.16219, 0.0932097, 0.071532]
      - [0.0995076, 0.130501, 0.0816633, 0.233818, 0.18024, 0.027208, 0.127065, 0.177228, 0.0803604, 0.191116, 0.0509719,
        0.0349486, 0.12012, 0.0881824, 0.175259, 0.11895]
      - [0.032871, 0.442137, 0.183096, 0.143022, 0.130491, 0.198801, 0.0724519, 0.323934, 0.043731, 0.0729165, 0.0959097,
        0.0861064, 0.0177393, 0.0903836, 0.123322, 0.0842413]
      - [0.148872, 0.204102, 0.0270049, 0.0756799, 0.086602, 0.132391, 0.0397618, 0.101707, 0.101869, 0.0660288, 0.0341968,
        0.0348257, 0.352595, 0.0941265, 0.177856, 0.077759]
      - [0.0938663, 0.045288, 0.0118735, 0.111094, 0.0329903, 0.0789638, 0.0573391, 0.0785893, 0.0426829, 0.0350296, 0.0572779,
        0.100333, 0.085919, 0.0982535, 0.0663713, 0.0372789]
      - [0.0516488, 0.27923, 0.0349859, 0.0414934, 0.131952, 0.12943, 0.173511, 0.0279781, 0.0292014, 0.0632252, 0.0409943,
        0.0538194, 0.104207, 0.129009, 0.168, 0.0921922]
      stride-s128:
      - [0.0950509, 0.109159, 0.279393, 0.0462372, 0.143053, 0.0774432, 0.0484682, 0.110951, 0.124146, 0.152319, 0.0446471,
        0.255987, 0.0981397, 0.0268062, 0.166007, 0.10969]
      - [0.0877839, 0.0562757, 0.101055, 0.169803, 0.0520066, 0.130804, 0.0847104, 0.235929, 0.0905599, 0.109665, 0.14049,
        0.115835, 0.244957, 0.0479229, 0.234576, 0.118112]
      - [0.0679224, 0.103604, 0.118227, 0.0986386, 0.183282, 0.106763, 0.181119, 0.0739661, 0.168292, 0.111764, 0.129366,
        0.0929749, 0.162249, 0.201392, 0.0495693, 0.137016]
      - [0.139365, 0.0637904, 0.123783, 0.219708, 0.10469, 0.103139, 0.123899, 0.102471, 0.0353402, 0.236256, 0.126289, 0.372076,
        0.311996, 0.148898, 0.195829, 0.0365913]
      - [0.186833, 0.30918, 0.24683, 0.34688, 0.183539, 0.186637, 0.155116, 0.241253, 0.0957995, 0.206608, 0.112055, 0.205154,
        0.220146, 0.10983, 0.232827, 0.302426]
      - [0.0745825, 0.206389, 0.180591, 0.114804, 0.0630104, 0.210231, 0.0861216, 0.119418, 0.0789377, 0.253437, 0.165469,
        0.119381, 0.0460951, 0.182908, 0.103282, 0.120921]
      - [0.0854281, 0.117804, 0.0921088, 0.115159, 0.0768689, 0.0949854, 0.0940073, 0.114244, 0.343901, 0.0547911, 0.161702,
        0.206121, 0.0989684, 0.0407852, 0.123678, 0.0561193]
      - [0.0804465, 0.118206, 0.153906, 0.697778, 0.109927, 0.0601544, 0.111579, 0.0792167, 0.363065, 0.41522, 0.154066, 0.427557,
        0.354178, 0.0687756, 0.0975184, 0.330154]
      - [0.491314, 0.165417, 0.187208, 0.177842, 0.218893, 0.108241, 0.107315, 0.217645, 0.0969377, 0.035616, 0.120283, 0.129138,
        0.192085, 0.199175, 0.0809325, 0.0865655]
      - [0.035245, 0.406651, 0.0955111, 0.113388, 0.149065, 0.139193, 0.214138, 0.262894, 0.110906, 0.101046, 0.238259, 0.123927,
        0.101884, 0.0624298, 0.0973963, 0.223274]
      - [0.0969439, 0.17387, 0.0808992, 0.119455, 0.14921, 0.138961, 0.0854217, 0.392552, 0.113043, 0.285273, 0.216743, 0.110313,
        0.268214, 0.13371, 0.12601, 0.195056]
      - [0.196477, 0.316851, 0.107158, 0.17474, 0.0955916, 0.218279, 0.306284, 0.194385, 0.158253, 0.0620891, 0.110319, 0.131674,
        0.159952, 0.183052, 0.245312, 0.239473]
      - [0.223076, 0.186166, 0.185607, 0.312399, 0.121806, 0.18492, 0.11971, 0.0283756, 0.177457, 0.145887, 0.299606, 0.0703119,
        0.0598433, 0.192523, 0.253474, 0.238506]
      - [0.191727, 0.427404, 0.217471, 0.0723483, 0.094597, 0.0485396, 0.130971, 0.0399215, 0.024606, 0.287491, 0.114042,
        0.187474, 0.166862, 0.0593477, 0.149353, 0.123103]
      - [0.296005, 0.26937, 0.0980809, 0.330781, 0.15819, 0.16393, 0.261874, 0.189964, 0.100178, 0.243956, 0.164685, 0.136193,
        0.0774063, 0.139764, 0.138121, 0.106036]
      - [0.0782167, 0.11132, 0.262737, 0.374342, 0.112298, 0.0824823, 0.0799111, 0.317254, 0.103591, 0.0951057, 0.0594065,
        0.345929, 0.150776, 0.276416, 0.283984, 0.200586]
      - [0.0453529, 0.072471, 0.154019, 0.0791571, 0.117763, 0.299999, 0.30979, 0.0741398, 0.138728, 0.120373, 0.168208, 0.165984,
        0.519666, 0.076235, 0.26755, 0.131412]
      - [0.177863, 0.0453547, 0.116698, 0.0479841, 0.273975, 0.144276, 0.219748, 0.0455578, 0.0771291, 0.174041, 0.115843,
        0.0734455, 0.132193, 0.287883, 0.105416, 0.0848262]
      - [0.461935, 0.309889, 0.129625, 0.034122, 0.209465, 0.116785, 0.0977253, 0.0442586, 0.0446269, 0.0862833, 0.0734321,
        0.0410687, 0.214814, 0.274008, 0.164254, 0.126497]
      - [0.173101, 0.210328, 0.140849, 0.379027, 0.300858, 0.0503341, 0.218974, 0.297884, 0.141745, 0.317226, 0.0953629, 0.0639433,
        0.204555, 0.158033, 0.287829, 0.201958]
      - [0.0611308, 0.670291, 0.294797, 0.241394, 0.22213, 0.327546, 0.127066, 0.527529, 0.0790995, 0.136137, 0.158775, 0.152392,
        0.0341823, 0.153864, 0.215427, 0.149418]
      - [0.24618, 0.340603, 0.0521973, 0.135287, 0.153719, 0.223756, 0.0733172, 0.1831, 0.169644, 0.11834, 0.0654348, 0.064472,
        0.529542, 0.165306, 0.280127, 0.133748]
      - [0.16371, 0.0819472, 0.0235201, 0.186635, 0.0623878, 0.143583, 0.104812, 0.139192, 0.0788077, 0.0652549, 0.106285,
        0.175371, 0.156583, 0.165622, 0.119626, 0.0694845]
      - [0.0942169, 0.424782, 0.0657725, 0.0760936, 0.227146, 0.217826, 0.284525, 0.0511809, 0.0559795, 0.115325, 0.0739315,
        0.0981616, 0.177817, 0.219612, 0.285678, 0.161126]
      stride-s256:
      - [0.136865, 0.152779, 0.358658, 0.0681428, 0.200782, 0.111552, 0.0724819, 0.153024, 0.171111, 0.212233, 0.0678018,
        0.346186, 0.138861, 0.0424287, 0.231444, 0.153553]
      - [0.127012, 0.0854996, 0.143275, 0.241916, 0.0774758, 0.190329, 0.12253, 0.324037, 0.130867, 0.162613, 0.198792, 0.167959,
        0.337137, 0.0707074, 0.322425, 0.167126]
      - [0.0994589, 0.150353, 0.171732, 0.15055, 0.256074, 0.154478, 0.259379, 0.111607, 0.233632, 0.164568, 0.181153, 0.1386,
        0.226114, 0.288756, 0.0756875, 0.198928]
      - [0.197339, 0.0979803, 0.181818, 0.29458, 0.153013, 0.150049, 0.178113, 0.147375, 0.0552092, 0.328937, 0.179392, 0.527092,
        0.421008, 0.205415, 0.271545, 0.0557861]
      - [0.252628, 0.426677, 0.343155, 0.465276, 0.260331, 0.266958, 0.214696, 0.337324, 0.13898, 0.29274, 0.164231, 0.277511,
        0.305849, 0.161746, 0.328606, 0.40776]
      - [0.110352, 0.287782, 0.263387, 0.16405, 0.0978049, 0.296849, 0.126065, 0.175345, 0.113661, 0.349567, 0.240731, 0.169068,
        0.0701319, 0.264294, 0.154427, 0.175125]
      - [0.128434, 0.165617, 0.133579, 0.168693, 0.114428, 0.14214, 0.140264, 0.169083, 0.465821, 0.0802878, 0.21671, 0.284143,
        0.147723, 0.0630645, 0.178718, 0.0824883]
      - [0.120006, 0.174426, 0.212917, 0.905273, 0.160354, 0.0940141, 0.163205, 0.117363, 0.488336, 0.555158, 0.219875, 0.584795,
        0.490624, 0.104108, 0.142942, 0.442268]
      - [0.66165, 0.233403, 0.267425, 0.250566, 0.305107, 0.160381, 0.1549, 0.303846, 0.143812, 0.0550873, 0.174016, 0.183389,
        0.267399, 0.279794, 0.123026, 0.12421]
      - [0.0534562, 0.547241, 0.138172, 0.164381, 0.216543, 0.194783, 0.306369, 0.365372, 0.163451, 0.151135, 0.310815, 0.180932,
        0.146998, 0.0961726, 0.141954, 0.313116]
      - [0.146231, 0.247116, 0.12213, 0.18047, 0.219112, 0.195735, 0.127822, 0.544141, 0.159667, 0.389614, 0.311119, 0.1589,
        0.371599, 0.190861, 0.184894, 0.272382]
      - [0.278972, 0.413826, 0.155979, 0.254589, 0.138271, 0.316417, 0.41217, 0.266871, 0.226611, 0.0929697, 0.163026, 0.18862,
        0.223624, 0.264004, 0.335347, 0.326031]
      - [0.31122, 0.25774, 0.264573, 0.422441, 0.178112, 0.253479, 0.176873, 0.0426653, 0.253857, 0.20775, 0.396435, 0.10413,
        0.0904848, 0.271777, 0.340875, 0.332146]
      - [0.265028, 0.569585, 0.302215, 0.110394, 0.139945, 0.0720668, 0.194889, 0.0608612, 0.0393946, 0.399694, 0.162464,
        0.262374, 0.236171, 0.0885859, 0.221903, 0.181355]
      - [0.387431, 0.36604, 0.138075, 0.456138, 0.223818, 0.230534, 0.366109, 0.267881, 0.145942, 0.335163, 0.240247, 0.193249,
        0.116964, 0.199694, 0.190912, 0.15584]
      - [0.119075, 0.161333, 0.367494, 0.495617, 0.161181, 0.121069, 0.117725, 0.443029, 0.149762, 0.140485, 0.0891598, 0.491978,
        0.217083, 0.374933, 0.391354, 0.275277]
      - [0.0697108, 0.106547, 0.217347, 0.115788, 0.172399, 0.412511, 0.437745, 0.111098, 0.197878, 0.173924, 0.245021, 0.240002,
        0.691259, 0.110019, 0.371548, 0.188767]
      - [0.24719, 0.0690116, 0.164856, 0.0739227, 0.391321, 0.211446, 0.304752, 0.0710486, 0.116497, 0.251197, 0.172507, 0.110477,
        0.193386, 0.380814, 0.158971, 0.125315]
      - [0.611234, 0.418013, 0.184973, 0.0518627, 0.293767, 0.172146, 0.142287, 0.0685009, 0.0682047, 0.127909, 0.108765,
        0.0629607, 0.309431, 0.383394, 0.239494, 0.181732]
      - [0.249277, 0.285573, 0.197406, 0.51069, 0.419132, 0.0756318, 0.30934, 0.417993, 0.20393, 0.439103, 0.142817, 0.0951873,
        0.289645, 0.231486, 0.398197, 0.284664]
      - [0.0941066, 0.870482, 0.40123, 0.339653, 0.312093, 0.45701, 0.186671, 0.709364, 0.118299, 0.201524, 0.216698, 0.221146,
        0.0520758, 0.215552, 0.308957, 0.218243]
      - [0.340282, 0.473773, 0.0793328, 0.199566, 0.221863, 0.317674, 0.109737, 0.266246, 0.235785, 0.173901, 0.102626, 0.0962023,
        0.681489, 0.23852, 0.370791, 0.188972]
      - [0.233323, 0.12031, 0.0370531, 0.261488, 0.09458, 0.210923, 0.153243, 0.202044, 0.118075, 0.100004, 0.160426, 0.252755,
        0.230384, 0.235859, 0.176244, 0.104993]
      - [0.140895, 0.555205, 0.0965184, 0.11288, 0.320882, 0.304965, 0.38972, 0.0784742, 0.084478, 0.171557, 0.109092, 0.147476,
        0.254198, 0.30842, 0.403184, 0.230198]
      qprobe_topk-s18:
      - [0.0135999, 0.0208251, 0.0265208, 0.0130552, 0.0139955, 0.0153303, 0.0194321, 0.0231981, 0.0186168, 0.0199935, 0.00991603,
        0.0313386, 0.0183075, 0.00968686, 0.0152166, 0.0126686]
      - [0.0100603, 0.0165105, 0.0132173, 0.0155795, 0.0246097, 0.016757, 0.0175622, 0.0291727, 0.0159494, 0.0168824, 0.0138491,
        0.0181867, 0.0242318, 0.0123796, 0.0254216, 0.0170473]
      - [0.0137641, 0.0106155, 0.020221, 0.0172191, 0.0232931, 0.0154713, 0.0196133, 0.01692, 0.0171229, 0.0168292, 0.0149832,
        0.0161025, 0.0265243, 0.02299, 0.00720723, 0.0196151]
      - [0.0227877, 0.0154471, 0.0151302, 0.0243307, 0.0151404, 0.0149705, 0.0148343, 0.0159974, 0.00904086, 0.0212926, 0.0176241,
        0.0329503, 0.03264, 0.0167014, 0.0224621, 0.0127836]
      - [0.018382, 0.0224402, 0.0266657, 0.0350293, 0.0237131, 0.0186835, 0.019239, 0.031186, 0.0222892, 0.0312717, 0.0200717,
        0.0210603, 0.0236536, 0.0184377, 0.0271885, 0.0283218]
      - [0.0149162, 0.0328652, 0.016213, 0.0162659, 0.0123976, 0.0205738, 0.0120731, 0.0206599, 0.011195, 0.029915, 0.0229378,
        0.0175345, 0.0134724, 0.023016, 0.0108538, 0.0138154]
      - [0.0196125, 0.016751, 0.0185456, 0.0159297, 0.0140089, 0.0142617, 0.0137896, 0.00925647, 0.0312764, 0.0120871, 0.0186002,
        0.0170271, 0.0169583, 0.0146931, 0.0160973, 0.011462]
      - [0.0120294, 0.016061, 0.0276774, 0.0475664, 0.0194609, 0.0190135, 0.0146942, 0.0124479, 0.0285832, 0.0417333, 0.0195431,
        0.0330402, 0.0281614, 0.0285046, 0.0163911, 0.0223806]
      - [0.040675, 0.0196914, 0.0169557, 0.0163756, 0.0236089, 0.0160753, 0.0181183, 0.0222266, 0.013947, 0.00733422, 0.0131989,
        0.0221108, 0.0186186, 0.0254443, 0.0213447, 0.00995192]
      - [0.0108556, 0.0388478, 0.0184297, 0.0213075, 0.019188, 0.0173597, 0.0174831, 0.0200556, 0.0142711, 0.0146698, 0.0225242,
        0.0148469, 0.019645, 0.015044, 0.0166688, 0.028917]
      - [0.014218, 0.0203569, 0.0137218, 0.0185164, 0.0162589, 0.0173019, 0.012504, 0.028083, 0.0166897, 0.0303911, 0.0264418,
        0.0147268, 0.0271813, 0.0161118, 0.0165869, 0.0186153]
      - [0.0193601, 0.0299481, 0.0211261, 0.0165721, 0.0128974, 0.0192911, 0.0255203, 0.0248646, 0.0246632, 0.0154159, 0.0191933,
        0.0128667, 0.0213394, 0.0195688, 0.0269569, 0.0351266]
      - [0.0195605, 0.0163517, 0.017872, 0.0297093, 0.0253558, 0.0205512, 0.0244301, 0.0108498, 0.0293245, 0.0187596, 0.0257346,
        0.0136555, 0.0113418, 0.0222118, 0.0275407, 0.0301005]
      - [0.0228736, 0.041878, 0.0296642, 0.00801685, 0.0195701, 0.0152518, 0.0149087, 0.0104033, 0.0151392, 0.0354445, 0.0136991,
        0.0298054, 0.0178321, 0.013071, 0.0154524, 0.0181448]
      - [0.0283932, 0.0264766, 0.0130702, 0.0245236, 0.0128108, 0.0181602, 0.0205829, 0.0163309, 0.0173158, 0.0242489, 0.0199226,
        0.0105613, 0.0127984, 0.0180623, 0.0203007, 0.0152882]
      - [0.0138872, 0.0184996, 0.038681, 0.0354852, 0.0182751, 0.0119426, 0.012181, 0.0264185, 0.0141432, 0.0146302, 0.0128351,
        0.0346387, 0.0162127, 0.0400489, 0.0298816, 0.0212287]
      - [0.0131887, 0.0117743, 0.0192282, 0.0130526, 0.0151341, 0.0283525, 0.0224153, 0.0153836, 0.0109514, 0.0167014, 0.0230164,
        0.0198258, 0.0463279, 0.0114748, 0.018012, 0.0134236]
      - [0.0172744, 0.00997373, 0.0115591, 0.0138651, 0.0285082, 0.0182544, 0.0286573, 0.0121139, 0.00754154, 0.0162948, 0.0122883,
        0.0121607, 0.0194696, 0.0284182, 0.0201699, 0.0140834]
      - [0.0343875, 0.0339821, 0.0210814, 0.0118117, 0.0146671, 0.0169997, 0.0118354, 0.0127403, 0.00859863, 0.0248539, 0.010164,
        0.0139577, 0.0227399, 0.0296921, 0.0231686, 0.0156522]
      - [0.0234706, 0.0193715, 0.0180774, 0.0358838, 0.0263773, 0.0124014, 0.0219464, 0.0373597, 0.0119589, 0.0244844, 0.0107853,
        0.0109489, 0.0159873, 0.0214448, 0.0311151, 0.0181027]
      - [0.00998485, 0.0573739, 0.0286535, 0.0229448, 0.0159741, 0.0298405, 0.0224077, 0.0444568, 0.00893651, 0.0154746, 0.0160314,
        0.0174754, 0.0117494, 0.0195965, 0.0201077, 0.0238277]
      - [0.0178823, 0.0318343, 0.0139355, 0.0134124, 0.0187307, 0.0269211, 0.0172264, 0.0160311, 0.018704, 0.0148699, 0.0164347,
        0.0125632, 0.0507254, 0.0163476, 0.0256648, 0.0146124]
      - [0.0129536, 0.020408, 0.0112229, 0.020228, 0.0111674, 0.0181832, 0.0115755, 0.0228933, 0.0111042, 0.0159143, 0.0165727,
        0.0178084, 0.013067, 0.0270625, 0.0137795, 0.0179363]
      - [0.0124326, 0.0525662, 0.00681395, 0.013079, 0.0223623, 0.0183381, 0.0259605, 0.0180847, 0.00958968, 0.0197542, 0.0123392,
        0.0139198, 0.0178686, 0.021901, 0.023308, 0.0252291]
      qprobe_topk-s36:
      - [0.0237072, 0.0327229, 0.0525145, 0.0193505, 0.0253417, 0.0218549, 0.0250494, 0.0371063, 0.0310912, 0.0352606, 0.014624,
        0.0591357, 0.0288568, 0.0130723, 0.0305513, 0.0227259]
      - [0.0187003, 0.0222055, 0.0214912, 0.028042, 0.0313585, 0.0268249, 0.0274486, 0.0530803, 0.0249913, 0.0262854, 0.0266536,
        0.0289223, 0.0506454, 0.0181831, 0.0505253, 0.0311799]
      - [0.0216564, 0.0187116, 0.0321394, 0.0262395, 0.041813, 0.0254079, 0.0353505, 0.0249648, 0.0320508, 0.029653, 0.0267895,
        0.0244848, 0.0439544, 0.0407239, 0.0116852, 0.0313218]
      - [0.0354641, 0.0227402, 0.0241474, 0.0494638, 0.0268106, 0.0241082, 0.0257541, 0.0263172, 0.0130759, 0.0424229, 0.0276527,
        0.0615194, 0.0652606, 0.0285913, 0.0397992, 0.0168056]
      - [0.0357702, 0.0489821, 0.0519917, 0.0698642, 0.0411568, 0.0358786, 0.032817, 0.0559215, 0.03211, 0.0510166, 0.0314877,
        0.0391093, 0.0431235, 0.0286303, 0.0454644, 0.0554301]
      - [0.0225853, 0.0526167, 0.0323024, 0.027711, 0.0170851, 0.0384069, 0.0205392, 0.0321811, 0.018466, 0.0568018, 0.0403522,
        0.030329, 0.0198021, 0.0417716, 0.0201629, 0.023428]
      - [0.0304168, 0.0285385, 0.0289062, 0.0277671, 0.0210023, 0.0241332, 0.022905, 0.0171603, 0.0670927, 0.0188133, 0.0348174,
        0.033848, 0.0273187, 0.0196432, 0.0298393, 0.0171912]
      - [0.0191012, 0.0269764, 0.0452359, 0.108906, 0.0307122, 0.0263652, 0.0242921, 0.0199049, 0.0599542, 0.0876389, 0.0380215,
        0.0738962, 0.0558765, 0.0377493, 0.0265987, 0.0473269]
      - [0.0903763, 0.0377191, 0.0365284, 0.030989, 0.0420195, 0.0257231, 0.0291382, 0.0400189, 0.0229251, 0.01011, 0.0226704,
        0.0360443, 0.0393146, 0.0405289, 0.0313138, 0.0177999]
      - [0.0143271, 0.0789013, 0.0268736, 0.035249, 0.0342782, 0.030804, 0.0341892, 0.0425723, 0.0225663, 0.0244708, 0.0459636,
        0.0270448, 0.0281107, 0.0216387, 0.0281451, 0.0520128]
      - [0.0230311, 0.0370768, 0.0208547, 0.0272896, 0.031376, 0.0299776, 0.0190922, 0.0617683, 0.028991, 0.0584465, 0.0453883,
        0.0259563, 0.0510492, 0.0284358, 0.0281148, 0.0362606]
      - [0.0360189, 0.0626152, 0.0307009, 0.0289911, 0.0218153, 0.0362644, 0.0533673, 0.0480403, 0.0401853, 0.0209724, 0.0306699,
        0.025809, 0.0416697, 0.0346387, 0.0543867, 0.0685586]
      - [0.0355502, 0.0313682, 0.036357, 0.0607713, 0.0401192, 0.03761, 0.0348586, 0.0147028, 0.0471303, 0.0331416, 0.0523342,
        0.0207067, 0.0167944, 0.040205, 0.0543792, 0.0583156]
      - [0.0428738, 0.0904966, 0.0532008, 0.0133826, 0.0299584, 0.0204032, 0.0253677, 0.0154464, 0.0193481, 0.0662545, 0.0229173,
        0.0530208, 0.0312873, 0.0203788, 0.0275342, 0.031621]
      - [0.0581746, 0.0566747, 0.0238892, 0.0505695, 0.026507, 0.0315584, 0.0435121, 0.0318482, 0.0277518, 0.0499568, 0.0352662,
        0.0216115, 0.019893, 0.0312404, 0.0331402, 0.0265926]
      - [0.0221072, 0.0317812, 0.0734159, 0.0788558, 0.0291479, 0.0191651, 0.0197124, 0.0560461, 0.0243125, 0.0209521, 0.0201469,
        0.0651037, 0.0280162, 0.0742381, 0.0630356, 0.0426319]
      - [0.0183027, 0.0197884, 0.033064, 0.0215778, 0.0257902, 0.0582592, 0.0482792, 0.0224585, 0.0222249, 0.0286243, 0.0376192,
        0.0369249, 0.101301, 0.0193079, 0.0376064, 0.0253769]
      - [0.030396, 0.0136089, 0.0212834, 0.0193546, 0.0562457, 0.0313854, 0.050249, 0.0172476, 0.0136609, 0.0301283, 0.0191487,
        0.0194909, 0.0319137, 0.0573904, 0.0322108, 0.0232539]
      - [0.0770033, 0.0686435, 0.0365738, 0.0152928, 0.0309287, 0.028073, 0.0192622, 0.0184175, 0.0124725, 0.0367674, 0.0174708,
        0.0192352, 0.0425147, 0.0561037, 0.039861, 0.0286827]
      - [0.0412556, 0.0377983, 0.033656, 0.0724609, 0.0513974, 0.0180791, 0.0413223, 0.0673525, 0.0231352, 0.0505932, 0.0181789,
        0.0172219, 0.0344944, 0.0379751, 0.0674996, 0.0371001]
      - [0.0154896, 0.127941, 0.058804, 0.0452814, 0.0331965, 0.060729, 0.0353605, 0.0860619, 0.0146063, 0.0261244, 0.0327916,
        0.0318807, 0.0158078, 0.0362443, 0.0395494, 0.0383169]
      - [0.037492, 0.0655073, 0.0203799, 0.0237141, 0.0316822, 0.0483933, 0.0242885, 0.0305108, 0.0368556, 0.0254958, 0.0245521,
        0.0197362, 0.109277, 0.0288851, 0.0514668, 0.0275467]
      - [0.0281256, 0.0305792, 0.0150538, 0.0375277, 0.0174892, 0.0306663, 0.0207578, 0.0404819, 0.0188258, 0.0225185, 0.0254587,
        0.0331453, 0.0236295, 0.0479871, 0.0234738, 0.0264375]
      - [0.0194032, 0.1053, 0.0129242, 0.021162, 0.0434793, 0.0354033, 0.0545242, 0.0234875, 0.0155652, 0.0313793, 0.0188776,
        0.0219478, 0.0338467, 0.0427721, 0.0433092, 0.0407274]
      qprobe_topk-s72:
      - [0.0410512, 0.0514677, 0.0989738, 0.0295202, 0.0456304, 0.0331135, 0.0316407, 0.0575468, 0.0507998, 0.0624256, 0.0222343,
        0.107764, 0.0444636, 0.0179777, 0.0589421, 0.0410303]
      - [0.0340124, 0.0301412, 0.0353044, 0.0532537, 0.0386248, 0.0448968, 0.0423621, 0.0957215, 0.0395163, 0.0436562, 0.0514826,
        0.0475649, 0.0961795, 0.0264865, 0.0950336, 0.0554775]
      - [0.0334797, 0.0342736, 0.0526037, 0.0421641, 0.0743695, 0.0440811, 0.0647835, 0.0394795, 0.0610245, 0.0514668, 0.0473691,
        0.0380474, 0.0728207, 0.0731387, 0.0192729, 0.0509957]
      - [0.0570794, 0.0349445, 0.0411635, 0.0944318, 0.0468339, 0.0402039, 0.045009, 0.0429607, 0.0189254, 0.0793694, 0.0469493,
        0.118214, 0.121555, 0.051831, 0.0712983, 0.0218964]
      - [0.0684831, 0.0992985, 0.0973244, 0.12914, 0.0753345, 0.0698047, 0.0574765, 0.0990196, 0.0473754, 0.0842307, 0.0494779,
        0.0729251, 0.0785227, 0.0458494, 0.0799016, 0.104782]
      - [0.0344968, 0.0862232, 0.0648158, 0.0469295, 0.0237261, 0.0711046, 0.0365086, 0.0527976, 0.0321551, 0.103762, 0.0727719,
        0.0518148, 0.0292288, 0.0768078, 0.0380438, 0.0406474]
      - [0.0484056, 0.0483357, 0.044724, 0.0480792, 0.0325487, 0.0407505, 0.0388422, 0.0330868, 0.133645, 0.028824, 0.0611288,
        0.0653998, 0.0448553, 0.0256181, 0.0548397, 0.0269142]
      - [0.0327672, 0.0453985, 0.0744771, 0.222878, 0.049592, 0.0384018, 0.0418499, 0.032976, 0.11869, 0.168977, 0.070553,
        0.151433, 0.107452, 0.0495323, 0.0435037, 0.0973892]
      - [0.182704, 0.0707932, 0.0748256, 0.0587253, 0.0764412, 0.0436487, 0.0478433, 0.0731048, 0.0400203, 0.0144197, 0.0408665,
        0.0586752, 0.0778401, 0.0679655, 0.0457082, 0.0319137]
      - [0.0185905, 0.153337, 0.0408893, 0.0579008, 0.0607646, 0.0545044, 0.0674983, 0.0869455, 0.0375273, 0.042037, 0.0825676,
        0.0497775, 0.0422582, 0.0321825, 0.0453593, 0.0923246]
      - [0.0371401, 0.0694066, 0.0347372, 0.0427366, 0.0595246, 0.0534094, 0.0308955, 0.128337, 0.050884, 0.110974, 0.0821792,
        0.0447041, 0.0960575, 0.0514466, 0.0498796, 0.0680445]
      - [0.069221, 0.120727, 0.0471404, 0.0560545, 0.0370207, 0.0668983, 0.104989, 0.0873596, 0.0647154, 0.0295254, 0.050948,
        0.0511443, 0.0757306, 0.0625766, 0.103424, 0.120903]
      - [0.0698964, 0.059103, 0.0704219, 0.117209, 0.0625499, 0.068364, 0.0507506, 0.0198531, 0.0779275, 0.0593027, 0.0998231,
        0.0330612, 0.0262029, 0.0737435, 0.100968, 0.108266]
      - [0.0786222, 0.175626, 0.0928463, 0.0235701, 0.0468683, 0.0270611, 0.0449503, 0.0224583, 0.0244067, 0.12109, 0.0416647,
        0.0919274, 0.0566371, 0.0321364, 0.0510264, 0.0555705]
      - [0.111788, 0.111157, 0.043335, 0.10153, 0.053138, 0.0579213, 0.0872202, 0.0617671, 0.0463688, 0.09561, 0.0634841,
        0.0437141, 0.0324939, 0.0541688, 0.0571389, 0.0455231]
      - [0.0365551, 0.0546339, 0.132801, 0.154152, 0.0483069, 0.0326493, 0.0333658, 0.109616, 0.0416729, 0.0335232, 0.0305412,
        0.120866, 0.0505541, 0.131612, 0.121825, 0.0810915]
      - [0.0259527, 0.033225, 0.0601343, 0.0355666, 0.04454, 0.1146, 0.0982674, 0.0347336, 0.0433401, 0.0496121, 0.0635265,
        0.0675563, 0.201324, 0.0337007, 0.0754761, 0.0474014]
      - [0.0545002, 0.0201283, 0.0374509, 0.0275366, 0.108394, 0.0572378, 0.0879647, 0.0240912, 0.0244077, 0.0577006, 0.0318287,
        0.0327086, 0.0537914, 0.106531, 0.0517467, 0.0377863]
      - [0.15467, 0.128312, 0.0626092, 0.0192578, 0.064049, 0.0475467, 0.0332409, 0.0269208, 0.0186078, 0.0532319, 0.0309859,
        0.0265582, 0.0788112, 0.103083, 0.0703688, 0.0519177]
      - [0.0738879, 0.0717538, 0.0606243, 0.140073, 0.0988047, 0.0266739, 0.0786234, 0.119446, 0.0462868, 0.0998101, 0.0322951,
        0.0280472, 0.0729258, 0.0669058, 0.130796, 0.0729692]
      - [0.0243414, 0.252518, 0.111834, 0.0876588, 0.0683759, 0.115646, 0.058224, 0.166098, 0.0245751, 0.0466923, 0.0628962,
        0.059131, 0.0208373, 0.0645815, 0.0764473, 0.0621851]
      - [0.0746806, 0.12839, 0.0287241, 0.0440369, 0.0554761, 0.0882793, 0.0365353, 0.0581968, 0.0706829, 0.0450911, 0.0383671,
        0.0320682, 0.208711, 0.0551535, 0.0960196, 0.0513256]
      - [0.0581505, 0.0444699, 0.0194134, 0.0694844, 0.0289587, 0.052707, 0.0385089, 0.0702728, 0.031853, 0.0320505, 0.0399209,
        0.0611475, 0.0449938, 0.0830243, 0.0417853, 0.038705]
      - [0.0314516, 0.193101, 0.0232859, 0.0344375, 0.0840218, 0.0681361, 0.108068, 0.0306319, 0.0265279, 0.0525854, 0.0311457,
        0.0368405, 0.0632118, 0.081699, 0.0838725, 0.0682038]
      qprobe_topk-s144:
      - [0.0678549, 0.0795764, 0.16553, 0.0441806, 0.0814419, 0.0508562, 0.0404502, 0.0869036, 0.082514, 0.104042, 0.034491,
        0.179345, 0.0716387, 0.0237236, 0.103829, 0.0705595]
      - [0.0581277, 0.0429507, 0.0578146, 0.0958861, 0.0492632, 0.0760127, 0.0647554, 0.15973, 0.0631061, 0.0717881, 0.0923819,
        0.0771362, 0.166366, 0.0386504, 0.161092, 0.09079]
      - [0.0520027, 0.0617831, 0.0845136, 0.0675695, 0.125709, 0.0745178, 0.111649, 0.0603105, 0.103214, 0.0855882, 0.0791306,
        0.0628248, 0.116948, 0.125492, 0.0330207, 0.0830505]
      - [0.0924273, 0.0540809, 0.071879, 0.158974, 0.0776991, 0.0659995, 0.0780337, 0.0694149, 0.0285649, 0.137781, 0.0773705,
        0.211755, 0.202836, 0.089227, 0.120964, 0.0297199]
      - [0.117696, 0.178981, 0.164718, 0.21859, 0.127554, 0.125174, 0.095644, 0.164905, 0.0735433, 0.13825, 0.0779324, 0.125392,
        0.133947, 0.075184, 0.139186, 0.180042]
      - [0.0535041, 0.140176, 0.119894, 0.0761842, 0.0366396, 0.125026, 0.0601712, 0.0871721, 0.0531662, 0.174689, 0.122979,
        0.0845505, 0.0430395, 0.131658, 0.068009, 0.0712303]
      - [0.0746341, 0.0795673, 0.0685657, 0.081064, 0.0510519, 0.0688023, 0.0655883, 0.0607868, 0.233593, 0.0425613, 0.101785,
        0.115135, 0.0733688, 0.0346294, 0.0955072, 0.0426083]
      - [0.0545435, 0.0747049, 0.115011, 0.393185, 0.0794724, 0.0565253, 0.0717719, 0.0531822, 0.210856, 0.288011, 0.11902,
        0.271874, 0.192731, 0.0650296, 0.0704258, 0.177367]
      - [0.319963, 0.121798, 0.135781, 0.103927, 0.131396, 0.0739136, 0.0754909, 0.128364, 0.0686867, 0.0224839, 0.0689486,
        0.0935272, 0.137402, 0.115719, 0.0661504, 0.0544374]
      - [0.0252379, 0.262313, 0.0646536, 0.0915828, 0.101729, 0.0922567, 0.124927, 0.158499, 0.0637729, 0.071726, 0.134884,
        0.0868975, 0.0644598, 0.0497214, 0.0729609, 0.153217]
      - [0.0631829, 0.118473, 0.0568044, 0.0677825, 0.103511, 0.0901718, 0.0518662, 0.233588, 0.0852869, 0.187397, 0.139407,
        0.0751409, 0.165574, 0.0894439, 0.0843608, 0.119862]
      - [0.121456, 0.202569, 0.0743044, 0.102072, 0.0631478, 0.12306, 0.186084, 0.143627, 0.103655, 0.0452218, 0.0817941,
        0.0918638, 0.124293, 0.1072, 0.176979, 0.19345]
      - [0.126396, 0.104137, 0.126706, 0.198733, 0.0966281, 0.114844, 0.0774774, 0.0266461, 0.127237, 0.100818, 0.172385,
        0.0524244, 0.0424773, 0.127304, 0.169722, 0.182223]
      - [0.132836, 0.295017, 0.150168, 0.0410871, 0.0729509, 0.0377486, 0.0800789, 0.0330956, 0.0303471, 0.204331, 0.0718949,
        0.146554, 0.0971054, 0.0502926, 0.0930451, 0.0906663]
      - [0.189873, 0.190715, 0.071137, 0.186526, 0.0983979, 0.101885, 0.156589, 0.111743, 0.0747968, 0.164018, 0.108033, 0.0811502,
        0.053775, 0.0913638, 0.0924891, 0.0767948]
      - [0.0583754, 0.0869411, 0.219635, 0.264295, 0.0776288, 0.0550296, 0.0553513, 0.197473, 0.0706513, 0.0550847, 0.0465293,
        0.208412, 0.0898119, 0.212753, 0.209171, 0.138586]
      - [0.0381913, 0.0532124, 0.103017, 0.0579935, 0.0752997, 0.200745, 0.183127, 0.0534852, 0.0781029, 0.0836073, 0.105969,
        0.114005, 0.347023, 0.0570061, 0.138182, 0.0822061]
      - [0.0935134, 0.0308604, 0.065824, 0.0380007, 0.188962, 0.096436, 0.145575, 0.0346, 0.0432932, 0.101649, 0.0581077,
        0.0552555, 0.0892494, 0.176841, 0.0826521, 0.0600613]
      - [0.276812, 0.217187, 0.104438, 0.0270746, 0.120222, 0.0775998, 0.0562575, 0.0403531, 0.0302548, 0.076908, 0.0528166,
        0.0370651, 0.137322, 0.177436, 0.117957, 0.0879514]
      - [0.124444, 0.125454, 0.102507, 0.244427, 0.175899, 0.0402416, 0.134998, 0.203344, 0.0858366, 0.179349, 0.0578169,
        0.0466421, 0.135831, 0.110998, 0.220357, 0.130398]
      - [0.039987, 0.432425, 0.192708, 0.152739, 0.124508, 0.202714, 0.0914102, 0.292117, 0.0434827, 0.0814123, 0.106023,
        0.103711, 0.0287129, 0.107622, 0.13719, 0.0983881]
      - [0.135064, 0.223572, 0.0420875, 0.078655, 0.0952888, 0.151341, 0.0522782, 0.106457, 0.121251, 0.0767147, 0.0594578,
        0.05125, 0.348226, 0.0984608, 0.162019, 0.0890355]
      - [0.106833, 0.0666503, 0.0252441, 0.122102, 0.0476664, 0.0906147, 0.0670639, 0.115696, 0.0533541, 0.0477893, 0.067023,
        0.108431, 0.0834781, 0.134017, 0.0727652, 0.0584445]
      - [0.0524714, 0.312474, 0.0408148, 0.0561809, 0.147041, 0.122681, 0.188786, 0.0438183, 0.0443257, 0.0867736, 0.0517746,
        0.0631045, 0.110965, 0.140692, 0.152985, 0.111152]
      qprobe_topk-s288:
      - [0.10271, 0.116052, 0.245171, 0.0612892, 0.130022, 0.0757387, 0.0540332, 0.119699, 0.122964, 0.155614, 0.0497757,
        0.26415, 0.104588, 0.0320854, 0.161913, 0.107842]
      - [0.0898387, 0.0629043, 0.0903374, 0.152178, 0.0648813, 0.120153, 0.0925108, 0.235661, 0.091749, 0.111312, 0.144224,
        0.118951, 0.252779, 0.0537692, 0.241438, 0.133316]
      - [0.0766066, 0.0996056, 0.128175, 0.102138, 0.189874, 0.116233, 0.174435, 0.087624, 0.158835, 0.13109, 0.12231, 0.0957302,
        0.171699, 0.196266, 0.0514713, 0.126347]
      - [0.139461, 0.0805942, 0.114895, 0.233778, 0.118807, 0.102111, 0.124027, 0.105061, 0.0428313, 0.21292, 0.118543, 0.339654,
        0.30397, 0.139827, 0.184852, 0.0412709]
      - [0.178809, 0.280624, 0.249146, 0.327197, 0.195232, 0.195376, 0.144026, 0.250195, 0.106173, 0.211124, 0.117649, 0.190884,
        0.210491, 0.114874, 0.219304, 0.275151]
      - [0.0794364, 0.207948, 0.192631, 0.114702, 0.0548496, 0.199211, 0.0929088, 0.13322, 0.0812459, 0.261894, 0.184739,
        0.124388, 0.0607239, 0.204173, 0.107624, 0.115094]
      - [0.106099, 0.118477, 0.10036, 0.123448, 0.0786191, 0.104318, 0.101752, 0.101186, 0.35011, 0.0624974, 0.153692, 0.182772,
        0.108389, 0.0480394, 0.145195, 0.0622797]
      - [0.0851304, 0.117518, 0.16373, 0.599531, 0.120599, 0.0781171, 0.112618, 0.0797417, 0.324196, 0.427999, 0.177143, 0.414899,
        0.308163, 0.0860862, 0.104687, 0.28089]
      - [0.484734, 0.182479, 0.208302, 0.163936, 0.204368, 0.11647, 0.113595, 0.198971, 0.106603, 0.0345868, 0.109226, 0.13941,
        0.209096, 0.1813, 0.0965556, 0.0844339]
      - [0.0346788, 0.391633, 0.0993289, 0.130629, 0.157055, 0.138836, 0.201063, 0.252378, 0.10145, 0.111839, 0.200746, 0.134306,
        0.0974536, 0.0743575, 0.108091, 0.228408]
      - [0.0982753, 0.18148, 0.0856058, 0.106319, 0.160101, 0.139441, 0.0814135, 0.373975, 0.126802, 0.281869, 0.214916, 0.112911,
        0.256234, 0.137815, 0.131496, 0.186203]
      - [0.190729, 0.297888, 0.110839, 0.165798, 0.0967149, 0.200311, 0.286889, 0.206568, 0.157104, 0.0669349, 0.123147, 0.142531,
        0.182808, 0.168892, 0.264451, 0.272151]
      - [0.201725, 0.166233, 0.196398, 0.299989, 0.141127, 0.176489, 0.114427, 0.0358051, 0.190978, 0.15306, 0.265504, 0.0791721,
        0.064755, 0.197785, 0.25306, 0.269015]
      - [0.200075, 0.435504, 0.222695, 0.0671479, 0.105625, 0.0541578, 0.128749, 0.0455902, 0.0389683, 0.299709, 0.112489,
        0.211533, 0.152805, 0.0722606, 0.150593, 0.137212]
      - [0.279713, 0.282945, 0.104812, 0.299113, 0.156262, 0.159326, 0.244992, 0.17667, 0.11141, 0.246174, 0.167168, 0.131045,
        0.0834484, 0.137625, 0.137635, 0.116798]
      - [0.0882635, 0.127646, 0.317953, 0.386764, 0.118287, 0.0824545, 0.0850138, 0.307503, 0.107796, 0.0880171, 0.0672768,
        0.324442, 0.14168, 0.303581, 0.30745, 0.208835]
      - [0.0556696, 0.0801503, 0.156217, 0.0877622, 0.117524, 0.303671, 0.292487, 0.0807075, 0.122931, 0.12881, 0.163468,
        0.175534, 0.514505, 0.0857034, 0.225219, 0.125647]
      - [0.147741, 0.0474656, 0.102317, 0.056329, 0.290551, 0.150725, 0.215367, 0.0495964, 0.0714572, 0.163529, 0.0979932,
        0.0860375, 0.137565, 0.265148, 0.123316, 0.0909111]
      - [0.424172, 0.324192, 0.15299, 0.0391849, 0.194478, 0.121478, 0.0898755, 0.0584083, 0.0460442, 0.105023, 0.0817559,
        0.0501911, 0.215633, 0.275177, 0.176946, 0.131411]
      - [0.188304, 0.193841, 0.152322, 0.372783, 0.279078, 0.0586616, 0.211786, 0.304087, 0.139694, 0.285351, 0.0954516, 0.0711729,
        0.213984, 0.171205, 0.325459, 0.201395]
      - [0.0631652, 0.641423, 0.291026, 0.238204, 0.20128, 0.315364, 0.136214, 0.454929, 0.0708577, 0.132958, 0.159921, 0.161242,
        0.0401145, 0.161069, 0.21815, 0.149598]
      - [0.215118, 0.344466, 0.0613944, 0.129174, 0.150712, 0.231347, 0.0761388, 0.172983, 0.18315, 0.11828, 0.0861274, 0.0757585,
        0.503719, 0.157629, 0.244786, 0.138537]
      - [0.169193, 0.0978765, 0.0328238, 0.188167, 0.0732864, 0.144035, 0.105914, 0.169395, 0.084039, 0.0694351, 0.106389,
        0.171207, 0.142775, 0.191964, 0.11673, 0.0847804]
      - [0.0846701, 0.444889, 0.0650307, 0.0864887, 0.230747, 0.19627, 0.285728, 0.0620818, 0.0684922, 0.131856, 0.080812,
        0.0996382, 0.173984, 0.21725, 0.248894, 0.169052]
      anchor_frame:
      - [0.216465, 0.231146, 0.490319, 0.11374, 0.30841, 0.17993, 0.12299, 0.23028, 0.25863, 0.324467, 0.114843, 0.504032,
        0.223131, 0.0764571, 0.347489, 0.234998]
      - [0.20168, 0.149285, 0.225658, 0.379034, 0.133034, 0.307351, 0.199082, 0.477601, 0.219148, 0.267858, 0.308333, 0.261209,
        0.509121, 0.118404, 0.479829, 0.256737]
      - [0.165083, 0.244434, 0.272658, 0.252737, 0.390363, 0.251847, 0.409335, 0.19055, 0.354309, 0.270959, 0.279234, 0.226805,
        0.347753, 0.459416, 0.128779, 0.312371]
      - [0.304193, 0.174021, 0.293047, 0.432323, 0.247035, 0.235688, 0.285867, 0.229164, 0.0987903, 0.494269, 0.282298, 0.812302,
        0.613755, 0.315968, 0.404929, 0.0968574]
      - [0.365336, 0.635388, 0.522992, 0.674336, 0.401614, 0.420139, 0.323098, 0.519246, 0.225762, 0.460386, 0.2731, 0.408974,
        0.465886, 0.265149, 0.516154, 0.583532]
      - [0.184338, 0.436811, 0.430104, 0.262789, 0.170135, 0.453288, 0.207093, 0.291394, 0.185517, 0.524302, 0.375278, 0.266786,
        0.121058, 0.423304, 0.254234, 0.2902]
      - [0.213895, 0.257304, 0.219578, 0.274163, 0.191958, 0.230921, 0.234497, 0.275968, 0.687756, 0.131941, 0.321378, 0.431907,
        0.247173, 0.112831, 0.290783, 0.140253]
      - [0.19566, 0.288183, 0.320893, 1.24198, 0.26644, 0.165246, 0.267769, 0.195712, 0.695938, 0.795404, 0.344737, 0.860137,
        0.738383, 0.175879, 0.234594, 0.650958]
      - [0.966688, 0.362642, 0.420628, 0.386492, 0.465657, 0.271246, 0.249335, 0.466318, 0.241627, 0.0991526, 0.278264, 0.289953,
        0.411141, 0.441676, 0.206807, 0.196994]
      - [0.0951058, 0.793954, 0.226954, 0.258971, 0.347053, 0.29811, 0.482322, 0.550228, 0.268396, 0.256938, 0.433483, 0.294495,
        0.23524, 0.168892, 0.237098, 0.485084]
      - [0.250935, 0.386002, 0.206926, 0.306206, 0.355063, 0.303662, 0.214747, 0.820396, 0.248766, 0.577075, 0.487176, 0.256823,
        0.567985, 0.299855, 0.303485, 0.415017]
      - [0.432621, 0.568511, 0.253658, 0.411664, 0.22446, 0.505216, 0.604526, 0.3971, 0.360339, 0.155572, 0.270304, 0.297049,
        0.34513, 0.416704, 0.501254, 0.484535]
      - [0.471162, 0.386394, 0.421452, 0.617284, 0.293632, 0.379683, 0.287981, 0.0744292, 0.400187, 0.322993, 0.560886, 0.176661,
        0.150817, 0.424065, 0.498978, 0.514026]
      - [0.402052, 0.813741, 0.456597, 0.190806, 0.237643, 0.124896, 0.329892, 0.104567, 0.0751379, 0.606623, 0.257202, 0.400242,
        0.372071, 0.147521, 0.366213, 0.291277]
      - [0.543011, 0.548548, 0.213993, 0.6926, 0.345399, 0.358457, 0.553373, 0.422326, 0.237963, 0.500479, 0.389175, 0.299364,
        0.195965, 0.309669, 0.291557, 0.254945]
      - [0.207672, 0.255053, 0.570377, 0.706193, 0.25839, 0.194325, 0.193959, 0.676868, 0.242782, 0.237982, 0.14906, 0.752737,
        0.349181, 0.554485, 0.583465, 0.412597]
      - [0.125466, 0.177934, 0.342142, 0.192183, 0.275593, 0.620314, 0.683332, 0.186628, 0.309563, 0.287345, 0.401212, 0.380369,
        0.985959, 0.175608, 0.562093, 0.291742]
      - [0.37838, 0.121791, 0.257377, 0.133276, 0.606016, 0.3468, 0.455114, 0.124728, 0.197582, 0.401542, 0.289666, 0.189058,
        0.315184, 0.545811, 0.268898, 0.20918]
      - [0.873044, 0.613132, 0.297097, 0.0899377, 0.449281, 0.288438, 0.232357, 0.121364, 0.121699, 0.218687, 0.179269, 0.11356,
        0.490446, 0.599033, 0.393684, 0.289877]
      - [0.394027, 0.423308, 0.308515, 0.746246, 0.649612, 0.130122, 0.482227, 0.636426, 0.330626, 0.666827, 0.241058, 0.15889,
        0.446496, 0.376412, 0.60177, 0.441415]
      - [0.159472, 1.20825, 0.594627, 0.529353, 0.479424, 0.683431, 0.300481, 1.04061, 0.19835, 0.344671, 0.324962, 0.354868,
        0.0947651, 0.335293, 0.485805, 0.362764]
      - [0.507756, 0.71348, 0.142119, 0.326433, 0.36009, 0.489315, 0.187153, 0.427564, 0.363541, 0.282816, 0.179275, 0.160558,
        0.925762, 0.375759, 0.526058, 0.292938]
      - [0.366887, 0.205906, 0.0680007, 0.406676, 0.161129, 0.347232, 0.243689, 0.327896, 0.204345, 0.173563, 0.274122, 0.401722,
        0.382868, 0.369171, 0.288823, 0.179295]
      - [0.236208, 0.77752, 0.165746, 0.189151, 0.495699, 0.467048, 0.576568, 0.133328, 0.146181, 0.281216, 0.179188, 0.24893,
        0.400309, 0.476832, 0.622783, 0.365296]
      own_frame:
      - [0.00463582, 0.00587168, 0.00598885, 0.00513972, 0.00464356, 0.00718188, 0.00705821, 0.00642208, 0.00487539, 0.00607602,
        0.00570318, 0.00650454, 0.00778046, 0.00675169, 0.00423614, 0.00441406]
      - [0.00499922, 0.00777107, 0.00596181, 0.00595582, 0.00660241, 0.00666859, 0.00625254, 0.00698943, 0.0064778, 0.00522395,
        0.00549386, 0.0058378, 0.00613429, 0.0050845, 0.00568774, 0.00550498]
      - [0.00469625, 0.00428862, 0.00624947, 0.00725238, 0.00644833, 0.00606715, 0.00520474, 0.00742166, 0.00402095, 0.0067974,
        0.00450417, 0.00633413, 0.00848241, 0.00665155, 0.00452182, 0.00635357]
      - [0.00621352, 0.00619835, 0.00434736, 0.00474065, 0.0050849, 0.00570929, 0.00649938, 0.00603629, 0.00498868, 0.00765851,
        0.00555202, 0.00806277, 0.00643135, 0.00464405, 0.00555849, 0.00564714]
      - [0.00430704, 0.00592821, 0.00761367, 0.0073552, 0.00607239, 0.00626881, 0.00746598, 0.00658282, 0.00709276, 0.00816992,
        0.00736862, 0.00497125, 0.00692501, 0.00549524, 0.00873782, 0.00505638]
      - [0.00461888, 0.00859746, 0.00550686, 0.00446146, 0.0074046, 0.00561429, 0.00477096, 0.00629013, 0.00428815, 0.00669375,
        0.00778212, 0.00628244, 0.00467911, 0.00703466, 0.00600018, 0.00660991]
      - [0.00615221, 0.00516903, 0.00614756, 0.00516996, 0.00575556, 0.00641464, 0.00624297, 0.00492901, 0.00522626, 0.00479712,
        0.00547103, 0.00578438, 0.00535417, 0.00625355, 0.00600792, 0.0056042]
      - [0.00593449, 0.00582916, 0.00619241, 0.00579551, 0.00587284, 0.00860321, 0.00570686, 0.00488819, 0.00473997, 0.00579816,
        0.00465556, 0.00665185, 0.00827055, 0.00859761, 0.00564652, 0.0055868]
      - [0.00641582, 0.00581023, 0.00522574, 0.0047737, 0.00552352, 0.00652999, 0.00759522, 0.00550556, 0.0071322, 0.00479173,
        0.00569382, 0.00483627, 0.00510532, 0.0086755, 0.00595455, 0.0043429]
      - [0.00561921, 0.00528099, 0.00669176, 0.00489451, 0.00611961, 0.00461468, 0.0048474, 0.00541174, 0.00416322, 0.00504184,
        0.00431365, 0.00511997, 0.00568862, 0.006687, 0.00565956, 0.00948459]
      - [0.00639976, 0.00562415, 0.00730141, 0.00722219, 0.00756631, 0.00526593, 0.0051819, 0.00600243, 0.00446162, 0.00670771,
        0.00569313, 0.00528858, 0.00582068, 0.00594822, 0.00697878, 0.00550983]
      - [0.00622374, 0.00461735, 0.00594169, 0.0065768, 0.00647091, 0.00787285, 0.00612758, 0.00578521, 0.00569084, 0.00536041,
        0.00630944, 0.00507525, 0.00579519, 0.00839698, 0.00702489, 0.00651823]
      - [0.00494044, 0.00513746, 0.00499313, 0.00691756, 0.00820348, 0.00697178, 0.00778916, 0.00429446, 0.0066266, 0.00526659,
        0.00583357, 0.00535306, 0.00460204, 0.00574787, 0.00515488, 0.0051113]
      - [0.00401201, 0.00548413, 0.00669624, 0.00535076, 0.00694622, 0.0056252, 0.00570175, 0.0047036, 0.00658125, 0.00756275,
        0.00467199, 0.00714567, 0.00508047, 0.00517814, 0.0067008, 0.00507471]
      - [0.00459101, 0.00529541, 0.00455388, 0.00572638, 0.00589647, 0.00555705, 0.00652059, 0.00656709, 0.00555006, 0.00440608,
        0.00644423, 0.00371785, 0.00496851, 0.00700195, 0.00498012, 0.00623312]
      - [0.00613681, 0.00455935, 0.00635421, 0.00495322, 0.00591392, 0.00422654, 0.00420528, 0.00579812, 0.00478357, 0.00517782,
        0.00540317, 0.00966542, 0.00512878, 0.00699034, 0.00555555, 0.00541371]
      - [0.00571088, 0.0037013, 0.00633004, 0.00498263, 0.004735, 0.00662815, 0.00653574, 0.00567577, 0.0046794, 0.00614471,
        0.00610121, 0.00586833, 0.00744426, 0.00413102, 0.00487651, 0.00655069]
      - [0.00477361, 0.00412597, 0.00397819, 0.00725922, 0.00613741, 0.00684473, 0.00752376, 0.00612909, 0.0047575, 0.00579855,
        0.00664387, 0.00528332, 0.00697232, 0.0057706, 0.00592155, 0.00503533]
      - [0.00435664, 0.00519525, 0.0061101, 0.00500034, 0.00352596, 0.0063135, 0.00578693, 0.00442393, 0.00427946, 0.00813831,
        0.00474454, 0.00664345, 0.00577487, 0.00684775, 0.00846745, 0.00410176]
      - [0.00605564, 0.00438846, 0.00476227, 0.00710667, 0.00697365, 0.00444101, 0.00636313, 0.009008, 0.00440868, 0.00563334,
        0.00444671, 0.00473691, 0.00487912, 0.00632885, 0.0057492, 0.00610125]
      - [0.00527962, 0.00564392, 0.00605163, 0.00437448, 0.00414234, 0.00526593, 0.00775555, 0.00975443, 0.00497732, 0.0058695,
        0.0046914, 0.00695434, 0.00491731, 0.00459971, 0.00562138, 0.00777278]
      - [0.0045779, 0.00610203, 0.00638856, 0.00474488, 0.00614679, 0.00795282, 0.00655445, 0.006108, 0.00561885, 0.00501519,
        0.00648681, 0.0046132, 0.00450222, 0.00589024, 0.00478388, 0.00429952]
      - [0.00464111, 0.00601379, 0.00542514, 0.00542854, 0.00662507, 0.00621747, 0.00509588, 0.00613558, 0.00549451, 0.00675179,
        0.00599107, 0.00760588, 0.00511928, 0.00707601, 0.00517191, 0.00770354]
      - [0.0069132, 0.00526967, 0.00538413, 0.00516951, 0.00763716, 0.00475312, 0.00486631, 0.0065652, 0.00486861, 0.00561409,
        0.00406801, 0.00689482, 0.00557295, 0.00555108, 0.00670618, 0.00580961]
      broadcast_anchor:
      - [0.00592145, 0.00758721, 0.008257, 0.00631738, 0.00583778, 0.00924748, 0.00927363, 0.0080732, 0.00645465, 0.00776365,
        0.00707684, 0.00844709, 0.00975296, 0.00819808, 0.00536146, 0.00551636]
      - [0.00628896, 0.00983751, 0.00757476, 0.00751505, 0.00879879, 0.00835748, 0.00800063, 0.00919088, 0.00812787, 0.00670906,
        0.00665649, 0.00746387, 0.00789898, 0.00627114, 0.00727848, 0.00692962]
      - [0.00595189, 0.0053585, 0.00801573, 0.00890143, 0.00816406, 0.00741935, 0.00681964, 0.00925651, 0.00528375, 0.00826173,
        0.00570333, 0.00796487, 0.0108406, 0.00861061, 0.00551127, 0.008331]
      - [0.00838759, 0.00767294, 0.00578938, 0.00616886, 0.00625483, 0.00703585, 0.00799766, 0.00764749, 0.00633262, 0.00982716,
        0.00735606, 0.0110745, 0.0082338, 0.00621731, 0.00707774, 0.00719026]
      - [0.00561227, 0.00734778, 0.00948855, 0.00953688, 0.00782626, 0.0078502, 0.00960957, 0.00854707, 0.00905431, 0.0107797,
        0.00928922, 0.00669625, 0.00886121, 0.00733559, 0.011182, 0.00686389]
      - [0.00600122, 0.011239, 0.00686459, 0.00596807, 0.00949571, 0.00723971, 0.00594577, 0.00790371, 0.00537383, 0.00855671,
        0.00958333, 0.00779394, 0.00579115, 0.0085478, 0.00721678, 0.00820933]
      - [0.00788066, 0.00667079, 0.00794129, 0.00648509, 0.00710625, 0.00759798, 0.0077385, 0.00612775, 0.00683274, 0.00597165,
        0.00694552, 0.00754535, 0.00685792, 0.00791357, 0.00746182, 0.00673063]
      - [0.00727733, 0.00727754, 0.00810338, 0.00875329, 0.00758191, 0.0105471, 0.00729533, 0.00619914, 0.0065531, 0.00753361,
        0.0057417, 0.0084977, 0.0106177, 0.0116438, 0.00712813, 0.00753264]
      - [0.00881308, 0.00728406, 0.00641591, 0.00609426, 0.00760509, 0.00791806, 0.00936032, 0.00719101, 0.00876659, 0.00595896,
        0.00735105, 0.00623498, 0.00619065, 0.0113954, 0.00758014, 0.00541574]
      - [0.00738529, 0.00718967, 0.00843617, 0.00622625, 0.00777609, 0.00588411, 0.00628981, 0.00675398, 0.00542737, 0.0064485,
        0.00604272, 0.00645064, 0.00766747, 0.00833922, 0.00699006, 0.0120876]
      - [0.00809907, 0.00713073, 0.00890279, 0.00937072, 0.00922367, 0.00672671, 0.00661482, 0.00787184, 0.00545906, 0.00856632,
        0.00742415, 0.0066068, 0.00780292, 0.00733377, 0.00882374, 0.00707155]
      - [0.00786853, 0.00633546, 0.00798458, 0.00812921, 0.00807054, 0.00978367, 0.00794307, 0.00736547, 0.0077648, 0.00666944,
        0.00788982, 0.00605164, 0.00712119, 0.0103612, 0.00885762, 0.00829398]
      - [0.00649311, 0.00679083, 0.00609478, 0.00908012, 0.0106242, 0.00881644, 0.0103828, 0.00540883, 0.00848809, 0.00670843,
        0.00798731, 0.00654339, 0.00583763, 0.00717499, 0.00680547, 0.00642227]
      - [0.0053819, 0.00746794, 0.00875616, 0.00647573, 0.00916952, 0.00740094, 0.00722964, 0.00592433, 0.00799437, 0.00956496,
        0.00589221, 0.00900509, 0.00673655, 0.00643617, 0.00830633, 0.00644897]
      - [0.00633136, 0.00681902, 0.00576338, 0.00748477, 0.00718808, 0.00698934, 0.00820731, 0.00829785, 0.00679845, 0.0056638,
        0.00820347, 0.00473328, 0.00620796, 0.00888695, 0.00664521, 0.00760999]
      - [0.00747663, 0.00574214, 0.00794466, 0.00682997, 0.00747562, 0.00545508, 0.00531901, 0.00738784, 0.00594633, 0.00700128,
        0.0067059, 0.0126945, 0.00657009, 0.00913118, 0.00712089, 0.00674789]
      - [0.00740831, 0.00487651, 0.00779159, 0.00607379, 0.00613117, 0.00839814, 0.00834363, 0.00721946, 0.00556826, 0.00767407,
        0.00810432, 0.00725477, 0.0102202, 0.00499585, 0.00642312, 0.00808481]
      - [0.00640645, 0.00515957, 0.00519079, 0.00891479, 0.00778215, 0.00849006, 0.0101143, 0.00765005, 0.00605889, 0.00727511,
        0.00825353, 0.00639922, 0.0086189, 0.00779441, 0.00732434, 0.00637613]
      - [0.00609593, 0.0067931, 0.00766558, 0.00638822, 0.00466088, 0.00806815, 0.00747031, 0.00548151, 0.00538333, 0.0101357,
        0.00593508, 0.00835373, 0.00760685, 0.00919538, 0.010735, 0.0051807]
      - [0.00773552, 0.00595507, 0.0060335, 0.00962331, 0.0090319, 0.00537697, 0.00803353, 0.0117143, 0.00548959, 0.00749151,
        0.00553343, 0.00587824, 0.00598171, 0.00782598, 0.00717228, 0.00793565]
      - [0.00654602, 0.00831944, 0.00775824, 0.00578625, 0.00540275, 0.00714704, 0.00993939, 0.0134867, 0.00620947, 0.00756929,
        0.00562442, 0.00860152, 0.00631841, 0.00573164, 0.00709304, 0.0098043]
      - [0.00602511, 0.00799445, 0.00790868, 0.00626845, 0.00816722, 0.00980649, 0.00849233, 0.00803375, 0.0070216, 0.00641251,
        0.00808018, 0.00569677, 0.0071961, 0.00737001, 0.00660011, 0.00533169]
      - [0.00572316, 0.0075609, 0.00686036, 0.00710032, 0.00802567, 0.00795249, 0.00646076, 0.00773133, 0.00660911, 0.00823394,
        0.00773199, 0.00940141, 0.0064677, 0.00892038, 0.00659858, 0.00921669]
      - [0.00887404, 0.00726993, 0.00640109, 0.0062842, 0.00927343, 0.00627952, 0.00637186, 0.00797437, 0.00579663, 0.00705002,
        0.00508465, 0.00872317, 0.00697358, 0.0069969, 0.00866667, 0.0076085]
