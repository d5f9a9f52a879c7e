// Deliberately bad (make embedded checks that the link check refuses it): a per-frame
// function that allocates.
#include <vector>

std::vector<int>* g_rows = nullptr;

__attribute__((noinline)) void ProcessRow(int v) { g_rows->push_back(v); }  // may grow

extern "C" int FirmwareMain() {
  static std::vector<int> rows;
  g_rows = &rows;
  for (int v = 0; v < 4; ++v) ProcessRow(v);
  return static_cast<int>(rows.size()) == 4 ? 0 : 1;
}
