# The cluster scripts (cluster/) run for real: the Slurm job array on a one-node Slurm
# started by the test, and the GNU parallel line, each against the same sweep run
# unsharded. Whole-cell series, so labelled `system`: `./mitpar test` runs them from the
# optimised build (`ctest --preset system`), where a series of 3 assemblies takes a
# fraction of a second.
foreach(runner slurm parallel)
  add_test(NAME cluster_sweep_${runner}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_${runner}_test.sh
                   $<TARGET_FILE:mitpar-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster_sweep_${runner} PROPERTIES LABELS "system;cluster")
endforeach()
