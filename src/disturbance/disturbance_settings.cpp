#include "hydroleg/disturbance/disturbance_settings.h"

#include "hydroleg/util/registry.h"

#include <algorithm>
#include <stdexcept>

namespace hydroleg {

namespace {

Eigen::Vector3d readVector3(const YamlField& f) {
    const std::vector<double> v = f.asDoubles(3);
    return {v[0], v[1], v[2]};
}

/// The index of the actuated joint a field names.
int readJoint(const YamlField& joint, const JointNames& names) {
    const std::string name = joint.asString();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) joint.fail("not an actuated joint (e.g. l_knee_pitch)");
    return static_cast<int>(it - names.begin());
}

Push readPush(YamlMap& m, const YamlField& item) {
    Push p;
    if (auto f = m.optional("body")) p.body = f->asString();
    if (auto f = m.optional("point_m")) p.point = readVector3(*f);
    const YamlField force = m.required("force_N");
    p.force_N = readVector3(force);
    if (p.force_N.norm() > 1e5) force.fail("a push above 1e5 N is not a push");
    p.start_s = m.required("start_s").asDouble(0, 3600);
    p.duration_s = m.required("duration_s").asDouble(1e-4, 3600);
    if (auto f = m.optional("period_s")) p.period_s = f->asDouble(1e-4, 3600);
    if (auto f = m.optional("count")) p.count = static_cast<int>(f->asInt(0, 1000000));
    else if (p.period_s > 0) p.count = 0;
    try {
        validate(p);
    } catch (const std::invalid_argument& e) {
        item.fail(e.what());
    }
    return p;
}

ValveFault readValveFault(YamlMap& m, const JointNames& names) {
    ValveFault v;
    v.joint = readJoint(m.required("joint"), names);
    const YamlField mode = m.required("mode");
    v.mode = mode.asChoice({"stuck", "offset"}) == "stuck" ? ValveFaultMode::Stuck : ValveFaultMode::Offset;
    v.start_s = m.required("start_s").asDouble(0, 3600);
    if (auto f = m.optional("duration_s")) v.duration_s = f->asDouble(1e-4, 3600);
    if (v.mode == ValveFaultMode::Stuck) {
        if (auto f = m.optional("command")) v.command = f->asDouble(-1e6, 1e6);
    } else {
        v.offset = m.required("offset").asDouble(-1e6, 1e6);
    }
    return v;
}

SensorFault readSensorFault(YamlMap& m, bool on_ground, const JointNames& names, const YamlField& item) {
    SensorFault f;
    const std::vector<std::string> channels = sensorChannelNames(), modes = sensorFaultModeNames();
    const YamlField reading = m.required("reading");
    const std::string c = reading.asChoice(channels);
    f.channel = static_cast<SensorChannel>(std::find(channels.begin(), channels.end(), c) - channels.begin());
    if (isJointReading(f.channel)) {
        f.index = readJoint(m.required("joint"), names);
    } else {
        if (!on_ground) reading.fail(c + " is read on the ground only: it needs support: ground");
        if (isSoleReading(f.channel))
            f.index = m.required("foot").asChoice({"left", "right"}) == "left" ? 0 : 1;
        const std::string axis = m.required("axis").asChoice({"x", "y", "z"});
        f.axis = axis[0] - 'x';
    }
    const std::string mode = m.required("mode").asChoice(modes);
    f.mode = static_cast<SensorFaultMode>(std::find(modes.begin(), modes.end(), mode) - modes.begin());
    f.start_s = m.required("start_s").asDouble(0, 3600);
    if (auto d = m.optional("duration_s")) f.duration_s = d->asDouble(1e-4, 3600);
    if (f.mode == SensorFaultMode::Spike) f.value = m.required("value").asDouble(-1e6, 1e6);
    else if (f.mode == SensorFaultMode::Dropout) {
        if (auto v = m.optional("value")) f.value = v->asDouble(-1e6, 1e6);
    }
    try {
        validate(f);
    } catch (const std::invalid_argument& e) {
        item.fail(e.what());
    }
    return f;
}

void appendPush(YamlMap& m, const YamlField& item, const DisturbanceReadContext&, Disturbances& d) {
    d.pushes.push_back(readPush(m, item));
}

void appendValveFault(YamlMap& m, const YamlField&, const DisturbanceReadContext& c, Disturbances& d) {
    d.valve_faults.push_back(readValveFault(m, c.joint_names));
}

void appendSensorFault(YamlMap& m, const YamlField& item, const DisturbanceReadContext& c, Disturbances& d) {
    d.sensor_faults.push_back(readSensorFault(m, c.on_ground, c.joint_names, item));
}

}  // namespace

bool Disturbances::empty() const { return pushes.empty() && valve_faults.empty() && sensor_faults.empty(); }

const std::vector<DisturbanceEntry>& disturbanceEntries() {
    static const std::vector<DisturbanceEntry> entries = {
        {"push", appendPush},
        {"valve_fault", appendValveFault},
        {"sensor_fault", appendSensorFault},
    };
    return entries;
}

std::vector<std::string> disturbanceNames() { return entryNames(disturbanceEntries()); }

Disturbances readDisturbanceSettings(const YamlField& list, bool on_ground, const JointNames& joint_names) {
    const std::vector<std::string> names = disturbanceNames();
    if (!list.isSequence()) {
        std::string choices;
        for (const std::string& n : names) choices += (choices.empty() ? "" : ", ") + n;
        list.fail("must be a list of disturbances, each with a type (" + choices + ")");
    }
    const DisturbanceReadContext context{on_ground, joint_names};
    Disturbances out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const YamlField item = list.at(i);
        YamlMap m(item);
        const std::string type = m.required("type").asChoice(names);
        findEntry(disturbanceEntries(), type)->read(m, item, context, out);  // asChoice took only its names
        m.finish();
    }
    return out;
}

}  // namespace hydroleg
