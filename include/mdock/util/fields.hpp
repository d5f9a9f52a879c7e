// One description per configuration struct, in the spirit of Drake's Serialize(Archive*):
// each struct lists its fields once, with their ranges, in
//
//   template <class Archive> void Serialize(Archive& a) {
//     a.Field("tilt_deg", tilt_deg, util::In(0, 90, util::Bound::kOpen, util::Bound::kOpen));
//     a.Section("timeouts", timeouts);  // a struct with its own Serialize, or a lambda
//   }
//
// and that one list drives reading (config::YamlReader), writing (config::YamlWriter) and
// validating (FieldValidator, here: the core needs no YAML), so that the field list, the
// file and the error messages cannot drift apart. Archives offer Field (with or without a
// Range), Section, List (a vector of structs), Map (named structs) and Skip (a key that
// another program's reader owns).
#pragma once

#include <array>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mdock/util/range_check.hpp"

namespace mdock::util {

// Where a field's value may lie; any value when unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  Bound low = Bound::kClosed;
  Bound high = Bound::kClosed;
  bool bounded = false;
  bool required = false;  // a file must give it (there is no default)
  // A text field's allowed values (static storage), any when none: plain pointers, so that
  // a Range stays trivially destructible (no code at every field of every Serialize).
  const char* const* choices = nullptr;
  int num_choices = 0;
};
inline Range In(double lo, double hi, Bound low = Bound::kClosed, Bound high = Bound::kClosed) {
  return {lo, hi, low, high, true, false, nullptr, 0};
}
// A text field that must be one of `choices` (an array of static storage).
template <std::size_t N>
Range OneOf(const char* const (&choices)[N]) {
  Range range;
  range.choices = choices;
  range.num_choices = static_cast<int>(N);
  return range;
}
inline Range Required(Range range = {}) {
  range.required = true;
  return range;
}

// Calls fields.Serialize(a), or fields(a) for a lambda.
template <class Fields, class Archive>
void VisitFields(Fields& fields, Archive& a) {
  if constexpr (std::is_invocable_v<Fields&, Archive&>) {
    fields(a);
  } else {
    fields.Serialize(a);
  }
}

inline std::string JoinField(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// Checks every field against its range; one message per problem, naming the field by its
// path ("control.child.timeouts.linking_s: must be in (0, 100000], got -1").
class FieldValidator {
 public:
  FieldValidator(std::vector<std::string>& problems, std::string prefix)
      : problems_(problems), prefix_(std::move(prefix)) {}

  template <class T>
  void Field(const char* name, const T& value, const Range& range = {}) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (range.bounded) {
        CheckRange(problems_, JoinField(prefix_, name), static_cast<double>(value), range.lo,
                   range.hi, range.low, range.high);
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      bool allowed = range.num_choices == 0;
      for (int i = 0; i < range.num_choices && !allowed; ++i) allowed = value == range.choices[i];
      if (!allowed) {
        std::string list;
        for (int i = 0; i < range.num_choices; ++i) {
          list += std::string(i ? ", " : "") + range.choices[i];
        }
        problems_.push_back(JoinField(prefix_, name) + ": must be one of " + list + ", got '" +
                            value + "'");
      }
    } else if constexpr (std::is_same_v<T, std::array<int, 3>>) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (range.bounded) {
          CheckRange(problems_, JoinField(prefix_, name) + "[" + std::to_string(i) + "]", value[i],
                     range.lo, range.hi, range.low, range.high);
        }
      }
    }
  }
  template <class S>
  void Section(const char* name, S&& section) {
    FieldValidator sub(problems_, JoinField(prefix_, name));
    VisitFields(section, sub);
  }
  template <class T>
  void List(const char* name, std::vector<T>& items) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      FieldValidator sub(problems_, JoinField(prefix_, name) + "[" + std::to_string(i) + "]");
      VisitFields(items[i], sub);
    }
  }
  template <class T, class MakeDefault>
  void Map(const char* name, std::map<std::string, T>& items, const MakeDefault&) {
    for (auto& [key, item] : items) {
      FieldValidator sub(problems_, JoinField(JoinField(prefix_, name), key));
      VisitFields(item, sub);
    }
  }
  // A key another reader owns: nothing to check here.
  void Skip(const char*) {}

 private:
  std::vector<std::string>& problems_;
  std::string prefix_;
};

// Every range problem of the fields, named under prefix.
template <class Fields>
std::vector<std::string> ValidateFields(const Fields& fields, const std::string& prefix = "") {
  std::vector<std::string> problems;
  FieldValidator v(problems, prefix);
  VisitFields(const_cast<Fields&>(fields), v);  // the validator only reads
  return problems;
}

}  // namespace mdock::util
