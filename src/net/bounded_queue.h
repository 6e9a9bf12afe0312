// A fixed-capacity first-in first-out queue between network threads (push) and the real-time loop
// (try_pop). Storage is allocated once; the loop's side never waits: if a pusher holds the lock
// at that instant, try_pop reports nothing and the loop looks again on its next tick.
#pragma once

#include <cstddef>
#include <mutex>
#include <utility>
#include <vector>

namespace kw {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : slots_(capacity > 0 ? capacity : 1) {}

  // Appends `value`; false (and nothing stored) when the queue is full. Called from any thread.
  bool push(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (size_ == slots_.size()) return false;
    slots_[(head_ + size_) % slots_.size()] = std::move(value);
    ++size_;
    return true;
  }

  // Moves the oldest value into *out; false if the queue is empty or busy at this instant.
  bool try_pop(T* out) {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || size_ == 0) return false;
    *out = std::move(slots_[head_]);
    head_ = (head_ + 1) % slots_.size();
    --size_;
    return true;
  }

  std::size_t capacity() const { return slots_.size(); }

 private:
  std::mutex mutex_;
  std::vector<T> slots_;
  std::size_t head_ = 0;  // index of the oldest value
  std::size_t size_ = 0;
};

}  // namespace kw
