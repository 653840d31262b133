# libmocapkf_site: `mocapkf browse`, the static web site of an index.
file(GLOB MOCAPKF_SITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocapkf_site STATIC ${MOCAPKF_SITE_SOURCES})
target_include_directories(mocapkf_site PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mocapkf_site PUBLIC mocapkf_core mocapkf_db mocapkf_batch mocapkf_source TBB::tbb PRIVATE mocapkf_options)
# The site's own stylesheet and scripts, written out by every `browse` (see cmake/Embed.cmake).
mocapkf_embed(mocapkf_site site_css ${CMAKE_CURRENT_SOURCE_DIR}/assets/site.css)
mocapkf_embed(mocapkf_site library_js ${CMAKE_CURRENT_SOURCE_DIR}/assets/library.js)
mocapkf_embed(mocapkf_site clip_js ${CMAKE_CURRENT_SOURCE_DIR}/assets/clip.js)
