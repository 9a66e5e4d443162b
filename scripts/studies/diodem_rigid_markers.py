"""DIODEM: how much does a frame's other markers tell about its hidden one?

Issue 24 names the hidden-marker scoring itself as a lead. `mocomp evaluate --hidden-markers`
predicts a hidden marker from the filter's causal estimate at its frame's capture time, which
does not have that frame yet. Scoring it on the estimate with the frame's other markers fused
instead would be fair only if those markers left the hidden one uncertain. This study measures
that on every segment of trial 1: it converts and calibrates the recording as a user would
(the same steps as diodem_gap_frames.py), hides markers by the score's rule (one marker of
every fifth frame, in turn, after 2 s; the score counts the 2 s from the filter's start, so a
marker or two differ) and predicts each from a point-set fit
(core.FitPointSet) of its frame's other markers to the calibrated geometry, with no filter at all.

The DIODEM markers are the tracker's rigid-body output, not detections: if the fit places the
hidden marker to far below the tracker's noise, a score with the frame's other markers cannot
rank estimators on this recording.

Run: .venv/bin/python scripts/studies/diodem_rigid_markers.py [--segments 1 2 3 4 5]
(about a minute a segment, most of it the calibration; needs build/tools/mocomp and
../shared/data/real/diodem_ring).
"""

import argparse
import pathlib
import sys
import tempfile

import numpy as np

from mocomp import core

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from diodem_gap_frames import STARTUP_S, calibrated_session, here  # noqa: E402

HIDE_EVERY = 5  # HiddenMarkerOptions::hide_every, the command's default


def fit_and_predict(O_m, seen, hidden):
    """The marker `hidden` predicted from a rigid fit of the markers `seen` ((index, W_p) rows)."""
    fit = core.FitPointSet(O_m, np.array([int(j) for j, _ in seen]),
                           np.array([p for _, p in seen]))
    W_T_O = fit["W_T_body"]
    return W_T_O[:3, :3] @ O_m[hidden] + W_T_O[:3, 3]


def hidden_marker_errors(session):
    """Errors (m) of the fit's prediction of the markers the score hides, in frames where three
    or more markers are left to fit."""
    O_m = np.array(session.filter.target_markers)
    ots = np.array(session.ots)
    frames = np.split(ots, np.nonzero(np.diff(ots[:, 0]))[0] + 1)
    t0 = frames[0][0, 0]
    errors, turn = [], 0
    for i, f in enumerate(frames):
        if i % HIDE_EVERY or len(f) < 2:
            continue
        k = turn % len(f)
        turn += 1
        if f[0, 0] - t0 < STARTUP_S or len(f) < 4:
            continue
        seen = [(row[1], row[2:5]) for j, row in enumerate(f) if j != k]
        errors.append(np.linalg.norm(fit_and_predict(O_m, seen, int(f[k, 1])) - f[k, 2:5]))
    return np.array(errors)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--segments", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    p.add_argument("--mocomp", default=here / "build" / "tools" / "mocomp")
    p.add_argument("--data", default=here.parent / "shared" / "data" / "real" / "diodem_ring")
    a = p.parse_args()
    data = pathlib.Path(a.data)
    if not data.is_dir():
        sys.exit(f"{data} not found: this study needs the DIODEM recording")
    print("| segment | hidden markers | fit of the frame's other markers: RMS (max) mm |")
    print("|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for segment in a.segments:
            e = 1e3 * hidden_marker_errors(
                calibrated_session(a.mocomp, data, segment, pathlib.Path(tmp)))
            print(f"| {segment} | {len(e)} | {np.sqrt(np.mean(e**2)):.4f} ({e.max():.4f}) |",
                  flush=True)


if __name__ == "__main__":
    main()
