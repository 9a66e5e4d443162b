import numpy as np
import pytest

from mocomp import eval as ev


def tum(t, x):
    q = np.tile([0.0, 0.0, 0.0, 1.0], (len(t), 1))
    return np.column_stack([t, x, np.zeros((len(t), 2)), q])


def test_errors_pair_each_estimate_with_the_nearest_truth():
    t = np.arange(0, 1, 0.01)
    truth = tum(t, np.sin(t))
    est = tum(t[::3] + 0.001, np.sin(t[::3]) + 0.002)
    s = ev.summary(est, truth)
    assert s["rms_mm"] == pytest.approx(2.0, abs=0.01)
    assert s["rms_deg"] == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(ValueError, match="N x 8"):
        ev.errors(np.zeros((3, 7)), truth)


def test_chi2_quantiles_match_the_tables():
    # 95 % two-sided bounds from the tables: dof 3: 0.216, 9.348; dof 6: 1.237, 14.449.
    assert ev.chi2_quantile(0.975, 3) == pytest.approx(9.348, rel=0.01)
    assert ev.chi2_quantile(0.025, 6) == pytest.approx(1.237, rel=0.03)
    assert ev.chi2_quantile(0.975, 6) == pytest.approx(14.449, rel=0.01)


def test_nis_of_a_simulated_run_is_consistent(mocomp_bin, tmp_path):
    from conftest import run
    assert run([mocomp_bin, "simulate", "--experiment", "tracking", "--no-plots", "--out",
                tmp_path]).returncode == 0
    c = ev.nis_consistency(tmp_path / "estimate_tight_nis.csv")
    assert c["in_bounds"] >= 0.9
    assert 0.8 < c["mean_per_dof"] < 1.25
    truth = ev.read_tum(tmp_path / "session" / "truth" / "target.tum")
    est = ev.read_tum(tmp_path / "estimate_tight.tum")
    # The same figure as the C++ evaluation, over all samples after 2 s.
    assert ev.summary(est, truth, start_s=2.0)["rms_mm"] < 1.0


def test_nees_of_consistent_gaussian_errors_is_near_its_dof():
    rng = np.random.default_rng(3)
    n, d = 4000, 6
    A = rng.normal(size=(n, d, d)) * 0.1 + np.eye(d)
    P = A @ np.transpose(A, (0, 2, 1))
    e = np.einsum("nij,nj->ni", np.linalg.cholesky(P), rng.normal(size=(n, d)))
    r = ev.nees_consistency(e, P)
    # 4000 samples: the mean is within 0.3 of 6 (sigma 0.055) and 95 % inside the bounds.
    assert abs(r["mean"] - d) < 0.3
    assert 0.93 < r["in_bounds"] < 0.97
    r2 = ev.nees_consistency(3 * e, P)  # errors 3x larger than claimed: found
    assert r2["mean"] > 40 and r2["in_bounds"] < 0.2
