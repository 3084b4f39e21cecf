// How mimo_lqr's double-support and stance modes are designed (controller.mimo_designs; the
// designs themselves in design/mimo_design.h): as the swing leg, on a leg anchored on a rigid sole,
// or on the whole plant standing on its pads.
#pragma once

namespace hydroleg {

enum class MimoDesignKind { Swing, Anchored, Standing };
inline const char* mimoDesignKindName(MimoDesignKind kind) {
    switch (kind) {
        case MimoDesignKind::Swing: return "swing";
        case MimoDesignKind::Anchored: return "anchored";
        case MimoDesignKind::Standing: return "standing";
    }
    return "?";
}

}  // namespace hydroleg
