// The YAML side of the configuration structs' one description (util/fields.hpp): a reader
// that collects every problem of a file (a wrong type, an unknown key, a repeated key with
// its line) so that one message names them all, and a writer whose output reads back to the
// same values. Shared by every loader: the system file, the robots', the simulator's world.
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "mdock/config/config_error.hpp"
#include "mdock/util/fields.hpp"

namespace mdock::config {

// Parses YAML text whose top level is a mapping (or empty). Throws ConfigError naming the
// source for a syntax error, another top level, or a key repeated in a mapping (with both
// lines).
YAML::Node LoadYamlDocument(const std::string& yaml_text, const std::string& source_name);

// The whole file; throws ConfigError naming it when it cannot be opened.
std::string ReadTextFile(const std::string& path);

// Reads one mapping of a file into a struct's fields. Missing keys keep their values (the
// defaults); every problem is appended, naming the field by its path.
class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string prefix, std::vector<std::string>& problems)
      : node_(node), prefix_(std::move(prefix)), problems_(problems) {}

  template <class T>
  void Field(const char* name, T& value, const util::Range& range = {}) {
    known_.insert(name);
    const YAML::Node field = node_[name];
    if (!field) {
      if (range.required) problems_.push_back(util::JoinField(prefix_, name) + ": missing");
      return;
    }
    ReadValue(field, util::JoinField(prefix_, name), value);
  }

  template <class S>
  void Section(const char* name, S&& section) {
    std::string path;
    const YAML::Node node = MappingAt(name, &path);
    if (node) ReadMapping(node, path, section, problems_);
  }

  // A list of mappings; when the key is given, its elements replace the defaults.
  template <class T>
  void List(const char* name, std::vector<T>& items) {
    known_.insert(name);
    const YAML::Node node = node_[name];
    if (!node) return;
    const std::string path = util::JoinField(prefix_, name);
    if (node.IsNull()) {
      items.clear();
      return;
    }
    if (!node.IsSequence()) {
      problems_.push_back(path + ": expected a list");
      return;
    }
    std::vector<T> read;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string element = path + "[" + std::to_string(i) + "]";
      if (!node[i].IsMap()) {
        problems_.push_back(element + ": expected a mapping");
        continue;
      }
      T item{};
      ReadMapping(node[i], element, item, problems_);
      read.push_back(item);
    }
    items = std::move(read);
  }

  // Named mappings; a name not yet present starts from make_default(name).
  template <class T, class MakeDefault>
  void Map(const char* name, std::map<std::string, T>& items, const MakeDefault& make_default) {
    std::string path;
    const YAML::Node node = MappingAt(name, &path);
    if (!node) return;
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const std::string element = util::JoinField(path, key);
      if (!kv.second.IsMap()) {
        problems_.push_back(element + ": expected a mapping");
        continue;
      }
      auto it = items.find(key);
      if (it == items.end()) it = items.emplace(key, make_default(key)).first;
      ReadMapping(kv.second, element, it->second, problems_);
    }
  }

  // A key that belongs to another reader (another program's section): accepted unread.
  void Skip(const char* name) { known_.insert(name); }

  // One problem for every key of the mapping that no field, section or skip named (they are
  // usually typos).
  void RejectUnknown() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (!known_.count(key)) problems_.push_back(util::JoinField(prefix_, key) + ": unknown key");
    }
  }

  // Reads a mapping into fields and rejects its unknown keys.
  template <class S>
  static void ReadMapping(const YAML::Node& node, const std::string& path, S& fields,
                          std::vector<std::string>& problems) {
    YamlReader reader(node, path, problems);
    util::VisitFields(fields, reader);
    reader.RejectUnknown();
  }

 private:
  // The mapping given under name; undefined when there is none, or when it is not a
  // mapping (a problem).
  YAML::Node MappingAt(const char* name, std::string* path) {
    known_.insert(name);
    const YAML::Node node = node_[name];
    *path = util::JoinField(prefix_, name);
    if (!node || node.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    if (node.IsMap()) return node;
    problems_.push_back(*path + ": expected a mapping");
    return YAML::Node(YAML::NodeType::Undefined);
  }

  template <class T>
  void ReadValue(const YAML::Node& field, const std::string& path, T& value) {
    if constexpr (std::is_same_v<T, std::array<int, 3>>) {
      if (!field.IsSequence() || field.size() != value.size()) {
        problems_.push_back(path + ": expected a list of " + std::to_string(value.size()) +
                            " integers");
        return;
      }
      std::array<int, 3> read = value;
      for (std::size_t i = 0; i < read.size(); ++i) {
        const std::size_t before = problems_.size();
        ReadValue(field[i], path + "[" + std::to_string(i) + "]", read[i]);
        if (problems_.size() != before) return;
      }
      value = read;
    } else {
      if (!field.IsScalar()) {
        problems_.push_back(path + ": expected a scalar value");
        return;
      }
      ParseScalar(field.Scalar(), path, value);
    }
  }

  void ParseScalar(const std::string& text, const std::string& path, bool& value);
  void ParseScalar(const std::string& text, const std::string& path, int& value);
  void ParseScalar(const std::string& text, const std::string& path, double& value);
  void ParseScalar(const std::string& text, const std::string& path, std::string& value);

  const YAML::Node& node_;
  std::string prefix_;
  std::vector<std::string>& problems_;
  std::set<std::string> known_;
};

// Writes a struct's fields as a YAML mapping, numbers in the shortest form that reads back
// to the same value (or to significant_digits, for measurements); a NaN double is a value
// not given, and left out.
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out, int significant_digits = 0)
      : out_(out), significant_digits_(significant_digits) {}

  template <class T>
  void Field(const char* name, const T& value, const util::Range& = {}) {
    if constexpr (std::is_same_v<T, double>) {
      if (std::isnan(value)) return;
    }
    out_ << YAML::Key << name << YAML::Value;
    if constexpr (std::is_same_v<T, std::array<int, 3>>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (int v : value) out_ << v;
      out_ << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (value ? "true" : "false");
    } else if constexpr (std::is_same_v<T, double>) {
      out_ << FormatDouble(value, significant_digits_);
    } else if constexpr (std::is_same_v<T, std::string>) {
      out_ << YAML::DoubleQuoted << value;  // text stays text, whatever it looks like
    } else {
      out_ << value;
    }
  }
  template <class S>
  void Section(const char* name, S&& section) {
    out_ << YAML::Key << name << YAML::Value << YAML::BeginMap;
    util::VisitFields(section, *this);
    out_ << YAML::EndMap;
  }
  template <class T>
  void List(const char* name, std::vector<T>& items) {
    out_ << YAML::Key << name << YAML::Value << YAML::BeginSeq;
    for (T& item : items) {
      if (significant_digits_ > 0) out_ << YAML::Flow;  // a table of measurements: a row each
      out_ << YAML::BeginMap;
      util::VisitFields(item, *this);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  template <class T, class MakeDefault>
  void Map(const char* name, std::map<std::string, T>& items, const MakeDefault&) {
    out_ << YAML::Key << name << YAML::Value << YAML::BeginMap;
    for (auto& [key, item] : items) Section(key.c_str(), item);
    out_ << YAML::EndMap;
  }
  void Skip(const char*) {}

  // The shortest decimal text that reads back as exactly value, or (digits > 0) value to
  // that many significant digits (as printf's %g).
  static std::string FormatDouble(double value, int digits = 0);

 private:
  YAML::Emitter& out_;
  int significant_digits_;
};

// The fields as one YAML document (a mapping).
template <class S>
std::string WriteYaml(S& fields, int significant_digits = 0) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  YamlWriter writer(out, significant_digits);
  util::VisitFields(fields, writer);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mdock::config
