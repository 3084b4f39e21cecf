// hydroleg command line: a dispatcher over the subcommands of commands.h. Exit codes: 0 success,
// 2 bad input (scenario, model, arguments, unwritable output), 1 anything else.
#include "commands.h"

#include "hydroleg/io/yaml_check.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
    using namespace hydroleg::cli;
    // A write into a pipe whose reader has gone is a failed write (EPIPE, exit 1 naming the file),
    // not a silent death by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    CLI::App app{"hydroleg: joint position control of a hydraulic humanoid's legs (Simbody)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", HYDROLEG_VERSION);

    // --help lists the subcommands in this order
    const std::vector<Command> commands = {
        addRunCommand(app),   addJointsCommand(app), addLqrCommand(app),
        addSweepCommand(app), addGainsCommand(app),  addTuneCommand(app),
        addBodeCommand(app),  addZmpIdentifyCommand(app), addLinearizeCommand(app), addPlotCommand(app),
        addPushRecoveryCommand(app), addViewCommand(app),
    };

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }

    try {
        for (const Command& c : commands)
            if (*c.app) return c.run();
    } catch (const hydroleg::InputError& e) {
        std::cerr << "hydroleg: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "hydroleg: error: " << e.what() << "\n";
        return 1;
    }
    return 1;
}
