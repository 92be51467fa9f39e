// The memory board as the table store sees it: aligned 32-bit words, no read-modify-write.
// An interface (not hal::SharedWindow itself) so that a test can stand between the store
// and the memory and cut a save short after any byte.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/shared_window.hpp"

namespace mitpar::firmware::learner {

class WordStore {
  public:
    virtual std::size_t word_count() const = 0;
    virtual std::uint32_t load(std::size_t index) const = 0;
    virtual void store(std::size_t index, std::uint32_t value) = 0;

  protected:
    ~WordStore() = default;
};

class SharedWindowStore final : public WordStore {
  public:
    explicit SharedWindowStore(hal::SharedWindow window) : window_(window) {}
    std::size_t word_count() const override { return window_.word_count; }
    std::uint32_t load(std::size_t index) const override { return window_.load(index); }
    void store(std::size_t index, std::uint32_t value) override { window_.store(index, value); }

  private:
    hal::SharedWindow window_;
};

}  // namespace mitpar::firmware::learner
