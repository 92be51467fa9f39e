# libFuzzer targets, one per parser of outside input, mirroring the source tree: the
# target for <path>/<file>.cpp is tests/fuzz/<path>/<file>_fuzz.cpp, its seeds beside it
# in <file>_fuzz_corpus/ (cmake/MitparFuzz.cmake). Built by the `fuzz` preset only.
foreach(layer toolchain learner hal firmware host_sim)
  add_subdirectory(${layer})
endforeach()
