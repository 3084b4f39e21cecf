// hydroleg view DIR: a run's self-contained browser replay, or a sweep's index of them.
#include "commands.h"

#include "hydroleg/io/run_files.h"
#include "hydroleg/view/replay_page.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace hydroleg::cli {

Command addViewCommand(CLI::App& app) {
    struct Args {
        std::string dir, out;
        double plot_hz = 200;
    };
    auto a = std::make_shared<Args>();
    auto* view = app.add_subcommand(
        "view", "Write a run's replay.html (3-D replay with linked plots, one file, no server) or a sweep's index.html");
    view->add_option("dir", a->dir, "a run's output folder, or a sweep's (sweep.json)")->required();
    view->add_option("--out", a->out, "the page to write (default DIR/replay.html, or DIR/index.html for a sweep)");
    view->add_option("--plot-hz", a->plot_hz, "trajectory rows kept for the plots [Hz] (default 200)")
        ->check(finiteNumber(0.1, 100000));
    return {view, [a] {
                namespace fs = std::filesystem;
                ViewOptions opts;
                opts.plot_hz = a->plot_hz;
                const bool sweep =
                    fs::exists(fs::path(a->dir) / "sweep.json") && !hasRunTable(a->dir, "trajectory");
                if (sweep) {
                    for (const std::string& p : writeSweepIndex(a->dir, a->out, opts)) std::cout << "  wrote " << p << "\n";
                } else {
                    std::cout << "  wrote " << writeRunReplay(a->dir, a->out, opts) << "\n";
                }
                return 0;
            }};
}

}  // namespace hydroleg::cli
