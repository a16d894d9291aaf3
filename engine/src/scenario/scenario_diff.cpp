// Where two scenario files differ, key by key (scenario.h scenario_differences): lets a caller
// tell "the same task with another reward" from "another task" when a policy meets a scenario
// file other than the one it was trained on.
#include <algorithm>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "docksim/error.h"
#include "docksim/scenario.h"

namespace docksim {

namespace {

YAML::Node read_yaml(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw LoadError({path, 0, 0}, "", "cannot open file (missing or unreadable)");
  } catch (const YAML::Exception& e) {
    throw LoadError({path, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
  }
}

std::string text(const YAML::Node& n) {
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

std::vector<std::string> keys_of(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first.as<std::string>());
  return keys;
}

void differences(const YAML::Node& a, const YAML::Node& b, const std::string& path, std::vector<std::string>& out) {
  if (a.IsMap() && b.IsMap()) {
    std::vector<std::string> keys = keys_of(a);
    for (const auto& k : keys_of(b))
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    for (const auto& k : keys) {
      const std::string sub = path.empty() ? k : path + "." + k;
      const YAML::Node x = a[k], y = b[k];
      if (!x || !y) out.push_back(sub);
      else differences(x, y, sub, out);
    }
    return;
  }
  if (text(a) != text(b)) out.push_back(path.empty() ? "(the whole file)" : path);
}

}  // namespace

std::vector<std::string> scenario_differences(const std::string& a, const std::string& b) {
  std::vector<std::string> out;
  differences(read_yaml(a), read_yaml(b), "", out);
  return out;
}

}  // namespace docksim
