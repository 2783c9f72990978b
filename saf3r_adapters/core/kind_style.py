"""How kernel kinds are drawn: one short code and one colour per built-in kind, for ``saf3r inspect`` (table and
PNG) and the run report alike. Kinds a plugin adds show their kind name in grey."""
from __future__ import annotations

# Short codes for the layer × head tables.
KIND_CODES = {"dense": "dense", "skip": "skip", "stride": "S", "qprobe_topk": "Q", "dino_topk": "D",
              "anchor_frame": "anchor", "own_frame": "frame", "broadcast_anchor": "bcast"}
# A categorical palette (seaborn "deep"); skip is white: nothing is computed.
KIND_COLOURS = {"dense": "#4d4d4d", "skip": "#ffffff", "stride": "#4c72b0", "qprobe_topk": "#55a868",
                "dino_topk": "#c44e52", "anchor_frame": "#8172b2", "own_frame": "#ccb974",
                "broadcast_anchor": "#64b5cd"}
UNKNOWN_KIND_COLOUR = "#bbbbbb"
# Kinds whose colour is dark enough for white labels.
DARK_KINDS = frozenset({"dense", "stride", "dino_topk", "anchor_frame"})


def kind_colour(kind: str) -> str:
    return KIND_COLOURS.get(kind, UNKNOWN_KIND_COLOUR)
