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

  // Calls body(section node, "name") if the section exists and is a mapping.
  void Section(const YAML::Node& parent, const std::string& name,
               const std::function<void(const YAML::Node&, const std::string&)>& body) {
    Known("", name);
    const YAML::Node node = parent[name];
    if (!node || node.IsNull()) return;
    if (!node.IsMap()) {
      problems_.push_back(name + ": expected a mapping");
      return;
    }
    body(node, name);
    RejectUnknown(node, name);
  }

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
