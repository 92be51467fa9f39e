#pragma once
// The force/IO image's reading of the plant's JR3, for host tools that run before (or
// without) the force/IO image: the words go through the firmware's own stream decoder and
// decoupling (firmware/force_io), so nothing here redefines the stream. The offsets are a
// plain tare, the mean of a no-contact period (thesis §3.1.3).

#include <span>

#include "firmware/force_io/decoupling.hpp"
#include "firmware/force_io/jr3_stream.hpp"
#include "host_sim/plant/jr3_sensor.hpp"

namespace mitpar::plant {

class Jr3Reader {
  public:
    explicit Jr3Reader(const Jr3Params& params) : calibration_(params.calibration()) {}

    // Feeds words; true when at least one complete sample arrived.
    bool read(std::span<const std::uint16_t> words);
    const firmware::force_io::RawCounts& raw() const { return decoder_.sample(); }
    const firmware::force_io::Jr3StreamCounters& counters() const { return decoder_.counters(); }
    // Decoupled forces and moments of the latest sample, before and after the tare.
    Wrench6 untared() const;
    Wrench6 wrench() const;
    void tare(const Wrench6& untared_mean) { tare_ = untared_mean; }

  private:
    firmware::force_io::Jr3Calibration calibration_;
    firmware::force_io::Jr3Decoder decoder_{};
    Wrench6 tare_{};
};

}  // namespace mitpar::plant
