"""The default motion-compensation experiment (paper V.B) from Python, in both modes, with a
plot of the target's motion and the virtual tool's error (Fig. 6 style).

    PYTHONPATH=python .venv/bin/python examples/default_experiment.py [--duration 30] [--out DIR]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mocomp import sim  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--duration", type=float, default=30.0, help="seconds of motion")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="results/python_example")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)

    runs = {mode: sim.RunMotionCompensation(mode=mode, seed=a.seed, duration_s=a.duration)
            for mode in ("paper", "predictive")}
    print(f"{'mode':<12}{'RMS mm':>9}{'max mm':>9}{'RMS deg':>9}{'max deg':>9}{'holds':>7}")
    for mode, r in runs.items():
        print(f"{mode:<12}{r['tool_error_mm']['rms']:>9.3f}{r['tool_error_mm']['max']:>9.3f}"
              f"{r['tool_error_deg']['rms']:>9.3f}{r['tool_error_deg']['max']:>9.3f}{r['holds']:>7}")
    print("paper (Tobergte et al.): translation error below 5 mm, orientation within +-1 deg")

    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    r = runs["paper"]
    ax[0].plot(r["t_s"], 1e3 * r["motion_m"])
    ax[0].set_ylabel("target motion (mm)")
    for mode, r in runs.items():
        ax[1].plot(r["t_s"], 1e3 * np.linalg.norm(r["error_m"], axis=1), label=mode)
        ax[2].plot(r["t_s"], np.degrees(np.linalg.norm(r["error_rad"], axis=1)), label=mode)
    ax[1].set_ylabel("tool error (mm)")
    ax[2].set_ylabel("tool error (deg)")
    ax[2].set_xlabel("time (s)")
    ax[1].legend()
    fig.tight_layout()
    path = os.path.join(a.out, "default_experiment.png")
    fig.savefig(path, dpi=100)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
