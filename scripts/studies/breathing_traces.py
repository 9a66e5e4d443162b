"""The main job's breathing scenario on every trace of the shared respiratory collection.

Issue 19 asks for the predictive mode's tool error on each of the 21 traces of
`resp_krilavicius_extmarkers` (seeds 1-3): median RMS <= 0.18 mm and, on every trace, RMS and
max at or below the paper mode's. This study runs `config/scenarios/breathing.yaml` as shipped
with only its trace file changed (the same start, 10 s into the trace, and the same 30 s), once
as it is and once more for each `--variant` (a compensator key set on top, e.g.
`respiratory_prediction=true`), through `mocomp simulate --seeds N`, and prints per trace the
median over the seeds of the paper mode's and each variant's predictive tool RMS and max, with
the medians and worsts over the traces and the count of traces where the predictive mode is
above the paper mode.

Run: .venv/bin/python scripts/studies/breathing_traces.py [--seeds 3] [--variant KEY=VALUE ...]
(about 20 s a trace and variant on one core, two at once; needs build/tools/mocomp and
../shared/data/real/resp_krilavicius_extmarkers). --markdown prints the table for docs/.
"""

import argparse
import concurrent.futures
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
MOCOMP = ROOT / "build" / "tools" / "mocomp"
TRACES = ROOT.parent / "shared" / "data" / "real" / "resp_krilavicius_extmarkers"
SCENARIO = ROOT / "config" / "scenarios" / "breathing.yaml"


def scenario_text(trace, settings):
    """breathing.yaml with its trace file replaced by `trace` and `settings` added to its
    compensator section (which it has, last in the file)."""
    lines = SCENARIO.read_text().splitlines()
    out = []
    for line in lines:
        if line.strip().startswith("file:"):
            line = line[:line.index("file:")] + f"file: {trace}"
        out.append(line)
    if settings and not any(line.startswith("compensator:") for line in out):
        out.append("compensator:")
    for key, value in settings:
        # A key the file sets already is replaced, not repeated.
        out = [line for line in out if not line.startswith(f"  {key}:")]
        out.append(f"  {key}: {value}")
    return "\n".join(out) + "\n"


def run(trace, settings, seeds, work):
    name = trace.stem + "".join(f"_{k}-{v}" for k, v in settings)
    folder = pathlib.Path(work) / name
    folder.mkdir(parents=True, exist_ok=True)
    scenario = folder / "scenario.yaml"
    scenario.write_text(scenario_text(trace, settings))
    subprocess.run([str(MOCOMP), "simulate", "--scenario", str(scenario), "--seeds", str(seeds),
                    "--out", str(folder / "out"), "--no-plots"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    summary = json.loads((folder / "out" / "summary.json").read_text())
    tool = {mode: summary[mode]["tool_error_mm"] for mode in ("paper", "predictive")}
    return {mode: (t["rms"], t["max"]) for mode, t in tool.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--variant", action="append", default=[],
                        help="compensator KEY=VALUE[,KEY=VALUE] run beside the scenario as is")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    if not TRACES.is_dir():
        sys.exit(f"breathing_traces: {TRACES} is absent (the shared data folder)")
    if not MOCOMP.exists():
        sys.exit(f"breathing_traces: {MOCOMP} is absent (bash scripts/build.sh)")
    traces = sorted(TRACES.glob("*.csv"))
    variants = [[]] + [[tuple(kv.split("=", 1)) for kv in v.split(",")] for v in args.variant]
    names = ["as shipped"] + args.variant
    with tempfile.TemporaryDirectory() as work, \
            concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        jobs = {(t, i): pool.submit(run, t, v, args.seeds, work)
                for t in traces for i, v in enumerate(variants)}
        results = {key: job.result() for key, job in jobs.items()}

    header = ["trace", "paper RMS / max mm"] + [f"predictive, {n}: RMS / max mm" for n in names]
    rows = []
    for t in traces:
        paper = results[(t, 0)]["paper"]
        rows.append([t.stem, f"{paper[0]:.3f} / {paper[1]:.2f}"] +
                    [f"{results[(t, i)]['predictive'][0]:.3f} / "
                     f"{results[(t, i)]['predictive'][1]:.2f}" for i in range(len(variants))])
    summary = []
    for i, n in enumerate(names + ["paper"]):
        mode, k = ("paper", 0) if n == "paper" else ("predictive", i)
        rms = [results[(t, k)][mode][0] for t in traces]
        mx = [results[(t, k)][mode][1] for t in traces]
        above = "" if mode == "paper" else sum(
            results[(t, k)]["predictive"][0] > results[(t, 0)]["paper"][0] or
            results[(t, k)]["predictive"][1] > results[(t, 0)]["paper"][1] for t in traces)
        summary.append([n if mode == "predictive" else "paper mode",
                        f"{statistics.median(rms):.3f} ({max(rms):.3f})",
                        f"{statistics.median(mx):.2f} ({max(mx):.2f})", str(above)])
    if args.markdown:
        print("| compensator | tool RMS mm, median (worst) | tool max mm, median (worst) | "
              "traces above the paper mode (RMS or max) |")
        print("|---|---|---|---|")
        for r in summary:
            print("| " + " | ".join(r) + " |")
        print()
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        for r in [header] + rows:
            print("  ".join(r))
        print()
        for r in summary:
            print("  ".join(r))


if __name__ == "__main__":
    main()
