#!/usr/bin/env bash
# Every relative link of README.md and docs/*.md resolves: the file (or folder) it names exists, and a #fragment names
# a heading of that page (GitHub's anchors: lower case, punctuation dropped, spaces to '-', '-1', '-2'… for repeats).
# Links inside fenced code blocks and code spans are not links. Prints each broken link as FILE:LINE: target (why);
# exit 1 if there is one.
set -uo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root" || exit 2
export LC_ALL=C.UTF-8  # [[:alnum:]] and \L know accented letters

# The anchors of a Markdown file, one a line.
anchors() {
  awk '/^```/ { fence = !fence; next } !fence && /^#+ / { sub(/^#+ +/, ""); sub(/ +#* *$/, ""); print }' "$1" |
    sed -e 's/.*/\L&/' -e 's/[^[:alnum:] _-]//g' -e 's/ /-/g' |
    awk '{ n = seen[$0]++; print (n ? $0 "-" n : $0) }'
}

# Every link target of a Markdown file: LINE<TAB>TARGET, code blocks and code spans left out.
links() {
  awk '/^```/ { fence = !fence; next }
       !fence {
         s = $0; gsub(/``[^`]*``/, "", s); gsub(/`[^`]*`/, "", s)
         while (match(s, /\]\([^) ]+( "[^"]*")?\)/)) {
           target = substr(s, RSTART + 2, RLENGTH - 3); sub(/ .*/, "", target)
           print NR "\t" target
           s = substr(s, RSTART + RLENGTH)
         }
       }' "$1"
}

declare -A anchors_of  # page -> its anchors, one a line, computed once
files=(README.md)
while IFS= read -r f; do files+=("$f"); done < <(find docs -name '*.md' | sort)
bad=0 count=0
for f in "${files[@]}"; do
  dir="$(dirname "$f")"
  while IFS=$'\t' read -r line target; do
    case "$target" in
      http://* | https://* | mailto:*) continue ;;
    esac
    count=$((count + 1))
    path="${target%%#*}"
    fragment=""
    [[ "$target" == *"#"* ]] && fragment="${target#*#}"
    if [ -z "$path" ]; then
      page="$f"
    else
      page="$dir/$path"
      if [ ! -e "$page" ]; then
        echo "$f:$line: $target (no such file: $page)"
        bad=1
        continue
      fi
    fi
    [ -n "$fragment" ] || continue
    if [[ "$page" != *.md ]] || [ -d "$page" ]; then
      echo "$f:$line: $target (a #fragment on something that is not a Markdown page)"
      bad=1
      continue
    fi
    [ -n "${anchors_of[$page]+set}" ] || anchors_of[$page]="$(anchors "$page")"
    if ! grep -qxF -- "$fragment" <<<"${anchors_of[$page]}"; then
      echo "$f:$line: $target (no heading of $page has the anchor #$fragment)"
      bad=1
    fi
  done < <(links "$f")
done
[ "$bad" = 0 ] && echo "docs links: $count relative links in ${#files[@]} pages, every one resolves"
exit "$bad"
