cmake_minimum_required(VERSION 3.16)
project(libzome VERSION 0.1.0 LANGUAGES CXX)
# Zome Studio follows OpenFlipper's .hh/.cc naming: let AUTOMOC see .hh headers.
if(POLICY CMP0100)
  cmake_policy(SET CMP0100 NEW)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(ZOME_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ZOME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ZOME_BUILD_GUI "Build Zome Studio and the Qt plugins (needs Qt5, GLEW)" ON)
option(ZOME_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

add_compile_options(-Wall -Wextra)
if(ZOME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMesh REQUIRED)   # no version file in Debian's package
find_package(CGAL REQUIRED)
find_package(OpenMP)

# The bundled real-world surfaces (data/, licences in data/LICENSE.md) used by tests, benchmark and demo.
set(ZOME_MESHES "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "Folder of the bundled test surfaces")

add_subdirectory(libzome)
add_subdirectory(apps/zome)

if(ZOME_BUILD_GUI)
  find_package(Qt5 COMPONENTS Widgets OpenGL Qml QUIET)
  if(Qt5_FOUND)
    # studio/: plugin interfaces, common objects, viewer, the zome_studio_plugin() function;
    # then the host and every Plugin-* folder (OpenFlipper's layout: one folder per plugin).
    add_subdirectory(studio)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/apps/zome-studio/CMakeLists.txt")
      add_subdirectory(apps/zome-studio)
    endif()
    foreach(plugin Plugin-ZomeRationalize Plugin-ZomeSymmetry Plugin-ZomeExport)
      if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt")
        add_subdirectory(${plugin})
      endif()
    endforeach()
  else()
    message(STATUS "Qt5 (Widgets, OpenGL, Qml) not found: Zome Studio is not built")
  endif()
endif()

if(ZOME_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ZOME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
