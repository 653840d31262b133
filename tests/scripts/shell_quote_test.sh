#!/usr/bin/env bash
# scripts/lib/shell-quote.sh quotes as mocapkf's text::shell_quote does (the same expected
# strings as tests/text/shell_quote_test.cpp), and every word it quotes reaches a program as it is.
# Usage: shell_quote_test.sh SOURCE_DIR (as ctest runs it).
set -euo pipefail
src=$1
. "$src/scripts/lib/shell-quote.sh"
fail=0
expect() {
  local got
  got=$(shell_quote "$1"; printf x)
  got=${got%x}
  [ "$got" = "$2" ] || { printf 'shell_quote_test: %q gave %q, expected %q\n' "$1" "$got" "$2" >&2; fail=1; }
}
expect sample.sqlite sample.sqlite
expect cmu/01_01.bvh cmu/01_01.bvh
expect a@b%c+d,e:f a@b%c+d,e:f
expect '' "''"
expect 'two words' "'two words'"
expect "it's" "'it'\\''s'"
expect "'" "''\\'''"
expect '$(x)' "'\$(x)'"
expect a=b "'a=b'"
expect é "'é'"
expect $'new\nline' $'\'new\nline\''

work=$(mktemp -d "${TMPDIR:-/tmp}/shell_quote_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
for word in "a\"';alert(1);'.bvh" "x'; touch pwned; '.bvh" '$(touch pwned).bvh' '`touch pwned`.bvh' \
    'two  words.bvh' $'new\nline.bvh' "it's" "'" '~/x' '*' '' $'bad\xff.bvh' '!x' '\'; do
  got=$(bash -c "printf '%s|' $(shell_quote "$word")"; printf x)
  [ "${got%x}" = "$word|" ] || { printf 'shell_quote_test: %q came back as %q\n' "$word" "${got%x}" >&2; fail=1; }
done
[ ! -e pwned ] || { echo "shell_quote_test: a quoted word ran a command" >&2; fail=1; }
[ "$fail" = 0 ] && echo "shell_quote_test: ok"
exit "$fail"
