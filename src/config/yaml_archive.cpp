#include "mdock/config/yaml_archive.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "mdock/util/printable.hpp"
#include "yaml_document.hpp"

namespace mdock::config {

namespace {
// The file's own text (keys, values) goes into the problems: one line whatever it holds.
std::vector<std::string> PrintableProblems(const std::vector<std::string>& problems) {
  std::vector<std::string> out;
  out.reserve(problems.size());
  for (const std::string& p : problems) out.push_back(util::Printable(p));
  return out;
}
}  // namespace

ConfigError::ConfigError(const std::string& source, const std::vector<std::string>& problems)
    : std::runtime_error(util::Printable(source) + ": " +
                         util::JoinProblems(PrintableProblems(problems))),
      problems_(PrintableProblems(problems)) {}

YAML::Node LoadYamlDocument(const std::string& yaml_text, const std::string& source_name) {
  std::string error;
  std::vector<std::string> repeated;
  const YAML::Node root = ParseYamlText(yaml_text, &error, &repeated);
  if (!error.empty()) throw ConfigError(source_name, {error});
  if (!root.IsNull() && !root.IsMap())
    throw ConfigError(source_name, {"top level: expected a mapping of sections"});
  if (!repeated.empty()) throw ConfigError(source_name, repeated);
  return root;
}

std::string ReadTextFile(const std::string& path) {
  // A configuration is a small regular file: a device (/dev/zero) or a fifo would be read
  // for ever, a huge file parsed for minutes.
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path, {"is a directory, not a file"});
  if (!std::filesystem::exists(path, ec)) throw ConfigError(path, {"cannot open the file"});
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path, {"is not a regular file"});
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxBytes) {
    throw ConfigError(path,
                      {"is " + std::to_string(size) + " bytes; a configuration file is at most " +
                       std::to_string(kMaxBytes) + " bytes"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, {"cannot open the file"});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void YamlReader::ParseScalar(const std::string& text, const std::string& path, bool& value) {
  if (!YAML::convert<bool>::decode(YAML::Node(text), value)) {
    problems_.push_back(path + ": expected true or false, got '" + text + "'");
  }
}

void YamlReader::ParseScalar(const std::string& text, const std::string& path, int& value) {
  long long parsed = 0;
  std::size_t used = 0;
  try {
    parsed = std::stoll(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    problems_.push_back(path + ": expected an integer, got '" + text + "'");
  } else if (parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max()) {
    problems_.push_back(path + ": integer out of range, got '" + text + "'");
  } else {
    value = static_cast<int>(parsed);
  }
}

void YamlReader::ParseScalar(const std::string& text, const std::string& path, double& value) {
  double parsed = 0;
  std::size_t used = 0;
  try {
    parsed = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(parsed)) {
    problems_.push_back(path + ": expected a finite number, got '" + text + "'");
  } else {
    value = parsed;
  }
}

void YamlReader::ParseScalar(const std::string& text, const std::string&, std::string& value) {
  value = text;
}

std::string YamlWriter::FormatDouble(double value, int digits) {
  char buffer[64];
  if (digits > 0) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    return buffer;
  }
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace mdock::config
