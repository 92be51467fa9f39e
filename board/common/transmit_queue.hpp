// A fixed-capacity first-in first-out queue of characters waiting for a transmitter:
// what does not fit is refused, never overwritten, and the caller counts it.
#pragma once

#include <cstddef>

namespace mitpar::board {

template <std::size_t Capacity>
class TransmitQueue {
    static_assert(Capacity > 0);

  public:
    static constexpr std::size_t kCapacity = Capacity;

    // Appends up to `length` characters; returns how many fitted.
    std::size_t push(const char* text, std::size_t length) {
        const std::size_t taken = length < room() ? length : room();
        for (std::size_t i = 0; i < taken; ++i) {
            buffer_[(head_ + size_ + i) % Capacity] = text[i];
        }
        size_ += taken;
        return taken;
    }
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    std::size_t room() const { return Capacity - size_; }
    // The oldest character; only when not empty().
    char front() const { return buffer_[head_]; }
    void pop() {
        head_ = (head_ + 1) % Capacity;
        --size_;
    }

  private:
    char buffer_[Capacity] = {};
    std::size_t head_ = 0;
    std::size_t size_ = 0;
};

}  // namespace mitpar::board
