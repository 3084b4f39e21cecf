// Monte Carlo sweeps (`hydroleg sweep ... --samples N --seed S --vary KEY=DIST`): every sample
// draws its values of the varied keys from its own seeded stream, so a cell reruns alone, bit for
// bit, from the values written into its file; and the statistics a robustness study reports — a
// fall rate with its Wilson interval, percentiles, which varied key the falls follow.
//
// Sample k's stream is the sensors' reproducible generator (sensors/sensor_models.h) seeded with
// (S, k): its draws go to the --vary keys in order, then one 62-bit draw becomes the cell's
// `sensors.seed` (its noise streams; an ideal suite ignores it). Sample k draws the same values
// for every scenario and grid point, so scenarios are compared on the same robots (common random
// numbers).
#pragma once

#include "hydroleg/analysis/sweep.h"
#include "hydroleg/sensors/sensor_models.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hydroleg {

enum class DistributionKind { Normal, Uniform, LogNormal };

/// normal:MEAN:SD, uniform:LO:HI, lognormal:MU:SIGMA (the log's mean and standard deviation,
/// as numpy's): parameters a and b.
struct Distribution {
    DistributionKind kind = DistributionKind::Normal;
    double a = 0, b = 0;
    double mean() const;
    double variance() const;
};

struct VariedKey {
    std::string key;
    Distribution dist;
};

/// Parses "KEY=normal:MEAN:SD" (SD ≥ 0), "KEY=uniform:LO:HI" (LO < HI) or "KEY=lognormal:MU:SIGMA"
/// (SIGMA ≥ 0). Throws InputError naming the argument.
VariedKey parseVary(const std::string& arg);

/// One draw from the distribution off the stream.
double drawFrom(const Distribution& d, SensorNoise& stream);

/// Sample k's values: each varied key's draw written with 17 significant digits (it reads back
/// as the same double), then "sensors.seed"; `cell_seed` receives that seed.
KeyValues drawSample(const std::vector<VariedKey>& vary, std::uint64_t seed, std::size_t sample,
                     std::uint64_t& cell_seed);

/// The 95 % (z = 1.96) Wilson score interval of a proportion k / n: [lo, hi] (n > 0).
struct Interval {
    double lo = 0, hi = 0;
};
Interval wilsonInterval(long k, long n, double z = 1.959963984540054);

/// The p-th percentile (0 … 100) by linear interpolation between order statistics (numpy's
/// default); NaN for no values.
double percentile(std::vector<double> values, double p);

/// Per scenario: samples, falls, the fall rate and its Wilson interval; over the runs that stood,
/// the 5/50/95th percentiles of the worst max error and of the walk's figures; and per varied key,
/// the correlation of its value with falling and the fall rates below and above its median.
/// Cells that did not run (or failed) are counted apart and left out of the rates.
nlohmann::json monteCarloSummary(const std::vector<SweepCell>& cells, const std::vector<VariedKey>& vary);

/// The summary as a table (one block per scenario).
std::string monteCarloTable(const nlohmann::json& summary);

}  // namespace hydroleg
