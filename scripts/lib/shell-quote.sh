# Sourced by the scripts that print commands to paste (run.sh, fetch-cmu.sh). Quotes one word for
# the shell the way mocapkf quotes the commands it prints (text::shell_quote in
# src/text/shell_quote.hpp): as it is when it is not empty and holds only letters, digits and
# @%+,./:_-, else in single quotes, each ' inside written '\''. The letters are spelt out so
# that no locale widens the set.
#   shell_quote WORD
shell_quote() {
  local plain='abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789@%+,./:_-'
  if [[ -n $1 && $1 != *[!$plain]* ]]; then
    printf '%s' "$1"
  else
    local q="'\\''"
    printf "'%s'" "${1//\'/$q}"
  fi
}
