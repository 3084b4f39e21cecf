#include "hydroleg/plot/sweep_plot.h"
#include "hydroleg/io/file_write.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/plot/gnuplot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace hydroleg {

namespace {

/// A cell's value of `key` as text (numbers as gnuplot reads them).
std::string valueText(const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number()) {
        char b[32];
        std::snprintf(b, sizeof b, "%.6g", v.get<double>());
        return b;
    }
    return v.dump();
}

/// What a cell shows instead of an error: "" for a result, else fell / diverged / not run.
std::string failure(const nlohmann::json& c) {
    if (c.contains("error") && c["error"].is_string()) return "error";
    if (c.value("not_run", false)) return "not run";
    if (c.value("diverged", false)) return "diverged";
    if (c.value("fell", false)) {
        if (c.contains("fall_time_s") && c["fall_time_s"].is_number()) {
            char b[32];
            std::snprintf(b, sizeof b, "fell %.1f s", c["fall_time_s"].get<double>());
            return b;
        }
        return "fell";
    }
    return "";
}

/// The distinct values of `key`, in order of first appearance, and whether all are numbers.
std::vector<nlohmann::json> valuesOf(const nlohmann::json& cells, const std::string& key, bool& numeric) {
    std::vector<nlohmann::json> out;
    numeric = true;
    for (const auto& c : cells) {
        const nlohmann::json& v = c.at("set").at(key);
        if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
        numeric = numeric && v.is_number();
    }
    if (numeric)
        std::sort(out.begin(), out.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
            return a.get<double>() < b.get<double>();
        });
    return out;
}

std::vector<std::string> scenariosOf(const nlohmann::json& cells) {
    std::vector<std::string> out;
    for (const auto& c : cells) {
        const std::string n = c.at("scenario").get<std::string>();
        if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
    return out;
}

std::string tics(const std::vector<nlohmann::json>& values) {
    std::string t = "(";
    for (std::size_t i = 0; i < values.size(); ++i)
        t += (i ? ", " : "") + gnuplotString(valueText(values[i])) + " " + std::to_string(i);
    return t + ")";
}

}  // namespace

std::vector<std::string> sweptKeys(const nlohmann::json& sweep) {
    const nlohmann::json& cells = sweep.at("cells");
    std::vector<std::string> keys;
    if (cells.empty()) return keys;
    for (const auto& [k, v] : cells[0].at("set").items()) {
        (void)v;
        for (const auto& c : cells)
            if (c.at("set").at(k) != cells[0]["set"][k]) {
                keys.push_back(k);
                break;
            }
    }
    return keys;
}

namespace {

/// A Monte Carlo sweep: per scenario, the empirical CDF of the worst max error over the runs that
/// stood, side by side on one axis scale; it tops out at 1 − the fall rate (the falls are the
/// gap above it), which each panel's title states with its Wilson interval.
std::vector<std::string> plotMonteCarlo(const fs::path& dir, const fs::path& file, const nlohmann::json& sweep) {
    requireGnuplot("hydroleg plot");
    const nlohmann::json& cells = sweep["cells"];
    const std::vector<std::string> scenarios = scenariosOf(cells);
    const fs::path work = dir / "plots";
    fs::create_directories(work);
    const std::string png = (dir / "fig_monte_carlo_cdf.png").string();
    std::ostringstream gp;
    gp << "# hydroleg plot: Monte Carlo CDFs of " << file.string() << "\n"
       << "# Rerun with: gnuplot " << (work / "monte_carlo.gp").string() << "\n"
       << "set terminal pngcairo noenhanced size " << 460 * scenarios.size() + 140 << ",460 font 'DejaVu Sans,9'\n"
       << "set output " << gnuplotString(png) << "\n"
       << "set grid lc rgb '#dddddd'\nunset key\n"
       << "set multiplot layout 1," << scenarios.size() << " title "
       << gnuplotString("Monte Carlo: CDF of the worst max |error| of the runs that stood (the gap above: falls)")
       << "\nset xlabel 'worst joint max |error| [mrad]'\nset ylabel 'share of samples'\nset yrange [0:1.02]\n";
    double hi = 0;
    for (const auto& c : cells)
        if (failure(c).empty()) hi = std::max(hi, 1e3 * c.at("worst_max_abs_error_rad").get<double>());
    gp << "set xrange [0:" << std::max(1.0, 1.05 * hi) << "]\n";
    const nlohmann::json& stats = sweep["monte_carlo"]["scenarios"];
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
        std::vector<double> stood;
        long n = 0;
        for (const auto& c : cells) {
            if (c.at("scenario").get<std::string>() != scenarios[s] || c.value("not_run", false)) continue;
            ++n;
            if (failure(c).empty()) stood.push_back(1e3 * c.at("worst_max_abs_error_rad").get<double>());
        }
        std::sort(stood.begin(), stood.end());
        const fs::path dat = work / ("monte_carlo_" + std::to_string(s) + ".dat");
        std::ostringstream d;
        d << "# worst_max_mrad cumulative_share (of all " << n << " samples)\n0 0\n";
        for (std::size_t i = 0; i < stood.size(); ++i) d << stood[i] << " " << double(i + 1) / double(std::max(1L, n)) << "\n";
        if (stood.empty()) d << "0 0\n";
        writeFileAtomic(dat.string(), d.str());
        std::string title = scenarios[s];
        for (const auto& st : stats)
            if (st.value("scenario", "") == scenarios[s]) {
                char b[160];
                const auto& w = st.at("fall_rate_wilson95");
                std::snprintf(b, sizeof b, ": %ld/%ld fell, %.1f %% [%.1f, %.1f]", st.at("falls").get<long>(),
                              st.at("samples").get<long>(), 100 * st.at("fall_rate").get<double>(),
                              100 * w[0].get<double>(), 100 * w[1].get<double>());
                title += b;
            }
        gp << "set title " << gnuplotString(title) << "\n"
           << "plot " << gnuplotString(dat.string()) << " using 1:2 with steps lw 2 lc rgb '#1f77b4'\n";
    }
    gp << "unset multiplot\n";
    const fs::path script = work / "monte_carlo.gp";
    writeFileAtomic(script.string(), gp.str());
    runGnuplotScript(script.string(), {png});
    return {png};
}

}  // namespace

std::vector<std::string> plotSweep(const std::string& sweep_dir) {
    const fs::path dir(sweep_dir), file = dir / "sweep.json";
    nlohmann::json sweep;
    {
        std::ifstream in(file);
        if (!in) throw InputError(sweep_dir, "no sweep.json (run a sweep, or collect a plan, first)");
        try {
            in >> sweep;
            (void)sweep.at("cells");
        } catch (const std::exception& e) {
            throw InputError(file.string(), std::string("not a sweep.json (") + e.what() + ")");
        }
    }
    const nlohmann::json& cells = sweep["cells"];
    if (sweep.contains("monte_carlo")) return plotMonteCarlo(dir, file, sweep);
    std::vector<std::string> keys;
    try {
        keys = sweptKeys(sweep);
    } catch (const std::exception& e) {
        throw InputError(file.string(), std::string("cells without the same \"set\" keys (") + e.what() + ")");
    }
    if (keys.empty() || keys.size() > 2)
        throw InputError(file.string(), "a map needs one or two swept keys; this sweep varies " +
                         std::to_string(keys.size()));
    requireGnuplot("hydroleg plot");
    const std::vector<std::string> scenarios = scenariosOf(cells);
    const fs::path work = dir / "plots";
    fs::create_directories(work);
    std::ostringstream gp;
    gp << "# hydroleg plot: robustness map of " << file.string() << "\n"
       << "# Rerun with: gnuplot " << (work / "sweep.gp").string() << "\n"
       << "set grid lc rgb '#dddddd'\nset key noenhanced font ',8'\n";
    std::vector<std::string> pngs;

    if (keys.size() == 2) {
        bool nx = false, ny = false;
        const auto xs = valuesOf(cells, keys[0], nx), ys = valuesOf(cells, keys[1], ny);
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (const auto& c : cells)
            if (failure(c).empty()) {
                const double v = 1e3 * c.at("worst_max_abs_error_rad").get<double>();
                lo = std::min(lo, v), hi = std::max(hi, v);
            }
        if (!(lo < hi)) lo = 0, hi = std::max(1.0, hi * 2);
        const std::string png = (dir / "fig_sweep_map.png").string();
        pngs.push_back(png);
        gp << "set terminal pngcairo noenhanced size " << 520 * scenarios.size() + 80 << ",520 font 'DejaVu Sans,9'\n"
           << "set output " << gnuplotString(png) << "\n"
           << "set multiplot layout 1," << scenarios.size() << " title "
           << gnuplotString("worst joint's max |error| [mrad] over the motion phase; grey: fell, diverged or not run") << "\n"
           << "set xlabel " << gnuplotString(keys[0]) << "\nset ylabel " << gnuplotString(keys[1]) << "\n"
           << "set xtics " << tics(xs) << "\nset ytics " << tics(ys) << "\n"
           << "set xrange [-0.5:" << xs.size() - 0.5 << "]\nset yrange [-0.5:" << ys.size() - 0.5 << "]\n"
           << "set cbrange [" << lo << ":" << hi << "]\nset palette defined (0 '#1a9850', 0.5 '#fee08b', 1 '#d73027')\n"
           << "unset key\n";
        for (std::size_t s = 0; s < scenarios.size(); ++s) {
            // two files: the cells with a result (coloured), the others (grey, named)
            const fs::path ok = work / ("sweep_map_" + std::to_string(s) + ".dat"),
                           bad = work / ("sweep_map_" + std::to_string(s) + "_failed.dat");
            std::ostringstream d, f;
            d << "# x_index y_index worst_max_mrad label\n";
            f << "# x_index y_index label\n";
            for (const auto& c : cells) {
                if (c.at("scenario").get<std::string>() != scenarios[s]) continue;
                const long xi = std::find(xs.begin(), xs.end(), c["set"][keys[0]]) - xs.begin();
                const long yi = std::find(ys.begin(), ys.end(), c["set"][keys[1]]) - ys.begin();
                const std::string why = failure(c);
                char b[64];
                if (why.empty()) {
                    const double mrad = 1e3 * c["worst_max_abs_error_rad"].get<double>();
                    std::snprintf(b, sizeof b, "%ld %ld %.6g \"%.1f\"\n", xi, yi, mrad, mrad);
                    d << b;
                } else {
                    std::snprintf(b, sizeof b, "%ld %ld \"%s\"\n", xi, yi, why.c_str());
                    f << b;
                }
            }
            d << "-9 -9 " << lo << " \"\"\n";  // gnuplot refuses an empty file: one point off the map
            f << "-9 -9 \"\"\n";
            writeFileAtomic(ok.string(), d.str());
            writeFileAtomic(bad.string(), f.str());
            gp << "set title " << gnuplotString(scenarios[s]) << "\n"
               << "plot " << gnuplotString(bad.string()) << " using 1:2:(0.5):(0.5) with boxxyerror fs solid lc rgb '#c8c8c8' notitle, \\\n"
               << "     '' using 1:2:3 with labels font ',9' notitle, \\\n"
               << "     " << gnuplotString(ok.string()) << " using 1:2:(0.5):(0.5):3 with boxxyerror fs solid lc palette notitle, \\\n"
               << "     '' using 1:2:4 with labels font ',9' notitle\n";
        }
        gp << "unset multiplot\n";
    } else {
        bool numeric = false;
        const auto xs = valuesOf(cells, keys[0], numeric);
        const std::string png = (dir / "fig_sweep_line.png").string();
        pngs.push_back(png);
        gp << "set terminal pngcairo noenhanced size 900,520 font 'DejaVu Sans,9'\n"
           << "set output " << gnuplotString(png) << "\n"
           << "set title " << gnuplotString("worst joint's |error| over the motion phase; x: fell, diverged or not run") << "\n"
           << "set xlabel " << gnuplotString(keys[0]) << "\nset ylabel '|error| [mrad]'\nset yrange [0:*]\n"
           << "set key top left\n";
        if (!numeric) gp << "set xtics " << tics(xs) << "\nset xrange [-0.5:" << xs.size() - 0.5 << "]\n";
        std::string plot;
        const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
        for (std::size_t s = 0; s < scenarios.size(); ++s) {
            const fs::path dat = work / ("sweep_line_" + std::to_string(s) + ".dat");
            std::ostringstream d;
            d << "# x worst_max_mrad worst_mean_mrad failed_marker\n";
            for (std::size_t i = 0; i < xs.size(); ++i)
                for (const auto& c : cells) {
                    if (c.at("scenario").get<std::string>() != scenarios[s] || c["set"][keys[0]] != xs[i]) continue;
                    const std::string x = numeric ? valueText(xs[i]) : std::to_string(i);
                    if (failure(c).empty())
                        d << x << " " << 1e3 * c["worst_max_abs_error_rad"].get<double>() << " "
                          << 1e3 * c["worst_mean_abs_error_rad"].get<double>() << " NaN\n";
                    else
                        d << x << " NaN NaN 0\n";
                }
            writeFileAtomic(dat.string(), d.str());
            const std::string col = colours[s % 6], name = scenarios[s];
            plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + gnuplotString(dat.string()) +
                    " using 1:2 with linespoints lw 2 pt 7 lc rgb '" + col + "' title " + gnuplotString(name + " max") +
                    ", '' using 1:3 with linespoints dt 2 pt 6 lc rgb '" + col + "' title " + gnuplotString(name + " mean") +
                    ", '' using 1:4 with points pt 2 ps 2.5 lw 2 lc rgb '" + col + "' title " + gnuplotString(name + " failed");
        }
        gp << plot << "\n";
    }
    const fs::path script = work / "sweep.gp";
    writeFileAtomic(script.string(), gp.str());
    runGnuplotScript(script.string(), pngs);
    return pngs;
}

std::string plotPushRecovery(const std::string& out_dir, const nlohmann::json& result) {
    requireGnuplot("hydroleg push-recovery");
    const fs::path dir(out_dir), work = dir / "plots";
    fs::create_directories(work);
    std::vector<double> times;
    for (const auto& p : result.at("points")) {
        const double t = p.at("at_s").get<double>();
        if (std::find(times.begin(), times.end(), t) == times.end()) times.push_back(t);
    }
    const std::string png = (dir / "fig_push_recovery.png").string();
    std::ostringstream gp;
    gp << "# hydroleg push-recovery: the largest survived pelvis impulse by heading\n"
       << "# Rerun with: gnuplot " << (work / "push_recovery.gp").string() << "\n"
       << "set terminal pngcairo noenhanced size 640,600 font 'DejaVu Sans,9'\nset output " << gnuplotString(png) << "\n"
       << "set title " << gnuplotString(result.at("scenario").get<std::string>() +
                                       ": largest pelvis impulse survived [N s] by heading (0 = +x forward, 90 = +y left)")
       << "\nset polar\nset angles degrees\nset size square\nunset border\nunset xtics\nunset ytics\n"
       << "set grid r polar 45 lt 1 lc rgb '#bbbbbb'\nset rrange [0:*]\nset rtics\nset ttics 0,45 format '%g°'\nset key bottom right\n";
    std::string plot;
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
    for (std::size_t k = 0; k < times.size(); ++k) {
        const fs::path dat = work / ("push_recovery_" + std::to_string(k) + ".dat");
        std::ostringstream d;
        d << "# heading_deg largest_survived_Ns\n";
        std::string first;
        for (const auto& p : result.at("points"))
            if (p.at("at_s").get<double>() == times[k]) {
                std::ostringstream line;
                line << p.at("heading_deg").get<double>() << " " << p.at("largest_survived_Ns").get<double>() << "\n";
                if (first.empty()) first = line.str();
                d << line.str();
            }
        d << first;  // closed
        writeFileAtomic(dat.string(), d.str());
        char t[64];
        std::snprintf(t, sizeof t, "push at t = %.3f s", times[k]);
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + gnuplotString(dat.string()) +
                " using 1:2 with linespoints lw 2 pt 7 lc rgb '" + colours[k % 6] + "' title " + gnuplotString(t);
    }
    gp << plot << "\n";
    const fs::path script = work / "push_recovery.gp";
    writeFileAtomic(script.string(), gp.str());
    runGnuplotScript(script.string(), {png});
    return png;
}

}  // namespace hydroleg
