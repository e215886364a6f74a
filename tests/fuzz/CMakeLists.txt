# The fuzz drivers (docs/design.md §13): deterministic mutation of the seed corpora in corpus/,
# in-process through the readers and spec parsers (rq_fuzz) and end to end through the CLI
# (rq_fuzz_cli). The counts are cache variables so the sanitizer build runs more of them.
set(RICCIQUAD_FUZZ_ITERATIONS 20000 CACHE STRING "Mutated inputs per format of each in-process fuzz test")
set(RICCIQUAD_FUZZ_GMSH_ITERATIONS 1000 CACHE STRING "Mutated domain specs triangulated by the domain-gmsh fuzz test")
set(RICCIQUAD_FUZZ_CLI_RUNS 100 CACHE STRING "CLI runs of the end-to-end fuzz test")
set(RICCIQUAD_FUZZ_TIMEOUT 10 CACHE STRING "Seconds one in-process fuzz input may take")

add_library(rq_fuzz_support STATIC mutator.cpp corpus.cpp formats.cpp)
target_compile_options(rq_fuzz_support PRIVATE -Wall -Wextra)

add_executable(rq_fuzz fuzz_main.cpp input_checks.cpp crash_guard.cpp)
target_link_libraries(rq_fuzz PRIVATE rq_fuzz_support ricciquad_core)
target_compile_options(rq_fuzz PRIVATE -Wall -Wextra)

add_executable(rq_fuzz_cli fuzz_cli_main.cpp)
target_link_libraries(rq_fuzz_cli PRIVATE rq_fuzz_support ricciquad_viewer)
target_compile_options(rq_fuzz_cli PRIVATE -Wall -Wextra)
add_dependencies(rq_fuzz_cli ricciquad)

set(RQ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
foreach(format obj off ply-ascii ply-binary stl-ascii stl-binary cones domain)
  add_test(NAME fuzz_${format}
           COMMAND rq_fuzz ${format} ${RQ_CORPUS}/${format} --iterations ${RICCIQUAD_FUZZ_ITERATIONS}
                   --timeout ${RICCIQUAD_FUZZ_TIMEOUT}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_${format} PROPERTIES LABELS fuzz TIMEOUT 900 COST 20)
endforeach()
add_test(NAME fuzz_domain-gmsh
         COMMAND rq_fuzz domain-gmsh ${RQ_CORPUS}/domain --iterations ${RICCIQUAD_FUZZ_GMSH_ITERATIONS}
                 --timeout ${RICCIQUAD_FUZZ_TIMEOUT}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_domain-gmsh PROPERTIES LABELS fuzz TIMEOUT 900 COST 20)
add_test(NAME fuzz_cli
         COMMAND rq_fuzz_cli $<TARGET_FILE:ricciquad> ${RQ_CORPUS} --runs ${RICCIQUAD_FUZZ_CLI_RUNS}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# A high cost makes CTest start the longest case first, not last, on a fresh build.
set_tests_properties(fuzz_cli PROPERTIES LABELS fuzz TIMEOUT 900 COST 100)
