"""mocomp.sweep.plot: a sweep's figure against each swept parameter, per mode (median over the
seeds, and the worst), and the table of the best settings.

``python -m mocomp.sweep.plot DIR [--figure tool_error_mm.rms]`` writes ``DIR/sweep_PARAM.png``
per parameter and ``DIR/best_settings.md``.
"""
import argparse
import itertools
import pathlib
import sys

from mocomp.sweep import parameter_names


def _cells(table, names):
    """Median and worst of `figure` over seeds per (scenario, mode, parameters)."""
    return table.groupby(["scenario", "mode", *names], dropna=False, sort=True)


def best_settings(out, figure="tool_error_mm.rms", top=10):
    """The settings with the smallest median of `figure` over seeds, per scenario and mode, as a
    pandas.DataFrame (columns: scenario, mode, the parameters, median, worst, seeds)."""
    import pandas as pd

    table = pd.read_parquet(pathlib.Path(out) / "runs.parquet")
    table = table[table["error"] == ""]
    names = parameter_names(out)
    g = _cells(table, names)[figure]
    cells = g.agg(median="median", worst="max", seeds="count").reset_index()
    return (cells.sort_values(["scenario", "mode", "median"])
            .groupby(["scenario", "mode"], sort=False).head(top).reset_index(drop=True))


def plot_sweep(out, figure="tool_error_mm.rms"):
    """Writes the plots and the best-settings table of the sweep in `out`; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    out = pathlib.Path(out)
    table = pd.read_parquet(out / "runs.parquet")
    table = table[table["error"] == ""]
    names = parameter_names(out)
    written = []
    scenarios = sorted(table["scenario"].unique())
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for p in names or [None]:
        others = [n for n in names if n != p]
        fig, axes = plt.subplots(1, len(scenarios), figsize=(6.4 * len(scenarios), 4.2),
                                 squeeze=False)
        for ax, scenario in zip(axes[0], scenarios):
            t = table[table["scenario"] == scenario]
            style = itertools.cycle(colors)
            for keys, group in t.groupby(["mode", *others], sort=True):
                keys = keys if isinstance(keys, tuple) else (keys,)
                label = ", ".join([keys[0]] + [f"{n}={v}" for n, v in zip(others, keys[1:])])
                color = next(style)
                if p is None:
                    s = group[figure]
                    ax.bar(label, s.median(), color=color)
                    ax.plot([label], [s.max()], "v", color=color)
                    continue
                s = group.groupby(p)[figure]
                x = s.median().index.to_numpy()
                ax.plot(x, s.median().to_numpy(), "o-", color=color, label=label)
                ax.plot(x, s.max().to_numpy(), "v--", color=color, alpha=0.6)
            name = pathlib.Path(scenario).name if scenario != "default" else "default scenario"
            seeds = t["seed"].nunique()
            ax.set_title(f"{name}: median over {seeds} seeds (solid), worst (dashed)", fontsize=9)
            ax.set_xlabel(p or "mode")
            ax.set_ylabel(figure)
            ax.grid(alpha=0.3)
            if p is not None:
                ax.legend(fontsize=7)
        fig.tight_layout()
        path = out / f"sweep_{p or 'modes'}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    best = best_settings(out, figure)
    path = out / "best_settings.md"
    cols = ["scenario", "mode", *names, "median", "worst", "seeds"]
    lines = [f"# Best settings by the median of {figure} over seeds", "",
             "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in best.iterrows():
        cells = [str(r[c]) if c not in ("median", "worst") else f"{r[c]:.4f}" for c in cols]
        lines.append("| " + " | ".join(cells) + " |")
    path.write_text("\n".join(lines) + "\n")
    written.append(path)
    return written


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m mocomp.sweep.plot", description=__doc__)
    p.add_argument("out", help="a sweep's output folder")
    p.add_argument("--figure", default="tool_error_mm.rms", help="the column to plot")
    a = p.parse_args(argv)
    for path in plot_sweep(a.out, a.figure):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
