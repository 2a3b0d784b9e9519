cmake_minimum_required(VERSION 3.25)
project(heed VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEED_WERROR "Treat warnings as errors" ON)
option(HEED_BUILD_TESTS "Build the test suite" ON)
option(HEED_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(HEED_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(HEED_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_library(heed_warnings INTERFACE)
target_compile_options(heed_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(HEED_WERROR)
  target_compile_options(heed_warnings INTERFACE -Werror)
endif()

if(HEED_SANITIZE)
  add_compile_options(-fsanitize=${HEED_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HEED_SANITIZE})
endif()

find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

include(GNUInstallDirs)

# heed_unity_group(TARGET GROUP SOURCE...): the sources of one unity translation unit of TARGET
# (UNITY_BUILD_MODE GROUP; sources in no group are compiled alone). Most of a unit's CPU is
# the headers it shares with its neighbours (the standard library, {fmt}, nlohmann/json, the
# session): compiled once per group instead of once per file (docs/design.md, "Where the
# time goes"). The anonymous namespaces of a group share one unit, so their helpers are
# named apart (the build says so when two collide). A group is kept at most about 25 CPU
# seconds (heed_cli's one unit, about 30, aside), so that the two cores stay busy to the end.
function(heed_unity_group target group)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(${ARGN} PROPERTIES UNITY_GROUP ${target}_${group})
endfunction()

add_subdirectory(src)
add_subdirectory(grammar)
add_subdirectory(dist)  # install rules, man pages, completion, the unit (docs/design.md, "Install")
include(cmake/package.cmake)

if(HEED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEED_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)  # the grammar's own target is in grammar/fuzz
endif()
