saf3r_profile: 1
model: {adapter: da3, name: da3-giant, num_layers: 14, num_heads: 24}
kernels:
  own_frame: {kind: own_frame}
  stride-s128: {kind: stride, stride: 128, offset: 0, keep_special: true, keep_anchor: true}
  qprobe_topk-s128-no_special-no_anchor: {kind: qprobe_topk, topk: null, stride: 128, keep_special: false, keep_anchor: false}
  anchor_frame-no_special: {kind: anchor_frame, keep_special: false}
  dino_topk-block-qk-no_special: {kind: dino_topk, topk: 4, mode: block, block: 64, source: qk, special_stride: 1, keep_special: false}
  qprobe_topk-s4-no_special-no_anchor: {kind: qprobe_topk, topk: null, stride: 4, keep_special: false, keep_anchor: false}
  stride-s4: {kind: stride, stride: 4, offset: 0, keep_special: true, keep_anchor: true}
  qprobe_topk-s8-no_special-no_anchor: {kind: qprobe_topk, topk: null, stride: 8, keep_special: false, keep_anchor: false}
layers:
  0: [own_frame, stride-s128, stride-s128, stride-s128, own_frame, stride-s128, qprobe_topk-s128-no_special-no_anchor, own_frame,
    anchor_frame-no_special, stride-s128, stride-s128, stride-s128, stride-s128, qprobe_topk-s128-no_special-no_anchor, stride-s128,
    qprobe_topk-s128-no_special-no_anchor, stride-s128, stride-s128, anchor_frame-no_special, stride-s128, qprobe_topk-s128-no_special-no_anchor,
    own_frame, own_frame, dino_topk-block-qk-no_special]
  1: [dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, stride-s128, own_frame, stride-s128, stride-s128, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, stride-s128, stride-s128, dino_topk-block-qk-no_special, stride-s128, stride-s128, dino_topk-block-qk-no_special,
    qprobe_topk-s128-no_special-no_anchor, qprobe_topk-s128-no_special-no_anchor, qprobe_topk-s128-no_special-no_anchor, stride-s128,
    qprobe_topk-s128-no_special-no_anchor, dino_topk-block-qk-no_special, stride-s128, stride-s128, dino_topk-block-qk-no_special,
    stride-s128]
  2: [dino_topk-block-qk-no_special, stride-s128, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special,
    stride-s128, qprobe_topk-s128-no_special-no_anchor, qprobe_topk-s128-no_special-no_anchor, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, stride-s128, dino_topk-block-qk-no_special,
    stride-s128, own_frame, stride-s128, stride-s128, stride-s128, stride-s128, stride-s128, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, stride-s128]
  3: [own_frame, qprobe_topk-s128-no_special-no_anchor, stride-s128, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, stride-s128, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, qprobe_topk-s128-no_special-no_anchor, qprobe_topk-s128-no_special-no_anchor, dino_topk-block-qk-no_special,
    qprobe_topk-s128-no_special-no_anchor, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, qprobe_topk-s128-no_special-no_anchor, stride-s128, stride-s128,
    dino_topk-block-qk-no_special]
  4: [qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor]
  5: [stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4, dino_topk-block-qk-no_special,
    dino_topk-block-qk-no_special, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4]
  6: [stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4,
    stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, dino_topk-block-qk-no_special, stride-s4, stride-s4, stride-s4,
    qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special, qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4,
    dino_topk-block-qk-no_special]
  7: [stride-s4, stride-s4, stride-s4, stride-s4, stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special,
    stride-s4, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special,
    stride-s4]
  8: [qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special, dino_topk-block-qk-no_special, stride-s4, stride-s4,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor]
  9: [qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, dino_topk-block-qk-no_special, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4,
    stride-s4, dino_topk-block-qk-no_special]
  10: [qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4, stride-s4, dino_topk-block-qk-no_special,
    qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    stride-s4, stride-s4, dino_topk-block-qk-no_special, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor]
  11: [qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor]
  12: [qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4,
    stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, dino_topk-block-qk-no_special,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s8-no_special-no_anchor]
  13: [qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, stride-s4,
    qprobe_topk-s4-no_special-no_anchor, stride-s4, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor,
    qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor, qprobe_topk-s4-no_special-no_anchor]
provenance:
  made_by: import of an original SAF3R profile
  saf3r_version: 0.1.0
  created: '2026-12-22T10:26:50+00:00'
  source: .upstream/seed-profiles/da3-giant.json
  dino_block_profile: {block: 64, heads_switched: 53}
