# libzome is split by pipeline stage so that each stage's dependencies stay where they belong:
#   zome_core   exact numbers, lattice, planes, panels, model, exact geometry   (STL + Eigen headers)
#   zome_mesh   surface I/O (OpenMesh), inspection, remeshing/projection (CGAL), harmonic field (Eigen)
#   zome_io     native model format and exporters
#   zome_engine front growing, optimal fills, intersections, repair, validator, report
# `libzome` is the umbrella target that apps and plugins link.
function(zome_stage_library name folder)
  file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp")
  if(NOT _src)  # a stage whose sources are not written yet still links
    set(_src "${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp")
    file(WRITE "${_src}" "// ${name}: no sources yet\n")
  endif()
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
endfunction()

zome_stage_library(zome_core core)
target_link_libraries(zome_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

zome_stage_library(zome_mesh mesh)
target_link_libraries(zome_mesh PUBLIC zome_core OpenMeshCore OpenMeshTools PRIVATE CGAL::CGAL)
target_compile_definitions(zome_mesh PRIVATE _USE_MATH_DEFINES)
# CGAL's hole fairing (input repairs) solves with Eigen.
set_source_files_properties(src/mesh/hole_fill.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)

zome_stage_library(zome_io io)
target_link_libraries(zome_io PUBLIC zome_core)

zome_stage_library(zome_engine engine)
target_link_libraries(zome_engine PUBLIC zome_core zome_mesh zome_io)
if(OpenMP_CXX_FOUND)
  target_link_libraries(zome_engine PUBLIC OpenMP::OpenMP_CXX)
  target_link_libraries(zome_mesh PUBLIC OpenMP::OpenMP_CXX)
endif()

add_library(libzome INTERFACE)
target_link_libraries(libzome INTERFACE zome_engine zome_io zome_mesh zome_core)
