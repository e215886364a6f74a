# A C++ project that uses the installed core library the documented way (docs/python.md, "C++"):
# the find_package test (tests/consumer/run.cmake) builds and runs it against a fresh install.
cmake_minimum_required(VERSION 3.20)
project(ricciquad_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ricciquad 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ricciquad::core)
