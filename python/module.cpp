// hydroleg's Python module (_hydroleg, wrapped by the package in python/hydroleg/): the strict
// scenario loader, a run in process with the GIL released, a finished run read back, sweeps, and
// the pure parts a researcher reuses (LQR, the actuator law, the ZMP, the preview gains, the
// model's numbers). Arrays are handed to numpy without a copy: each std::vector moves into a
// capsule that the array keeps alive. Nothing here computes what the C++ library does not.
#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/analysis/monte_carlo.h"
#include "hydroleg/analysis/sweep.h"
#include "hydroleg/contact/zmp.h"
#include "hydroleg/control/controller.h"
#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/control/joint_controller.h"
#include "hydroleg/control/lqr.h"
#include "hydroleg/control/qp_solver.h"
#include "hydroleg/control/preview_control.h"
#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/run_files.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/output_lock.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/util/interrupt.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace hydroleg;

namespace {

/// A numpy array over the vector's own buffer, which the array then owns: no copy.
py::array_t<double> adoptArray(std::vector<double>&& v) {
    auto* heap = new std::vector<double>(std::move(v));
    py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<double>*>(p); });
    return py::array_t<double>({heap->size()}, {sizeof(double)}, heap->data(), owner);
}

py::list adoptColumns(std::vector<std::vector<double>>& columns) {
    py::list out;
    for (auto& c : columns) out.append(adoptArray(std::move(c)));
    return out;
}

/// While any run is in progress, SIGINT and SIGTERM are hydroleg's: recorded, and the runs stop at
/// their next tick as the CLI's does. The first run saves Python's handlers, the last puts them
/// back (runs in several threads share one scope).
class InterruptScope {
public:
    InterruptScope() {
        std::lock_guard<std::mutex> lock(mutex());
        if (active()++ == 0) {
            clearInterrupt();
            sigaction(SIGINT, nullptr, &savedInt());
            sigaction(SIGTERM, nullptr, &savedTerm());
            installInterruptHandlers();
        }
    }
    ~InterruptScope() {
        std::lock_guard<std::mutex> lock(mutex());
        if (--active() == 0) {
            sigaction(SIGINT, &savedInt(), nullptr);
            sigaction(SIGTERM, &savedTerm(), nullptr);
        }
    }
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

private:
    static std::mutex& mutex() { static std::mutex m; return m; }
    static int& active() { static int n = 0; return n; }
    static struct sigaction& savedInt() { static struct sigaction s {}; return s; }
    static struct sigaction& savedTerm() { static struct sigaction s {}; return s; }
};

/// A controller written in Python behind the C++ seam (control/controller.h): the object's
/// step(t, readings) gives the 14 valve commands at each control tick. `readings` is one object
/// for the whole run whose arrays are numpy views of buffers here, refilled each tick (no array
/// is made per tick; they are read-only): angle, rate, torque (the joint sensors), target (the
/// motion's desired angles), blend (each leg's gain blend from the scheduler on the sensed ZMP,
/// as eq5's), plan_torque, plan_rate (the plan's feed-forward, zeros without one), and the
/// scalars tick, zmp_valid, zmp_y, zmp_D, planned. An optional start(info) first gets the
/// plan: the joints' names, their gain rows (14 × low/middle/high × k1..k4), the tick and
/// whether the scenario asks for the feed-forward. The GIL is taken for each tick only.
class PyController final : public Controller {
public:
    /// `error`: where the exception step raises is kept for the caller (who holds it, and the GIL
    /// when it reads it).
    PyController(py::object obj, const ControlPlan& plan, py::object* error)
        : obj_(std::move(obj)), error_(error), schedule_(plan.schedule, plan.tick_s), gains_(plan.gains),
          buffers_(std::make_shared<Buffers>()) {
        py::gil_scoped_acquire gil;
        if (!py::hasattr(obj_, "step")) throw InputError("controller: the object has no step(t, readings) method");
        step_ = obj_.attr("step");
        wants_plan_ = py::hasattr(obj_, "wants_plan") && obj_.attr("wants_plan").cast<bool>();
        const py::capsule keep(new std::shared_ptr<Buffers>(buffers_),
                               [](void* p) { delete static_cast<std::shared_ptr<Buffers>*>(p); });
        const auto view = [&](double* data, std::size_t n) {
            py::array_t<double> a({n}, {sizeof(double)}, data, keep);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
        };
        Buffers& b = *buffers_;
        readings_ = py::module_::import("types").attr("SimpleNamespace")();
        readings_.attr("angle") = view(b.angle.data(), kNumJoints);
        readings_.attr("rate") = view(b.rate.data(), kNumJoints);
        readings_.attr("torque") = view(b.torque.data(), kNumJoints);
        readings_.attr("target") = view(b.target.data(), kNumJoints);
        readings_.attr("blend") = view(b.blend.data(), 2);
        readings_.attr("plan_torque") = view(b.plan_torque.data(), kNumJoints);
        readings_.attr("plan_rate") = view(b.plan_rate.data(), kNumJoints);
        if (py::hasattr(obj_, "start")) {
            py::array_t<double> g({kNumJoints, 3, 4});
            auto w = g.mutable_unchecked<3>();
            for (int i = 0; i < kNumJoints; ++i) {
                const GainRow* rows[3] = {&plan.gains[i].low, &plan.gains[i].middle, &plan.gains[i].high};
                for (int m = 0; m < 3; ++m) {
                    w(i, m, 0) = rows[m]->k1, w(i, m, 1) = rows[m]->k2;
                    w(i, m, 2) = rows[m]->k3, w(i, m, 3) = rows[m]->k4;
                }
            }
            py::list names;
            for (const std::string& n : jointNames()) names.append(n);
            obj_.attr("start")(py::dict(py::arg("joint_names") = names, py::arg("gains") = g,
                                        py::arg("tick_s") = plan.tick_s, py::arg("feedforward") = plan.feedforward));
        }
    }
    ~PyController() override {
        py::gil_scoped_acquire gil;  // the Python objects go with the GIL held
        step_ = py::object();
        readings_ = py::object();
        obj_ = py::object();
    }

    bool wantsPlan() const override { return wants_plan_; }

    void step(const ControlInput& in, ControlOutput& out) override {
        const LegBlends blends = schedule_.update(in.zmp_valid, in.zmp_y, in.zmp_D);
        Buffers& b = *buffers_;
        b.angle = in.angle, b.rate = in.rate, b.torque = in.torque, b.target = in.target;
        b.blend = {blends.left, blends.right};
        b.plan_torque = in.plan ? in.plan->torque : std::array<double, kNumJoints>{};
        b.plan_rate = in.plan ? in.plan->rate : std::array<double, kNumJoints>{};
        {
            py::gil_scoped_acquire gil;
            try {
                readings_.attr("tick") = tick_;
                readings_.attr("zmp_valid") = in.zmp_valid;
                readings_.attr("zmp_y") = in.zmp_y;
                readings_.attr("zmp_D") = in.zmp_D;
                readings_.attr("planned") = in.plan != nullptr && in.plan->planned;
                const py::object r = step_(in.time, readings_);
                const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
                if (!a || a.ndim() != 1 || a.shape(0) != kNumJoints)
                    throw InputError(at(in.time) + ": the controller's step returned " + shapeOf(r) +
                                     ", not the 14 valve commands");
                for (int i = 0; i < kNumJoints; ++i) {
                    out.valve[i] = a.data()[i];
                    if (!std::isfinite(out.valve[i]))
                        throw InputError(at(in.time) + ": the controller's valve command for " + jointNames()[i] +
                                         " is " + std::to_string(out.valve[i]));
                }
            } catch (py::error_already_set& e) {  // ends the run at this tick; the caller re-raises it
                *error_ = e.value();
                throw ControllerStopped(at(in.time) + ": the controller raised " +
                                        std::string(py::str(e.type().attr("__name__"))) + ": " +
                                        std::string(py::str(e.value())));
            }
        }
        out.l_blend = blends.left, out.r_blend = blends.right;
        for (int i = 0; i < kNumJoints; ++i) out.k1[i] = blendGains(gains_[i], i < kJointsPerLeg ? blends.left : blends.right).k1;
        ++tick_;
    }

private:
    struct Buffers {
        std::array<double, kNumJoints> angle{}, rate{}, torque{}, target{}, plan_torque{}, plan_rate{};
        std::array<double, 2> blend{};
    };
    std::string at(double t) const { return "tick " + std::to_string(tick_) + " (t = " + std::to_string(t) + " s)"; }
    static std::string shapeOf(const py::object& r) {
        const std::string type = py::str(py::type::of(r).attr("__name__"));
        if (py::hasattr(r, "shape")) return std::string(py::str(r.attr("shape"))) + " (" + type + ")";
        return "a " + type;
    }

    py::object obj_, step_, readings_;
    py::object* error_;
    BlendSchedule schedule_;
    std::array<GainTable, kNumJoints> gains_;
    std::shared_ptr<Buffers> buffers_;
    bool wants_plan_ = false;
    long tick_ = 0;
};

/// One run in process: what `hydroleg run` does, with its files only when `out` is given.
py::tuple runScenarioPy(const Scenario& given, std::optional<double> duration, bool render,
                        std::optional<std::string> out, py::object controller) {
    Scenario sc = given;
    if (!render) sc.output.render.enabled = false;
    if (duration && *duration <= sc.settle_s)
        throw InputError("duration " + std::to_string(*duration) + " must exceed settle_s = " +
                         std::to_string(sc.settle_s));
    const ModelFile model = loadModelFile(sc.model_file);
    std::optional<PaperTable> paper;
    if (!sc.compare_with.empty()) paper = loadPaperTable(model.robot.paper_results_file, sc.compare_with);
    std::optional<OutputLock> lock;
    if (out) {
        std::error_code ec;
        fs::create_directories(*out, ec);
        if (ec || !fs::is_directory(*out)) throw InputError(*out + ": cannot create output directory (" + ec.message() + ")");
        lock.emplace(*out);  // one run per folder, as the CLI
    }
    TrajectoryTable table;
    RunOptions opts;
    opts.out_dir = out.value_or("");
    opts.progress = false;
    opts.duration_override = duration;
    opts.table = &table;
    py::object controller_error = py::none();  // what a Python controller raised, re-raised by run()
    if (!controller.is_none())
        opts.controller = [&](const ControlPlan& plan) -> std::unique_ptr<Controller> {
            return std::make_unique<PyController>(controller, plan, &controller_error);
        };
    RunSummary summary;
    int signal = 0;
    {
        InterruptScope signals;
        py::gil_scoped_release free;  // other Python threads run, and other runs beside this one
        summary = runScenario(sc, model, opts);
        signal = summary.interrupted ? summary.interrupt_signal : 0;
    }
    std::string summary_error;
    if (out) {
        try {
            writeSummaryJson((fs::path(*out) / "summary.json").string(), summary, paper);
        } catch (const WriteError& e) {
            summary_error = e.what();
        }
    }
    const std::string json = summaryJson(summary, paper).dump();
    return py::make_tuple(json, table.header, adoptColumns(table.columns), signal,
                          summary.output_error.empty() ? summary_error : summary.output_error, controller_error);
}

py::tuple readCsvPy(const std::string& path) {
    CsvTable t;
    {
        py::gil_scoped_release free;
        t = readCsv(path);
    }
    return py::make_tuple(t.header, adoptColumns(t.columns));
}

py::tuple readRunTablePy(const std::string& dir, const std::string& name) {
    CsvTable t;
    {
        py::gil_scoped_release free;
        t = readRunTable(dir, name);
    }
    return py::make_tuple(t.header, adoptColumns(t.columns));
}

std::string sweepPy(const std::vector<std::string>& scenarios, const std::vector<std::string>& sets,
                    const std::string& cells_dir, int threads, std::optional<double> duration,
                    std::size_t samples, std::uint64_t seed, const std::vector<std::string>& vary,
                    const std::string& keep_runs_dir) {
    std::vector<SweepAxis> axes;
    for (const std::string& s : sets) axes.push_back(parseSweepAxis(s));
    std::vector<VariedKey> varied;
    for (const std::string& v : vary) varied.push_back(parseVary(v));
    if (!vary.empty() && samples == 0) throw InputError("vary needs samples");
    std::vector<SweepSample> draws;
    for (std::size_t k = 0; k < samples; ++k) {
        SweepSample s;
        s.set = drawSample(varied, seed, k, s.seed);
        draws.push_back(std::move(s));
    }
    const auto plan = planSweepCells(scenarios, axes, cells_dir, draws);
    SweepRunOptions opts;
    opts.threads = threads;
    opts.progress = false;
    opts.duration_s = duration;
    opts.keep_runs_dir = keep_runs_dir;
    std::vector<SweepCell> cells;
    {
        InterruptScope signals;
        py::gil_scoped_release free;
        cells = runSweep(plan, opts);
    }
    nlohmann::json j = sweepJson(cells);
    if (samples > 0)  // sweep.json's Monte Carlo block, as the CLI writes it: what drew the samples, and the statistics
        j["monte_carlo"] = {{"samples", samples}, {"seed", seed}, {"vary", vary},
                            {"scenarios", monteCarloSummary(cells, varied)}};
    return j.dump();
}

py::dict actuatorDict(const ActuatorParams& p) {
    py::dict d;
    d["a"] = p.a, d["b"] = p.b, d["c"] = p.c, d["u_max"] = p.u_max, d["arm_c0"] = p.arm_c0, d["arm_c1"] = p.arm_c1;
    return d;
}

ActuatorParams actuatorFrom(const py::dict& d) {
    ActuatorParams p;
    for (const auto& kv : d) {
        const std::string k = py::str(kv.first);
        const double v = kv.second.cast<double>();
        if (k == "a") p.a = v;
        else if (k == "b") p.b = v;
        else if (k == "c") p.c = v;
        else if (k == "u_max") p.u_max = v;
        else if (k == "arm_c0") p.arm_c0 = v;
        else if (k == "arm_c1") p.arm_c1 = v;
        else throw py::key_error("actuator parameters: no key '" + k + "' (a, b, c, u_max, arm_c0, arm_c1)");
    }
    validate(p);
    return p;
}

py::dict gainRowDict(const GainRow& r) {
    py::dict d;
    d["k1"] = r.k1, d["k2"] = r.k2, d["k3"] = r.k3, d["k4"] = r.k4;
    return d;
}

py::dict modelDict(const std::string& path) {
    const ModelFile file = loadModelFile(path);
    const RobotModel& m = file.robot;
    py::dict d;
    d["file"] = m.file;
    d["urdf_file"] = m.urdf_file;
    d["gravity_mps2"] = m.gravity_mps2;
    d["total_mass_kg"] = m.tree.totalMass();
    d["joint_damping_Nms_per_rad"] = m.joint_damping;
    py::dict links;
    for (const UrdfLink& l : m.tree.links) {
        py::dict e;
        e["mass_kg"] = l.mass;
        e["com_m"] = l.com;
        e["inertia_kgm2"] = l.inertia_com;
        links[py::str(l.name)] = e;
    }
    d["links"] = links;
    py::dict joints;
    for (const std::string& j : jointNames()) {
        const GroupGains& g = file.control.gains(j);
        py::dict e;
        e["actuator_class"] = m.group(j).actuator_class;
        e["actuator"] = actuatorDict(m.actuator(j));
        e["gains"] = py::dict(py::arg("low") = gainRowDict(g.table.low), py::arg("middle") = gainRowDict(g.table.middle),
                              py::arg("high") = gainRowDict(g.table.high));
        e["gains_source"] = py::make_tuple(g.source[0], g.source[1], g.source[2]);
        e["standard_angle_rad"] = m.standardAngle(j);
        joints[py::str(j)] = e;
    }
    d["joints"] = joints;
    d["lqr"] = py::dict(py::arg("Q") = Eigen::MatrixXd(file.control.lqr.Q), py::arg("R") = file.control.lqr.R);
    py::dict feet;
    feet["sole_length_m"] = m.feet.sole_length_m;
    feet["sole_width_m"] = m.feet.sole_width_m;
    feet["ankle_height_m"] = m.feet.ankle_height_m;
    feet["sole_points_m"] = m.solePoints();
    feet["sole_centre_m"] = m.soleCentre();
    feet["sensor_origin_m"] = m.soleSensor();
    d["feet"] = feet;
    py::dict contact;
    contact["stiffness_N_per_m"] = m.contact.stiffness_N_per_m;
    contact["loss_factor"] = m.contact.loss_factor;
    contact["friction_coefficient"] = m.contact.friction_coefficient;
    contact["on_N"] = m.contact_on_N;
    contact["off_N"] = m.contact_off_N;
    contact["min_zmp_load_N"] = m.min_zmp_load_N;
    d["contact"] = contact;
    return d;
}

FootWrench wrenchFrom(const py::object& o) {
    FootWrench w;
    const auto get = [&](const char* key, int index) -> Eigen::Vector3d {
        py::object v = py::isinstance<py::dict>(o) ? o.cast<py::dict>()[key] : o.attr("__getitem__")(index);
        return v.cast<Eigen::Vector3d>();
    };
    w.origin = get("origin", 0);
    w.force = get("force", 1);
    w.moment = get("moment", 2);
    return w;
}

}  // namespace

PYBIND11_MODULE(_hydroleg, m) {
    m.doc() = "hydroleg's C++ core (use the hydroleg package, which wraps it)";
    // InputError with the C++ error's own parts as attributes (file, line, column, key, message;
    // None where the thrower did not know them): never read back from the text
    static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            const InputWhere& w = e.where();
            py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());  // an instance
            err.attr("file") = w.file.empty() ? py::object(py::none()) : py::object(py::str(w.file));
            err.attr("line") = w.line > 0 ? py::object(py::int_(w.line)) : py::object(py::none());
            err.attr("column") = w.column > 0 ? py::object(py::int_(w.column)) : py::object(py::none());
            err.attr("key") = w.key.empty() ? py::object(py::none()) : py::object(py::str(w.key));
            err.attr("message") = py::str(e.message());
            PyErr_SetObject(input_error.ptr(), err.ptr());
        }
    });
    py::register_exception_translator([](std::exception_ptr p) {  // a failed write: the OS's reason, as OSError
        try {
            if (p) std::rethrow_exception(p);
        } catch (const WriteError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });

    py::class_<Scenario>(m, "Scenario", "A scenario, loaded and checked (hydroleg.load_scenario).")
        .def_readonly("name", &Scenario::name)
        .def_readonly("file", &Scenario::file)
        .def_readonly("model_file", &Scenario::model_file)
        .def_readonly("duration_s", &Scenario::duration_s)
        .def_readonly("settle_s", &Scenario::settle_s)
        .def_property_readonly("controller_rate_hz", [](const Scenario& s) { return s.controller.rate_hz; })
        .def_property_readonly("ground", [](const Scenario& s) { return s.support == Support::Ground; })
        .def_property_readonly("replay_hz", [](const Scenario& s) { return s.output.replay_hz; })
        .def("__repr__", [](const Scenario& s) {
            return "<hydroleg.Scenario " + s.name + " from " + s.file + ", " + std::to_string(s.duration_s) + " s>";
        });

    m.def("load_scenario",
          py::overload_cast<const std::string&, const std::vector<std::pair<std::string, std::string>>&>(&loadScenario),
          py::arg("path"), py::arg("overrides"));
    m.def("run", &runScenarioPy, py::arg("scenario"), py::arg("duration"), py::arg("render"), py::arg("out"),
          py::arg("controller") = py::none());
    m.def("read_csv", &readCsvPy, py::arg("path"));
    m.def("read_run_table", &readRunTablePy, py::arg("dir"), py::arg("name"));
    m.def("sweep", &sweepPy, py::arg("scenarios"), py::arg("sets"), py::arg("cells_dir"), py::arg("threads"),
          py::arg("duration"), py::arg("samples"), py::arg("seed"), py::arg("vary"), py::arg("keep_runs_dir"));
    m.def("model", &modelDict, py::arg("path"));

    m.def("lqr", [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
        const LqrResult r = solveLqr(A, B, Q, R);
        return py::make_tuple(r.K, r.P, r.poles, r.relative_residual);
    }, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"));
    m.def("dlqr", [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
        const DlqrResult r = solveDlqr(A, B, Q, R);
        return py::make_tuple(r.K, r.P, r.poles, r.relative_residual);
    }, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"));
    m.def("solve_qp", [](const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A_eq,
                         const Eigen::VectorXd& b_eq, const Eigen::MatrixXd& A_in, const Eigen::VectorXd& b_in) {
        const QpResult r = solveQp({H, g, A_eq, b_eq, A_in, b_in});
        return py::make_tuple(std::string(qpStatusName(r.status)), r.x, r.lambda_eq, r.lambda_in, r.cost, r.iterations);
    }, py::arg("H"), py::arg("g"), py::arg("A_eq"), py::arg("b_eq"), py::arg("A_in"), py::arg("b_in"));
    m.def("torque_rate", [](const py::dict& params, py::array_t<double> theta, py::array_t<double> theta_dot,
                            py::array_t<double> tau, py::array_t<double> u) {
        const ActuatorParams p = actuatorFrom(params);
        auto f = py::vectorize([p](double th, double thd, double t, double uu) {
            return torqueRate(p, th, thd, t, saturateValve(p, uu));  // as the plant sees a held command
        });
        return f(theta, theta_dot, tau, u);
    }, py::arg("params"), py::arg("theta"), py::arg("theta_dot"), py::arg("tau"), py::arg("u"));
    m.def("zmp_from_wrenches", [](const py::object& left, const py::object& right, double ground_z, double min_load_N)
              -> std::optional<Eigen::Vector2d> {
        return zmpFromWrenches(wrenchFrom(left), wrenchFrom(right), ground_z, min_load_N);
    }, py::arg("left"), py::arg("right"), py::arg("ground_z"), py::arg("min_load_N"));
    m.def("preview_gains", [](double com_height_m, double gravity_mps2, double sample_s, double q_error,
                              double r_jerk, int preview_samples) {
        const CartTable c = cartTable(com_height_m, gravity_mps2, sample_s);
        const PreviewGains g = previewGains(c, q_error, r_jerk, preview_samples);
        return py::make_tuple(Eigen::MatrixXd(c.A), Eigen::VectorXd(c.B), Eigen::RowVectorXd(c.C),
                              Eigen::RowVectorXd(g.K), adoptArray(std::vector<double>(g.f)), g.relative_residual);
    }, py::arg("com_height_m"), py::arg("gravity_mps2"), py::arg("sample_s"), py::arg("q_error"), py::arg("r_jerk"),
          py::arg("preview_samples"));
    m.def("joint_names", [] {
        std::vector<std::string> out(jointNames().begin(), jointNames().end());
        return out;
    });
}
