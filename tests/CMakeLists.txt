find_package(GTest REQUIRED)
include(GoogleTest)
# One test binary per *_test.cpp file anywhere under tests/ (tests/<module>/..._test.cpp mirrors
# src/<module>), so a module's tests build and fail on their own. The binary is named after the
# file, so file names must be unique across the tree; shared helpers live in tests/support/.
file(GLOB_RECURSE MOCAPKF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER MOCAPKF_TEST_SOURCES EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/data/")
set(MOCAPKF_TEST_NAMES "")
foreach(src ${MOCAPKF_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name IN_LIST MOCAPKF_TEST_NAMES)
    message(FATAL_ERROR "Two test files are named ${name}.cpp (one is ${src}): test file names must be unique under tests/")
  endif()
  list(APPEND MOCAPKF_TEST_NAMES ${name})
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE mocapkf_core mocapkf_db mocapkf_batch TBB::tbb GTest::gtest_main mocapkf_options)
  target_compile_definitions(${name} PRIVATE
    MOCAPKF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MOCAPKF_BINARY="$<TARGET_FILE:mocapkf>")
  add_dependencies(${name} mocapkf)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
