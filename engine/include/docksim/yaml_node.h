// docksim — reading YAML with exact error locations: the engine's reader of scenario and
// vehicle files, public so that other docksim libraries read their own files the same way
// (sweep files: agents/sweep/). Every accessor that finds a problem throws LoadError
// "file:line:col: key.path: problem". It holds a yaml-cpp node: a user of this header links
// yaml-cpp itself (Debian's libyaml-cpp-dev).
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "docksim/error.h"
#include "docksim/types.h"

namespace docksim {

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string key_path);

  // Parses a whole file; missing/unreadable files and syntax errors become LoadError.
  static YamlNode load_file(const std::string& path);
  static YamlNode load_string(const std::string& text, const std::string& pretend_file);

  bool has(const std::string& key) const;
  YamlNode operator[](const std::string& key) const;      // required key
  std::optional<YamlNode> find(const std::string& key) const;
  YamlNode at(std::size_t i) const;                        // sequence element
  std::size_t size() const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  // Throws on any key not in `allowed`, suggesting the closest allowed key.
  void check_keys(std::initializer_list<const char*> allowed) const;
  void expect_map() const;

  double as_double() const;                 // finite number
  double as_double(double lo, double hi, bool lo_open = false, bool hi_open = false) const;
  int as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  std::vector<double> as_doubles() const;   // sequence of finite numbers
  Vec3 as_vec3() const;

  // Convenience: optional keys with defaults.
  double get_double(const std::string& key, double fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;

  SourceLocation where() const;
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  [[noreturn]] void fail(const std::string& problem) const;
  std::string describe_value() const;  // "got ..." text of this node
  // The yaml-cpp node, for readers that walk a document themselves (agents/config.cpp). A node
  // from load_file/load_string has passed the whole-document checks: size, syntax, every key a
  // name and given once, the alias-expanded size.
  const YAML::Node& yaml() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string key_path_;
};

}  // namespace docksim
