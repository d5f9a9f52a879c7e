// A vector whose capacity is set once (at start-up) and never grows: push_back into a
// full one says so instead of allocating, so that code run per frame has no path to the
// heap at all (the firmware's link check proves it from the call graph).
#pragma once

#include <cstddef>
#include <memory>
#include <utility>

namespace mdock::util {

template <class T>
class FixedVector {
 public:
  FixedVector() = default;
  FixedVector(FixedVector&& other) noexcept { *this = std::move(other); }
  FixedVector& operator=(FixedVector&& other) noexcept {
    owned_ = std::move(other.owned_);
    data_ = std::exchange(other.data_, nullptr);
    capacity_ = std::exchange(other.capacity_, 0);
    size_ = std::exchange(other.size_, 0);
    return *this;
  }

  // Allocates room for `capacity` elements, and empties it: start-up only.
  void Reserve(std::size_t capacity) {
    owned_ = std::make_unique<T[]>(capacity);
    data_ = owned_.get();
    capacity_ = capacity;
    size_ = 0;
  }
  // Uses `capacity` elements of storage owned elsewhere (it must outlive this vector and
  // hold nothing else while this one is in use), and empties it: two buffers that are
  // never needed at once can share memory.
  void Use(T* storage, std::size_t capacity) {
    owned_.reset();
    data_ = storage;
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
  T* data() { return data_; }
  const T* data() const { return data_; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  std::unique_ptr<T[]> owned_;
  T* data_ = nullptr;
  std::size_t capacity_ = 0, size_ = 0;
};

}  // namespace mdock::util
