"""`mocomp predict` and core.MotionPredictor on respiratory traces of the shared collection's
format (a synthetic one here, so that the test needs no shared folder)."""
import numpy as np
import pytest

from conftest import run
from mocomp import core
from mocomp import io as mocomp_io


def write_trace(path, seconds=60.0):
    """Frame;Timestamp;x;y;z with decimal commas at 10 Hz (every 6th frame of 60), a terminator."""
    frames = np.arange(0, int(seconds * 60), 6)
    w = 2 * np.pi * 0.25 * frames / 60.0
    xyz = np.stack([-490 + 4 * np.sin(w), 4 + np.cos(w), 64 + 0.5 * np.sin(2 * w)], axis=1)
    xyz = np.round(xyz, 1)  # the recordings' 0.1 mm
    lines = ['"Frame";"Timestamp";"x";"y";"z"']
    for f, p in zip(frames, xyz):
        lines.append(f"{f};{int(f * 1000 / 60)};" + ";".join(f"{v:.1f}".replace(".", ",") for v in p))
    lines.append("0;0;0;0;0")
    path.write_text("\n".join(lines) + "\n")
    return frames / 60.0, xyz


@pytest.mark.parametrize("method", ["rls", "rls-analog"])
def test_predict_writes_one_row_per_sample_for_its_time_plus_the_horizon(mocomp_bin, tmp_path,
                                                                         method):
    trace = tmp_path / "trace.csv"
    t, xyz = write_trace(trace)
    out = tmp_path / "pred.csv"
    r = run([mocomp_bin, "predict", "--trace", trace, "--horizon", "0.2", "--out", out,
             "--method", method])
    assert r.returncode == 0, r.stderr
    assert out.read_text().splitlines()[0] == "t_s,x_mm,y_mm,z_mm"
    d = np.loadtxt(out, delimiter=",", skiprows=1)
    assert len(d) == len(t)
    assert np.allclose(d[:, 0], t + 0.2, atol=1e-9)
    # A periodic motion: after the first half, far closer to the truth than holding.
    truth = xyz[2:]
    e_rls = np.linalg.norm(d[:-2, 1:] - truth, axis=1)[len(t) // 2:]
    e_hold = np.linalg.norm(xyz[:-2] - truth, axis=1)[len(t) // 2:]
    assert np.sqrt(np.mean(e_rls ** 2)) < 0.3 * np.sqrt(np.mean(e_hold ** 2))

    # The same predictor from Python, numpy in and out.
    # The same samples as the CLI's, bit for bit: the analogues pick their neighbours among
    # states that the recordings' 0.1 mm steps often place at equal distances, so one ulp of a
    # sample (mm / 1e3 against mm * 1e-3) may pick another of them.
    t_read, p_read_m = mocomp_io.ReadRespiratoryTrace(str(trace))
    p = core.MotionPredictor(method, 0.2).PredictTrace(np.asarray(t_read), np.asarray(p_read_m))
    assert np.allclose(1e3 * p, d[:, 1:], atol=1e-6)


def test_predict_refuses_a_bad_method_and_a_malformed_trace(mocomp_bin, tmp_path):
    trace = tmp_path / "trace.csv"
    write_trace(trace, 5.0)
    r = run([mocomp_bin, "predict", "--trace", trace, "--out", tmp_path / "p.csv",
             "--method", "magic"])
    assert r.returncode != 0 and "magic" in r.stderr
    bad = tmp_path / "bad.csv"
    bad.write_text('"Frame";"Timestamp";"x";"y";"z"\n0;0;1,0;2,0\n')
    r = run([mocomp_bin, "predict", "--trace", bad, "--out", tmp_path / "p.csv"])
    assert r.returncode == 2 and "bad.csv:2" in r.stderr, r.stderr
    with pytest.raises(ValueError, match="unknown method"):
        core.MotionPredictor("magic")
