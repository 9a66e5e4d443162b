"""Live tracking over OpenIGTLink: streams a session folder to a running `mocomp serve` with
pyigtl, at real time, and plots the Target poses that came back against the session's truth.

    build/tools/mocomp serve --config SESSION/config.yaml &            # port 18944
    PYTHONPATH=python .venv/bin/python examples/live_tracking.py --session SESSION [--seconds 5]

Without --session it simulates a short tracking session first (mocomp.sim) and writes it to
--out. The same server is what 3D Slicer (OpenIGTLinkIF) or PLUS would connect to.
"""
import argparse
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mocomp import core, io, live, sim  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--session", help="a session folder (default: simulate one into --out)")
    p.add_argument("--server", default="127.0.0.1:18944", help="HOST:PORT of mocomp serve")
    p.add_argument("--seconds", type=float, default=5.0, help="how much of the session to send")
    p.add_argument("--speed", type=float, default=1.0, help="times real time")
    p.add_argument("--out", default="results/live_tracking")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.session:
        if not pathlib.Path(a.session, "config.yaml").is_file():
            print(f"live_tracking: {a.session}: not a session folder (config.yaml not found)",
                  file=sys.stderr)
            return 2
        session = io.ReadSession(a.session)
    else:
        sc = sim.TrackingScenario()
        sc.duration_s = a.seconds
        session = sim.SimulateTrackingSession(sc)
        a.session = os.path.join(a.out, "session")
        io.WriteSession(a.session, session)
        print(f"simulated {a.seconds} s into {a.session}: start the server on its config.yaml")
    # The first seconds only (pyigtl sends one message at a time).
    short = core.TrackingSession()
    short.filter = session.filter
    short.imu = session.imu[session.imu[:, 0] <= a.seconds]
    short.ots = session.ots[session.ots[:, 0] <= a.seconds]
    host, port = a.server.rsplit(":", 1)
    client = live.connect(host, int(port))
    try:
        t, W_T_O = live.stream(short, client, speed=a.speed)
    finally:
        client.stop()
    print(f"sent {len(short.imu)} IMU samples and {len(np.unique(short.ots[:, 0]))} frames; "
          f"heard {len(t)} Target poses")
    if len(t) == 0:
        print("live_tracking: no Target pose came back", file=sys.stderr)
        return 1
    fig, ax = plt.subplots(figsize=(9, 4))
    for i, axis in enumerate("xyz"):
        ax.plot(t, 1e3 * W_T_O[:, i, 3], ".", ms=2, label=f"served {axis}")
    truth_t = np.asarray(session.truth_t_s)
    if len(truth_t):
        keep = truth_t <= a.seconds
        truth = np.asarray(session.truth_W_T_O)[keep]
        for i in range(3):
            ax.plot(truth_t[keep], 1e3 * truth[:, i, 3], "k-", lw=0.8)
        err = [np.linalg.norm(W_T_O[k, :3, 3] - truth[np.argmin(np.abs(truth_t[keep] - tk)), :3, 3])
               for k, tk in enumerate(t)]
        print(f"served against the truth: RMS {1e3 * np.sqrt(np.mean(np.square(err))):.3f} mm")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("W_p_O (mm)")
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    png = os.path.join(a.out, "live_tracking.png")
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
