"""Talk to `mocomp serve` from Python with pyigtl (a real OpenIGTLink client).

The protocol (mocomp/net/igtl_messages.h): send SENSOR "Imu" (6 float64: wx wy wz in rad/s,
ax ay az in m/s^2, in U) and POINT "Markers" (one point per visible marker, named by its index,
position in W in millimetres, the diameter field carrying the quality in [0, 1]); every IMU
sample is answered with TRANSFORM "Target" (W_T_O, translation in mm) or STRING "NoEstimate";
STRING "Status" tells the tracking state. Header time stamps are the samples' times (IMU: when
taken, markers: the frame's receive time), on one clock.

    import mocomp.live
    client = mocomp.live.connect("127.0.0.1", 18944)
    client.send_message(mocomp.live.imu_message(t_s, gyro_radps, accel_mps2))
    client.send_message(mocomp.live.markers_message(t_s, indices, W_p_m, qualities))
    target = client.wait_for_message("Target", timeout=1.0)   # target.matrix, 4x4, mm

pyigtl keeps the newest message per device name; `stream()` sends a whole session and collects
what came back as the answers arrive.
"""
import struct
import time

import numpy as np


def _pyigtl():
    try:
        import pyigtl
    except ImportError as e:  # pragma: no cover - said clearly, not silently
        raise ImportError("mocomp.live needs pyigtl (pip install pyigtl, in requirements.txt)") from e
    return pyigtl


def imu_message(t_s, U_w, U_a):
    """SENSOR "Imu" at t_s (s): the angular rate U_w (rad/s) and specific force U_a (m/s^2)."""
    pyigtl = _pyigtl()

    class ImuMessage(pyigtl.MessageBase):
        def __init__(self):
            super().__init__(timestamp=float(t_s), device_name="Imu")
            self._message_type = "SENSOR"
            self._valid_message = True

        def _pack_content(self):
            # larray, status, unit (none), then the six values.
            return struct.pack(">BBQ6d", 6, 0, 0, *np.asarray(U_w, float), *np.asarray(U_a, float))

    return ImuMessage()


def markers_message(t_s, indices, W_p_m, qualities):
    """POINT "Markers" received at t_s (s): marker indices, positions in W (m), qualities."""
    pyigtl = _pyigtl()
    W_p_mm = 1e3 * np.asarray(W_p_m, float).reshape(-1, 3)
    return pyigtl.PointMessage(positions=W_p_mm, names=[str(int(j)) for j in indices],
                               diameters=[float(q) for q in qualities], timestamp=float(t_s),
                               device_name="Markers")


def connect(host="127.0.0.1", port=18944):
    """A pyigtl client connected to a server (waits up to 5 s for the connection)."""
    client = _pyigtl().OpenIGTLinkClient(host=host, port=port)
    for _ in range(500):
        if client.is_connected():
            return client
        time.sleep(0.01)
    client.stop()
    raise ConnectionError(f"no OpenIGTLink server at {host}:{port}")


def stream(session, client, speed=1.0, timeout_s=2.0):
    """Sends a session (mocomp.io.ReadSession) in time order, an IMU sample before a frame of
    the same time, at `speed` times real time, and returns the Target poses heard: (t_s, N x 4
    x 4 with the translation in m). pyigtl keeps the newest message of each device, so a pose
    is heard once per IMU sample only when the client keeps up (speed 1 does on any machine)."""
    imu = np.asarray(session.imu)
    ots = np.asarray(session.ots)
    frames = np.unique(ots[:, 0]) if len(ots) else np.empty(0)
    times, poses = [], []
    last_stamp = None

    def listen():
        nonlocal last_stamp
        m = client.get_latest_messages()
        for msg in m:
            if msg.device_name == "Target" and msg.timestamp != last_stamp:
                last_stamp = msg.timestamp
                T = np.array(msg.matrix, float)
                T[:3, 3] *= 1e-3
                times.append(msg.timestamp)
                poses.append(T)

    start = time.monotonic()
    t0 = imu[0, 0] if len(imu) else 0.0
    i = k = 0
    while i < len(imu) or k < len(frames):
        is_imu = k >= len(frames) or (i < len(imu) and imu[i, 0] <= frames[k])
        t = imu[i, 0] if is_imu else frames[k]
        if speed > 0:
            while time.monotonic() - start < (t - t0) / speed:
                listen()
                time.sleep(0.0005)
        if is_imu:
            client.send_message(imu_message(t, imu[i, 1:4], imu[i, 4:7]), wait=True)
            i += 1
        else:
            rows = ots[ots[:, 0] == t]
            client.send_message(markers_message(t, rows[:, 1], rows[:, 2:5], rows[:, 5]), wait=True)
            k += 1
        listen()
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        listen()
        time.sleep(0.01)
    return np.array(times), np.array(poses).reshape(-1, 4, 4)
