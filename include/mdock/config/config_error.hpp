// The one error of the configuration loaders: a file that cannot be read or parsed, or
// whose values are invalid. what() is one line naming the file and every bad field.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mdock::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& source, const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

}  // namespace mdock::config
