// Scratch folders and file reading for the tests that write whole runs.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hydroleg::test {

/// The source tree (models/, scenarios/, docs/), as the build names it.
inline const std::string kSource = HYDROLEG_SOURCE_DIR;
inline const std::filesystem::path kRoot = HYDROLEG_SOURCE_DIR;

/// An empty folder of its own under the system's temp directory: hydroleg_<name>_<pid>.
inline std::filesystem::path scratchDir(const std::string& name) {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("hydroleg_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

/// The exit status of `bash -c 'cmd'` (-1 if it did not exit).
inline int shell(const std::string& cmd) {
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The whole file as a string.
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Writes `text` to `p` (a test's input file).
inline void writeText(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p);
    out << text;
}

/// argv run with a file-size limit of `kib` KiB and SIGXFSZ ignored (bash's ulimit -f counts KiB;
/// an ignored signal stays ignored through exec): writes past it fail with EFBIG.
inline std::vector<std::string> withFileSizeLimit(int kib, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {"bash", "-c", "trap '' XFSZ; ulimit -f " + std::to_string(kib) + "; exec \"$0\" \"$@\""});
    return argv;
}

/// argv run as a user that the folder's mode binds: as root (who passes any mode) dropped to
/// nobody with setpriv.
inline std::vector<std::string> unprivileged(std::vector<std::string> argv) {
    if (::geteuid() == 0) argv.insert(argv.begin(), {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"});
    return argv;
}

}  // namespace hydroleg::test
