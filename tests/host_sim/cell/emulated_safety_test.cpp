// The safety suite (safety_rig.hpp) on the emulated engine: the real images.
#include "tests/host_sim/cell/safety_rig.hpp"

namespace mitpar::cell::safety {
namespace {

INSTANTIATE_TEST_SUITE_P(, SafetyRig, ::testing::Values(Engine::kEmulated), engine_name);

}  // namespace
}  // namespace mitpar::cell::safety
