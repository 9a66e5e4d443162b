"""The main job's breathing scenario on every trace of the shared respiratory collection.

Issue 19 asks for the predictive mode's tool error on each of the 21 traces of
`resp_krilavicius_extmarkers` (seeds 1-3): median RMS <= 0.18 mm and, on every trace, RMS and
max at or below the paper mode's. This study is a `mocomp.sweep` grid over
`config/scenarios/breathing.yaml` as shipped: the scenario key `scenario.trace.file` takes every
trace (the same start, 10 s into the trace, and the same 30 s), the paper mode runs once per
trace, and the predictive mode once as shipped and once more for each `--variant` (scenario keys
by their dotted path set on top, e.g. `compensator.respiratory_prediction=false`). It prints per
trace the median over the seeds of the paper mode's and each variant's tool RMS and max, with
the medians and worsts over the traces and the count of traces where the predictive mode is
above the paper mode.

Run: .venv/bin/python scripts/studies/breathing_traces.py [--seeds 3] [--variant KEY=VALUE ...]
[--workers 2] [--out DIR] (about 6 minutes on two cores for one variant; needs the Python
package built, and ../shared/data/real/resp_krilavicius_extmarkers). --out keeps the sweep's
runs, so an interrupted study resumes; --markdown prints the tables for docs/.
"""

import argparse
import pathlib
import statistics
import sys
import tempfile

import yaml

from mocomp import sweep

ROOT = pathlib.Path(__file__).resolve().parents[2]
TRACES = ROOT.parent / "shared" / "data" / "real" / "resp_krilavicius_extmarkers"
SCENARIO = ROOT / "config" / "scenarios" / "breathing.yaml"
TRACE_KEY = "scenario.trace.file"


def parse_variant(text):
    """'a.b=1,c.d=true' -> (('a.b', 1), ('c.d', True)), the values read as YAML scalars."""
    keys = []
    for item in text.split(","):
        name, sep, value = item.partition("=")
        if not sep or "." not in name:
            sys.exit(f"breathing_traces: --variant {text}: KEY=VALUE with a dotted scenario key "
                     "expected (e.g. compensator.respiratory_prediction=false)")
        keys.append((name, yaml.safe_load(value)))
    return tuple(keys)


def grid(traces, variants, seeds):
    """The sweep's runs: the paper mode once per trace and seed, the predictive mode once per
    trace, seed and variant (the first variant is the scenario as shipped)."""
    runs = []
    for trace in traces:
        for i, keys in enumerate(variants):
            modes = ("paper", "predictive") if i == 0 else ("predictive",)
            for mode in modes:
                for seed in seeds:
                    runs.append(sweep.Run(str(SCENARIO), ((TRACE_KEY, str(trace)),) + keys,
                                          mode, seed))
    return runs


def figures(table, trace, mode, keys):
    """(RMS, max) of the tool error, the median over the seeds, of one trace, mode and variant."""
    rows = table[(table[TRACE_KEY] == str(trace)) & (table["mode"] == mode)]
    for name, value in keys:
        rows = rows[rows[name] == value]
    if rows.empty or (rows["error"] != "").any():
        sys.exit(f"breathing_traces: runs of {trace.name} ({mode}, {keys}) failed: "
                 f"{'; '.join(sorted(set(rows['error'])))}")
    return rows["tool_error_mm.rms"].median(), rows["tool_error_mm.max"].median()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--variant", action="append", default=[],
                        help="scenario KEY=VALUE[,KEY=VALUE] (dotted keys) run beside the "
                             "scenario as shipped")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", help="the sweep's folder (default: a temporary one)")
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    if not TRACES.is_dir():
        sys.exit(f"breathing_traces: {TRACES} is absent (the shared data folder)")
    traces = sorted(TRACES.glob("*.csv"))
    variants = [()] + [parse_variant(v) for v in args.variant]
    names = ["as shipped"] + args.variant
    runs = grid(traces, variants, list(range(1, args.seeds + 1)))
    with tempfile.TemporaryDirectory() as tmp:
        table = sweep.run_sweep(runs, args.out or tmp, workers=args.workers)
    table["error"] = table["error"].fillna("")
    # A variant's runs are told apart from the shipped ones by the keys they set; the shipped
    # runs have no value (NaN) there.
    paper = {t: figures(table, t, "paper", ()) for t in traces}
    predictive = {}
    for i, keys in enumerate(variants):
        others = {n for v in variants for n, _ in v} - {n for n, _ in keys}
        shipped = table
        for name in others:
            shipped = shipped[shipped[name].isna()]
        predictive[i] = {t: figures(shipped, t, "predictive", keys) for t in traces}

    header = ["trace", "paper RMS / max mm"] + [f"predictive, {n}: RMS / max mm" for n in names]
    rows = [[t.stem, f"{paper[t][0]:.3f} / {paper[t][1]:.2f}"] +
            [f"{predictive[i][t][0]:.3f} / {predictive[i][t][1]:.2f}"
             for i in range(len(variants))] for t in traces]
    summary = []
    for name, per_trace in [(n, predictive[i]) for i, n in enumerate(names)] + [("paper mode",
                                                                                   paper)]:
        rms = [per_trace[t][0] for t in traces]
        mx = [per_trace[t][1] for t in traces]
        above = "" if per_trace is paper else str(sum(
            per_trace[t][0] > paper[t][0] or per_trace[t][1] > paper[t][1] for t in traces))
        summary.append([name, f"{statistics.median(rms):.3f} ({max(rms):.3f})",
                        f"{statistics.median(mx):.2f} ({max(mx):.2f})", above])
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
        for r in [header] + rows + [[]] + summary:
            print("  ".join(r))



if __name__ == "__main__":
    main()
