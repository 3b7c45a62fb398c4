"""--plot: chosen columns of results.csv against one grid parameter, a line per value of the
other grid parameters (and per input pair when there are several), into a PNG."""

import itertools

from . import SweepError


def _numeric(values):
    try:
        [float(v) for v in values]
        return True
    except (TypeError, ValueError):
        return False


def plot(csv_path, png_path, ys, x, grid, several_inputs):
    """grid: {name: [value as report.json records it, ...]}, in the sweep's order. Returns what
    the plot could not show, one line each (no point ran ok: no plot is written; a column with
    no value in any ok row: an empty panel)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    df = pd.read_csv(csv_path)
    missing = [y for y in ys if y not in df.columns]
    if missing:
        raise SweepError(f"--plot {missing[0]}: results.csv has no such column")
    ok = df[df["status"] == "ok"]
    if ok.empty:
        return ["no point ran ok: nothing to plot, no plot written"]
    notes = [f"{y}: no value in any point that ran ok (an empty panel)" for y in ys if ok[y].isna().all()]
    others = [n for n in grid if n != x] + (["input"] if several_inputs else [])
    xs = grid[x]  # the values report.json records, in the grid's order
    numeric = _numeric(xs) and not any(isinstance(v, bool) for v in xs)
    position = {str(v): i for i, v in enumerate(xs)}  # when they are not numbers

    fig, axes = plt.subplots(len(ys), 1, figsize=(7, 2.4 * len(ys) + 0.8), sharex=True, squeeze=False)
    if not others:
        groups = [((), ok)]
    else:  # one grouper alone gives its values, not tuples
        groups = ok.groupby(others if len(others) > 1 else others[0], sort=False)
    markers = itertools.cycle("osD^v<>ph")
    tails = [n.split(".")[-1] for n in others]  # short labels, when the tails tell the names apart
    names = dict(zip(others, tails if len(set(tails)) == len(tails) else others))
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        label = ", ".join(f"{names[n]}={v}" for n, v in zip(others, key)) or None
        g = g.assign(_x=[float(v) if numeric else position[str(v)] for v in g[x]]).sort_values("_x")
        marker = next(markers)
        for ax, y in zip(axes[:, 0], ys):
            values = g[y].map(lambda v: {True: 1, False: 0, "true": 1, "false": 0}.get(v, v))
            ax.plot(g["_x"], pd.to_numeric(values, errors="coerce"), marker=marker, label=label)
    for ax, y in zip(axes[:, 0], ys):
        limit = y[: -len("_used")] + "_available" if y.endswith("_used") else None
        if limit in ok.columns and ok[limit].nunique() == 1:  # what the device has, to see what fits
            level = float(ok[limit].iloc[0])
            ax.axhline(level, color="grey", linestyle="--")
            ax.annotate(f"{limit} {level:g}", (1, level), xycoords=("axes fraction", "data"), ha="right",
                        va="top", fontsize="small", color="grey")
        ax.set_ylabel(y)
        ax.grid(True, alpha=0.3)
    bottom = axes[-1, 0]
    bottom.set_xlabel(x)
    if not numeric:
        bottom.set_xticks(range(len(xs)), [str(v) for v in xs])
    if others:  # one legend for all panels, above them
        axes[0, 0].legend(loc="lower left", bbox_to_anchor=(0, 1.02), ncol=2,
                          fontsize="small", frameon=False)
    fig.tight_layout()
    fig.savefig(png_path, dpi=80, bbox_inches="tight")
    plt.close(fig)
    return notes

