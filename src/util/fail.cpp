#include "mdock/util/fail.hpp"

#include <cstdlib>
#if defined(__cpp_exceptions)
#include <stdexcept>
#endif

namespace mdock::util {

namespace {
FatalHandler g_fatal_handler = nullptr;
}

void SetFatalHandler(FatalHandler handler) { g_fatal_handler = handler; }

void FailInvalidArgument(const std::string& message) {
#if defined(__cpp_exceptions)
  throw std::invalid_argument(message);
#else
  if (g_fatal_handler != nullptr) g_fatal_handler(message.c_str());
  std::abort();
#endif
}

}  // namespace mdock::util
