// Deliberately bad (make embedded checks that the link check refuses it): exception code
// (built with -fexceptions) in the image.
#include <stdexcept>

volatile int g_input = 1;  // not known to the compiler: the throw stays

int Parse(int x) {
  if (x < 0) throw std::invalid_argument("negative");
  return x;
}

extern "C" int FirmwareMain() {
  try {
    return Parse(g_input) - 1;
  } catch (const std::exception&) {
    return 1;
  }
}
