file(GLOB MOCAPKF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mocapkf ${MOCAPKF_CLI_SOURCES})
target_link_libraries(mocapkf PRIVATE mocapkf_core mocapkf_db mocapkf_batch mocapkf_source mocapkf_site CLI11::CLI11 TBB::tbb mocapkf_options)
set_target_properties(mocapkf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
