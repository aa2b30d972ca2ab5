# The Table-1 benchmark (run on demand, never by the test suite):
#   cmake --build build/release --target bench      (or: build/release/bench/zome_bench --help)
add_executable(zome_bench zome_bench.cpp)
target_link_libraries(zome_bench PRIVATE libzome)
add_custom_target(bench
  COMMAND zome_bench --meshes "${ZOME_MESHES}" --out "${PROJECT_SOURCE_DIR}/docs/benchmark.md"
  DEPENDS zome_bench
  USES_TERMINAL
  COMMENT "Rationalizing every shared disk surface at ~500 and ~1500 faces")
