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
(white noise on the fifth to eighth derivative), which show where smoother priors stop gaining.
(With fewer than 3 markers the attitude comes from the gyro too; its share is not in this
floor.) Last, along the line of sight with 4 markers, priors that know the motion's band
(nothing a hand-held target guarantees): a damped chain whose velocity has the spectrum of
white noise through (s + w)^4 at 0.5 and 1 Hz, and a bank of lightly damped resonators at
0.1, 0.2, ..., 1.0 Hz; and where the floor comes from: the steady-state sigma of the snap
filter at the frame's time and at the output 30-46 ms later, with and without the
accelerometer.
Run: .venv/bin/python scripts/studies/accel_state_1d.py (about two minutes).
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
        self.h_position = np.eye(2)[0]
        self.x, self.P = np.zeros(2), np.diag([1e-6, 1.0])

    def predict(self, x, P, accel):
        return self.F @ x + self.B * accel, self.F @ P @ self.F.T + self.Q


def expm(m):
    """exp(m) by scaling and squaring of its Taylor series (numpy has none)."""
    k = max(0, int(np.ceil(np.log2(max(np.abs(m).sum(1).max(), 1e-300)))) + 1)
    x, e, term = m / 2.0**k, np.eye(len(m)), np.eye(len(m))
    for i in range(1, 20):
        term = term @ x / i
        e = e + term
    for _ in range(k):
        e = e @ e
    return e


class LinearPrior:
    """A linear prior with transition F and process noise Q per IMU period; the accelerometer
    measures h x (a sample in every predict), the OTS h_position x."""

    def __init__(self, F, Q, h, h_position, P0):
        self.F, self.Q, self.h, self.h_position = F, Q, h, h_position
        self.r = ACCEL_DENSITY**2 / DT
        self.x, self.P = np.zeros(len(F)), P0

    def predict(self, x, P, accel):
        x, P = self.F @ x, self.F @ P @ self.F.T + self.Q
        k = P @ self.h / (self.h @ P @ self.h + self.r)
        return x + k * (accel - self.h @ x), P - np.outer(k, self.h @ P)


def discretise(a, qc):
    """F, Q over one IMU period of x' = A x + w, w white with spectral density qc (Van Loan)."""
    n = len(a)
    m = np.zeros((2 * n, 2 * n))
    m[:n, :n], m[:n, n:], m[n:, n:] = -a, qc, a.T
    e = expm(m * DT)
    return e[n:, n:].T, e[n:, n:].T @ e[:n, n:]


CHAIN_P0 = [1e-6, 1.0, 4.0, 10.0, 1e2, 1e3, 1e4, 1e5]


class StateFilter(LinearPrior):
    """[p, v, a] (order 3), [p, v, a, j] (order 4) or a longer chain of derivatives (5 to 8)
    with white noise on the next derivative (density q) and the accelerometer as a
    measurement."""

    def __init__(self, q, order=3):
        d, f = DT, math.factorial
        F = np.array([[d ** (c - r) / f(c - r) if c >= r else 0.0 for c in range(order)]
                      for r in range(order)])
        # Q_rc = q d^(m_r + m_c + 1) / (m_r! m_c! (m_r + m_c + 1)), m = order - 1 - index.
        m = [order - 1 - i for i in range(order)]
        Q = q * np.array([[d ** (a + b + 1) / (f(a) * f(b) * (a + b + 1)) for b in m]
                          for a in m])
        super().__init__(F, Q, np.eye(order)[2], np.eye(order)[0], np.diag(CHAIN_P0[:order]))


def damped_chain(q, order, cutoff_hz):
    """[p, v, a, ...]: the velocity is white noise (density q on the top derivative) through
    (s + w)^(order - 1), a stationary prior with little power above the cutoff."""
    a, w = np.eye(order, k=1), 2 * np.pi * cutoff_hz
    a[-1, 1:] = [-math.comb(order - 1, k) * w ** (order - 1 - k) for k in range(order - 1)]
    top = np.eye(order)[-1]
    return LinearPrior(*discretise(a, q * np.outer(top, top)), np.eye(order)[2], np.eye(order)[0],
                       np.diag(CHAIN_P0[:order]))


def resonator_bank(q, freqs_hz, damping=0.005):
    """The position is a constant plus a sum of resonators x_k'' = -w^2 x_k - 2 z w x_k' + w_k,
    each driven by its own white noise of density q: a prior that knows the motion's band."""
    n = 1 + 2 * len(freqs_hz)
    a, qc = np.zeros((n, n)), np.zeros((n, n))
    for k, f in enumerate(freqs_hz):
        w, i = 2 * np.pi * f, 1 + 2 * k
        a[i, i + 1], a[i + 1, i], a[i + 1, i + 1] = 1.0, -w * w, -2 * damping * w
        qc[i + 1, i + 1] = q
    p0 = 1e-3 * np.eye(n)
    p0[0, 0] = 1e-6
    return LinearPrior(*discretise(a, qc), a[2::2].sum(0),
                       np.r_[1.0, np.tile([1.0, 0.0], len(freqs_hz))], p0)


def steady_sigmas_mm(filt, sigma_ots_m, frames=600):
    """Steady-state sigma of the position at a frame's time (after its update) and the RMS
    sigma of the output 30-46 ms later, from the covariance recursion alone (over the last
    three frames, 8, 8 and 9 IMU periods apart)."""
    lag, h, P = int(round(LATENCY_S / DT)), filt.h_position, filt.P
    x, at_frame, out = np.zeros(len(P)), [], []
    for i in range(frames):
        every = (8, 8, 9)[i % 3]
        gain = P @ h / (h @ P @ h + sigma_ots_m**2)
        P, last = P - np.outer(gain, h @ P), i >= frames - 3
        PP = P
        for j in range(1, lag + every + 1):
            PP = filt.predict(x, PP, 0.0)[1]
            if j >= lag and last:
                out.append(h @ PP @ h)
        if last:
            at_frame.append(h @ P @ h)
        for _ in range(every):
            P = filt.predict(x, P, 0.0)[1]
    return 1e3 * np.sqrt(np.mean(at_frame)), 1e3 * np.sqrt(np.mean(out))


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
        h = filt.h_position
        gain = P @ h / (h @ P @ h + sigma_ots_m**2)
        x, P = x + gain * (ots[k] - h @ x), P - np.outer(gain, h @ P)
        xx, PP = x.copy(), P.copy()
        for j in range(1, lag + every + 1):
            if k + j >= n:
                break
            xx, PP = filt.predict(xx, PP, accel_out[k + j])
            if j >= lag:
                out[k + j] = h @ xx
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
              "order 6": lambda: [(f"q {q:g}", StateFilter(q, order=6)) for q in (3e3, 1e4, 3e4)],
              "order 7": lambda: [(f"q {q:g}", StateFilter(q, order=7)) for q in (1e5, 3e5, 1e6)],
              "order 8": lambda: [(f"q {q:g}", StateFilter(q, order=8)) for q in (1e6, 3e6, 1e7)]}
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

    print("priors that know the motion's band, along the line of sight, 4 markers (RMS mm):")
    sigma_axis = 0.29e-3 / 2
    p, accel, ots = motion(*hand_held, sigma_axis)
    resonators = np.arange(1, 11) / 10.0
    band = {"damped chain, order 5, 0.5 Hz": [(f"q {q:g}", damped_chain(q, 5, 0.5))
                                              for q in (300, 1000, 3000)],
            "damped chain, order 5, 1 Hz": [(f"q {q:g}", damped_chain(q, 5, 1.0))
                                            for q in (3000, 1e4, 3e4)],
            "resonators at 0.1, 0.2, ..., 1.0 Hz": [(f"q {q:g}", resonator_bank(q, resonators))
                                                    for q in (1e-5, 3e-5, 1e-4)]}
    for name, filters in band.items():
        scores, label = best(filters, accel, ots, sigma_axis, p)
        print(f"  {name}: {scores[label]:.3f} ({label})")
    with_accel, without = StateFilter(10, order=4), StateFilter(10, order=4)
    without.r *= 1e8
    print("where the floor comes from (snap prior q_s 10, along the line of sight, 4 markers): "
          "steady-state sigma at the frame's time %.3f mm, at the output %.3f mm; "
          "without the accelerometer %.3f / %.3f mm" % (*steady_sigmas_mm(with_accel, sigma_axis),
                                                       *steady_sigmas_mm(without, sigma_axis)))


if __name__ == "__main__":
    main()
