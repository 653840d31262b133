# mocapkf_embed(<target> <symbol> <file>): compiles <file>'s bytes into <target> as
#   std::string_view mocapkf::embedded::<symbol>();
# so data tables (joint roles, motion-type rules, the CMU trial index) stay data files in the
# repository yet the binary needs nothing at run time. Declare the function where it is used.
function(mocapkf_embed target symbol file)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DSYMBOL=${symbol} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
    DEPENDS ${file} ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
    COMMENT "Embedding ${file}")
  target_sources(${target} PRIVATE ${out})
endfunction()
