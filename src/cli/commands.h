// The subcommands of the hydroleg CLI, one file each. Each add*Command registers its subcommand,
// options and help text on the application and returns it with the work it does once parsed;
// main.cpp parses and runs that work under the exit-code rules (0 success, 2 bad input, 1 else).
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace hydroleg::cli {

inline constexpr const char* kDefaultModel = "models/hydroleg_humanoid.yaml";

/// A number option's check: finite and in [lo, hi] (CLI11's Range and PositiveNumber let "nan"
/// through, since every comparison with NaN is false). `lo_open` excludes lo itself.
inline CLI::Validator finiteNumber(double lo, double hi, bool lo_open = false) {
    std::ostringstream desc;
    if (std::isinf(hi))
        desc << (lo_open ? "> " : ">= ") << lo;
    else
        desc << (lo_open ? "(" : "[") << lo << " - " << hi << "]";
    return CLI::Validator(
        [lo, hi, lo_open](std::string& text) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v)) return "not a number: " + text;
            if (!std::isfinite(v)) return "must be a finite number: " + text;
            if (v < lo || v > hi || (lo_open && v == lo))
                return "value " + text + " not in range " + std::string(lo_open ? "(" : "[") + std::to_string(lo) +
                       " - " + std::to_string(hi) + "]";
            return "";
        },
        desc.str(), "FINITE");
}
/// A finite number > 0.
inline CLI::Validator positiveNumber() { return finiteNumber(0.0, HUGE_VAL, true); }

/// A matrix as JSON rows (the designs' and linearizations' A, B, Q, R, K).
inline nlohmann::json matrixJson(const Eigen::MatrixXd& M) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
        nlohmann::json r = nlohmann::json::array();
        for (Eigen::Index j = 0; j < M.cols(); ++j) r.push_back(M(i, j));
        rows.push_back(r);
    }
    return rows;
}

struct Command {
    CLI::App* app = nullptr;          ///< the parsed subcommand: true when given
    std::function<int()> run;         ///< its work, reading the options parsed into it
};

Command addViewCommand(CLI::App& app);          // view.cpp
Command addRunCommand(CLI::App& app);           // run.cpp
Command addJointsCommand(CLI::App& app);        // report.cpp
Command addLqrCommand(CLI::App& app);           // report.cpp
Command addSweepCommand(CLI::App& app);         // sweep.cpp
Command addGainsCommand(CLI::App& app);         // report.cpp
Command addTuneCommand(CLI::App& app);          // tune.cpp
Command addBodeCommand(CLI::App& app);          // bode.cpp
Command addZmpIdentifyCommand(CLI::App& app);   // zmp_identify.cpp
Command addLinearizeCommand(CLI::App& app);     // linearize.cpp
Command addPlotCommand(CLI::App& app);          // plot.cpp
Command addPushRecoveryCommand(CLI::App& app);  // push_recovery.cpp

}  // namespace hydroleg::cli
