// docksim agents — configuration keys: every field of the algorithm and trainer config structs
// is listed once as a ConfigField (dotted key, pointer, one-line doc), which gives YAML files
// (nested maps flattened to dotted keys: `td3: {lr: 3e-4}` is td3.lr), command-line overrides
// (--set td3.lr=3e-4), the JSON a run records, and `docksim train --print-config`.
// Unknown keys and bad values are LoadErrors with the file position and a "did you mean"; every
// number is checked against its field's Domain where it is set (a file, --set, a recorded
// config.json), non-finite numbers always refused, and a YAML key given twice is refused.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace docksim::agents {

// The values a number may take: [lo, hi], either end open or infinite. For a list of integers
// (hidden_sizes) the domain applies to every element and max_items caps its length.
struct Domain {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::size_t max_items = 64;
  std::string text() const;  // "> 0", ">= 1", "in (0, 1]", ...
};
Domain at_least(double lo);                          // [lo, inf)
Domain positive();                                   // (0, inf)
Domain between(double lo, double hi, bool lo_open = false, bool hi_open = false);

struct ConfigField {
  std::string key;
  std::variant<double*, std::int64_t*, bool*, std::string*, std::vector<std::int64_t>*> value;
  std::string doc;
  Domain domain = {};  // numbers only; the default: any finite value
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
// The problem with a field's current value ("" when it is in the field's domain: a number, or
// every item and the length of a list), for values parsed and values set in code alike.
std::string value_problem(const ConfigField& f);
// "key: unknown activation (got 'x', expected relu or tanh)", or "" for a known one.
std::string activation_problem(const std::string& key, const std::string& activation);
// "ALGO.batch_size: larger than the replay buffer (got B, expected <= ALGO.buffer_size = N)", or "".
std::string replay_batch_problem(const std::string& algo, std::int64_t batch_size, std::int64_t buffer_size);
// "key = value  # doc" lines.
std::string config_text(const ConfigFields& fields);
// A YAML file for --config: `header` (comment lines), `algo: ALGO`, then a block per section
// ("train", ALGO) with every key of that section but `omit` at its current value and its doc as a
// comment.
// configs/{td3,sac,ppo}.yaml are this output (docksim train --algo A --print-config-yaml; a test
// keeps them so): each hyperparameter is documented once, in its ConfigField.
std::string config_yaml(const ConfigFields& fields, const std::string& algo, const std::string& header,
                        const std::vector<std::string>& omit = {});

}  // namespace docksim::agents
