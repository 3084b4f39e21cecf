// The source layout: every header and source sits in a subsystem folder, and a folder includes
// only from itself and the folders before it in kLayers (README "Layout"), so nothing points back
// up; tests mirror the folders.
#include "test_files.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Lowest first. cli/ (src only) sits above them all.
const std::vector<std::string> kLayers = {"util",  "io",  "actuation", "sensors", "contact", "disturbance", "model",
                                          "control", "motion", "estimation", "stack", "sim", "design", "render", "run",
                                          "analysis", "plot", "view", "cli"};

int rank(const std::string& folder) {
    const auto it = std::find(kLayers.begin(), kLayers.end(), folder);
    return it == kLayers.end() ? -1 : int(it - kLayers.begin());
}

using hydroleg::test::kRoot;

/// Each source file under `base` with the subsystem folder it sits in ("" at the top).
std::vector<std::pair<fs::path, std::string>> filesUnder(const fs::path& base) {
    std::vector<std::pair<fs::path, std::string>> out;
    for (const auto& e : fs::recursive_directory_iterator(base)) {
        const auto ext = e.path().extension();
        if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
        const fs::path rel = fs::relative(e.path(), base);
        out.emplace_back(e.path(), std::distance(rel.begin(), rel.end()) > 1 ? rel.begin()->string() : "");
    }
    return out;
}

}  // namespace

TEST_CASE("every source sits in a subsystem folder and includes only from the layers below it") {
    const std::regex include_re(R"re(#include "hydroleg/([a-z_]+)/[a-z_]+\.h")re");
    const std::regex flat_re(R"re(#include "hydroleg/[a-z_]+\.h")re");
    int files = 0, includes = 0;
    for (const fs::path& base : {kRoot / "include" / "hydroleg", kRoot / "src"}) {
        for (const auto& [path, folder] : filesUnder(base)) {
            INFO(path.string());
            REQUIRE(rank(folder) >= 0);  // a known subsystem, not the top level
            ++files;
            const std::string text = hydroleg::test::slurp(path);
            for (std::sregex_iterator m(text.begin(), text.end(), include_re), end; m != end; ++m) {
                const std::string to = (*m)[1];
                INFO("includes " << (*m)[0]);
                CHECK(rank(to) >= 0);
                CHECK(rank(to) <= rank(folder));
                ++includes;
            }
            // a flat include (hydroleg/name.h) would bypass the check
            CHECK_FALSE(std::regex_search(text, flat_re));
        }
    }
    CHECK(files > 70);
    CHECK(includes > 100);
}

TEST_CASE("tests mirror the source folders") {
    for (const auto& [path, folder] : filesUnder(kRoot / "tests")) {
        if (folder.empty()) continue;  // test_main, the layout and docs checks, shared helpers
        INFO(path.string());
        CHECK(fs::is_directory(kRoot / "src" / folder));
        CHECK(path.filename().string().rfind("test_", 0) == 0);
    }
}

TEST_CASE("the control stack and every layer below it know nothing of Simbody") {
    // The hydroleg_control target is compiled without Simbody's headers, which catches an include;
    // this also catches a name spelt out in a header that the target happens not to compile.
    const std::regex simbody_re(R"re(#include\s*[<"](Simbody|SimTK|simbody)|SimTK::)re");
    const int sim = rank("sim");
    int checked = 0;
    for (const fs::path& base : {kRoot / "include" / "hydroleg", kRoot / "src"}) {
        for (const auto& [path, folder] : filesUnder(base)) {
            if (rank(folder) < 0 || rank(folder) >= sim) continue;
            INFO(path.string());
            CHECK_FALSE(std::regex_search(hydroleg::test::slurp(path), simbody_re));
            ++checked;
        }
    }
    CHECK(checked > 80);
    // and the layers that must stay free of it are all below sim/
    for (const char* f : {"sensors", "control", "motion", "estimation", "stack"}) CHECK(rank(f) < sim);
}

TEST_CASE("no function in sim/ or in the run's builder is longer than a screen (60 lines)") {
    // A top-level block that is not a namespace, class, struct or enum is a function; its length
    // runs from the line that opens its body to the line that closes it. Braces in strings or
    // character literals would fool the count: these files have none that matter.
    std::vector<fs::path> files = {kRoot / "src" / "run" / "simulation.cpp"};
    for (const auto& [path, folder] : filesUnder(kRoot / "src"))
        if (folder == "sim" && path.extension() == ".cpp") files.push_back(path);
    const std::regex type_re(R"(^\s*(template\s*<.*>\s*)?(class|struct|enum|union)\b)");
    const std::regex namespace_re(R"(^\s*namespace\b.*\{\s*$)"), namespace_end_re(R"(^\}\s*//\s*namespace)");
    int functions = 0;
    for (const fs::path& path : files) {
        INFO(path.string());
        std::istringstream in(hydroleg::test::slurp(path));
        std::string line, statement;
        int depth = 0, start = 0, n = 0;
        bool counting = false;
        while (std::getline(in, line)) {
            ++n;
            if (depth == 0 && (std::regex_search(line, namespace_re) || std::regex_search(line, namespace_end_re))) continue;
            const std::string code = line.substr(0, line.find("//"));
            if (depth == 0) statement += code + " ";
            for (const char ch : code) {
                if (ch == '{' && depth++ == 0) {
                    counting = !std::regex_search(statement, type_re);
                    start = n;
                }
                if (ch == '}' && --depth == 0) {
                    if (counting) {
                        INFO("the function whose body opens at line " << start);
                        CHECK(n - start + 1 <= 60);
                        ++functions;
                    }
                    statement.clear();
                }
            }
            if (depth == 0 && code.find(';') != std::string::npos) statement.clear();
        }
        CHECK(depth == 0);
    }
    CHECK(functions > 60);
}

TEST_CASE("the setup scripts name no package host: Simbody's source comes through apt-get source") {
    // wherever apt works the build works (issue 36): no URL in what installs and builds
    const std::regex host_re(R"re(https?://|ftp://|\bcurl\b|\bwget\b)re");
    for (const std::string script : {"scripts/build-simbody.sh", "scripts/install-deps.sh", "scripts/test-pip.sh",
                                     "setup.py", "Makefile", ".ci/run"}) {
        CAPTURE(script);
        std::istringstream in(hydroleg::test::slurp(std::filesystem::path(HYDROLEG_SOURCE_DIR) / script));
        std::string line;
        int n = 0, found = 0;
        while (std::getline(in, line)) {
            ++n;
            const bool comment = line.find_first_not_of(" \t") != std::string::npos && line[line.find_first_not_of(" \t")] == '#';
            if (!comment && std::regex_search(line, host_re)) {
                INFO(script << ":" << n << ": " << line);
                ++found;
                CHECK(false);
            }
        }
        CHECK(n > 5);  // the file was read
        CHECK(found == 0);
    }
    CHECK(hydroleg::test::slurp(std::filesystem::path(HYDROLEG_SOURCE_DIR) / "scripts/build-simbody.sh")
              .find("apt-get \"${opts[@]}\" -qq source --download-only") != std::string::npos);
}

TEST_CASE("no test case's name holds a semicolon: CTest would cut the name there and run no case") {
    // doctest_discover_tests hands each name to CTest as a list element; a ';' splits it, the
    // first piece matches no test case, and doctest then passes having run nothing (38 cases
    // were silently skipped so until 2026-12-24).
    // a name may be string literals side by side, over lines
    const std::regex test_case_re(R"re(TEST_CASE\(((\s*"(?:[^"\\]|\\.)*")+)\s*\))re");
    int names = 0;
    for (const auto& [path, folder] : filesUnder(kRoot / "tests")) {
        const std::string text = hydroleg::test::slurp(path);
        for (std::sregex_iterator m(text.begin(), text.end(), test_case_re), end; m != end; ++m) {
            INFO(path.string() << ": " << (*m)[1]);
            CHECK(std::string((*m)[1]).find(';') == std::string::npos);
            ++names;
        }
    }
    CHECK(names > 390);  // every case but those made at run time (test_trials.cpp, test_studies.cpp)
}
