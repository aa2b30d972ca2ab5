# The Table-1 benchmark (run on demand, never by the test suite):
#   cmake --build build/release --target bench      (or: build/release/bench/zome_bench --help)
add_executable(zome_bench zome_bench.cpp)
target_link_libraries(zome_bench PRIVATE libzome)
add_custom_target(bench
  COMMAND zome_bench --meshes "${ZOME_MESHES}" --out "${PROJECT_SOURCE_DIR}/docs/benchmark.md"
  DEPENDS zome_bench
  USES_TERMINAL
  COMMENT "Rationalizing every shared disk surface at ~500 and ~1500 faces")

# The huge-input benchmark (docs/robustness.md): a 1M-triangle surface made at run time.
add_executable(zome_subdivide zome_subdivide.cpp)
target_link_libraries(zome_subdivide PRIVATE libzome)
add_custom_target(bench-huge
  COMMAND "${PROJECT_SOURCE_DIR}/bench/huge_input.sh" "${PROJECT_BINARY_DIR}"
  DEPENDS zome zome_subdivide
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  USES_TERMINAL
  COMMENT "Rationalizing the lion head at 16 674 and 1 067 136 triangles")

# The viewer's frame rate (docs/benchmark.md, "Viewer frame rate"); only when the studio builds:
#   xvfb-run -a build/release/bench/zome_studio_fps --model M.zome.json --surface S.obj
if(TARGET studio_viewer)
  add_executable(zome_studio_fps zome_studio_fps.cpp)
  target_link_libraries(zome_studio_fps PRIVATE studio_viewer libzome)
endif()

# Studio vs CLI growth time (docs/studio.md, "Measured"), on demand; needs xvfb-run:
#   cmake --build build/release --target bench-studio   (or: bench/studio_vs_cli.sh build/release 3)
if(TARGET zome-studio AND TARGET Plugin-ZomeRationalize)
  add_custom_target(bench-studio
    COMMAND "${PROJECT_SOURCE_DIR}/bench/studio_vs_cli.sh" "${PROJECT_BINARY_DIR}" 3
    DEPENDS zome zome-studio Plugin-ZomeRationalize Plugin-ZomeExport
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    USES_TERMINAL
    COMMENT "Growing nefertiti and the hemisphere at ~500 and ~1500 faces by the CLI and in the studio window")
endif()
