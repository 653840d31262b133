# Script mode: writes OUT, a C++ file defining mocapkf::embedded::SYMBOL() over the bytes of IN.
file(READ ${IN} hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n" bytes "${bytes}")
file(WRITE ${OUT} "// Generated from ${IN} by cmake/EmbedFile.cmake; do not edit.\n#include <string_view>\n"
  "namespace mocapkf::embedded {\nnamespace { const unsigned char data_[] = {\n${bytes}0}; }\n"
  "std::string_view ${SYMBOL}() { return {reinterpret_cast<const char*>(data_), ${size}}; }\n}\n")
