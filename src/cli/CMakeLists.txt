file(GLOB MOCAPKF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mocapkf ${MOCAPKF_CLI_SOURCES})
target_link_libraries(mocapkf PRIVATE mocapkf_core mocapkf_db mocapkf_batch mocapkf_site CLI11::CLI11 TBB::tbb mocapkf_options)
set_target_properties(mocapkf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Only `synth` uses it (its default source clips); kept off the libraries so their objects do not
# depend on where the checkout lives.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cmd_synth.cpp PROPERTIES
  COMPILE_DEFINITIONS MOCAPKF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
