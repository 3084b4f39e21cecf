#include "hydroleg/analysis/sweep.h"
#include "hydroleg/io/file_write.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/io/yaml_override.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/util/interrupt.h"
#include "hydroleg/util/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hydroleg {

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

/// "k=v, k=v" for messages.
std::string describe(const KeyValues& set) {
    std::string out;
    for (const auto& [k, v] : set) out += (out.empty() ? "" : ", ") + k + "=" + v;
    return out;
}

/// A YAML scalar's text as JSON: a number, a boolean, or the string itself.
nlohmann::json jsonValue(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(v)) return v;
    if (text == "true") return true;
    if (text == "false") return false;
    return text;
}

}  // namespace

std::string trimmed(const std::string& s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

SweepAxis parseSweepAxis(const std::string& arg) {
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set " + arg + ": expected KEY=V1,V2,... or KEY=START:STOP:N");
    SweepAxis axis;
    axis.key = trimmed(arg.substr(0, eq));
    const std::string rhs = arg.substr(eq + 1);
    static const std::regex range(R"(^\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*:\s*([0-9]+)\s*$)");
    std::smatch m;
    const std::vector<std::string> keys = splitLinked(axis.key);
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (keys[i].empty() || std::find(keys.begin() + i + 1, keys.end(), keys[i]) != keys.end())
            throw InputError("--set " + arg + ": linked keys must be named once each");
    if (std::regex_match(rhs, m, range)) {
        if (keys.size() > 1) throw InputError("--set " + arg + ": linked keys take listed values");
        char* e1 = nullptr;
        char* e2 = nullptr;
        const std::string a = m[1], b = m[2];
        const double start = std::strtod(a.c_str(), &e1), stop = std::strtod(b.c_str(), &e2);
        const long n = std::strtol(std::string(m[3]).c_str(), nullptr, 10);
        if (*e1 || *e2 || !std::isfinite(start) || !std::isfinite(stop))
            throw InputError("--set " + arg + ": START and STOP must be numbers");
        if (n < 2 || n > 100000) throw InputError("--set " + arg + ": N must be 2 … 100000");
        for (long i = 0; i < n; ++i) axis.values.push_back(number(start + (stop - start) * double(i) / double(n - 1)));
        return axis;
    }
    std::stringstream ss(rhs);
    const std::size_t linked = keys.size();
    for (std::string v; std::getline(ss, v, ',');) {
        v = trimmed(v);
        if (v.empty()) throw InputError("--set " + arg + ": an empty value");
        if (splitLinked(v).size() != linked)
            throw InputError("--set " + arg + ": '" + v + "' needs " + std::to_string(linked) +
                             " values joined by '|', one for each key");
        axis.values.push_back(v);
    }
    if (axis.values.empty()) throw InputError("--set " + arg + ": no values");
    return axis;
}

std::vector<std::string> splitLinked(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, '|');) parts.push_back(trimmed(p));
    if (!text.empty() && text.back() == '|') parts.push_back("");
    return parts;
}

SweepAxis numberAxis(const std::string& key, const std::vector<double>& values) {
    SweepAxis a{key, {}};
    for (double v : values) a.values.push_back(number(v));
    return a;
}

std::string resolvedScenarioYaml(const std::string& scenario_path, const KeyValues& set) {
    YAML::Node root = loadYamlFile(scenario_path);
    if (!root.IsMap()) throw InputError(scenario_path, "a scenario file is a block of keys");
    for (const auto& [k, v] : set) setYamlKey(root, k, v);
    const YAML::Node model = root["model"];
    if (model && model.IsScalar()) {  // the cell file lives elsewhere: its model path must not move
        const fs::path dir = fs::absolute(scenario_path).parent_path();
        root["model"] = (dir / model.as<std::string>()).lexically_normal().string();
    }
    return yamlText(root);
}

std::vector<SweepPlanCell> planSweepCells(const std::vector<std::string>& scenario_paths,
                                          const std::vector<SweepAxis>& axes, const std::string& cells_dir,
                                          const std::vector<SweepSample>& samples) {
    if (scenario_paths.empty()) throw InputError("sweep: no scenario");
    std::vector<std::string> swept;  // every key of every axis, linked ones each on their own
    for (const SweepAxis& a : axes) {
        if (a.values.empty()) throw InputError("--set " + a.key + ": no values");
        for (const std::string& k : splitLinked(a.key)) {
            if (std::find(swept.begin(), swept.end(), k) != swept.end())
                throw InputError("sweep: key " + k + " is swept twice");
            swept.push_back(k);
        }
    }
    if (!samples.empty())
        for (const auto& [k, v] : samples.front().set) {
            if (std::find(swept.begin(), swept.end(), k) != swept.end())
                throw InputError("sweep: key " + k + " is both swept and varied");
        }
    std::size_t grid = 1;
    for (const SweepAxis& a : axes) grid *= a.values.size();
    const std::size_t reps = samples.empty() ? 1 : samples.size();
    const std::size_t per = grid * reps;
    const std::size_t total = per * scenario_paths.size();
    if (total > 1000000) throw InputError("sweep: " + std::to_string(total) + " cells is more than a million");
    std::error_code ec;
    fs::create_directories(cells_dir, ec);
    if (!fs::is_directory(cells_dir)) throw InputError(cells_dir, "cannot create the cells folder");
    const int width = std::max<int>(4, int(std::to_string(total - 1).size()));

    std::vector<SweepPlanCell> cells;
    for (const std::string& path : scenario_paths) {
        const std::string stem = fs::path(path).stem().string();
        for (std::size_t c = 0; c < per; ++c) {
            SweepPlanCell cell;
            cell.index = cells.size();
            cell.source = path;
            std::size_t rest = c / reps;  // mixed radix: the last axis fastest (the sample faster still)
            std::vector<std::size_t> pick(axes.size());
            for (std::size_t k = axes.size(); k-- > 0;) {
                pick[k] = rest % axes[k].values.size();
                rest /= axes[k].values.size();
            }
            for (std::size_t k = 0; k < axes.size(); ++k) {  // linked keys: one pair each
                const auto keys = splitLinked(axes[k].key), values = splitLinked(axes[k].values[pick[k]]);
                for (std::size_t i = 0; i < keys.size(); ++i) cell.set.emplace_back(keys[i], values[i]);
            }
            if (!samples.empty()) {
                const SweepSample& draw = samples[c % reps];
                cell.sample = c % reps;
                cell.seed = draw.seed;
                cell.set.insert(cell.set.end(), draw.set.begin(), draw.set.end());
            }
            char name[64];
            std::snprintf(name, sizeof name, "%0*zu_", width, cell.index);
            cell.file = (fs::path(cells_dir) / (name + stem + ".yaml")).string();
            const std::string text = resolvedScenarioYaml(path, cell.set);
            writeFileAtomic(cell.file, text);
            try {
                cell.scenario = loadScenario(cell.file);
            } catch (const InputError& e) {
                throw InputError("sweep cell " + std::to_string(cell.index) + " (" + path +
                                 (cell.set.empty() ? "" : " with " + describe(cell.set)) + "): " + e.what());
            }
            cells.push_back(std::move(cell));
        }
    }
    return cells;
}

void checkSweepable(const Scenario& sc) {
    if (sc.motion.kind != MotionKind::PelvisMotion)
        throw InputError(sc.file, "--peak-to-peak / --frequencies need an up_down or side_to_side motion "
                                   "(sweep other keys with --set KEY=V1,V2,...)");
}

SweepCell notRunCell(const SweepPlanCell& cell) {
    SweepCell c;
    c.index = cell.index;
    c.scenario = cell.scenario.name;
    c.set = cell.set;
    c.sample = cell.sample;
    c.seed = cell.seed;
    if (cell.scenario.motion.kind == MotionKind::PelvisMotion) {
        c.peak_to_peak_m = cell.scenario.motion.pelvis.peak_to_peak_m;
        c.frequency_hz = cell.scenario.motion.pelvis.frequency_hz;
    }
    c.not_run = true;
    return c;
}

SweepCell sweepCellFromSummary(const SweepPlanCell& cell, const nlohmann::json& j) {
    SweepCell c = notRunCell(cell);
    if (j.value("interrupted", false)) return c;  // a cell cut short is not a result
    c.not_run = false;
    c.real_time_factor = j.at("real_time_factor").get<double>();
    if (j.value("diverged", false)) {  // reported as a failed cell, not a crash of the table
        c.diverged = true;
        c.diverge_reason = j.value("diverge_reason", std::string());
        return c;
    }
    c.fell = j.at("fell").get<bool>();
    if (!j.at("fall_time_s").is_null()) c.fall_time_s = j.at("fall_time_s").get<double>();
    const nlohmann::json& joints = j.at("joints");
    for (const std::string& name : jointNames()) {  // the first joint wins a tie, as RunSummary::worst
        const nlohmann::json& s = joints.at(name);
        const double mx = s.at("max_abs_error_rad").get<double>(), mn = s.at("mean_abs_error_rad").get<double>();
        if (mx > c.worst_max_rad || c.worst_max_joint.empty()) c.worst_max_rad = mx, c.worst_max_joint = name;
        if (mn > c.worst_mean_rad || c.worst_mean_joint.empty()) c.worst_mean_rad = mn, c.worst_mean_joint = name;
    }
    if (j.contains("zmp_y_range_m") && !j.at("zmp_y_range_m").is_null()) {
        c.zmp_y_min_m = j.at("zmp_y_range_m")[0].get<double>();
        c.zmp_y_max_m = j.at("zmp_y_range_m")[1].get<double>();
    }
    if (cell.scenario.motion.kind == MotionKind::PelvisMotion) {
        const char* axis = cell.scenario.motion.pelvis.type == PelvisMotionType::UpDown ? "z" : "y";
        const nlohmann::json& r = j.at("pelvis_range_m").at(axis);
        c.pelvis_peak_to_peak_m = r[1].get<double>() - r[0].get<double>();
    }
    if (j.contains("walking")) c.walking = j.at("walking");
    if (j.contains("foot_slip_m"))
        c.foot_slip_m = std::max(j.at("foot_slip_m")[0].get<double>(), j.at("foot_slip_m")[1].get<double>());
    return c;
}

std::vector<SweepCell> runSweep(const std::vector<SweepPlanCell>& plan, const SweepRunOptions& opts) {
    std::map<std::string, std::unique_ptr<ModelFile>> models;  // one per model file
    for (const SweepPlanCell& p : plan)
        if (!models.count(p.scenario.model_file))
            models[p.scenario.model_file] = std::make_unique<ModelFile>(loadModelFile(p.scenario.model_file));
    std::vector<SweepCell> cells(plan.size());
    auto run = [&](std::size_t i) {
        if (interruptSignal()) {  // stopped: the cells not started are not run
            cells[i] = notRunCell(plan[i]);
            return;
        }
        Scenario sc = plan[i].scenario;
        sc.output.render.enabled = false;  // as `hydroleg run --no-render`
        RunOptions ro;
        ro.progress = false;
        // with a run on every core, a writer thread a run only competes with them (bench-study.sh)
        ro.background_writes = opts.threads < usableCores();
        ro.duration_override = opts.duration_s;
        try {
            if (!opts.keep_runs_dir.empty()) {
                ro.out_dir = (fs::path(opts.keep_runs_dir) / sweepRunFolder(plan[i])).string();
                std::error_code ec;
                fs::create_directories(ro.out_dir, ec);
                if (ec) throw InputError(ro.out_dir, "cannot create the cell's run folder (" + ec.message() + ")");
            }
            const RunSummary s = runScenario(sc, *models.at(sc.model_file), ro);
            if (!ro.out_dir.empty()) {  // a kept run is a whole run folder, as `hydroleg run` leaves it
                std::optional<PaperTable> paper;
                if (!sc.compare_with.empty())
                    paper = loadPaperTable(models.at(sc.model_file)->robot.paper_results_file, sc.compare_with);
                writeSummaryJson((fs::path(ro.out_dir) / "summary.json").string(), s, paper);
            }
            cells[i] = sweepCellFromSummary(plan[i], summaryJson(s));  // the same reading as --collect
        } catch (const InputError& e) {  // this cell's failure, not the sweep's
            cells[i] = notRunCell(plan[i]);
            cells[i].error = e.what();
            cells[i].bad_input = true;
        } catch (const std::exception& e) {
            cells[i] = notRunCell(plan[i]);
            cells[i].error = e.what();
        }
    };
    auto report = [&](std::size_t d) {
        if (opts.progress && (isatty(STDERR_FILENO) || d == plan.size()))
            std::fprintf(stderr, isatty(STDERR_FILENO) ? "\r  sweep: %zu / %zu runs"
                                                       : "  sweep: %zu / %zu runs\n",
                         d, plan.size());
    };
    parallelFor(plan.size(), opts.threads, run, report);
    if (opts.progress && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    return cells;
}

nlohmann::json sweepJson(const std::vector<SweepCell>& cells) {
    nlohmann::json list = nlohmann::json::array();
    auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    for (const SweepCell& c : cells) {
        nlohmann::json set = nlohmann::json::object();
        for (const auto& [k, v] : c.set) set[k] = jsonValue(v);
        list.push_back({{"index", c.index},
                        {"scenario", c.scenario},
                        {"set", set},
                        {"peak_to_peak_m", opt(c.peak_to_peak_m)},
                        {"frequency_hz", opt(c.frequency_hz)},
                        {"fell", c.fell},
                        {"diverged", c.diverged},
                        {"diverge_reason", c.diverge_reason},
                        {"not_run", c.not_run},
                        {"fall_time_s", opt(c.fall_time_s)},
                        {"worst_max_abs_error_rad", c.worst_max_rad},
                        {"worst_max_joint", c.worst_max_joint},
                        {"worst_mean_abs_error_rad", c.worst_mean_rad},
                        {"worst_mean_joint", c.worst_mean_joint},
                        {"zmp_y_range_m", c.zmp_y_min_m ? nlohmann::json({*c.zmp_y_min_m, *c.zmp_y_max_m})
                                                        : nlohmann::json(nullptr)},
                        {"pelvis_peak_to_peak_m", opt(c.pelvis_peak_to_peak_m)},
                        {"foot_slip_m", c.foot_slip_m},
                        {"real_time_factor", c.real_time_factor},
                        {"error", c.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.error)},
                        {"walking", c.walking}});
        if (c.sample) list.back()["sample"] = *c.sample, list.back()["seed"] = *c.seed;
    }
    return {{"cells", list}};
}

namespace {

/// A walk's cell as docs/walking.md's gait tables print it: touchdowns, pelvis advance, ZMP
/// inside the stance sole, stance slip, stance max / worst mean [rad].
std::string walkingText(const SweepCell& c) {
    const nlohmann::json& w = c.walking;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%d, %.2f m, %.0f %%, %.1f mm", w.at("touchdowns").get<int>(),
                  w.at("distance_m").get<double>(), 100 * w.at("zmp_inside_share").get<double>(),
                  1e3 * w.at("max_foot_slip_m").get<double>());
    std::string s = buf;
    if (c.fell) {
        std::snprintf(buf, sizeof buf, "fell at %.1f s (%s)", c.fall_time_s.value_or(0), s.c_str());
        return buf;
    }
    std::snprintf(buf, sizeof buf, ", %.4f / %.4f", w.at("stance_max_abs_error_rad").get<double>(),
                  w.at("stance_worst_mean_abs_error_rad").get<double>());
    return s + buf;
}

std::string cellText(const SweepCell& c) {
    char buf[200];
    if (!c.error.empty()) return "error";
    if (c.not_run) return "not run";
    if (c.diverged) return "diverged";
    if (c.walking.is_object()) return walkingText(c);
    if (c.fell) {
        if (c.fall_time_s) std::snprintf(buf, sizeof buf, "fell at %.2f s", *c.fall_time_s);
        else std::snprintf(buf, sizeof buf, "fell");
        return buf;
    }
    if (c.zmp_y_min_m)
        std::snprintf(buf, sizeof buf, "%.4f / %.4f (%+.3f to %+.3f)", c.worst_max_rad, c.worst_mean_rad,
                      *c.zmp_y_min_m, *c.zmp_y_max_m);
    else
        std::snprintf(buf, sizeof buf, "%.4f / %.4f", c.worst_max_rad, c.worst_mean_rad);
    return buf;
}

}  // namespace

std::string sweepTable(const std::vector<SweepCell>& cells) {
    std::vector<std::string> names, rows;
    std::map<std::pair<std::string, std::string>, const SweepCell*> at;
    std::string keys;
    bool walking = false;
    auto label = [](const SweepCell& c) {
        std::string s;
        for (const auto& [k, v] : c.set) s += (s.empty() ? "" : ", ") + v;
        return s.empty() ? std::string("(as the file)") : s;
    };
    for (const SweepCell& c : cells) {
        if (std::find(names.begin(), names.end(), c.scenario) == names.end()) names.push_back(c.scenario);
        const std::string row = label(c);
        if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
        at[{c.scenario, row}] = &c;
        walking = walking || c.walking.is_object();
        if (keys.empty())
            for (const auto& [k, v] : c.set) keys += (keys.empty() ? "" : ", ") + k;
    }
    std::size_t width = std::max<std::size_t>(keys.size(), 12);
    for (const auto& r : rows) width = std::max(width, r.size());
    std::size_t cell_width = 34;
    for (const SweepCell& c : cells) cell_width = std::max(cell_width, cellText(c).size());
    std::string out = walking ? "Walking: touchdowns, pelvis advance, ZMP inside the stance sole, stance slip, "
                                "stance legs max / worst mean [rad] (single support):\n"
                              : "Worst joint over the motion phase, max / mean [rad] (measured ZMP y range [m]):\n";
    std::string head = keys.empty() ? "cell" : keys;
    head.resize(width, ' ');
    out += "  " + head;
    auto column = [&](std::string text) {
        text.resize(cell_width, ' ');
        return " | " + text;
    };
    for (const auto& n : names) out += column(n);
    out += "\n";
    for (const auto& r : rows) {
        std::string line = r;
        line.resize(width, ' ');
        line = "  " + line;
        for (const auto& n : names) {
            const auto it = at.find({n, r});
            line += column(it == at.end() ? "-" : cellText(*it->second));
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line + "\n";
    }
    return out;
}

}  // namespace hydroleg
