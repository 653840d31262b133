# libmocapkf_db: the SQLite index (schema, writer, queries).
file(GLOB MOCAPKF_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocapkf_db STATIC ${MOCAPKF_DB_SOURCES})
target_include_directories(mocapkf_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocapkf_db PUBLIC mocapkf_core SQLite::SQLite3 nlohmann_json::nlohmann_json
                      PRIVATE mocapkf_options zstd::libzstd_shared)
