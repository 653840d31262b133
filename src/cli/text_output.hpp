#pragma once
// Names from the user's disk in what the CLI prints. File and joint names are bytes: they may
// be invalid UTF-8 or hold terminal escape codes. The index stores them as they are; output
// makes them safe: JSON with U+FFFD for invalid bytes, text with control characters escaped.
#include <string>
#include <string_view>

#include "text/json_text.hpp"
#include "text/shell_quote.hpp"

namespace mocapkf::cli {

using text::json_text;    // every JSON the CLI prints (invalid UTF-8 becomes U+FFFD)
using text::shell_quote;  // every command the CLI prints for the user to paste

// `text` for a terminal: C0 and C1 control characters (ESC, CR, BEL, ...; tab and newline
// too) and bytes that are not UTF-8 become \xNN; valid UTF-8 is kept.
std::string printable(std::string_view text);

}  // namespace mocapkf::cli
