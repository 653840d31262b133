# libFuzzer targets (MOCAPKF_FUZZ=ON, clang only; scripts/fuzz.sh builds them into build-fuzz/).
# Every crasher ever found goes to tests/fuzz/crashers/, which the normal suite replays
# (tests/io/fuzz_crashers_test.cpp).
foreach(target bvh asf amc analysis)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mocapkf_core mocapkf_options)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE MOCAPKF_FUZZ_SKELETON="${PROJECT_SOURCE_DIR}/tests/data/cmu_asfamc/09-run.asf")
endforeach()
