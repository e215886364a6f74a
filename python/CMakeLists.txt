# The Python module ricciquad._core (nanobind): thin bindings of the core library's pipeline
# (docs/design.md §15); the package's Python code is python/ricciquad/.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT RESULT_VARIABLE nanobind_missing)
if(nanobind_missing)
  message(FATAL_ERROR "nanobind not found for ${Python_EXECUTABLE}: pip install nanobind (scripts/setup does)")
endif()
find_package(nanobind CONFIG REQUIRED)

file(GLOB RQ_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(_core NB_STATIC ${RQ_PYTHON_SOURCES})
target_link_libraries(_core PRIVATE ricciquad_core)
if(TARGET ricciquad_render)
  target_link_libraries(_core PRIVATE ricciquad_render)
  target_compile_definitions(_core PRIVATE RQ_PYTHON_PICTURES=1)
endif()
target_compile_options(_core PRIVATE -Wall -Wextra)

# Type stubs of the extension, generated from its signatures and docstrings.
nanobind_add_stub(_core_stub MODULE _core OUTPUT _core.pyi PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)
install(TARGETS _core LIBRARY DESTINATION ricciquad COMPONENT python)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION ricciquad COMPONENT python)
