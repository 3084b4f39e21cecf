// tests/published.yaml's figures against a run's or a study's JSON output, one rule for the
// trials (tests/test_trials.cpp) and the studies (tests/test_studies.cpp): a verdict (true /
// false) and a count (a number without a point or exponent) exact, anything else within the
// file's relative tolerance.
#pragma once

#include "approx.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <string>

namespace hydroleg::test {

/// The value at a dotted path ("walking.distance_m", "zmp_y_range_m.0", "points.3.at_s").
inline const nlohmann::json& atPath(const nlohmann::json& j, const std::string& path) {
    const nlohmann::json* p = &j;
    std::istringstream in(path);
    for (std::string part; std::getline(in, part, '.');)
        p = p->is_array() ? &p->at(std::stoul(part)) : &p->at(part);
    return *p;
}

/// Every figure of `figures` (path: value) held against `j`; `name` labels the failures.
inline void checkFigures(const std::string& name, const YAML::Node& figures, const nlohmann::json& j, double tol) {
    for (const auto& f : figures) {
        const std::string key = f.first.as<std::string>();
        INFO(name << ": " << key);
        const nlohmann::json& v = atPath(j, key);
        const std::string text = f.second.as<std::string>();
        if (text == "true" || text == "false") {
            CHECK(v.get<bool>() == (text == "true"));
        } else if (text.find_first_of(".eE") == std::string::npos) {  // a count: exact
            CHECK(v.get<long>() == f.second.as<long>());
        } else {
            CHECK_REL(v.get<double>(), f.second.as<double>(), tol);
        }
    }
}

}  // namespace hydroleg::test
