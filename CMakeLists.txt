cmake_minimum_required(VERSION 3.25)
project(mocapkf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOCAPKF_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MOCAPKF_BENCHMARKS "Build the Google Benchmark micro-benchmarks" OFF)
option(MOCAPKF_TESTS "Build the GoogleTest suite" ON)
# scripts/build.sh (so also test.sh, run.sh and CI) turns this on: the tree is warning-free with
# Debian 12's g++ in both the Release and the sanitizer build. Off for plain `cmake`, so a newer
# compiler's new warnings do not stop someone else's build.
option(MOCAPKF_WERROR "Treat compiler warnings as errors" OFF)
option(MOCAPKF_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; ASan+UBSan)" OFF)

find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(zstd REQUIRED)

# Warnings and sanitizers for every target of ours, through one interface target.
add_library(mocapkf_options INTERFACE)
target_compile_options(mocapkf_options INTERFACE -Wall -Wextra -Wpedantic)
if(MOCAPKF_WERROR)
  target_compile_options(mocapkf_options INTERFACE -Werror)
endif()
if(MOCAPKF_SANITIZE)
  # vptr is left out: oneTBB's graph_task::destruct_and_deallocate (detail/_flow_graph_impl.h)
  # static_casts `this` to the derived task type after running its destructor, only to hand the
  # pointer to its allocator, and UBSan's vptr check aborts every flow-graph run on that cast.
  # GCC has no per-header ignore list, and the only polymorphism of ours is the Selector interface.
  target_compile_options(mocapkf_options INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mocapkf_options INTERFACE -fsanitize=address,undefined)
endif()
if(MOCAPKF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOCAPKF_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for the fuzzer plus ASan/UBSan in everything of ours; the targets add -fsanitize=fuzzer.
  target_compile_options(mocapkf_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  target_link_options(mocapkf_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(mocapkf_options INTERFACE MOCAPKF_VERSION="${PROJECT_VERSION}")

include(cmake/Embed.cmake)
add_subdirectory(src)      # libmocapkf_core: one clip, no threads, no SQL, no printing
add_subdirectory(db)       # libmocapkf_db: the SQLite index
add_subdirectory(batch)    # libmocapkf_batch: the oneTBB flow graph
add_subdirectory(src/source) # libmocapkf_source: reopening an indexed clip's source file
add_subdirectory(src/site) # libmocapkf_site: the static web site of an index (browse)
add_subdirectory(src/cli)  # the mocapkf executable

# The first run (scripts/run.sh) installs only what the product needs: without GoogleTest (which
# scripts/setup.sh --test installs) the suite is not configured, and scripts/test.sh's ctest,
# run with --no-tests=error, fails rather than passing on no tests.
if(MOCAPKF_TESTS)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "GoogleTest not installed: the tests are not configured (./scripts/test.sh installs and runs them)")
  endif()
endif()
if(MOCAPKF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MOCAPKF_BENCHMARKS)
  add_subdirectory(bench)
endif()
