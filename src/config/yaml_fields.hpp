// Private: reading typed fields from YAML while collecting every problem, so that one
// message can name all bad fields of a file. Shared by every config loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace mdock::config {

class FieldReader {
 public:
  // Reads key into value if present; records a problem for a wrong type.
  template <class T>
  void Read(const YAML::Node& node, const std::string& prefix, const std::string& key, T& value) {
    Known(prefix, key);
    const YAML::Node field = node[key];
    if (!field) return;
    const std::string name = Join(prefix, key);
    if (!field.IsScalar()) {
      problems_.push_back(name + ": expected a scalar value");
      return;
    }
    const std::string text = field.Scalar();
    if constexpr (std::is_same_v<T, bool>) {
      if (!YAML::convert<bool>::decode(field, value)) {
        problems_.push_back(name + ": expected true or false, got '" + text + "'");
      }
    } else if constexpr (std::is_integral_v<T>) {
      long long parsed = 0;
      std::size_t used = 0;
      try {
        parsed = std::stoll(text, &used);
      } catch (...) {
        used = 0;
      }
      if (used == 0 || used != text.size()) {
        problems_.push_back(name + ": expected an integer, got '" + text + "'");
      } else if (parsed < std::numeric_limits<T>::min() || parsed > std::numeric_limits<T>::max()) {
        problems_.push_back(name + ": integer out of range, got '" + text + "'");
      } else {
        value = static_cast<T>(parsed);
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      double parsed = 0;
      std::size_t used = 0;
      try {
        parsed = std::stod(text, &used);
      } catch (...) {
        used = 0;
      }
      if (used == 0 || used != text.size() || !std::isfinite(parsed)) {
        problems_.push_back(name + ": expected a finite number, got '" + text + "'");
      } else {
        value = static_cast<T>(parsed);
      }
    } else {
      value = text;
    }
  }

  // Calls body(section node, "name") if the top-level section exists and is a mapping.
  void Section(const YAML::Node& parent, const std::string& name,
               const std::function<void(const YAML::Node&, const std::string&)>& body) {
    Subsection(parent, "", name, body);
  }

  // Marks a key as known without reading it (another loader reads it).
  void Skip(const YAML::Node& parent, const std::string& key) {
    (void)parent;
    Known("", key);
  }

  // Reads a sequence of scalars into values (numbers, for colours and lists).
  template <class T>
  void ReadList(const YAML::Node& node, const std::string& prefix, const std::string& key,
                std::vector<T>& values) {
    Known(prefix, key);
    const YAML::Node field = node[key];
    if (!field) return;
    const std::string name = Join(prefix, key);
    if (!field.IsSequence()) {
      problems_.push_back(name + ": expected a list");
      return;
    }
    std::vector<T> parsed(field.size());
    for (std::size_t i = 0; i < field.size(); ++i) {
      YAML::Node wrapper;
      wrapper["v"] = field[i];
      const std::size_t before = problems_.size();
      Read(wrapper, name + "[" + std::to_string(i) + "]", "v", parsed[i]);
      if (problems_.size() != before) {
        // Name the element, not the wrapper key.
        std::string& p = problems_.back();
        const std::string wrapped = name + "[" + std::to_string(i) + "].v";
        if (p.rfind(wrapped, 0) == 0) p = name + "[" + std::to_string(i) + "]" + p.substr(wrapped.size());
        return;
      }
    }
    values = std::move(parsed);
  }

  // Calls body(element, "prefix[i]") for each mapping of a sequence, rejecting unknown keys.
  void Sequence(const YAML::Node& node, const std::string& prefix, const std::string& key,
                const std::function<void(const YAML::Node&, const std::string&)>& body) {
    Known(prefix, key);
    const YAML::Node field = node[key];
    if (!field || field.IsNull()) return;
    const std::string name = Join(prefix, key);
    if (!field.IsSequence()) {
      problems_.push_back(name + ": expected a list");
      return;
    }
    for (std::size_t i = 0; i < field.size(); ++i) {
      const std::string element = name + "[" + std::to_string(i) + "]";
      if (!field[i].IsMap()) {
        problems_.push_back(element + ": expected a mapping");
        continue;
      }
      body(field[i], element);
      RejectUnknown(field[i], element);
    }
  }

  // Like Section, for a mapping nested in another one.
  void Subsection(const YAML::Node& parent, const std::string& prefix, const std::string& name,
                  const std::function<void(const YAML::Node&, const std::string&)>& body) {
    Known(prefix, name);
    const YAML::Node node = parent[name];
    if (!node || node.IsNull()) return;
    const std::string full = Join(prefix, name);
    if (!node.IsMap()) {
      problems_.push_back(full + ": expected a mapping");
      return;
    }
    body(node, full);
    RejectUnknown(node, full);
  }

  void AddProblem(std::string problem) { problems_.push_back(std::move(problem)); }

  // Records every key of node not read through Read/Section under this prefix.
  void RejectUnknown(const YAML::Node& node, const std::string& prefix) {
    if (!node.IsMap()) return;
    const std::set<std::string>& known = known_[prefix];
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (!known.count(key)) problems_.push_back(Join(prefix, key) + ": unknown key");
    }
  }

  const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string Join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  }
  void Known(const std::string& prefix, const std::string& key) { known_[prefix].insert(key); }

  std::map<std::string, std::set<std::string>> known_;
  std::vector<std::string> problems_;
};

}  // namespace mdock::config
