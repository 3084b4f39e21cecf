// Frequency-response arithmetic as pure functions: the complex amplitude of one frequency in
// sampled data (least squares), a state-space model's response H(jω) = C (jωI − A)⁻¹ B, and Bode
// magnitude/phase with the phase unwrapped along the frequencies. `hydroleg bode` (bode.h)
// runs the paper's Fig. 2 experiment with these.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace hydroleg {

/// X such that x(t) ≈ Re(X·e^{jωt}) + c0 + c1·t, ω = 2πf, fitted by least squares over the
/// samples (the offset and drift terms absorb a slow bias). Needs ≥ 4 samples.
std::complex<double> sineComponent(const std::vector<double>& t, const std::vector<double>& x,
                                   double f_hz);

/// The response y/u at f of a system driven by u = amplitude·sin(2πf·t) applied through a
/// centred zero-order hold at `rate_hz` (each interval [t_k, t_k + T) holds the sine's value at
/// t_k + T/2), from samples of y at the ticks t_k: the staircase's fundamental is the sine scaled
/// by sinc(πf/rate) and in phase with it, so that factor is divided out.
std::complex<double> heldSineResponse(const std::vector<double>& t, const std::vector<double>& y,
                                      double f_hz, double amplitude, double rate_hz);

/// The valve value a centred zero-order hold applies from tick time t on.
double centredHoldSine(double t, double f_hz, double amplitude, double rate_hz);

/// H(jω) = C (jωI − A)⁻¹ B of a single-input single-output model.
std::complex<double> stateSpaceResponse(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                                        const Eigen::RowVectorXd& C, double f_hz);

/// Magnitude in dB and phase in degrees, the phase unwrapped along the list (no 360° jumps).
struct Bode {
    std::vector<double> magnitude_db, phase_deg;
};
Bode toBode(const std::vector<std::complex<double>>& h);

/// Phase difference a − b wrapped into (−180, 180] degrees.
double phaseDifferenceDeg(double a_deg, double b_deg);

/// n frequencies from f0 to f1, equally spaced in log f (both ends included).
std::vector<double> logSpace(double f0, double f1, int n);

}  // namespace hydroleg
