#include "host_sim/cell/native_engine.hpp"

#include <stdexcept>
#include <utility>

#include "host_sim/cell/firmware_images.hpp"

namespace mitpar::cell {

namespace {

std::unique_ptr<CellImages> build_images(const ImageFactory& factory, engine::CageModel& cage) {
    if (!factory) {
        throw std::invalid_argument("cell: no images to run (the image factory is empty)");
    }
    std::unique_ptr<CellImages> images = factory(cage);
    if (!images) {
        throw std::invalid_argument("cell: the image factory built nothing");
    }
    return images;
}

}  // namespace

NativeEngine::NativeEngine(const plant::PlantConfig& plant, std::uint64_t seed,
                           const engine::SchedulerConfig& scheduler, const ImageFactory& images)
    : cage_(std::make_unique<engine::CageModel>(plant, seed)),
      scheduler_(std::make_unique<engine::Scheduler>(*cage_, scheduler)),
      images_(build_images(images, *cage_)) {
    for (const hal::BoardId board : hal::kBoards) {
        if (engine::ImageRunner* runner = images_->runner(board)) {
            scheduler_->attach(board, *runner);
        }
    }
}

bool NativeEngine::ready(hal::BoardId board) const {
    return images_->runner(board) == nullptr || images_->ready(board);
}

EngineFactory native_engine(const engine::SchedulerConfig& scheduler, ImageFactory images) {
    if (!images) {
        images = &firmware_images;
    }
    return [scheduler, images = std::move(images)](const plant::PlantConfig& plant,
                                                   std::uint64_t seed) {
        return std::make_unique<NativeEngine>(plant, seed, scheduler, images);
    };
}

}  // namespace mitpar::cell
