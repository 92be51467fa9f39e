// The run-config reader on any text: a config it takes, or plant::ConfigError naming the
// file and what was wrong; anything else escaping is a finding. A config it takes has
// its counts in range and a learner configuration that validates.
#include <cstddef>
#include <cstdint>
#include <string>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/series/run_config.hpp"
#include "learner/config.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace series = mitpar::series;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const series::RunConfig config = series::load_run_config_string(text, "fuzz.toml");
        MITPAR_FUZZ_CHECK(!config.assemblies || (*config.assemblies >= 1 &&
                                                 *config.assemblies <= series::kMaxAssemblies));
        MITPAR_FUZZ_CHECK(!config.baseline || *config.baseline <= series::kMaxAssemblies);
        MITPAR_FUZZ_CHECK(mitpar::learner::validate(config.experiment.learner) ==
                          mitpar::learner::ConfigField::kNone);
    } catch (const mitpar::plant::ConfigError& error) {
        MITPAR_FUZZ_CHECK(std::string(error.what()).starts_with("fuzz.toml"));
    }
    return 0;
}
