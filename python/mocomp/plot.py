"""Figures in the style of the paper (Tobergte et al.), as PNG files.

    python -m mocomp.plot task-space RUN_DIR

reads the time series that `mocomp simulate --experiment task-space` wrote into RUN_DIR and
writes fig4_task_space.png (the response to the commanded move, Fig. 4) and
fig5_<speed>_errors.png (position and orientation errors without and with the observer, and
the correction matrix, Fig. 5).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Reads a CSV with a header into a dict of numpy columns."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header, body = rows[0], rows[1:]
    try:
        data = np.array(body, dtype=float)
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None
    if data.ndim != 2 or data.shape[1] != len(header):
        raise ValueError(f"{path}: {len(header)} columns expected")
    return {name: data[:, i] for i, name in enumerate(header)}


def _xyz(ax, t, d, prefix, unit):
    for axis, style in zip("xyz", ("-", "-.", "--")):
        ax.plot(t, d[f"{prefix}{axis}_{unit}"], style, label=axis, lw=1)
    ax.grid(alpha=0.3)


def _rot(ax, t, d, prefix):
    for axis, style in zip("xyz", ("-", "-.", "--")):
        ax.plot(t, d[f"{prefix}r{axis}_deg"], style, label=f"about {axis}", lw=1)
    ax.grid(alpha=0.3)


def task_space(run_dir):
    runs = {}
    for speed in ("slow", "fast"):
        for obs in ("no_observer", "observer"):
            runs[speed, obs] = read_csv(os.path.join(run_dir, f"{speed}_{obs}.csv"))
    summary = {}
    spath = os.path.join(run_dir, "summary.json")
    if os.path.exists(spath):
        with open(spath) as f:
            summary = json.load(f)

    # Fig. 4: position along the move direction (the largest displacement), desired and true.
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for row, speed in enumerate(("slow", "fast")):
        d0 = runs[speed, "no_observer"]
        disp = np.stack([d0[f"des_{a}_m"] - d0[f"des_{a}_m"][0] for a in "xyz"])
        k = int(np.argmax(np.abs(disp[:, -1])))
        a = "xyz"[k]
        ref = d0[f"des_{a}_m"][0]
        for col in range(2):
            ax = axes[row, col]
            ax.plot(d0["t_s"], 1e3 * (d0[f"des_{a}_m"] - ref), "-", color="k", lw=1.2,
                    label="desired")
            for obs, style in (("no_observer", "-."), ("observer", "--")):
                d = runs[speed, obs]
                ax.plot(d["t_s"], 1e3 * (d[f"true_{a}_m"] - ref), style, lw=1.2,
                        label=obs.replace("_", " "))
            ax.set_ylabel(f"W {a} [mm]")
            ax.grid(alpha=0.3)
        t_end = d0["t_s"][np.nonzero(np.abs(np.diff(d0[f"des_{a}_m"])) > 0)[0][-1] + 1]
        end = 1e3 * (d0[f"des_{a}_m"][-1] - ref)
        axes[row, 1].set_xlim(t_end - 0.3 * (1 if speed == "fast" else 3), t_end + 1.5)
        axes[row, 1].set_ylim(end - 2.0, end + 2.0)
        axes[row, 0].set_title(f"{speed} move")
        axes[row, 1].set_title("convergence zone")
    axes[0, 0].legend(loc="lower right")
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("Response to an interpolated position command (cf. paper Fig. 4)")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "fig4_task_space.png"), dpi=110)
    plt.close(fig)

    # Fig. 5: errors without and with the observer, and the correction matrix.
    for speed in ("slow", "fast"):
        fig, axes = plt.subplots(3, 2, figsize=(11, 9), sharex=True)
        for row, obs in enumerate(("no_observer", "observer")):
            d = runs[speed, obs]
            _xyz(axes[row, 0], d["t_s"], d, "err_", "mm")
            axes[row, 0].set_ylabel(f"position error [mm]\n{obs.replace('_', ' ')}")
            _rot(axes[row, 1], d["t_s"], d, "err_")
            axes[row, 1].set_ylabel("orientation error [deg]")
        d = runs[speed, "observer"]
        _xyz(axes[2, 0], d["t_s"], d, "corr_", "mm")
        axes[2, 0].set_ylabel("correction B_T_Bk [mm]")
        _rot(axes[2, 1], d["t_s"], d, "corr_")
        axes[2, 1].set_ylabel("correction B_T_Bk [deg]")
        axes[0, 0].legend(loc="upper left")
        axes[0, 1].legend(loc="upper left")
        for ax in axes[2]:
            ax.set_xlabel("t [s]")
        fig_s = summary.get(speed, {}).get("observer", {})
        title = f"{speed} move: errors and correction matrix (cf. paper Fig. 5)"
        if fig_s:
            title += f"; steady error with observer {fig_s.get('steady_error_mm', float('nan')):.3f} mm"
        fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, f"fig5_{speed}_errors.png"), dpi=110)
        plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m mocomp.plot", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kind", choices=["task-space"])
    p.add_argument("run_dir")
    a = p.parse_args(argv)
    try:
        {"task-space": task_space}[a.kind](a.run_dir)
    except (OSError, ValueError, KeyError) as e:
        print(f"mocomp.plot: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
