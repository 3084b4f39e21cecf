#include "hydroleg/contact/terrain_settings.h"

#include <string>
#include <vector>

namespace hydroleg {

Terrain readTerrainSettings(const YamlField& list) {
    Terrain t;
    if (!list.isSequence()) list.fail("must be a list of features, each with a type (step, slope, soft_patch)");
    constexpr double deg = 3.14159265358979323846 / 180;
    for (std::size_t i = 0; i < list.size(); ++i) {
        YamlMap m(list.at(i));
        const std::string type = m.required("type").asChoice({"step", "slope", "soft_patch"});
        if (type == "step") {
            FloorStep st;
            st.x_m = m.required("x_m").asDouble(-100, 100);
            st.height_m = m.required("height_m").asDouble(-0.2, 0.2);
            t.steps.push_back(st);
        } else if (type == "slope") {
            FloorSlope sl;
            if (auto f = m.optional("grade_x_deg")) sl.grade_x_rad = f->asDouble(-20, 20) * deg;
            if (auto f = m.optional("grade_y_deg")) sl.grade_y_rad = f->asDouble(-20, 20) * deg;
            if (auto f = m.optional("start_x_m")) sl.start_x_m = f->asDouble(-100, 100);
            t.slopes.push_back(sl);
        } else {
            SoftPatch sp;
            const YamlField x = m.required("x_m"), y = m.required("y_m");
            const std::vector<double> xs = x.asDoubles(2), ys = y.asDoubles(2);
            if (!(xs[1] > xs[0])) x.fail("must be [min, max] with max > min");
            if (!(ys[1] > ys[0])) y.fail("must be [min, max] with max > min");
            sp.x_min_m = xs[0], sp.x_max_m = xs[1], sp.y_min_m = ys[0], sp.y_max_m = ys[1];
            sp.stiffness_scale = m.required("stiffness_scale").asDouble(1e-3, 10);
            t.patches.push_back(sp);
        }
        m.finish();
    }
    return t;
}

}  // namespace hydroleg
