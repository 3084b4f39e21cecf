#include "hydroleg/control/controller_settings.h"

#include "hydroleg/control/controller_registry.h"
#include "hydroleg/model/gain_table.h"

#include <cmath>

namespace hydroleg {

ControllerConfig readControllerSettings(YamlMap& top, bool on_ground, bool ground_walking) {
    ControllerConfig cfg;
    YamlMap c(top.required("controller"));
    if (auto t = c.optional("type")) cfg.type = t->asChoice(controllerNames());
    cfg.rate_hz = c.required("rate_hz").asDouble(10, 100000);
    if (auto f = c.optional("local_rate_hz")) {
        const double r = f->asDouble(cfg.rate_hz, 1e6);
        const double ratio = r / cfg.rate_hz;
        if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
            f->fail("must be a whole multiple of controller.rate_hz (the sub-controllers tick with the main computer)");
        if (r > cfg.rate_hz && cfg.type != "eq5")
            f->fail("the sub-controllers close eq. (5)'s feedback: it needs controller.type eq5");
        cfg.local_rate_hz = r;
    }
    if (auto f = c.optional("local_feedback")) {
        if (!(cfg.local_rate_hz > cfg.rate_hz))
            f->fail("a key of the sub-controllers: it needs controller.local_rate_hz above rate_hz");
        cfg.local_feedback = f->asChoice({"state", "torque"}) == "torque" ? LocalFeedback::Torque : LocalFeedback::State;
    }
    if (auto f = c.optional("predict_delay_ticks")) cfg.predict_delay_ticks = static_cast<int>(f->asInt(0, 100));
    const YamlField sw = c.required("gain_switching");
    cfg.schedule.switching = sw.asBool();
    if (cfg.schedule.switching && !on_ground)
        sw.fail("gain switching needs the ZMP of a robot on the ground (support: ground)");
    cfg.schedule.fixed_mode =
        parseGainMode(c.required("fixed_mode").asChoice({"low", "middle", "high"}));
    if (auto k = c.optional("knee_gains"))
        cfg.paper_knee_gains = k->asChoice({"model", "paper_table_ii"}) == "paper_table_ii";
    if (auto f = c.optional("scheduler_filter_s")) cfg.schedule.filter_s = f->asDouble(0, 10);
    if (auto f = c.optional("mimo_designs")) {
        if (cfg.type != "mimo_lqr") f->fail("mimo_designs is a key of controller.type: mimo_lqr");
        const std::string k = f->asChoice({"swing", "anchored", "standing"});
        cfg.mimo_designs = k == "anchored"   ? MimoDesignKind::Anchored
                                    : k == "standing" ? MimoDesignKind::Standing
                                                      : MimoDesignKind::Swing;
    }
    if (auto f = c.optional("feedforward")) {
        cfg.feedforward = f->asBool();
        if (cfg.feedforward && !ground_walking)
            f->fail("the feed-forward needs a planned motion's rates and support: it needs motion.type ground_walking");
    }
    c.finish();
    return cfg;
}

}  // namespace hydroleg
