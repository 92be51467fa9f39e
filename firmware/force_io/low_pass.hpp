// First-order low-pass per axis, y += alpha (x - y); alpha 1 passes the input through.
// The JR3 box already filters at 163 Hz; this one only quietens what the settle detector
// and the console see. The first sample after reset() primes it.
#pragma once

#include "firmware/force_io/wrench.hpp"

namespace mitpar::firmware::force_io {

class LowPass {
  public:
    void set_alpha(float alpha) { alpha_ = alpha; }
    void reset() { primed_ = false; }

    const Wrench& update(const Wrench& input) {
        if (!primed_) {
            output_ = input;
            primed_ = true;
            return output_;
        }
        for (std::size_t i = 0; i < kWrenchComponents; ++i) {
            output_[i] += alpha_ * (input[i] - output_[i]);
        }
        return output_;
    }

    const Wrench& output() const { return output_; }

  private:
    float alpha_ = 1.0F;
    bool primed_ = false;
    Wrench output_{};
};

}  // namespace mitpar::firmware::force_io
