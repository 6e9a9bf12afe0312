// A mailbox that holds only the newest value: network threads put, the real-time loop takes.
//
// The taking side never blocks and never allocates (a triple buffer: the writer fills a spare slot
// and swaps it in with one atomic exchange; the reader swaps the newest slot out the same way).
// Writers are serialised among themselves by a mutex, which the reader never touches. A value put
// before the previous one was taken replaces it (counted as overwritten).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>

namespace kw {

template <typename T>
class LatestMailbox {
 public:
  // Stores `value` as the newest, replacing any value not yet taken. Called from any thread.
  void put(const T& value) {
    std::lock_guard<std::mutex> lock(writer_mutex_);
    slots_[back_] = value;
    const std::uint8_t previous = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    if (previous & kFresh) overwritten_.fetch_add(1, std::memory_order_relaxed);
    back_ = previous & kIndexMask;
  }

  // Copies the newest value into *out if one arrived since the last take; false otherwise (then
  // *out is untouched). Wait-free; call from one thread only (the real-time loop).
  bool take(T* out) {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndexMask;
    *out = slots_[front_];
    return true;
  }

  // values replaced by a newer one before the reader took them
  std::uint64_t overwritten() const { return overwritten_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint8_t kFresh = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;

  std::array<T, 3> slots_{};
  std::mutex writer_mutex_;
  std::uint8_t back_ = 0;                // the writer's slot (guarded by writer_mutex_)
  std::atomic<std::uint8_t> middle_{1};  // the slot between them, plus kFresh when unread
  std::uint8_t front_ = 2;               // the reader's slot
  std::atomic<std::uint64_t> overwritten_{0};
};

}  // namespace kw
