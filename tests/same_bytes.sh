#!/usr/bin/env bash
# Byte-identity check for refactorings (issue 13): runs every catalogue scenario except the slow pil_* ones with
# --no-video into DIR/<name> and, given a reference directory, cmp's every CSV, metrics.json, scenario.yaml, report.md and PNG.
#   tests/same_bytes.sh record /tmp/ref13            # before a change
#   tests/same_bytes.sh check  /tmp/ref13 /tmp/new13 # after: exit 1 on the first difference list
# Not part of the test suite (it takes minutes). Uses ./build/imubench as built.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="$1"; ref="$2"; new="${3:-}"
run_all() {
  local dir="$1" f name
  mkdir -p "$dir"
  for f in "$here"/scenarios/*.yaml; do
    name="$(basename "$f" .yaml)"
    case "$name" in pil_*) continue ;; esac
    "$here/build/imubench" run "$f" --out "$dir/$name" --no-video --force >"$dir/$name.log" 2>&1 \
      || { echo "run failed: $name (see $dir/$name.log)"; return 1; }
  done
}
case "$mode" in
  record) run_all "$ref" ;;
  check)
    run_all "$new"
    bad=0; n=0
    while IFS= read -r -d '' a; do
      rel="${a#"$ref"/}"; b="$new/$rel"
      n=$((n + 1))
      if ! cmp -s "$a" "$b"; then echo "DIFFERS: $rel"; bad=1; fi
    done < <(find "$ref" -type f \( -name '*.csv' -o -name '*.csv.gz' -o -name metrics.json -o -name scenario.yaml -o -name report.md -o -name tables.xlsx -o -name '*.png' \) -print0)
    echo "compared $n files: $([ "$bad" = 0 ] && echo all identical || echo DIFFERENCES)"
    exit "$bad"
    ;;
  *) echo "usage: $0 record REF | check REF NEW" >&2; exit 2 ;;
esac
