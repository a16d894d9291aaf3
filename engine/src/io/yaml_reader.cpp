#include "io/yaml_reader.h"

#include "docksim/input_limits.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

namespace docksim {

namespace {

std::string join_key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}


const char* kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "a scalar";
    default: return "nothing";
  }
}

// Every map of the document: a key given twice is refused at its second place (yaml-cpp keeps
// both and a lookup returns the first: the second was silently ignored). The walk also bounds the
// document's size after alias expansion (an alias repeated many times multiplies it).
constexpr std::size_t kMaxNodes = 1000000;

void check_tree(const YAML::Node& n, const std::string& file, const std::string& path, std::size_t& visited) {
  if (++visited > kMaxNodes)
    throw LoadError({file, n.Mark().line + 1, n.Mark().column + 1}, path,
                    fmt::format("too large: more than {} YAML nodes once aliases are expanded (the limit)", kMaxNodes));
  if (n.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : n) {
      const YAML::Mark m = kv.first.Mark();
      // Every reader looks keys up by name: a list, a map or nothing as a key ("? [a, b]: 1",
      // found by tests/fuzz/fuzz_sweep) is refused here, once, for every file.
      if (!kv.first.IsScalar())
        throw LoadError({file, m.line + 1, m.column + 1}, path,
                        fmt::format("a key must be a name (got {} as key)", kind_of(kv.first)));
      const std::string key = kv.first.Scalar();
      const auto [it, fresh] = first_line.emplace(key, m.line + 1);
      if (!fresh)
        throw LoadError({file, m.line + 1, m.column + 1}, join_key(path, key),
                        fmt::format("given twice in this map (first at line {}); remove one", it->second));
      check_tree(kv.second, file, join_key(path, key), visited);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) check_tree(n[i], file, fmt::format("{}[{}]", path, i), visited);
  }
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) { best_d = d; best = c; }
  }
  // Close enough: at most a third of the word's letters changed (and at least one allowed).
  std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string();
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

YamlNode YamlNode::load_file(const std::string& path) {
  check_file_size(path, kMaxYamlFileBytes, "YAML file");
  std::ifstream in(path);
  if (!in) throw LoadError({path, 0, 0}, "", "cannot open file (missing or unreadable)");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), path);
}

YamlNode YamlNode::load_string(const std::string& text, const std::string& pretend_file) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull())
      throw LoadError({pretend_file, 1, 1}, "", "file is empty (expected a YAML map)");
    YamlNode n(root, pretend_file, "");
    n.expect_map();
    std::size_t visited = 0;
    check_tree(root, pretend_file, "", visited);
    return n;
  } catch (const YAML::Exception& e) {
    throw LoadError({pretend_file, e.mark.line + 1, e.mark.column + 1}, "",
                    "YAML syntax error: " + e.msg);
  }
}

SourceLocation YamlNode::where() const {
  YAML::Mark m = node_.Mark();
  if (m.is_null()) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

void YamlNode::fail(const std::string& problem) const { throw LoadError(where(), key_path_, problem); }

std::string YamlNode::describe_value() const {
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  return kind_of(node_);
}

void YamlNode::expect_map() const {
  if (!node_.IsMap()) fail(fmt::format("expected a map of keys (got {})", describe_value()));
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return YamlNode(node_[key], file_, join_key(key_path_, key));
}

YamlNode YamlNode::operator[](const std::string& key) const {
  expect_map();
  if (!node_[key].IsDefined()) {
    throw LoadError(where(), join_key(key_path_, key), "required key is missing");
  }
  return YamlNode(node_[key], file_, join_key(key_path_, key));
}

std::size_t YamlNode::size() const { return node_.size(); }

YamlNode YamlNode::at(std::size_t i) const {
  if (!node_.IsSequence()) fail(fmt::format("expected a list (got {})", describe_value()));
  return YamlNode(node_[i], file_, fmt::format("{}[{}]", key_path_, i));
}

void YamlNode::check_keys(std::initializer_list<const char*> allowed) const {
  expect_map();
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    std::string key = it->first.as<std::string>();
    bool ok = false;
    for (const auto& a : names) ok = ok || a == key;
    if (ok) continue;
    YAML::Mark m = it->first.Mark();
    std::string hint = closest_match(key, names);
    std::string list;
    for (const auto& a : names) list += (list.empty() ? "" : ", ") + a;
    throw LoadError({file_, m.line + 1, m.column + 1}, join_key(key_path_, key),
                    "unknown key" + (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)") +
                        " (expected one of: " + list + ")");
  }
}

double YamlNode::as_double() const {
  if (!node_.IsScalar()) fail(fmt::format("expected a number (got {})", describe_value()));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail(fmt::format("expected a number (got {})", describe_value()));
  }
  if (!std::isfinite(v)) fail(fmt::format("expected a finite number (got {})", describe_value()));
  return v;
}

double YamlNode::as_double(double lo, double hi, bool lo_open, bool hi_open) const {
  double v = as_double();
  bool below = lo_open ? !(v > lo) : !(v >= lo);
  bool above = hi_open ? !(v < hi) : !(v <= hi);
  if (below || above) {
    auto bound = [](double b) { return std::isinf(b) ? std::string(b > 0 ? "inf" : "-inf") : fmt::format("{:g}", b); };
    fail(fmt::format("out of range (got {:g}, expected a value in {}{}, {}{})", v, lo_open ? "(" : "[",
                     bound(lo), bound(hi), hi_open ? ")" : "]"));
  }
  return v;
}

int YamlNode::as_int() const {
  double v = as_double();
  if (v != std::floor(v) || std::fabs(v) > 2e9) fail(fmt::format("expected an integer (got {})", describe_value()));
  return static_cast<int>(v);
}

bool YamlNode::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  fail(fmt::format("expected true or false (got {})", describe_value()));
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail(fmt::format("expected a string (got {})", describe_value()));
  return node_.Scalar();
}

std::vector<double> YamlNode::as_doubles() const {
  if (!node_.IsSequence()) fail(fmt::format("expected a list of numbers (got {})", describe_value()));
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).as_double());
  return out;
}

Vec3 YamlNode::as_vec3() const {
  std::vector<double> v = as_doubles();
  if (v.size() != 3) fail(fmt::format("expected a list of 3 numbers (got {} numbers)", v.size()));
  return {v[0], v[1], v[2]};
}

double YamlNode::get_double(const std::string& key, double fallback) const {
  auto n = find(key);
  return n ? n->as_double() : fallback;
}
std::string YamlNode::get_string(const std::string& key, const std::string& fallback) const {
  auto n = find(key);
  return n ? n->as_string() : fallback;
}
bool YamlNode::get_bool(const std::string& key, bool fallback) const {
  auto n = find(key);
  return n ? n->as_bool() : fallback;
}

}  // namespace docksim
