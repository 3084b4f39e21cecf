#include "hydroleg/io/yaml_check.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <algorithm>
#include <vector>

namespace hydroleg {

YAML::Node loadYamlFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open file");
    try {
        return YAML::Load(in);
    } catch (const YAML::Exception& e) {
        throw InputError(InputWhere{path, e.mark.line + 1, e.mark.column + 1, ""}, "YAML syntax error: " + e.msg);
    }
}

bool isRegularFile(const std::string& path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && !ec;
}

YamlField::YamlField(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

void YamlField::fail(const std::string& message) const {
    InputWhere w{file_, 0, 0, path_.empty() ? "(top level)" : path_};
    if (node_.IsDefined() && !node_.Mark().is_null()) w.line = node_.Mark().line + 1, w.column = node_.Mark().column + 1;
    throw InputError(w, message);
}

double YamlField::asDouble() const {
    if (!node_.IsScalar()) fail("expected a number");
    double v = 0;
    try {
        v = node_.as<double>();
    } catch (const YAML::Exception&) {
        fail("expected a number, got '" + node_.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail("must be finite, got '" + node_.Scalar() + "'");
    return v;
}

double YamlField::asDouble(double lo, double hi) const {
    const double v = asDouble();
    if (v < lo || v > hi) {
        std::ostringstream msg;
        msg << "value " << v << " out of range [" << lo << ", " << hi << "]";
        fail(msg.str());
    }
    return v;
}

long YamlField::asInt(long lo, long hi) const {
    if (!node_.IsScalar()) fail("expected an integer");
    long v = 0;
    try {
        v = node_.as<long>();
    } catch (const YAML::Exception&) {
        fail("expected an integer, got '" + node_.Scalar() + "'");
    }
    if (v < lo || v > hi) {
        std::ostringstream msg;
        msg << "value " << v << " out of range [" << lo << ", " << hi << "]";
        fail(msg.str());
    }
    return v;
}

bool YamlField::asBool() const {
    if (!node_.IsScalar()) fail("expected true or false");
    const std::string s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
    fail("expected true or false, got '" + s + "'");
}

std::string YamlField::asString() const {
    if (!node_.IsScalar()) fail("expected a string");
    return node_.Scalar();
}

std::string YamlField::asChoice(const std::vector<std::string>& allowed) const {
    const std::string s = asString();
    std::string list;
    for (const auto& a : allowed) {
        if (a == s) return s;
        list += (list.empty() ? "" : ", ") + a;
    }
    fail("unknown value '" + s + "' (expected one of: " + list + ")");
}

YamlField YamlField::at(std::size_t i) const {
    return YamlField(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::vector<double> YamlField::asDoubles(std::size_t n) const {
    if (!node_.IsSequence()) fail("expected a list of " + std::to_string(n) + " numbers");
    if (node_.size() != n)
        fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(node_.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).asDouble());
    return out;
}

std::string YamlMap::pathOf(const std::string& key) const {
    return field_.path_.empty() ? key : field_.path_ + "." + key;
}

YamlMap::YamlMap(const YamlField& field) : field_(field) {
    if (!field_.node_.IsMap()) field_.fail("expected a mapping of keys");
    // YAML forbids a key twice in one mapping; yaml-cpp keeps both and finds the first, so a
    // scenario's second `timing_weight:` would be read as nothing at all
    std::map<std::string, int> first_line;
    for (const auto& kv : field_.node_) {
        if (!kv.first.IsScalar()) continue;
        const std::string key = kv.first.Scalar();
        const auto [at, fresh] = first_line.emplace(key, kv.first.Mark().line + 1);
        if (fresh) continue;
        YamlField where(kv.first, field_.file_, pathOf(key));
        where.fail("duplicate key '" + key + "' (first at line " + std::to_string(at->second) + ")");
    }
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}
}  // namespace

YamlField YamlMap::required(const std::string& key) {
    if (!has(key)) {
        // A near miss among the keys present is most likely the misspelling of this one.
        for (const auto& kv : field_.node_) {
            const std::string k = kv.first.Scalar();
            if (k != key && editDistance(k, key) <= 2) {
                YamlField where(kv.first, field_.file_, pathOf(k));
                where.fail("unknown key '" + k + "' (did you mean '" + key + "'?)");
            }
        }
        field_.fail("missing required key '" + key + "'");
    }
    used_.insert(key);
    return YamlField(field_.node_[key], field_.file_, pathOf(key));
}

bool YamlMap::has(const std::string& key) const {
    return static_cast<bool>(field_.node_[key]);
}

std::unique_ptr<YamlField> YamlMap::optional(const std::string& key) {
    if (!has(key)) return nullptr;
    return std::make_unique<YamlField>(required(key));
}

std::vector<std::string> YamlMap::keys() {
    std::vector<std::string> out;
    for (const auto& kv : field_.node_) {
        out.push_back(kv.first.Scalar());
        used_.insert(kv.first.Scalar());
    }
    return out;
}

void YamlMap::finish() const {
    for (const auto& kv : field_.node_) {
        const std::string key = kv.first.Scalar();
        if (used_.count(key)) continue;
        YamlField where(kv.first, field_.file_, pathOf(key));
        where.fail("unknown key '" + key + "'");
    }
}

}  // namespace hydroleg
