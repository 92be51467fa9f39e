// The safety suite (safety_rig.hpp) on the native engine.
#include "tests/host_sim/cell/safety_rig.hpp"

namespace mitpar::cell::safety {
namespace {

INSTANTIATE_TEST_SUITE_P(, SafetyRig, ::testing::Values(Engine::kNative), engine_name);

}  // namespace
}  // namespace mitpar::cell::safety
