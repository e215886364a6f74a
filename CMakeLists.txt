cmake_minimum_required(VERSION 3.20)
project(ricciquad VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RICCIQUAD_TESTS "Build the GoogleTest suites" ON)
option(RICCIQUAD_BENCH "Build the benchmarks" ON)
option(RICCIQUAD_SANITIZE "Instrument every target (library, CLI, tests) with AddressSanitizer and UBSan" OFF)

# The sanitizer build (scripts/test-sanitize, docs/design.md §13): set before any target so the
# library, the CLI, the tests and the fuzz drivers are all instrumented; any UB report aborts.
if(RICCIQUAD_SANITIZE)
  set(RQ_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${RQ_SANITIZE_FLAGS})
  add_link_options(${RQ_SANITIZE_FLAGS})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# The core library: every algorithm lives here (docs/design.md §1); one folder per stage.
file(GLOB_RECURSE RICCIQUAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)

# The 3D HTML view's script: web/src bundled with three.js by esbuild, compiled into the library
# as a string constant (docs/design.md §11), so the binary carries the viewer. scripts/setup installs web/node_modules.
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(FATAL_ERROR "Node.js not found: it bundles the 3D viewer in web/. Install Debian's nodejs and npm (scripts/setup does).")
endif()
set(RQ_VIEWER_BUNDLE ${CMAKE_BINARY_DIR}/web/viewer.js)
set(RQ_VIEWER_CPP ${CMAKE_BINARY_DIR}/generated/html_viewer_script.cpp)
file(GLOB RQ_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/src/*.js)
add_custom_command(OUTPUT ${RQ_VIEWER_BUNDLE} ${RQ_VIEWER_CPP}
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/web/build.mjs ${RQ_VIEWER_BUNDLE}
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/web/embed.mjs ${RQ_VIEWER_BUNDLE} ${RQ_VIEWER_CPP}
  DEPENDS ${RQ_VIEWER_SOURCES} ${CMAKE_SOURCE_DIR}/web/build.mjs ${CMAKE_SOURCE_DIR}/web/embed.mjs
          ${CMAKE_SOURCE_DIR}/web/package-lock.json
  COMMENT "Bundling the 3D viewer (web/) into the library")

add_library(ricciquad_core ${RICCIQUAD_SOURCES} ${RQ_VIEWER_CPP})
target_include_directories(ricciquad_core PUBLIC ${CMAKE_SOURCE_DIR}/include
                                          PRIVATE ${CHOLMOD_INCLUDE_DIR} ${GMSH_INCLUDE_DIR})
target_link_libraries(ricciquad_core PUBLIC Eigen3::Eigen PkgConfig::CAIRO   # cairo public: tests decode PNGs
                                     PRIVATE nlohmann_json::nlohmann_json Threads::Threads ${CHOLMOD_LIBRARY} ${GMSH_LIBRARY} ${GLPK_LIBRARY})
target_compile_options(ricciquad_core PRIVATE -Wall -Wextra)
set_target_properties(ricciquad_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The command-line front end.
file(GLOB RICCIQUAD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(ricciquad ${RICCIQUAD_APP_SOURCES})
target_link_libraries(ricciquad PRIVATE ricciquad_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(ricciquad PRIVATE -Wall -Wextra)

if(RICCIQUAD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RICCIQUAD_BENCH)
  add_subdirectory(bench)
endif()
