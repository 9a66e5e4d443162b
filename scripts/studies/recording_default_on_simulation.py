"""The recordings' default filter on the simulated experiments, beside each one's tuned prior.

Issue 24 asks for the default a recording gets when its config has no `filter` section (the
paper's model, the accelerometer as the prediction's input, with the process noise matched to
the innovations, 0.05 s: io::RecordingFilterOptions) on the simulated tracking experiment (seeds
1-5, within 3 % of its tuned 0.297 mm) and on the breathing and fast scenarios (within 3 % of
their tuned priors). `mocomp simulate --acceleration-model imu-input
--process-noise-time-constant 0.05` gives that default on each (the other keys of a scenario's
`filter:` section are its priors' densities, which the paper's model does not use); the tracking
sessions with their `filter:` section deleted and replayed through `mocomp estimate` agree with
it to 0.001 mm. The tuned row is each experiment as shipped. The figures are the EKF's estimate
error and, for the motion-compensation scenarios, the predictive mode's tool error, RMS mm,
median (worst) over the seeds.

Run: .venv/bin/python scripts/studies/recording_default_on_simulation.py [--mocomp
build/tools/mocomp] [--markdown] (about 4 minutes on two cores; the breathing scenario reads
../shared/data/real/resp_krilavicius_extmarkers).
"""

import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "config" / "scenarios"
DEFAULT_FLAGS = ("--acceleration-model", "imu-input", "--process-noise-time-constant", "0.05")

# name, the experiment's own arguments, seeds
EXPERIMENTS = (
    ("simulated tracking", ("--experiment", "tracking"), 5),
    ("hand-held (the main job)", ("--scenario", str(SCENARIOS / "hand_held.yaml")), 5),
    ("breathing", ("--scenario", str(SCENARIOS / "breathing.yaml")), 3),
    ("fast", ("--scenario", str(SCENARIOS / "fast.yaml")), 3),
)


def run(mocomp, args, seeds, out):
    """`mocomp simulate` with args; its summary.json."""
    cmd = [str(mocomp), "simulate", *args, "--seeds", str(seeds), "--out", str(out)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"recording_default_on_simulation: {' '.join(cmd)} failed:\n{r.stderr}")
    return json.loads((out / "summary.json").read_text())


def figures(summary):
    """(EKF RMS median, worst), (predictive tool RMS median, worst) or None, in mm."""
    if summary["experiment"] == "tracking":
        return (summary["tight"]["rms_mm"], summary["worst"]["tight"]["rms_mm"]), None
    med, worst = summary["predictive"], summary["worst"]["predictive"]
    return ((med["estimate_error_mm"]["rms"], worst["estimate_error_mm"]["rms"]),
            (med["tool_error_mm"]["rms"], worst["tool_error_mm"]["rms"]))


def model(summary):
    f = summary["filter"]
    name = f["acceleration_model"]
    if name == "jerk-state":
        name += f", snap {f['snap_density']:g}"
    elif name == "acceleration-state":
        name += f", jerk {f['jerk_density']:g}"
    if f["process_noise_time_constant_s"] > 0:
        name += ", matched"
    return name


def cell(pair):
    return "-" if pair is None else f"{pair[0]:.3f} ({pair[1]:.3f})"


def above(default, tuned):
    return "-" if default is None else f"{100.0 * (default[0] / tuned[0] - 1.0):+.0f} %"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mocomp", default=ROOT / "build" / "tools" / "mocomp")
    ap.add_argument("--markdown", action="store_true", help="print the table for docs/")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (name, args, seeds) in enumerate(EXPERIMENTS):
            tuned = run(a.mocomp, args, seeds, pathlib.Path(tmp) / f"{i}_tuned")
            default = run(a.mocomp, args + DEFAULT_FLAGS, seeds, pathlib.Path(tmp) / f"{i}_def")
            (te, tt), (de, dt) = figures(tuned), figures(default)
            rows.append((f"{name}, seeds 1-{seeds}", model(tuned), cell(te), cell(de),
                         above(de, te), cell(tt), cell(dt), above(dt, tt)))
            print(f"{name}: done", file=sys.stderr)
    head = ("experiment", "tuned prior", "EKF, tuned", "EKF, default", "default vs tuned",
            "tool, tuned", "tool, default", "default vs tuned")
    if a.markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        for r in rows:
            print("  ".join(r))


if __name__ == "__main__":
    main()
