find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library stage (tests/<stage>/*_test.cpp), so a stage's tests build and
# run against that stage alone.
function(zome_stage_tests stage)
  file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp")
  if(NOT _src)
    return()
  endif()
  add_executable(test_${stage} ${_src})
  target_link_libraries(test_${stage} PRIVATE libzome GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(test_${stage} PRIVATE
    ZOME_MESHES="${ZOME_MESHES}"
    ZOME_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ZOME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ZOME_CLI="$<TARGET_FILE:zome>")
  target_include_directories(test_${stage} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_${stage} zome)
  gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
endfunction()

zome_stage_tests(core)
zome_stage_tests(mesh)
zome_stage_tests(io)
zome_stage_tests(engine)
zome_stage_tests(cli)

# A short bounded fuzzing run (fuzz/run_fuzz.sh: ~20 s per libFuzzer target, in its own clang
# build folder) when clang is installed; skipped (exit 77) otherwise.
find_program(ZOME_CLANGXX clang++)
if(ZOME_CLANGXX)
  add_test(NAME fuzz_short COMMAND bash "${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.sh" "${PROJECT_BINARY_DIR}/fuzz-clang" 20)
  set_tests_properties(fuzz_short PROPERTIES LABELS fuzz TIMEOUT 1200 SKIP_RETURN_CODE 77)
endif()
