"""The live server end to end: `mocomp serve` on loopback, driven by pyigtl (a real OpenIGTLink
client), by raw sockets with bad messages, and by `mocomp stream`."""
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ROOT, run

pyigtl = pytest.importorskip("pyigtl", reason="pyigtl (requirements.txt) is the real client")
from mocomp import io, live  # noqa: E402


@pytest.fixture(scope="module")
def session_dir(mocomp_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("live")
    r = run([mocomp_bin, "simulate", "--experiment", "tracking", "--seed", "4", "--no-plots",
             "--out", out])
    assert r.returncode == 0, r.stderr
    return out / "session"


class Server:
    """`mocomp serve --port 0` as a subprocess; stop() sends SIGINT and returns its output."""

    def __init__(self, mocomp_bin, config, *extra):
        self.p = subprocess.Popen([str(mocomp_bin), "serve", "--config", str(config), "--port", "0",
                                   *extra],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.p.stdout.readline()
        assert "listening on 127.0.0.1:" in line, line + self.p.stderr.read()
        self.port = int(line.rsplit(":", 1)[1])

    def stop(self, sig=signal.SIGINT):
        self.p.send_signal(sig)
        out, err = self.p.communicate(timeout=10)
        assert self.p.returncode == 0, err
        return out


@pytest.fixture
def server(mocomp_bin, session_dir):
    s = Server(mocomp_bin, session_dir / "config.yaml")
    yield s
    if s.p.poll() is None:
        s.p.kill()
        s.p.wait()


def test_a_pyigtl_client_receives_target_transforms(server, session_dir):
    session = io.ReadSession(str(session_dir))
    imu, ots = np.asarray(session.imu), np.asarray(session.ots)
    client = live.connect(port=server.port)
    try:
        client.send_message(live.imu_message(imu[0, 0], imu[0, 1:4], imu[0, 4:7]))
        assert client.wait_for_message("NoEstimate", timeout=5) is not None  # before any frame
        # The first 0.2 s after that sample, in time order (a frame waits for the IMU samples
        # up to its time).
        short = type(session)()
        short.filter = session.filter
        short.imu = imu[1:][imu[1:, 0] <= 0.2]
        short.ots = ots[ots[:, 0] <= 0.2]
        t, W_T_O = live.stream(short, client, speed=0, timeout_s=1.0)
        assert len(t) > 0
        assert t[-1] == pytest.approx(short.imu[-1, 0], abs=1e-6)  # the sample's own time stamp
        # Millimetres on the wire, metres here: the target sits 1.9 m in front of the cameras.
        truth = np.asarray(session.truth_W_T_O)[np.argmin(np.abs(session.truth_t_s - t[-1]))]
        assert np.linalg.norm(W_T_O[-1][:3, 3] - truth[:3, 3]) < 2e-3
        status = client.wait_for_message("Status", timeout=5)
        assert status is not None
        assert status.string == "tracking" or status.string.startswith("counters"), status.string
    finally:
        client.stop()
    out = server.stop()
    assert f"IMU {len(short.imu) + 1}, frames {len(np.unique(short.ots[:, 0]))}" in out, out


def test_served_poses_equal_mocomp_estimate(mocomp_bin, server, session_dir, tmp_path):
    r = run([mocomp_bin, "stream", "--session", session_dir, "--to", f"127.0.0.1:{server.port}",
             "--speed", "0", "--record", tmp_path / "served.tum"])
    assert r.returncode == 0, r.stderr
    assert "answers 15001" in r.stdout
    r = run([mocomp_bin, "estimate", "--session", session_dir, "--out", tmp_path / "est.tum"])
    assert r.returncode == 0, r.stderr
    served, offline = np.loadtxt(tmp_path / "served.tum"), np.loadtxt(tmp_path / "est.tum")
    assert served.shape == offline.shape
    assert np.abs(served[:, 0] - offline[:, 0]).max() < 1e-6
    # The same filter code: float32 millimetres on the wire are the only difference.
    assert 1e3 * np.linalg.norm(served[:, 1:4] - offline[:, 1:4], axis=1).max() < 0.005
    summary = server.stop(signal.SIGTERM)
    assert "messages in" in summary and "median" in summary


def raw_message(kind, device, body, crc=None):
    header = struct.pack(">H12s20sQQQ", 1, kind.encode(), device.encode(), 0, len(body),
                         crc if crc is not None else pyigtl_crc(body))
    return header + body


def pyigtl_crc(body):
    from pyigtl.messages import CRC64  # pyigtl's CRC-64 (ECMA-182), as OpenIGTLink's

    return CRC64(body)


def test_bad_messages_are_dropped_and_counted_and_new_clients_are_served(server, session_dir):
    s = socket.create_connection(("127.0.0.1", server.port))
    body = struct.pack(">BBQ6d", 6, 0, 0, 0, 0, 0, 0, 0, 9.81)
    s.sendall(raw_message("SENSOR", "Imu", body, crc=12345))        # bad CRC
    s.sendall(raw_message("IMAGE", "Camera", b"\0" * 16))            # unknown type
    s.sendall(raw_message("SENSOR", "Imu", body))                    # good: answered
    s.settimeout(5)
    reply = s.recv(58)
    assert reply[2:8] == b"STRING"
    s.sendall(struct.pack(">H12s20sQQQ", 1, b"SENSOR", b"Imu", 0, 1 << 40, 0))  # 1 TiB body
    s.settimeout(5)
    closed = False
    try:
        while s.recv(4096):
            pass
        closed = True
    except ConnectionResetError:
        closed = True
    assert closed
    client = live.connect(port=server.port)  # the server goes on
    try:
        client.send_message(live.imu_message(0.5, [0, 0, 0], [0, 0, 9.81]))
        assert client.wait_for_message("NoEstimate", timeout=5) is not None
    finally:
        client.stop()
    out = server.stop()
    assert "bad CRC 1" in out and "unknown type 1" in out and "oversize body 1" in out


def test_stream_refuses_a_bad_address(mocomp_bin, session_dir):
    r = run([mocomp_bin, "stream", "--session", session_dir, "--to", "localhost:notaport"])
    assert r.returncode == 2 and "HOST:PORT" in r.stderr


def test_live_example_streams_and_plots(server, session_dir, tmp_path):
    r = run([sys.executable, ROOT / "examples" / "live_tracking.py", "--session", session_dir,
             "--server", f"127.0.0.1:{server.port}", "--seconds", "1.5", "--speed", "2",
             "--out", tmp_path], env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
    assert r.returncode == 0, r.stderr
    assert "Target poses" in r.stdout and (tmp_path / "live_tracking.png").stat().st_size > 0
    rms = float(r.stdout.split("RMS ")[1].split(" mm")[0])
    assert rms < 1.0  # the served estimate tracks the truth


def test_simulate_live_gives_the_in_process_figures(mocomp_bin, tmp_path):
    """The main job's robot and target against `mocomp serve --compensate` in lockstep: the same
    figures as the same run in one process (one command per IMU sample), holds included."""
    scenario = tmp_path / "short.yaml"
    scenario.write_text("description: short, with a blackout\n"
                        "scenario:\n  duration_s: 5\n  settle_s: 2\n"
                        "  blackout: {start_s: 2.0, duration_s: 0.6}\n")
    config = tmp_path / "server.yaml"
    r = run([mocomp_bin, "simulate", "--scenario", scenario, "--server-config", config])
    assert r.returncode == 0, r.stderr
    server = Server(mocomp_bin, config, "--compensate")
    try:
        out = tmp_path / "out"
        r = run([mocomp_bin, "simulate", "--scenario", scenario, "--live",
                 f"127.0.0.1:{server.port}", "--out", out])
        assert r.returncode == 0, r.stderr
        assert "mocomp serve --compensate" in r.stdout and "per IMU sample" in r.stdout
    finally:
        served = server.stop()
    seed = json.loads((out / "live_summary.json").read_text())["per_seed"][0]
    live, here = seed["live"], seed["per_imu_sample"]
    # The same filter and compensator code on the same inputs: only float32 millimetres on the
    # wire differ (1e-4 mm at 2 m), within the protocol's bound of 0.005 mm.
    for key in ("rms", "max"):
        assert abs(live["tool_error_mm"][key] - here["tool_error_mm"][key]) < 5e-3, (live, here)
    assert live["holds"] == here["holds"] >= 1  # the blackout held the robot, on both sides
    assert abs(live["hold_time_s"] - here["hold_time_s"]) < 1e-3
    # Commanding at the IMU rate costs little against commanding every robot cycle.
    assert live["tool_error_mm"]["rms"] < 1.3 * seed["per_robot_cycle"]["tool_error_mm"]["rms"]
    assert seed["live"]["status_messages"] >= 2  # following, holding (no frames), ...
    imu = 500 * 7 + 1  # settle and motion at 500 Hz
    assert f"IMU {imu}," in served and f"commands {imu}" in served and "resets 1" in served, served


def test_serve_compensate_answers_a_pyigtl_client_with_commands(mocomp_bin, tmp_path):
    config = tmp_path / "server.yaml"
    r = run([mocomp_bin, "simulate", "--server-config", config])
    assert r.returncode == 0, r.stderr
    server = Server(mocomp_bin, config, "--compensate")
    client = live.connect(port=server.port)
    try:
        client.send_message(live.imu_message(0.0, [0, 0, 0], [0, 0, 9.81]))
        assert client.wait_for_message("NoCommand", timeout=5) is not None  # no robot pose yet
        W_T_M = np.eye(4)
        W_T_M[:3, 3] = [-543.4, 698.3, 1951.5]  # mm
        client.send_message(pyigtl.TransformMessage(W_T_M, device_name="Robot", timestamp=0.001))
        client.send_message(live.imu_message(0.002, [0, 0, 0], [0, 0, 9.81]))
        command = client.wait_for_message("Command", timeout=5)
        assert command is not None
        # Not initialised (no frame yet): the supervisor holds the robot where it is.
        assert np.allclose(command.matrix[:3, 3], W_T_M[:3, 3], atol=1e-3)
    finally:
        client.stop()
    out = server.stop()
    assert "robot poses 1, commands 1" in out, out
