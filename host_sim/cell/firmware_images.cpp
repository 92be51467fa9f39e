#include "host_sim/cell/firmware_images.hpp"

#include "firmware/servo/servo_image.hpp"

namespace mitpar::cell {

namespace {

class FirmwareImages final : public CellImages {
  public:
    explicit FirmwareImages(engine::Cage& cage)
        : servo_(cage.servo()), servo_runner_(engine::make_runner("servo", servo_, cage.servo())) {}

    engine::ImageRunner* runner(hal::BoardId board) override {
        switch (board) {
            case hal::BoardId::kServo:
                return &servo_runner_;
            case hal::BoardId::kForceIo:
            case hal::BoardId::kLearner:
                break;
        }
        return nullptr;
    }

  private:
    firmware::servo::ServoImage servo_;
    engine::ImageAdapter<firmware::servo::ServoImage> servo_runner_;
};

}  // namespace

std::unique_ptr<CellImages> firmware_images(engine::Cage& cage) {
    return std::make_unique<FirmwareImages>(cage);
}

}  // namespace mitpar::cell
