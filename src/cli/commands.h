// The subcommands of the hydroleg CLI, one file each. Each add*Command registers its subcommand,
// options and help text on the application and returns it with the work it does once parsed;
// main.cpp parses and runs that work under the exit-code rules (0 success, 2 bad input, 1 else).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace hydroleg::cli {

inline constexpr const char* kDefaultModel = "models/hydroleg_humanoid.yaml";

struct Command {
    CLI::App* app = nullptr;          ///< the parsed subcommand: true when given
    std::function<int()> run;         ///< its work, reading the options parsed into it
};

Command addRunCommand(CLI::App& app);           // run.cpp
Command addJointsCommand(CLI::App& app);        // report.cpp
Command addLqrCommand(CLI::App& app);           // report.cpp
Command addSweepCommand(CLI::App& app);         // sweep.cpp
Command addGainsCommand(CLI::App& app);         // report.cpp
Command addTuneCommand(CLI::App& app);          // tune.cpp
Command addBodeCommand(CLI::App& app);          // bode.cpp
Command addZmpIdentifyCommand(CLI::App& app);   // zmp_identify.cpp
Command addPlotCommand(CLI::App& app);          // plot.cpp

}  // namespace hydroleg::cli
