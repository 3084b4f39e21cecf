// Strict reading of YAML configuration: every value is looked up through a YamlField that
// knows its file and key path, so each error names file:line:column, the key and the problem.
// Maps are closed: after reading, finish() rejects any key that was not asked for, which is
// how a misspelt key becomes an error instead of a silently ignored default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydroleg {

/// Bad input (scenario, model, arguments): the CLI exits with code 2.
/// Where bad input is: the file, and where known the line and column (1-based; 0: none) and the
/// key's dotted path.
struct InputWhere {
    std::string file;
    int line = 0, column = 0;
    std::string key;
};

/// Bad input (exit 2): its text, "FILE[:LINE[:COLUMN]]: [KEY: ]message", and its parts as they
/// were known where it was thrown (the Python module hands them over as they are).
class InputError : public std::runtime_error {
public:
    /// Where it is, is not known (or is in the text only).
    explicit InputError(const std::string& text) : std::runtime_error(text), message_(text) {}
    /// "FILE: message".
    InputError(const std::string& file, const std::string& message)
        : std::runtime_error(file + ": " + message), where_{file, 0, 0, ""}, message_(message) {}
    /// "FILE:LINE:COLUMN: KEY: message", each part there when known.
    InputError(InputWhere where, const std::string& message)
        : std::runtime_error(text(where, message)), where_(std::move(where)), message_(message) {}
    const InputWhere& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    static std::string text(const InputWhere& w, const std::string& message) {
        std::string t = w.file;
        if (w.line > 0) t += ":" + std::to_string(w.line);
        if (w.line > 0 && w.column > 0) t += ":" + std::to_string(w.column);
        return t + ": " + (w.key.empty() ? "" : w.key + ": ") + message;
    }
    InputWhere where_;
    std::string message_;
};

/// Loads a YAML file; throws InputError if it is missing or does not parse.
YAML::Node loadYamlFile(const std::string& path);

/// Whether `path` names a regular file; false (never an exception) for a missing file, a
/// folder, a device, or a name the file system refuses (too long, a bad character).
bool isRegularFile(const std::string& path);

/// A node together with where it came from.
class YamlField {
public:
    YamlField(YAML::Node node, std::string file, std::string path);

    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }
    const YAML::Node& node() const { return node_; }

    /// InputError "file:line:col: key: message".
    [[noreturn]] void fail(const std::string& message) const;

    // Scalars.
    double asDouble() const;            ///< finite number
    double asDouble(double lo, double hi) const;  ///< finite, in [lo, hi]
    long asInt(long lo, long hi) const;
    bool asBool() const;
    std::string asString() const;
    std::string asChoice(const std::vector<std::string>& allowed) const;
    std::vector<double> asDoubles(std::size_t n) const;  ///< sequence of exactly n finite numbers

    bool isMap() const { return node_.IsMap(); }
    bool isSequence() const { return node_.IsSequence(); }
    std::size_t size() const { return node_.size(); }
    YamlField at(std::size_t i) const;

private:
    friend class YamlMap;
    YAML::Node node_;
    std::string file_, path_;
};

/// A mapping whose keys must all be consumed.
class YamlMap {
public:
    explicit YamlMap(const YamlField& field);  ///< fails unless the field is a mapping
    YamlField required(const std::string& key);
    bool has(const std::string& key) const;
    /// The field if present (and marks it consumed).
    std::unique_ptr<YamlField> optional(const std::string& key);
    /// All keys in file order (and marks them consumed) — for maps keyed by name.
    std::vector<std::string> keys();
    /// Fails naming the first key that was never read.
    void finish() const;
    const YamlField& field() const { return field_; }

private:
    std::string pathOf(const std::string& key) const;  ///< a key's path below this mapping's
    YamlField field_;
    std::set<std::string> used_;
};

}  // namespace hydroleg
