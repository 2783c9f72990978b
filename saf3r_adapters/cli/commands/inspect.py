"""``saf3r inspect``: a profile's kernel per layer and head, its sparsity, and the search's per-head NMSE."""
from __future__ import annotations

from saf3r_adapters.core.kind_style import kind_code, kind_colour, kind_is_dark

NAME = "inspect"
HELP = ("show a profile: the kernel of every global layer and head, the overall sparsity at a stated layout and, "
        "for profiles made by `saf3r profile`, the per-head NMSE of the chosen and baseline kernels")


def add_arguments(parser) -> None:
    parser.add_argument("profile", metavar="PROFILE", help="a profile file (YAML, or original SAF3R JSON) or name")
    parser.add_argument("--png", metavar="FILE", help="also draw the layer x head grid coloured by kernel kind "
                                                      "(created with its parent folders)")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing --png file (never one of the inputs)")
    parser.add_argument("--frames", type=int, default=None,
                        help="layout for the sparsity: frames (default: the search's calibration layout, else 128)")
    parser.add_argument("--grid", type=int, nargs=2, default=None, metavar=("ROWS", "COLS"),
                        help="layout for the sparsity: patch grid (default: the search's, else 37 37)")
    parser.add_argument("--special", type=int, default=None,
                        help="layout for the sparsity: special tokens per frame (default: the search's, else 1)")


def run(args) -> int:
    from saf3r_adapters.core.loading import load_profile

    from saf3r_adapters.running.outputs import output_file

    profile = load_profile(args.profile)
    layout, source = stated_layout(profile, args.frames, args.grid, args.special)
    print(report(profile, layout, source))
    if args.png:
        with output_file(args.png, args.overwrite, inputs=[args.profile], option="--png") as temp:
            draw(profile, temp)
        print(f"wrote {args.png}")
    return 0


def model_reference_layout(profile):
    """128 frames at the model's reference input size (its adapter's ``reference_layout``) where the adapter and
    its upstream package are installed, else a generic layout (128 frames, 37×37 patches, 1 special token)."""
    from saf3r_kernels import TokenLayout

    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.core.registry import get_registry

    adapter = get_registry().adapters.get(profile.adapter)
    if adapter is not None and profile.model in adapter.reference_image_hw:
        try:
            adapter.require_upstream()
            h, w = adapter.reference_image_hw[profile.model]
            return adapter.reference_layout(profile.model, 128), f"128 frames of {h}x{w} ({profile.model}'s input)"
        except Saf3rError:
            pass
    return TokenLayout(128, (37, 37), special_before=1), f"a generic layout (no reference input of {profile.model} here)"


def stated_layout(profile, frames, grid, special):
    """The layout the sparsity is stated at, and where it comes from."""
    from saf3r_kernels import TokenLayout

    from saf3r_adapters.core.errors import Saf3rError
    from saf3r_adapters.profiling.profiler import layout_from_dict

    search_layout = (profile.search or {}).get("layout")
    if search_layout:
        base, source = layout_from_dict(search_layout), "the calibration layout"
    else:
        base, source = model_reference_layout(profile)
    if frames is None and grid is None and special is None:
        return base, source
    try:
        layout = TokenLayout(frames if frames is not None else base.num_frames,
                             tuple(grid) if grid is not None else base.grid,
                             special_before=special if special is not None else base.special_per_frame,
                             global_tokens=base.global_tokens)
    except ValueError as exc:
        raise Saf3rError(f"inspect: {exc}") from None
    return layout, "the layout given"


def code(spec) -> str:
    """Short name of a kernel for the tables, e.g. ``S14`` (stride 14), ``Q28``, ``Qk100``, ``D4`` / ``D4qk`` /
    ``D4b`` (block mode), ``anchor``; ``-a`` / ``-s``: the anchor frame / special tokens are not kept."""
    params = spec.params()
    short = kind_code(spec.kind)
    if spec.kind in ("stride", "qprobe_topk"):
        short += str(params["stride"]) if params.get("stride") else f"k{params['topk']}"
    elif spec.kind == "dino_topk":
        short += f"{params['topk']}{'qk' if params['source'] == 'qk' else ''}{'b' if params['mode'] == 'block' else ''}"
    return short + ("-a" if params.get("keep_anchor") is False else "") + (
        "-s" if params.get("keep_special") is False else "")


def _table(rows: list[list[str]], header: list[str], first: str = "layer") -> str:
    cells = [[first, *header]] + [[str(i), *row] for i, row in enumerate(rows)]
    widths = [max(len(r[c]) for r in cells) for c in range(len(cells[0]))]
    return "\n".join("  ".join(cell.rjust(w) for cell, w in zip(r, widths)) for r in cells)


def report(profile, layout, layout_source: str) -> str:
    """The text ``saf3r inspect`` prints."""
    head_dim = profile.resolved_head_dim()
    lines = [
        f"profile: {profile.model} (adapter {profile.adapter}), {profile.num_layers} global layers x "
        f"{profile.num_heads} heads" + (f", head_dim {profile.head_dim}" if profile.head_dim else ""),
        f"sparsity {profile.sparsity(layout, head_dim):.4f} at {layout_source}: {layout.num_frames} frames, grid "
        f"{layout.grid[0]}x{layout.grid[1]}, {layout.special_per_frame} special token(s) per frame"
        + ("" if profile.head_dim else f" (head_dim assumed {head_dim})"),
        *weights_lines(profile.provenance or {}),
        "",
        "kernels:",
    ]
    labels = {}
    for heads in profile.layers:
        for spec in heads:
            labels.setdefault(code(spec), set()).add(spec.label)
    counts = profile.counts()
    for short, names in sorted(labels.items()):
        for name in sorted(names):
            lines.append(f"  {short:>8} = {name} ({counts[name]} heads)")
    header = [f"h{h}" for h in range(profile.num_heads)]
    lines += ["", _table([[code(s) for s in heads] for heads in profile.layers], header)]
    search = profile.search or {}
    nmse = search.get("nmse") or {}
    if "chosen" in nmse and "baseline" in nmse:
        lines += [
            "",
            f"search: target sparsity {search.get('sparsity_target')}, baseline {search.get('baseline')}, "
            f"{search.get('metric', 'nmse')}",
            f"calibration: {(search.get('calibration') or {}).get('description', '?')}",
            *cost_lines(search),
            "",
            "per-head NMSE, chosen / baseline:",
            _table([[f"{c:.2g}/{b:.2g}" for c, b in zip(ch, ba)] for ch, ba in zip(nmse["chosen"], nmse["baseline"])],
                   header),
            "",
            "mean NMSE per layer, chosen / baseline:",
        ]
        for layer, (ch, ba) in enumerate(zip(nmse["chosen"], nmse["baseline"])):
            lines.append(f"  {layer:>3}  {sum(ch) / len(ch):.3g} / {sum(ba) / len(ba):.3g}")
    return "\n".join(lines)


def cost_lines(search) -> list[str]:
    """The search's budget, both costs of the profile and of the baseline (FLOPs; estimated time where a latency
    table was available), the kernels the budget left out, and how many heads were chosen for which reason."""
    import collections

    cost = search.get("cost")
    if not cost:
        return []
    unit = "of dense at the calibration layout"
    lines = [f"budget: {search.get('budget', 'flops')}; FLOPs {cost['flops']['profile']:.4g} {unit} "
             f"(baseline {cost['flops']['baseline']:.4g})"]
    timing = cost.get("time")
    if timing:
        lines.append(f"estimated time {timing['profile']:.4g} {unit} (baseline {timing['baseline']:.4g}; DINO index "
                     f"builds {timing['index_builds']:.4g}), latency table {timing['latency_table']}")
    else:
        lines.append("estimated time: none (no latency table was available when the profile was made)")
    measured = cost.get("measured")
    if measured:
        lines.append(f"measured global attention: {measured['profile']:.4g} s (baseline {measured['baseline']:.4g} s, "
                     f"ratio {measured['ratio']}) on {measured['device']}")
    over = search.get("over_budget")
    if over:  # e.g. every DINO Top-K under a GPU's time budget: the user should see what was never a candidate
        lines.append(f"left out, over the {search.get('budget', 'flops')} budget: {', '.join(over)}")
    reasons = (search.get("choice") or {}).get("reason")
    if reasons:
        counts = collections.Counter(r for row in reasons for r in row)
        lines.append("choices: " + ", ".join(f"{reason} {count}" for reason, count in sorted(counts.items())))
    return lines


def weights_lines(provenance: dict) -> list[str]:
    """What the provenance says about the weights the profile was searched with (none for hand-made profiles)."""
    weights = provenance.get("weights")
    if weights is None:
        return []
    if weights == "random" or provenance.get("pretrained") is False:
        seed = provenance.get("seed")
        return [f"searched on RANDOM-INIT weights{f' (seed {seed})' if seed is not None else ''}, not the "
                "published model: the heads chosen say little about the trained model's"]
    return [f"searched on weights {weights}"]


def draw(profile, path) -> None:
    """PNG of the layer × head grid coloured by kernel kind, each cell labelled with its short code."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    kinds = sorted({spec.kind for heads in profile.layers for spec in heads})
    index = {kind: i for i, kind in enumerate(kinds)}
    grid = [[index[spec.kind] for spec in heads] for heads in profile.layers]
    colours = [kind_colour(kind) for kind in kinds]
    fig, ax = plt.subplots(figsize=(max(4.0, 0.5 * profile.num_heads + 2.5), max(3.0, 0.35 * profile.num_layers + 1.5)))
    ax.imshow(grid, cmap=ListedColormap(colours), vmin=-0.5, vmax=len(kinds) - 0.5, aspect="auto")
    for layer, heads in enumerate(profile.layers):
        for head, spec in enumerate(heads):
            ax.text(head, layer, code(spec), ha="center", va="center", fontsize=6,
                    color="white" if kind_is_dark(spec.kind) else "black")
    ax.set_xlabel("head")
    ax.set_ylabel("global layer")
    ax.set_xticks(range(profile.num_heads))
    ax.set_yticks(range(profile.num_layers))
    ax.set_title(f"{profile.model}: kernel per head")
    ax.legend(handles=[Patch(color=c, label=k) for k, c in zip(kinds, colours)], loc="upper left",
              bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
