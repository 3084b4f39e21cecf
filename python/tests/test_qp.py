"""The dense QP of src/control/qp_solver.cpp against cvxopt's interior-point solver (Debian's
python3-cvxopt): the same minimiser on random feasible problems, and the same verdict on
random infeasible ones."""
import numpy as np

import hydroleg

from cvxopt import matrix, solvers  # python3-cvxopt, installed by install-deps.sh python

solvers.options["show_progress"] = False
solvers.options["abstol"] = 1e-11  # at 1e-12 cvxopt stops 'unknown' on some of these
solvers.options["reltol"] = 1e-11
solvers.options["feastol"] = 1e-11


def random_problem(rng, n, m_eq, m_in, infeasible=False):
    M = rng.standard_normal((n, n))
    H = M.T @ M + 0.1 * np.eye(n)
    g = 3 * rng.standard_normal(n)
    xf = rng.standard_normal(n)
    A_eq = rng.standard_normal((m_eq, n))
    b_eq = A_eq @ xf
    A_in = rng.standard_normal((m_in, n))
    b_in = A_in @ xf - np.abs(rng.standard_normal(m_in))
    if infeasible:  # a'x >= c + 1 and a'x <= c
        a, c = A_in[0], b_in[0]
        A_in = np.vstack([A_in, a, -a])
        b_in = np.concatenate([b_in, [c + 1, -c]])
    return H, g, A_eq, b_eq, A_in, b_in


def cvxopt_qp(H, g, A_eq, b_eq, A_in, b_in):
    kw = {}
    if A_eq.shape[0]:
        kw = {"A": matrix(A_eq), "b": matrix(b_eq)}
    return solvers.qp(matrix(H), matrix(g), matrix(-A_in), matrix(-b_in), **kw)


def test_random_feasible_problems_have_cvxopt_minimiser():
    rng = np.random.default_rng(33)
    worst = 0.0
    for _ in range(200):
        n = int(rng.integers(2, 9))
        H, g, A_eq, b_eq, A_in, b_in = random_problem(rng, n, int(rng.integers(0, min(2, n - 1) + 1)), int(rng.integers(1, 17)))
        ours = hydroleg.solve_qp(H, g, A_eq, b_eq, A_in, b_in)
        ref = cvxopt_qp(H, g, A_eq, b_eq, A_in, b_in)
        assert ours.status == "solved"
        assert ref["status"] == "optimal"
        x = np.array(ref["x"]).ravel()
        worst = max(worst, np.linalg.norm(ours.x - x) / (1 + np.linalg.norm(x)))
        # cvxopt's multipliers of G x <= h are ours of A_in x >= b_in
        assert np.allclose(ours.lambda_in, np.array(ref["z"]).ravel(), atol=1e-6 * (1 + np.abs(ours.lambda_in).max()))
    # observed 5.3e-10: the interior point's own accuracy at its 1e-11 tolerances
    assert worst < 5e-9


def test_random_infeasible_problems_are_infeasible_to_both():
    rng = np.random.default_rng(34)
    for _ in range(50):
        H, g, A_eq, b_eq, A_in, b_in = random_problem(rng, 4, 1, 6, infeasible=True)
        assert hydroleg.solve_qp(H, g, A_eq, b_eq, A_in, b_in).status == "infeasible"
        try:
            status = cvxopt_qp(H, g, A_eq, b_eq, A_in, b_in)["status"]
        except ValueError:  # cvxopt's iterates leave its domain on some infeasible problems
            status = "failed"
        assert status != "optimal"
