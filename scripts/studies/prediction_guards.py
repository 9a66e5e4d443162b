"""Issue 19: can `rls-analog` be kept at or below holding the last sample on every trace?

`mocomp predict --method rls-analog` is the best predictor of docs/prediction.md in median, but
on 1 / 3 / 4 of the 21 traces (50 / 100 / 200 ms) its max error is above that of holding the last
sample. This study takes its predictions as `mocomp predict` writes them and tries causal guards
on top, each using only what is known at the prediction's time (the samples up to t_k, and the
truth of past predictions once their time has come):

- blend: the prediction weighed against hold by the least-squares weight of the two over the
  last 2 s of scored predictions (as the compensator weighs its model), optionally the smaller
  of that and the fit over 0.2 s, or by the ratio of their squared errors (`mocomp predict`'s
  `blend`, there with RLS);
- novelty: hold when the present state (the last 12 steps of all three axes) is longer than
  every state in the library the predictor learnt from (the last 1024 whose truth is known);
- clamp: each axis's predicted displacement limited to the largest the trace has made over the
  horizon in that library;
- means with more members (`rls-per-axis`, `nlms`).

It also lists each trace where `rls-analog` loses to hold: when, by how much, and the steps
between the samples around it. Scored as docs/prediction.md (the last 70 %, a cubic spline
through the samples).

Run: .venv/bin/python scripts/studies/prediction_guards.py [--traces DIR] [--mocomp BIN]
(about two minutes; needs build/tools/mocomp and ../shared/data/real/resp_krilavicius_extmarkers).
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts" / "docs"))
from prediction_table import ARGS, HORIZONS_MS, read_trace, score_rows  # noqa: E402

ORDER, LIBRARY = 12, 1024  # the predictor's defaults (MotionPredictorOptions, AnalogForecaster)


def predict(mocomp, trace, horizon_s, method, tmp):
    out = pathlib.Path(tmp) / "p.csv"
    subprocess.run([str(mocomp), "predict", "--trace", str(trace), "--horizon", str(horizon_s),
                    *ARGS[method], "--out", str(out)], check=True, capture_output=True)
    return np.loadtxt(out, delimiter=",", skiprows=1)[:, 1:4]


def known_truth(t, p, horizon_s):
    """For each sample j, the displacement to t_j + H (linearly interpolated, as the predictor
    learns it), and the index of the first sample at which it is known."""
    d = np.column_stack([np.interp(t + horizon_s, t, p[:, a]) for a in range(3)]) - p
    known_at = np.searchsorted(t, t + horizon_s - 1e-9)
    return d, known_at


def blend(t, p, pred, horizon_s, rule, tau_s=2.0):
    d, known_at = known_truth(t, p, horizon_s)
    out, w = p.copy(), 0.0
    slow, fast = np.zeros(4), np.zeros(4)
    first, j = None, 1
    for k in range(len(t)):
        while j < k and known_at[j] <= k:
            spread = pred[j] - p[j]
            e = np.array([np.sum((spread - d[j]) ** 2), np.sum(d[j] ** 2), d[j] @ spread,
                          spread @ spread])
            dt = t[j] - t[j - 1]
            if first is None:
                first, slow[:], fast[:] = t[j], e, e
            else:
                slow += (1 - np.exp(-dt / tau_s)) * (e - slow)
                fast += (1 - np.exp(-dt / (0.1 * tau_s))) * (e - fast)
            j += 1
            if t[j - 1] - first < tau_s:
                w = 0.0
            elif rule == "ratio":
                w = slow[1] / (slow[0] + slow[1] + 1e-12)
            else:
                w = np.clip(slow[2] / (slow[3] + 1e-12), 0, 1)
                if rule == "ls-min":
                    w = min(w, np.clip(fast[2] / (fast[3] + 1e-12), 0, 1))
        out[k] = p[k] + w * (pred[k] - p[k])
    return out


def states(p):
    steps = np.diff(p, axis=0, prepend=p[:1])
    return np.hstack([np.roll(steps, m, axis=0) * (np.arange(len(p)) >= m)[:, None]
                      for m in range(ORDER)])


def novelty(t, p, pred, horizon_s):
    _, known_at = known_truth(t, p, horizon_s)
    norm = np.linalg.norm(states(p), axis=1)
    out = pred.copy()
    for k in range(len(t)):
        learnt = np.nonzero(known_at[:k + 1] <= k)[0][-LIBRARY:]
        learnt = learnt[learnt >= ORDER]
        if len(learnt) == 0 or norm[k] > norm[learnt].max():
            out[k] = p[k]
    return out


def clamp(t, p, pred, horizon_s, fraction):
    d, known_at = known_truth(t, p, horizon_s)
    out = p.copy()
    for k in range(len(t)):
        learnt = np.nonzero(known_at[:k + 1] <= k)[0][-LIBRARY:]
        if len(learnt) == 0:
            continue
        bound = fraction * np.abs(d[learnt]).max(axis=0)
        out[k] = p[k] + np.clip(pred[k] - p[k], -bound, bound)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--traces", default=ROOT.parent / "shared" / "data" / "real" /
                    "resp_krilavicius_extmarkers")
    ap.add_argument("--mocomp", default=ROOT / "build" / "tools" / "mocomp")
    a = ap.parse_args()
    traces = sorted(pathlib.Path(a.traces).glob("*.csv"))
    if not traces:
        sys.exit(f"no traces in {a.traces} (the shared data folder is needed)")
    variants = ["rls-analog", "blend ls 2 s", "blend ls min(2 s, 0.2 s)", "blend ratio",
                "novelty: hold", "clamp 1", "clamp 0.5", "mean rls, analog, rls-per-axis",
                "mean rls, analog, nlms"]
    res = {}  # (variant, horizon ms) -> [(rms, max, hold rms, hold max)]
    losses = []
    with tempfile.TemporaryDirectory() as tmp:
        for tr in traces:
            t, p = read_trace(tr)
            for h_ms in HORIZONS_MS:
                h = h_ms / 1e3
                P = {m: predict(a.mocomp, tr, h, m, tmp)
                     for m in ("rls", "analog", "rls-analog", "rls-per-axis", "nlms")}
                ra = P["rls-analog"]
                cand = {
                    "rls-analog": ra,
                    "blend ls 2 s": blend(t, p, ra, h, "ls"),
                    "blend ls min(2 s, 0.2 s)": blend(t, p, ra, h, "ls-min"),
                    "blend ratio": blend(t, p, ra, h, "ratio"),
                    "novelty: hold": novelty(t, p, ra, h),
                    "clamp 1": clamp(t, p, ra, h, 1.0),
                    "clamp 0.5": clamp(t, p, ra, h, 0.5),
                    "mean rls, analog, rls-per-axis":
                        (P["rls"] + P["analog"] + P["rls-per-axis"]) / 3,
                    "mean rls, analog, nlms": (P["rls"] + P["analog"] + P["nlms"]) / 3,
                }
                hold = score_rows(t, p, np.column_stack([t + h, p]))
                for v, q in cand.items():
                    res.setdefault((v, h_ms), []).append(
                        score_rows(t, p, np.column_stack([t + h, q])) + hold)
                rms, mx = res[("rls-analog", h_ms)][-1][:2]
                if rms > hold[0] or mx > hold[1]:
                    losses.append((h_ms, tr.stem, rms, hold[0], mx, hold[1], t, p, ra))
    print("| variant | " + " | ".join(f"{h} ms median (worst) RMS mm" for h in HORIZONS_MS) +
          " | traces worse than hold (RMS or max) |")
    print("|---|" + "---|" * (len(HORIZONS_MS) + 1))
    for v in variants:
        cells, worse = [], []
        for h in HORIZONS_MS:
            r = np.array(res[(v, h)])
            cells.append(f"{np.median(r[:, 0]):.3f} ({r[:, 0].max():.3f})")
            worse.append(str(int(np.sum((r[:, 0] > r[:, 2] + 1e-9) | (r[:, 1] > r[:, 3] + 1e-9)))))
        print(f"| {v} | " + " | ".join(cells) + " | " + " / ".join(worse) + " |")
    print("\nWhere rls-analog loses to hold:\n")
    print("| horizon ms | trace | RMS mm (hold) | max mm (hold) | at t s | steps around it mm |")
    print("|---|---|---|---|---|---|")
    from scipy.interpolate import CubicSpline
    for h_ms, stem, rms, hrms, mx, hmx, t, p, ra in losses:
        s = int(0.3 * len(t))
        tt = t[s:] + h_ms / 1e3
        keep = tt <= t[-1]
        e = np.linalg.norm(ra[s:][keep] - CubicSpline(t, p)(tt[keep]), axis=1)
        k = s + int(np.argmax(e))
        steps = np.linalg.norm(np.diff(p[max(k - 3, 0):k + 3], axis=0), axis=1)
        print(f"| {h_ms} | {stem} | {rms:.3f} ({hrms:.3f}) | {mx:.2f} ({hmx:.2f}) | "
              f"{tt[k - s]:.1f} | {' '.join(f'{x:.2f}' for x in steps)} |")


if __name__ == "__main__":
    main()
