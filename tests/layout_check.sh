#!/usr/bin/env bash
# docs/layout.md: app/'s includes point one way, cli -> verbs -> outputs -> pipeline -> config -> {sim, sensors,
# estimators, avr} (the verbs' engines drive; the writers never include an engine),
# every room and sim/ may use app/util/, and estimators/ (the firmware) includes nothing outside itself.
# Prints every include against an arrow; exit 1 if there is one.
set -uo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root" || exit 2
allowed() {  # $1 = including file's room, $2 = included file's room
  case "$1" in
    cli) return 0 ;;
    verbs) [[ "$2" =~ ^(verbs|outputs|pipeline|config|util|lib|firmware)$ ]] ;;
    outputs) [[ "$2" =~ ^(outputs|pipeline|config|util|lib|firmware)$ ]] ;;
    pipeline) [[ "$2" =~ ^(pipeline|config|util|lib|firmware)$ ]] ;;
    config) [[ "$2" =~ ^(config|util|lib|firmware)$ ]] ;;
    util) [[ "$2" =~ ^(util)$ ]] ;;
    lib) [[ "$2" =~ ^(util|lib|firmware)$ ]] ;;
    firmware) [[ "$2" = firmware ]] ;;
    *) return 1 ;;
  esac
}
room_of() {
  case "$1" in
    app/cli/*) echo cli ;; app/verbs/*) echo verbs ;; app/outputs/*) echo outputs ;; app/pipeline/*) echo pipeline ;;
    app/config/*) echo config ;; app/util/*) echo util ;; app/*) echo app-root ;;
    estimators/*) echo firmware ;; sim/* | sensors/* | avr/*) echo lib ;; *) echo other ;;
  esac
}
bad=0
while IFS= read -r file; do
  from="$(room_of "$file")"
  [ "$from" = app-root ] && { echo "$file: a file outside app/'s rooms"; bad=1; continue; }
  while IFS= read -r inc; do
    to="$(room_of "$inc")"
    [ "$to" = other ] && continue
    if ! allowed "$from" "$to"; then echo "$file includes $inc ($from -> $to)"; bad=1; fi
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file" |
           while IFS= read -r p; do
             # estimators/ includes its neighbours by bare name
             if [ "$from" = firmware ] && [[ "$p" != */* ]]; then echo "estimators/$p"; else echo "$p"; fi
           done)
done < <(find app sim sensors avr estimators -type f \( -name '*.cc' -o -name '*.h' -o -name '*.cpp' \) | sort)
[ "$bad" = 0 ] && echo "layout: every include points along the arrows"
exit "$bad"
