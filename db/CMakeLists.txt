# libmocapkf_db: the SQLite index (schema, writer, queries) and clip labelling.
file(GLOB MOCAPKF_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocapkf_db STATIC ${MOCAPKF_DB_SOURCES})
target_include_directories(mocapkf_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocapkf_db PUBLIC mocapkf_core SQLite::SQLite3 nlohmann_json::nlohmann_json
                      PRIVATE mocapkf_options)
# Data tables compiled into the library (see cmake/Embed.cmake and db/data/README.md).
mocapkf_embed(mocapkf_db cmu_index ${CMAKE_CURRENT_SOURCE_DIR}/data/cmu-mocap-index.tsv)
mocapkf_embed(mocapkf_db motion_types ${CMAKE_CURRENT_SOURCE_DIR}/data/motion_types.tsv)
