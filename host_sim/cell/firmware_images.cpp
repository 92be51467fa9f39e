#include "host_sim/cell/firmware_images.hpp"

#include "firmware/force_io/force_io_image.hpp"
#include "firmware/learner/learner_image.hpp"
#include "firmware/servo/servo_image.hpp"

namespace mitpar::cell {

namespace {

class FirmwareImages final : public CellImages {
  public:
    explicit FirmwareImages(engine::CageModel& cage)
        : servo_(cage.servo()),
          force_io_(cage.force_io()),
          learner_(cage.learner()),
          servo_runner_(engine::make_runner("servo", servo_, cage.servo())),
          force_io_runner_(engine::make_runner("force_io", force_io_, cage.force_io())),
          learner_runner_(engine::make_runner("learner", learner_, cage.learner())) {}

    engine::ImageRunner* runner(hal::BoardId board) override {
        switch (board) {
            case hal::BoardId::kServo:
                return &servo_runner_;
            case hal::BoardId::kForceIo:
                return &force_io_runner_;
            case hal::BoardId::kLearner:
                break;
        }
        return &learner_runner_;
    }

    bool ready(hal::BoardId board) const override {
        switch (board) {
            case hal::BoardId::kServo:
                return servo_.peers_attached();
            case hal::BoardId::kForceIo:
                return force_io_.peers_attached();
            case hal::BoardId::kLearner:
                break;
        }
        return learner_.peers_attached();
    }

  private:
    firmware::servo::ServoImage servo_;
    firmware::force_io::ForceIoImage force_io_;
    firmware::learner::LearnerImage learner_;
    engine::ImageAdapter<firmware::servo::ServoImage> servo_runner_;
    engine::ImageAdapter<firmware::force_io::ForceIoImage> force_io_runner_;
    engine::ImageAdapter<firmware::learner::LearnerImage> learner_runner_;
};

}  // namespace

std::unique_ptr<CellImages> firmware_images(engine::CageModel& cage) {
    return std::make_unique<FirmwareImages>(cage);
}

}  // namespace mitpar::cell
