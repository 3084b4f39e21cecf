#include "hydroleg/analysis/frequency_response.h"

#include <cmath>
#include <stdexcept>

namespace hydroleg {

std::complex<double> sineComponent(const std::vector<double>& t, const std::vector<double>& x,
                                   double f_hz) {
    if (t.size() != x.size() || t.size() < 4)
        throw std::invalid_argument("sineComponent: need at least 4 matching samples");
    const double w = 2 * M_PI * f_hz;
    const double t0 = t.front();
    Eigen::MatrixXd M(t.size(), 4);
    Eigen::VectorXd y(t.size());
    for (size_t i = 0; i < t.size(); ++i) {
        M(i, 0) = std::cos(w * t[i]);
        M(i, 1) = std::sin(w * t[i]);
        M(i, 2) = 1;
        M(i, 3) = t[i] - t0;
        y(i) = x[i];
    }
    const Eigen::Vector4d p = M.colPivHouseholderQr().solve(y);
    // a·cos ωt + b·sin ωt = Re((a − j b)·e^{jωt})
    return {p(0), -p(1)};
}

double centredHoldSine(double t, double f_hz, double amplitude, double rate_hz) {
    return amplitude * std::sin(2 * M_PI * f_hz * (t + 0.5 / rate_hz));
}

std::complex<double> heldSineResponse(const std::vector<double>& t, const std::vector<double>& y,
                                      double f_hz, double amplitude, double rate_hz) {
    std::vector<double> u;
    u.reserve(t.size());
    for (double ti : t) u.push_back(std::sin(2 * M_PI * f_hz * ti));
    const double x = M_PI * f_hz / rate_hz;
    const double zoh = x > 0 ? std::sin(x) / x : 1.0;
    return sineComponent(t, y, f_hz) / (amplitude * zoh * sineComponent(t, u, f_hz));
}

std::complex<double> stateSpaceResponse(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                                        const Eigen::RowVectorXd& C, double f_hz) {
    const std::complex<double> s(0, 2 * M_PI * f_hz);
    const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(A.rows(), A.cols()) - A.cast<std::complex<double>>();
    const Eigen::VectorXcd xs = M.partialPivLu().solve(B.cast<std::complex<double>>());
    return (C.cast<std::complex<double>>() * xs)(0);
}

Bode toBode(const std::vector<std::complex<double>>& h) {
    Bode b;
    double prev = 0;
    for (size_t i = 0; i < h.size(); ++i) {
        b.magnitude_db.push_back(20 * std::log10(std::abs(h[i])));
        double ph = std::arg(h[i]) * 180 / M_PI;
        if (i > 0) ph = prev + phaseDifferenceDeg(ph, prev);
        b.phase_deg.push_back(ph);
        prev = ph;
    }
    return b;
}

double phaseDifferenceDeg(double a_deg, double b_deg) {
    double d = std::fmod(a_deg - b_deg, 360.0);
    if (d <= -180) d += 360;
    if (d > 180) d -= 360;
    return d;
}

std::vector<double> logSpace(double f0, double f1, int n) {
    if (n < 1 || f0 <= 0 || f1 <= 0) throw std::invalid_argument("logSpace: bad range");
    std::vector<double> f;
    for (int i = 0; i < n; ++i)
        f.push_back(n == 1 ? f0 : f0 * std::pow(f1 / f0, double(i) / (n - 1)));
    return f;
}

}  // namespace hydroleg
