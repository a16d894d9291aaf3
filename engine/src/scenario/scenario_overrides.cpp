// Scenario overrides: dotted-key changes to a scenario's YAML before it is read and checked
// (scenario.h ScenarioOverride). The Python package's make(..., time__max_steps=200) uses them.
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "docksim/scenario.h"
#include "io/yaml_reader.h"
#include "scenario/scenario_internal.h"

namespace docksim {

namespace {

std::string describe(const ScenarioOverride& o) { return o.key + "=" + o.value; }

YAML::Node parse_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError({path, 0, 0}, "", "cannot open file (missing or unreadable)");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    YAML::Node root = YAML::Load(ss.str());
    if (!root.IsMap()) throw LoadError({path, 1, 1}, "", "expected a YAML map of keys at the top");
    return root;
  } catch (const YAML::Exception& e) {
    throw LoadError({path, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
  }
}

bool is_index(const std::string& part) {
  if (part.empty()) return false;
  for (char c : part)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// What an applied override replaced: its key path as the loader writes it ("sensors[0].range")
// and where in the file that key was (the nearest existing parent for a new key).
struct Applied {
  ScenarioOverride override;
  std::string key_path;
  SourceLocation where;
};

SourceLocation location(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

Applied apply(YAML::Node root, const ScenarioOverride& o, const std::string& file) {
  const SourceLocation here{file, 0, 0};
  auto fail = [&](const std::string& key, const std::string& problem) -> void {
    throw LoadError(here, key, problem + " (override " + describe(o) + ")");
  };
  std::vector<std::string> parts;
  std::stringstream ks(o.key);
  for (std::string p; std::getline(ks, p, '.');) parts.push_back(p);
  if (o.key.empty() || o.key.back() == '.' || parts.empty())
    fail(o.key, "empty key in an override (expected a dotted key such as time.max_steps)");
  for (const auto& p : parts)
    if (p.empty()) fail(o.key, "empty part in an override key (expected a dotted key such as time.max_steps)");

  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    fail(o.key, "YAML syntax error in the value: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) fail(o.key, "empty value in an override (expected a YAML value)");

  Applied a{o, "", location(file, root)};
  YAML::Node cur = root;  // reset() rebinds; operator= would overwrite the node's content
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (cur.IsSequence()) {
      if (!is_index(part)) fail(a.key_path, fmt::format("is a list; '{}' is not an element number", part));
      const std::size_t k = std::stoul(part);
      if (k >= cur.size()) fail(a.key_path, fmt::format("has no element {} (the list has {})", k, cur.size()));
      a.key_path += fmt::format("[{}]", k);
      if (last) {
        cur[k] = value;
      } else {
        YAML::Node next = cur[k];
        cur.reset(next);
        a.where = location(file, cur);
      }
      continue;
    }
    if (!cur.IsMap())
      fail(a.key_path, fmt::format("is not a map of keys (cannot set '{}' inside it)", part));
    a.key_path += (a.key_path.empty() ? "" : ".") + part;
    if (cur[part]) a.where = location(file, cur[part]);
    if (last) {
      cur[part] = value;
    } else {
      if (!cur[part]) cur[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[part];
      cur.reset(next);
    }
  }
  return a;
}

bool under(const std::string& key_path, const std::string& prefix) {
  if (key_path.rfind(prefix, 0) != 0) return false;
  return key_path.size() == prefix.size() || key_path[prefix.size()] == '.' || key_path[prefix.size()] == '[';
}

}  // namespace

ScenarioDef load_scenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  if (overrides.empty()) return load_scenario(path);
  YAML::Node root = parse_file(path);
  std::vector<Applied> applied;
  for (const auto& o : overrides) applied.push_back(apply(root, o, path));
  try {
    return read_scenario(YamlNode(root, path, ""), path);
  } catch (const LoadError& e) {
    // The value came from an override: say so, at the line of the key it replaced.
    for (auto it = applied.rbegin(); it != applied.rend(); ++it)
      if (under(e.key_path(), it->key_path))
        throw LoadError(it->where, e.key_path(), e.problem() + " (override " + describe(it->override) + ")");
    if (e.where().file != path) throw;  // the vehicle file or a mesh: not an override's doing
    std::string list;
    for (const auto& a : applied) list += (list.empty() ? "" : ", ") + describe(a.override);
    throw LoadError(e.where(), e.key_path(), e.problem() + " (with the overrides " + list + ")");
  }
}

}  // namespace docksim
