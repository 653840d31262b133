#pragma once
// The one way a command the user is shown to copy gets its words: file names are bytes and may
// hold quotes, `;`, `$(…)`, backticks, spaces or newlines, which a pasted command must pass to
// the program as they are instead of running them.
#include <string>
#include <string_view>
#include <vector>

namespace mocapkf::text {

// `word` as one POSIX shell word: as it is when it is not empty and holds only letters, digits
// and @%+,./:_- (nothing any shell expands or splits), else in single quotes, where the shell
// takes every byte literally, newlines included; each ' inside is written '\'' (close the
// quote, an escaped quote, reopen).
std::string shell_quote(std::string_view word);

// `words` quoted one by one and joined by spaces: a command line to paste.
std::string shell_command(const std::vector<std::string>& words);

}  // namespace mocapkf::text
