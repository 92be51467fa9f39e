// The images a cell runs, one per board, built on the cage's platform bundles. The
// firmware set (firmware_images.hpp) is the product; tests may bring their own.
#pragma once

#include <functional>
#include <memory>

#include "hal/board_id.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/image_runner.hpp"

namespace mitpar::cell {

class CellImages {
  public:
    virtual ~CellImages() = default;
    // Null: no image on that board.
    virtual engine::ImageRunner* runner(hal::BoardId board) = 0;
    // Whether the board's image has booted far enough to take part (its links to the
    // other boards attached). Read between simulated instants.
    virtual bool ready(hal::BoardId /*board*/) const { return true; }
};

using ImageFactory = std::function<std::unique_ptr<CellImages>(engine::CageModel&)>;

}  // namespace mitpar::cell
