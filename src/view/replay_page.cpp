#include "hydroleg/view/replay_page.h"

#include "hydroleg/io/run_files.h"
#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/read_file.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/strings.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hydroleg {

namespace fs = std::filesystem;

nlohmann::json readJsonFile(const std::string& path) {
    const fs::path p(path);
    const std::string text = readWholeFile(p);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // nlohmann reports a byte offset; turn it into the line a user can open
        const std::size_t at = std::min<std::size_t>(e.byte, text.size());
        const long line = 1 + std::count(text.begin(), text.begin() + long(at), '\n');
        throw InputError(p.string() + ":" + std::to_string(line) + ": not JSON (" + e.what() + ")");
    }
}

namespace {

/// The columns of `csv` named in `names`, one after another (column-major), the rows `pick` kept.
std::vector<double> packColumns(const CsvTable& csv, const std::vector<std::string>& names,
                                const std::vector<std::size_t>& pick) {
    std::vector<double> out;
    out.reserve(names.size() * pick.size());
    for (const std::string& n : names) {
        const std::vector<double>& col = csv.at(n);
        for (std::size_t r : pick) out.push_back(col[r]);
    }
    return out;
}

/// Inside <script>: "</" would end the element early; "<\/" means the same to JSON and JS strings.
std::string scriptSafe(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
            out += "<\\/";
            ++i;
        } else {
            out += text[i];
        }
    }
    return out;
}

std::string htmlEscaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

std::string base64(const std::string& bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16 |
                                std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 | std::uint8_t(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
    }
    if (i < bytes.size()) {
        const bool two = i + 1 < bytes.size();
        const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16 |
                                (two ? std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 : 0);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += two ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string base64Floats(const std::vector<double>& v, bool float64) {
    std::string bytes;
    bytes.resize(v.size() * (float64 ? 8 : 4));
    char* p = bytes.data();
    for (double x : v) {  // x86-64 and aarch64 are little-endian, as the page's typed arrays read them
        if (float64) {
            std::memcpy(p, &x, 8);
            p += 8;
        } else {
            const float f = static_cast<float>(x);
            std::memcpy(p, &f, 4);
            p += 4;
        }
    }
    return base64(bytes);
}

std::string replayBundleDir() {
    std::vector<fs::path> tried;
    if (const char* env = std::getenv("HYDROLEG_WEB_DIR")) tried.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) tried.push_back(exe.parent_path() / "web");
    for (const fs::path& dir : tried)
        if (fs::exists(dir / "replay.js") && fs::exists(dir / "replay.css")) return dir.string();
    std::string where;
    for (const fs::path& d : tried) where += " " + d.string();
    throw std::runtime_error("the replay page's script is not built (looked in" + where +
                             "): run `make web` (it runs `npm ci` in web/ and bundles it)");
}

nlohmann::json runPageData(const std::string& run_dir, const ViewOptions& opts) {
    const fs::path dir(run_dir);
    if (!fs::is_directory(dir)) throw InputError(run_dir, "no such folder");
    // either format's tables: trajectory.csv and poses.csv, or trajectory.h5's groups
    const bool h5 = !fs::exists(dir / "trajectory.csv") && fs::exists(dir / "trajectory.h5");
    const fs::path traj = h5 ? dir / "trajectory.h5" : dir / "trajectory.csv", summary_path = dir / "summary.json";
    const fs::path scene_path = dir / "scene.json", poses_path = h5 ? dir / "trajectory.h5" : dir / "poses.csv";
    if (!fs::exists(traj) && !fs::exists(summary_path))
        throw InputError(run_dir, "no run here (no trajectory.csv or summary.json; `hydroleg run` writes them)");
    if (!fs::exists(traj)) throw InputError(traj.string(), "missing (summary.json is here, the trajectory is not)");
    if (!fs::exists(poses_path) || !fs::exists(scene_path))
        throw InputError((fs::exists(poses_path) ? scene_path : poses_path).string() +
                         ": missing — the run was recorded without the replay's poses (output.replay_hz: 0, or a "
                         "hydroleg from before the replay); rerun its scenario to record them");

    nlohmann::json data;
    data["kind"] = "run";
    data["format"] = 1;
    data["run_dir"] = fs::absolute(dir).lexically_normal().string();
    data["summary"] = fs::exists(summary_path) ? readJsonFile(summary_path.string()) : nlohmann::json(nullptr);
    const nlohmann::json scene = readJsonFile(scene_path.string());
    if (!scene.is_object() || scene.value("format", 0) != 1 || !scene.contains("bodies") || !scene["bodies"].is_array())
        throw InputError(scene_path.string(), "not a hydroleg scene.json (format 1 with bodies)");
    data["scene"] = scene;

    // poses: every column, every row; the bodies scene.json names must all be there
    const CsvTable poses = readRunTable(run_dir, "poses");
    if (poses.rows() == 0) throw InputError(poses.file, "no rows (the run stopped before its first tick)");
    for (const auto& b : scene["bodies"]) {
        const std::string link = b.value("link", "");
        for (const char* c : {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"})
            if (poses.column(link + c) < 0)
                throw InputError(poses.file + ":1: no column '" + link + c + "' (scene.json has the body " +
                                 link + ")");
    }
    if (poses.header.empty() || poses.header[0] != "time")
        throw InputError(poses.file + ":1: the first column is not 'time'");
    std::vector<std::size_t> all(poses.rows());
    for (std::size_t r = 0; r < all.size(); ++r) all[r] = r;
    std::vector<std::string> pose_names(poses.header.begin() + 1, poses.header.end());
    data["poses"] = {{"rows", poses.rows()},
                     {"columns", pose_names},
                     {"time", base64Floats(poses.columns[0], true)},
                     {"data", base64Floats(packColumns(poses, pose_names, all))}};

    // the plots: trajectory.csv's columns the page draws, every k-th row for plot_hz
    const CsvTable csv = readRunTable(run_dir, "trajectory");
    if (csv.rows() == 0) throw InputError(csv.file, "no rows");
    if (csv.header.empty() || csv.header[0] != "time") throw InputError(csv.file + ":1: the first column is not 'time'");
    const std::vector<double>& t = csv.columns[0];
    const double dt = csv.rows() > 1 ? (t.back() - t.front()) / double(csv.rows() - 1) : 1.0;
    const std::size_t every = std::max<std::size_t>(1, std::size_t(std::floor(1.0 / (opts.plot_hz * dt) + 1e-9)));
    std::vector<std::size_t> pick;
    for (std::size_t r = 0; r < csv.rows(); r += every) pick.push_back(r);
    if (pick.back() != csv.rows() - 1) pick.push_back(csv.rows() - 1);
    std::vector<std::string> plot_names;
    for (const std::string& h : csv.header) {
        const bool joint = endsWith(h, "_des") || endsWith(h, "_pos");
        static const char* kOthers[] = {"l_blend", "r_blend", "zmp_x", "zmp_y", "zmp_y_ref", "zmp_ref_x", "zmp_ref_y",
                                        "zmp_world_x", "zmp_world_y", "l_contact", "r_contact", "l_foot_x",
                                        "l_foot_y", "r_foot_x", "r_foot_y", "l_foot_fz", "r_foot_fz", "pelvis_x",
                                        "pelvis_y", "pelvis_z", "com_x", "com_y"};
        if (joint || std::find_if(std::begin(kOthers), std::end(kOthers), [&](const char* o) { return h == o; }) !=
                         std::end(kOthers))
            plot_names.push_back(h);
    }
    std::vector<double> plot_t;
    for (std::size_t r : pick) plot_t.push_back(t[r]);
    data["plots"] = {{"rows", pick.size()},
                     {"every", every},
                     {"columns", plot_names},
                     {"time", base64Floats(plot_t, true)},
                     {"data", base64Floats(packColumns(csv, plot_names, pick))}};
    return data;
}

std::string replayHtml(const nlohmann::json& data, const std::string& title, const std::string& web_dir) {
    const std::string js = readWholeFile(fs::path(web_dir) / "replay.js");
    const std::string css = readWholeFile(fs::path(web_dir) / "replay.css");
    std::string html;
    html.reserve(js.size() + css.size() + 4096);
    html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    // the page asks for nothing: no fetch, no font, no image from anywhere
    html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
            "style-src 'unsafe-inline'; img-src data: blob:\">\n";
    html += "<title>" + htmlEscaped(title) + "</title>\n<style>\n" + css + "\n</style>\n</head>\n<body>\n";
    html += "<noscript><p>This replay needs JavaScript.</p></noscript>\n";
    html += "<div id=\"hydroleg-app\"><p id=\"hydroleg-loading\">Loading the replay…</p></div>\n";
    html += "<script type=\"application/json\" id=\"hydroleg-data\">" + scriptSafe(data.dump()) + "</script>\n";
    html += "<script>\n" + scriptSafe(js) + "\n</script>\n</body>\n</html>\n";
    return html;
}

std::string writeRunReplay(const std::string& run_dir, const std::string& out, const ViewOptions& opts) {
    const std::string web = opts.web_dir.empty() ? replayBundleDir() : opts.web_dir;
    const nlohmann::json data = runPageData(run_dir, opts);
    const std::string path = out.empty() ? (fs::path(run_dir) / "replay.html").string() : out;
    std::string title = "hydroleg replay";
    if (data["summary"].is_object() && data["summary"].contains("scenario"))
        title += " — " + data["summary"]["scenario"].get<std::string>();
    writeFileAtomic(path, replayHtml(data, title, web));
    return path;
}

}  // namespace hydroleg
