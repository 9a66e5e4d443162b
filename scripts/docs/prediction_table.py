"""The prediction study of docs/prediction.md (issue 19), generated from `mocomp predict` runs:

    .venv/bin/python scripts/docs/prediction_table.py [--traces DIR] [--mocomp build/tools/mocomp]

For every respiratory trace of the shared collection, every method and the horizons 50, 100 and
200 ms: `mocomp predict`, scored on the last 70 % of the trace against a cubic spline through
the samples (the motion between the 10 Hz samples). Writes docs/prediction.md (the medians and
worst over the traces, how many traces a method predicts worse than holding the last sample, in
RMS or in max, and the per-trace table) and docs/figures/prediction_H.png (the distributions).
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
METHODS = ["hold", "constant-velocity", "nlms", "rls", "rls-per-axis", "blend", "analog",
           "rls-analog"]
ARGS = {m: ["--method", m] for m in METHODS}
ARGS["rls-per-axis"] = ["--method", "rls", "--rls-per-axis"]
HORIZONS_MS = [50, 100, 200]
GOALS = {50: 0.10, 100: 0.20, 200: 0.38}  # issue 19: median RMS, mm


def read_trace(path):
    """The samples `mocomp predict` sees (io::ReadRespiratoryTrace), in s and mm."""
    from mocomp import io

    t, p_m = io.ReadRespiratoryTrace(str(path))
    return np.asarray(t), 1e3 * np.asarray(p_m)


def score_rows(t, p, rows):
    """RMS and max (mm) of predictions `rows` (t_s, x, y, z mm; one per sample) on the last 70 %,
    against a cubic spline through the samples."""
    from scipy.interpolate import CubicSpline

    rows = rows[int(0.3 * len(t)):]
    rows = rows[rows[:, 0] <= t[-1]]  # the truth is known up to the last sample
    e = np.linalg.norm(rows[:, 1:4] - CubicSpline(t, p)(rows[:, 0]), axis=1)
    return float(np.sqrt(np.mean(e ** 2))), float(e.max())


def score(t, p, pred_csv, horizon_s):
    return score_rows(t, p, np.loadtxt(pred_csv, delimiter=",", skiprows=1))


def best_linear_in_hindsight(t, p, horizon_s, order, cross_axis):
    """The fixed weights of the linear predictor fitted by least squares to the whole trace at
    once: not causal and fitted to the samples they are scored on (10 Hz samples; the horizon a
    whole number of them). A reference for the form, not a bound: adaptive weights can beat
    fixed ones."""
    steps = np.diff(p, axis=0, prepend=p[:1])
    ahead = int(round(horizon_s * 10))
    ks = np.arange(order, len(t) - ahead)
    lags = np.stack([steps[ks - m] for m in range(order)], axis=1)  # (k, lag, axis)
    pred = np.array(p, dtype=float)
    for axis in range(3):
        X = lags.reshape(len(ks), -1) if cross_axis else lags[:, :, axis]
        w, *_ = np.linalg.lstsq(X, p[ks + ahead, axis] - p[ks, axis], rcond=None)
        pred[ks, axis] = p[ks, axis] + X @ w
    return score_rows(t, p, np.column_stack([t + horizon_s, pred]))[0]


def goals_text(res):
    """Which of issue 19's goals the best method meets, from the figures."""
    met, missed = [], []
    for h in HORIZONS_MS:
        best = min((m for m in METHODS if m != "hold"),
                   key=lambda m: np.median([x[0] for x in res[(m, h)]]))
        median = np.median([x[0] for x in res[(best, h)]])
        (met if median <= GOALS[h] else missed).append(
            f"{h} ms {median:.3f} mm ({best}; goal {GOALS[h]:.2f})")
    clean = [m for m in METHODS if m != "hold" and all(
        x[0] <= y[0] + 1e-9 and x[1] <= y[1] + 1e-9
        for h in HORIZONS_MS for x, y in zip(res[(m, h)], res[("hold", h)]))]
    return (f"Median goals met: {', '.join(met) or 'none'}. "
            f"Not met: {', '.join(missed) or 'none'}. "
            f"Methods at or below hold on every trace, in RMS and max: "
            f"{', '.join(clean) or 'none (the counts in the table)'}.")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--traces", default=ROOT.parent / "shared" / "data" / "real" /
                    "resp_krilavicius_extmarkers")
    ap.add_argument("--mocomp", default=ROOT / "build" / "tools" / "mocomp")
    ap.add_argument("--out", default=ROOT / "docs" / "prediction.md")
    a = ap.parse_args()
    traces = sorted(pathlib.Path(a.traces).glob("*.csv"))
    if not traces:
        sys.exit(f"no traces in {a.traces} (the shared data folder is needed)")
    res = {}  # (method, horizon) -> [(rms, max)] per trace
    floor = {}  # (order, cross_axis) -> [rms] per trace, 100 ms
    with tempfile.TemporaryDirectory() as tmp:
        for tr in traces:
            t, p = read_trace(tr)
            for order in (12, 24):
                for cross in (False, True):
                    floor.setdefault((order, cross), []).append(
                        best_linear_in_hindsight(t, p, 0.1, order, cross))
            for h in HORIZONS_MS:
                for m in METHODS:
                    out = pathlib.Path(tmp) / f"{tr.stem}_{m}_{h}.csv"
                    r = subprocess.run([str(a.mocomp), "predict", "--trace", str(tr), "--horizon",
                                        str(h / 1e3), *ARGS[m], "--out", str(out)],
                                       capture_output=True, text=True)
                    if r.returncode != 0:
                        sys.exit(r.stderr)
                    res.setdefault((m, h), []).append(score(t, p, out, h / 1e3))
    lines = ["# Respiratory motion prediction (issue 19)", "",
             "Generated by `.venv/bin/python scripts/docs/prediction_table.py` from `mocomp predict`",
             f"on the {len(traces)} traces of `resp_krilavicius_extmarkers` (10 Hz), scored on the last",
             "70 % of each trace against a cubic spline through its samples; the methods' defaults",
             "(order 12, RLS forgetting 0.999, blend time constant 2 s), the same on every trace.", "",
             "| method | " + " | ".join(f"{h} ms RMS mm, median (worst)" for h in HORIZONS_MS) +
             " | traces worse than hold (RMS or max) |",
             "|---|" + "---|" * (len(HORIZONS_MS) + 1)]
    for m in METHODS:
        cells, worse = [], []
        for h in HORIZONS_MS:
            rms = np.array([x[0] for x in res[(m, h)]])
            cells.append(f"{np.median(rms):.3f} ({rms.max():.3f})")
            hold = res[("hold", h)]
            worse.append(str(sum(1 for x, y in zip(res[(m, h)], hold)
                                 if x[0] > y[0] + 1e-9 or x[1] > y[1] + 1e-9)))
        lines.append(f"| {m} | " + " | ".join(cells) + " | " + " / ".join(worse) + " |")
    lines += ["", "The predictors are core's `MotionPredictor` (`mocomp predict`, Python",
              "`core.MotionPredictor`): the linear ones regress the motion from the newest sample",
              "to the horizon on the last 12 steps between samples (RLS: of all three axes for",
              "each axis, `rls-per-axis` and nLMS: of its own alone), and learn online",
              "when the truth of a past prediction arrives (the samples around its time,",
              "interpolated); every prediction comes from the samples up to its time only",
              "(`MotionPredictor.APredictionDependsOnlyOnTheSamplesUpToItsTime`). RLS bounds the",
              "trace of its covariance: without the bound the recordings' 0.1 mm steps leave",
              "directions unexcited whose covariance grows under forgetting until one sample blows",
              "the weights up (30-120 mm errors on 6 traces). `blend` weighs RLS against holding",
              "by their recent squared errors (2 s), which removes most of RLS's losses to hold.",
              "The defaults (order 12, forgetting 0.999, the trace bound 10) were picked among a few",
              "tried on these same 21 traces, with no held-out traces: on others of the kind the",
              "figures may be somewhat worse. Regressing each axis on the steps of all three",
              "(`MotionPredictorOptions::rls_cross_axis`, the default; `--rls-per-axis` for the",
              "other) is a choice of form, not a tuned number: breathing moves the axes together,",
              "so the other axes' steps are more samples of the same motion with their own noise.",
              "",
              "A reference for the linear form: the fixed weights fitted by least squares to each",
              "whole trace at once (not causal, fitted to the samples they are scored on; a",
              "reference, not a bound, since weights that adapt online can beat any fixed ones",
              "where the breathing changes), 100 ms ahead, median RMS over the traces: " +
              ", ".join(f"order {o} {'across the axes' if c else 'per axis'} "
                        f"{np.median(floor[(o, c)]):.3f} mm"
                        for o in (12, 24) for c in (False, True)) + ".",
              "The 100 ms goal (0.20 mm) is below all of them, and the online RLS is within 5 %",
              "of the fixed weights of its order in hindsight: more of the same form is unlikely",
              "to reach it.",
              "",
              "`analog` is the method of analogues (core's `AnalogForecaster`): the displacement",
              "that followed the 8 past states nearest to the present one, weighted by their",
              "inverse squared distance, the state being the same 12 steps of all three axes that",
              "RLS regresses on, from a library of the last 1024 (about 100 s at 10 Hz). It is not",
              "linear in the steps, so it follows a stretch of a cycle's shape it has seen before",
              "where a regression of 12 steps cannot",
              "(`MotionPredictor.AnaloguesFollowNonSinusoidalBreathingBetterThanRls`).",
              "`rls-analog` is the plain mean",
              "of the two: they err differently enough that the mean beats both. The 8 neighbours",
              "and the library were not tuned: in a prototype on these traces 4 to 16 neighbours",
              "and 5 to 15 steps gave medians within 0.005 mm of each other at 100 ms, a library",
              "of 60 s 0.002 mm more than 120 s; weighing the two by their recent errors (the",
              "least-squares weight over 2, 5 or 10 s) instead of the plain mean gained nothing.",
              "It costs about 20 us a sample on a loaded machine against 5 us for RLS",
              "(bench `BM_MotionPredictorAdd`).",
              "",
              "Every loss of `rls-analog` to hold is a trace's max, never its RMS, at an abrupt",
              "step: steps of 2.7-6.3 mm between 10 Hz samples in a `T` and an `LT` trace,",
              "0.4-0.6 mm in the two quiet `117` traces, where its error is 0.03-1.9 mm above",
              "hold's at that instant. Causal guards on top of it were tried and not kept",
              "(`.venv/bin/python scripts/studies/prediction_guards.py`, median RMS at 50 /",
              "100 / 200 ms, traces worse than hold; `rls-analog` 0.105 / 0.210 / 0.361 mm, 1 / 3",
              "/ 4): weighing it against hold by the least-squares weight over 2 s 0.105 / 0.210 /",
              "0.362, 0 / 2 / 4; the smaller of that and the 0.2 s fit 0.109 / 0.221 / 0.395, 0 /",
              "1 / 4; the ratio of squared errors 0.113 / 0.225 / 0.391, 0 / 2 / 2; holding when",
              "the present state is longer than any the predictor learnt from 0.110 / 0.217 /",
              "0.363, 1 / 3 / 3; the displacement clamped to the largest seen over the horizon:",
              "no change, to half of it 0.118 / 0.243 / 0.458; the mean with `rls-per-axis` as a",
              "third member 0.106 / 0.219 / 0.386, 0 / 1 / 3. None reaches no loss at every",
              "horizon, and each that removes a loss costs median. Two ways to the 50 ms goal",
              "were tried the same day and not kept either: learning the truth between samples",
              "on a cubic (Catmull-Rom) instead of a straight line, 0.1043 instead of 0.1049 mm",
              "(a patch of `MotionPredictor::Add`); the 50 ms prediction interpolated from the",
              "100 ms one and the last two samples, 0.106 mm.",
              "", goals_text(res), "The compensator uses RLS of this kind as an option",
              "(item 1, shipped in the breathing scenario: [breathing.md](breathing.md)); the EKF",
              "does not (item 2)."]
    lines += ["", "Goals (issue 19): median RMS " + " / ".join(
        f"{GOALS[h]:.2f}" for h in HORIZONS_MS) + " mm at " + " / ".join(
        str(h) for h in HORIZONS_MS) + " ms, every trace at or below hold in RMS and max.", "",
        "Per trace, 100 ms, RMS / max mm:", "",
        "| trace | " + " | ".join(METHODS) + " |", "|---|" + "---|" * len(METHODS)]
    for i, tr in enumerate(traces):
        lines.append(f"| {tr.stem} | " + " | ".join(
            f"{res[(m, 100)][i][0]:.3f} / {res[(m, 100)][i][1]:.2f}" for m in METHODS) + " |")
    for h in HORIZONS_MS:
        lines += ["", f"![{h} ms](figures/prediction_{h}ms.png)"]
    pathlib.Path(a.out).write_text("\n".join(lines) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs = pathlib.Path(a.out).parent / "figures"
    figs.mkdir(exist_ok=True)
    for h in HORIZONS_MS:
        fig, ax = plt.subplots(figsize=(8.0, 3.6))
        ax.boxplot([[x[0] for x in res[(m, h)]] for m in METHODS])
        ax.set_xticks(range(1, len(METHODS) + 1), METHODS, fontsize=7)
        ax.axhline(GOALS[h], color="gray", ls="--", lw=1, label=f"goal: median {GOALS[h]} mm")
        ax.set_ylabel("RMS error over a trace, mm")
        ax.set_title(f"{h} ms ahead, {len(traces)} respiratory traces")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(figs / f"prediction_{h}ms.png", dpi=110)
        plt.close(fig)
    print(f"wrote {a.out} and {figs}/prediction_*ms.png")


if __name__ == "__main__":
    main()
