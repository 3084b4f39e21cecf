// Writing a value into a YAML document by its dotted key path ("motion.frequency_hz"), the way
// `hydroleg sweep --set` varies any scenario key. The value is YAML text (a scalar such as 0.5,
// true or middle, or a flow collection); blocks missing on the way are created, so a key the
// file leaves at its default can be set too. Whether the key exists at all is the strict
// loader's to say once the document is read back.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace hydroleg {

/// Sets `key` (dot-separated map keys) of `root` to the YAML value `value`. Throws InputError
/// naming the key if a step of the path is a scalar or a list rather than a block, if the value
/// does not parse as YAML, or if the key is empty.
void setYamlKey(YAML::Node root, const std::string& key, const std::string& value);

/// The same with the value as a node. A scalar given this way has no place in any file, so an
/// error about it names the file and the key but no line (loadScenario's overrides).
void setYamlNode(YAML::Node root, const std::string& key, const YAML::Node& value);

/// The YAML value `value` parses to, a scalar without a position; InputError naming the key.
YAML::Node overrideValue(const std::string& key, const std::string& value);

/// The document as YAML text (block style; comments are not kept).
std::string yamlText(const YAML::Node& root);

}  // namespace hydroleg
