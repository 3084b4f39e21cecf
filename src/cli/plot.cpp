// hydroleg plot DIR: the paper's figures from a run's trajectory.csv, or the robustness map of
// a sweep's sweep.json (gnuplot).
#include "commands.h"

#include "hydroleg/io/run_files.h"
#include "hydroleg/plot/plot.h"
#include "hydroleg/plot/sweep_plot.h"

#include <filesystem>

#include <iostream>
#include <memory>
#include <string>

namespace hydroleg::cli {

Command addPlotCommand(CLI::App& app) {
    auto dir = std::make_shared<std::string>();
    auto* plot = app.add_subcommand(
        "plot", "Draw the paper's figures from a run's trajectory (.csv or .h5), or a sweep's robustness map (gnuplot)");
    plot->add_option("dir", *dir, "a run's output folder (trajectory.csv or .h5) or a sweep's (sweep.json)")->required();
    return {plot, [dir] {
                namespace fs = std::filesystem;
                const bool sweep = fs::exists(fs::path(*dir) / "sweep.json") && !hasRunTable(*dir, "trajectory");
                for (const std::string& png : sweep ? plotSweep(*dir) : plotRun(*dir)) std::cout << "  wrote " << png << "\n";
                return 0;
            }};
}

}  // namespace hydroleg::cli
