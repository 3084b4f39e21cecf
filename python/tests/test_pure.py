"""The pure parts against SciPy and closed forms: LQR, the actuator law, the ZMP, preview gains, the model."""
import numpy as np
import pytest
import scipy.linalg

import hydroleg


def joint_models():
    """The 3-state joint models x = [θ, θ̇, τ] of the shipped robot (eq. 1, 3, 4), and random ones."""
    m = hydroleg.model()
    Q, R = np.array(m["lqr"]["Q"]), np.array([[m["lqr"]["R"]]])
    out = []
    for name in ("l_hip_pitch", "l_knee_pitch", "l_ankle_roll"):
        p = m["joints"][name]["actuator"]
        inertia = 2.0  # kg·m², a link's order of magnitude; the solver sees only the numbers
        A = np.array([[0, 1, 0], [0, -m["joint_damping_Nms_per_rad"] / inertia, 1 / inertia], [0, -p["a"], -p["b"]]])
        B = np.array([[0], [0], [p["c"]]])
        out.append((A, B, Q, R))
    rng = np.random.default_rng(18)
    for n, k in ((3, 1), (6, 2), (8, 3)):
        A = rng.normal(size=(n, n))
        B = rng.normal(size=(n, k))
        G = rng.normal(size=(n, n))
        out.append((A, B, G @ G.T + n * np.eye(n), np.eye(k) * 0.1))
    return out


def same_poles(a, b):
    """Each pole of a has one of b within 1e-8 of its size (conjugate pairs in any order)."""
    assert len(a) == len(b)
    for p in a:
        assert np.min(np.abs(b - p)) <= 1e-8 * max(1.0, abs(p)), p


@pytest.mark.parametrize("case", range(6))
def test_lqr_against_scipy(case):
    A, B, Q, R = joint_models()[case]
    r = hydroleg.lqr(A, B, Q, R)
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    # relative to SciPy's: observed ≤ 8.4e-14 (P) and 5.6e-14 (K) over these six
    assert np.linalg.norm(r.P - P) <= 1e-12 * np.linalg.norm(P)
    K = np.linalg.solve(R, B.T @ P)
    assert np.linalg.norm(r.K - K) <= 1e-12 * np.linalg.norm(K)
    assert np.all(np.linalg.eigvals(A - B @ r.K).real < 0)
    same_poles(r.poles, np.linalg.eigvals(A - B @ r.K))


@pytest.mark.parametrize("case", range(3, 6))
def test_dlqr_against_scipy(case):
    A, B, Q, R = joint_models()[case]
    A = scipy.linalg.expm(0.01 * A)  # a discrete system from the continuous one
    B = 0.01 * B
    r = hydroleg.dlqr(A, B, Q, R)
    P = scipy.linalg.solve_discrete_are(A, B, Q, R)
    # observed ≤ 1.1e-12 (P) and 8.2e-13 (K)
    assert np.linalg.norm(r.P - P) <= 1e-11 * np.linalg.norm(P)
    K = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
    assert np.linalg.norm(r.K - K) <= 1e-11 * np.linalg.norm(K)


def test_lqr_rejects_an_unstabilisable_pair():
    with pytest.raises((RuntimeError, ValueError)):
        hydroleg.lqr(np.eye(2), np.zeros((2, 1)), np.eye(2), np.eye(1))


def test_torque_rate_is_the_actuator_law_and_broadcasts():
    p = {"a": 2.0e4, "b": 30.0, "c": 0.05, "u_max": 32000, "arm_c0": 1.0, "arm_c1": 0.2}  # the command saturates first
    theta = np.linspace(-0.5, 0.5, 7)
    thd, tau = 0.3, 40.0
    u = np.array([-40000, -100, 0, 50, 1000, 20000, 40000.0])
    C = p["arm_c0"] + p["arm_c1"] * theta
    want = -C**2 * p["a"] * thd - p["b"] * tau + C * p["c"] * np.clip(u, -p["u_max"], p["u_max"])
    got = hydroleg.torque_rate(p, theta, thd, tau, u)
    assert got.shape == (7,)
    assert np.allclose(got, want, rtol=1e-14, atol=0)
    assert hydroleg.torque_rate(p, 0.0, 0.0, 0.0, 1.0) == pytest.approx(0.05, rel=1e-15)
    with pytest.raises(KeyError):
        hydroleg.torque_rate({"a": 1, "b": 1, "c": 1, "gain": 2}, 0, 0, 0, 0)


def test_zmp_from_wrenches_by_hand():
    left = {"origin": [0.1, 0.1, 0.03], "force": [0, 0, 300.0], "moment": [0, 0, 0]}
    right = ([0.1, -0.1, 0.03], [0, 0, 100.0], [0, 0, 0])
    # vertical loads only: the load-weighted mean of the sensor origins
    assert hydroleg.zmp_from_wrenches(left, right) == pytest.approx([0.1, 0.05], abs=1e-15)
    # a moment about x shifts y by m_x / F_z; a lateral force at height shifts it by −h·f_y / F_z
    tilted = {"origin": [0, 0, 0.03], "force": [0, 20.0, 400.0], "moment": [8.0, 0, 0]}
    none = {"origin": [0, 0, 0], "force": [0, 0, 0], "moment": [0, 0, 0]}
    assert hydroleg.zmp_from_wrenches(tilted, none) == pytest.approx([0, (8.0 - 0.03 * 20.0) / 400.0], abs=1e-15)
    assert hydroleg.zmp_from_wrenches(none, none, min_load_N=20) is None


def test_preview_gains_against_scipy():
    g = hydroleg.preview_gains(0.8, 9.81, 0.005, q_error=1.0, r_jerk=1e-6, preview_samples=400)
    T, z = 0.005, 0.8
    assert np.allclose(g.A, [[1, T, T * T / 2], [0, 1, T], [0, 0, 1]])
    assert np.allclose(g.C, [[1, 0, -z / 9.81]])
    Q = g.C.reshape(3, 1) @ g.C.reshape(1, 3)
    B = g.B.reshape(3, 1)
    P = scipy.linalg.solve_discrete_are(g.A, B, Q, np.array([[1e-6]]))
    s = 1e-6 + (B.T @ P @ B).item()
    K = (B.T @ P @ g.A) / s
    assert np.linalg.norm(g.K - K.ravel()) <= 1e-11 * np.linalg.norm(K)  # observed 1.0e-12
    # Kajita's preview gains: f_j = Bᵀ ((A − BK)ᵀ)^(j−1) Cᵀ Q_e / s
    Ac = g.A - B @ K
    v = g.C.reshape(3, 1).copy()
    f = []
    for _ in range(400):
        f.append((B.T @ v).item() / s)
        v = Ac.T @ v
    assert np.linalg.norm(np.asarray(g.f) - f) <= 1e-10 * np.linalg.norm(f)
    assert abs(g.f[-1]) < 1e-3 * max(abs(x) for x in g.f)  # the far future hardly counts


def test_model_numbers():
    m = hydroleg.model()
    names = hydroleg.joint_names()
    assert len(names) == 14 and names[0] == "l_hip_yaw" and names[-1] == "r_ankle_roll"
    assert set(m["joints"]) == set(names)
    assert m["total_mass_kg"] == pytest.approx(sum(l["mass_kg"] for l in m["links"].values()), rel=1e-12)
    assert m["total_mass_kg"] == pytest.approx(80, rel=0.05)  # the paper's 80 kg robot
    knee = m["joints"]["l_knee_pitch"]
    assert knee["actuator"] == m["joints"]["r_knee_pitch"]["actuator"]  # mirrored over the legs
    assert all(knee["gains"][mode]["k1"] > 0 for mode in ("low", "middle", "high"))
    assert len(m["feet"]["sole_points_m"]) == 8
