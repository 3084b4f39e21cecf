#include "hydroleg/io/yaml_override.h"

#include "hydroleg/io/yaml_check.h"

#include <sstream>
#include <vector>

namespace hydroleg {

namespace {
YAML::Node parseValue(const std::string& key, const std::string& value) {
    try {
        return YAML::Load(value);
    } catch (const YAML::Exception& e) {
        throw InputError("--set " + key + "=" + value + ": not a YAML value (" + e.msg + ")");
    }
}
}  // namespace

void setYamlKey(YAML::Node root, const std::string& key, const std::string& value) {
    setYamlNode(root, key, parseValue(key, value));
}

YAML::Node overrideValue(const std::string& key, const std::string& value) {
    YAML::Node parsed = parseValue(key, value);
    if (parsed.IsScalar()) return YAML::Node(parsed.Scalar());  // built, not read: no line of any file
    return parsed;
}

void setYamlNode(YAML::Node root, const std::string& key, const YAML::Node& parsed) {
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string part; std::getline(ss, part, '.');) {
        if (part.empty()) throw InputError("--set " + key + ": an empty step in the key path");
        parts.push_back(part);
    }
    if (parts.empty()) throw InputError("--set: an empty key");
    YAML::Node at = root;  // reset() rebinds: plain assignment would copy values into `at`
    std::string walked;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        walked += (i ? "." : "") + parts[i];
        YAML::Node next = at[parts[i]];
        if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
        if (!next.IsMap())
            throw InputError("--set " + key + ": '" + walked + "' is not a block of keys in the scenario");
        at[parts[i]] = next;
        at.reset(next);
    }
    at[parts.back()] = parsed;
}

std::string yamlText(const YAML::Node& root) {
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

}  // namespace hydroleg
