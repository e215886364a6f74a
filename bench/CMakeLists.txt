find_package(benchmark QUIET)
file(GLOB RQ_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(FILTER RQ_BENCH_SOURCES EXCLUDE REGEX "editor_bench\\.cpp$")   # a plain timer over the server library, below
if(benchmark_FOUND)
  foreach(src ${RQ_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ricciquad_core benchmark::benchmark)
  endforeach()
endif()

# The editor's compute per edit (issue 16): a plain timer over ricciquad_server, built with the CLI.
if(TARGET ricciquad_server)
  add_executable(editor_bench ${CMAKE_CURRENT_SOURCE_DIR}/editor_bench.cpp)
  target_link_libraries(editor_bench PRIVATE ricciquad_server nlohmann_json::nlohmann_json)
  target_compile_options(editor_bench PRIVATE -Wall -Wextra)
  target_compile_definitions(editor_bench PRIVATE RQ_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
endif()

# The reliability sweeps (not timing benchmarks): they share the tests' data paths, cone sets and
# bad triangulations (tests/support).
file(GLOB RQ_BENCH_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/support/*.cpp)
foreach(sweep cone_sweep bad_triangulation_sweep)
  add_executable(${sweep} ${CMAKE_CURRENT_SOURCE_DIR}/${sweep}.cpp ${RQ_BENCH_SUPPORT_SOURCES})
  target_include_directories(${sweep} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_link_libraries(${sweep} PRIVATE ricciquad_core)
  target_compile_options(${sweep} PRIVATE -Wall -Wextra)
  target_compile_definitions(${sweep} PRIVATE RQ_SHARED_MESHES="${CMAKE_SOURCE_DIR}/../shared/data/meshes"
    RQ_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples" RQ_CLI="$<TARGET_FILE:ricciquad>")
endforeach()
