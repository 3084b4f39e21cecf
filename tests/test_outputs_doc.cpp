// docs/outputs.md's list of trajectory.csv's columns against real runs' headers, so the two
// cannot drift: the table's rows, expanded (`<joint>_…` over the 14 joints in turn, `a` … `b` as
// the header's run from a to b), are exactly the union of a walk's header (feed-forward on) and a
// ZMP-control run's (the annotated columns), in order. And every key of a walk's summary.json,
// and of its blocks, is named in the page's summary.json paragraph.
#include "hydroleg/model/robot_model.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hydroleg;

namespace {

using hydroleg::test::kSource;

std::vector<std::string> splitHeader(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string c; std::getline(in, c, ',');) out.push_back(c);
    return out;
}

/// A run of `scenario` for `duration` s into a scratch folder: its folder.
fs::path run(const std::string& name, const std::string& scenario, double duration) {
    const fs::path out = test::scratchDir(name);
    const std::string cmd = "'" + std::string(HYDROLEG_BINARY) + "' run '" + kSource + "/scenarios/" + scenario +
                            "' --no-render --quiet --duration " + std::to_string(duration) + " --out '" + out.string() +
                            "' > /dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    return out;
}

std::vector<std::string> headerOf(const fs::path& csv) {
    const std::string text = test::slurp(csv);
    return splitHeader(text.substr(0, text.find('\n')));
}

/// The two headers merged, each one's order kept (a column in both appears once).
std::vector<std::string> merged(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    std::vector<std::string> out;
    std::size_t i = 0, j = 0;
    const auto in = [](const std::vector<std::string>& v, const std::string& x) {
        return std::find(v.begin(), v.end(), x) != v.end();
    };
    while (i < a.size() || j < b.size()) {
        if (i < a.size() && j < b.size() && a[i] == b[j]) out.push_back(a[i]), ++i, ++j;
        else if (i < a.size() && !in(b, a[i])) out.push_back(a[i++]);
        else if (j < b.size() && !in(a, b[j])) out.push_back(b[j++]);
        else FAIL("the headers order their common columns differently at " << (i < a.size() ? a[i] : b[j]));
    }
    return out;
}

/// The columns docs/outputs.md's table lists, expanded against `header` for its ranges.
std::vector<std::string> documentedColumns(const std::string& page, const std::vector<std::string>& header) {
    const std::size_t from = page.find("| column | meaning |");
    REQUIRE(from != std::string::npos);
    const std::size_t to = page.find("\n\n", from);
    std::istringstream rows(page.substr(from, to - from));
    std::vector<std::string> out;
    std::string row;
    std::getline(rows, row), std::getline(rows, row);  // the head and its rule
    const std::regex token(R"(`([^`]+)`( … `([^`]+)`)?)");
    while (std::getline(rows, row)) {
        const std::string cell = row.substr(2, row.find(" |", 2) - 2);
        std::vector<std::pair<std::string, std::string>> items;  // (first, last of a range or "")
        for (std::sregex_iterator m(cell.begin(), cell.end(), token), end; m != end; ++m)
            items.emplace_back((*m)[1], (*m)[3]);
        const bool per_joint = items.front().first.rfind("<joint>", 0) == 0;
        if (per_joint) {
            for (const std::string& j : jointNames())
                for (const auto& [name, last] : items) out.push_back(j + name.substr(7));
            continue;
        }
        for (const auto& [name, last] : items) {
            if (last.empty()) {
                out.push_back(name);
                continue;
            }
            const auto a = std::find(header.begin(), header.end(), name), b = std::find(header.begin(), header.end(), last);
            INFO(name << " … " << last);
            REQUIRE(a != header.end());
            REQUIRE(b != header.end());
            REQUIRE(a < b);
            out.insert(out.end(), a, b + 1);
        }
    }
    return out;
}

}  // namespace

TEST_CASE("docs/outputs.md's trajectory.csv columns are a walk's and a ZMP-control run's, in order, both ways") {
    const fs::path walk = run("doc_walk", "walking_ground.yaml", 1.6), zmp = run("doc_zmp", "zmp_control.yaml", 1.6);
    const std::vector<std::string> header = merged(headerOf(walk / "trajectory.csv"), headerOf(zmp / "trajectory.csv"));
    const std::string page = test::slurp(fs::path(kSource) / "docs" / "outputs.md");
    const std::vector<std::string> documented = documentedColumns(page, header);
    // the first place they part, for the message
    std::size_t k = 0;
    while (k < documented.size() && k < header.size() && documented[k] == header[k]) ++k;
    INFO("docs/outputs.md and the header part at column " << k << ": docs "
         << (k < documented.size() ? documented[k] : "(end)") << ", header " << (k < header.size() ? header[k] : "(end)"));
    CHECK(documented == header);
    CHECK(header.size() == 146);  // 14 × 5, 14 feed-forward, 4 annotated and 58 more: both headers were read

    // every summary.json key of the walk, and of its blocks, is named on the page
    const nlohmann::json j = nlohmann::json::parse(test::slurp(walk / "summary.json"));
    const std::size_t s0 = page.find("`summary.json` — "), s1 = page.find("\n\n", s0);
    REQUIRE(s0 != std::string::npos);
    const std::string paragraph = page.substr(s0, s1 - s0);
    const auto named = [&](const std::string& key) {
        return std::regex_search(paragraph, std::regex("[\\s`{,(]" + key + "[\\s`},\\[(:]"));
    };
    for (const auto& [key, value] : j.items()) {
        INFO("summary.json key " << key);
        CHECK(named(key));
        if (value.is_object() && key != "scenario" && key != "joints")
            for (const auto& [sub, v] : value.items()) {
                INFO("summary.json key " << key << "." << sub);
                CHECK(named(sub));
            }
    }
    fs::remove_all(walk);
    fs::remove_all(zmp);
}
