"""TokenLayout: sequence positions of frames, patches, special and global tokens, checked position by position."""
import pytest
import torch

from saf3r_kernels import TokenLayout

LAYOUTS = [
    TokenLayout(1, (2, 3)),
    TokenLayout(3, (3, 4), special_before=5),  # VGGT-like
    TokenLayout(4, (2, 5), special_before=1, anchor_frame=3),  # DA3-like
    TokenLayout(3, (4, 2), special_after=1, global_tokens=1, anchor_frame=2),  # MapAnything-like
    TokenLayout(2, (3, 3), special_before=2, special_after=1, global_tokens=2, anchor_frame=1),
]


def roles(lay: TokenLayout) -> list[tuple[str, int, int]]:
    """``(role, frame, patch)`` for every sequence position, written out from the layout definition."""
    out = []
    for frame in range(lay.num_frames):
        out += [("special", frame, -1)] * lay.special_before
        out += [("patch", frame, p) for p in range(lay.grid[0] * lay.grid[1])]
        out += [("special", frame, -1)] * lay.special_after
    return out + [("global", -1, -1)] * lay.global_tokens


@pytest.mark.parametrize("lay", LAYOUTS, ids=str)
def test_positions(lay):
    seq = roles(lay)
    assert lay.num_tokens == len(seq)
    assert lay.num_patches == lay.grid[0] * lay.grid[1]
    assert lay.num_special == sum(role != "patch" for role, _, _ in seq)
    assert lay.tokens_per_frame == lay.special_per_frame + lay.num_patches
    patches = [[i for i, (role, f, _) in enumerate(seq) if role == "patch" and f == frame]
               for frame in range(lay.num_frames)]
    assert lay.patch_index().tolist() == patches
    assert lay.special_index().tolist() == [i for i, (role, _, _) in enumerate(seq) if role != "patch"]
    assert lay.is_patch().tolist() == [role == "patch" for role, _, _ in seq]
    for frame in range(lay.num_frames):
        start, stop = lay.frame_range(frame)
        assert [i for i, (_, f, _) in enumerate(seq) if f == frame] == list(range(start, stop))
    assert lay.anchor_index().tolist() == [i for i, (_, f, _) in enumerate(seq) if f == lay.anchor_frame]


def test_device_argument_and_dtype():
    lay = LAYOUTS[1]
    for index in (lay.patch_index("cpu"), lay.special_index("cpu"), lay.anchor_index("cpu")):
        assert index.dtype == torch.long and index.device.type == "cpu"


def test_grid_is_normalised_and_hashable():
    a, b = TokenLayout(2, [3, 4]), TokenLayout(2, (3, 4))
    assert a == b and hash(a) == hash(b) and a.grid == (3, 4)


@pytest.mark.parametrize("kwargs, message", [
    (dict(num_frames=0, grid=(2, 2)), "num_frames must be >= 1"),
    (dict(num_frames=2, grid=(0, 2)), "grid must be two positive ints"),
    (dict(num_frames=2, grid=(2, 2, 2)), "grid must be two positive ints"),
    (dict(num_frames=2, grid=(2, 2), special_before=-1), "special_before must be >= 0, got -1"),
    (dict(num_frames=2, grid=(2, 2), special_after=-2), "special_after must be >= 0, got -2"),
    (dict(num_frames=2, grid=(2, 2), global_tokens=-1), "global_tokens must be >= 0, got -1"),
    (dict(num_frames=2, grid=(2, 2), anchor_frame=2), "anchor_frame 2 outside 0..1"),
    (dict(num_frames=2, grid=(2, 2), anchor_frame=-1), "anchor_frame -1 outside 0..1"),
])
def test_invalid_layouts(kwargs, message):
    with pytest.raises(ValueError, match=message):
        TokenLayout(**kwargs)


@pytest.mark.parametrize("size, tile_hw", [(64, (8, 8)), (16, (4, 4)), (32, (4, 8)), (2, (1, 2))])
def test_patch_groups_are_spatial_tiles_of_one_frame(size, tile_hw):
    layout = TokenLayout(num_frames=2, grid=(16, 16))
    groups = layout.patch_groups(size)
    assert groups.shape == (2 * 256 // size, size)
    frame, patch = groups // 256, groups % 256
    rows, cols = patch // 16, patch % 16
    assert (frame.amax(1) == frame.amin(1)).all()
    assert (rows.amax(1) - rows.amin(1) == tile_hw[0] - 1).all()
    assert (cols.amax(1) - cols.amin(1) == tile_hw[1] - 1).all()
    assert torch.equal(groups.flatten().sort().values, torch.arange(512))  # every patch in exactly one group


def test_patch_groups_pad_the_last_group_of_each_frame():
    layout = TokenLayout(num_frames=3, grid=(5, 7))  # 35 patches: a ragged grid for 4×4 tiles
    groups = layout.patch_groups(16)
    assert groups.shape == (9, 16)
    assert ((groups == -1).sum(1) == torch.tensor([0, 0, 13] * 3)).all()
    kept = groups[groups >= 0]
    assert torch.equal(kept.sort().values, torch.arange(105))
    frame = torch.where(groups >= 0, groups // 35, torch.arange(3).repeat_interleave(3).view(9, 1))
    assert (frame.view(3, 3, 16) == torch.arange(3).view(3, 1, 1)).all()  # frame-major
    with pytest.raises(ValueError, match="size must be >= 1, got 0"):
        layout.patch_groups(0)
