// The sweep file on any text, as `mitpar-sim sweep --config` reads it: the spec, then its
// grid (every series' run config read by the run config's reader). Each step takes it or
// throws SweepError or plant::ConfigError; anything else escaping is a finding. A grid it
// makes has a series for every experiment, combination and seed, each in its own folder.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/sweep/sweep_error.hpp"
#include "host_sim/sweep/sweep_grid.hpp"
#include "host_sim/sweep/sweep_spec.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace sweep = mitpar::sweep;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const sweep::SweepFile file{"fuzz.toml",
                                std::string(reinterpret_cast<const char*>(data), size)};
    try {
        const sweep::SweepSpec spec = sweep::make_sweep_spec(file, {});
        std::size_t series = spec.experiments.size() * spec.seeds.size();
        for (const sweep::VariedKey& key : spec.varied)
            series *= key.shown.size();
        // A grid the fuzzer can make in a moment; the spec's own checks ran above.
        if (series == 0 || series > 64)
            return 0;
        const std::vector<sweep::SweepPoint> grid = sweep::expand_grid(spec);
        MITPAR_FUZZ_CHECK(grid.size() == series);
        std::set<std::string> folders;
        for (const sweep::SweepPoint& point : grid)
            folders.insert(point.folder);
        MITPAR_FUZZ_CHECK(folders.size() == grid.size());
    } catch (const sweep::SweepError&) {
    } catch (const mitpar::plant::ConfigError&) {
    }
    return 0;
}
