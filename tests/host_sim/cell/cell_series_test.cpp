// Series on the whole cell: the output files are a function of the seed alone.
#include <gtest/gtest.h>

#include "tests/host_sim/cell/series_run.hpp"

namespace mitpar::cell {
namespace {

using series_run::basic_plan;
using series_run::kFiles;
using series_run::run_to;
using series_run::SeriesRun;
using series_run::slurp;

TEST(CellSeries, SameSeedSameFilesOtherSeedOtherFiles) {
    // Three assemblies, one of them a no-learning baseline: both phases, both part changes.
    const SeriesRun a = run_to(basic_plan(3, 11, 1), "a");
    const SeriesRun b = run_to(basic_plan(3, 11, 1), "b");
    const SeriesRun c = run_to(basic_plan(3, 12, 1), "c");
    ASSERT_TRUE(a.outcome.completed) << a.outcome.error;
    ASSERT_TRUE(c.outcome.completed) << c.outcome.error;
    for (const char* file : kFiles) {
        EXPECT_EQ(slurp(a.dir / file), slurp(b.dir / file)) << file;
    }
    EXPECT_NE(slurp(a.dir / "assemblies.csv"), slurp(c.dir / "assemblies.csv"));
}

}  // namespace
}  // namespace mitpar::cell
