#include "hydroleg/control/qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hydroleg {

namespace {

/// The constraint normals of the active set as columns: the equalities, then the active inequalities.
Eigen::MatrixXd activeNormals(const QpProblem& p, const std::vector<int>& active) {
    const int n = static_cast<int>(p.g.size()), me = static_cast<int>(p.A_eq.rows());
    Eigen::MatrixXd N(n, me + static_cast<int>(active.size()));
    for (int i = 0; i < me; ++i) N.col(i) = p.A_eq.row(i).transpose();
    for (std::size_t k = 0; k < active.size(); ++k) N.col(me + static_cast<int>(k)) = p.A_in.row(active[k]).transpose();
    return N;
}

/// Solves [H N; Nᵀ 0]·[z; r] = [top; bottom].
bool solveKkt(const Eigen::MatrixXd& H, const Eigen::MatrixXd& N, const Eigen::VectorXd& top,
              const Eigen::VectorXd& bottom, Eigen::VectorXd& z, Eigen::VectorXd& r) {
    const int n = static_cast<int>(H.rows()), m = static_cast<int>(N.cols());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = H;
    K.topRightCorner(n, m) = N;
    K.bottomLeftCorner(m, n) = N.transpose();
    Eigen::VectorXd rhs(n + m);
    rhs << top, bottom;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) return false;
    const Eigen::VectorXd s = lu.solve(rhs);
    z = s.head(n);
    r = s.tail(m);
    return true;
}

void check(const QpProblem& p) {
    const auto n = p.g.size();
    if (p.H.rows() != n || p.H.cols() != n) throw std::invalid_argument("solveQp: H must be n × n with n = size of g");
    if (p.A_eq.rows() != p.b_eq.size() || (p.A_eq.rows() > 0 && p.A_eq.cols() != n))
        throw std::invalid_argument("solveQp: A_eq must be m_eq × n with m_eq = size of b_eq");
    if (p.A_in.rows() != p.b_in.size() || (p.A_in.rows() > 0 && p.A_in.cols() != n))
        throw std::invalid_argument("solveQp: A_in must be m_in × n with m_in = size of b_in");
    if (!(p.H - p.H.transpose()).isZero(1e-9 * (1 + p.H.norm())) || Eigen::LLT<Eigen::MatrixXd>(p.H).info() != Eigen::Success)
        throw std::invalid_argument("solveQp: H must be symmetric positive definite");
}

}  // namespace

const char* qpStatusName(QpStatus s) {
    switch (s) {
        case QpStatus::Solved: return "solved";
        case QpStatus::Infeasible: return "infeasible";
        case QpStatus::IterationLimit: return "iteration limit";
    }
    return "?";
}

QpResult solveQp(const QpProblem& p, double tolerance) {
    check(p);
    const int n = static_cast<int>(p.g.size()), me = static_cast<int>(p.A_eq.rows()), mi = static_cast<int>(p.A_in.rows());
    QpResult out;
    out.lambda_eq = Eigen::VectorXd::Zero(me);
    out.lambda_in = Eigen::VectorXd::Zero(mi);
    std::vector<int> active;  // active inequalities, in the order they were added
    Eigen::VectorXd x, u;     // u: the multipliers of the equalities, then of `active`
    // the minimum on the equalities: [H N; Nᵀ 0]·[x; μ] = [−g; b_eq], so H·x + g = N·(−μ)
    if (!solveKkt(p.H, activeNormals(p, active), -p.g, p.b_eq, x, u))
        throw std::invalid_argument("solveQp: the rows of A_eq must be independent");
    u = -u;
    const int max_iterations = 10 * (n + mi) + 100;
    auto finish = [&](QpStatus status) {
        out.status = status;
        out.x = x;
        out.lambda_eq = u.head(me);
        for (std::size_t k = 0; k < active.size(); ++k) out.lambda_in[active[k]] = u[me + static_cast<int>(k)];
        out.cost = 0.5 * x.dot(p.H * x) + p.g.dot(x);
        return out;
    };
    auto drop = [&](int k) {  // the k-th active inequality leaves the set, with its multiplier
        active.erase(active.begin() + k);
        Eigen::VectorXd v(u.size() - 1);
        v << u.head(me + k), u.tail(u.size() - me - k - 1);
        u = v;
    };
    while (out.iterations < max_iterations) {
        // the most violated inequality not in the active set
        int q = -1;
        double worst = -tolerance;
        for (int i = 0; i < mi; ++i) {
            if (std::find(active.begin(), active.end(), i) != active.end()) continue;
            const double slack = p.A_in.row(i).dot(x) - p.b_in[i];
            if (slack < worst) worst = slack, q = i;
        }
        if (q < 0) return finish(QpStatus::Solved);
        const Eigen::VectorXd np = p.A_in.row(q).transpose();
        double uq = 0;  // q's multiplier as it grows
        while (out.iterations < max_iterations) {
            ++out.iterations;
            // directions: H·z + N·r = n_q, Nᵀ·z = 0 (the active set stays active)
            Eigen::VectorXd z, r;
            const Eigen::MatrixXd N = activeNormals(p, active);
            if (!solveKkt(p.H, N, np, Eigen::VectorXd::Zero(N.cols()), z, r))
                return finish(QpStatus::IterationLimit);  // not reached with independent active normals
            // the largest step that keeps every active inequality's multiplier ≥ 0
            double t1 = std::numeric_limits<double>::infinity();
            int k_drop = -1;
            for (std::size_t k = 0; k < active.size(); ++k) {
                const double rk = r[me + static_cast<int>(k)];
                if (rk > 1e-12 && u[me + static_cast<int>(k)] / rk < t1) t1 = u[me + static_cast<int>(k)] / rk, k_drop = int(k);
            }
            // the step that makes q active
            const bool primal = z.norm() > 1e-12 * (1 + np.norm());
            const double t2 = primal ? (p.b_in[q] - np.dot(x)) / np.dot(z) : std::numeric_limits<double>::infinity();
            const double t = std::min(t1, t2);
            if (!std::isfinite(t)) return finish(QpStatus::Infeasible);  // q can be met by no x on the active set
            if (primal) x += t * z;
            u.head(u.size()) -= t * r;
            uq += t;
            if (primal && t2 <= t1) {  // q joins the active set
                active.push_back(q);
                u.conservativeResize(u.size() + 1);
                u[u.size() - 1] = uq;
                break;
            }
            drop(k_drop);  // a multiplier reached 0: that inequality leaves, and q is tried again
        }
    }
    return finish(QpStatus::IterationLimit);
}

}  // namespace hydroleg
