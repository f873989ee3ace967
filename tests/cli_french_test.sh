#!/usr/bin/env bash
# The command line in French (issue 26 item 4): every verb's --help and CLI11's parse errors under --lang fr or a French
# locale hold no English sentence, and the same commands in English are unchanged. Usage: cli_french_test.sh BUILT_IMUBENCH
set -u
bin="$(realpath "$1")"
fails=0; passes=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passes=$((passes+1)); else echo "FAIL: $name"; fails=$((fails+1)); fi
}
# English words that are not French words too (no "or", "on", "a", "as", "plus", "sur"...).
english='the|of|and|is|are|with|without|from|for|every|each|this|that|its|an|by|not|default|directory|folder|file|files|write|also|only|replace|existing|skip|print|sample|samples|seeds?|override|comma-separated|required|expected|following|value|was|were|convert|could|range|help|message|exit|usage|subcommands?|positionals|text|float|int'
# What is not prose: option names (--out), identifiers (a_b, a.b, a/b, *.yaml, file,kind), <placeholders>, {sets}, `code`, the
# verbs' and arguments' own names.
prose() {
  sed -E 's/`[^`]*`//g; s/--?[A-Za-z][-A-Za-z]*//g; s/<[^>]*>//g; s/\{[^}]*\}//g' |
    tr ' \t()[];' '\n' | sed -E 's/[,:]+$//' | grep -vE '[_./*=@,]' |
    grep -vxE 'run|replay|score|simreal|bench|sweep|report-all|grade|worksheet|campaign|resolve|schema|list|scenario|spec|dir|en|fr|build|imubench|VERBE|OPTIONS|TP' || true
}
english_in() { prose | grep -iwE "^($english)$" | sort -u | tr '\n' ' '; }

for verb in run replay score simreal bench sweep report-all grade worksheet campaign resolve schema list; do
  fr="$("$bin" "$verb" --help --lang fr 2>&1)"
  words="$(printf '%s\n' "$fr" | english_in)"
  check "$verb --help --lang fr has no English word (found: $words)" test -z "$words"
  check "$verb --help --lang fr says Utilisation" bash -c "printf '%s' \"\$1\" | grep -q '^Utilisation : '" _ "$fr"
  en="$(LC_ALL=C.UTF-8 "$bin" "$verb" --help 2>&1)"
  check "$verb --help in English still says Usage" bash -c "printf '%s' \"\$1\" | grep -q '^Usage: '" _ "$en"
  loc="$(LC_ALL=fr_FR.UTF-8 "$bin" "$verb" --help 2>&1)"
  check "$verb --help under a French locale is the --lang fr help" test "$loc" = "$fr"
done
top="$(LC_ALL=fr_FR.UTF-8 "$bin" --help 2>&1)"
check "imubench --help under a French locale: French title" bash -c "printf '%s' \"\$1\" | grep -q '^imubench : un banc'" _ "$top"

# Parse errors: exit 2 in both languages, the option and value kept, French words under --lang fr.
err_case() {  # err_case NAME EXPECTED_FR_REGEX ARGS...
  local name="$1" want="$2"; shift 2
  local en fr rc_en rc_fr
  en="$(LC_ALL=C.UTF-8 "$bin" "$@" 2>&1 >/dev/null)"; rc_en=$?
  fr="$("$bin" "$@" --lang fr 2>&1 >/dev/null)"; rc_fr=$?
  check "$name: exit 2 in English ($rc_en)" test "$rc_en" -eq 2
  check "$name: exit 2 in French ($rc_fr)" test "$rc_fr" -eq 2
  check "$name: French message ($fr)" bash -c "printf '%s' \"\$1\" | grep -qE \"\$2\"" _ "$fr" "$want"
  local words; words="$(printf '%s\n' "$fr" | english_in)"
  check "$name: no English word in '$fr' (found: $words)" test -z "$words"
  check "$name: the English message is CLI11's ($en)" bash -c "printf '%s' \"\$1\" | grep -q '^imubench: .*(see --help)$'" _ "$en"
}
err_case "missing positional" '^imubench : scenario est obligatoire \(voir --help\)$' run
err_case "extra arguments" '^imubench : arguments? inattendus? : ' run a b c
err_case "out of range" '^imubench : --rate : la valeur « 0 » n.est pas comprise entre 0,1 et 100000 ' score x --rate 0
err_case "not a member" '^imubench : --only : « x » n.est pas l.une des valeurs \{end_to_end,sketch,launcher\}' bench --only x
err_case "not a number" '^imubench : --seeds : impossible de convertir « q »' sweep x --param a=1:2:3 --seeds q
err_case "not a finite number" '^imubench : --long-s : .*un nombre fini est attendu' bench --long-s nan
fr="$("$bin" nope --lang fr 2>&1)"
check "unknown verb in French ($fr)" bash -c "printf '%s' \"\$1\" | grep -q '^imubench : verbe inconnu « nope » (verbes possibles : run, '" _ "$fr"
check "--lang de is refused" bash -c "'$bin' resolve x --lang de >/dev/null 2>&1; test \$? -eq 2"

echo "cli_french: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
