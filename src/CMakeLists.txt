# Every .cpp under these module folders belongs to the core library; new files need no edit here.
file(GLOB MOCAPKF_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/features/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/keyframes/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/labels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/text/*.cpp)
add_library(mocapkf_core STATIC ${MOCAPKF_CORE_SOURCES})
# Its selects on floating-point values vectorise only when the compiler may evaluate both arms
# (no value changes: traps are never enabled).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/eval/euler_batch.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
# Their square roots vectorise only without errno (no value changes: every argument is positive).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/eval/interpolator.cpp ${CMAKE_CURRENT_SOURCE_DIR}/eval/position_error.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-math-errno)
mocapkf_embed(mocapkf_core role_table ${CMAKE_CURRENT_SOURCE_DIR}/features/roles.tsv)
# The labelling tables (see src/labels/data/README.md).
mocapkf_embed(mocapkf_core cmu_index ${CMAKE_CURRENT_SOURCE_DIR}/labels/data/cmu-mocap-index.tsv)
mocapkf_embed(mocapkf_core motion_types ${CMAKE_CURRENT_SOURCE_DIR}/labels/data/motion_types.tsv)
target_include_directories(mocapkf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mocapkf_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE mocapkf_options)
# The glTF container (Debian's libtinygltf-dev, a shared library there): gltf/writer.cpp only.
target_link_libraries(mocapkf_core PUBLIC TinyGLTF::TinyGLTF)
