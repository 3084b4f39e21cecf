#!/usr/bin/env python3
"""Writes tests/published.yaml: the figures of every shipped trial that README and docs/ publish,
as summary.json paths, from a fresh run of each scenario. tests/test_trials.cpp reruns each trial
full length and holds every figure to these values (relative tolerance, exact for counts and
verdicts). Rerun this only when a result is meant to move, and say why in the commit.

Usage: scripts/update-published.py BUILD_DIR          (runs BUILD_DIR/hydroleg run ... --no-render)
       scripts/update-published.py BUILD_DIR --long   (tests/published_long.yaml's studies only)
"""
import json, os, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# figures a trial's docs publish beyond the common ones, as summary.json paths
# how far the side step and the turns went, and how far from their commands they ended (walking.md)
END = ["walking.commanded_end.position_error_m", "walking.commanded_end.heading_error_deg"]
EXTRA = {"walking_sidestep": ["walking.end_feet_midpoint_m.1"] + END,
         "walking_turn": ["walking.end_heading_deg"] + END,
         "walking_turn_arc": ["walking.end_heading_deg", "walking.end_feet_midpoint_m.0",
                              "walking.end_feet_midpoint_m.1"] + END}

def at(j, path):
    for part in path.split("."):
        j = j[int(part)] if isinstance(j, list) else j[part]
    return j

def figures(j, name=""):
    out = {}
    def put(path, v):
        if isinstance(v, bool) or isinstance(v, int) or isinstance(v, float):
            out[path] = v
    put("fell", j["fell"])
    if j["fell"]:
        put("fall_time_s", j["fall_time_s"])
    put("worst_max_abs_error_rad", j["worst_max_abs_error_rad"])
    put("worst_mean_abs_error_rad", j["worst_mean_abs_error_rad"])
    if j.get("zmp_y_range_m"):
        # a robot standing still has a ZMP range at rounding noise (1e-14 m), which no build
        # reproduces to 1 %: not a figure
        for i in (0, 1):
            if abs(j["zmp_y_range_m"][i]) >= 1e-6:
                put(f"zmp_y_range_m.{i}", j["zmp_y_range_m"][i])
        put("blend_crossings.left", j["blend_crossings"]["left"])
        put("blend_crossings.right", j["blend_crossings"]["right"])
    if "walking" in j:
        for k in ["touchdowns", "bounces", "distance_m", "zmp_inside_share", "min_zmp_margin_m", "max_foot_slip_m",
                  "peak_foot_fz_N", "stance_max_abs_error_rad", "stance_worst_mean_abs_error_rad",
                  "swing_max_abs_error_rad"]:
            put("walking." + k, j["walking"][k])
    if "walking" in j and not j["fell"] and "smoothness" in j:  # targets that do not jump, valves (walking.md)
        for k in ["max_target_step_rad", "valve_second_difference_rms"]:
            put("smoothness." + k, j["smoothness"][k])
    if "estimator" in j:  # the base estimate's error against the truth (sensors.md); below 1e-7 it is rounding
        for k in ["position_rms_m", "velocity_rms_mps", "tilt_rms_rad"]:
            if abs(j["estimator"][k]) >= 1e-7:
                put("estimator." + k, j["estimator"][k])
    for i, s in enumerate(j.get("zmp_steps", [])):
        put(f"zmp_steps.{i}.mean_abs_error_last_1s_m", s["mean_abs_error_last_1s_m"])
        put(f"zmp_steps.{i}.opposite_swing_m", s["opposite_swing_m"])
    for path in EXTRA.get(name, []):
        put(path, at(j, path))
    return out

# The studies whose figures README, docs/robustness.md and docs/sensors.md publish: `hydroleg ARGS
# --out DIR` run from the source folder, and the figures taken from DIR/FILE (tests/test_studies.cpp
# reruns each). A bisection's threshold is exact for a build: 1 % holds it to well inside the
# bisection's own 2 % step, so a bisection 5 % off fails.
PUSH, SWEEP = "push_recovery.json", "sweep.json"
STUDIES = [
    ("standing_switching", PUSH, "push-recovery scenarios/robustness/standing_switching.yaml --directions 8 --at 4.0 --no-plot"),
    ("standing_fixed", PUSH, "push-recovery scenarios/robustness/standing_fixed.yaml --directions 8 --at 4.0 --no-plot"),
    ("standing_mimo", PUSH, "push-recovery scenarios/robustness/standing_mimo.yaml --directions 8 --at 4.0 --no-plot"),
    ("side_to_side_switching", PUSH, "push-recovery scenarios/side_to_side_switching.yaml --directions 4 --at 5.5 6.0 --no-plot"),
    ("side_to_side_fixed", PUSH, "push-recovery scenarios/side_to_side_fixed.yaml --directions 4 --at 5.5 6.0 --no-plot"),
    ("mimo_side_to_side_switching", PUSH, "push-recovery scenarios/mimo/side_to_side_switching.yaml --directions 4 --at 5.5 6.0 --no-plot"),
    ("walking_ground", PUSH, "push-recovery scenarios/walking_ground.yaml --directions 4 --at 5.94 --first 5 --no-plot"),
    # the adaptive walk, and it with the swing leg undoing the pelvis's tilt, at mid single support and 0.1 s either side of it
    ("walking_adaptive", PUSH, "push-recovery scenarios/walking_adaptive.yaml --directions 4 --at 5.84 5.94 6.04 --first 5 --no-plot"),
    ("walking_adaptive_tilt", PUSH, "push-recovery scenarios/walking_adaptive_tilt.yaml --directions 4 --at 5.84 5.94 6.04 --first 5 --no-plot"),
    ("sensing_map", SWEEP, "sweep scenarios/in_air_walking.yaml scenarios/side_to_side_switching.yaml "
                           "scenarios/side_to_side_fixed.yaml --set sensors.actuator_force.bandwidth_hz=100,200,500,1000,2000,5000 "
                           "--set sensors.delay_ticks=0,1,2"),
    # docs/sensors.md's realistic columns (force sensors at 200 Hz and at 1 kHz) and the README's
    # "with 1 kHz force sensors Tables III and IV are met again"
    ("realistic_force_bandwidth", SWEEP, "sweep scenarios/realistic/*.yaml --set sensors.actuator_force.bandwidth_hz=200,1000"),
    # docs/sensors.md's sub-controllers: Table I's 5 kHz local loops against none, over the force
    # sensors' bandwidth and the delay, and what they close (eq. (5)'s state feedback or its
    # torque term only, with a tick of delay on the rest)
    ("local_loop_map", SWEEP, "sweep scenarios/realistic/in_air_walking.yaml scenarios/realistic/side_to_side_switching.yaml "
                              "scenarios/realistic/side_to_side_fixed.yaml --set sensors.actuator_force.bandwidth_hz=100,200,1000 "
                              "--set controller.local_rate_hz=1000,5000 --set sensors.delay_ticks=1,2"),
    ("local_loop_variants", SWEEP, "sweep scenarios/realistic/side_to_side_switching_soft_ground.yaml "
                                   "scenarios/realistic/side_to_side_switching_lossless_soles.yaml --set controller.local_rate_hz=1000,5000"),
    ("local_feedback", SWEEP, "sweep scenarios/in_air_walking.yaml scenarios/side_to_side_switching.yaml --set sensors.delay_ticks=0,1 "
                              "--set controller.local_rate_hz=5000 --set controller.local_feedback=state,torque"),
]

# The studies too long for `make test` (minutes on 2 cores), held by `make test-long` from
# tests/published_long.yaml, which `scripts/update-published.py build --long` rewrites (and only it).
# docs/robustness.md's Monte Carlo and the README's fall rates of 200 wrong plants: 800 runs, 5 min.
LONG_STUDIES = [
    ("monte_carlo_realistic", SWEEP, "sweep scenarios/realistic/side_to_side_switching.yaml scenarios/realistic/side_to_side_fixed.yaml "
                                     "scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml "
                                     "--samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 "
                                     "--vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 "
                                     "--vary plant.actuator_c_scale=uniform:0.8:1.2"),
    # docs/robustness.md: the same plants under the walks with Table I's 5 kHz sub-controllers (400 runs, 5 min)
    ("monte_carlo_local_loops", SWEEP, "sweep scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml "
                                       "--samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 "
                                       "--vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 "
                                       "--vary plant.actuator_c_scale=uniform:0.8:1.2 --set controller.local_rate_hz=5000"),
    # docs/robustness.md: the same plants under the walks with their readings as read, a tick late
    # (controller.predict_delay_ticks 0, as before 2026-12-25; 400 runs, 3 min)
    ("monte_carlo_delay_as_read", SWEEP, "sweep scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml "
                                         "--samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 "
                                         "--vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 "
                                         "--vary plant.actuator_c_scale=uniform:0.8:1.2 --set controller.predict_delay_ticks=0"),
]

def monte_carlo_figures(mc):
    """A Monte Carlo block's published figures: each trial's falls, fall rate and its Wilson
    interval, the worst max's percentiles over the runs that stood, and the correlations beyond
    ±0.2 that docs/robustness.md names."""
    out = {}
    for i, s in enumerate(mc["scenarios"]):
        p = f"monte_carlo.scenarios.{i}."
        out[p + "falls"] = s["falls"]
        if s["falls"] > 0:
            out[p + "fall_rate"] = s["fall_rate"]
            out[p + "fall_rate_wilson95.0"] = s["fall_rate_wilson95"][0]
        out[p + "fall_rate_wilson95.1"] = s["fall_rate_wilson95"][1]
        if s["falls"] < s["samples"]:
            for q in ("p5", "p50", "p95"):
                out[p + "worst_max_abs_error_rad." + q] = s["worst_max_abs_error_rad"][q]
        for k, f in enumerate(s["falls_follow"]):
            if abs(f["correlation_with_falling"]) >= 0.2:
                out[p + f"falls_follow.{k}.correlation_with_falling"] = f["correlation_with_falling"]
    return out

def study_figures(name, file, j):
    if "monte_carlo" in j:
        return monte_carlo_figures(j["monte_carlo"])
    out = {}
    if file == PUSH:
        for i, p in enumerate(j["points"]):
            out[f"points.{i}.heading_deg"] = p["heading_deg"]
            out[f"points.{i}.at_s"] = p["at_s"]
            out[f"points.{i}.largest_survived_Ns"] = p["largest_survived_Ns"]
    if file == SWEEP:
        for i, c in enumerate(j["cells"]):
            out[f"cells.{i}.fell"] = c["fell"]
            if c["fell"]:
                out[f"cells.{i}.fall_time_s"] = c["fall_time_s"]
            else:
                out[f"cells.{i}.worst_max_abs_error_rad"] = c["worst_max_abs_error_rad"]
                out[f"cells.{i}.worst_mean_abs_error_rad"] = c["worst_mean_abs_error_rad"]
    return out

def number(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    s = f"{v:.6g}"
    return s if any(c in s for c in ".en") else s + ".0"

def run_study(exe, tmp, name, file, args, lines):
    out = os.path.join(tmp, "study_" + name)
    # through the shell, as the test runs it (a glob in the command expands there)
    subprocess.run(f"'{exe}' {args} --out '{out}'", shell=True, check=True, cwd=ROOT,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    j = json.load(open(os.path.join(out, file)))
    lines += [f"  {name}:", f"    command: {args}", f"    file: {file}", "    figures:"]
    for k, v in study_figures(name, file, j).items():
        lines.append(f"      {k}: {number(v)}")

def main_long(exe):
    lines = [
        "# The figures of the studies too long for `make test`, held by `make test-long`",
        "# (tests/test_studies.cpp's long studies): `hydroleg COMMAND --out DIR` from the source folder,",
        "# the figures read from DIR/FILE, within `tolerance`. Written by",
        "# `scripts/update-published.py build --long`; rerun it only when a result is meant to move.",
        "tolerance: 0.01",
        "studies:",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for name, file, args in LONG_STUDIES:
            run_study(exe, tmp, name, file, args, lines)
    with open(os.path.join(ROOT, "tests", "published_long.yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")

def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    exe = os.path.abspath(os.path.join(build, "hydroleg"))
    if "--long" in sys.argv[2:]:
        return main_long(exe)
    names = sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, "scenarios")) if f.endswith(".yaml"))
    for sub in ("mimo", "robustness", "robustness/adaptive", "pid", "realistic"):
        names += sorted(sub + "/" + f[:-5] for f in os.listdir(os.path.join(ROOT, "scenarios", sub)) if f.endswith(".yaml"))
    lines = [
        "# The figures behind what README and docs/ publish of the shipped trials (trials.md, walking.md), as",
        "# summary.json paths, checked by tests/test_trials.cpp: every trial run full length, each number",
        "# within `tolerance` (relative) of the value here, counts (touchdowns, bounces, blend",
        "# crossings) and verdicts (fell) exact. Written by `scripts/update-published.py build` from the",
        "# build of the commit that last changed them; rerun it only when a result is meant to move.",
        "# `studies` are the commands whose figures docs/robustness.md publishes (tests/test_studies.cpp):",
        "# `hydroleg COMMAND --out DIR` from the source folder, the figures read from DIR/FILE.",
        "tolerance: 0.01",
        "trials:",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            out = os.path.join(tmp, n.replace("/", "_"))
            subprocess.run([exe, "run", os.path.join(ROOT, "scenarios", n + ".yaml"), "--no-render", "--quiet",
                            "--out", out], check=True, stdout=subprocess.DEVNULL)
            j = json.load(open(os.path.join(out, "summary.json")))
            lines.append(f"  {n}:")
            for k, v in figures(j, n).items():
                lines.append(f"    {k}: {number(v)}")
        lines.append("studies:")
        for name, file, args in STUDIES:
            run_study(exe, tmp, name, file, args, lines)
    with open(os.path.join(ROOT, "tests", "published.yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")

if __name__ == "__main__":
    main()
