// Compiled by axis_wiring_check.cmake: the cage's wiring table against the axes it is
// built with. It builds with the project's axes and must not with a seventh, unwired one.
#include "board/cage/cage_table.hpp"

int main() {
    return static_cast<int>(mitpar::board::cage::axis_wiring(mitpar::hal::Axis::kTilt).dac_channel);
}
