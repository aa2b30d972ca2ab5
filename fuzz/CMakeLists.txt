# libFuzzer targets (clang only): cmake -DZOME_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ ...
# The readers and writers they exercise are compiled here again with the fuzzer's
# instrumentation (-fsanitize=fuzzer-no-link,address,undefined), so a fuzz build never needs
# the CGAL parts of libzome. fuzz/run_fuzz.sh builds and runs them (a short run in the test suite).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ZOME_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(_lib "${PROJECT_SOURCE_DIR}/libzome/src")
file(GLOB _core CONFIGURE_DEPENDS "${_lib}/core/*.cpp")
file(GLOB _io CONFIGURE_DEPENDS "${_lib}/io/*.cpp")
add_library(zome_fuzz_io STATIC ${_core} ${_io} "${_lib}/mesh/mesh_io.cpp" "${_lib}/mesh/inspect.cpp"
  "${_lib}/mesh/trimesh.cpp")
target_include_directories(zome_fuzz_io PUBLIC "${PROJECT_SOURCE_DIR}/libzome/include")
target_link_libraries(zome_fuzz_io PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMeshCore)
set(_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(zome_fuzz_io PUBLIC ${_fuzz_flags})
target_link_options(zome_fuzz_io PUBLIC -fsanitize=address,undefined)
# The input repairs need CGAL (hole filling, soup orientation).
add_library(zome_fuzz_repair STATIC "${_lib}/mesh/input_repair.cpp" "${_lib}/mesh/cut.cpp" "${_lib}/mesh/hole_fill.cpp")
target_link_libraries(zome_fuzz_repair PUBLIC zome_fuzz_io PRIVATE CGAL::CGAL)
set_source_files_properties("${_lib}/mesh/hole_fill.cpp" PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
foreach(target fuzz_mesh_readers fuzz_model_json fuzz_vzome_roundtrip fuzz_input_repair)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE zome_fuzz_io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_input_repair PRIVATE zome_fuzz_repair)
