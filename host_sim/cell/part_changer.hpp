// The host's part change between assemblies, as the operator of the real cell did it: on
// the learner's kStarted announcement the finished hole is taken away (the peg hangs free
// where the robot left it, so force/IO zeroes its sensor with no contact), and a new hole,
// with initial errors drawn from the cell's seed for that assembly (Θ clipped Gaussian,
// X up to half the clearance: plant initial_errors), is put under the peg once the peg is
// clear above the mouth, on its way to the start pose. A probe approach (the learner's
// `probe`) gets the same change with the errors its runner chose.
#pragma once

#include <cstdint>

#include "host_sim/plant/initial_errors.hpp"
#include "host_sim/plant/plant.hpp"

namespace mitpar::cell {

struct PartChange {
    std::uint64_t assembly = 0;  // the cell's count of assemblies started, 1-based
    plant::InitialErrors errors{};
};

class PartChanger {
  public:
    PartChanger(plant::Plant& plant, std::uint64_t seed) : plant_(plant), seed_(seed) {}

    // kStarted seen: removes the hole and draws the next errors.
    void begin_assembly();
    // A probe approach's kStarted: removes the hole; the next one has `errors`, not a draw
    // (and counts as no assembly).
    void begin_probe(const plant::InitialErrors& errors);
    // Presents the waiting hole if the peg is now clear of it; true when it did.
    bool present_if_clear();
    bool waiting() const { return waiting_; }
    std::uint64_t assemblies() const { return assemblies_; }
    const PartChange& current() const { return current_; }

  private:
    void change(const PartChange& next);

    plant::Plant& plant_;
    std::uint64_t seed_;
    std::uint64_t assemblies_ = 0;
    bool waiting_ = false;
    PartChange current_{};
};

}  // namespace mitpar::cell
