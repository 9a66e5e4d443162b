"""Figures in the style of the paper (Tobergte et al.), as PNG files.

    python -m mocomp.plot motion-comp RUN_DIR
    python -m mocomp.plot task-space RUN_DIR
    python -m mocomp.plot tracking RUN_DIR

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


def motion_comp(run_dir):
    """Fig. 6 of the paper for each mode: the target's motion, the virtual tool's error and the
    correction matrix (fig6_<mode>.png)."""
    for mode in ("paper", "predictive"):
        path = os.path.join(run_dir, f"{mode}.csv")
        if not os.path.exists(path):
            continue
        d = read_csv(path)
        fig, axes = plt.subplots(3, 2, figsize=(11, 9), sharex=True)
        _xyz(axes[0, 0], d["t_s"], d, "motion_", "mm")
        axes[0, 0].set_ylabel("target motion [mm]")
        _rot(axes[0, 1], d["t_s"], d, "motion_")
        axes[0, 1].set_ylabel("target motion [deg]")
        _xyz(axes[1, 0], d["t_s"], d, "err_", "mm")
        axes[1, 0].set_ylabel("virtual-tool error [mm]")
        _rot(axes[1, 1], d["t_s"], d, "err_")
        axes[1, 1].set_ylabel("virtual-tool error [deg]")
        _xyz(axes[2, 0], d["t_s"], d, "corr_", "mm")
        axes[2, 0].set_ylabel("correction B_T_Bk [mm]")
        _rot(axes[2, 1], d["t_s"], d, "corr_")
        axes[2, 1].set_ylabel("correction B_T_Bk [deg]")
        hold = d["holding"] > 0.5
        for ax in axes[1]:
            if hold.any():
                ax.fill_between(d["t_s"], 0, 1, where=hold, color="r", alpha=0.15,
                                transform=ax.get_xaxis_transform(), label="supervisor holds")
        axes[0, 0].legend(loc="upper left")
        axes[0, 1].legend(loc="upper left")
        for ax in axes[2]:
            ax.set_xlabel("t [s]")
        fig.suptitle(f"Motion compensation, {mode} mode (cf. paper Fig. 6)")
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, f"fig6_{mode}.png"), dpi=110)
        plt.close(fig)


def read_tum(path):
    """Reads a TUM trajectory (t x y z qx qy qz qw) into an N x 8 array."""
    rows = []
    with open(path) as f:
        for i, line in enumerate(f, start=1):
            if not line.strip() or line.startswith("#"):
                continue
            v = line.split()
            if len(v) != 8:
                raise ValueError(f"{path}:{i}: TUM rows are 't x y z qx qy qz qw'")
            rows.append([float(x) for x in v])
    if not rows:
        raise ValueError(f"{path}: no poses")
    return np.array(rows)


def _quat_angle_deg(q1, q2):
    d = np.abs(np.sum(q1 * q2, axis=1)).clip(0, 1)
    return np.degrees(2 * np.arccos(d))


def tracking(run_dir):
    """Error over time of the three estimators of `mocomp simulate --experiment tracking`,
    with the number of markers the OTS saw (tracking.png)."""
    truth = read_tum(os.path.join(run_dir, "session", "truth", "target.tum"))
    fig, axes = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    for mode, style in (("ots-only", ":"), ("loose", "--"), ("tight", "-")):
        path = os.path.join(run_dir, f"estimate_{mode}.tum")
        if not os.path.exists(path):
            continue
        est = read_tum(path)
        idx = np.clip(np.searchsorted(truth[:, 0], est[:, 0]), 0, len(truth) - 1)
        e_mm = 1e3 * np.linalg.norm(est[:, 1:4] - truth[idx, 1:4], axis=1)
        e_deg = _quat_angle_deg(est[:, 4:8], truth[idx, 4:8])
        axes[0].semilogy(est[:, 0], np.maximum(e_mm, 1e-4), style, lw=0.8, label=mode)
        axes[1].semilogy(est[:, 0], np.maximum(e_deg, 1e-5), style, lw=0.8, label=mode)
    axes[0].set_ylabel("position error [mm]")
    axes[0].set_ylim(1e-2, 1e3)
    axes[1].set_ylabel("orientation error [deg]")
    axes[1].set_ylim(1e-3, 1e2)
    axes[0].legend(loc="upper left")
    ots = read_csv_ots(os.path.join(run_dir, "session", "ots.csv"))
    axes[2].step(ots[0], ots[1], where="post", color="k", lw=0.8)
    axes[2].set_ylabel("markers seen")
    axes[2].set_xlabel("receive time [s]")
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("Target tracking: tightly coupled EKF against its baselines")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "tracking.png"), dpi=110)
    plt.close(fig)


def evaluate(run_dir):
    """The output of `mocomp evaluate`: the error over time against the truth
    (evaluation_series.csv) and the cross-check's normalised difference against its bound
    (cross_check.csv), whichever are there (evaluation.png)."""
    panels = []
    series = os.path.join(run_dir, "evaluation_series.csv")
    cross = os.path.join(run_dir, "cross_check.csv")
    if os.path.exists(series):
        panels += ["mm", "deg"]
    if os.path.exists(cross):
        panels.append("nd2")
    if not panels:
        raise ValueError(f"{run_dir}: neither evaluation_series.csv nor cross_check.csv")
    fig, axes = plt.subplots(len(panels), 1, figsize=(11, 2.8 * len(panels)), sharex=True, squeeze=False)
    axes = axes[:, 0]
    k = 0
    if os.path.exists(series):
        d = read_csv(series)
        axes[0].plot(d["t_s"], d["error_mm"], lw=0.8)
        axes[0].set_ylabel("position error [mm]")
        axes[1].plot(d["t_s"], d["error_deg"], lw=0.8)
        axes[1].set_ylabel("orientation error [deg]")
        k = 2
    if os.path.exists(cross):
        c = read_csv(cross)
        axes[k].semilogy(c["t_s"], np.maximum(c["nd2"], 1e-3), lw=0.8, label="EKF - smoother, normalised")
        axes[k].semilogy(c["t_s"], c["threshold"], "r--", lw=0.8, label="its bound (pose, 6 dof)")
        axes[k].set_ylabel("d^T P^-1 d")
        axes[k].legend(loc="upper left")
    axes[-1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "evaluation.png"), dpi=110)
    plt.close(fig)


def read_csv_ots(path):
    """Times (s) and marker counts of the target's frames in an ots.csv."""
    counts = {}
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r, None)
        if header != ["t_ns", "body", "marker", "x", "y", "z", "quality"]:
            raise ValueError(f"{path}:1: not an ots.csv header")
        for row in r:
            if len(row) == 7 and row[1] == "target":
                counts[int(row[0])] = counts.get(int(row[0]), 0) + 1
    t = np.array(sorted(counts)) * 1e-9
    n = np.array([counts[k] for k in sorted(counts)])
    # Frames without markers have no rows: show gaps of more than two frame periods as zero.
    if len(t) > 1:
        dt = np.median(np.diff(t))
        gaps = np.nonzero(np.diff(t) > 2 * dt)[0]
        t = np.insert(t, gaps + 1, t[gaps] + dt)
        n = np.insert(n, gaps + 1, 0)
    return t, n


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m mocomp.plot", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kind", choices=["motion-comp", "task-space", "tracking", "evaluate"])
    p.add_argument("run_dir")
    a = p.parse_args(argv)
    try:
        {"motion-comp": motion_comp, "task-space": task_space, "tracking": tracking,
         "evaluate": evaluate}[a.kind](a.run_dir)
    except (OSError, ValueError, KeyError) as e:
        print(f"mocomp.plot: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
