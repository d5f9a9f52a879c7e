// Bad configuration, reported the one way a build allows: an exception where C++
// exceptions are on (the host, Linux boards), the firmware's fatal handler where they are
// off (-fno-exceptions: a Cortex-M build prints the message and stops with exit code 2).
#pragma once

#include <string>

namespace mdock::util {

// Throws std::invalid_argument(message); without exceptions, calls FatalHandler.
[[noreturn]] void FailInvalidArgument(const std::string& message);

// What a build without exceptions does with a bad configuration: print the message and
// stop. The default prints nothing and aborts; a firmware sets its own at start-up.
using FatalHandler = void (*)(const char* message);
void SetFatalHandler(FatalHandler handler);

}  // namespace mdock::util
