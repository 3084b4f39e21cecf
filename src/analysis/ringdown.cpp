#include "hydroleg/analysis/ringdown.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

namespace {

struct Window {
    double lo = INFINITY, hi = -INFINITY, sum = 0, t_lo = 0, t_hi = 0;
    int n = 0;
    std::vector<double> t, y;
};

Window collect(const std::vector<double>& t, const std::vector<double>& y, double from, double to) {
    Window w;
    for (std::size_t i = 0; i < t.size() && i < y.size(); ++i) {
        if (t[i] < from || t[i] > to || !std::isfinite(y[i])) continue;
        if (y[i] < w.lo) w.lo = y[i], w.t_lo = t[i];
        if (y[i] > w.hi) w.hi = y[i], w.t_hi = t[i];
        w.sum += y[i];
        ++w.n;
        w.t.push_back(t[i]);
        w.y.push_back(y[i]);
    }
    if (w.n == 0) throw std::invalid_argument("ring-down: a window holds no finite sample");
    return w;
}

/// Times of the crossings of the window's mean, linearly interpolated.
std::vector<double> crossings(const Window& w) {
    const double mean = w.sum / w.n;
    std::vector<double> out;
    for (std::size_t i = 1; i < w.y.size(); ++i) {
        const double a = w.y[i - 1] - mean, b = w.y[i] - mean;
        if ((a < 0) != (b < 0) && a != b) out.push_back(w.t[i - 1] + (w.t[i] - w.t[i - 1]) * a / (a - b));
    }
    return out;
}

}  // namespace

RingDown measureRingDown(const std::vector<double>& t, const std::vector<double>& y, double t0,
                         const RingDownWindows& win) {
    const Window early = collect(t, y, t0 + win.early_start_s, t0 + win.early_end_s);
    const Window late = collect(t, y, t0 + win.late_start_s, t0 + win.late_end_s);
    RingDown r;
    r.early_peak_to_peak = early.hi - early.lo;
    r.late_peak_to_peak = late.hi - late.lo;
    r.samples = early.n + late.n;
    // half periods: the spacing of consecutive crossings, averaged over both windows
    double span = 0;
    int halves = 0;
    for (const Window* w : {&early, &late}) {
        const auto c = crossings(*w);
        if (c.size() >= 2) span += c.back() - c.front(), halves += int(c.size()) - 1;
    }
    if (halves > 0) r.frequency_hz = halves / (2 * span);
    if (r.frequency_hz > 0 && r.late_peak_to_peak > 0 && r.early_peak_to_peak > r.late_peak_to_peak) {
        const double L = std::log(r.early_peak_to_peak / r.late_peak_to_peak);
        // each window's half peak to peak is the envelope midway between its extremes
        const double dt = 0.5 * (late.t_lo + late.t_hi) - 0.5 * (early.t_lo + early.t_hi);
        const double wd_dt = 2 * M_PI * r.frequency_hz * dt;
        r.damping_ratio = L / std::sqrt(L * L + wd_dt * wd_dt);
    }
    return r;
}

}  // namespace hydroleg
