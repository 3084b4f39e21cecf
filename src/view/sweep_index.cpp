// hydroleg view SWEEP_DIR: the robustness map as a page, each cell linking to its run's replay.
#include "hydroleg/view/replay_page.h"

#include "hydroleg/io/run_files.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/yaml_check.h"

#include <filesystem>
#include <algorithm>
#include <map>

namespace hydroleg {

namespace fs = std::filesystem;

namespace {

/// runs/NNNN folders by the cell index their name spells (a plan's, or `sweep --keep-runs`).
std::map<long, fs::path> runFolders(const fs::path& sweep_dir) {
    std::map<long, fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(sweep_dir / "runs", ec)) {
        const std::string name = e.path().filename().string();
        if (!e.is_directory() || name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
        out[std::stol(name)] = e.path();
    }
    return out;
}

}  // namespace

nlohmann::json sweepPageData(const std::string& sweep_dir, std::vector<std::string>& replays) {
    const fs::path dir(sweep_dir), file = dir / "sweep.json";
    if (!fs::exists(file)) throw InputError(sweep_dir, "no sweep here (no sweep.json)");
    const nlohmann::json sweep = readJsonFile(file.string());
    if (!sweep.is_object() || !sweep.contains("cells") || !sweep["cells"].is_array())
        throw InputError(file.string(), "no \"cells\" list");
    const auto runs = runFolders(dir);
    nlohmann::json cells = nlohmann::json::array();
    std::vector<std::string> keys;
    for (const nlohmann::json& c : sweep["cells"]) {
        if (!c.is_object() || !c.contains("index") || !c["index"].is_number_integer())
            throw InputError(file.string(), "a cell without an integer \"index\"");
        nlohmann::json cell = c;
        cell.erase("walking");  // the map shows the headline figures; the replay has the rest
        if (c.contains("set") && c["set"].is_object())
            for (const auto& kv : c["set"].items())
                if (std::find(keys.begin(), keys.end(), kv.key()) == keys.end()) keys.push_back(kv.key());
        const auto run = runs.find(c["index"].get<long>());
        cell["replay"] = nullptr;
        if (run != runs.end()) {
            const bool recorded = fs::exists(run->second / "scene.json") && hasRunTable(run->second.string(), "poses") &&
                                  hasRunTable(run->second.string(), "trajectory");
            if (recorded) {
                replays.push_back(run->second.string());
                cell["replay"] = (fs::path("runs") / run->second.filename() / "replay.html").generic_string();
            } else {
                cell["replay_missing"] = "runs/" + run->second.filename().string() + " has no poses.csv";
            }
        }
        cells.push_back(cell);
    }
    nlohmann::json data;
    data["kind"] = "sweep";
    data["format"] = 1;
    data["sweep_dir"] = fs::absolute(dir).lexically_normal().string();
    data["keys"] = keys;
    data["cells"] = cells;
    if (sweep.contains("monte_carlo")) data["monte_carlo"] = sweep["monte_carlo"];
    return data;
}

std::vector<std::string> writeSweepIndex(const std::string& sweep_dir, const std::string& out, const ViewOptions& opts) {
    const std::string web = opts.web_dir.empty() ? replayBundleDir() : opts.web_dir;
    std::vector<std::string> replays, written;
    const nlohmann::json data = sweepPageData(sweep_dir, replays);
    ViewOptions cell_opts = opts;
    cell_opts.web_dir = web;
    for (const std::string& run : replays) written.push_back(writeRunReplay(run, "", cell_opts));
    const std::string path = out.empty() ? (fs::path(sweep_dir) / "index.html").string() : out;
    writeFileAtomic(path, replayHtml(data, "hydroleg sweep — " + fs::path(sweep_dir).filename().string(), web));
    written.push_back(path);
    return written;
}

}  // namespace hydroleg
