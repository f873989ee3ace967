#!/usr/bin/env bash
# README "Every key" is `imubench schema` (the schema's tables): prints the difference and exits 1 if they drift apart.
set -uo pipefail
bin="$1"; src="$2"
want="$(sed -n '/<!-- schema:begin/,/<!-- schema:end/p' "$src/README.md" | sed '1d;$d')"
got="$("$bin" schema)" || { echo "imubench schema failed"; exit 1; }
if [ "$want" != "$got" ]; then
  echo "README.md's key table differs from \`imubench schema\` (regenerate it: ./imubench schema):"
  diff <(printf '%s\n' "$want") <(printf '%s\n' "$got")
  exit 1
fi
echo "README key table: $(printf '%s\n' "$got" | wc -l) lines, equal to imubench schema"
