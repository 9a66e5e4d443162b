import numpy as np
import pytest

from mocomp import core


def random_pose(rng):
    xi = np.concatenate([rng.uniform(-1, 1, 3), rng.uniform(-2, 2, 3)])
    return core.ExpSe3(xi)


def test_exp_log_round_trip_on_4x4_arrays():
    rng = np.random.default_rng(1)
    for _ in range(20):
        T = random_pose(rng)
        assert T.shape == (4, 4)
        np.testing.assert_allclose(core.ExpSe3(core.LogSe3(T)), T, atol=1e-12)


def test_inverse_and_adjoint_agree_with_numpy():
    rng = np.random.default_rng(2)
    T = random_pose(rng)
    np.testing.assert_allclose(core.Inverse(T), np.linalg.inv(T), atol=1e-12)
    xi = rng.normal(size=6) * 0.1
    np.testing.assert_allclose(T @ core.ExpSe3(xi), core.ExpSe3(core.Adjoint(T) @ xi) @ T,
                               atol=1e-12)


def test_bad_pose_is_a_value_error_with_the_reason():
    with pytest.raises(ValueError, match="last row"):
        core.LogSe3(2 * np.eye(4))
    bad = np.eye(4)
    bad[0, 0] = 2
    with pytest.raises(ValueError, match="rotation"):
        core.Inverse(bad)


def test_fit_point_set_recovers_the_pose_from_three_of_four_markers():
    rng = np.random.default_rng(3)
    W_T_O = random_pose(rng)
    O_p = np.array([[0.05, 0, 0], [-0.03, 0.06, 0], [-0.04, -0.05, 0.01], [0, 0.01, 0.07]])
    W_p = (W_T_O[:3, :3] @ O_p.T).T + W_T_O[:3, 3]
    fit = core.FitPointSet(O_p, np.array([3, 0, 2]), W_p[[3, 0, 2]])
    assert fit["ok"] and fit["num_used"] == 3
    np.testing.assert_allclose(fit["W_T_body"], W_T_O, atol=1e-12)
    assert fit["rms_residual_m"] < 1e-12
    # Two markers, or collinear ones, do not fix a pose; nor does a non-finite position count.
    assert not core.FitPointSet(O_p, np.array([0, 1]), W_p[:2])["ok"]
    line = np.array([[0, 0, 0], [0.01, 0, 0], [0.02, 0, 0]])
    assert not core.FitPointSet(line, np.array([0, 1, 2]), line)["ok"]
    W_p_nan = W_p.copy()
    W_p_nan[1] = np.nan
    assert core.FitPointSet(O_p, np.arange(4), W_p_nan)["num_used"] == 3
    with pytest.raises(ValueError, match="one index per observed position"):
        core.FitPointSet(O_p, np.array([0, 1]), W_p)


def test_serial_chain_jacobian_matches_finite_differences():
    deg = np.pi / 180
    joints = [core.DhJoint(d_m=d, alpha_rad=a * deg, q_min_rad=-3, q_max_rad=3)
              for d, a in zip([0.3105, 0, 0.4, 0, 0.39, 0, 0.078], [90, -90, -90, 90, 90, -90, 0])]
    chain = core.SerialChain(joints)
    q = np.array([0.3, -0.5, 0.7, 1.1, -0.4, 0.9, 0.2])
    J = chain.GeometricJacobian(q)
    T0 = chain.ForwardKinematics(q)
    h = 1e-7
    for i in range(7):
        dq = q.copy()
        dq[i] += h
        v = (chain.ForwardKinematics(dq)[:3, 3] - T0[:3, 3]) / h
        np.testing.assert_allclose(v, J[:3, i], atol=1e-6)
    with pytest.raises(ValueError, match="7 joint values expected"):
        chain.ForwardKinematics(np.zeros(3))


def test_link_position_subtracts_the_spring_deflection():
    q = core.LinkPosition(np.array([1.0, 2.0]), np.array([10.0, -20.0]), np.array([1e4, 1e4]))
    np.testing.assert_allclose(q, [0.999, 2.002])


def _lwr_chain():
    deg = np.pi / 180
    return core.SerialChain([core.DhJoint(d_m=d, alpha_rad=a * deg, q_min_rad=-3, q_max_rad=3)
                             for d, a in zip([0.3105, 0, 0.4, 0, 0.39, 0, 0.078],
                                             [90, -90, -90, 90, 90, -90, 0])])


def test_differential_ik_reaches_a_nearby_hand_pose():
    chain = _lwr_chain()
    q0 = np.array([0.1, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0])
    goal = chain.ForwardKinematics(q0 + 0.05)
    ik = core.DifferentialIk(chain)
    ik.Reset(q0)
    for _ in range(3000):  # 1 s at 3 kHz
        status = ik.Step(goal, q0, 1 / 3000)
    assert status["position_error_m"] < 1e-6
    np.testing.assert_allclose(chain.ForwardKinematics(ik.q), goal, atol=1e-5)


def test_displacement_observer_finds_a_displaced_base():
    chain = _lwr_chain()
    q = np.array([0.1, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0])
    W_T_B, H_T_M = np.eye(4), core.ExpSe3(np.array([0, 0, 0.05, 0, 0, 0]))
    # The real base sits 1 mm off the nominal one: every frame shows it.
    B_T_Bk = core.ExpSe3(np.array([1e-3, 0, 0, 0, 0, 0]))
    obs = core.DisplacementObserver(chain, W_T_B, H_T_M, core.DisplacementObserverOptions())
    dt = 1 / 3000
    for k in range(3 * 3000):
        t = k * dt
        obs.AddRobotState(t, q)
        if k % 50 == 0 and t > 0.1:
            W_T_M = W_T_B @ B_T_Bk @ chain.ForwardKinematics(q) @ H_T_M
            assert obs.AddMarkerFrame(t, W_T_M) in ("accepted", "outside_history")
        obs.Step(t, dt)
    # 0.5 Hz low-pass after 2.9 s of frames: within 0.5 % of the displacement.
    np.testing.assert_allclose(obs.B_T_Bk[:3, 3], B_T_Bk[:3, 3], atol=5e-6)
