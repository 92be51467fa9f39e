// How the scheduler runs an image: a class that meets the image contract
// (firmware/common/image_contract.hpp, RunnableImage), started before time runs.
// ImageAdapter wires those to the platform's tick and mailbox drivers, so a tick is the
// MC68230 model's interrupt through the real Mc68230Tick driver into on_tick(). As on the
// board (firmware/common/board_image.hpp), the console's queue is drained after every
// background pass.
#pragma once

#include <cstdint>

#include "firmware/common/image_contract.hpp"
#include "hal/platform.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::engine {

class ImageRunner {
  public:
    virtual ~ImageRunner() = default;
    virtual const char* name() const = 0;
    virtual hal::Status start() = 0;
    virtual void run_background_once() = 0;
    // The watchdog's evidence of life.
    virtual std::uint64_t progress() const = 0;

  protected:
    virtual void on_tick() = 0;
    virtual void on_doorbell() = 0;
    static void tick_handler(void* runner) { static_cast<ImageRunner*>(runner)->on_tick(); }
    static void doorbell_handler(void* runner) { static_cast<ImageRunner*>(runner)->on_doorbell(); }
};

template <firmware::RunnableImage Image>
class ImageAdapter final : public ImageRunner {
  public:
    // tick may be null for a board without one (the learner).
    ImageAdapter(const char* name, Image& image, hal::ProcessorPlatform& platform,
                 hal::PeriodicTick* tick)
        : name_(name),
          image_(image),
          mailbox_(platform.mailbox),
          console_(platform.console),
          tick_(tick) {}

    const char* name() const override { return name_; }

    hal::Status start() override {
        mailbox_.on_doorbell(&ImageRunner::doorbell_handler, this);
        const hal::Status status = image_.start();
        const hal::Microseconds period = image_.tick_period();
        if (status != hal::Status::kOk || period == 0) {
            return status;
        }
        if (tick_ == nullptr) {
            return hal::Status::kInvalidArgument;  // asks for a tick its board has not got
        }
        return tick_->start(period, &ImageRunner::tick_handler, this);
    }

    void run_background_once() override {
        ++calls_;
        image_.run_background_once();
        console_.service();
    }

    std::uint64_t progress() const override {
        if constexpr (requires(const Image& i) { i.progress(); }) {
            return static_cast<std::uint64_t>(image_.progress());
        } else {
            return calls_;
        }
    }

    Image& image() { return image_; }

  private:
    void on_tick() override {
        ++calls_;
        image_.on_tick();
    }
    void on_doorbell() override {
        ++calls_;
        image_.on_doorbell();
    }

    const char* name_;
    Image& image_;
    hal::Mailbox& mailbox_;
    hal::Console& console_;
    hal::PeriodicTick* tick_;
    std::uint64_t calls_ = 0;
};

template <firmware::RunnableImage Image>
ImageAdapter<Image> make_runner(const char* name, Image& image, hal::ServoPlatform& platform) {
    return {name, image, platform, &platform.tick};
}
template <firmware::RunnableImage Image>
ImageAdapter<Image> make_runner(const char* name, Image& image, hal::ForceIoPlatform& platform) {
    return {name, image, platform, &platform.tick};
}
template <firmware::RunnableImage Image>
ImageAdapter<Image> make_runner(const char* name, Image& image, hal::LearnerPlatform& platform) {
    return {name, image, platform, nullptr};
}

}  // namespace mitpar::engine
