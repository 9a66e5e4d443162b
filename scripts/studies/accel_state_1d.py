"""1-D study: how far can a latency-compensated OTS/IMU filter get with the design's sensors?

One axis of the target, 60 Hz OTS positions with white noise, 30 ms latency, a 500 Hz
accelerometer with 2 mg/sqrt(Hz) white noise (DESIGN.md section 7). The output is the estimate
of the present, i.e. a 30-46 ms prediction from the newest frame, scored after 10 s against the
true position (RMS, mm). Compared:

- input:    the paper's model, the accelerometer as the input of a [p, v] filter (the EKF's
            imu-input);
- state:    the acceleration as a state with a white-jerk prior, the accelerometer as a
            measurement, for several jerk densities q_j (m^2/s^5; the EKF's acceleration-state);
- snap:     the same with the jerk as a state too and a white-snap prior (q_s, m^2/s^7; the
            EKF's jerk-state, whose snap_density is sqrt(q_s): 3 m/s^4/sqrt(Hz) from q_s 10);
- lowpass:  the input filter, but predicting across the latency with a low-passed accelerometer;
- cascade:  a [p, v, a] filter on the input filter's output and the accelerometer again.

Two motions: hand-held (25, 20, 15 mm at 0.23, 0.51, 0.79 Hz) and breathing-like (8, 2, 1 mm at
0.25, 0.5, 0.75 Hz), first with 0.165 mm per frame. Then the floor in 3-D for the hand-held
motion with 4, 2 and 1 markers in view: the mean of n markers has 0.29 / sqrt(n) mm along the
line of sight and 0.104 / sqrt(n) mm across it on each of the two other axes (the noise_along
and noise_lateral of a simulated session); the axes are independent, so the best RMS in 3-D is
sqrt(along^2 + 2 across^2) of the best 1-D filters; with 4 markers also for longer chains
(white noise on the fifth or sixth derivative), which show where smoother priors stop gaining.
(With fewer than 3 markers the attitude comes from the gyro too; its share is not in this
floor.)
Run: .venv/bin/python scripts/studies/accel_state_1d.py (about a minute).
"""

import math

import numpy as np

DT = 0.002  # IMU period (s)
DURATION_S = 30.0
LATENCY_S = 0.030
ACCEL_DENSITY = 0.02  # m/s^2/sqrt(Hz)
SCORE_AFTER = 5000  # samples (10 s)


def motion(amps_m, freqs_hz, sigma_ots_m, seed=1):
    rng = np.random.default_rng(seed)
    n = int(DURATION_S / DT)
    t = np.arange(n) * DT
    ph = rng.uniform(0, 2 * np.pi, len(amps_m))[:, None]
    w = 2 * np.pi * np.asarray(freqs_hz)[:, None]
    amps = np.asarray(amps_m)[:, None]
    p = (amps * (np.sin(w * t + ph) - np.sin(ph))).sum(0)
    a = (-amps * w**2 * np.sin(w * t + ph)).sum(0)
    accel = a + ACCEL_DENSITY / np.sqrt(DT) * rng.normal(size=n)
    ots = p + sigma_ots_m * rng.normal(size=n)  # used every 1/60 s
    return p, accel, ots


def rms_mm(estimate, p):
    m = ~np.isnan(estimate)
    m[:SCORE_AFTER] = False
    return 1e3 * np.sqrt(np.mean((estimate[m] - p[m]) ** 2))


class InputFilter:
    """[p, v] with the accelerometer as the input."""

    def __init__(self):
        self.F = np.array([[1, DT], [0, 1]])
        self.B = np.array([DT * DT / 2, DT])
        self.Q = ACCEL_DENSITY**2 * np.array([[DT**3 / 3, DT**2 / 2], [DT**2 / 2, DT]])
        self.x, self.P = np.zeros(2), np.diag([1e-6, 1.0])

    def predict(self, x, P, accel):
        return self.F @ x + self.B * accel, self.F @ P @ self.F.T + self.Q


class StateFilter:
    """[p, v, a] (order 3), [p, v, a, j] (order 4) or a longer chain of derivatives (5, 6) with
    white noise on the next derivative (density q) and the accelerometer as a measurement."""

    def __init__(self, q, order=3):
        d, f = DT, math.factorial
        self.F = np.array([[d ** (c - r) / f(c - r) if c >= r else 0.0 for c in range(order)]
                           for r in range(order)])
        # Q_rc = q d^(m_r + m_c + 1) / (m_r! m_c! (m_r + m_c + 1)), m = order - 1 - index.
        m = [order - 1 - i for i in range(order)]
        self.Q = q * np.array([[d ** (a + b + 1) / (f(a) * f(b) * (a + b + 1)) for b in m]
                               for a in m])
        self.h = np.eye(order)[2]
        self.r = ACCEL_DENSITY**2 / DT
        self.x, self.P = np.zeros(order), np.diag([1e-6, 1.0, 4.0, 10.0, 1e2, 1e3][:order])

    def predict(self, x, P, accel):
        x, P = self.F @ x, self.F @ P @ self.F.T + self.Q
        k = P @ self.h / (self.h @ P @ self.h + self.r)
        return x + k * (accel - x[2]), P - np.outer(k, self.h @ P)


def run(filt, accel, ots, sigma_ots_m, accel_out=None):
    """The filter fuses each frame at its physical time; the output at now = frame + latency and
    after it is the prediction from that frame with accel_out (the accelerometer by default).
    Frames come at 60 Hz, each at the IMU sample nearest to its time (8 or 9 samples apart)."""
    accel_out = accel if accel_out is None else accel_out
    n, lag = len(accel), int(round(LATENCY_S / DT))
    frames = np.round(np.arange(0, n * DT * 60) / 60 / DT).astype(int)
    next_frame = dict(zip(frames[:-1], frames[1:]))
    out = np.full(n, np.nan)
    x, P = filt.x, filt.P
    for k in range(n):
        x, P = filt.predict(x, P, accel[k])
        if k not in next_frame:
            continue
        every = next_frame[k] - k
        h = np.zeros(len(x))
        h[0] = 1
        gain = P @ h / (P[0, 0] + sigma_ots_m**2)
        x, P = x + gain * (ots[k] - x[0]), P - np.outer(gain, h @ P)
        xx, PP = x.copy(), P.copy()
        for j in range(1, lag + every + 1):
            if k + j >= n:
                break
            xx, PP = filt.predict(xx, PP, accel_out[k + j])
            if j >= lag:
                out[k + j] = xx[0]
    return out


def cascade(output, accel, qj, sigma_p_m):
    f = StateFilter(qj)
    H = np.array([[1, 0, 0], [0, 0, 1.0]])
    R = np.diag([sigma_p_m**2, f.r])
    x, P = f.x, f.P
    smoothed = np.full(len(output), np.nan)
    for k, z in enumerate(np.stack([np.nan_to_num(output), accel], 1)):
        x, P = f.F @ x, f.F @ P @ f.F.T + f.Q
        K = P @ H.T @ np.linalg.inv(H @ P @ H.T + R)
        x, P = x + K @ (z - H @ x), P - K @ H @ P
        smoothed[k] = x[0]
    return smoothed


def lowpass(x, cutoff_hz):
    alpha, y, s = 1 - np.exp(-2 * np.pi * cutoff_hz * DT), np.zeros_like(x), 0.0
    for k, v in enumerate(x):
        s += alpha * (v - s)
        y[k] = s
    return y


def best(filters, accel, ots, sigma_ots_m, p):
    """{label: RMS mm} of each (label, filter) and the label of the smallest."""
    scores = {label: rms_mm(run(f, accel, ots, sigma_ots_m), p) for label, f in filters}
    return scores, min(scores, key=scores.get)


def main():
    hand_held = ([0.025, 0.02, 0.015], [0.23, 0.51, 0.79])
    motions = {"hand-held": hand_held, "breathing": ([0.008, 0.002, 0.001], [0.25, 0.5, 0.75])}
    sigma = 0.165e-3
    for name, (amps, freqs) in motions.items():
        p, accel, ots = motion(amps, freqs, sigma)
        base = run(InputFilter(), accel, ots, sigma)
        print(f"{name}: input {rms_mm(base, p):.3f} mm")
        print("  state, q_j " + ", ".join(
            f"{qj:g}: {rms_mm(run(StateFilter(qj), accel, ots, sigma), p):.3f}"
            for qj in (1e-4, 1e-3, 1e-2, 0.1, 1.0)))
        print("  lowpass, cutoff Hz " + ", ".join(
            f"{fc:g}: {rms_mm(run(InputFilter(), accel, ots, sigma, lowpass(accel, fc)), p):.3f}"
            for fc in (0.5, 1, 2, 5)))
        print("  cascade, q_j " + ", ".join(
            f"{qj:g}: {rms_mm(cascade(base, accel, qj, 0.24e-3), p):.3f}"
            for qj in (1e-4, 1e-3, 1e-2, 0.1, 1.0)))

    print("hand-held in 3-D, by markers in view (best prior of each model per axis; RMS mm):")
    models = {"input": lambda: [("input", InputFilter())],
              "jerk": lambda: [(f"q_j {q:g}", StateFilter(q)) for q in (0.1, 0.25, 0.5, 1.0)],
              "snap": lambda: [(f"q_s {q:g}", StateFilter(q, order=4)) for q in (3, 10, 30, 100)],
              "order 5": lambda: [(f"q {q:g}", StateFilter(q, order=5)) for q in (100, 300, 1000)],
              "order 6": lambda: [(f"q {q:g}", StateFilter(q, order=6)) for q in (3e3, 1e4, 3e4)]}
    for markers in (4, 2, 1):
        for model, filters in models.items():
            if markers < 4 and model not in ("jerk", "snap"):
                continue
            axes = []
            for axis, sigma_marker in (("along", 0.29e-3), ("across", 0.104e-3)):
                sigma_axis = sigma_marker / np.sqrt(markers)
                p, accel, ots = motion(*hand_held, sigma_axis)
                scores, label = best(filters(), accel, ots, sigma_axis, p)
                axes.append((axis, label, scores[label]))
            along, across = axes[0][2], axes[1][2]
            print(f"  {markers} markers, {model}: " +
                  ", ".join(f"{a} {v:.3f} ({l})" for a, l, v in axes) +
                  f"; 3-D {np.hypot(along, np.sqrt(2) * across):.3f}")


if __name__ == "__main__":
    main()
