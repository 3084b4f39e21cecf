#include "hydroleg/control/lqr.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hydroleg {

using Eigen::MatrixXd;

MatrixXd riccatiResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                         const MatrixXd& R, const MatrixXd& P) {
    const MatrixXd BRinvBt = B * R.ldlt().solve(B.transpose());
    return A.transpose() * P + P * A - P * BRinvBt * P + Q;
}

MatrixXd solveLyapunov(const MatrixXd& A, const MatrixXd& C) {
    const Eigen::Index n = A.rows();
    const MatrixXd I = MatrixXd::Identity(n, n);
    // vec(A'X + XA) = (I ⊗ A' + A' ⊗ I) vec(X)
    MatrixXd L = MatrixXd::Zero(n * n, n * n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            L.block(i * n, j * n, n, n) += I(i, j) * A.transpose();
            L.block(i * n, j * n, n, n) += A(j, i) * I;
        }
    const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
    Eigen::FullPivLU<MatrixXd> lu(L);
    if (!lu.isInvertible()) throw std::runtime_error("Lyapunov equation is singular");
    Eigen::VectorXd x = lu.solve(-c);
    MatrixXd X = Eigen::Map<MatrixXd>(x.data(), n, n);
    return 0.5 * (X + X.transpose());
}

namespace {

void checkInputs(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
    const auto n = A.rows();
    std::ostringstream err;
    if (A.cols() != n) err << "A must be square (got " << A.rows() << "x" << A.cols() << ")";
    else if (B.rows() != n) err << "B must have " << n << " rows (got " << B.rows() << ")";
    else if (Q.rows() != n || Q.cols() != n) err << "Q must be " << n << "x" << n;
    else if (R.rows() != B.cols() || R.cols() != B.cols())
        err << "R must be " << B.cols() << "x" << B.cols();
    else if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
        err << "A, B, Q and R must be finite";
    else if ((Q - Q.transpose()).norm() > 1e-12 * Q.norm()) err << "Q must be symmetric";
    else if ((R - R.transpose()).norm() > 1e-12 * R.norm()) err << "R must be symmetric";
    else if (Eigen::SelfAdjointEigenSolver<MatrixXd>(Q).eigenvalues().minCoeff() < 0)
        err << "Q must be positive semidefinite";
    else if (Eigen::SelfAdjointEigenSolver<MatrixXd>(R).eigenvalues().minCoeff() <= 0)
        err << "R must be positive definite";
    if (!err.str().empty()) throw std::invalid_argument("LQR: " + err.str());
}

}  // namespace

LqrResult solveLqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
    checkInputs(A, B, Q, R);
    const Eigen::Index n = A.rows();
    const MatrixXd Rinv_Bt = R.ldlt().solve(B.transpose());
    const MatrixXd G = B * Rinv_Bt;

    // Stable invariant subspace of H = [A, −G; −Q, −A'].
    MatrixXd H(2 * n, 2 * n);
    H << A, -G, -Q, -A.transpose();
    Eigen::ComplexEigenSolver<MatrixXd> ces(H);
    if (ces.info() != Eigen::Success) throw std::runtime_error("LQR: Hamiltonian eigensolver failed");
    std::vector<Eigen::Index> stable;
    for (Eigen::Index i = 0; i < 2 * n; ++i)
        if (ces.eigenvalues()(i).real() < 0) stable.push_back(i);
    if (static_cast<Eigen::Index>(stable.size()) != n)
        throw std::runtime_error("LQR: Hamiltonian has eigenvalues on the imaginary axis; "
                                 "(A, B) is not stabilisable or (A, Q) not detectable");
    Eigen::MatrixXcd U(2 * n, n);
    for (Eigen::Index k = 0; k < n; ++k) U.col(k) = ces.eigenvectors().col(stable[k]);
    const Eigen::MatrixXcd U1 = U.topRows(n), U2 = U.bottomRows(n);
    Eigen::FullPivLU<Eigen::MatrixXcd> U1_lu(U1);
    if (!U1_lu.isInvertible())
        throw std::runtime_error("LQR: no stabilising solution ((A, B) not stabilisable)");
    MatrixXd P = (U2 * U1_lu.inverse()).real();
    P = 0.5 * (P + P.transpose());

    // Newton–Kleinman: P_{k+1} solves (A−GP_k)'P + P(A−GP_k) + Q + P_k G P_k = 0.
    const double qnorm = std::max(Q.norm(), 1e-300);
    double best = riccatiResidual(A, B, Q, R, P).norm() / qnorm;
    for (int it = 0; it < 50 && best > 1e-15; ++it) {
        const MatrixXd Acl = A - G * P;
        if (Eigen::ComplexEigenSolver<MatrixXd>(Acl).eigenvalues().real().maxCoeff() >= 0) break;
        MatrixXd next = solveLyapunov(Acl, Q + P * G * P);
        const double r = riccatiResidual(A, B, Q, R, next).norm() / qnorm;
        if (!(r < best)) break;
        P = next;
        best = r;
    }

    LqrResult out;
    out.P = P;
    out.K = Rinv_Bt * P;
    out.poles = Eigen::ComplexEigenSolver<MatrixXd>(A - B * out.K).eigenvalues();
    out.relative_residual = best;
    if (!out.P.allFinite() || !(out.poles.real().maxCoeff() < 0))
        throw std::runtime_error("LQR: no stabilising solution (closed loop not stable)");
    return out;
}

MatrixXd dareResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                      const MatrixXd& P) {
    const MatrixXd BtPA = B.transpose() * P * A;
    return A.transpose() * P * A - P - BtPA.transpose() * (R + B.transpose() * P * B).ldlt().solve(BtPA) + Q;
}

MatrixXd solveDiscreteLyapunov(const MatrixXd& A, const MatrixXd& M) {
    MatrixXd X = M, Ak = A;
    for (int it = 0; it < 100; ++it) {
        const MatrixXd step = Ak.transpose() * X * Ak;
        X += step;
        Ak = Ak * Ak;
        if (!X.allFinite()) break;
        // the largest entries (a Frobenius norm of huge entries overflows to inf ≤ inf)
        if (step.cwiseAbs().maxCoeff() <= 1e-17 * X.cwiseAbs().maxCoeff()) return 0.5 * (X + X.transpose());
    }
    throw std::runtime_error("discrete Lyapunov equation: A is not Schur stable");
}

DlqrResult solveDlqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
    checkInputs(A, B, Q, R);
    const Eigen::Index n = A.rows();
    const MatrixXd I = MatrixXd::Identity(n, n);
    DlqrResult out;
    // doubling
    MatrixXd Ak = A, G = B * R.ldlt().solve(B.transpose()), H = Q;
    bool converged = false;
    for (int it = 0; it < 60 && !converged; ++it) {
        const Eigen::PartialPivLU<MatrixXd> W(I + G * H);
        const MatrixXd WinvA = W.solve(Ak), WinvG = W.solve(G);
        const MatrixXd H1 = H + Ak.transpose() * H * WinvA;
        G = G + Ak * WinvG * Ak.transpose();
        Ak = Ak * WinvA;
        converged = (H1 - H).norm() <= 1e-15 * H1.norm();
        H = 0.5 * (H1 + H1.transpose());
        ++out.doubling_steps;
        if (!H.allFinite()) break;
    }
    if (!converged || !H.allFinite())
        throw std::runtime_error("discrete LQR: the doubling did not converge ((A, B) not stabilisable?)");
    MatrixXd P = H;
    auto gain = [&](const MatrixXd& X) {
        return MatrixXd((R + B.transpose() * X * B).ldlt().solve(B.transpose() * X * A));
    };
    const double qnorm = std::max(Q.norm(), 1e-300);
    double best = dareResidual(A, B, Q, R, P).norm() / qnorm;
    // Hewer: P_{k+1} = (A − BK_k)' P_{k+1} (A − BK_k) + Q + K_k' R K_k
    for (int it = 0; it < 10 && best > 1e-15; ++it) {
        const MatrixXd K = gain(P);
        const MatrixXd Ac = A - B * K;
        if (Eigen::ComplexEigenSolver<MatrixXd>(Ac).eigenvalues().cwiseAbs().maxCoeff() >= 1) break;
        const MatrixXd next = solveDiscreteLyapunov(Ac, Q + K.transpose() * R * K);
        const double r = dareResidual(A, B, Q, R, next).norm() / qnorm;
        if (!(r < best)) break;
        P = next;
        best = r;
    }
    out.P = P;
    out.K = gain(P);
    out.poles = Eigen::ComplexEigenSolver<MatrixXd>(A - B * out.K).eigenvalues();
    out.relative_residual = best;
    if (!out.K.allFinite() || !(out.poles.cwiseAbs().maxCoeff() < 1))
        throw std::runtime_error("discrete LQR: no stabilising solution (closed loop not stable)");
    return out;
}


}  // namespace hydroleg
