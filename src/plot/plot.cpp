#include "hydroleg/plot/plot.h"
#include "hydroleg/io/csv_writer.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/run_files.h"

#include "hydroleg/plot/gnuplot.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/strings.h"

#include <nlohmann/json.hpp>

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

/// gnuplot's 1-based column number of a named CSV column.
int gpColumn(const CsvTable& csv, const std::string& name) {
    const int c = csv.column(name);
    if (c < 0) throw InputError(csv.file, "no column '" + name + "'");
    return c + 1;
}

std::string quoted(const std::string& s) { return gnuplotString(s); }

struct RunInfo {
    std::string scenario;
    double settle_s = 0;
    std::optional<double> boundary;  ///< 0.8·D [m]
    std::string paper_title;
    std::map<std::string, std::pair<double, double>> paper;  ///< joint → {max, mean}
    double sole_length_m = 0.30, sole_width_m = 0.10;          ///< walking: the footprints' size
};

RunInfo readRunInfo(const fs::path& dir, const CsvTable& csv) {
    RunInfo info;
    info.scenario = dir.filename().string();
    const fs::path summary = dir / "summary.json";
    if (fs::exists(summary)) {
        std::ifstream in(summary);
        nlohmann::json j;
        try {
            in >> j;
        } catch (const std::exception& e) {
            throw InputError(summary.string(), std::string("not valid JSON (") + e.what() + ")");
        }
        if (j.contains("scenario") && j["scenario"].is_string()) info.scenario = j["scenario"];
        if (j.contains("settle_s") && j["settle_s"].is_number()) info.settle_s = j["settle_s"];
        if (j.contains("zmp_boundaries_m") && j["zmp_boundaries_m"].is_array() &&
            j["zmp_boundaries_m"].size() == 3)
            info.boundary = j["zmp_boundaries_m"][2].get<double>();
        if (j.contains("paper") && j["paper"].is_object()) {
            info.paper_title = j["paper"].value("title", "");
            for (const auto& [name, v] : j["paper"]["joints"].items())
                info.paper[name] = {v.value("max_abs_error_rad", NAN), v.value("mean_abs_error_rad", NAN)};
        }
        if (j.contains("walking") && j["walking"].is_object()) {
            info.sole_length_m = j["walking"].value("sole_length_m", info.sole_length_m);
            info.sole_width_m = j["walking"].value("sole_width_m", info.sole_width_m);
        }
    }
    if (!info.boundary) info.boundary = inferZmpBoundary(csv);
    return info;
}

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

}  // namespace

std::vector<std::string> csvJoints(const CsvTable& csv) {
    std::vector<std::string> out;
    for (const std::string& h : csv.header)
        if (endsWith(h, "_des")) {
            const std::string j = h.substr(0, h.size() - 4);
            if (csv.column(j + "_pos") >= 0) out.push_back(j);
        }
    return out;
}

std::vector<JointError> trackingErrors(const CsvTable& csv, double settle_s) {
    const auto& t = csv.at("time");
    std::vector<JointError> out;
    for (const std::string& j : csvJoints(csv)) {
        const auto& des = csv.at(j + "_des");
        const auto& pos = csv.at(j + "_pos");
        JointError e;
        e.joint = j;
        long n = 0;
        for (size_t r = 0; r < t.size(); ++r) {
            if (t[r] < settle_s - 1e-9) continue;
            const double a = std::abs(des[r] - pos[r]);
            e.max_abs = std::max(e.max_abs, a);
            e.mean_abs += a;
            ++n;
        }
        if (n) e.mean_abs /= n;
        out.push_back(e);
    }
    return out;
}

/// The ZMP y the blends were computed from: the sensed one where the run logged it (on the
/// ground), else zmp_y (-1 if neither).
int schedulerZmpColumn(const CsvTable& csv) {
    const int sensed = csv.column("sensed_zmp_y");
    return sensed >= 0 ? sensed : csv.column("zmp_y");
}

std::optional<double> inferZmpBoundary(const CsvTable& csv) {
    const int y = schedulerZmpColumn(csv), b = csv.column("l_blend");
    if (y < 0 || b < 0) return std::nullopt;
    std::vector<double> estimates;
    for (size_t r = 0; r < csv.rows(); ++r) {
        const double blend = csv.columns[b][r], zy = csv.columns[y][r];
        if (std::isfinite(zy) && std::abs(blend) > 0.05 && std::abs(blend) < 0.95)
            estimates.push_back(zy / blend);
    }
    if (estimates.empty()) return std::nullopt;
    std::nth_element(estimates.begin(), estimates.begin() + estimates.size() / 2, estimates.end());
    return std::abs(estimates[estimates.size() / 2]);
}

std::vector<std::string> plotRun(const std::string& run_dir) {
    const fs::path dir(run_dir);
    if (!fs::is_directory(dir)) throw InputError(run_dir, "not a run folder");
    if (!hasRunTable(run_dir, "trajectory"))
        throw InputError(run_dir, "no trajectory.csv or trajectory.h5 (run a scenario first)");
    const CsvTable csv = readRunTable(run_dir, "trajectory");
    if (csv.rows() < 2) throw InputError(csv.file, "fewer than two rows to plot");
    const RunInfo info = readRunInfo(dir, csv);
    const std::vector<std::string> joints = csvJoints(csv);
    if (joints.empty()) throw InputError(csv.file, "no <joint>_des/_pos columns");
    requireGnuplot("hydroleg plot");

    const fs::path work = dir / "plots";
    fs::create_directories(work);
    // gnuplot reads text: an HDF5 run's trajectory is written out for it, as the CSV it would be
    fs::path csv_path = dir / "trajectory.csv";
    if (!fs::exists(csv_path)) {
        csv_path = work / "trajectory.csv";
        CsvWriter out(csv_path.string(), csv.header);
        std::vector<double> row(csv.header.size());
        for (std::size_t r = 0; r < csv.rows(); ++r) {
            for (std::size_t c = 0; c < row.size(); ++c) row[c] = csv.columns[c][r];
            out.writeRow(row);
        }
        out.close();
    }
    std::vector<std::string> pngs;
    std::ostringstream gp;
    const std::string data = quoted(csv_path.string());
    gp << "# hydroleg plot: the paper's figures from " << csv_path.string() << "\n"
       << "# Rerun with: gnuplot " << (work / "figures.gp").string() << "\n"
       << "set datafile separator ','\nset datafile columnheaders\n"
       << "set grid lc rgb '#dddddd'\nset key noenhanced top right font ',8'\n";
    const std::string settle_line =
        info.settle_s > 0 ? "set arrow 1 from " + fmt(info.settle_s) + ", graph 0 to " +
                                fmt(info.settle_s) + ", graph 1 nohead dt 3 lc rgb '#888888'\n"
                          : "";

    // Figs. 7–9: every joint of a leg, desired vs actual, error ×10.
    for (const std::string side : {"l", "r"}) {
        std::vector<std::string> leg;
        for (const auto& j : joints)
            if (j.rfind(side + "_", 0) == 0) leg.push_back(j);
        if (leg.empty()) continue;
        const std::string png = (dir / ("fig_joints_" + std::string(side == "l" ? "left" : "right") + ".png")).string();
        pngs.push_back(png);
        gp << "\nset terminal pngcairo noenhanced size 1000," << 190 * leg.size() + 60 << " font 'DejaVu Sans,9'\n"
           << "set output " << quoted(png) << "\n" << settle_line
           << "set multiplot layout " << leg.size() << ",1 title " << quoted(
                  info.scenario + ": " + (side == "l" ? "left" : "right") +
                  " leg, desired vs actual joint angle [rad], error magnified x10") << "\n"
           << "set lmargin 12\nset rmargin 3\n";
        for (size_t k = 0; k < leg.size(); ++k) {
            const int d = gpColumn(csv, leg[k] + "_des"), p = gpColumn(csv, leg[k] + "_pos");
            gp << (k + 1 == leg.size() ? "set xlabel 'time [s]'\n" : "unset xlabel\n")
               << "set ylabel " << quoted(leg[k]) << "\n"
               << "plot " << data << " using 1:" << d << " with lines dt 2 lw 1.5 lc rgb 'black' title 'desired', \\\n"
               << "     '' using 1:" << p << " with lines lw 1.2 lc rgb '#1f77b4' title 'actual', \\\n"
               << "     '' using 1:(10*($" << d << "-$" << p << ")) with lines lw 1 lc rgb '#d62728' title 'error x10'\n";
        }
        gp << "unset multiplot\nunset xlabel\n";
    }

    // Fig. 9, lower panel: the ZMP the blends were computed from (the sensed one, with the true
    // one beside it where both were logged), the switching boundaries, and the legs' blends.
    const int zy = schedulerZmpColumn(csv), true_zy = csv.column("zmp_y");
    const bool sensed = zy >= 0 && zy != true_zy;
    bool have_zmp = false;
    if (zy >= 0)
        for (double v : csv.columns[zy]) have_zmp = have_zmp || std::isfinite(v);
    if (have_zmp) {
        const std::string png = (dir / "fig_zmp.png").string();
        pngs.push_back(png);
        gp << "\nset terminal pngcairo noenhanced size 1000,650 font 'DejaVu Sans,9'\nset output " << quoted(png) << "\n"
           << settle_line << "set multiplot layout 2,1 title "
           << quoted(info.scenario + (sensed ? ": the ZMP the scheduler read, and the gain switching"
                                             : ": ZMP and the gain switching")) << "\n"
           << "set lmargin 12\nset ylabel 'ZMP y [m]'\nunset xlabel\n";
        // the true ZMP first, under the sensed one
        std::string plot = "plot " + data;
        if (sensed) plot += " using 1:" + std::to_string(true_zy + 1) + " with lines lw 2.5 lc rgb '#bbbbbb' title 'true ZMP y', \\\n     ''";
        plot += " using 1:" + std::to_string(zy + 1) + " with lines lw 1.2 lc rgb '#7b2d8e' title " +
                (sensed ? "'sensed ZMP y (left +): the blends follow it'" : "'ZMP y (left +)'");
        if (info.boundary) {
            const double b = *info.boundary;
            int tag = 10;
            for (const auto& [y, name] : std::vector<std::pair<double, std::string>>{
                     {-b, "boundary 1 (right foot: right high, left low)"}, {0.0, "boundary 2 (both middle)"},
                     {b, "boundary 3 (left foot: left high, right low)"}}) {
                gp << "set arrow " << tag << " from graph 0, first " << fmt(y) << " to graph 1, first "
                   << fmt(y) << " nohead dt 2 lc rgb '#555555'\n"
                   << "set label " << tag << " " << quoted(name) << " at graph 0.01, first "
                   << fmt(y) << " offset 0,0.5 font ',7' tc rgb '#555555'\n";
                ++tag;
            }
        }
        gp << plot << "\n";
        gp << "unset label\n";
        for (int tag = 10; tag < 13; ++tag) gp << "unset arrow " << tag << "\n";
        gp << "set ylabel 'gain blend'\nset xlabel 'time [s]'\nset yrange [-1.15:1.15]\n"
           << "set ytics ('low' -1, 'middle' 0, 'high' 1)\n"
           << "plot " << data << " using 1:" << gpColumn(csv, "l_blend")
           << " with lines lw 1.5 lc rgb '#1f77b4' title 'left leg', \\\n"
           << "     '' using 1:" << gpColumn(csv, "r_blend") << " with lines lw 1.5 dt 2 lc rgb '#d62728' title 'right leg'\n"
           << "unset multiplot\nset yrange [*:*]\nset ytics autofreq\nunset xlabel\n";
    }

    // Fig. 10: ZMP control in double support — reference and measured ZMP, the pelvis command.
    if (csv.column("zmp_y_ref") >= 0 && have_zmp) {
        const auto& t = csv.at("time");
        const auto& z = csv.at("zmp_y");
        // A centred moving average over 0.4 s shows the ZMP beneath fast sway.
        const fs::path dat = work / "zmp_average.dat";
        {
            std::ostringstream out;
            const double dt = (t.back() - t.front()) / std::max<size_t>(1, t.size() - 1);
            const long half = std::max(1L, static_cast<long>(std::lround(0.2 / dt)));
            for (size_t k = 0; k < t.size(); ++k) {
                double sum = 0;
                long n = 0;
                for (long j = static_cast<long>(k) - half; j <= static_cast<long>(k) + half; ++j)
                    if (j >= 0 && j < static_cast<long>(t.size()) && std::isfinite(z[j])) {
                        sum += z[j];
                        ++n;
                    }
                out << fmt(t[k]) << "," << (n ? fmt(sum / n) : std::string("nan")) << "\n";
            }
            writeFileAtomic(dat.string(), out.str());
        }
        const std::string png = (dir / "fig_zmp_control.png").string();
        pngs.push_back(png);
        gp << "\nset terminal pngcairo noenhanced size 1000,650 font 'DejaVu Sans,9'\nset output " << quoted(png) << "\n"
           << settle_line << "set multiplot layout 2,1 title "
           << quoted(info.scenario + ": ZMP control in double support (Fig. 10 analog)") << "\n"
           << "set lmargin 12\nset ylabel 'ZMP y [m]'\nunset xlabel\n"
           << "plot " << data << " using 1:" << zy + 1 << " with lines lw 0.8 lc rgb '#c5b0d5' title 'measured', \\\n"
           << "     " << quoted(dat.string()) << " using 1:2 with lines lw 2 lc rgb '#7b2d8e' title 'measured, 0.4 s moving average', \\\n"
           << "     " << data << " using 1:" << gpColumn(csv, "zmp_y_ref") << " with lines lw 2 dt 2 lc rgb 'black' title 'reference'\n"
           << "set ylabel 'pelvis y [m]'\nset xlabel 'time [s]'\n"
           << "plot " << data << " using 1:" << gpColumn(csv, "pelvis_cmd_y") << " with lines lw 1.5 lc rgb '#1f77b4' title 'commanded offset', \\\n"
           << "     '' using 1:" << gpColumn(csv, "pelvis_y") << " with lines lw 1 lc rgb '#d62728' title 'measured pelvis y'\n"
           << "unset multiplot\nunset xlabel\n";
    }

    // Walking: a top view (footprints, reference and measured ZMP, mass centre) and x, y in time.
    bool walking = false;
    if (csv.column("zmp_ref_x") >= 0)
        for (double v : csv.at("zmp_ref_x")) walking = walking || std::isfinite(v);
    if (walking) {
        // one footprint per stance: the sole centre at the middle of each contact interval
        const fs::path prints = work / "footprints.dat";
        {
            std::ostringstream out;
            const auto& t = csv.at("time");
            for (const std::string side : {"l", "r"}) {
                const auto& c = csv.at(side + "_contact");
                const auto& x = csv.at(side + "_foot_x");
                const auto& y = csv.at(side + "_foot_y");
                std::size_t start = 0;
                for (std::size_t k = 1; k <= c.size(); ++k) {
                    const bool end = k == c.size() || c[k] < 0.5;  // a contact interval ends at k − 1
                    if (c[k - 1] > 0.5 && end && t[k - 1] - t[start] > 0.1) {
                        const std::size_t m = (start + k - 1) / 2;
                        const double hl = info.sole_length_m / 2, hw = info.sole_width_m / 2;
                        for (const auto& [dx, dy] : std::vector<std::pair<double, double>>{
                                 {-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}, {-hl, -hw}})
                            out << fmt(x[m] + dx) << "," << fmt(y[m] + dy) << "\n";
                        out << "\n";
                    }
                    if (end || c[k - 1] < 0.5) start = k;
                }
            }
            writeFileAtomic(prints.string(), out.str());
        }
        const std::string png = (dir / "fig_walking.png").string();
        pngs.push_back(png);
        const int zx = gpColumn(csv, "zmp_world_x"), zyw = gpColumn(csv, "zmp_world_y");
        const int rx = gpColumn(csv, "zmp_ref_x"), ry = gpColumn(csv, "zmp_ref_y");
        const int cx = gpColumn(csv, "com_x"), cy = gpColumn(csv, "com_y");
        gp << "\nset terminal pngcairo noenhanced size 1000,1000 font 'DejaVu Sans,9'\nset output " << quoted(png) << "\n"
           << "unset arrow\nset multiplot title " << quoted(info.scenario + ": walking on the ground") << "\n"
           << "set lmargin 12\nset origin 0,0.52\nset size 1,0.46\nset size ratio -1\n"
           << "set xlabel 'x [m]'\nset ylabel 'y [m]'\n"
           << "plot " << quoted(prints.string()) << " using 1:2 with lines lw 1.5 lc rgb '#555555' title 'footprints', \\\n"
           << "     " << data << " using " << rx << ":" << ry << " with lines lw 2 dt 2 lc rgb 'black' title 'reference ZMP', \\\n"
           << "     '' using " << zx << ":" << zyw << " with lines lw 0.8 lc rgb '#7b2d8e' title 'measured ZMP', \\\n"
           << "     '' using " << cx << ":" << cy << " with lines lw 1.5 lc rgb '#2ca02c' title 'mass centre'\n"
           << "set size noratio\nset origin 0,0.26\nset size 1,0.25\n" << settle_line
           << "unset xlabel\nset ylabel 'x [m]'\n"
           << "plot " << data << " using 1:" << rx << " with lines lw 2 dt 2 lc rgb 'black' title 'reference ZMP', \\\n"
           << "     '' using 1:" << zx << " with lines lw 0.8 lc rgb '#7b2d8e' title 'measured ZMP', \\\n"
           << "     '' using 1:" << cx << " with lines lw 1.5 lc rgb '#2ca02c' title 'mass centre'\n"
           << "set origin 0,0\nset size 1,0.25\nset xlabel 'time [s]'\nset ylabel 'y [m]'\n"
           << "plot " << data << " using 1:" << ry << " with lines lw 2 dt 2 lc rgb 'black' title 'reference ZMP', \\\n"
           << "     '' using 1:" << zyw << " with lines lw 0.8 lc rgb '#7b2d8e' title 'measured ZMP', \\\n"
           << "     '' using 1:" << cy << " with lines lw 1.5 lc rgb '#2ca02c' title 'mass centre', \\\n"
           << "     '' using 1:" << gpColumn(csv, "l_foot_y") << " with lines lw 1 lc rgb '#1f77b4' title 'left sole', \\\n"
           << "     '' using 1:" << gpColumn(csv, "r_foot_y") << " with lines lw 1 dt 2 lc rgb '#d62728' title 'right sole'\n"
           << "unset multiplot\nunset xlabel\nunset arrow\n";
    }

    // Table III/IV next to ours: a bar per joint, max and mean.
    {
        const std::vector<JointError> errs = trackingErrors(csv, info.settle_s);
        const fs::path dat = work / "errors.dat";
        std::ostringstream out;
        out << "joint\tmax\tpaper_max\tmean\tpaper_mean\n";
        for (const auto& e : errs) {
            const auto p = info.paper.find(e.joint);
            auto cell = [&](bool mx) {
                if (p == info.paper.end()) return std::string("?");
                const double v = mx ? p->second.first : p->second.second;
                return std::isfinite(v) ? fmt(v) : std::string("?");
            };
            out << e.joint << "\t" << fmt(e.max_abs) << "\t" << cell(true) << "\t" << fmt(e.mean_abs)
                << "\t" << cell(false) << "\n";
        }
        writeFileAtomic(dat.string(), out.str());
        const std::string png = (dir / "fig_errors.png").string();
        pngs.push_back(png);
        const std::string paper = info.paper_title.empty() ? "paper" : "paper, " + info.paper_title;
        gp << "\nset terminal pngcairo noenhanced size 1000,700 font 'DejaVu Sans,9'\nset output " << quoted(png) << "\n"
           << "unset arrow\nset datafile separator '\\t'\nset datafile missing '?'\n"
           << "set style data histograms\nset style histogram clustered gap 1\n"
           << "set style fill solid 0.85 border -1\nset boxwidth 0.9\nset xtics rotate by -40 font ',8'\n"
           << "set yrange [0:*]\nset multiplot layout 2,1 title "
           << quoted(info.scenario + ": tracking error over the motion (t >= " + fmt(info.settle_s) + " s)") << "\n"
           << "set ylabel 'max |error| [rad]'\n"
           << "plot " << quoted(dat.string()) << " using 2:xtic(1) title 'hydroleg' lc rgb '#1f77b4', '' using 3 title "
           << quoted(paper) << " lc rgb '#bbbbbb'\n"
           << "set ylabel 'mean |error| [rad]'\n"
           << "plot " << quoted(dat.string()) << " using 4:xtic(1) title 'hydroleg' lc rgb '#1f77b4', '' using 5 title "
           << quoted(paper) << " lc rgb '#bbbbbb'\n"
           << "unset multiplot\n";
    }

    const fs::path script = work / "figures.gp";
    {
        writeFileAtomic(script.string(), gp.str());
    }
    runGnuplotScript(script.string(), pngs);
    return pngs;
}

}  // namespace hydroleg
