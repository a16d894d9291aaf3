// docksim agents — configuration keys: every field of the algorithm and trainer config structs
// is listed once as a ConfigField (dotted key, pointer, one-line doc), which gives YAML files
// (nested maps flattened to dotted keys: `td3: {lr: 3e-4}` is td3.lr), command-line overrides
// (--set td3.lr=3e-4), the JSON a run records, and `docksim train --print-config`.
// Unknown keys and bad values are LoadErrors with the file position and a "did you mean".
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace docksim::agents {

struct ConfigField {
  std::string key;
  std::variant<double*, std::int64_t*, bool*, std::string*, std::vector<std::int64_t>*> value;
  std::string doc;
};
using ConfigFields = std::vector<ConfigField>;

// Sets one key from its text ("3e-4", "true", "[64, 64]", "relu"). `where` names the origin
// for messages ("--set", "file:line:col").
void set_config(const ConfigFields& fields, const std::string& key, const std::string& text, const std::string& where);
// "key=value".
void apply_assignment(const ConfigFields& fields, const std::string& assignment);
// A YAML file of (nested) keys. Keys in `ignore` (top-level, e.g. "algo") are skipped.
void apply_yaml_file(const ConfigFields& fields, const std::string& path, const std::vector<std::string>& ignore = {});
// The top-level scalar `key` of a YAML file, or "" when absent.
std::string yaml_top_level(const std::string& path, const std::string& key);

nlohmann::json config_to_json(const ConfigFields& fields);   // flat {key: value}
void config_from_json(const ConfigFields& fields, const nlohmann::json& j, const std::string& where);
// "key = value  # doc" lines.
std::string config_text(const ConfigFields& fields);

}  // namespace docksim::agents
