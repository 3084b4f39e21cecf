#include "hydroleg/control/preview_control.h"

#include <cmath>
#include <stdexcept>

namespace hydroleg {

CartTable cartTable(double z, double g, double T) {
    if (!(z > 0) || !(g > 0) || !(T > 0))
        throw std::invalid_argument("cart-table: height, gravity and sample period must be > 0");
    CartTable m;
    m.A << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
    m.B << T * T * T / 6, T * T / 2, T;
    m.C << 1, 0, -z / g;
    return m;
}

DiscreteRiccati solveDiscreteRiccati(const Eigen::Matrix3d& A, const Eigen::Vector3d& B,
                                     const Eigen::Matrix3d& Q, double R) {
    // Doubling (SDA): A_{k+1} = A_k (I + G_k H_k)⁻¹ A_k, G_{k+1} = G_k + A_k (I + G_k H_k)⁻¹ G_k A_kᵀ,
    // H_{k+1} = H_k + A_kᵀ H_k (I + G_k H_k)⁻¹ A_k, with G_0 = B R⁻¹ Bᵀ, H_0 = Q; H → P.
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d Ak = A, Gk = B * B.transpose() / R, Hk = Q;
    DiscreteRiccati out;
    for (int k = 0; k < 100; ++k) {
        const Eigen::Matrix3d W = (I + Gk * Hk).inverse();
        const Eigen::Matrix3d A1 = Ak * W * Ak;
        const Eigen::Matrix3d G1 = Gk + Ak * W * Gk * Ak.transpose();
        const Eigen::Matrix3d H1 = Hk + Ak.transpose() * Hk * W * Ak;
        const double change = (H1 - Hk).norm() / std::max(H1.norm(), 1e-300);
        Ak = A1, Gk = 0.5 * (G1 + G1.transpose()), Hk = 0.5 * (H1 + H1.transpose());
        out.iterations = k + 1;
        if (change < 1e-15) break;
    }
    out.P = Hk;
    const double s = R + B.dot(Hk * B);
    const Eigen::Matrix3d res = A.transpose() * Hk * A - Hk -
                                (A.transpose() * Hk * B) * (B.transpose() * Hk * A) / s + Q;
    out.relative_residual = res.norm() / std::max(Q.norm(), 1e-300);
    if (!std::isfinite(out.relative_residual) || out.relative_residual > 1e-6)
        throw std::runtime_error("discrete Riccati: no converged stabilising solution");
    return out;
}

PreviewGains previewGains(const CartTable& m, double q_error, double r_jerk, int N) {
    if (!(q_error > 0) || !(r_jerk > 0) || N < 1)
        throw std::invalid_argument("preview gains: Q_e and R must be > 0 and the preview ≥ 1 sample");
    const Eigen::Matrix3d Q = m.C.transpose() * q_error * m.C;
    const DiscreteRiccati ric = solveDiscreteRiccati(m.A, m.B, Q, r_jerk);
    const double s = r_jerk + m.B.dot(ric.P * m.B);
    PreviewGains g;
    g.relative_residual = ric.relative_residual;
    g.K = (m.B.transpose() * ric.P * m.A) / s;
    const Eigen::Matrix3d Ac = m.A - m.B * g.K;
    Eigen::Vector3d v = m.C.transpose() * q_error;  // (A_cᵀ)^{j−1}·Cᵀ·Q_e
    for (int j = 1; j <= N; ++j) {
        g.f.push_back(m.B.dot(v) / s);
        v = Ac.transpose() * v;
    }
    return g;
}

std::vector<Eigen::Vector3d> planCartTable(const CartTable& m, const PreviewGains& g,
                                           const std::vector<double>& ref) {
    if (ref.empty()) throw std::invalid_argument("cart-table plan: empty reference");
    const auto at = [&](std::size_t k) { return ref[std::min(k, ref.size() - 1)]; };
    std::vector<Eigen::Vector3d> x(ref.size());
    x[0] = Eigen::Vector3d(ref[0], 0, 0);
    for (std::size_t k = 0; k + 1 < ref.size(); ++k) {
        double u = -g.K.dot(x[k]);
        for (std::size_t j = 1; j <= g.f.size(); ++j) u += g.f[j - 1] * at(k + j);
        x[k + 1] = m.A * x[k] + m.B * u;
    }
    return x;
}

}  // namespace hydroleg
