// A fuzz input read front to back: the first bytes choose what a target does, the rest are
// its data. Past the end every read gives zeros, so any input, even an empty one, is valid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace mdock::fuzz {

// A property the target checks failed: one line, then abort (libFuzzer keeps the input).
[[noreturn]] inline void Fail(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}
inline void Check(bool ok, const char* what) {
  if (!ok) Fail(what);
}
// A message a user reads must be one line: else it fails, printing the message escaped.
inline void CheckOneLine(const std::string& message, const char* what) {
  if (message.find_first_of("\n\r") == std::string::npos) return;
  std::string escaped;
  for (char c : message)
    escaped += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : std::string(1, c);
  std::fprintf(stderr, "fuzz: %s: %s\n", what, escaped.c_str());
  std::abort();
}

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t U16() { return static_cast<std::uint16_t>(Byte() | Byte() << 8); }
  std::uint32_t U32() { return U16() | static_cast<std::uint32_t>(U16()) << 16; }
  std::uint64_t U64() { return U32() | static_cast<std::uint64_t>(U32()) << 32; }
  // Any bit pattern: NaN, infinities, subnormals and huge values included.
  double Double() {
    const std::uint64_t bits = U64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  // Mostly a plain value in [-range, range], sometimes any bit pattern.
  double Number(double range) {
    const std::uint8_t kind = Byte();
    if (kind < 32) return Double();
    return (static_cast<double>(U32()) / 4294967295.0 * 2.0 - 1.0) * range;
  }
  const std::uint8_t* rest() const { return data_ + pos_; }
  std::size_t rest_size() const { return size_ - pos_; }
  std::string RestAsString() const {
    return std::string(reinterpret_cast<const char*>(rest()), rest_size());
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace mdock::fuzz
