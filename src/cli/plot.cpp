// hydroleg plot RUN_DIR: the paper's figures from a run's trajectory.csv (gnuplot).
#include "commands.h"

#include "hydroleg/plot/plot.h"

#include <iostream>
#include <memory>
#include <string>

namespace hydroleg::cli {

Command addPlotCommand(CLI::App& app) {
    auto dir = std::make_shared<std::string>();
    auto* plot = app.add_subcommand("plot", "Draw the paper's figures from a run's trajectory.csv (gnuplot)");
    plot->add_option("run_dir", *dir, "a run's output folder (holds trajectory.csv)")->required();
    return {plot, [dir] {
                for (const std::string& png : plotRun(*dir)) std::cout << "  wrote " << png << "\n";
                return 0;
            }};
}

}  // namespace hydroleg::cli
