find_package(benchmark QUIET)
file(GLOB RQ_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(benchmark_FOUND)
  foreach(src ${RQ_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ricciquad_core benchmark::benchmark)
  endforeach()
endif()

# The reliability sweep (not a timing benchmark): it shares the tests' data paths and cone sampling.
add_executable(cone_sweep ${CMAKE_CURRENT_SOURCE_DIR}/cone_sweep.cpp ${CMAKE_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(cone_sweep PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(cone_sweep PRIVATE ricciquad_core)
target_compile_definitions(cone_sweep PRIVATE RQ_SHARED_MESHES="${CMAKE_SOURCE_DIR}/../shared/data/meshes"
  RQ_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples" RQ_CLI="$<TARGET_FILE:ricciquad>")
