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

# The libraries and what each needs (docs/design.md §1):
#   ricciquad_core    every algorithm: Eigen, CHOLMOD, Gmsh, GLPK, nlohmann_json; what a C++ user links
#                     (find_package(ricciquad)) and what the Python module wraps;
#   ricciquad_render  planar pictures and surface sketches drawn with cairo;
#   ricciquad_viewer  the 3D HTML view (its script bundled by Node) and the picture requests of the CLI;
#   ricciquad_server  the editor of `ricciquad serve`: its page (bundled like the viewer) and the HTTP API
#                     (cpp-httplib), kept out of the core.
# The CLI, the tests and the benchmarks need all of them; the Python build (pyproject.toml) only the core
# and, when cairo is there, the render library.
option(RICCIQUAD_CLI "Build the command-line tool with its pictures and 3D viewer (needs cairo and Node.js)" ON)
option(RICCIQUAD_PYTHON "Build the Python module ricciquad._core with nanobind" OFF)
if(NOT RICCIQUAD_CLI)
  set(RICCIQUAD_TESTS OFF)
  set(RICCIQUAD_BENCH OFF)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_package(Threads REQUIRED)

# The core library: one folder per stage under src/, everything but the pictures, the viewer and the server.
file(GLOB_RECURSE RICCIQUAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER RICCIQUAD_SOURCES EXCLUDE REGEX "/src/(render|viewer|server)/")
add_library(ricciquad_core STATIC ${RICCIQUAD_SOURCES})
target_include_directories(ricciquad_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>
                                          PRIVATE ${CHOLMOD_INCLUDE_DIR} ${GMSH_INCLUDE_DIR})
target_link_libraries(ricciquad_core PUBLIC Eigen3::Eigen
                                     PRIVATE nlohmann_json::nlohmann_json Threads::Threads ${CHOLMOD_LIBRARY} ${GMSH_LIBRARY} ${GLPK_LIBRARY})
target_compile_options(ricciquad_core PRIVATE -Wall -Wextra)
set_target_properties(ricciquad_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
endif()
if(RICCIQUAD_CLI AND NOT CAIRO_FOUND)
  message(FATAL_ERROR "cairo not found: the CLI draws its pictures with it. Install Debian's libcairo2-dev (scripts/setup does), "
                      "or configure with -DRICCIQUAD_CLI=OFF for the core library alone.")
endif()
if(CAIRO_FOUND)
  file(GLOB RICCIQUAD_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/*.cpp)
  add_library(ricciquad_render STATIC ${RICCIQUAD_RENDER_SOURCES})
  target_link_libraries(ricciquad_render PUBLIC ricciquad_core PkgConfig::CAIRO)   # cairo public: tests decode PNGs
  target_compile_options(ricciquad_render PRIVATE -Wall -Wextra)
  set_target_properties(ricciquad_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

if(RICCIQUAD_CLI)
  find_package(CLI11 REQUIRED)
  # The 3D HTML view's script: web/src bundled with three.js by esbuild, compiled into the viewer library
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
  file(GLOB RICCIQUAD_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/viewer/*.cpp)
  add_library(ricciquad_viewer STATIC ${RICCIQUAD_VIEWER_SOURCES} ${RQ_VIEWER_CPP})
  target_link_libraries(ricciquad_viewer PUBLIC ricciquad_render PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(ricciquad_viewer PRIVATE -Wall -Wextra)

  # The editor of `ricciquad serve` (docs/cli.md): web/src/editor bundled and compiled in like the viewer, and
  # the HTTP API over cpp-httplib (Debian's libcpp-httplib-dev, a shared library; scripts/setup installs it).
  # Its pkg-config flags matter: the library is built with OpenSSL, zlib and brotli support, which change
  # the layout of its classes.
  pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
  if(NOT HTTPLIB_FOUND)
    message(FATAL_ERROR "cpp-httplib not found (pkg-config cpp-httplib): `ricciquad serve` needs it. "
                        "Install Debian's libcpp-httplib-dev (scripts/setup does).")
  endif()
  set(RQ_EDITOR_BUNDLE ${CMAKE_BINARY_DIR}/web/editor.js)
  set(RQ_EDITOR_CPP ${CMAKE_BINARY_DIR}/generated/editor_script.cpp)
  file(GLOB RQ_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/src/*.js ${CMAKE_SOURCE_DIR}/web/src/editor/*.ts)
  add_custom_command(OUTPUT ${RQ_EDITOR_BUNDLE} ${RQ_EDITOR_CPP}
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/web/build.mjs ${RQ_EDITOR_BUNDLE} editor/main.ts
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/web/embed.mjs ${RQ_EDITOR_BUNDLE} ${RQ_EDITOR_CPP} editor_page.h editor_script
    DEPENDS ${RQ_EDITOR_SOURCES} ${CMAKE_SOURCE_DIR}/web/build.mjs ${CMAKE_SOURCE_DIR}/web/embed.mjs
            ${CMAKE_SOURCE_DIR}/web/package-lock.json
    COMMENT "Bundling the editor (web/src/editor) into the server library")
  file(GLOB RICCIQUAD_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/server/*.cpp)
  add_library(ricciquad_server STATIC ${RICCIQUAD_SERVER_SOURCES} ${RQ_EDITOR_CPP})
  target_include_directories(ricciquad_server PUBLIC ${CMAKE_SOURCE_DIR}/src/server)
  target_link_libraries(ricciquad_server PUBLIC ricciquad_viewer PRIVATE nlohmann_json::nlohmann_json Threads::Threads PkgConfig::HTTPLIB)
  target_compile_options(ricciquad_server PRIVATE -Wall -Wextra)

  # The command-line front end.
  file(GLOB RICCIQUAD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
  add_executable(ricciquad ${RICCIQUAD_APP_SOURCES})
  set(RICCIQUAD_PYTHON_EXECUTABLE "${CMAKE_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH "Python with the ricciquad package, run by `ricciquad batch`")
  target_compile_definitions(ricciquad PRIVATE RQ_PYTHON_EXECUTABLE="${RICCIQUAD_PYTHON_EXECUTABLE}")
  target_link_libraries(ricciquad PRIVATE ricciquad_server CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_options(ricciquad PRIVATE -Wall -Wextra)
endif()

if(RICCIQUAD_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(RICCIQUAD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RICCIQUAD_BENCH)
  add_subdirectory(bench)
endif()
