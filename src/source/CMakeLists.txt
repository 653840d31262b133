# libmocapkf_source: reopening an indexed clip's source file (export, browse).
file(GLOB MOCAPKF_SOURCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocapkf_source STATIC ${MOCAPKF_SOURCE_SOURCES})
target_include_directories(mocapkf_source PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mocapkf_source PUBLIC mocapkf_core mocapkf_db mocapkf_batch PRIVATE mocapkf_options)
