#include "hydroleg/plot/gnuplot.h"

#include "hydroleg/io/external_tool.h"

#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace hydroleg {

std::string gnuplotString(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

void requireGnuplot(const char* who) {
    if (!findExecutable("gnuplot"))
        throw std::runtime_error(std::string(who) + " needs gnuplot, which is not on PATH: install it "
                                 "with `sudo apt-get install gnuplot-nox` (or `make deps`)");
}

void runGnuplotScript(const std::string& script, const std::vector<std::string>& pngs) {
    const ToolResult r = runTool({"gnuplot", script});
    if (r.exit_code != 0) throw std::runtime_error("gnuplot failed on " + script + ":\n" + r.output);
    for (const auto& p : pngs)
        if (!fs::exists(p) || fs::file_size(p) == 0)
            throw std::runtime_error("gnuplot did not write " + p + ":\n" + r.output);
}

}  // namespace hydroleg
