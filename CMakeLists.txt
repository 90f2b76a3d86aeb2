cmake_minimum_required(VERSION 3.25)
project(shepherd VERSION 0.1.0 LANGUAGES CXX)

# Shepherd: automatic design of robot-swarm control software for shepherding
# (Garzon Ramos & Birattari, ICRA 2024). Components are libraries, one target each;
# see docs/architecture.md for who may use whom.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHEPHERD_WERROR "Treat compiler warnings as errors" OFF)
option(SHEPHERD_BUILD_TESTS "Build the test suite" ON)
option(SHEPHERD_BUILD_BENCH "Build the benchmarks" ON)
option(SHEPHERD_FUZZ "Build libFuzzer harnesses (clang only)" OFF)

# Fuzzing (fuzz/, docs/fuzzing.md): every library is instrumented for coverage and sanitizers;
# the harnesses add libFuzzer's main when they link.
if(SHEPHERD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHEPHERD_FUZZ needs clang: configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShepherdTargets)

find_package(Threads REQUIRED)
find_package(box2d 2.4 REQUIRED CONFIG)
find_package(Protobuf REQUIRED)
if(NOT Protobuf_PROTOC_EXECUTABLE)  # REQUIRED checks the library only; proto/ needs protoc
  message(FATAL_ERROR "protoc not found: install protobuf-compiler (scripts/install-deps.sh)")
endif()
find_package(absl REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(cppzmq REQUIRED CONFIG)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Math (header-only): the statistics' special functions
find_package(PkgConfig REQUIRED)
# cpp-httplib (the dashboard's HTTP server), Graphviz's library (FSM drawings as SVG) and cairo
# (the report's figures as PDF and PNG).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(worker)
add_subdirectory(master)
add_subdirectory(cli)

if(SHEPHERD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(SHEPHERD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SHEPHERD_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
endif()
# bench/ also holds synthetic_target, which a test runs: added for the tests too.
if(SHEPHERD_BUILD_BENCH OR SHEPHERD_BUILD_TESTS)
  add_subdirectory(bench)
endif()

include(ShepherdPackage)
