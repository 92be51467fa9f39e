// The native engine: the host-compiled images (CellImages, by default the product's
// firmware_images) on the lockstep scheduler over the cage of device models.
#pragma once

#include <memory>

#include "host_sim/cell/cell_engine.hpp"
#include "host_sim/cell/cell_images.hpp"
#include "host_sim/engine/scheduler.hpp"

namespace mitpar::cell {

class NativeEngine final : public CellEngine {
  public:
    // Throws std::invalid_argument without an image factory or when it builds nothing.
    NativeEngine(const plant::PlantConfig& plant, std::uint64_t seed,
                 const engine::SchedulerConfig& scheduler, const ImageFactory& images);

    const char* name() const override { return "native"; }
    engine::CageModel& cage() override { return *cage_; }
    engine::FaultInjector& faults() override { return scheduler_->faults(); }
    hal::SharedWindow host_view_of_memory_board() override {
        return cage_->memory_board().window();
    }
    bool ready(hal::BoardId board) const override;
    engine::RunResult run_until(engine::SimTime limit, engine::Scheduler::StopCondition condition,
                                void* context) override {
        return scheduler_->run_until(limit, condition, context);
    }

    engine::Scheduler& scheduler() { return *scheduler_; }
    CellImages& images() { return *images_; }

  private:
    std::unique_ptr<engine::CageModel> cage_;
    std::unique_ptr<engine::Scheduler> scheduler_;
    std::unique_ptr<CellImages> images_;
};

// The native engine on these images (firmware_images when empty) and scheduling.
EngineFactory native_engine(const engine::SchedulerConfig& scheduler = {},
                            ImageFactory images = {});

}  // namespace mitpar::cell
