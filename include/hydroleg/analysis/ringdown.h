// How a signal rings down after a disturbance, from two windows of it: the peak to peak early
// (0 … 0.5 s after the disturbance ends) and late (1.0 … 1.5 s), the ringing frequency from the
// zero crossings about each window's mean, and the damping ratio the decay between the two
// implies, ζ = L/√(L² + (ω_d·Δt)²) with L = ln(A_early/A_late), A half a window's peak to peak
// and Δt the spacing of the instants midway between each window's extremes (where that half
// peak to peak stands for the envelope).
#pragma once

#include <vector>

namespace hydroleg {

struct RingDownWindows {
    double early_start_s = 0.0, early_end_s = 0.5;  ///< after the disturbance ends
    double late_start_s = 1.0, late_end_s = 1.5;
};

struct RingDown {
    double early_peak_to_peak = 0, late_peak_to_peak = 0;
    double frequency_hz = 0;   ///< from the zero crossings of both windows (0 if fewer than 2)
    double damping_ratio = 0;  ///< from the decay between the windows
    int samples = 0;           ///< finite samples used
};

/// `t`, `y` sampled signal (non-finite samples skipped), `t0` the end of the disturbance.
/// Throws std::invalid_argument if a window holds no finite sample.
RingDown measureRingDown(const std::vector<double>& t, const std::vector<double>& y, double t0,
                         const RingDownWindows& w = {});

}  // namespace hydroleg
