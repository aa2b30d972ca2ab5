# The Table-1 benchmark (run on demand, never by the test suite):
#   cmake --build build/release --target bench      (or: build/release/bench/zome_bench --help)
add_executable(zome_bench zome_bench.cpp)
target_link_libraries(zome_bench PRIVATE libzome)
add_custom_target(bench
  COMMAND zome_bench --meshes "${ZOME_MESHES}" --out "${PROJECT_SOURCE_DIR}/docs/benchmark.md"
  DEPENDS zome_bench
  USES_TERMINAL
  COMMENT "Rationalizing every shared disk surface at ~500 and ~1500 faces")

# The viewer's frame rate (docs/benchmark.md, "Viewer frame rate"); only when the studio builds:
#   xvfb-run -a build/release/bench/zome_studio_fps --model M.zome.json --surface S.obj
if(TARGET studio_viewer)
  add_executable(zome_studio_fps zome_studio_fps.cpp)
  target_link_libraries(zome_studio_fps PRIVATE studio_viewer libzome)
endif()
