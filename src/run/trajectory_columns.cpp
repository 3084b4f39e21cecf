#include "hydroleg/run/trajectory_columns.h"

#include "hydroleg/model/robot_model.h"

namespace hydroleg {

std::vector<std::string> trajectoryHeader(bool annotated, bool ground, bool feedforward) {
    std::vector<std::string> h = {"time"};
    for (const auto& j : jointNames())
        for (const char* suffix : {"_des", "_pos", "_vel", "_tau", "_u"}) h.push_back(j + suffix);
    for (const char* c : {"l_blend", "r_blend", "zmp_x", "zmp_y", "l_foot_fz", "r_foot_fz",
                          "pelvis_x", "pelvis_y", "pelvis_z", "l_foot_roll", "r_foot_roll"})
        h.push_back(c);
    if (annotated)
        for (const char* c : {"pelvis_cmd_y", "zmp_y_ref", "est_lean_rad", "est_lean_rate_radps"})
            h.push_back(c);
    if (ground)
        for (const char* c : {"l_contact", "r_contact", "l_foot_x", "l_foot_y", "r_foot_x", "r_foot_y", "com_x",
                              "com_y", "zmp_world_x", "zmp_world_y", "zmp_ref_x", "zmp_ref_y"})
            h.push_back(c);
    if (feedforward)
        for (const auto& j : jointNames()) h.push_back(j + "_tau_ff");
    return h;
}

}  // namespace hydroleg
