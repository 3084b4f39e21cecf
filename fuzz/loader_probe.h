// What the fuzzers and their regression test feed to hydroleg's input loaders: one scenario
// YAML, model YAML or URDF as bytes, loaded as `hydroleg run` loads it. The contract under test:
// a loader either accepts the input or throws InputError (exit 2 with file, line and key);
// anything else that escapes — another exception type, a crash, a sanitizer report — is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace hydroleg::fuzz {

enum class Input { Scenario, Model, Urdf };

/// "scenario", "model", "urdf".
const char* inputName(Input which);

/// A scratch copy of the shipped models/ (under the system's temp folder, removed on
/// destruction) that each input is written into, so relative paths resolve as in the repository:
/// a scenario as scenarios/input.yaml, a model as models/input.yaml beside the shipped URDF, a
/// URDF as models/input.urdf named by a copy of the shipped model file.
class Sandbox {
public:
    explicit Sandbox(const std::filesystem::path& source_dir);
    ~Sandbox();
    Sandbox(const Sandbox&) = delete;
    Sandbox& operator=(const Sandbox&) = delete;

    /// Loads the bytes as `which`. Returns true if accepted, false on InputError; any other
    /// exception propagates.
    bool probe(Input which, const std::uint8_t* data, std::size_t size);

private:
    std::filesystem::path root_;
};

}  // namespace hydroleg::fuzz
