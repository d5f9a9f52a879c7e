// YAML text into yaml-cpp's node tree by libyaml's parser (private to mdock::config).
// libyaml's scanner is C and several times faster than yaml-cpp's on large files (a world
// file with 20,000 clutter boxes, 2.3 MB: yaml-cpp's Load alone took over a second); the
// rest of the configuration reads the tree as yaml-cpp's Load would have built it: plain
// null-like scalars (~, null, empty) as null nodes, aliases as the anchored node itself.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace mdock::config {

// Deeper than this, a document is refused: every reader of the tree recurses.
inline constexpr int kMaxYamlDepth = 64;

// The first document of the text (null when there is none). A syntax error, an alias to
// no complete anchor, a key that is not a scalar or nesting beyond kMaxYamlDepth go to
// *error (one line, with the line number) and give a null node; a key repeated in a
// mapping goes to *repeated ("path.key: repeated at line L (first at line F)").
YAML::Node ParseYamlText(const std::string& text, std::string* error,
                         std::vector<std::string>* repeated);

}  // namespace mdock::config
