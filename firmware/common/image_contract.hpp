// The image contract: what a firmware image class offers the two things that run it, the
// board's start-up (board_image.hpp) and the host's scheduler
// (host_sim/engine/image_runner.hpp). An image is built on its hal/platform.hpp bundle
// and has
//   hal::Status start()              its initialisation, once, before the tick starts
//   hal::Microseconds tick_period()  0: the image takes no tick
//   void on_tick()                   the PeriodicTick handler (interrupt context)
//   void on_doorbell()               the mailbox handler (interrupt context)
//   void run_background_once()       one pass of its background loop; must return
// and, for the board,
//   bool exit_requested() const      the console asked to leave for the monitor
// Optional:
//   std::uint64_t progress() const   anything that grows while the image does useful
//                                    work (the host watchdog's evidence of life; without
//                                    it the host counts the calls it made)
//   void stop()                      after the board's loop, interrupts masked and the
//                                    tick stopped: the image's own safe state
// Each image states that it meets the contract (a static_assert beside its class).
#pragma once

#include <concepts>

#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware {

// What both runners call.
template <typename Image>
concept RunnableImage = requires(Image& image) {
    { image.start() } -> std::same_as<hal::Status>;
    { image.tick_period() } -> std::convertible_to<hal::Microseconds>;
    image.on_tick();
    image.on_doorbell();
    image.run_background_once();
};

// What the board's start-up runs: it leaves for the monitor when the image asks.
template <typename Image>
concept BoardImage = RunnableImage<Image> && requires(const Image& image) {
    { image.exit_requested() } -> std::same_as<bool>;
};

}  // namespace mitpar::firmware
