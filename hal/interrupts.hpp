// Interrupt masking. Critical sections are short and never span a bus wait.
#pragma once

#include <cstdint>

namespace mitpar::hal {

class InterruptControl {
  public:
    // Masks interrupts and returns the previous mask for restore().
    virtual std::uint32_t disable() = 0;
    virtual void restore(std::uint32_t previous) = 0;

  protected:
    ~InterruptControl() = default;
};

class CriticalSection {
  public:
    explicit CriticalSection(InterruptControl& control)
        : control_(control), previous_(control.disable()) {}
    ~CriticalSection() { control_.restore(previous_); }
    CriticalSection(const CriticalSection&) = delete;
    CriticalSection& operator=(const CriticalSection&) = delete;

  private:
    InterruptControl& control_;
    std::uint32_t previous_;
};

}  // namespace mitpar::hal
