#include "hydroleg/control/zmp_pendulum.h"

#include "hydroleg/control/lqr.h"

#include "hydroleg/control/zoh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hydroleg {

PendulumModel pendulumModel(const PendulumParams& p) {
    const double m = p.mass_kg, h = p.com_height_m, K = p.stiffness_Nm_per_rad,
                 c = p.damping_Nms_per_rad, a = p.pelvis_share, g = p.gravity_mps2;
    if (!(m > 0 && h > 0 && c >= 0 && a > 0 && g > 0))
        throw std::invalid_argument("pendulum: mass, height, share and gravity must be > 0, damping >= 0");
    if (!(K > m * g * h))
        throw std::invalid_argument("pendulum: stiffness must exceed m·g·h (it would fall)");
    const double I = m * h * h;
    PendulumModel M;
    M.A << 0, 1, 0,                                   //
        g / h - K / I, -c / I, K * a / (I * h),       //
        0, 0, 0;
    M.B << 0, c * a / (I * h), 1;
    M.C << K / (m * g), c / (m * g), -K * a / (m * g * h);
    M.D = -c * a / (m * g * h);
    return M;
}

double staticZmp(const PendulumParams& p, double pelvis_y) {
    const double K = p.stiffness_Nm_per_rad;
    return p.pelvis_share * pelvis_y * K / (K - p.mass_kg * p.gravity_mps2 * p.com_height_m);
}

namespace {

double uniformStep(const std::vector<double>& t) {
    if (t.size() < 3) throw std::invalid_argument("pendulum: need at least 3 samples");
    const double dt = (t.back() - t.front()) / (t.size() - 1);
    for (size_t k = 1; k < t.size(); ++k)
        if (std::abs(t[k] - t[k - 1] - dt) > 1e-6 * dt + 1e-12)
            throw std::invalid_argument("pendulum: samples must be equally spaced in time");
    return dt;
}

std::vector<double> simulateUniform(const PendulumParams& p, double dt, const std::vector<double>& y) {
    const PendulumModel M = pendulumModel(p);
    Eigen::Matrix3d Phi;
    Eigen::Matrix<double, 3, 1> Gamma;
    discretizeZoh<3, 1>(M.A, M.B, dt, Phi, Gamma);
    Eigen::Vector3d x(0, 0, y.front());
    // Start at rest with the pelvis where the data starts: the lean that holds it there.
    x(0) = p.pelvis_share * y.front() * p.stiffness_Nm_per_rad /
           (p.com_height_m * (p.stiffness_Nm_per_rad - p.mass_kg * p.gravity_mps2 * p.com_height_m));
    std::vector<double> out(y.size());
    double v = 0;
    for (size_t k = 0; k < y.size(); ++k) {
        v = k + 1 < y.size() ? (y[k + 1] - y[k]) / dt : v;
        out[k] = M.C * x + M.D * v;
        x = Phi * x + Gamma * v;
        x(2) = k + 1 < y.size() ? y[k + 1] : x(2);  // no drift of the integrated input
    }
    return out;
}

}  // namespace

std::vector<double> simulateZmp(const PendulumParams& p, const std::vector<double>& t,
                                const std::vector<double>& pelvis_y) {
    if (t.size() != pelvis_y.size()) throw std::invalid_argument("pendulum: t and y sizes differ");
    return simulateUniform(p, uniformStep(t), pelvis_y);
}

PendulumFit fitPendulum(const PendulumParams& known, const std::vector<double>& t,
                        const std::vector<double>& pelvis_y, const std::vector<double>& zmp) {
    if (t.size() != zmp.size() || t.size() != pelvis_y.size())
        throw std::invalid_argument("fitPendulum: sizes differ");
    const double dt = uniformStep(t);
    const double mgh = known.mass_kg * known.gravity_mps2 * known.com_height_m;
    const double I = known.mass_kg * known.com_height_m * known.com_height_m;
    // Search log(K − mgh) and log ζ, ζ = c / (2 sqrt((K − mgh)·I)).
    auto evaluate = [&](double log_k, double log_z, PendulumFit& fit) {
        PendulumParams p = known;
        const double kn = std::exp(log_k);
        p.stiffness_Nm_per_rad = mgh + kn;
        p.damping_Nms_per_rad = std::exp(log_z) * 2 * std::sqrt(kn * I);
        p.pelvis_share = 1.0;
        const std::vector<double> unit = simulateUniform(p, dt, pelvis_y);
        double num = 0, den = 0;
        for (size_t k = 0; k < unit.size(); ++k) {
            num += unit[k] * zmp[k];
            den += unit[k] * unit[k];
        }
        p.pelvis_share = den > 0 ? std::max(1e-3, num / den) : 1.0;
        double sse = 0;
        for (size_t k = 0; k < unit.size(); ++k) {
            const double e = p.pelvis_share * unit[k] - zmp[k];
            sse += e * e;
        }
        fit.params = p;
        fit.rms_error_m = std::sqrt(sse / unit.size());
    };
    // A fine scan first (a lightly damped response has a narrow valley in K), then zoom in.
    double lk_lo = std::log(mgh * 0.05), lk_hi = std::log(mgh * 2000), lz_lo = std::log(0.005), lz_hi = std::log(3.0);
    PendulumFit best;
    best.rms_error_m = std::numeric_limits<double>::infinity();
    double best_lk = 0, best_lz = 0;
    for (int level = 0; level < 5; ++level) {
        const int nk = level == 0 ? 240 : 16, nz = level == 0 ? 24 : 16;
        for (int i = 0; i <= nk; ++i)
            for (int j = 0; j <= nz; ++j) {
                const double lk = lk_lo + (lk_hi - lk_lo) * i / nk, lz = lz_lo + (lz_hi - lz_lo) * j / nz;
                PendulumFit f;
                evaluate(lk, lz, f);
                if (f.rms_error_m < best.rms_error_m) {
                    best = f;
                    best_lk = lk;
                    best_lz = lz;
                }
            }
        const double wk = 2 * (lk_hi - lk_lo) / nk, wz = 2 * (lz_hi - lz_lo) / nz;
        lk_lo = best_lk - wk;
        lk_hi = best_lk + wk;
        lz_lo = best_lz - wz;
        lz_hi = best_lz + wz;
    }
    return best;
}

Eigen::RowVectorXd placePoles(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                              const std::vector<std::complex<double>>& poles) {
    const Eigen::Index n = A.rows();
    if (static_cast<Eigen::Index>(poles.size()) != n)
        throw std::invalid_argument("placePoles: need one pole per state");
    Eigen::MatrixXd W(n, n);
    Eigen::VectorXd col = B;
    for (Eigen::Index i = 0; i < n; ++i) {
        W.col(i) = col;
        col = A * col;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(W);
    if (lu.rank() < n) throw std::invalid_argument("placePoles: (A, B) is not controllable");
    // α(A) = Π (A − p_i I); with conjugate pairs the product is real.
    Eigen::MatrixXcd alpha = Eigen::MatrixXcd::Identity(n, n);
    for (const auto& p : poles)
        alpha = alpha * (A.cast<std::complex<double>>() - p * Eigen::MatrixXcd::Identity(n, n));
    if (alpha.imag().norm() > 1e-8 * (1 + alpha.real().norm()))
        throw std::invalid_argument("placePoles: complex poles must come in conjugate pairs");
    Eigen::RowVectorXd last = Eigen::RowVectorXd::Zero(n);
    last(n - 1) = 1;
    return last * lu.inverse() * alpha.real();
}

Eigen::VectorXd observerGain(const Eigen::MatrixXd& A, const Eigen::RowVectorXd& C,
                             const std::vector<std::complex<double>>& poles) {
    return placePoles(A.transpose(), C.transpose(), poles).transpose();
}

ZmpController::ZmpController(const PendulumParams& plant, const ZmpControllerDesign& d, double dt_s)
    : m_(pendulumModel(plant)), dt_(dt_s) {
    if (!(dt_s > 0)) throw std::invalid_argument("ZmpController: dt must be > 0");
    Aa_.setZero();
    Aa_.topLeftCorner<3, 3>() = m_.A;
    Aa_.block<1, 3>(3, 0) = m_.C;
    Ba_ << m_.B, m_.D;
    if (d.method == ZmpControllerDesign::Method::Lqr) {
        Eigen::RowVector4d Cz;
        Cz << m_.C, 0;
        Eigen::Matrix4d Q = d.q_zmp * Cz.transpose() * Cz;
        Q.diagonal() += Eigen::Vector4d(1e-9, 1e-9 + d.q_lean_rate, d.q_pelvis, d.q_integral);
        const LqrResult r = solveLqr(Aa_, Ba_, Q, Eigen::MatrixXd::Constant(1, 1, d.r_velocity));
        K_ = r.K.row(0);
    } else {
        K_ = placePoles(Aa_, Ba_, d.poles);
    }
    // The observer of [φ, φ̇]: poles given, or three times as fast as the controller's, real.
    A2_ = m_.A.topLeftCorner<2, 2>();
    const Eigen::RowVector2d C2 = m_.C.head<2>();
    std::vector<std::complex<double>> op = d.observer_poles;
    if (op.empty()) {
        double fastest = 0;
        const Eigen::VectorXcd cl = closedLoopPoles();
        for (Eigen::Index i = 0; i < cl.size(); ++i) fastest = std::max(fastest, std::abs(cl(i)));
        const double w = std::min(3.0 * fastest, 0.3 / dt_s);
        op = {-w, -1.1 * w};
    }
    L_ = observerGain(A2_, C2, op);
    // Observer as one linear system with inputs held over a tick: [y_p, v (the velocity
    // commanded now), v_prev (the one the measured ZMP was produced under), p_measured].
    const Eigen::Matrix2d F = A2_ - L_ * C2;
    Eigen::Matrix<double, 2, 4> G;
    G.col(0) = m_.A.block<2, 1>(0, 2) - L_ * m_.C(2);
    G.col(1) = m_.B.head<2>();
    G.col(2) = -L_ * m_.D;
    G.col(3) = L_;
    Eigen::Matrix2d Phi;
    Eigen::Matrix<double, 2, 4> Gamma;
    discretizeZoh<2, 4>(F, G, dt_, Phi, Gamma);
    Ad2_ = Phi;
    Gd_ = Gamma;
}

double ZmpController::update(double zmp_measured, double zmp_reference) {
    z_ += (zmp_measured - zmp_reference) * dt_;
    Eigen::Vector4d xa;
    xa << xhat_, y_p_, z_;
    const double v_prev = v_;
    v_ = -(K_ * xa)(0);
    const double y_now = y_p_;
    xhat_ = Ad2_ * xhat_ + Gd_ * Eigen::Vector4d(y_p_, v_, v_prev, zmp_measured);
    y_p_ += v_ * dt_;
    return y_now;
}

Eigen::VectorXcd ZmpController::closedLoopPoles() const {
    return Eigen::ComplexEigenSolver<Eigen::Matrix4d>(Aa_ - Ba_ * K_).eigenvalues();
}

Eigen::VectorXcd ZmpController::observerPoles() const {
    return Eigen::ComplexEigenSolver<Eigen::Matrix2d>(A2_ - L_ * m_.C.head<2>()).eigenvalues();
}

}  // namespace hydroleg
