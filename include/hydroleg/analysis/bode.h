// The paper's Fig. 2 experiment in simulation (`hydroleg bode`): pelvis fixed in the air, every
// other joint holding the standard posture under eq. (5) with its low gains, and a sine valve
// command on one joint; the torque's response at each frequency, as magnitude (dB, N·m per D/A
// unit) and phase, next to the paper's linear model of that joint (eq. 1) and our robot's own
// linear model (its computed inertia and gravity stiffness in eq. 2's form).
//
// Measurement: the valve is updated at `rate_hz` with the sine's value at the middle of each
// hold interval, so the held staircase's fundamental is in phase with the sine and smaller by
// the known factor sinc(πf/rate), which is divided out. Each run starts on the own linear
// model's steady-state orbit (so the slow leak pole's transient is small), settles, and then
// the torque's component at f is fitted by least squares (frequency_response.h).
#pragma once

#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"

#include <nlohmann/json.hpp>

#include <complex>
#include <string>
#include <vector>

namespace hydroleg {

struct BodeOptions {
    std::string joint = "l_hip_pitch";
    std::vector<double> frequencies_hz;  ///< empty: 24 from 0.2 to 60 Hz, log-spaced
    double amplitude = 40;               ///< valve sine amplitude [D/A units]
    double rate_hz = 1000;               ///< valve update rate (the paper's main control rate)
    int threads = 2;
};

struct BodeResult {
    std::string joint, paper_model;
    std::vector<double> frequency_hz;
    std::vector<std::complex<double>> measured;  ///< τ/u from the simulation [N·m per D/A unit]
    std::vector<std::complex<double>> paper;     ///< the paper's eq. (1)-type model of the joint
    std::vector<std::complex<double>> own;       ///< our robot's own linear joint model
    std::vector<double> excursion_rad;           ///< largest |θ − θ₀| while measuring
    std::vector<double> fine_hz;                 ///< a fine grid for drawing the models
    std::vector<std::complex<double>> fine_paper, fine_own;
};

BodeResult runBode(const ModelFile& model, const BodeOptions& options);

/// {"joint", "frequency_hz", "magnitude_db", "phase_deg", "model": {...paper}, "own_model": {...}}
nlohmann::json bodeJson(const BodeResult& result);

/// Writes bode.json and, with gnuplot, fig_bode.png (the Fig. 2 analog) into `dir`.
std::vector<std::string> writeBodeOutputs(const BodeResult& result, const std::string& dir);

}  // namespace hydroleg
