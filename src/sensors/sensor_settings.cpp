#include "hydroleg/sensors/sensor_settings.h"

#include <filesystem>
#include <initializer_list>

namespace hydroleg {

namespace fs = std::filesystem;

namespace {

/// The figures of a sensors block (a preset in sensor_presets.yaml, or a scenario's block on top
/// of one), each key optional: what it names is set, the rest stays as it was.
void readSensorFigures(YamlMap& m, SensorConfig& c, bool& any) {
    struct Figure {
        const char* key;
        double lo, hi;
        double* out;
    };
    // one sub-block of figures, each optional
    const auto block = [&](const char* name, std::initializer_list<Figure> figures) {
        auto f = m.optional(name);
        if (!f) return;
        YamlMap b(*f);
        for (const Figure& g : figures)
            if (auto v = b.optional(g.key)) *g.out = v->asDouble(g.lo, g.hi), any = true;
        b.finish();
    };
    if (auto f = m.optional("seed")) c.seed = static_cast<std::uint64_t>(f->asInt(0, 1L << 62));
    block("potentiometer", {{"noise_sd_rad", 0, 1, &c.potentiometer.noise_sd},
                            {"bias_rad", -1, 1, &c.potentiometer.bias},
                            {"resolution_rad", 0, 0.1, &c.potentiometer.resolution}});
    block("joint_rate", {{"filter_hz", 0, 1e5, &c.rate_filter_hz}});
    block("actuator_force", {{"noise_sd_Nm", 0, 1e4, &c.actuator_force.noise_sd},
                             {"bias_Nm", -1e4, 1e4, &c.actuator_force.bias},
                             {"bandwidth_hz", 0, 1e5, &c.actuator_force.bandwidth_hz}});
    block("sole", {{"force_noise_sd_N", 0, 1e4, &c.sole.force.noise_sd},
                   {"force_bias_N", -1e4, 1e4, &c.sole.force.bias},
                   {"torque_noise_sd_Nm", 0, 1e3, &c.sole.torque.noise_sd},
                   {"torque_bias_Nm", -1e3, 1e3, &c.sole.torque.bias},
                   {"bandwidth_hz", 0, 1e5, &c.sole.force.bandwidth_hz}});
    c.sole.torque.bandwidth_hz = c.sole.force.bandwidth_hz;  // one conditioning filter for all six
    block("imu", {{"gyro_noise_sd_radps", 0, 10, &c.imu.gyro_noise_sd_radps},
                  {"gyro_bias_radps", -1, 1, &c.imu.gyro_bias_radps},
                  {"gyro_bias_walk_radps_per_rts", 0, 1, &c.imu.gyro_bias_walk_radps_per_rts},
                  {"accel_noise_sd_mps2", 0, 100, &c.imu.accel_noise_sd_mps2}});
    if (auto f = m.optional("delay_ticks")) c.delay_ticks = static_cast<int>(f->asInt(0, 1000)), any = true;
}

}  // namespace

SensorConfig readSensorSettings(YamlMap& top, const std::string& model_file) {
    SensorConfig c;
    auto block = top.optional("sensors");
    if (!block) return c;
    YamlMap m(*block);
    std::string preset = "ideal";
    if (auto p = m.optional("preset")) preset = p->asChoice({"ideal", "realistic"});
    bool any = false;
    if (preset != "ideal") {
        const std::string file = (fs::path(model_file).parent_path() / "sensor_presets.yaml").string();
        YamlMap presets(YamlField(loadYamlFile(file), file, ""));
        YamlMap named(presets.required(preset));
        readSensorFigures(named, c, any);
        named.finish();
        any = true;
    }
    readSensorFigures(m, c, any);
    m.finish();
    c.ideal = !any;
    return c;
}

}  // namespace hydroleg
