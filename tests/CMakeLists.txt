find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the shared meshes, the examples and the built CLI.
set(RQ_TEST_DEFINES
    RQ_SHARED_MESHES="${CMAKE_SOURCE_DIR}/../shared/data/meshes"
    RQ_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
    RQ_CLI="$<TARGET_FILE:ricciquad>")

# The shared helpers of tests/support, compiled once.
file(GLOB RQ_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(rq_test_support STATIC ${RQ_TEST_SUPPORT_SOURCES})
target_include_directories(rq_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(rq_test_support PUBLIC ricciquad_core)
target_compile_definitions(rq_test_support PRIVATE ${RQ_TEST_DEFINES})
target_compile_options(rq_test_support PRIVATE -Wall -Wextra)

# One test executable per stage folder (tests/<stage>/*_test.cpp), so a stage rebuilds alone.
file(GLOB RQ_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${RQ_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(stage ${dir} NAME)
    file(GLOB stage_sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    if(stage_sources)
      add_executable(test_${stage} ${stage_sources})
      target_link_libraries(test_${stage} PRIVATE rq_test_support ricciquad_viewer GTest::gtest GTest::gtest_main
                                                  nlohmann_json::nlohmann_json)
      target_compile_options(test_${stage} PRIVATE -Wall -Wextra)
      target_compile_definitions(test_${stage} PRIVATE ${RQ_TEST_DEFINES})
      add_dependencies(test_${stage} ricciquad)
      # Labelled by stage, so a subset (e.g. the sanitizer run's) is chosen with ctest -L.
      gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${stage})
    endif()
  endif()
endforeach()

# The editor's API and server (tests/cli/serve_*_test.cpp) call src/server directly and over HTTP.
target_link_libraries(test_cli PRIVATE ricciquad_server PkgConfig::HTTPLIB)

# The finite-element round trips read .msh files back through the Gmsh API (tests/support/element_files.h).
foreach(stage io cli)
  target_include_directories(test_${stage} PRIVATE ${GMSH_INCLUDE_DIR})
  target_link_libraries(test_${stage} PRIVATE ${GMSH_LIBRARY})
endforeach()

# Browser test of the 3D HTML view (docs/design.md §11): rq_browser_pages writes a page and its PNG, node
# loads them in headless Chromium (playwright-core from web/node_modules, Debian's chromium);
# exit code 77 (skipped) when chromium is not installed.
add_executable(rq_browser_pages ${CMAKE_CURRENT_SOURCE_DIR}/browser/write_pages.cpp)
target_link_libraries(rq_browser_pages PRIVATE ricciquad_viewer)
add_test(NAME browser_html_view
         COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/html_view.test.mjs
                 $<TARGET_FILE:rq_browser_pages> ${CMAKE_SOURCE_DIR}/examples)
set_tests_properties(browser_html_view PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# Browser test of the editor of `ricciquad serve` (docs/cli.md): node starts the server on a free port and drives
# the page in headless Chromium; exit code 77 (skipped) when chromium is not installed.
add_test(NAME browser_editor
         COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/editor.test.mjs $<TARGET_FILE:ricciquad>
                 ${CMAKE_SOURCE_DIR}/examples)
set_tests_properties(browser_editor PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The fuzz drivers and their CTest cases (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# A C++ user's view of the library (tests/consumer): install the core, find_package it, link, run.
add_test(NAME find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(find_package_consumer PROPERTIES LABELS consumer TIMEOUT 600)
