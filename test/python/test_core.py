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
