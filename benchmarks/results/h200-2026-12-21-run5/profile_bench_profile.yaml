saf3r_profile: 1
model: {adapter: vggt, name: vggt, num_layers: 24, num_heads: 16, head_dim: 64}
kernels:
  stride-s8: {kind: stride, stride: 8, offset: 0, keep_special: true, keep_anchor: true}
  own_frame: {kind: own_frame}
layers:
  0: [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    own_frame, stride-s8, stride-s8, stride-s8, stride-s8]
  1: [stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8,
    stride-s8, stride-s8, own_frame, stride-s8, own_frame]
  2: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, stride-s8]
  3: [stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, own_frame,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  4: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, own_frame,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  5: [own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  6: [own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, stride-s8, own_frame, own_frame]
  7: [own_frame, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, stride-s8]
  8: [stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  9: [stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8,
    own_frame, own_frame, stride-s8, stride-s8, own_frame]
  10: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8,
    stride-s8, own_frame, own_frame, stride-s8, own_frame]
  11: [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8,
    own_frame, stride-s8, own_frame, stride-s8, stride-s8]
  12: [own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  13: [own_frame, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
    stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
  14: [own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, own_frame,
    stride-s8, own_frame, stride-s8, own_frame, own_frame]
  15: [stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
  16: [stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
    stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
  17: [own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, own_frame, own_frame, own_frame]
  18: [own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
  19: [stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, own_frame, own_frame, stride-s8]
  20: [own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8,
    stride-s8, stride-s8, own_frame, stride-s8, own_frame]
  21: [own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, own_frame, stride-s8]
  22: [own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame,
    stride-s8, stride-s8, own_frame, own_frame, own_frame]
  23: [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8,
    stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
provenance: {made_by: saf3r.profile_model, saf3r_version: 0.1.0, created: '2026-12-21T22:51:42+00:00'}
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
  sparsity: 0.909108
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
    flops: {profile: 0.0908919, baseline: 0.136452}
    time: {profile: 0.0911832, baseline: 0.134601, index_builds: 0.0, latency_table: 'nvidia-h200 (/work/main/saf3r_adapters/profiling/latency_tables/latency-nvidia-h200.json;
        64 frames of 28x37, 16 heads x 64, bfloat16)'}
    measured: {unit: seconds of one forward's global attention on random q/k/v at the calibration layout (median of 3), profile: 0.7063,
      baseline: 1.056, ratio: 0.669, device: nvidia-h200, backend: auto}
  candidates:
  - name: stride-s8
    kernel: {kind: stride, stride: 8, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.136452
    time: 0.134601
  - name: stride-s16
    kernel: {kind: stride, stride: 16, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0739515
    time: 0.076296
  - name: stride-s32
    kernel: {kind: stride, stride: 32, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0427015
    time: 0.0457564
  - name: stride-s64
    kernel: {kind: stride, stride: 64, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0270765
    time: 0.0306571
  - name: stride-s128
    kernel: {kind: stride, stride: 128, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.019264
    time: 0.022845
  - name: stride-s256
    kernel: {kind: stride, stride: 256, offset: 0, keep_special: true, keep_anchor: true}
    flops: 0.0153578
    time: 0.0189766
  - name: qprobe_topk-s18
    kernel: {kind: qprobe_topk, topk: null, stride: 18, keep_special: true, keep_anchor: true}
    flops: 0.0670061
    time: 0.094383
  - name: qprobe_topk-s36
    kernel: {kind: qprobe_topk, topk: null, stride: 36, keep_special: true, keep_anchor: true}
    flops: 0.0392302
    time: 0.0618694
  - name: qprobe_topk-s72
    kernel: {kind: qprobe_topk, topk: null, stride: 72, keep_special: true, keep_anchor: true}
    flops: 0.0253395
    time: 0.0476834
  - name: qprobe_topk-s144
    kernel: {kind: qprobe_topk, topk: null, stride: 144, keep_special: true, keep_anchor: true}
    flops: 0.0183969
    time: 0.038626
  - name: qprobe_topk-s288
    kernel: {kind: qprobe_topk, topk: null, stride: 288, keep_special: true, keep_anchor: true}
    flops: 0.0149228
    time: 0.0342706
  - name: anchor_frame
    kernel: {kind: anchor_frame, keep_special: true}
    flops: 0.0114231
    time: 0.014873
  - name: own_frame
    kernel: {kind: own_frame}
    flops: 0.0078125
    time: 0.0120099
  - name: broadcast_anchor
    kernel: {kind: broadcast_anchor}
    flops: 0.00393677
    time: 0.0232751
  over_budget: [qprobe_topk-s9, dino_topk, dino_topk-k16, dino_topk-k64, dino_topk-qk, dino_topk-k16-qk, dino_topk-k64-qk]
  unpriced: []
  choice:
    reason:
    - [clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, tie, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, tie, clear]
    - [clear, clear, clear, clear, tie, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, tie, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [clear, tie, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, tie, clear, clear, clear, clear, clear]
    - [clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, tie, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear, tie]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, tie, clear, clear, clear, clear, clear, clear, clear, clear]
    - [clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear, clear]
    best:
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      own_frame, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, stride-s8, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, own_frame,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, own_frame,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [own_frame, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, stride-s8, own_frame, own_frame]
    - [own_frame, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8, own_frame, own_frame, own_frame, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, stride-s8]
    - [stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8,
      own_frame, own_frame, stride-s8, stride-s8, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8,
      stride-s8, own_frame, own_frame, stride-s8, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      own_frame, stride-s8, own_frame, stride-s8, stride-s8]
    - [own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
    - [stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, own_frame, own_frame, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
    - [own_frame, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, own_frame, own_frame, own_frame]
    - [own_frame, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, stride-s8, stride-s8, stride-s8]
    - [stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, own_frame, own_frame, stride-s8]
    - [own_frame, stride-s8, own_frame, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8,
      stride-s8, stride-s8, own_frame, stride-s8, stride-s8]
    - [own_frame, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, stride-s8, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, own_frame, stride-s8]
    - [own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame, stride-s8, own_frame, stride-s8, stride-s8, own_frame,
      stride-s8, stride-s8, own_frame, own_frame, own_frame]
    - [stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, stride-s8, own_frame, own_frame, stride-s8, stride-s8,
      stride-s8, own_frame, stride-s8, stride-s8, stride-s8]
    best_nmse:
    - [0.0019756, 0.00274963, 0.000984001, 0.000896959, 0.00553669, 0.00145571, 0.00137848, 0.000736081, 0.00309323, 0.000946931,
      0.00283501, 0.00376019, 0.00139278, 0.00205789, 0.000923318, 0.000819305]
    - [0.00117321, 0.00715664, 0.000878314, 0.00620596, 0.0049122, 0.00262461, 0.00467811, 0.00419655, 0.00492459, 0.000980686,
      0.000740835, 0.00185994, 0.00326412, 0.00404546, 0.00317608, 0.00487133]
    - [0.00136502, 0.00195508, 0.00337409, 0.0015177, 0.003764, 0.00545797, 0.00547544, 0.00513128, 0.00207807, 0.00468007,
      0.00167166, 0.00479918, 0.00597689, 0.00244162, 0.0048046, 0.0017997]
    - [0.00252837, 0.0049673, 0.00311944, 0.005074, 0.00591508, 0.000940109, 0.00352395, 0.00587256, 0.00485935, 0.00636686,
      0.00560566, 0.00206783, 0.00462858, 0.00414143, 0.00436814, 0.00351448]
    - [0.000321508, 0.00393574, 0.000756015, 0.00373805, 0.000851143, 0.00166551, 0.00390074, 0.0057465, 0.00247282, 0.00421077,
      0.0047366, 0.00278042, 0.00172623, 0.00278873, 0.00221636, 0.00497615]
    - [0.00537036, 0.00307725, 0.00465484, 0.00195782, 0.00394154, 0.0043459, 0.0048088, 0.00249689, 0.00276593, 0.00140344,
      0.00247449, 0.000674696, 0.00169801, 0.00221785, 0.000556255, 0.00170276]
    - [0.00344668, 0.000673561, 0.00269205, 0.00458421, 0.00219659, 0.0062993, 0.00365158, 0.0017024, 0.00120024, 0.0013502,
      0.00451657, 0.00242059, 0.00300707, 0.00256688, 0.00421889, 0.00771348]
    - [0.00510955, 0.0048488, 0.00100011, 0.00485659, 0.00527064, 0.00532649, 0.00136044, 0.00586016, 0.00407161, 0.00404123,
      0.00359858, 0.00239288, 0.00569863, 0.00364043, 0.00592307, 0.00209103]
    - [0.00309796, 0.00449694, 0.00453281, 0.0029761, 0.00702547, 0.00171372, 0.00756471, 0.00507372, 0.0021987, 0.00428524,
      0.00084519, 0.000645672, 0.00396522, 0.004605, 0.000404035, 0.00228319]
    - [0.000899688, 0.00357194, 0.000586044, 0.00418163, 0.00483756, 0.00358055, 0.0038033, 0.00478373, 0.00385506, 0.00449468,
      0.002293, 0.00615526, 0.00446251, 0.00209238, 0.00176205, 0.00575535]
    - [0.00191881, 0.00230121, 0.00382073, 0.00250149, 0.00109913, 0.0037713, 0.00305208, 0.00431224, 0.00302834, 0.00449716,
      0.00501768, 0.00368328, 0.00406783, 0.00483302, 0.00403122, 0.0061923]
    - [0.0006203, 0.00573829, 0.00425469, 0.00174542, 0.00459451, 0.00153697, 0.00681323, 0.00191267, 0.00293398, 0.00561353,
      0.0015441, 0.00537646, 0.0028764, 0.00461779, 0.00219858, 0.00238234]
    - [0.00390769, 0.00190757, 0.00285478, 0.00592647, 0.000469855, 0.00310543, 0.00441296, 0.0065835, 0.00294516, 0.00286417,
      0.00576269, 0.00411641, 0.00324637, 0.00194499, 0.00192366, 0.00220642]
    - [0.00503918, 0.00175616, 0.00516453, 0.00100426, 0.00149351, 0.0026001, 0.000996567, 0.000888121, 0.00524559, 0.00124175,
      0.00239922, 0.00317186, 0.00269635, 0.00545897, 0.00297338, 0.00257569]
    - [0.00369773, 0.00569977, 0.00459275, 0.00268469, 0.00166056, 0.00123487, 0.00691934, 0.0034341, 0.00493579, 0.00219902,
      0.00472593, 0.00212956, 0.00496854, 0.00147706, 0.00295891, 0.00442687]
    - [0.00313808, 0.00483243, 0.000998461, 0.00387447, 0.00482101, 0.00375735, 0.00463755, 0.00192105, 0.00550949, 0.0036819,
      0.00108102, 0.00412847, 0.00717324, 0.00223667, 0.000672689, 0.00100142]
    - [0.00259728, 0.0032815, 0.00482962, 0.000953775, 0.00267243, 0.00113949, 0.00255736, 0.00319676, 0.00166582, 0.00318843,
      0.00180065, 0.00181648, 0.00347366, 0.00550759, 0.00298893, 0.00131747]
    - [0.00531605, 0.00237021, 0.000751894, 0.00399936, 0.00463715, 0.0047604, 0.00247592, 0.00415977, 0.00401123, 0.00305249,
      0.00535366, 0.00332782, 0.00255838, 0.00365965, 0.00453647, 0.00564975]
    - [0.00578034, 0.00130521, 0.00242227, 0.00424629, 0.00402819, 0.00280809, 0.00578537, 0.00481316, 0.0025322, 0.00240236,
      0.00333084, 0.00312112, 0.00307821, 0.00115845, 0.0030901, 0.00121551]
    - [0.0012765, 0.00244282, 0.00451591, 0.00524996, 0.00244815, 0.000693032, 0.00145995, 0.00476992, 0.00263645, 0.00460625,
      0.00405112, 0.00323395, 0.00290834, 0.00564563, 0.00493996, 0.00145315]
    - [0.0045027, 0.00230177, 0.00464408, 0.00437511, 0.00435862, 0.000639877, 0.00398291, 0.00142164, 0.00472575, 0.0017286,
      0.00210879, 0.00296091, 0.0019786, 0.00386428, 0.00237904, 0.00389552]
    - [0.00578582, 0.00115946, 0.00204904, 0.00156825, 0.00298552, 0.00123332, 0.00226537, 0.00448627, 0.00137368, 0.00120124,
      0.00166056, 0.00201055, 0.0053569, 0.00173325, 0.00720487, 0.00346096]
    - [0.00413582, 0.00318371, 0.00424197, 0.00228671, 0.0011621, 0.00561303, 0.0022141, 0.00480896, 0.00108127, 0.00380377,
      0.00365286, 0.00190062, 0.00217542, 0.00444948, 0.00462819, 0.00463806]
    - [0.00246929, 0.00296147, 0.00157633, 0.00103255, 0.00248452, 0.00251915, 0.00145761, 0.00586525, 0.00451485, 0.00581152,
      0.00187573, 0.00194108, 0.00609678, 0.000829906, 0.00343251, 0.00277273]
    cost:
    - [0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099,
      0.134601, 0.134601, 0.134601, 0.134601]
    - [0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.0120099, 0.134601, 0.134601,
      0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099]
    - [0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601,
      0.0120099, 0.134601, 0.0120099, 0.134601]
    - [0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099,
      0.134601, 0.0120099, 0.134601, 0.134601, 0.134601]
    - [0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601,
      0.134601, 0.134601, 0.134601, 0.134601]
    - [0.0120099, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601,
      0.134601, 0.134601, 0.134601, 0.134601, 0.134601]
    - [0.0120099, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601,
      0.134601, 0.134601, 0.0120099, 0.0120099]
    - [0.0120099, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.0120099, 0.134601,
      0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601]
    - [0.134601, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.134601,
      0.134601, 0.134601, 0.134601, 0.134601, 0.134601]
    - [0.134601, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.0120099,
      0.0120099, 0.134601, 0.134601, 0.0120099]
    - [0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601,
      0.0120099, 0.0120099, 0.134601, 0.0120099]
    - [0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099,
      0.134601, 0.0120099, 0.134601, 0.134601]
    - [0.0120099, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.0120099,
      0.134601, 0.134601, 0.134601, 0.134601, 0.134601]
    - [0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601,
      0.134601, 0.0120099, 0.134601, 0.134601]
    - [0.0120099, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.0120099,
      0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099]
    - [0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.0120099, 0.134601,
      0.134601, 0.0120099, 0.134601, 0.134601, 0.134601]
    - [0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601,
      0.134601, 0.0120099, 0.134601, 0.134601]
    - [0.0120099, 0.134601, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099,
      0.134601, 0.134601, 0.0120099, 0.0120099, 0.0120099]
    - [0.0120099, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.0120099,
      0.134601, 0.134601, 0.134601, 0.134601, 0.134601]
    - [0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601,
      0.0120099, 0.0120099, 0.0120099, 0.134601]
    - [0.0120099, 0.134601, 0.0120099, 0.0120099, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601,
      0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099]
    - [0.0120099, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.134601, 0.134601, 0.134601, 0.134601,
      0.0120099, 0.134601, 0.0120099, 0.134601]
    - [0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099, 0.134601, 0.0120099, 0.134601, 0.134601, 0.0120099,
      0.134601, 0.134601, 0.0120099, 0.0120099, 0.0120099]
    - [0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.134601, 0.0120099, 0.0120099, 0.134601, 0.134601, 0.134601,
      0.0120099, 0.134601, 0.134601, 0.134601]
  candidate_seconds: {stride-s8: 12.448, stride-s16: 6.882, stride-s32: 4.43, stride-s64: 3.194, stride-s128: 2.682, stride-s256: 2.202,
    qprobe_topk-s18: 7.598, qprobe_topk-s36: 5.331, qprobe_topk-s72: 4.351, qprobe_topk-s144: 3.834, qprobe_topk-s288: 3.503,
    anchor_frame: 2.12, own_frame: 1.862, broadcast_anchor: 1.992}
  dense_attention_s: 65.557
  timing:
    first_layer_s: 3.136
    scoring_s: 62.962
    total_s: 153.584
    scene_s: [17.819, 14.962, 15.049, 15.08, 15.058, 15.094, 15.09, 15.135, 15.225, 15.066]
    scene_scoring_s: [8.85, 5.973, 6.042, 6.096, 6.067, 6.01, 5.999, 6.001, 6.045, 5.878]
    estimate: {dense_layers: 1.65612, dense_layer_s: 0.304443, layer_scene_s: 0.504195}
    peak_cuda_memory_gib: 44.741
    cuda_device: NVIDIA H200
  nmse:
    chosen:
    - [0.0019756, 0.00274963, 0.000984001, 0.000896959, 0.00595265, 0.00145571, 0.00137848, 0.000736081, 0.00309323, 0.000946931,
      0.00283501, 0.00376019, 0.00139278, 0.00205789, 0.000923318, 0.000819305]
    - [0.00117321, 0.00715664, 0.000878314, 0.00630406, 0.0049122, 0.00262461, 0.00467811, 0.00419655, 0.00492459, 0.000980686,
      0.000740835, 0.00185994, 0.00326412, 0.00404546, 0.00317608, 0.00487133]
    - [0.00136502, 0.00195508, 0.00337409, 0.0015177, 0.003764, 0.00545797, 0.00547544, 0.00513128, 0.00207807, 0.00494239,
      0.00167166, 0.00479918, 0.00597689, 0.00244162, 0.00507816, 0.0017997]
    - [0.00252837, 0.0049673, 0.00311944, 0.005074, 0.00591508, 0.000940109, 0.00352395, 0.00587256, 0.00485935, 0.00636686,
      0.00560566, 0.00206783, 0.00462858, 0.00414143, 0.00436814, 0.00351448]
    - [0.000321508, 0.00393574, 0.000756015, 0.00373805, 0.000851143, 0.00166551, 0.00390074, 0.0057465, 0.00247282, 0.00421077,
      0.0047366, 0.00278042, 0.00172623, 0.00278873, 0.00221636, 0.00497615]
    - [0.00537036, 0.00307725, 0.00465484, 0.00195782, 0.00394154, 0.0043459, 0.0048088, 0.00249689, 0.00276593, 0.00140344,
      0.00247449, 0.000674696, 0.00169801, 0.00221785, 0.000556255, 0.00170276]
    - [0.00344668, 0.000673561, 0.00269205, 0.00458421, 0.00219659, 0.0062993, 0.00365158, 0.0017024, 0.00120024, 0.0013502,
      0.00451657, 0.00242059, 0.00300707, 0.00256688, 0.00421889, 0.00771348]
    - [0.00510955, 0.0048488, 0.00100011, 0.00485659, 0.00527064, 0.00532649, 0.00136044, 0.00586016, 0.00407161, 0.00404123,
      0.00359858, 0.00239288, 0.00569863, 0.00364043, 0.00592307, 0.00209103]
    - [0.00309796, 0.00449694, 0.00453281, 0.0029761, 0.00702547, 0.00171372, 0.00756471, 0.00507372, 0.0021987, 0.00428524,
      0.00084519, 0.000645672, 0.00396522, 0.004605, 0.000404035, 0.00228319]
    - [0.000899688, 0.00357194, 0.000586044, 0.00418163, 0.00483756, 0.00358055, 0.0038033, 0.00478373, 0.00385506, 0.00449468,
      0.002293, 0.00615526, 0.00446251, 0.00209238, 0.00176205, 0.00575535]
    - [0.00191881, 0.00230121, 0.00382073, 0.00250149, 0.00109913, 0.0037713, 0.00305208, 0.00431224, 0.00302834, 0.00449716,
      0.00501768, 0.00368328, 0.00406783, 0.00483302, 0.00403122, 0.0061923]
    - [0.0006203, 0.00573829, 0.00425469, 0.00174542, 0.00459451, 0.00153697, 0.00681323, 0.00191267, 0.00293398, 0.00599246,
      0.0015441, 0.00537646, 0.0028764, 0.00461779, 0.00219858, 0.00238234]
    - [0.00390769, 0.00190757, 0.00285478, 0.00592647, 0.000469855, 0.00310543, 0.00441296, 0.0065835, 0.00294516, 0.00286417,
      0.00576269, 0.00411641, 0.00324637, 0.00194499, 0.00192366, 0.00220642]
    - [0.00547389, 0.00175616, 0.00516453, 0.00100426, 0.00149351, 0.0026001, 0.000996567, 0.000888121, 0.00524559, 0.00124175,
      0.00239922, 0.00317186, 0.00269635, 0.00545897, 0.00297338, 0.00257569]
    - [0.00397467, 0.00569977, 0.00459275, 0.00268469, 0.00166056, 0.00123487, 0.00691934, 0.0034341, 0.00493579, 0.00219902,
      0.00505451, 0.00212956, 0.00496854, 0.00147706, 0.00295891, 0.00442687]
    - [0.00313808, 0.00485884, 0.000998461, 0.00387447, 0.00482101, 0.00375735, 0.00463755, 0.00192105, 0.00550949, 0.0036819,
      0.00108102, 0.00412847, 0.00717324, 0.00223667, 0.000672689, 0.00100142]
    - [0.00259728, 0.0032815, 0.00482962, 0.000953775, 0.00267243, 0.00113949, 0.00255736, 0.00319676, 0.00166582, 0.00318843,
      0.00180065, 0.00181648, 0.00347366, 0.00550759, 0.00298893, 0.00131747]
    - [0.00531605, 0.00237021, 0.000751894, 0.00399936, 0.00463715, 0.0047604, 0.00247592, 0.00415977, 0.00401123, 0.00305249,
      0.00535366, 0.00332782, 0.00255838, 0.00365965, 0.00453647, 0.00564975]
    - [0.00578034, 0.00130521, 0.00242227, 0.00424629, 0.00402819, 0.00280809, 0.00578537, 0.00481316, 0.0025322, 0.00240236,
      0.00333084, 0.00312112, 0.00307821, 0.00115845, 0.0030901, 0.00121551]
    - [0.0012765, 0.00244282, 0.00451591, 0.00524996, 0.00244815, 0.000693032, 0.00145995, 0.00476992, 0.00263645, 0.00460625,
      0.00405112, 0.00323395, 0.00290834, 0.00564563, 0.00493996, 0.00145315]
    - [0.0045027, 0.00230177, 0.00464408, 0.00437511, 0.00475597, 0.000639877, 0.00398291, 0.00142164, 0.00472575, 0.0017286,
      0.00210879, 0.00296091, 0.0019786, 0.00386428, 0.00237904, 0.00424053]
    - [0.00578582, 0.00115946, 0.00204904, 0.00156825, 0.00298552, 0.00123332, 0.00226537, 0.00448627, 0.00137368, 0.00120124,
      0.00166056, 0.00201055, 0.0053569, 0.00173325, 0.00720487, 0.00346096]
    - [0.00413582, 0.00318371, 0.00424197, 0.00228671, 0.0011621, 0.00561303, 0.0022141, 0.00480896, 0.00108127, 0.00380377,
      0.00365286, 0.00190062, 0.00217542, 0.00444948, 0.00462819, 0.00463806]
    - [0.00246929, 0.00296147, 0.00157633, 0.00103255, 0.00248452, 0.00251915, 0.00145761, 0.00586525, 0.00451485, 0.00581152,
      0.00187573, 0.00194108, 0.00609678, 0.000829906, 0.00343251, 0.00277273]
    baseline:
    - [0.0019756, 0.00274963, 0.000984001, 0.000896959, 0.00553669, 0.00145571, 0.00137848, 0.000736081, 0.00309323, 0.000946931,
      0.00283501, 0.00430147, 0.00139278, 0.00205789, 0.000923318, 0.000819305]
    - [0.00117321, 0.00828831, 0.000878314, 0.00620596, 0.00497343, 0.00262461, 0.0121358, 0.00644221, 0.00620916, 0.000980686,
      0.000740835, 0.00185994, 0.00326412, 0.0114752, 0.00317608, 0.0114741]
    - [0.00136502, 0.00195508, 0.00337409, 0.0015177, 0.003764, 0.00545797, 0.00761168, 0.00622529, 0.00207807, 0.00468007,
      0.00167166, 0.00479918, 0.00674377, 0.00244162, 0.0048046, 0.0017997]
    - [0.00252837, 0.0137929, 0.00311944, 0.00665392, 0.00639502, 0.000940109, 0.00352395, 0.00588977, 0.00485935, 0.0150155,
      0.00883395, 0.00206783, 0.00563637, 0.00414143, 0.00436814, 0.00351448]
    - [0.000321508, 0.00393574, 0.000756015, 0.00373805, 0.000851143, 0.00166551, 0.0105879, 0.0057465, 0.00247282, 0.00430059,
      0.0094069, 0.00278042, 0.00172623, 0.00278873, 0.00221636, 0.00497615]
    - [0.00998984, 0.00307725, 0.0128273, 0.00195782, 0.00400835, 0.00719173, 0.00877128, 0.00249689, 0.00276593, 0.00140344,
      0.00247449, 0.000674696, 0.00169801, 0.00221785, 0.000556255, 0.00170276]
    - [0.00494416, 0.000673561, 0.00269205, 0.00458421, 0.00219659, 0.0254978, 0.00447088, 0.0017024, 0.00120024, 0.0013502,
      0.00470336, 0.00242059, 0.00300707, 0.00256688, 0.00708759, 0.00904325]
    - [0.0183499, 0.00757489, 0.00100011, 0.0182457, 0.00983611, 0.00628772, 0.00136044, 0.0103528, 0.00704894, 0.00408132,
      0.00359858, 0.00239288, 0.00593869, 0.00364043, 0.00802324, 0.00209103]
    - [0.00309796, 0.00623186, 0.00906283, 0.0029761, 0.00800149, 0.00171372, 0.0479261, 0.00970378, 0.0021987, 0.00835295,
      0.00084519, 0.000645672, 0.00396522, 0.004605, 0.000404035, 0.00228319]
    - [0.000899688, 0.00357194, 0.000586044, 0.00553218, 0.0102421, 0.00358055, 0.0038033, 0.00870239, 0.00385506, 0.00719817,
      0.002293, 0.0153429, 0.00993501, 0.00209238, 0.00176205, 0.00838131]
    - [0.00191881, 0.00230121, 0.00382073, 0.00250149, 0.00109913, 0.0037713, 0.00305208, 0.00967964, 0.00302834, 0.00961963,
      0.00501768, 0.00368328, 0.014082, 0.00775953, 0.00403122, 0.0080095]
    - [0.0006203, 0.00573829, 0.00425469, 0.00174542, 0.00679435, 0.00153697, 0.00681323, 0.00191267, 0.00293398, 0.00561353,
      0.0015441, 0.0283092, 0.0028764, 0.0131996, 0.00219858, 0.00238234]
    - [0.00570504, 0.00190757, 0.00285478, 0.012029, 0.000469855, 0.00310543, 0.00741549, 0.00979171, 0.00294516, 0.00286417,
      0.0061306, 0.00411641, 0.00324637, 0.00194499, 0.00192366, 0.00220642]
    - [0.00503918, 0.00175616, 0.0120241, 0.00100426, 0.00149351, 0.0026001, 0.000996567, 0.000888121, 0.00865727, 0.00124175,
      0.00239922, 0.00317186, 0.00269635, 0.00664364, 0.00297338, 0.00257569]
    - [0.00369773, 0.00661798, 0.0220464, 0.00268469, 0.00166056, 0.00123487, 0.0152585, 0.0034341, 0.026057, 0.00219902,
      0.00472593, 0.00212956, 0.00713535, 0.00147706, 0.00570261, 0.0077124]
    - [0.00313808, 0.00483243, 0.000998461, 0.00387447, 0.0110801, 0.00375735, 0.00465557, 0.00192105, 0.00693252, 0.0228323,
      0.00108102, 0.00412847, 0.0121655, 0.00223667, 0.000672689, 0.00100142]
    - [0.00259728, 0.0032815, 0.00899955, 0.000953775, 0.00267243, 0.00113949, 0.00255736, 0.00319676, 0.00166582, 0.00318843,
      0.00180065, 0.00181648, 0.00347366, 0.00608132, 0.00298893, 0.00131747]
    - [0.00823809, 0.00237021, 0.000751894, 0.00399936, 0.0138359, 0.0108942, 0.00247592, 0.00669085, 0.00401123, 0.00305249,
      0.0117709, 0.00332782, 0.00255838, 0.00572073, 0.00565167, 0.00658266]
    - [0.00906699, 0.00130521, 0.00242227, 0.00675984, 0.00402819, 0.00280809, 0.00579748, 0.00731049, 0.0025322, 0.00240236,
      0.00352338, 0.00312112, 0.00307821, 0.00115845, 0.0030901, 0.00121551]
    - [0.0012765, 0.00244282, 0.00617993, 0.00537739, 0.00244815, 0.000693032, 0.00145995, 0.005477, 0.00263645, 0.00460625,
      0.00405112, 0.00323395, 0.00358169, 0.0165486, 0.0216786, 0.00145315]
    - [0.0124885, 0.00230177, 0.00562416, 0.00558153, 0.00435862, 0.000639877, 0.00410932, 0.00142164, 0.0054283, 0.0017286,
      0.00210879, 0.00296091, 0.0019786, 0.0101899, 0.00237904, 0.00389552]
    - [0.00654483, 0.00115946, 0.00204904, 0.00156825, 0.00298552, 0.00123332, 0.00226537, 0.00569292, 0.00137368, 0.00120124,
      0.00166056, 0.00201055, 0.0102684, 0.00173325, 0.00825443, 0.00346096]
    - [0.00696588, 0.00318371, 0.00749641, 0.00228671, 0.0011621, 0.00925812, 0.0022141, 0.00511203, 0.00108127, 0.00380377,
      0.00626211, 0.00190062, 0.00217542, 0.00825711, 0.00554537, 0.0157559]
    - [0.00246929, 0.00296147, 0.00157633, 0.00103255, 0.00248452, 0.00251915, 0.00145761, 0.0103503, 0.0125333, 0.00581152,
      0.00187573, 0.00194108, 0.00906929, 0.000829906, 0.00343251, 0.00277273]
    candidates:
      stride-s8:
      - [0.0019756, 0.00274963, 0.000984001, 0.000896959, 0.00553669, 0.00145571, 0.00137848, 0.000736081, 0.00309323, 0.000946931,
        0.00283501, 0.00430147, 0.00139278, 0.00205789, 0.000923318, 0.000819305]
      - [0.00117321, 0.00828831, 0.000878314, 0.00620596, 0.00497343, 0.00262461, 0.0121358, 0.00644221, 0.00620916, 0.000980686,
        0.000740835, 0.00185994, 0.00326412, 0.0114752, 0.00317608, 0.0114741]
      - [0.00136502, 0.00195508, 0.00337409, 0.0015177, 0.003764, 0.00545797, 0.00761168, 0.00622529, 0.00207807, 0.00468007,
        0.00167166, 0.00479918, 0.00674377, 0.00244162, 0.0048046, 0.0017997]
      - [0.00252837, 0.0137929, 0.00311944, 0.00665392, 0.00639502, 0.000940109, 0.00352395, 0.00588977, 0.00485935, 0.0150155,
        0.00883395, 0.00206783, 0.00563637, 0.00414143, 0.00436814, 0.00351448]
      - [0.000321508, 0.00393574, 0.000756015, 0.00373805, 0.000851143, 0.00166551, 0.0105879, 0.0057465, 0.00247282, 0.00430059,
        0.0094069, 0.00278042, 0.00172623, 0.00278873, 0.00221636, 0.00497615]
      - [0.00998984, 0.00307725, 0.0128273, 0.00195782, 0.00400835, 0.00719173, 0.00877128, 0.00249689, 0.00276593, 0.00140344,
        0.00247449, 0.000674696, 0.00169801, 0.00221785, 0.000556255, 0.00170276]
      - [0.00494416, 0.000673561, 0.00269205, 0.00458421, 0.00219659, 0.0254978, 0.00447088, 0.0017024, 0.00120024, 0.0013502,
        0.00470336, 0.00242059, 0.00300707, 0.00256688, 0.00708759, 0.00904325]
      - [0.0183499, 0.00757489, 0.00100011, 0.0182457, 0.00983611, 0.00628772, 0.00136044, 0.0103528, 0.00704894, 0.00408132,
        0.00359858, 0.00239288, 0.00593869, 0.00364043, 0.00802324, 0.00209103]
      - [0.00309796, 0.00623186, 0.00906283, 0.0029761, 0.00800149, 0.00171372, 0.0479261, 0.00970378, 0.0021987, 0.00835295,
        0.00084519, 0.000645672, 0.00396522, 0.004605, 0.000404035, 0.00228319]
      - [0.000899688, 0.00357194, 0.000586044, 0.00553218, 0.0102421, 0.00358055, 0.0038033, 0.00870239, 0.00385506, 0.00719817,
        0.002293, 0.0153429, 0.00993501, 0.00209238, 0.00176205, 0.00838131]
      - [0.00191881, 0.00230121, 0.00382073, 0.00250149, 0.00109913, 0.0037713, 0.00305208, 0.00967964, 0.00302834, 0.00961963,
        0.00501768, 0.00368328, 0.014082, 0.00775953, 0.00403122, 0.0080095]
      - [0.0006203, 0.00573829, 0.00425469, 0.00174542, 0.00679435, 0.00153697, 0.00681323, 0.00191267, 0.00293398, 0.00561353,
        0.0015441, 0.0283092, 0.0028764, 0.0131996, 0.00219858, 0.00238234]
      - [0.00570504, 0.00190757, 0.00285478, 0.012029, 0.000469855, 0.00310543, 0.00741549, 0.00979171, 0.00294516, 0.00286417,
        0.0061306, 0.00411641, 0.00324637, 0.00194499, 0.00192366, 0.00220642]
      - [0.00503918, 0.00175616, 0.0120241, 0.00100426, 0.00149351, 0.0026001, 0.000996567, 0.000888121, 0.00865727, 0.00124175,
        0.00239922, 0.00317186, 0.00269635, 0.00664364, 0.00297338, 0.00257569]
      - [0.00369773, 0.00661798, 0.0220464, 0.00268469, 0.00166056, 0.00123487, 0.0152585, 0.0034341, 0.026057, 0.00219902,
        0.00472593, 0.00212956, 0.00713535, 0.00147706, 0.00570261, 0.0077124]
      - [0.00313808, 0.00483243, 0.000998461, 0.00387447, 0.0110801, 0.00375735, 0.00465557, 0.00192105, 0.00693252, 0.0228323,
        0.00108102, 0.00412847, 0.0121655, 0.00223667, 0.000672689, 0.00100142]
      - [0.00259728, 0.0032815, 0.00899955, 0.000953775, 0.00267243, 0.00113949, 0.00255736, 0.00319676, 0.00166582, 0.00318843,
        0.00180065, 0.00181648, 0.00347366, 0.00608132, 0.00298893, 0.00131747]
      - [0.00823809, 0.00237021, 0.000751894, 0.00399936, 0.0138359, 0.0108942, 0.00247592, 0.00669085, 0.00401123, 0.00305249,
        0.0117709, 0.00332782, 0.00255838, 0.00572073, 0.00565167, 0.00658266]
      - [0.00906699, 0.00130521, 0.00242227, 0.00675984, 0.00402819, 0.00280809, 0.00579748, 0.00731049, 0.0025322, 0.00240236,
        0.00352338, 0.00312112, 0.00307821, 0.00115845, 0.0030901, 0.00121551]
      - [0.0012765, 0.00244282, 0.00617993, 0.00537739, 0.00244815, 0.000693032, 0.00145995, 0.005477, 0.00263645, 0.00460625,
        0.00405112, 0.00323395, 0.00358169, 0.0165486, 0.0216786, 0.00145315]
      - [0.0124885, 0.00230177, 0.00562416, 0.00558153, 0.00435862, 0.000639877, 0.00410932, 0.00142164, 0.0054283, 0.0017286,
        0.00210879, 0.00296091, 0.0019786, 0.0101899, 0.00237904, 0.00389552]
      - [0.00654483, 0.00115946, 0.00204904, 0.00156825, 0.00298552, 0.00123332, 0.00226537, 0.00569292, 0.00137368, 0.00120124,
        0.00166056, 0.00201055, 0.0102684, 0.00173325, 0.00825443, 0.00346096]
      - [0.00696588, 0.00318371, 0.00749641, 0.00228671, 0.0011621, 0.00925812, 0.0022141, 0.00511203, 0.00108127, 0.00380377,
        0.00626211, 0.00190062, 0.00217542, 0.00825711, 0.00554537, 0.0157559]
      - [0.00246929, 0.00296147, 0.00157633, 0.00103255, 0.00248452, 0.00251915, 0.00145761, 0.0103503, 0.0125333, 0.00581152,
        0.00187573, 0.00194108, 0.00906929, 0.000829906, 0.00343251, 0.00277273]
      stride-s16:
      - [0.00682117, 0.00957617, 0.0033917, 0.00311507, 0.0171826, 0.0050009, 0.00479079, 0.00257851, 0.0101949, 0.00321529,
        0.00966293, 0.0138019, 0.00489797, 0.00693011, 0.00325918, 0.00287284]
      - [0.00424682, 0.0271079, 0.00305748, 0.0203741, 0.0165831, 0.00910556, 0.0368841, 0.0213953, 0.0207568, 0.00343099,
        0.0025683, 0.00637958, 0.011277, 0.0369017, 0.0107821, 0.0351444]
      - [0.00474581, 0.00671024, 0.0114065, 0.00515976, 0.0130319, 0.0180419, 0.0253061, 0.0203414, 0.00715335, 0.0153444,
        0.00593661, 0.0165047, 0.0226853, 0.00850947, 0.0163314, 0.00609615]
      - [0.00860975, 0.0426849, 0.011066, 0.0217982, 0.0209206, 0.00324347, 0.0123435, 0.0196861, 0.0163752, 0.0456697, 0.0281789,
        0.00719369, 0.0184685, 0.0141274, 0.0150343, 0.0117642]
      - [0.00111992, 0.0132389, 0.00271794, 0.0124194, 0.00303521, 0.00587576, 0.0345259, 0.0196541, 0.00860095, 0.0148596,
        0.0300291, 0.00991937, 0.0061043, 0.00957431, 0.00783035, 0.0168321]
      - [0.0327507, 0.0107562, 0.0410338, 0.0068121, 0.0135528, 0.0240813, 0.0286151, 0.00890755, 0.00975048, 0.0048992, 0.00831372,
        0.00232636, 0.00597681, 0.00779707, 0.00198357, 0.00619061]
      - [0.0168773, 0.00233046, 0.00938532, 0.015749, 0.00774902, 0.07941, 0.014825, 0.00585344, 0.00435087, 0.00478728, 0.0161576,
        0.00832051, 0.0107552, 0.00876867, 0.0233398, 0.0319999]
      - [0.0567086, 0.0249036, 0.0035647, 0.0566981, 0.0322534, 0.0202387, 0.0047516, 0.0337448, 0.0230947, 0.0141211, 0.0123673,
        0.00828392, 0.0185857, 0.0125745, 0.0264798, 0.00739547]
      - [0.0107471, 0.0207378, 0.029139, 0.0104364, 0.0266695, 0.00585321, 0.137655, 0.0308122, 0.0077386, 0.0270591, 0.00298513,
        0.00227533, 0.0135953, 0.0153934, 0.00132629, 0.00801005]
      - [0.00317501, 0.0126908, 0.00209706, 0.018524, 0.0329198, 0.0123137, 0.0131699, 0.0283481, 0.0134324, 0.0244344, 0.00801821,
        0.0459702, 0.0318318, 0.00721314, 0.00603837, 0.0277682]
      - [0.00689675, 0.00830068, 0.0131762, 0.00839763, 0.00394065, 0.013419, 0.0104516, 0.0304212, 0.0103715, 0.0312547,
        0.0172838, 0.0131191, 0.0441198, 0.0253275, 0.0136576, 0.0251618]
      - [0.00213824, 0.0195346, 0.014038, 0.00621848, 0.0222449, 0.00544675, 0.0231951, 0.00675502, 0.0102036, 0.0184389,
        0.00553918, 0.0854275, 0.00981931, 0.0418063, 0.00786872, 0.0084081]
      - [0.0188594, 0.00688088, 0.00984937, 0.0383241, 0.00163498, 0.0106218, 0.0245827, 0.0316268, 0.0102281, 0.0100024,
        0.0212438, 0.0140372, 0.0113556, 0.00691297, 0.00673623, 0.0075958]
      - [0.0177216, 0.0060863, 0.038173, 0.00355773, 0.00534165, 0.00927785, 0.00352953, 0.00320793, 0.0290086, 0.00440762,
        0.008518, 0.0106391, 0.0092083, 0.022809, 0.0103814, 0.00903371]
      - [0.0129214, 0.021914, 0.068049, 0.0094967, 0.00594206, 0.00442589, 0.0480193, 0.0118896, 0.0774086, 0.0078011, 0.0161671,
        0.00772969, 0.0235183, 0.00521122, 0.0190484, 0.0243764]
      - [0.0109749, 0.0162523, 0.00361472, 0.0131077, 0.035503, 0.0128025, 0.0156081, 0.00665524, 0.023086, 0.0667445, 0.00387775,
        0.0138919, 0.0410062, 0.00771902, 0.00235926, 0.00351336]
      - [0.00883508, 0.0113806, 0.0287555, 0.00341018, 0.00905986, 0.00410358, 0.00908238, 0.0110164, 0.00597303, 0.0108,
        0.00635382, 0.00627867, 0.0121646, 0.0212677, 0.0103275, 0.0046229]
      - [0.0273782, 0.00854595, 0.00264834, 0.0140153, 0.0412825, 0.0340731, 0.0085286, 0.0225648, 0.0138948, 0.0106169, 0.0370059,
        0.0117524, 0.00897689, 0.0189444, 0.01923, 0.0220969]
      - [0.0304992, 0.00460999, 0.00819758, 0.0226997, 0.0131087, 0.00972504, 0.0197675, 0.0239641, 0.00900265, 0.00879029,
        0.0120909, 0.0109081, 0.010785, 0.00403058, 0.010655, 0.00433454]
      - [0.00445675, 0.00875086, 0.0202588, 0.0184183, 0.00883888, 0.00242134, 0.00518615, 0.0179899, 0.00920061, 0.0154581,
        0.0140162, 0.0116892, 0.0121287, 0.0515775, 0.0651148, 0.00515869]
      - [0.0375508, 0.0082247, 0.0193748, 0.0185185, 0.0145389, 0.00231452, 0.0139446, 0.00495956, 0.0180677, 0.00604998,
        0.00724956, 0.0101753, 0.00695532, 0.0309282, 0.00825541, 0.0131226]
      - [0.0226157, 0.00406988, 0.00728223, 0.00566299, 0.0100468, 0.00451783, 0.00786081, 0.0183033, 0.00480467, 0.00434192,
        0.00574584, 0.00703909, 0.0335731, 0.00611085, 0.0276939, 0.0116914]
      - [0.0233023, 0.0112722, 0.0253342, 0.00800377, 0.00418602, 0.0298491, 0.00757792, 0.0174309, 0.00392687, 0.0129328,
        0.0207757, 0.00659412, 0.00762368, 0.0267251, 0.0188296, 0.0470111]
      - [0.00863595, 0.0103091, 0.00560537, 0.00370939, 0.00867553, 0.0088991, 0.00516035, 0.033258, 0.0396789, 0.0197562,
        0.00675748, 0.00676298, 0.0288641, 0.00292575, 0.0116481, 0.00920585]
      stride-s32:
      - [0.0190525, 0.0264598, 0.00982935, 0.00883623, 0.042554, 0.0139621, 0.0133283, 0.00740891, 0.026905, 0.00893921, 0.0261544,
        0.0350606, 0.013938, 0.0187646, 0.00976763, 0.00831767]
      - [0.0126784, 0.0693478, 0.0088559, 0.0534439, 0.0437805, 0.0253168, 0.0877667, 0.056151, 0.0543652, 0.0098997, 0.00758847,
        0.0176453, 0.031334, 0.0927816, 0.0293699, 0.0848488]
      - [0.0132651, 0.0185454, 0.030544, 0.0142501, 0.0360889, 0.0476651, 0.0667608, 0.0528213, 0.0195325, 0.0397492, 0.0171882,
        0.0456802, 0.0601652, 0.0238375, 0.0440038, 0.016983]
      - [0.0234794, 0.103274, 0.0310112, 0.0565667, 0.0541524, 0.00930337, 0.0347209, 0.0520351, 0.0438167, 0.10912, 0.0714509,
        0.0201379, 0.04757, 0.0382765, 0.0412106, 0.0315692]
      - [0.00339354, 0.0356619, 0.00802649, 0.0331686, 0.00898131, 0.0168469, 0.0884775, 0.0532317, 0.0238942, 0.040991, 0.0750201,
        0.0286372, 0.0175337, 0.0264568, 0.0222602, 0.0456821]
      - [0.0845717, 0.0302549, 0.1029, 0.0188663, 0.0363874, 0.0635808, 0.0735274, 0.0257252, 0.0275209, 0.0139608, 0.0224276,
        0.00679075, 0.0172743, 0.0223892, 0.0058809, 0.0183291]
      - [0.0454891, 0.007002, 0.0263594, 0.0434965, 0.0218948, 0.192805, 0.0389259, 0.0161697, 0.0127826, 0.0138621, 0.0438859,
        0.0231662, 0.0309271, 0.0238155, 0.0605585, 0.0905845]
      - [0.137496, 0.0649712, 0.0102478, 0.136762, 0.083335, 0.0518376, 0.0132211, 0.0871691, 0.0594641, 0.0389262, 0.0336605,
        0.0228905, 0.0459919, 0.0350822, 0.0685035, 0.0209163]
      - [0.0298783, 0.0544032, 0.0745535, 0.0297702, 0.0711356, 0.0160515, 0.307992, 0.0771542, 0.0219281, 0.0688796, 0.00871299,
        0.00675108, 0.0374118, 0.0412253, 0.00392702, 0.0224458]
      - [0.00925213, 0.03622, 0.00640099, 0.0490079, 0.0829914, 0.0341719, 0.0367757, 0.0727233, 0.0374043, 0.065794, 0.0228757,
        0.107479, 0.0796982, 0.0201085, 0.0165924, 0.0734119]
      - [0.0201288, 0.0245255, 0.0360897, 0.0226358, 0.0116173, 0.0379919, 0.0288918, 0.0749162, 0.0286562, 0.0799539, 0.0476351,
        0.0375901, 0.10879, 0.0657251, 0.037073, 0.0622595]
      - [0.00610141, 0.0528436, 0.0368449, 0.0178998, 0.0566373, 0.0155964, 0.0631534, 0.0193003, 0.0284596, 0.0481889, 0.0162801,
        0.200976, 0.0268035, 0.103831, 0.0228001, 0.0238827]
      - [0.0492211, 0.019914, 0.0272159, 0.0961001, 0.00485182, 0.0289398, 0.0644131, 0.0803734, 0.028714, 0.0280225, 0.0579418,
        0.0385682, 0.0316641, 0.0198936, 0.0188283, 0.0210624]
      - [0.049501, 0.0174349, 0.094947, 0.0106344, 0.0155463, 0.0265572, 0.0105727, 0.00966866, 0.0767952, 0.0128456, 0.0243434,
        0.0283333, 0.025302, 0.0614405, 0.0288567, 0.0250408]
      - [0.0362802, 0.0577106, 0.16429, 0.0272051, 0.0173811, 0.012935, 0.117855, 0.0331057, 0.180702, 0.022081, 0.043716,
        0.0227393, 0.0612155, 0.015011, 0.0501378, 0.0608012]
      - [0.0307086, 0.0435888, 0.0109199, 0.0353743, 0.0892438, 0.03514, 0.0414418, 0.0187293, 0.0607091, 0.151581, 0.0113763,
        0.0371326, 0.109426, 0.0215127, 0.00709139, 0.0100118]
      - [0.0241364, 0.0315398, 0.0724538, 0.0101942, 0.02452, 0.0117937, 0.025921, 0.0309782, 0.0176243, 0.0298334, 0.0181147,
        0.0178425, 0.0343053, 0.0585375, 0.028637, 0.0134304]
      - [0.0722735, 0.0249066, 0.00797834, 0.0391887, 0.097183, 0.0840879, 0.0234084, 0.0600873, 0.0385192, 0.0296245, 0.0916162,
        0.0331175, 0.0256066, 0.0493255, 0.0515522, 0.0587994]
      - [0.0807849, 0.0133505, 0.022543, 0.0603236, 0.0340916, 0.0271406, 0.0534537, 0.0617865, 0.0258925, 0.0259689, 0.0331635,
        0.0305194, 0.0301638, 0.0114934, 0.0292699, 0.0127414]
      - [0.0127706, 0.0254033, 0.0523217, 0.0503308, 0.0255505, 0.00731863, 0.0152363, 0.0468431, 0.0257166, 0.0412568, 0.0390018,
        0.0336004, 0.0324926, 0.12644, 0.152362, 0.0149082]
      - [0.0890101, 0.0237371, 0.0533353, 0.0487878, 0.0386527, 0.00705694, 0.0377097, 0.0142478, 0.0475148, 0.0173652, 0.0200571,
        0.0281291, 0.0199435, 0.0737146, 0.0230596, 0.0350721]
      - [0.0613444, 0.0118996, 0.0210718, 0.0164266, 0.0270845, 0.0133347, 0.0218901, 0.0462687, 0.0135565, 0.0127465, 0.0163886,
        0.0201255, 0.0870009, 0.0175031, 0.0739096, 0.0317335]
      - [0.0620081, 0.0319594, 0.0671867, 0.0226704, 0.0121608, 0.0758858, 0.0207902, 0.0468182, 0.0115979, 0.0351121, 0.0546325,
        0.0187538, 0.0215113, 0.0683199, 0.0511581, 0.109463]
      - [0.0244521, 0.0286809, 0.0161136, 0.0109839, 0.0245961, 0.0254266, 0.014763, 0.0840511, 0.0981308, 0.0539535, 0.0196119,
        0.0188651, 0.072993, 0.00853824, 0.0313052, 0.0247461]
      stride-s64:
      - [0.0428819, 0.0583737, 0.0227837, 0.0204136, 0.0844621, 0.0313929, 0.0296262, 0.0173123, 0.0568641, 0.0201937, 0.0564642,
        0.0709934, 0.0321562, 0.0405727, 0.0234725, 0.0195301]
      - [0.0303113, 0.141477, 0.0208481, 0.111412, 0.0922002, 0.0562163, 0.167784, 0.116925, 0.113565, 0.0228194, 0.0180003,
        0.0392158, 0.0687172, 0.184686, 0.0639193, 0.164802]
      - [0.0298086, 0.04134, 0.0645106, 0.0315578, 0.07898, 0.100388, 0.140429, 0.109408, 0.0429919, 0.0819381, 0.0393071,
        0.100043, 0.128004, 0.0534308, 0.0940566, 0.0378257]
      - [0.05134, 0.200258, 0.0699288, 0.117046, 0.111719, 0.0213139, 0.0765746, 0.109265, 0.0939407, 0.209039, 0.144464,
        0.0454718, 0.0972958, 0.0828624, 0.0902978, 0.0677461]
      - [0.00848565, 0.0768144, 0.0193064, 0.0706674, 0.0215435, 0.038882, 0.180145, 0.114747, 0.0528912, 0.0896445, 0.149509,
        0.0657725, 0.0402177, 0.0586025, 0.0507492, 0.0983945]
      - [0.172979, 0.0676961, 0.2054, 0.0420823, 0.0781335, 0.133451, 0.149716, 0.0588038, 0.0617028, 0.0319074, 0.0489021,
        0.0165046, 0.0394863, 0.0509147, 0.0142623, 0.0436479]
      - [0.0974741, 0.0171075, 0.0589419, 0.0957544, 0.0495385, 0.370591, 0.0821565, 0.0357803, 0.029926, 0.0321983, 0.0953912,
        0.0516273, 0.0712216, 0.051382, 0.125068, 0.2041]
      - [0.265655, 0.135388, 0.0238157, 0.263819, 0.170777, 0.106389, 0.029813, 0.178475, 0.122117, 0.0859112, 0.0727132,
        0.0507391, 0.0916498, 0.078183, 0.14104, 0.0475064]
      - [0.0657944, 0.113656, 0.151487, 0.0668218, 0.152062, 0.0360752, 0.555253, 0.154308, 0.0494227, 0.139724, 0.0207645,
        0.0161517, 0.0816109, 0.0877463, 0.00978533, 0.0504218]
      - [0.02147, 0.0826813, 0.0160166, 0.103296, 0.16664, 0.0747299, 0.0813539, 0.148777, 0.083011, 0.140423, 0.0520152,
        0.202551, 0.159047, 0.045037, 0.0366463, 0.155091]
      - [0.0466142, 0.057434, 0.0792849, 0.0490237, 0.0274153, 0.085411, 0.0635961, 0.145923, 0.0637792, 0.162941, 0.104072,
        0.0849181, 0.214341, 0.135778, 0.0794148, 0.123153]
      - [0.014248, 0.113114, 0.0774701, 0.0417419, 0.115262, 0.0360891, 0.137702, 0.0440068, 0.0636593, 0.100666, 0.0382619,
        0.375614, 0.0589298, 0.205098, 0.0524403, 0.0541424]
      - [0.102747, 0.0463076, 0.0605222, 0.19297, 0.0117866, 0.0632821, 0.134373, 0.162873, 0.0643879, 0.0625238, 0.124828,
        0.083964, 0.07044, 0.0460396, 0.0423763, 0.0467069]
      - [0.109801, 0.0396891, 0.187695, 0.0254095, 0.0362964, 0.0607531, 0.0256853, 0.0237135, 0.161266, 0.0299675, 0.0557509,
        0.0609425, 0.055745, 0.131377, 0.0643854, 0.0558782]
      - [0.0812454, 0.121809, 0.315431, 0.062436, 0.0402363, 0.0308642, 0.232072, 0.0734119, 0.339084, 0.0503147, 0.094311,
        0.0543627, 0.126613, 0.0347113, 0.104319, 0.121563]
      - [0.0688698, 0.0929149, 0.0267316, 0.0758305, 0.178899, 0.0763373, 0.087826, 0.0421601, 0.126902, 0.275458, 0.0268928,
        0.0796765, 0.231474, 0.0484121, 0.0172462, 0.0230198]
      - [0.0522108, 0.0701105, 0.146101, 0.0240069, 0.0534267, 0.0273243, 0.0588924, 0.0686817, 0.0411935, 0.0655669, 0.0414559,
        0.0401823, 0.0772404, 0.128537, 0.0637447, 0.0311618]
      - [0.151476, 0.0586803, 0.0195304, 0.0873871, 0.184421, 0.165122, 0.0515062, 0.126602, 0.0847604, 0.0664263, 0.181426,
        0.0746056, 0.0584282, 0.101444, 0.109374, 0.126022]
      - [0.168948, 0.0310073, 0.0494817, 0.127755, 0.0708052, 0.0603683, 0.11493, 0.127812, 0.0594961, 0.0616551, 0.0719251,
        0.068319, 0.0673299, 0.0263508, 0.0637598, 0.029905]
      - [0.0293531, 0.0587234, 0.107902, 0.108883, 0.0589663, 0.0178284, 0.0354984, 0.097139, 0.0576897, 0.0876593, 0.0858166,
        0.0769331, 0.0695789, 0.246211, 0.285181, 0.0347535]
      - [0.170314, 0.0552556, 0.115985, 0.10147, 0.081778, 0.0175155, 0.0810086, 0.0327838, 0.0998463, 0.040062, 0.0443281,
        0.0621982, 0.0453828, 0.141131, 0.0514241, 0.0741804]
      - [0.132681, 0.0278956, 0.0481258, 0.0388271, 0.0586309, 0.0321578, 0.0490444, 0.0938771, 0.0307348, 0.0303012, 0.0374105,
        0.0456854, 0.179051, 0.0400069, 0.156829, 0.0691912]
      - [0.13065, 0.0723142, 0.141565, 0.0513805, 0.0290864, 0.15406, 0.0457377, 0.0996946, 0.0276904, 0.0760187, 0.114176,
        0.0430124, 0.0490907, 0.138159, 0.110206, 0.205238]
      - [0.0557266, 0.0639933, 0.0374539, 0.0262812, 0.0560204, 0.0578244, 0.0338412, 0.169512, 0.192175, 0.116773, 0.0456909,
        0.0424658, 0.146576, 0.0203094, 0.0670891, 0.0529639]
      stride-s128:
      - [0.0776355, 0.102439, 0.0423674, 0.0377953, 0.136887, 0.0567089, 0.0531861, 0.0322199, 0.0969063, 0.0370141, 0.0979517,
        0.116861, 0.0584258, 0.0710409, 0.0452314, 0.0367263]
      - [0.0578279, 0.234422, 0.0390787, 0.188395, 0.15604, 0.0996553, 0.26307, 0.196466, 0.189894, 0.042247, 0.0344158, 0.0697365,
        0.12071, 0.297748, 0.111285, 0.262194]
      - [0.0536887, 0.0734446, 0.110284, 0.0559936, 0.137992, 0.169914, 0.236431, 0.183287, 0.0759052, 0.136653, 0.0715753,
        0.176188, 0.218059, 0.096453, 0.162733, 0.0679293]
      - [0.0902598, 0.314932, 0.124069, 0.197085, 0.186338, 0.0390905, 0.135393, 0.184441, 0.161168, 0.32943, 0.23728, 0.0819612,
        0.160676, 0.143431, 0.158331, 0.117897]
      - [0.0169218, 0.131983, 0.0372187, 0.121794, 0.0413833, 0.0715047, 0.296691, 0.198338, 0.0929939, 0.156428, 0.242293,
        0.118802, 0.073686, 0.103357, 0.0915848, 0.170343]
      - [0.285776, 0.120727, 0.333269, 0.0750054, 0.13521, 0.224044, 0.246431, 0.106857, 0.110874, 0.0585181, 0.0856936, 0.0319499,
        0.0726903, 0.0923591, 0.0276689, 0.0820106]
      - [0.167341, 0.0335883, 0.105326, 0.169032, 0.0895428, 0.578817, 0.139723, 0.063748, 0.055782, 0.059489, 0.165198, 0.0920919,
        0.130657, 0.0897264, 0.208153, 0.362645]
      - [0.420551, 0.228481, 0.0444051, 0.415075, 0.282372, 0.178022, 0.0542843, 0.295103, 0.203238, 0.151334, 0.125898, 0.0902735,
        0.149323, 0.140125, 0.234622, 0.0867267]
      - [0.115936, 0.191048, 0.250114, 0.120684, 0.260321, 0.0649891, 0.827911, 0.250117, 0.0882205, 0.229614, 0.0397473,
        0.0312172, 0.143213, 0.15018, 0.0197611, 0.0909359]
      - [0.0397446, 0.149871, 0.0320919, 0.174695, 0.269548, 0.132272, 0.144707, 0.244243, 0.147924, 0.239577, 0.0940166,
        0.315497, 0.257131, 0.0804044, 0.0650357, 0.262685]
      - [0.0865085, 0.107381, 0.139263, 0.0852369, 0.0510096, 0.152795, 0.112063, 0.232383, 0.113791, 0.26687, 0.180756, 0.152865,
        0.34228, 0.226889, 0.137221, 0.197873]
      - [0.0267193, 0.194703, 0.131248, 0.0769632, 0.189271, 0.0670968, 0.240857, 0.0800921, 0.113345, 0.170428, 0.0716467,
        0.575404, 0.103925, 0.328386, 0.0964678, 0.0976548]
      - [0.172445, 0.0857457, 0.106934, 0.313748, 0.0231244, 0.111145, 0.225922, 0.26733, 0.115688, 0.111374, 0.215171, 0.146849,
        0.125936, 0.0849829, 0.0765688, 0.0823803]
      - [0.194167, 0.0725357, 0.300316, 0.048232, 0.0678991, 0.110846, 0.0490348, 0.0464421, 0.272967, 0.0562354, 0.101019,
        0.105724, 0.0985613, 0.224676, 0.114444, 0.0991239]
      - [0.144534, 0.206963, 0.492171, 0.11413, 0.0742802, 0.0588802, 0.370863, 0.130205, 0.52513, 0.0919838, 0.16344, 0.102937,
        0.211409, 0.0642303, 0.174142, 0.197282]
      - [0.122767, 0.158635, 0.0515626, 0.131011, 0.289519, 0.133425, 0.149837, 0.0758545, 0.213033, 0.412883, 0.0505379,
        0.13694, 0.391734, 0.0869634, 0.0335037, 0.0420817]
      - [0.0906216, 0.124746, 0.239213, 0.0454631, 0.0935415, 0.0503168, 0.106377, 0.122614, 0.0773628, 0.116296, 0.0757129,
        0.0732371, 0.137526, 0.223617, 0.113071, 0.0580686]
      - [0.254741, 0.109469, 0.0384072, 0.154364, 0.286495, 0.263906, 0.0913518, 0.214493, 0.148886, 0.118594, 0.294024, 0.134463,
        0.106425, 0.168182, 0.186144, 0.217619]
      - [0.285796, 0.0575958, 0.0870141, 0.217403, 0.119533, 0.107812, 0.197096, 0.212785, 0.108277, 0.115562, 0.124718, 0.121728,
        0.119907, 0.0484191, 0.110604, 0.0562589]
      - [0.0542941, 0.107048, 0.17983, 0.188718, 0.10778, 0.034613, 0.0660884, 0.162349, 0.10333, 0.14973, 0.151502, 0.140325,
        0.119694, 0.390755, 0.436581, 0.0649573]
      - [0.266833, 0.102607, 0.20011, 0.170169, 0.139091, 0.034818, 0.139356, 0.0601154, 0.16932, 0.0737329, 0.0785403, 0.109885,
        0.0825452, 0.220742, 0.0916703, 0.126877]
      - [0.227608, 0.0525922, 0.0875656, 0.0725905, 0.101634, 0.0614033, 0.0882291, 0.155025, 0.056046, 0.0566692, 0.0678676,
        0.0831744, 0.298326, 0.0733467, 0.268239, 0.121589]
      - [0.220678, 0.131043, 0.239715, 0.0931887, 0.055755, 0.252927, 0.0806385, 0.170386, 0.0530179, 0.132409, 0.192462,
        0.0792761, 0.0891499, 0.226547, 0.189162, 0.314334]
      - [0.101804, 0.113932, 0.0697117, 0.0500084, 0.102239, 0.104751, 0.0620486, 0.277828, 0.304363, 0.202388, 0.0842742,
        0.0761099, 0.240102, 0.0383803, 0.115464, 0.0917339]
      stride-s256:
      - [0.114476, 0.14676, 0.0635599, 0.0568249, 0.187397, 0.0832944, 0.0782028, 0.0485752, 0.1372, 0.055032, 0.139129, 0.161445,
        0.0865371, 0.102197, 0.070201, 0.0555326]
      - [0.0884763, 0.323177, 0.059449, 0.265076, 0.218866, 0.144707, 0.351478, 0.274007, 0.264121, 0.0639655, 0.0528471,
        0.102281, 0.174538, 0.402545, 0.159786, 0.353707]
      - [0.0791043, 0.107592, 0.155738, 0.0813569, 0.199212, 0.238961, 0.330157, 0.255101, 0.109854, 0.190268, 0.106685, 0.254175,
        0.305834, 0.141401, 0.230952, 0.100132]
      - [0.130851, 0.421018, 0.180432, 0.275779, 0.25957, 0.0588298, 0.195516, 0.257895, 0.229721, 0.439943, 0.328347, 0.121366,
        0.222676, 0.204956, 0.22767, 0.169487]
      - [0.0269911, 0.187517, 0.0571357, 0.17348, 0.0643101, 0.107235, 0.409207, 0.283016, 0.134423, 0.225181, 0.327905, 0.175109,
        0.110631, 0.149823, 0.134292, 0.243238]
      - [0.393243, 0.176981, 0.452479, 0.109656, 0.193386, 0.311844, 0.340129, 0.157356, 0.162544, 0.0877479, 0.122935, 0.0496571,
        0.108617, 0.136505, 0.0431766, 0.124655]
      - [0.236683, 0.0528728, 0.15458, 0.245273, 0.131924, 0.765026, 0.196855, 0.093228, 0.0844298, 0.0899963, 0.235942, 0.134497,
        0.194451, 0.12927, 0.287974, 0.528711]
      - [0.563513, 0.319936, 0.0663585, 0.551356, 0.388969, 0.248659, 0.0802018, 0.407513, 0.281468, 0.218892, 0.179149, 0.132005,
        0.205909, 0.205314, 0.325744, 0.128873]
      - [0.168017, 0.267261, 0.343374, 0.177344, 0.3695, 0.0960105, 1.06218, 0.340533, 0.128926, 0.313515, 0.0613253, 0.0482598,
        0.20694, 0.212104, 0.032142, 0.134189]
      - [0.0599502, 0.222154, 0.0514595, 0.24473, 0.366738, 0.191827, 0.210929, 0.336429, 0.215096, 0.337226, 0.138883, 0.416569,
        0.349461, 0.117981, 0.0947737, 0.370352]
      - [0.129428, 0.161783, 0.201888, 0.12176, 0.0776313, 0.222848, 0.162422, 0.31259, 0.166473, 0.366179, 0.258305, 0.22308,
        0.46169, 0.314163, 0.196169, 0.269054]
      - [0.0403337, 0.277495, 0.185288, 0.11594, 0.258856, 0.100345, 0.346606, 0.11856, 0.165455, 0.239004, 0.108252, 0.748677,
        0.150012, 0.442769, 0.14338, 0.143806]
      - [0.241454, 0.128683, 0.155245, 0.426795, 0.0363889, 0.161229, 0.315335, 0.368075, 0.169312, 0.162184, 0.306249, 0.211932,
        0.183063, 0.128079, 0.112963, 0.119916]
      - [0.281879, 0.108539, 0.404811, 0.074006, 0.103038, 0.164111, 0.076159, 0.0722589, 0.380803, 0.0852821, 0.149959, 0.151663,
        0.143025, 0.317448, 0.166735, 0.144014]
      - [0.210932, 0.291617, 0.65072, 0.168756, 0.112044, 0.0904399, 0.499009, 0.189636, 0.692122, 0.135837, 0.232645, 0.156479,
        0.292848, 0.0964702, 0.240918, 0.269015]
      - [0.17912, 0.22511, 0.0804058, 0.187124, 0.391484, 0.19118, 0.21104, 0.111717, 0.296599, 0.530565, 0.0766287, 0.194011,
        0.547449, 0.1274, 0.0523416, 0.0625676]
      - [0.129747, 0.182694, 0.329398, 0.069857, 0.134662, 0.0753362, 0.156306, 0.178244, 0.11698, 0.169884, 0.112679, 0.108425,
        0.201061, 0.31957, 0.165386, 0.087598]
      - [0.355852, 0.164182, 0.0601601, 0.225199, 0.379532, 0.355495, 0.13243, 0.300824, 0.215406, 0.173545, 0.398903, 0.197469,
        0.156928, 0.231958, 0.262331, 0.309483]
      - [0.399808, 0.0864581, 0.126164, 0.305937, 0.167853, 0.157611, 0.280216, 0.295363, 0.159857, 0.174514, 0.178988, 0.177621,
        0.173784, 0.0728422, 0.158484, 0.0860323]
      - [0.0816005, 0.158664, 0.249037, 0.270144, 0.161041, 0.0538935, 0.099553, 0.224999, 0.152294, 0.211579, 0.218465, 0.208439,
        0.170261, 0.524576, 0.571082, 0.0978544]
      - [0.35667, 0.1545, 0.285276, 0.236472, 0.196591, 0.0548361, 0.198344, 0.0898894, 0.238962, 0.110202, 0.113759, 0.15976,
        0.122014, 0.29291, 0.133893, 0.179288]
      - [0.323694, 0.0796748, 0.129573, 0.110026, 0.145293, 0.0943135, 0.129663, 0.214079, 0.0829521, 0.0862419, 0.101043,
        0.123246, 0.413556, 0.109142, 0.378743, 0.175986]
      - [0.310222, 0.191466, 0.335091, 0.13756, 0.0854837, 0.348492, 0.117019, 0.241047, 0.0813009, 0.190262, 0.270709, 0.118753,
        0.132519, 0.310318, 0.26926, 0.411994]
      - [0.151034, 0.165577, 0.104859, 0.0771802, 0.152099, 0.15506, 0.092575, 0.381585, 0.407667, 0.289267, 0.12662, 0.111539,
        0.329509, 0.059245, 0.164195, 0.131591]
      qprobe_topk-s18:
      - [0.0153056, 0.0104927, 0.00868157, 0.00874149, 0.0158771, 0.0122849, 0.011294, 0.00926666, 0.0129864, 0.00860505,
        0.01279, 0.0102285, 0.0171657, 0.0110017, 0.0142767, 0.00912027]
      - [0.0109858, 0.0246322, 0.0129805, 0.0212156, 0.0192856, 0.0107478, 0.0205535, 0.016478, 0.0199175, 0.0110951, 0.0124303,
        0.0142606, 0.0148297, 0.0227408, 0.00971972, 0.0296938]
      - [0.0106981, 0.0130256, 0.0178591, 0.0137447, 0.0135582, 0.019435, 0.0265234, 0.0215219, 0.0141238, 0.0180888, 0.0153503,
        0.0221594, 0.0245606, 0.0147148, 0.0170239, 0.0200921]
      - [0.0117927, 0.0338727, 0.0142814, 0.0217835, 0.0238026, 0.0114097, 0.0140631, 0.0194847, 0.0171657, 0.0345317, 0.0261516,
        0.0108561, 0.0186283, 0.0106718, 0.0199887, 0.0173773]
      - [0.00587245, 0.0163012, 0.00703269, 0.0143839, 0.00947023, 0.0141267, 0.0201719, 0.0202195, 0.0118982, 0.0184865,
        0.0211485, 0.00946709, 0.0111621, 0.0166928, 0.0107948, 0.0188663]
      - [0.0243456, 0.0170034, 0.0265969, 0.00684485, 0.0140655, 0.0206174, 0.0192913, 0.0102693, 0.0159501, 0.0107496, 0.013435,
        0.0158996, 0.0110304, 0.0154781, 0.00667996, 0.0133036]
      - [0.0130266, 0.0113723, 0.0155348, 0.0162878, 0.0141013, 0.048263, 0.00952401, 0.010332, 0.00880388, 0.0121597, 0.0120166,
        0.0134649, 0.016424, 0.0163828, 0.0181503, 0.0265172]
      - [0.0372234, 0.0246612, 0.00693538, 0.0357959, 0.0266126, 0.0228128, 0.00959602, 0.0276243, 0.0203181, 0.0125303, 0.0184775,
        0.0137125, 0.0202275, 0.0193188, 0.0233245, 0.0151114]
      - [0.0161853, 0.0186479, 0.0187565, 0.0184439, 0.0261219, 0.0170216, 0.0789668, 0.02586, 0.0122087, 0.0165395, 0.00656501,
        0.00947789, 0.0137617, 0.0142346, 0.0143381, 0.012289]
      - [0.00774347, 0.0169986, 0.01254, 0.0195649, 0.0220555, 0.0190455, 0.0161789, 0.0215711, 0.0161849, 0.0199595, 0.0135998,
        0.0296997, 0.021559, 0.0133058, 0.00878961, 0.0251686]
      - [0.00979488, 0.0192835, 0.0134227, 0.00948589, 0.00897117, 0.0115679, 0.0166298, 0.023212, 0.0174958, 0.0214479, 0.0145962,
        0.0120824, 0.0348106, 0.02775, 0.0153477, 0.0234674]
      - [0.00937419, 0.0275388, 0.0179224, 0.0198517, 0.0175048, 0.0169538, 0.022834, 0.0128531, 0.0115084, 0.0169511, 0.00716062,
        0.0453149, 0.0148519, 0.0243731, 0.0198153, 0.0124571]
      - [0.0155603, 0.0121215, 0.0121568, 0.0279639, 0.00863047, 0.012245, 0.0202114, 0.0273896, 0.00885426, 0.0132771, 0.0194299,
        0.0202117, 0.0137788, 0.0141374, 0.0138023, 0.0121172]
      - [0.0193916, 0.00998561, 0.0312018, 0.00903312, 0.0124381, 0.0182915, 0.0134014, 0.0100344, 0.0263171, 0.0124289, 0.0142505,
        0.0124976, 0.0136569, 0.0236752, 0.0153567, 0.0179344]
      - [0.0100994, 0.0248692, 0.0384971, 0.0115067, 0.0116166, 0.011207, 0.0369728, 0.0153055, 0.0513435, 0.0120343, 0.020293,
        0.0150204, 0.0173794, 0.0159739, 0.0126037, 0.0174804]
      - [0.0116679, 0.0200308, 0.0111096, 0.0134923, 0.0257377, 0.0139601, 0.0172055, 0.021506, 0.0260472, 0.0441496, 0.00687739,
        0.0155366, 0.0305101, 0.00925798, 0.0078234, 0.0139888]
      - [0.0163191, 0.0126939, 0.0220048, 0.0110651, 0.0139881, 0.00883893, 0.0116331, 0.0177181, 0.00830547, 0.0221525, 0.00827154,
        0.0137021, 0.0136478, 0.0221616, 0.00820303, 0.00817398]
      - [0.0168931, 0.0120628, 0.0160251, 0.0131375, 0.0343659, 0.0307711, 0.0124444, 0.0162543, 0.0158382, 0.0112455, 0.0321355,
        0.0145373, 0.0139457, 0.0165106, 0.0182576, 0.0220158]
      - [0.0245043, 0.0108652, 0.0111264, 0.0200937, 0.0154526, 0.0115999, 0.018458, 0.0219557, 0.0127272, 0.016199, 0.013209,
        0.0164471, 0.0173911, 0.00990145, 0.0121801, 0.010162]
      - [0.0123488, 0.0134468, 0.0180722, 0.0175155, 0.0100356, 0.00926928, 0.0121608, 0.0191837, 0.0120013, 0.016197, 0.0166211,
        0.0128462, 0.00980183, 0.0282338, 0.0323832, 0.00824143]
      - [0.0259878, 0.0217705, 0.0152988, 0.0189071, 0.0129688, 0.00829259, 0.0141479, 0.00989959, 0.0223655, 0.0177826, 0.00954723,
        0.0152296, 0.00845027, 0.0224946, 0.0127823, 0.0115568]
      - [0.0174805, 0.0128719, 0.0174276, 0.0160629, 0.0109395, 0.0195815, 0.0159436, 0.0194709, 0.00940511, 0.00963322, 0.00915003,
        0.0107857, 0.0209927, 0.0123126, 0.0308094, 0.0147567]
      - [0.0154042, 0.0165579, 0.0188804, 0.0146804, 0.00996796, 0.0262159, 0.0147188, 0.0209445, 0.00947265, 0.0139019, 0.0165636,
        0.0143128, 0.017602, 0.0258606, 0.0149536, 0.0268992]
      - [0.0187179, 0.0113862, 0.0115234, 0.00643543, 0.0218883, 0.0113167, 0.0104526, 0.0214318, 0.0281725, 0.0200391, 0.00973058,
        0.00863492, 0.020689, 0.00933739, 0.0130154, 0.0156536]
      qprobe_topk-s36:
      - [0.0217404, 0.0179116, 0.0133836, 0.0131533, 0.0302689, 0.0169913, 0.0168782, 0.0131639, 0.0214919, 0.0131543, 0.0225681,
        0.0202966, 0.0235964, 0.0194305, 0.0195683, 0.0121196]
      - [0.016504, 0.0474432, 0.0182528, 0.0390652, 0.0363044, 0.0192768, 0.0429457, 0.0336951, 0.0382193, 0.0157209, 0.0163276,
        0.021918, 0.0252065, 0.0477302, 0.0175965, 0.0608007]
      - [0.0162732, 0.0212263, 0.0287347, 0.0201019, 0.024837, 0.0371095, 0.0462828, 0.040532, 0.0217468, 0.0306891, 0.0226711,
        0.0387237, 0.043856, 0.0236795, 0.0323638, 0.0280044]
      - [0.0208888, 0.0707391, 0.0236318, 0.0417675, 0.0441623, 0.0156194, 0.024511, 0.0375576, 0.0316758, 0.0700672, 0.0497493,
        0.0176904, 0.0354616, 0.0213943, 0.0351666, 0.0291612]
      - [0.00764586, 0.0269241, 0.0103771, 0.0260022, 0.0133641, 0.0218664, 0.0440339, 0.0383581, 0.0212051, 0.0325037, 0.0452354,
        0.0166413, 0.0185255, 0.02515, 0.0174412, 0.033776]
      - [0.0478939, 0.0296793, 0.0602076, 0.0129535, 0.0252199, 0.0424924, 0.0420678, 0.0188707, 0.0248711, 0.0159874, 0.0219638,
        0.0210934, 0.0148184, 0.0227476, 0.00915386, 0.0215281]
      - [0.0249769, 0.0154749, 0.0265337, 0.0300524, 0.0229306, 0.101553, 0.0187331, 0.0177872, 0.0141864, 0.017991, 0.0246535,
        0.0234585, 0.0254969, 0.0257789, 0.0370862, 0.0498914]
      - [0.0823942, 0.0471573, 0.0105425, 0.0744725, 0.0523426, 0.0429053, 0.0139819, 0.0535896, 0.0439709, 0.0270948, 0.0308309,
        0.0229285, 0.0380385, 0.0326067, 0.0443526, 0.0224003]
      - [0.0272777, 0.0364542, 0.0403762, 0.0287152, 0.0505129, 0.0260192, 0.172236, 0.0527745, 0.0209892, 0.0345284, 0.0103585,
        0.0129133, 0.0270091, 0.0270104, 0.0176939, 0.0211721]
      - [0.0114095, 0.0325985, 0.0161351, 0.0374595, 0.0449198, 0.0318812, 0.0282101, 0.043458, 0.0275343, 0.0387235, 0.0212341,
        0.0623456, 0.0432348, 0.0203276, 0.0141031, 0.051327]
      - [0.0151962, 0.0314109, 0.0246765, 0.0178239, 0.0135421, 0.0223049, 0.0279171, 0.0480529, 0.0291295, 0.0457154, 0.0278889,
        0.0202291, 0.0732422, 0.0559332, 0.026473, 0.0441908]
      - [0.0127342, 0.0461601, 0.0327765, 0.0287561, 0.0340585, 0.0243187, 0.0386648, 0.0216989, 0.0198956, 0.031328, 0.0118338,
        0.100095, 0.0263036, 0.0527434, 0.0301956, 0.0199277]
      - [0.0312188, 0.0186243, 0.0202255, 0.05696, 0.01184, 0.0221387, 0.0416424, 0.0534056, 0.0178098, 0.0229574, 0.03684,
        0.0349329, 0.0242876, 0.0217775, 0.0200848, 0.0194833]
      - [0.0401474, 0.0162778, 0.0635421, 0.014744, 0.0191859, 0.0288863, 0.018622, 0.0139162, 0.0517806, 0.017889, 0.022525,
        0.0241481, 0.0219945, 0.04566, 0.0261436, 0.0269941]
      - [0.0200088, 0.0477561, 0.08473, 0.019622, 0.0187344, 0.0171201, 0.0761138, 0.026576, 0.109355, 0.0192492, 0.0359488,
        0.0250241, 0.0349555, 0.0238239, 0.0260213, 0.0358605]
      - [0.0229228, 0.0392273, 0.015714, 0.0244292, 0.0557272, 0.02369, 0.0302527, 0.0308757, 0.0461855, 0.0942597, 0.0104309,
        0.0284604, 0.0658172, 0.017614, 0.0114709, 0.0189772]
      - [0.0262451, 0.0217377, 0.0471524, 0.014845, 0.0247826, 0.013253, 0.0216809, 0.0309093, 0.0145975, 0.0329704, 0.01399,
        0.0219348, 0.0266897, 0.041504, 0.0176021, 0.0124304]
      - [0.0369798, 0.0205875, 0.0214069, 0.0249623, 0.0719396, 0.0620521, 0.0225599, 0.0333931, 0.0290928, 0.0196095, 0.0648965,
        0.0258103, 0.0239654, 0.0340747, 0.0356827, 0.0421125]
      - [0.0504927, 0.0169763, 0.0187576, 0.0399415, 0.0280833, 0.0199235, 0.0350048, 0.0422391, 0.0203743, 0.026826, 0.0243439,
        0.0265346, 0.0285008, 0.0142804, 0.0207874, 0.0156957]
      - [0.0168577, 0.0240883, 0.0375884, 0.0338589, 0.0174665, 0.0124745, 0.0179425, 0.0358009, 0.0199855, 0.0289978, 0.0297658,
        0.023703, 0.0188837, 0.0613759, 0.074862, 0.0127621]
      - [0.0550776, 0.0328293, 0.0294179, 0.037625, 0.0233577, 0.0111278, 0.0260453, 0.0142939, 0.0400152, 0.0264483, 0.0170675,
        0.0263028, 0.0134387, 0.0454479, 0.0209822, 0.0211898]
      - [0.0337982, 0.018487, 0.0263482, 0.0245061, 0.0197973, 0.0277029, 0.0257464, 0.0376025, 0.0132708, 0.0149091, 0.0148253,
        0.0186337, 0.0438529, 0.0198396, 0.0586432, 0.0241897]
      - [0.0319474, 0.0291807, 0.0391724, 0.0244751, 0.0152793, 0.0514738, 0.0244806, 0.0407316, 0.0144456, 0.0285383, 0.0332501,
        0.0231001, 0.0278258, 0.0499787, 0.0283468, 0.0556061]
      - [0.0298438, 0.0198181, 0.0171342, 0.0104099, 0.0323521, 0.0201298, 0.0159094, 0.04499, 0.0587902, 0.038405, 0.0163864,
        0.0151713, 0.0424481, 0.0131805, 0.0233978, 0.0246698]
      qprobe_topk-s72:
      - [0.0322206, 0.0324285, 0.0207369, 0.0199383, 0.0555233, 0.0239289, 0.0263683, 0.0186961, 0.035973, 0.0200289, 0.0403717,
        0.0398241, 0.0324659, 0.0344584, 0.0274925, 0.0164521]
      - [0.0258753, 0.0880605, 0.0253405, 0.0703513, 0.0671969, 0.0363063, 0.0835388, 0.0664206, 0.0709565, 0.0225849, 0.0214397,
        0.0340331, 0.0442638, 0.0949135, 0.0330834, 0.112787]
      - [0.0256316, 0.0344201, 0.0470339, 0.0290879, 0.0459435, 0.0685469, 0.0837049, 0.0744343, 0.034418, 0.0526445, 0.0338618,
        0.0666786, 0.078597, 0.0388589, 0.061098, 0.0393303]
      - [0.0371093, 0.134375, 0.0415106, 0.0783573, 0.0793038, 0.0215175, 0.0446718, 0.0702491, 0.0583145, 0.133343, 0.0911003,
        0.030103, 0.0657444, 0.0426494, 0.0629831, 0.0495027]
      - [0.00977691, 0.0458153, 0.0158991, 0.0470966, 0.0197764, 0.0343933, 0.0902608, 0.0735001, 0.0385639, 0.0586311, 0.0897182,
        0.0313524, 0.0314251, 0.0394397, 0.0304659, 0.0623007]
      - [0.0936871, 0.0517735, 0.122761, 0.0247644, 0.0466134, 0.0832186, 0.0849591, 0.0356527, 0.0410801, 0.0247412, 0.0367194,
        0.0265257, 0.0224089, 0.0349808, 0.0131507, 0.0360843]
      - [0.0482974, 0.0212882, 0.0460886, 0.056058, 0.038773, 0.196491, 0.0374962, 0.0310784, 0.0234223, 0.0276576, 0.0506225,
        0.040937, 0.0422551, 0.0417004, 0.0730501, 0.0967897]
      - [0.164086, 0.0892487, 0.0166763, 0.145524, 0.0998514, 0.0776768, 0.0220284, 0.101484, 0.0874899, 0.0554561, 0.0519347,
        0.0393437, 0.0675238, 0.0556048, 0.0831026, 0.0350693]
      - [0.046814, 0.0694271, 0.0819706, 0.0461339, 0.0957892, 0.040071, 0.330882, 0.100413, 0.0365889, 0.0684957, 0.0165946,
        0.0182874, 0.052451, 0.051355, 0.0204214, 0.0372799]
      - [0.0177058, 0.0608008, 0.0205557, 0.0700114, 0.0886314, 0.0559578, 0.0511202, 0.0842297, 0.0487918, 0.0744099, 0.0350947,
        0.118677, 0.0829242, 0.0322936, 0.0230107, 0.0995766]
      - [0.0253977, 0.051204, 0.0459286, 0.0324692, 0.0212701, 0.0430305, 0.0480049, 0.0919582, 0.0502929, 0.0913969, 0.0547443,
        0.0362735, 0.140834, 0.105453, 0.0467076, 0.0806251]
      - [0.0173122, 0.0778254, 0.0585739, 0.0425973, 0.0646471, 0.0359329, 0.0676023, 0.0376508, 0.0360694, 0.0585489, 0.0208209,
        0.198776, 0.0469147, 0.106695, 0.0475661, 0.0339577]
      - [0.0606023, 0.030385, 0.0349192, 0.111189, 0.0158379, 0.0411717, 0.0826659, 0.10032, 0.0360366, 0.0408411, 0.0695271,
        0.0609974, 0.0438797, 0.0346136, 0.0309948, 0.0319217]
      - [0.0774628, 0.0281177, 0.120851, 0.0243029, 0.0310506, 0.0474627, 0.025922, 0.0197443, 0.099481, 0.0264047, 0.0364835,
        0.0451204, 0.0369279, 0.0868762, 0.0455419, 0.042266]
      - [0.0395334, 0.0884199, 0.169048, 0.0357218, 0.032443, 0.0269573, 0.146165, 0.047733, 0.210716, 0.0318961, 0.064507,
        0.0433616, 0.0686946, 0.0354231, 0.0524358, 0.0683095]
      - [0.0449532, 0.0727866, 0.0232514, 0.0442219, 0.108882, 0.0420744, 0.0532233, 0.0449175, 0.0829663, 0.177537, 0.0169918,
        0.0515051, 0.134971, 0.0334755, 0.0170151, 0.0257818]
      - [0.0424554, 0.0384868, 0.091076, 0.0206438, 0.0433999, 0.0208261, 0.0412263, 0.0543626, 0.0272431, 0.0509067, 0.0248176,
        0.0356128, 0.0517618, 0.0787924, 0.0366428, 0.0200355]
      - [0.0779003, 0.0364766, 0.0278674, 0.0485877, 0.134371, 0.115141, 0.0413728, 0.0679877, 0.0540138, 0.0361877, 0.122065,
        0.0475824, 0.0418204, 0.0658382, 0.0680042, 0.080215]
      - [0.0987052, 0.027085, 0.0325755, 0.0778171, 0.0500087, 0.0357582, 0.0672042, 0.0799978, 0.0341632, 0.0460024, 0.0461662,
        0.0450836, 0.0481017, 0.0211932, 0.0366538, 0.0248143]
      - [0.0239741, 0.0430016, 0.0732308, 0.064866, 0.0328118, 0.0167517, 0.0277081, 0.0645048, 0.034578, 0.0532612, 0.0545284,
        0.0464074, 0.0372659, 0.122817, 0.152557, 0.0209854]
      - [0.105823, 0.0503456, 0.0577505, 0.0711093, 0.0436108, 0.0154856, 0.0491279, 0.0224306, 0.071163, 0.0398945, 0.0308644,
        0.0462188, 0.0235217, 0.0854654, 0.0362343, 0.0397837]
      - [0.0664768, 0.0270841, 0.0412753, 0.0375764, 0.036382, 0.039374, 0.0417361, 0.068845, 0.019303, 0.0236495, 0.0250432,
        0.0329399, 0.0879136, 0.0327552, 0.108727, 0.0426773]
      - [0.0668014, 0.0522915, 0.079568, 0.0422934, 0.0238145, 0.095899, 0.0407143, 0.0756023, 0.0226335, 0.0555036, 0.063882,
        0.0384622, 0.0446494, 0.0914888, 0.0545228, 0.107055]
      - [0.0495437, 0.035509, 0.0273821, 0.0177508, 0.0490686, 0.0366228, 0.0254153, 0.0890784, 0.114004, 0.0726924, 0.029605,
        0.0272008, 0.0830442, 0.0191721, 0.0431831, 0.0393674]
      qprobe_topk-s144:
      - [0.0496773, 0.0568076, 0.0324794, 0.0304122, 0.0924754, 0.0360645, 0.0415496, 0.0269957, 0.059513, 0.0298542, 0.068034,
        0.0717286, 0.0458865, 0.0571317, 0.0394994, 0.0240881]
      - [0.0414611, 0.150682, 0.0354269, 0.118729, 0.114688, 0.0648533, 0.145693, 0.119367, 0.121149, 0.0337791, 0.0291324,
        0.0528765, 0.0760103, 0.170115, 0.059419, 0.186572]
      - [0.0407744, 0.0544205, 0.0750588, 0.0422712, 0.0809965, 0.1174, 0.144856, 0.126104, 0.0537111, 0.0872237, 0.0519544,
        0.111715, 0.133955, 0.0633462, 0.107353, 0.0565973]
      - [0.0625562, 0.224868, 0.0728641, 0.134367, 0.131862, 0.0304396, 0.0794582, 0.121673, 0.101177, 0.225918, 0.153689,
        0.0510434, 0.111593, 0.0791812, 0.107622, 0.0809941]
      - [0.0133569, 0.0767716, 0.0252449, 0.0813389, 0.0304056, 0.0543098, 0.164024, 0.131081, 0.0659896, 0.101171, 0.157129,
        0.0579822, 0.0518507, 0.063056, 0.0544208, 0.109163]
      - [0.168237, 0.0865761, 0.218023, 0.0449692, 0.0828363, 0.147302, 0.151326, 0.0641176, 0.0690388, 0.0397347, 0.0597638,
        0.0328348, 0.0382363, 0.0555499, 0.0199564, 0.0596882]
      - [0.0880939, 0.0298625, 0.0770234, 0.0998706, 0.064391, 0.3387, 0.0702033, 0.0510806, 0.0388783, 0.0433894, 0.0951924,
        0.0672841, 0.0715654, 0.0659548, 0.128258, 0.181679]
      - [0.283071, 0.15496, 0.0267811, 0.25276, 0.175969, 0.130297, 0.0357805, 0.177171, 0.15179, 0.101362, 0.0855418, 0.0652961,
        0.109935, 0.0928321, 0.14433, 0.0567496]
      - [0.0784496, 0.121263, 0.148293, 0.0756375, 0.167736, 0.0603193, 0.550595, 0.170021, 0.061516, 0.124061, 0.0267076,
        0.027093, 0.0937613, 0.0913108, 0.0244785, 0.0638091]
      - [0.0280191, 0.105546, 0.027117, 0.120313, 0.157869, 0.0946053, 0.089034, 0.14879, 0.0849069, 0.134151, 0.058683, 0.200215,
        0.145196, 0.0520952, 0.0381043, 0.175404]
      - [0.0440218, 0.0826849, 0.0820794, 0.0555177, 0.0346525, 0.0790515, 0.0796802, 0.156507, 0.0841464, 0.16285, 0.101069,
        0.0666236, 0.2383, 0.175965, 0.0804668, 0.134552]
      - [0.0237274, 0.127831, 0.0975673, 0.0637248, 0.113211, 0.0538963, 0.117973, 0.0627964, 0.0636399, 0.10252, 0.0378133,
        0.344325, 0.0782945, 0.191387, 0.0755796, 0.0587423]
      - [0.107197, 0.05108, 0.0598752, 0.194521, 0.0217603, 0.0721786, 0.14704, 0.171093, 0.0680682, 0.0707197, 0.123521,
        0.102642, 0.0764884, 0.055758, 0.0498671, 0.0521453]
      - [0.13472, 0.0484768, 0.205506, 0.0394636, 0.0510432, 0.0783768, 0.0373193, 0.0295588, 0.174739, 0.0401854, 0.0591211,
        0.0766391, 0.0617723, 0.152661, 0.0773912, 0.0676012]
      - [0.0739106, 0.149745, 0.295841, 0.0643332, 0.0551256, 0.0434347, 0.250117, 0.083449, 0.355662, 0.0535855, 0.109088,
        0.0737645, 0.123546, 0.0525125, 0.095737, 0.117773]
      - [0.0810082, 0.122875, 0.0364819, 0.0765581, 0.187188, 0.073512, 0.0894196, 0.065847, 0.140335, 0.289436, 0.0286652,
        0.0880193, 0.246539, 0.0596098, 0.0257106, 0.0359905]
      - [0.0669737, 0.067677, 0.156142, 0.0302379, 0.0716505, 0.0342081, 0.0738985, 0.0908104, 0.049554, 0.0781651, 0.0439802,
        0.0567173, 0.0935095, 0.139904, 0.0685152, 0.0335437]
      - [0.145677, 0.0643194, 0.0365274, 0.0890785, 0.218493, 0.190027, 0.0704451, 0.125774, 0.0953213, 0.0654017, 0.206098,
        0.0849222, 0.0706472, 0.113919, 0.118797, 0.141093]
      - [0.176018, 0.0435989, 0.0545411, 0.138245, 0.0837461, 0.0627125, 0.120687, 0.138917, 0.0586804, 0.0778926, 0.0823914,
        0.0759462, 0.0800463, 0.0332131, 0.0631839, 0.0395618]
      - [0.0359849, 0.0737855, 0.126925, 0.11527, 0.0609034, 0.0240816, 0.0437494, 0.106835, 0.0598452, 0.0934002, 0.0950325,
        0.0864418, 0.0690232, 0.21757, 0.267146, 0.0360081]
      - [0.178921, 0.0780763, 0.106971, 0.121369, 0.0778383, 0.0235242, 0.0869845, 0.0370902, 0.11876, 0.0602868, 0.0532756,
        0.0778811, 0.0420003, 0.143606, 0.0611031, 0.070867]
      - [0.122639, 0.0402732, 0.0654412, 0.057878, 0.063317, 0.055922, 0.0669839, 0.11457, 0.030009, 0.038272, 0.0425058,
        0.0564454, 0.159475, 0.0538884, 0.186432, 0.0742268]
      - [0.126177, 0.089675, 0.145968, 0.0704927, 0.0379728, 0.162925, 0.0651134, 0.127492, 0.0366319, 0.0965716, 0.1132,
        0.0622406, 0.0716703, 0.153418, 0.0993126, 0.183979]
      - [0.0803559, 0.062738, 0.045037, 0.0305005, 0.0753365, 0.0645981, 0.0416774, 0.158449, 0.196691, 0.1277, 0.0528182,
        0.0467352, 0.146712, 0.0294717, 0.0745801, 0.0623289]
      qprobe_topk-s288:
      - [0.0753314, 0.0911198, 0.0477015, 0.0443213, 0.13695, 0.0537537, 0.061056, 0.0385925, 0.0916146, 0.0425593, 0.103533,
        0.112458, 0.0648513, 0.0841272, 0.0566182, 0.0358343]
      - [0.0638266, 0.229632, 0.0490241, 0.181289, 0.171749, 0.10331, 0.224587, 0.186795, 0.184641, 0.0488517, 0.0404713,
        0.0771582, 0.11984, 0.265724, 0.0975422, 0.271414]
      - [0.0603856, 0.080373, 0.111319, 0.0599868, 0.129377, 0.177315, 0.224946, 0.189886, 0.0792891, 0.131817, 0.0766566,
        0.172001, 0.207815, 0.0971264, 0.167076, 0.0798168]
      - [0.0958113, 0.328364, 0.116978, 0.204434, 0.195104, 0.0429909, 0.127305, 0.185791, 0.157747, 0.333074, 0.229828, 0.0800004,
        0.167258, 0.128716, 0.165675, 0.122009]
      - [0.0187478, 0.119234, 0.038613, 0.12503, 0.046438, 0.0812418, 0.260738, 0.204895, 0.101099, 0.157758, 0.239085, 0.0983098,
        0.0792639, 0.0966645, 0.0888483, 0.171317]
      - [0.264355, 0.132242, 0.33204, 0.0734055, 0.131764, 0.226946, 0.234702, 0.104213, 0.108629, 0.0608222, 0.0903552, 0.0416764,
        0.06383, 0.0861296, 0.0303868, 0.0917192]
      - [0.144124, 0.0417592, 0.117457, 0.160502, 0.098433, 0.511547, 0.116502, 0.0763306, 0.0601792, 0.0652367, 0.15585,
        0.101573, 0.115416, 0.0973862, 0.197964, 0.305947]
      - [0.422361, 0.23667, 0.0419164, 0.383609, 0.271627, 0.19326, 0.0556095, 0.275028, 0.226427, 0.160479, 0.129648, 0.0991484,
        0.160561, 0.143649, 0.222504, 0.0871482]
      - [0.119833, 0.187954, 0.232389, 0.117236, 0.260586, 0.0850584, 0.795884, 0.253425, 0.0949366, 0.198708, 0.0410234,
        0.039181, 0.147593, 0.143736, 0.0300916, 0.0987646]
      - [0.0425997, 0.163449, 0.0374578, 0.183422, 0.246407, 0.14592, 0.141009, 0.230427, 0.136357, 0.216147, 0.092406, 0.296794,
        0.225413, 0.0804884, 0.0597859, 0.270946]
      - [0.0729867, 0.124081, 0.132384, 0.0856457, 0.0536604, 0.131168, 0.120535, 0.232414, 0.127752, 0.253717, 0.165288,
        0.11368, 0.351473, 0.256337, 0.127303, 0.200336]
      - [0.0325825, 0.193154, 0.144486, 0.0918847, 0.174586, 0.0774545, 0.19352, 0.0953266, 0.103436, 0.160483, 0.0636535,
        0.518011, 0.118195, 0.298297, 0.11221, 0.0943457]
      - [0.166871, 0.0813753, 0.0954406, 0.298532, 0.0296036, 0.113668, 0.227877, 0.259375, 0.112095, 0.110882, 0.196497,
        0.157388, 0.121729, 0.08558, 0.0768052, 0.0792102]
      - [0.20751, 0.0771131, 0.304833, 0.0592287, 0.0775199, 0.120512, 0.0538125, 0.0449618, 0.270213, 0.0603142, 0.0919338,
        0.115698, 0.0962605, 0.234341, 0.119319, 0.101584]
      - [0.124001, 0.225025, 0.449781, 0.106046, 0.0856595, 0.0673404, 0.374805, 0.131605, 0.520907, 0.0852827, 0.166966,
        0.115534, 0.19622, 0.0753176, 0.153501, 0.180028]
      - [0.127503, 0.182087, 0.0560941, 0.120252, 0.280921, 0.118124, 0.137873, 0.0926179, 0.213878, 0.4114, 0.0465041, 0.135478,
        0.388161, 0.092924, 0.038113, 0.049553]
      - [0.0984359, 0.11032, 0.235292, 0.0455761, 0.106446, 0.0531509, 0.116835, 0.137948, 0.0805637, 0.11575, 0.0717376,
        0.0849232, 0.147861, 0.221549, 0.111026, 0.0543007]
      - [0.235716, 0.103855, 0.0484954, 0.145935, 0.310468, 0.276584, 0.106551, 0.202015, 0.150885, 0.107212, 0.304406, 0.135829,
        0.109743, 0.172253, 0.184533, 0.219534]
      - [0.275097, 0.0655578, 0.0844664, 0.215596, 0.125638, 0.100531, 0.19142, 0.212292, 0.0949148, 0.122928, 0.129757, 0.119381,
        0.122997, 0.0498174, 0.100722, 0.0605225]
      - [0.0543339, 0.114609, 0.191776, 0.18227, 0.102273, 0.0360693, 0.0674713, 0.160564, 0.0960911, 0.146243, 0.149254,
        0.142337, 0.112027, 0.336605, 0.401256, 0.0586807]
      - [0.264271, 0.115865, 0.175703, 0.181275, 0.125352, 0.0365513, 0.136788, 0.0585544, 0.178562, 0.0877235, 0.0826063,
        0.118884, 0.0700683, 0.21208, 0.0947337, 0.113803]
      - [0.201189, 0.0593048, 0.0978943, 0.0854045, 0.0992326, 0.0789417, 0.0999866, 0.168668, 0.0468375, 0.0590987, 0.066858,
        0.0877787, 0.256277, 0.0820273, 0.283539, 0.118087]
      - [0.205506, 0.140033, 0.231443, 0.107466, 0.0582553, 0.246199, 0.0950079, 0.190575, 0.0569037, 0.147111, 0.177471,
        0.0937265, 0.105697, 0.228665, 0.162312, 0.277815]
      - [0.119998, 0.101148, 0.0702009, 0.0494865, 0.112102, 0.103783, 0.0647638, 0.247904, 0.293989, 0.199743, 0.0860556,
        0.0741469, 0.227691, 0.0441884, 0.115933, 0.0924353]
      anchor_frame:
      - [0.189848, 0.233417, 0.108177, 0.0976048, 0.277897, 0.137556, 0.127821, 0.0824679, 0.21299, 0.0917609, 0.219876, 0.24243,
        0.143204, 0.16318, 0.124078, 0.0955736]
      - [0.154186, 0.485311, 0.103484, 0.406909, 0.336064, 0.232919, 0.505121, 0.41535, 0.401645, 0.109326, 0.0935847, 0.166834,
        0.278677, 0.585799, 0.251332, 0.516524]
      - [0.130506, 0.176348, 0.24217, 0.132511, 0.314991, 0.368699, 0.505199, 0.387914, 0.17646, 0.288521, 0.177599, 0.40579,
        0.473595, 0.232693, 0.361876, 0.165489]
      - [0.209249, 0.605304, 0.290378, 0.421407, 0.394798, 0.0998477, 0.312627, 0.394445, 0.360666, 0.631009, 0.493168, 0.200707,
        0.337939, 0.322166, 0.363046, 0.268413]
      - [0.0503369, 0.292245, 0.101478, 0.274148, 0.113876, 0.181365, 0.613478, 0.445208, 0.216453, 0.354194, 0.480437, 0.288392,
        0.185015, 0.242366, 0.221671, 0.384155]
      - [0.584507, 0.287787, 0.664203, 0.179355, 0.305472, 0.474907, 0.50773, 0.258753, 0.265814, 0.148063, 0.196483, 0.0884596,
        0.184093, 0.223536, 0.0777096, 0.217257]
      - [0.36865, 0.0967238, 0.253426, 0.395546, 0.216649, 1.07295, 0.305695, 0.152635, 0.144889, 0.153817, 0.372605, 0.22026,
        0.326198, 0.207273, 0.43254, 0.849328]
      - [0.812746, 0.491049, 0.113768, 0.785727, 0.583757, 0.381297, 0.134495, 0.611273, 0.425585, 0.348466, 0.281425, 0.216551,
        0.312107, 0.336632, 0.492778, 0.214824]
      - [0.271087, 0.408409, 0.514243, 0.290575, 0.575621, 0.159338, 1.43763, 0.503098, 0.210578, 0.464915, 0.106647, 0.0858125,
        0.332199, 0.330387, 0.0620181, 0.22183]
      - [0.102273, 0.368566, 0.0967134, 0.374901, 0.537958, 0.309074, 0.34173, 0.503108, 0.34591, 0.520472, 0.22981, 0.594091,
        0.512073, 0.192777, 0.152778, 0.570605]
      - [0.219078, 0.274661, 0.324965, 0.192696, 0.134228, 0.359808, 0.261937, 0.449597, 0.272715, 0.546386, 0.406379, 0.364704,
        0.669193, 0.474943, 0.309276, 0.395102]
      - [0.0698947, 0.435138, 0.287384, 0.196495, 0.380656, 0.169685, 0.552962, 0.197866, 0.269375, 0.365885, 0.183539, 1.03326,
        0.240825, 0.645379, 0.238656, 0.2369]
      - [0.370222, 0.21532, 0.249673, 0.626509, 0.0666586, 0.258034, 0.481551, 0.548918, 0.27612, 0.263016, 0.479977, 0.340882,
        0.297476, 0.21691, 0.188949, 0.193966]
      - [0.452289, 0.18342, 0.583929, 0.128834, 0.178553, 0.271295, 0.135883, 0.129406, 0.582798, 0.148394, 0.249046, 0.242177,
        0.233101, 0.491372, 0.271146, 0.231219]
      - [0.341018, 0.450983, 0.915811, 0.27962, 0.191103, 0.159522, 0.723572, 0.304559, 0.975596, 0.225076, 0.365502, 0.270516,
        0.443333, 0.164319, 0.361549, 0.400217]
      - [0.28921, 0.353197, 0.143876, 0.295197, 0.571323, 0.302982, 0.325718, 0.183862, 0.452885, 0.721264, 0.131687, 0.30184,
        0.83725, 0.209587, 0.0939091, 0.104288]
      - [0.205083, 0.297537, 0.492638, 0.122325, 0.214134, 0.127231, 0.255446, 0.291512, 0.200838, 0.27489, 0.18777, 0.181626,
        0.324994, 0.503027, 0.267764, 0.150399]
      - [0.543692, 0.278108, 0.109975, 0.363062, 0.539862, 0.514193, 0.214225, 0.460082, 0.345148, 0.282628, 0.588807, 0.323764,
        0.260684, 0.346622, 0.406684, 0.485383]
      - [0.609477, 0.147071, 0.202416, 0.469107, 0.25926, 0.257053, 0.438206, 0.447602, 0.265403, 0.298371, 0.283291, 0.288027,
        0.28096, 0.123575, 0.251854, 0.148313]
      - [0.138656, 0.2645, 0.375312, 0.427806, 0.269574, 0.0974251, 0.169678, 0.340725, 0.251639, 0.325949, 0.348631, 0.34697,
        0.265783, 0.7556, 0.794696, 0.166605]
      - [0.513257, 0.263672, 0.447893, 0.357931, 0.305261, 0.101491, 0.309738, 0.151842, 0.369696, 0.186677, 0.183276, 0.25801,
        0.202692, 0.417169, 0.218449, 0.280048]
      - [0.502972, 0.137219, 0.216302, 0.189906, 0.231275, 0.165841, 0.213501, 0.321041, 0.138412, 0.149813, 0.167565, 0.203859,
        0.626561, 0.181855, 0.590095, 0.281726]
      - [0.475436, 0.313319, 0.510986, 0.228637, 0.151897, 0.519979, 0.190277, 0.374948, 0.144569, 0.30311, 0.41563, 0.200706,
        0.222011, 0.461309, 0.419081, 0.576459]
      - [0.253236, 0.266668, 0.17798, 0.135265, 0.255326, 0.255361, 0.155839, 0.568343, 0.585908, 0.455542, 0.215226, 0.181952,
        0.49183, 0.103499, 0.257724, 0.208081]
      own_frame:
      - [0.00820545, 0.00482464, 0.00458799, 0.00425897, 0.00595265, 0.00733031, 0.00381345, 0.00360593, 0.00562364, 0.00374679,
        0.00517043, 0.00376019, 0.00555994, 0.00513992, 0.00634418, 0.00454256]
      - [0.00490613, 0.00715664, 0.0043175, 0.00630406, 0.0049122, 0.00383251, 0.00467811, 0.00419655, 0.00492459, 0.00447344,
        0.00603558, 0.00490035, 0.00491475, 0.00404546, 0.00467943, 0.00487133]
      - [0.00451468, 0.00423526, 0.0049858, 0.00480951, 0.00453081, 0.00614594, 0.00547544, 0.00513128, 0.00467947, 0.00494239,
        0.00438688, 0.00649716, 0.00597689, 0.00478502, 0.00507816, 0.00665427]
      - [0.00482983, 0.0049673, 0.005165, 0.005074, 0.00591508, 0.00485329, 0.00496919, 0.00587256, 0.00550853, 0.00636686,
        0.00560566, 0.00468105, 0.00462858, 0.00484733, 0.00616004, 0.00541194]
      - [0.00351186, 0.00755844, 0.00406163, 0.00491083, 0.00399833, 0.00579351, 0.00390074, 0.0072303, 0.00392436, 0.00421077,
        0.0047366, 0.00436821, 0.00498973, 0.00525491, 0.00482655, 0.00597343]
      - [0.00537036, 0.00576989, 0.00465484, 0.00343587, 0.00394154, 0.0043459, 0.0048088, 0.00382847, 0.00417862, 0.00470946,
        0.00526403, 0.00507748, 0.00479678, 0.00505542, 0.0035668, 0.00650583]
      - [0.00344668, 0.00527108, 0.00399836, 0.00551269, 0.00539069, 0.0062993, 0.00365158, 0.00363124, 0.00335674, 0.00490518,
        0.00451657, 0.00533453, 0.0057074, 0.00457106, 0.00421889, 0.00771348]
      - [0.00510955, 0.0048488, 0.00385738, 0.00485659, 0.00527064, 0.00532649, 0.00457165, 0.00586016, 0.00407161, 0.00404123,
        0.00492522, 0.00443996, 0.00569863, 0.00589606, 0.00592307, 0.0046835]
      - [0.00387468, 0.00449694, 0.00453281, 0.00502443, 0.00702547, 0.0050795, 0.00756471, 0.00507372, 0.00393444, 0.00428524,
        0.00488671, 0.00442573, 0.0048022, 0.00529485, 0.00629522, 0.00415489]
      - [0.00386716, 0.00569546, 0.00644443, 0.00418163, 0.00483756, 0.00616294, 0.00729876, 0.00478373, 0.00549411, 0.00449468,
        0.00461522, 0.00615526, 0.00446251, 0.00553205, 0.00375877, 0.00575535]
      - [0.00461102, 0.0048192, 0.00515713, 0.00384929, 0.00517462, 0.00433428, 0.00453192, 0.00431224, 0.00569097, 0.00449716,
        0.00631937, 0.00519475, 0.00406783, 0.00483302, 0.00474709, 0.0061923]
      - [0.00399508, 0.0071698, 0.00481002, 0.0061622, 0.00459451, 0.00543394, 0.0075809, 0.00464904, 0.0050458, 0.00599246,
        0.00411945, 0.00537646, 0.00435433, 0.00461779, 0.00569001, 0.00479644]
      - [0.00390769, 0.00457141, 0.00481634, 0.00592647, 0.0042724, 0.00382347, 0.00441296, 0.0065835, 0.00446412, 0.00418646,
        0.00576269, 0.00522306, 0.00404942, 0.00584699, 0.0055903, 0.00428522]
      - [0.00547389, 0.00553763, 0.00516453, 0.00489828, 0.00601997, 0.00492363, 0.00537566, 0.00481649, 0.00524559, 0.00487818,
        0.00459517, 0.0043371, 0.00541342, 0.00545897, 0.00386448, 0.00589829]
      - [0.00397467, 0.00569977, 0.00459275, 0.00465522, 0.00502288, 0.00550579, 0.00691934, 0.004729, 0.00493579, 0.00479635,
        0.00505451, 0.00641533, 0.00496854, 0.00520696, 0.00295891, 0.00442687]
      - [0.00409347, 0.00485884, 0.00458337, 0.00533629, 0.00482101, 0.00488644, 0.00463755, 0.00564359, 0.00550949, 0.0036819,
        0.00368753, 0.00493994, 0.00717324, 0.00427296, 0.00443558, 0.00441279]
      - [0.00474753, 0.00536288, 0.00482962, 0.00455938, 0.00528274, 0.00354446, 0.00463815, 0.00496948, 0.0039019, 0.00752231,
        0.0038426, 0.00537158, 0.00447085, 0.00550759, 0.00397618, 0.00427796]
      - [0.00531605, 0.0052934, 0.00553389, 0.00476967, 0.00463715, 0.0047604, 0.00492918, 0.00415977, 0.00478699, 0.0045759,
        0.00535366, 0.00591501, 0.00637784, 0.00365965, 0.00453647, 0.00564975]
      - [0.00578034, 0.00434835, 0.00426566, 0.00424629, 0.00457063, 0.00491661, 0.00578537, 0.00481316, 0.00457066, 0.00475018,
        0.00333084, 0.00594129, 0.00444916, 0.0037674, 0.00457959, 0.00425706]
      - [0.00431826, 0.0039591, 0.00451591, 0.00524996, 0.00377844, 0.00479219, 0.00512099, 0.00476992, 0.00421891, 0.00587817,
        0.00646748, 0.00451821, 0.00290834, 0.00564563, 0.00493996, 0.00544787]
      - [0.0045027, 0.00739443, 0.00464408, 0.00437511, 0.00475597, 0.00459279, 0.00398291, 0.00443585, 0.00472575, 0.00574619,
        0.00401689, 0.00491936, 0.00454892, 0.00386428, 0.00420584, 0.00424053]
      - [0.00578582, 0.00685367, 0.0058176, 0.00573924, 0.00382565, 0.00520201, 0.00499597, 0.00448627, 0.00459645, 0.00489431,
        0.00379459, 0.00406809, 0.0053569, 0.00504859, 0.00720487, 0.00481562]
      - [0.00413582, 0.00457471, 0.00424197, 0.00555568, 0.00587604, 0.00561303, 0.00517239, 0.00480896, 0.00487145, 0.00472801,
        0.00365286, 0.00632268, 0.00551954, 0.00444948, 0.00462819, 0.00463806]
      - [0.00557322, 0.00352538, 0.00528452, 0.00460492, 0.00576476, 0.00546441, 0.004459, 0.00586525, 0.00451485, 0.00666389,
        0.00404855, 0.00430726, 0.00609678, 0.00521591, 0.0040386, 0.0056894]
      broadcast_anchor:
      - [0.00999943, 0.00600446, 0.00549807, 0.00505929, 0.00713597, 0.00917859, 0.00470649, 0.00445061, 0.00695381, 0.00466036,
        0.00622398, 0.00465254, 0.00678414, 0.00600955, 0.00762423, 0.00567043]
      - [0.00596832, 0.00927373, 0.00556652, 0.00777197, 0.00603085, 0.00465168, 0.00635346, 0.00525484, 0.0061974, 0.00537607,
        0.0073873, 0.00610243, 0.00619219, 0.00536348, 0.00584216, 0.00629397]
      - [0.00546552, 0.00529198, 0.00635328, 0.00624877, 0.00565532, 0.00745464, 0.00736533, 0.00645529, 0.00575216, 0.00638419,
        0.00572101, 0.00819724, 0.00774569, 0.00609204, 0.00622644, 0.00847018]
      - [0.00589196, 0.0063505, 0.00658041, 0.00643748, 0.00741467, 0.0060886, 0.00627148, 0.00705387, 0.00687308, 0.00811072,
        0.00744623, 0.00575839, 0.00570421, 0.00592726, 0.00737434, 0.00677335]
      - [0.00429099, 0.00965855, 0.0050899, 0.00609099, 0.00486646, 0.0071209, 0.00514499, 0.00900849, 0.004795, 0.00536135,
        0.00596529, 0.00563004, 0.00599395, 0.00688036, 0.00594922, 0.00752349]
      - [0.00699217, 0.00712868, 0.006039, 0.00407391, 0.00507423, 0.00550324, 0.00603336, 0.00479113, 0.00537227, 0.00592455,
        0.00650689, 0.00664423, 0.00611278, 0.0063809, 0.00432642, 0.00800925]
      - [0.00463218, 0.0065431, 0.00515483, 0.00697341, 0.00644819, 0.00882767, 0.00477138, 0.00436961, 0.00423859, 0.00586037,
        0.00555502, 0.00656118, 0.00742564, 0.0058199, 0.00554394, 0.0100472]
      - [0.00668619, 0.00628522, 0.00483437, 0.00679877, 0.0069436, 0.00667786, 0.00542707, 0.00782753, 0.0048181, 0.00478154,
        0.00613629, 0.00559071, 0.00692623, 0.00747642, 0.00766558, 0.00608871]
      - [0.0049458, 0.00574164, 0.00583942, 0.00653796, 0.00892655, 0.00607829, 0.0109567, 0.00672066, 0.00487704, 0.00558832,
        0.0059884, 0.00532596, 0.00590712, 0.00642587, 0.00762462, 0.00499194]
      - [0.00472681, 0.00702792, 0.00825011, 0.00534438, 0.00620322, 0.0075752, 0.00922851, 0.00618125, 0.00678687, 0.0058233,
        0.00581091, 0.00789899, 0.00575855, 0.00707955, 0.00486337, 0.00715809]
      - [0.00588196, 0.00609315, 0.00631053, 0.00473542, 0.00621403, 0.0053551, 0.0056941, 0.00551448, 0.00691477, 0.00574732,
        0.00784736, 0.00673924, 0.00558156, 0.006081, 0.00613464, 0.00768096]
      - [0.00491146, 0.00933429, 0.00602068, 0.00756804, 0.00584939, 0.00673883, 0.0105258, 0.00562765, 0.00624273, 0.00762526,
        0.00511867, 0.00766639, 0.00525938, 0.00638977, 0.00711686, 0.00604888]
      - [0.00506085, 0.00574213, 0.00613632, 0.00768226, 0.00522409, 0.00475458, 0.00559959, 0.0083935, 0.00535468, 0.00515088,
        0.00722718, 0.00643894, 0.0053232, 0.00721513, 0.00695731, 0.00551131]
      - [0.00659826, 0.00654706, 0.00650877, 0.0058895, 0.00711519, 0.00618086, 0.00675933, 0.00612246, 0.00674849, 0.00613542,
        0.00617758, 0.00519696, 0.00669232, 0.0068893, 0.00494582, 0.00729625]
      - [0.00491159, 0.00701811, 0.00647428, 0.0058887, 0.00607929, 0.00657052, 0.00881926, 0.00583836, 0.00715445, 0.00602252,
        0.00646872, 0.00772888, 0.00667136, 0.00650089, 0.00386331, 0.00579527]
      - [0.00495958, 0.00589977, 0.00562448, 0.00666254, 0.00626636, 0.0063536, 0.00602961, 0.00696952, 0.00702143, 0.00515727,
        0.00451176, 0.00613017, 0.00905661, 0.00512218, 0.00543351, 0.00561418]
      - [0.00596788, 0.00685768, 0.00591066, 0.00577861, 0.00632827, 0.00431843, 0.00551494, 0.00600601, 0.00467466, 0.00964651,
        0.00486779, 0.00648254, 0.00542004, 0.00696327, 0.00475045, 0.00530946]
      - [0.00666134, 0.00640771, 0.00708988, 0.00579708, 0.00584465, 0.00596819, 0.00607781, 0.00521566, 0.00601862, 0.0058108,
        0.00699925, 0.00711667, 0.00777956, 0.00444481, 0.0057056, 0.00695877]
      - [0.00738277, 0.0054258, 0.00535731, 0.00542032, 0.00575485, 0.00617595, 0.00741995, 0.00605291, 0.00571434, 0.00585688,
        0.00417725, 0.00734577, 0.00574551, 0.0047126, 0.00570482, 0.00527856]
      - [0.00546276, 0.00494108, 0.00559003, 0.00691735, 0.00468615, 0.00586942, 0.00649435, 0.00618073, 0.0054389, 0.00727092,
        0.00797731, 0.00560355, 0.00372903, 0.0076073, 0.00648857, 0.00664572]
      - [0.00591474, 0.0093852, 0.00611978, 0.00541802, 0.00607523, 0.00552825, 0.00514443, 0.00554958, 0.00602805, 0.00714202,
        0.0049083, 0.00620692, 0.00581648, 0.00504316, 0.00527814, 0.00547674]
      - [0.00721107, 0.00821221, 0.00710939, 0.00703442, 0.004754, 0.00643628, 0.00616991, 0.005512, 0.00596826, 0.00620883,
        0.00478593, 0.00503995, 0.00711319, 0.00614579, 0.00901648, 0.00602558]
      - [0.00534246, 0.00574661, 0.00535223, 0.00683751, 0.00730486, 0.00732067, 0.00623579, 0.0058946, 0.00587998, 0.00555303,
        0.00482267, 0.00751704, 0.00692636, 0.0058453, 0.00609797, 0.00628782]
      - [0.00697597, 0.00455274, 0.00664817, 0.00558271, 0.00738043, 0.0068872, 0.00538755, 0.00737126, 0.00592665, 0.00844488,
        0.00495679, 0.00529218, 0.00759504, 0.00609156, 0.00501171, 0.00717949]
