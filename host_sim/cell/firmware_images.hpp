// The product's images on a cage: firmware/servo, firmware/force_io and firmware/learner,
// each on its board's platform bundle, behind the engine's ImageAdapter.
#pragma once

#include <memory>

#include "host_sim/cell/cell_images.hpp"

namespace mitpar::cell {

std::unique_ptr<CellImages> firmware_images(engine::CageModel& cage);

}  // namespace mitpar::cell
