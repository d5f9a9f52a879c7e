#include "yaml_document.hpp"

#include <yaml.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mdock/util/fields.hpp"

namespace mdock::config {

namespace {

// Owns a libyaml parser and the event last taken from it.
class Parser {
 public:
  explicit Parser(const std::string& text) {
    yaml_parser_initialize(&parser_);
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
  }
  ~Parser() {
    if (has_event_) yaml_event_delete(&event_);
    yaml_parser_delete(&parser_);
  }
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;

  // The next event, or null with *error set.
  const yaml_event_t* Next(std::string* error) {
    if (has_event_) yaml_event_delete(&event_);
    has_event_ = yaml_parser_parse(&parser_, &event_) != 0;
    if (!has_event_) {
      const yaml_mark_t& m = parser_.problem_mark;
      *error = "YAML syntax error at line " + std::to_string(m.line + 1) + ": " +
               (parser_.problem != nullptr ? parser_.problem : "cannot be parsed") +
               (parser_.context != nullptr ? std::string(" ") + parser_.context : "");
      return nullptr;
    }
    return &event_;
  }

 private:
  yaml_parser_t parser_;
  yaml_event_t event_;
  bool has_event_ = false;
};

std::string ScalarText(const yaml_event_t& e) {
  return std::string(reinterpret_cast<const char*>(e.data.scalar.value), e.data.scalar.length);
}

// As yaml-cpp's Load: a plain ~, null, Null, NULL or nothing is a null node.
bool IsNullScalar(const yaml_event_t& e, const std::string& text) {
  return e.data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
         (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL");
}

const char* Anchor(const yaml_event_t& e) {
  const yaml_char_t* a = nullptr;
  if (e.type == YAML_SCALAR_EVENT) a = e.data.scalar.anchor;
  if (e.type == YAML_SEQUENCE_START_EVENT) a = e.data.sequence_start.anchor;
  if (e.type == YAML_MAPPING_START_EVENT) a = e.data.mapping_start.anchor;
  return reinterpret_cast<const char*>(a);
}

// A mapping with more keys than this takes its entries by force_insert (no look-up of the
// keys, which yaml-cpp does linearly); a smaller one, and every sequence, makes each entry
// in place, in the tree's own memory (yaml-cpp's nodes made apart are merged into it one
// by one, which costs more than libyaml's whole parse).
constexpr std::size_t kKeysLookedUp = 32;

// A sequence or mapping being filled, innermost last.
struct Open {
  YAML::Node node;
  bool mapping = false;
  std::string anchor;  // registered when it is complete
  std::size_t items = 0;
  bool have_key = false;
  bool key_repeated = false;
  std::string key;
  // A mapping's keys with the line of each: a list while short (most are: no allocation
  // per key), a map beyond.
  std::vector<std::pair<std::string, int>> few_key_lines;
  std::map<std::string, int> key_lines;
  // Made apart (the parent's mapping is large, or its key repeated): it goes into its
  // parent, then the innermost open collection again, under apart_key once complete.
  bool apart = false;
  std::string apart_key;
  bool apart_drop = false;  // the value of a repeated key: checked, then dropped
};

class Builder {
 public:
  Builder(std::string* error, std::vector<std::string>* repeated)
      : error_(error), repeated_(repeated) {}

  // A key of the innermost mapping; false when the key is not a scalar.
  bool Key(bool scalar, const std::string& text, int line) {
    Open& o = open_.back();
    if (!scalar) {
      *error_ = "line " + std::to_string(line) + ": a mapping's key must be a scalar";
      return false;
    }
    o.have_key = true;
    o.key = text;
    const int first_line = RecordKey(o, text, line);
    o.key_repeated = first_line != 0;
    if (o.key_repeated) {
      repeated_->push_back(util::JoinField(PathOf(open_.size() - 1), text) + ": repeated at line " +
                           std::to_string(line) + " (first at line " + std::to_string(first_line) +
                           ")");
    }
    return true;
  }

  bool ExpectsKey() const {
    return !open_.empty() && open_.back().mapping && !open_.back().have_key;
  }

  // A scalar (null when null_value) or an alias's node as the next value.
  void Value(const YAML::Node* alias, const std::string& text, bool null_value,
             const std::string& anchor, std::map<std::string, YAML::Node>& anchors) {
    if (open_.empty()) {
      root_ = alias != nullptr ? *alias : null_value ? YAML::Node() : YAML::Node(text);
      if (!anchor.empty()) anchors[anchor] = root_;
      return;
    }
    Open& o = open_.back();
    if (o.mapping && (o.key_repeated || o.items >= kKeysLookedUp)) {
      if (!o.key_repeated) {
        if (alias != nullptr) {
          o.node.force_insert(o.key, *alias);
        } else if (null_value) {
          o.node.force_insert(o.key, YAML::Null);
        } else {
          o.node.force_insert(o.key, text);
        }
      }
      // The anchor of a value made apart names a node of its own.
      if (!anchor.empty())
        anchors[anchor] = alias ? *alias : null_value ? YAML::Node() : YAML::Node(text);
      EndItem(o);
      return;
    }
    YAML::Node slot = o.mapping ? o.node[o.key] : o.node[o.items];
    if (alias != nullptr) {
      slot = *alias;
    } else if (null_value) {
      slot = YAML::Null;
    } else {
      slot = text;
    }
    if (!anchor.empty()) anchors[anchor] = slot;
    EndItem(o);
  }

  // A sequence or mapping begins as the next value.
  void Begin(bool mapping, const std::string& anchor) {
    Open c;
    c.mapping = mapping;
    c.anchor = anchor;
    const YAML::Node typed(mapping ? YAML::NodeType::Map : YAML::NodeType::Sequence);
    if (open_.empty()) {
      root_ = typed;
      c.node = root_;
    } else {
      Open& o = open_.back();
      if (o.mapping && (o.key_repeated || o.items >= kKeysLookedUp)) {
        c.node = typed;
        c.apart = true;
        c.apart_key = o.key;
        c.apart_drop = o.key_repeated;
      } else {
        c.node = o.mapping ? o.node[o.key] : o.node[o.items];
        c.node = typed;
      }
    }
    open_.push_back(std::move(c));
  }

  // The innermost collection is complete.
  void End(std::map<std::string, YAML::Node>& anchors) {
    Open done = std::move(open_.back());
    open_.pop_back();
    if (!done.anchor.empty()) anchors[done.anchor] = done.node;
    if (open_.empty()) return;
    Open& o = open_.back();
    if (done.apart && !done.apart_drop) o.node.force_insert(done.apart_key, done.node);
    EndItem(o);
  }

  std::size_t depth() const { return open_.size(); }
  YAML::Node root() const { return root_; }

 private:
  // The line where key first came in this mapping, recorded now if it is new (then 0).
  static int RecordKey(Open& o, const std::string& key, int line) {
    if (o.key_lines.empty()) {
      for (const auto& [k, first] : o.few_key_lines) {
        if (k == key) return first;
      }
      if (o.few_key_lines.size() < kKeysLookedUp) {
        o.few_key_lines.emplace_back(key, line);
        return 0;
      }
      for (auto& kl : o.few_key_lines) o.key_lines.emplace(std::move(kl));
      o.few_key_lines.clear();
    }
    const auto [it, inserted] = o.key_lines.emplace(key, line);
    return inserted ? 0 : it->second;
  }

  // Where open_[index] is in the document ("world.clutter[3]"): each collection still open
  // is at its parent's current key or item. Only made for an error.
  std::string PathOf(std::size_t index) const {
    std::string path;
    for (std::size_t i = 1; i <= index; ++i) {
      const Open& parent = open_[i - 1];
      path = parent.mapping ? util::JoinField(path, parent.key)
                            : path + "[" + std::to_string(parent.items) + "]";
    }
    return path;
  }

  static void EndItem(Open& o) {
    ++o.items;
    o.have_key = false;
  }

  std::string* error_;
  std::vector<std::string>* repeated_;
  std::vector<Open> open_;
  YAML::Node root_;
};

}  // namespace

YAML::Node ParseYamlText(const std::string& text, std::string* error,
                         std::vector<std::string>* repeated) {
  error->clear();
  Parser parser(text);
  Builder builder(error, repeated);
  std::map<std::string, YAML::Node> anchors;  // complete nodes only: no alias makes a cycle
  for (;;) {
    const yaml_event_t* e = parser.Next(error);
    if (e == nullptr) return YAML::Node();
    const int line = static_cast<int>(e->start_mark.line) + 1;
    switch (e->type) {
      case YAML_STREAM_END_EVENT:
      case YAML_DOCUMENT_END_EVENT:  // the first document only, as yaml-cpp's Load
        return builder.root();
      case YAML_SCALAR_EVENT: {
        const std::string value = ScalarText(*e);
        if (builder.ExpectsKey()) {
          if (!builder.Key(true, value, line)) return YAML::Node();
        } else {
          const char* a = Anchor(*e);
          builder.Value(nullptr, value, IsNullScalar(*e, value), a ? a : "", anchors);
        }
        break;
      }
      case YAML_ALIAS_EVENT: {
        const std::string name = reinterpret_cast<const char*>(e->data.alias.anchor);
        const auto it = anchors.find(name);
        if (it == anchors.end()) {
          *error = "line " + std::to_string(line) + ": alias *" + name +
                   " names no complete anchor before it";
          return YAML::Node();
        }
        if (builder.ExpectsKey()) {
          const bool scalar = it->second.IsScalar();
          if (!builder.Key(scalar, scalar ? it->second.Scalar() : "", line)) return YAML::Node();
        } else {
          const YAML::Node target = it->second;
          builder.Value(&target, "", false, "", anchors);
        }
        break;
      }
      case YAML_SEQUENCE_START_EVENT:
      case YAML_MAPPING_START_EVENT: {
        if (static_cast<int>(builder.depth()) >= kMaxYamlDepth) {
          *error = "line " + std::to_string(line) + ": nested deeper than " +
                   std::to_string(kMaxYamlDepth) + " levels";
          return YAML::Node();
        }
        if (builder.ExpectsKey()) {
          *error = "line " + std::to_string(line) + ": a mapping's key must be a scalar";
          return YAML::Node();
        }
        const char* a = Anchor(*e);
        builder.Begin(e->type == YAML_MAPPING_START_EVENT, a ? a : "");
        break;
      }
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: builder.End(anchors); break;
      default:  // stream and document starts
        break;
    }
  }
}

}  // namespace mdock::config
