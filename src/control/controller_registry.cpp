#include "hydroleg/control/controller_registry.h"

#include "hydroleg/control/eq5_controller.h"
#include "hydroleg/control/mimo_lqr_controller.h"
#include "hydroleg/control/pid_controller.h"

#include "hydroleg/util/registry.h"

#include <stdexcept>

namespace hydroleg {

const std::vector<ControllerEntry>& controllerEntries() {
    static const std::vector<ControllerEntry> entries = {
        eq5ControllerEntry(),
        mimoLqrControllerEntry(),
        pidControllerEntry(),
    };
    return entries;
}

std::vector<std::string> controllerNames() { return entryNames(controllerEntries()); }

std::unique_ptr<Controller> makeController(const ControlPlan& plan) {
    if (!plan.nominal) throw std::invalid_argument("makeController: the plan has no nominal model");
    if (const ControllerEntry* e = findEntry(controllerEntries(), plan.type)) return e->make(plan);
    throw std::invalid_argument("controller.type: unknown controller '" + plan.type + "'");
}

}  // namespace hydroleg
