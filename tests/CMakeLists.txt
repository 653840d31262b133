find_package(GTest REQUIRED)
include(GoogleTest)
# One test binary per *_test.cpp file anywhere under tests/ (tests/<module>/..._test.cpp mirrors
# src/<module>), so a module's tests build and fail on their own. The binary is named after the
# file, so file names must be unique across the tree; shared helpers live in tests/support/.
file(GLOB_RECURSE MOCAPKF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER MOCAPKF_TEST_SOURCES EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/(data|browser/node_modules|gltf/node_modules)/")
set(MOCAPKF_TEST_NAMES "")
foreach(src ${MOCAPKF_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name IN_LIST MOCAPKF_TEST_NAMES)
    message(FATAL_ERROR "Two test files are named ${name}.cpp (one is ${src}): test file names must be unique under tests/")
  endif()
  list(APPEND MOCAPKF_TEST_NAMES ${name})
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE mocapkf_core mocapkf_db mocapkf_batch mocapkf_site TBB::tbb GTest::gtest_main mocapkf_options)
  target_compile_definitions(${name} PRIVATE
    MOCAPKF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MOCAPKF_ERROR_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/error_corpus"
    MOCAPKF_FUZZ_CRASHERS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/crashers"
    MOCAPKF_BINARY="$<TARGET_FILE:mocapkf>")
  add_dependencies(${name} mocapkf)
  if(MOCAPKF_SANITIZE)
    # GCC 12's -Wmaybe-uninitialized is unreliable under -fsanitize instrumentation: it reports
    # false positives inside libstdc++'s std::regex, which some tests use. A warning there only.
    target_compile_options(${name} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# One ctest test per *_test.sh under tests/ (shell-level tests of scripts/), run as
# `bash FILE SOURCE_DIR MOCAPKF_BINARY`.
file(GLOB_RECURSE MOCAPKF_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh)
# The Slurm test takes other arguments and runs serially; it is registered below.
list(FILTER MOCAPKF_SCRIPT_TESTS EXCLUDE REGEX "/slurm/|/node_modules/")
foreach(script ${MOCAPKF_SCRIPT_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script.${name} COMMAND bash ${script} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mocapkf>)
  set_tests_properties(script.${name} PROPERTIES TIMEOUT 120)
endforeach()

# The browse site in a real browser: the system Chromium driven by puppeteer-core (installed into
# tests/browser/node_modules by scripts/setup.sh with `npm ci`).
add_test(NAME browser.browse
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/browse.test.js $<TARGET_FILE:mocapkf> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(browser.browse PROPERTIES TIMEOUT 300)
# The library page at 25,000 clips (rows of a tests/data site, repeated): counts, filter, search,
# sort and scrolling with a bounded DOM.
add_test(NAME browser.library_25k
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/library_scale.js $<TARGET_FILE:mocapkf> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(browser.library_25k PROPERTIES TIMEOUT 120)

# The .glb files of `extract --gltf` re-imported: Khronos's glTF-Validator and three.js's
# GLTFLoader + AnimationMixer in node (tests/gltf/node_modules, installed by scripts/setup.sh).
add_test(NAME gltf.reimport_threejs
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/gltf/reimport.test.mjs $<TARGET_FILE:mocapkf> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(gltf.reimport_threejs PROPERTIES TIMEOUT 300)

# The same files re-imported by Debian's Blender, headless, through scripts/blender/import_mocapkf.py.
add_test(NAME gltf.reimport_blender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf/blender_reimport.sh $<TARGET_FILE:mocapkf> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(gltf.reimport_blender PROPERTIES TIMEOUT 900)

# The Slurm array job on a real local Slurm (munged, slurmctld, slurmd started by the script);
# root only, skipped (exit 77) elsewhere. `ctest -L slurm` runs it alone.
add_test(NAME slurm_array_job COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:mocapkf>)
set_tests_properties(slurm_array_job PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# Each libFuzzer target for 60 s (`ctest -L fuzz`), from the fuzz build scripts/fuzz.sh makes in
# build-fuzz/ (clang, a separate tree). Where that build does not exist (a fresh clone, CI) the
# tests report themselves skipped (exit 77): they run only where someone built the targets.
foreach(target bvh asf amc analysis)
  add_test(NAME fuzz.${target} COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --no-build --seconds 60 ${target})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
