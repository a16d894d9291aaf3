#include "docksim/agents/config.h"

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <type_traits>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "docksim/error.h"
#include "docksim/yaml_node.h"

namespace docksim::agents {

namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& problem) {
  throw LoadError({where, 0, 0}, key, problem);
}

double parse_double(const std::string& t, const std::string& where, const std::string& key) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || errno == ERANGE) bad(where, key, fmt::format("not a number (got '{}')", t));
  if (!std::isfinite(v)) bad(where, key, fmt::format("not a finite number (got '{}')", t));
  return v;
}

std::int64_t parse_int(const std::string& t, const std::string& where, const std::string& key) {
  const double v = parse_double(t, where, key);  // accepts 1e5
  if (std::fabs(v) > 9.0e15 || v != std::floor(v))  // beyond 2^53 a double is no longer every integer
    bad(where, key, fmt::format("not an integer (got '{}')", t));
  return static_cast<std::int64_t>(v);
}

const ConfigField& find(const ConfigFields& fields, const std::string& key, const std::string& where) {
  for (const auto& f : fields)
    if (f.key == key) return f;
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.push_back(f.key);
  const std::string near = closest_match(key, keys);
  bad(where, key, near.empty() ? "unknown key" : fmt::format("unknown key (did you mean '{}'?)", near));
}

std::string number_problem(const Domain& d, double v) {
  const bool ok = std::isfinite(v) && (d.lo_open ? v > d.lo : v >= d.lo) && (d.hi_open ? v < d.hi : v <= d.hi);
  return ok ? "" : fmt::format("out of range (got {}, expected {})", v, d.text());
}

void check_value(const ConfigField& f, const std::string& where) {
  if (const std::string problem = value_problem(f); !problem.empty()) bad(where, f.key, problem);
}

void flatten(const YAML::Node& n, const std::string& prefix, const ConfigFields& fields, const std::string& path,
             const std::vector<std::string>& ignore) {
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (!seen.insert(k).second) {
      const YAML::Mark km = kv.first.Mark();
      bad(fmt::format("{}:{}:{}", path, km.line + 1, km.column + 1), key, "given twice in this map");
    }
    if (prefix.empty() && std::find(ignore.begin(), ignore.end(), k) != ignore.end()) continue;
    const YAML::Mark m = kv.second.Mark();
    const std::string where = fmt::format("{}:{}:{}", path, m.line + 1, m.column + 1);
    if (kv.second.IsMap()) {
      flatten(kv.second, key, fields, path, ignore);
    } else if (kv.second.IsSequence()) {
      std::string text = "[";
      for (std::size_t i = 0; i < kv.second.size(); ++i) {
        if (!kv.second[i].IsScalar()) {
          const YAML::Mark em = kv.second[i].Mark();
          bad(fmt::format("{}:{}:{}", path, em.line + 1, em.column + 1), fmt::format("{}[{}]", key, i),
              "expected a list of values (got a list or map inside the list)");
        }
        text += (i ? "," : "") + kv.second[i].Scalar();
      }
      set_config(fields, key, text + "]", where);
    } else {
      set_config(fields, key, kv.second.IsNull() ? "" : kv.second.as<std::string>(), where);
    }
  }
}

}  // namespace

std::string Domain::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("{} {}", lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("{} {}", hi_open ? "<" : "<=", hi);
  return "a finite number";
}

Domain at_least(double lo) { return Domain{lo}; }
Domain positive() { return Domain{0.0, std::numeric_limits<double>::infinity(), true}; }
Domain between(double lo, double hi, bool lo_open, bool hi_open) { return Domain{lo, hi, lo_open, hi_open}; }

std::string activation_problem(const std::string& key, const std::string& activation) {
  if (activation == "relu" || activation == "tanh") return "";
  return fmt::format("{}: unknown activation (got '{}', expected relu or tanh)", key, activation);
}

std::string replay_batch_problem(const std::string& algo, std::int64_t batch_size, std::int64_t buffer_size) {
  if (batch_size <= buffer_size) return "";
  return fmt::format("{0}.batch_size: larger than the replay buffer (got {1}, expected <= {0}.buffer_size = {2})", algo,
                     batch_size, buffer_size);
}

std::string value_problem(const ConfigField& f) {
  return std::visit(
      [&](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>) {
          return number_problem(f.domain, static_cast<double>(*p));
        } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) {
          if (p->size() > f.domain.max_items)
            return fmt::format("too many items (got {}, at most {})", p->size(), f.domain.max_items);
          for (auto x : *p)
            if (std::string problem = number_problem(f.domain, static_cast<double>(x)); !problem.empty()) return problem;
          return "";
        } else {
          return "";  // booleans and strings have no domain
        }
      },
      f.value);
}

void set_config(const ConfigFields& fields, const std::string& key, const std::string& raw, const std::string& where) {
  const ConfigField& f = find(fields, key, where);
  const std::string t = trim(raw);
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          *p = parse_double(t, where, key);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          *p = parse_int(t, where, key);
        } else if constexpr (std::is_same_v<T, bool>) {
          if (t == "true" || t == "1") *p = true;
          else if (t == "false" || t == "0") *p = false;
          else bad(where, key, fmt::format("not a boolean (got '{}', expected true or false)", t));
        } else if constexpr (std::is_same_v<T, std::string>) {
          *p = t;
        } else {
          std::string s = t;
          if (s.size() < 2 || s.front() != '[' || s.back() != ']')
            bad(where, key, fmt::format("not a list (got '{}', expected e.g. [400, 300])", t));
          std::vector<std::int64_t> v;
          std::stringstream ss(s.substr(1, s.size() - 2));
          for (std::string item; std::getline(ss, item, ',');)
            if (!trim(item).empty()) v.push_back(parse_int(trim(item), where, key));
          for (auto x : v)
            if (x < 1) bad(where, key, fmt::format("sizes must be >= 1 (got {})", x));
          *p = v;
        }
      },
      f.value);
  check_value(f, where);  // the field's domain (a failed set leaves the run unstarted: the error ends it)
}

void apply_assignment(const ConfigFields& fields, const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos) bad("--set", a, "expected key=value");
  set_config(fields, trim(a.substr(0, eq)), a.substr(eq + 1), "--set");
}

void apply_yaml_file(const ConfigFields& fields, const std::string& path, const std::vector<std::string>& ignore) {
  // The engine's YAML reader: the size limit, syntax errors, keys that are not names or are given
  // twice, and alias expansion are refused with file:line:col like every other docksim file.
  const YamlNode doc = YamlNode::load_file(path);
  flatten(doc.yaml(), "", fields, path, ignore);
}

std::string yaml_top_level(const std::string& path, const std::string& key) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (root.IsMap() && root[key] && root[key].IsScalar()) return root[key].as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return "";
}

nlohmann::json config_to_json(const ConfigFields& fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) std::visit([&](auto* p) { j[f.key] = *p; }, f.value);
  return j;
}

void config_from_json(const ConfigFields& fields, const nlohmann::json& j, const std::string& where) {
  for (const auto& f : fields) {
    if (!j.contains(f.key)) bad(where, f.key, "missing from the recorded configuration");
    std::visit([&](auto* p) { *p = j.at(f.key).get<std::remove_pointer_t<decltype(p)>>(); }, f.value);
    check_value(f, where);
  }
}

std::string config_yaml(const ConfigFields& fields, const std::string& algo, const std::string& header,
                        const std::vector<std::string>& omit) {
  std::string out = header + "\n\nalgo: " + algo + "\n";
  for (const std::string section : {std::string("train"), algo}) {
    out += section + ":\n";
    for (const auto& f : fields) {
      if (f.key.rfind(section + ".", 0) != 0 || std::find(omit.begin(), omit.end(), f.key) != omit.end()) continue;
      std::string v;
      std::visit(
          [&](auto* p) {
            using T = std::remove_pointer_t<decltype(p)>;
            if constexpr (std::is_same_v<T, std::string>) {
              const bool word = !p->empty() && std::all_of(p->begin(), p->end(), [](unsigned char ch) {
                return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
              });
              v = word ? *p : nlohmann::json(*p).dump();  // a plain word bare (relu), else quoted
            } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) {
              v = fmt::format("[{}]", fmt::join(*p, ", "));
            } else {
              v = nlohmann::json(*p).dump();
            }
          },
          f.value);
      out += fmt::format("  {:<26} {:<20} # {}\n", f.key.substr(section.size() + 1) + ":", v, f.doc);
    }
  }
  return out;
}

std::string config_text(const ConfigFields& fields) {
  std::string out;
  for (const auto& f : fields) {
    std::string v;
    std::visit([&](auto* p) { v = nlohmann::json(*p).dump(); }, f.value);
    out += fmt::format("{:<28} {:<22} # {}\n", f.key, v, f.doc);
  }
  return out;
}

}  // namespace docksim::agents
