find_package(benchmark REQUIRED)
# What the benchmarks share (support/): a real clip with its positions and curve, and main().
add_library(mocapkf_bench_support STATIC support/analysed_clip.cpp support/bench_main.cpp)
target_include_directories(mocapkf_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mocapkf_bench_support PUBLIC mocapkf_core benchmark::benchmark PRIVATE mocapkf_options)
target_compile_definitions(mocapkf_bench_support PRIVATE MOCAPKF_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# One benchmark binary per *_bench.cpp file.
file(GLOB MOCAPKF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${MOCAPKF_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mocapkf_bench_support mocapkf_core mocapkf_db benchmark::benchmark mocapkf_options)
  target_compile_definitions(${name} PRIVATE MOCAPKF_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()

# The parse floor of scripts/bench.sh: a tiny program on its own, no library of ours.
add_executable(parse_floor parse_floor.cpp)
target_link_libraries(parse_floor PRIVATE mocapkf_options Threads::Threads)
set_target_properties(parse_floor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# The report behind docs/evaluation.md's nearopt and budget tables (not a benchmark).
add_executable(quality_eval quality_eval.cpp)
target_link_libraries(quality_eval PRIVATE mocapkf_core mocapkf_options)
set_target_properties(quality_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# The report behind docs/animation.md's budget tables: linear and cubic budget, cubic's exact minimum.
add_executable(cubic_eval cubic_eval.cpp)
target_link_libraries(cubic_eval PRIVATE mocapkf_core mocapkf_options)
set_target_properties(cubic_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
