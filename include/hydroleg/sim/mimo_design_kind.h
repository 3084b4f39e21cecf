// How mimo_lqr's double-support and stance modes are designed (controller.mimo_designs; the
// designs themselves in design/mimo_design.h): as the swing leg, on a leg anchored on a rigid sole,
// or on the whole plant standing on its pads.
#pragma once

namespace hydroleg {

enum class MimoDesignKind { Swing, Anchored, Standing };
const char* mimoDesignKindName(MimoDesignKind kind);

}  // namespace hydroleg
