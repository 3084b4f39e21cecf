// libFuzzer entry point for one of hydroleg's input loaders; HYDROLEG_FUZZ_INPUT picks which
// (fuzz/CMakeLists.txt builds fuzz_scenario, fuzz_model and fuzz_urdf from this file). An
// exception other than InputError aborts, so libFuzzer records the input as a crash.
#include "loader_probe.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>

namespace {
std::unique_ptr<hydroleg::fuzz::Sandbox> sandbox;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    sandbox = std::make_unique<hydroleg::fuzz::Sandbox>(HYDROLEG_SOURCE_DIR);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using hydroleg::fuzz::Input;
    try {
        sandbox->probe(Input::HYDROLEG_FUZZ_INPUT, data, size);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_%s: escaped the loader: %s\n", inputName(Input::HYDROLEG_FUZZ_INPUT), e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "fuzz_%s: a non-std exception escaped the loader\n", inputName(Input::HYDROLEG_FUZZ_INPUT));
        std::abort();
    }
    return 0;
}
