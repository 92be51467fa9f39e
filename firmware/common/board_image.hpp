// How an image runs on its board, from the firmware_main the board start-up calls
// (hal/boot_info.hpp): the platform the board built (hal/board_platforms.hpp), the
// banner, the image on it in static storage, then its start, its tick and doorbell
// handlers and its background loop until the console's `exit`.
// The image meets image_contract.hpp's BoardImage; host_sim/engine/image_runner.hpp runs
// the same contract on the host's scheduler.
// The image returns to the monitor masked: its board's safe-state hook runs on the way
// (board start-up), so nothing of the board interrupts the monitor.
#pragma once

#include <new>

#include "firmware/common/banner.hpp"
#include "firmware/common/image_contract.hpp"
#include "firmware/common/integer_printf.hpp"
#include "hal/boot_info.hpp"
#include "hal/platform.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware {

inline hal::PeriodicTick* tick_of(hal::ServoPlatform& platform) {
    return &platform.tick;
}
inline hal::PeriodicTick* tick_of(hal::ForceIoPlatform& platform) {
    return &platform.tick;
}
inline hal::PeriodicTick* tick_of(hal::LearnerPlatform&) {
    return nullptr;
}

// 0 after `exit`; 1 when the image could not start (it says why on the console).
template <BoardImage Image>
int run_on_board(const char* name, Image& image, hal::ProcessorPlatform& platform,
                 hal::PeriodicTick* tick) {
    platform.mailbox.on_doorbell([](void* i) { static_cast<Image*>(i)->on_doorbell(); }, &image);
    hal::Status status = image.start();
    const hal::Microseconds period = image.tick_period();
    if (status == hal::Status::kOk && period != 0) {
        status = tick == nullptr
                     ? hal::Status::kInvalidArgument
                     : tick->start(
                           period, [](void* i) { static_cast<Image*>(i)->on_tick(); }, &image);
    }
    if (status != hal::Status::kOk) {
        print_text("%s: the image did not start (%s)\n", name, hal::to_string(status));
        return 1;
    }
    // The console's queue is drained after every pass, whoever wrote to it
    // (hal/console.hpp): nothing in the background waits for the transmitter. An image
    // that asked to leave runs on until its last answer is out.
    while (!(image.exit_requested() && platform.console.drained())) {
        image.run_background_once();
        platform.console.service();
    }
    platform.interrupts.disable();  // for good: the image leaves masked
    if (tick != nullptr) {
        tick->stop();
    }
    if constexpr (requires { image.stop(); }) {
        image.stop();
    }
    return 0;
}

// The whole of an image's firmware_main: build_platform is its board's
// hal::board_*_platform.
template <BoardImage Image, typename Platform>
int run_board_image(const char* name, const hal::BootInfo& boot, Platform* (*build_platform)()) {
    // The platform first: its builder lets the interrupts in, so the banner (hundreds of
    // characters through the console) goes out with them open, not masked as start-up
    // runs; an interrupt source that asks meanwhile (force_io's JR3 port) is served.
    Platform* platform = build_platform();
    print_banner(name, boot);
    if (platform == nullptr) {
        print_text("%s: the board's drivers did not initialise: not started\n", name);
        return 1;
    }
    // Static storage, not the heap, and never destroyed: the image runs until the monitor.
    alignas(Image) static unsigned char storage[sizeof(Image)];
    Image& image = *new (storage) Image(*platform);
    return run_on_board(name, image, *platform, tick_of(*platform));
}

}  // namespace mitpar::firmware
