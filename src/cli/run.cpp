// hydroleg run SCENARIO: one simulation, its trajectory.csv, summary.json, frames and table.
#include "commands.h"

#include "hydroleg/io/external_tool.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/output_lock.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/util/interrupt.h"
#include "hydroleg/view/replay_page.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace fs = std::filesystem;

namespace hydroleg::cli {
namespace {

struct RunArgs {
    std::string scenario_path, out_dir;
    bool no_render = false, quiet = false, video = false, html = false;
    std::optional<double> duration;
    std::vector<std::string> sets;  ///< KEY=VALUE, as sweep's --set with one value
};

/// --set KEY=VALUE's pairs; InputError for one without '='.
std::vector<std::pair<std::string, std::string>> overrides(const std::vector<std::string>& sets) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& s : sets) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--set " + s + ": expected KEY=VALUE (e.g. output.format=hdf5)");
        out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
    return out;
}

int runCommand(const RunArgs& a) {
    Scenario sc = loadScenario(a.scenario_path, overrides(a.sets));
    if (a.no_render) sc.output.render.enabled = false;
    if (a.video && !sc.output.render.enabled)
        throw InputError("--video needs rendered frames: this run has none (" +
                         std::string(a.no_render ? "--no-render" : "output.render.enabled is false") + ")");
    if (a.duration && *a.duration <= sc.settle_s)
        throw InputError("--duration " + std::to_string(*a.duration) + " must exceed settle_s = " +
                         std::to_string(sc.settle_s));
    if (a.video && !findExecutable("ffmpeg"))  // say so before the run, not after it
        throw std::runtime_error("--video needs ffmpeg, which is not on PATH: install it with "
                                 "`sudo apt-get install ffmpeg`, or run without --video");
    std::string web_dir;
    if (a.html) {  // say so before the run, not after it
        if (sc.output.replay_hz <= 0) throw InputError("--html needs the replay's poses: output.replay_hz is 0");
        web_dir = replayBundleDir();
    }
    const ModelFile model = loadModelFile(sc.model_file);
    std::optional<PaperTable> paper;
    if (!sc.compare_with.empty()) paper = loadPaperTable(model.robot.paper_results_file, sc.compare_with);

    std::string out_dir = a.out_dir;
    if (out_dir.empty()) out_dir = (fs::path("renders") / sc.name).string();
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec || !fs::is_directory(out_dir))
        throw InputError(out_dir, "cannot create output directory (" + ec.message() + ")");
    const fs::path probe = fs::path(out_dir) / ".hydroleg_write_test";
    if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
        std::fclose(f);
        fs::remove(probe, ec);
    } else {
        throw InputError(out_dir, "output directory is not writable");
    }

    const OutputLock lock(out_dir);  // one run per folder
    installInterruptHandlers();
    if (!a.quiet) std::cerr << "hydroleg: running " << sc.name << " → " << out_dir << "\n";
    RunOptions opts;
    opts.out_dir = out_dir;
    opts.progress = !a.quiet;
    opts.duration_override = a.duration;
    const RunSummary summary = runScenario(sc, model, opts);
    const std::string trajectory = trajectoryFileName(sc.output.format);
    const std::string summary_file = (fs::path(out_dir) / "summary.json").string();
    std::string summary_error;
    try {
        writeSummaryJson(summary_file, summary, paper);
    } catch (const WriteError& e) {
        summary_error = e.what();
    }
    printTrackingTable(std::cout, summary, paper);
    std::cout.flush();
    if (!summary.output_error.empty() || !summary_error.empty()) {
        if (!summary.output_error.empty())
            std::cerr << "hydroleg: error: " << summary.output_error << "; the run stopped at t = "
                      << summary.duration_s << " s, " << trajectory << " keeps its " << summary.rows
                      << " complete rows\n";
        if (!summary_error.empty())
            std::cerr << "hydroleg: error: " << summary_error << "\n";
        else
            std::cerr << "hydroleg: " << summary_file << " records the failure (output_error)\n";
        return 1;
    }
    std::cout << "  wrote " << (fs::path(out_dir) / trajectory).string() << " ("
              << summary.rows << " rows) and summary.json\n";
    if (a.html) {  // also for a run that fell, diverged or was interrupted: the page shows it
        ViewOptions view;
        view.web_dir = web_dir;
        std::cout << "  wrote " << writeRunReplay(out_dir, "", view) << "\n";
    }
    if (summary.frames > 0) {
        std::printf("  rendered %d frames (%d x %d) in %.2f s: %.1f frames/s\n", summary.frames,
                    sc.output.render.width, sc.output.render.height, summary.render_wall_s,
                    summary.frames / std::max(summary.render_wall_s, 1e-9));
        std::fflush(stdout);
    }
    if (summary.interrupted) {
        std::cerr << "hydroleg: interrupted by signal " << summary.interrupt_signal << " at t = "
                  << summary.duration_s << " s; " << trajectory << " and summary.json hold the run so far\n";
        return 128 + summary.interrupt_signal;
    }
    if (summary.diverged) {
        std::cerr << "hydroleg: error: the simulation diverged at t = " << summary.diverge_time_s
                  << " s (" << summary.diverge_reason << "); " << trajectory << " holds the rows before it\n";
        return 1;
    }
    if (a.video) {
        const std::string mp4 = assembleVideo(out_dir, sc.output.render.fps);
        std::cout << "  wrote " << mp4 << "\n";
    }
    return 0;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
    auto a = std::make_shared<RunArgs>();
    auto duration = std::make_shared<double>(0);
    auto* run = app.add_subcommand("run", "Run a scenario: trajectory.csv (or .h5), summary.json, table");
    run->add_option("scenario", a->scenario_path, "scenario YAML")->required();
    run->add_option("--out", a->out_dir, "output folder (default renders/<name>/)");
    run->add_flag("--no-render", a->no_render, "do not render frames");
    auto* dur = run->add_option("--duration", *duration, "simulated seconds (overrides the file)")
                    ->check(positiveNumber());
    run->add_flag("--quiet", a->quiet, "no progress on stderr");
    run->add_flag("--video", a->video, "also assemble the frames into run.mp4 (needs ffmpeg)");
    run->add_flag("--html", a->html, "also write replay.html, the run to scrub in a browser (hydroleg view)");
    run->add_option("--set", a->sets, "KEY=VALUE: set any scenario key by its dotted path (e.g. output.format=hdf5); "
                                      "repeat for more");
    return {run, [a, duration, dur] {
                if (dur->count()) a->duration = *duration;
                return runCommand(*a);
            }};
}

}  // namespace hydroleg::cli
