// A vector whose capacity is set once (at start-up) and never grows: push_back into a
// full one says so instead of allocating, so that code run per frame has no path to the
// heap at all (the firmware's link check proves it from the call graph).
#pragma once

#include <cstddef>
#include <memory>

namespace mdock::util {

template <class T>
class FixedVector {
 public:
  // Allocates room for `capacity` elements, and empties it: start-up only.
  void Reserve(std::size_t capacity) {
    data_ = std::make_unique<T[]>(capacity);
    capacity_ = capacity;
    size_ = 0;
  }
  // False (and nothing stored) when full.
  bool push_back(const T& value) {
    if (size_ == capacity_) return false;
    data_[size_++] = value;
    return true;
  }
  void clear() { size_ = 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T& back() { return data_[size_ - 1]; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T* begin() { return data_.get(); }
  T* end() { return data_.get() + size_; }
  const T* begin() const { return data_.get(); }
  const T* end() const { return data_.get() + size_; }

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0, size_ = 0;
};

}  // namespace mdock::util
