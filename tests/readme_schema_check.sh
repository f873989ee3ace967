#!/usr/bin/env bash
# docs/scenario-reference.md "Every key" is `imubench schema` (the schema's tables): prints the difference and exits 1 if
# they drift apart.
set -uo pipefail
bin="$1"; src="$2"
page="$src/docs/scenario-reference.md"
[ -f "$page" ] || { echo "$page: missing"; exit 1; }
grep -q '^<!-- schema:begin' "$page" && grep -q '^<!-- schema:end' "$page" ||
  { echo "$page: no <!-- schema:begin --> ... <!-- schema:end --> block"; exit 1; }
want="$(sed -n '/^<!-- schema:begin/,/^<!-- schema:end/p' "$page" | sed '1d;$d')"
got="$("$bin" schema)" || { echo "imubench schema failed"; exit 1; }
if [ "$want" != "$got" ]; then
  echo "docs/scenario-reference.md's key table differs from \`imubench schema\` (regenerate it: ./imubench schema):"
  diff <(printf '%s\n' "$want") <(printf '%s\n' "$got")
  exit 1
fi
echo "docs/scenario-reference.md key table: $(printf '%s\n' "$got" | wc -l) lines, equal to imubench schema"
