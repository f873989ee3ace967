#!/usr/bin/env bash
# Under --lang fr, what the bench writes for a person has no English sentence in it: run (a rig run whose report has the
# verification table and the course notes, a run with IF_INC off, a run that saturates), sweep, replay and list, and
# what they print. The text is read as a person reads it - report.md without its code (fenced blocks, `spans`, link targets),
# report.html and the sweep's index.html without their markup, scripts and code, the xlsx sheet names, the printed
# lines and warnings - and no word of a list of common English words may be left; identifiers (anything with _ . / or a
# digit) are not words. The same runs in English must hit the list (the test can fail).
#   french_test.sh IMUBENCH SOURCE_DIR
set -u
bin="$1"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME COMMAND...
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi
}

# Words a French text never has (none is also a French word: not "on", "a", "or", "but", "son", "file", "as").
english='the|of|is|and|with|not|are|to|for|from|this|that|these|was|were|be|been|by|at|has|have|its|it|which|when|than|only|into|each|every|after|before|between|without|should|must|cannot|none|seed|seeds|run|runs|sample|samples|value|values|mean|best|rows|row|scored|estimator|estimators|warning|directory|frames|saturated|undefined|calibration|wall|steps|after|there|their|here|how|what|where|why|while|does|did|done|off|out|over|under|because'

# The prose of a file as a person reads it, one line per line: markdown / HTML / plain text.
prose() {  # prose KIND FILE
  case "$1" in
    md) perl -0777 -pe 's/```.*?```//gs; s/`[^`\n]*`//g; s/\]\([^)]*\)/]/g' "$2" ;;
    html) perl -0777 -pe 's/<(script|style|code|pre)\b.*?<\/\1>//gis; s/<[^>]*>/ /gs; s/&[a-z]+;|&#[0-9]+;/ /gi' "$2" ;;
    txt) cat "$2" ;;
  esac
}
# The English words left in a file's prose, "FILE: word in its line" each; nothing when it is French throughout.
english_in() {  # english_in KIND FILE
  prose "$1" "$2" | perl -CSD -ne '
    chomp; my $line = $_;
    s/\S*[_.\/0-9@=]\S*//g;                      # identifiers, paths, numbers, keys
    for my $w (split /[^\p{L}\x27-]+/) {
      next if $w eq "";
      print "'"$2"': <$w> in: ", substr($line, 0, 160), "\n" if lc($w) =~ /^('"$english"')$/;
    }'
}
no_english() {  # no_english KIND FILE...: prints the English words found; true when there are none
  local kind="$1" found=""
  shift
  for f in "$@"; do
    [ -f "$f" ] || { echo "  missing: $f"; return 1; }
    [ "$kind" = txt ] || [ -s "$f" ] || { echo "  empty: $f"; return 1; }
    found+="$(english_in "$kind" "$f")"
  done
  [ -z "$found" ] && return 0
  printf '%s\n' "$found" | head -20 | sed 's/^/  /'
  return 1
}
sheet_names() {  # the xlsx's sheet names, one a line
  unzip -p "$1" xl/workbook.xml | perl -ne 'print "$1\n" while /<sheet name="([^"]*)"/g'
}

# 1. A rig run: the verification table, the course notes, the LCD; no video (the panel has its own test).
"$bin" run "$src/scenarios/verification_table.yaml" --lang fr --no-video --out "$tmp/vt" >"$tmp/vt.out" 2>"$tmp/vt.err"
check "run (verification_table) exits 0" test $? -eq 0
check "run: report.md is French" no_english md "$tmp/vt/report.md"
check "run: report.html is French" no_english html "$tmp/vt/report.html"
check "run: what it prints is French" no_english txt "$tmp/vt.out" "$tmp/vt.err"
check "run: the report says where the bench differs from the course" grep -q "^## Où le banc diffère du cours" "$tmp/vt/report.md"
check "run: the scenario's French description heads the report" grep -q "^Le tableau de vérification du cours" "$tmp/vt/report.md"
if command -v unzip >/dev/null 2>&1; then
  sheet_names "$tmp/vt/tables.xlsx" >"$tmp/sheets.txt"
  check "run: tables.xlsx has its sheets" test -s "$tmp/sheets.txt"
  check "run: tables.xlsx's sheet names are French" no_english txt "$tmp/sheets.txt"
else
  echo "SKIP tables.xlsx's sheet names (no unzip in PATH)"
fi

# 2. IF_INC off (the course's §16.2 CTRL3_C = 0x02) and a ±2 g accelerometer that saturates: their warnings in French.
"$bin" run "$src/scenarios/shake.yaml" --lang fr --no-video --duration 5 --set firmware.registers.CTRL1_XL=0x60 \
  --out "$tmp/sat" >"$tmp/sat.out" 2>"$tmp/sat.err"
check "run (shake at ±2 g) exits 0" test $? -eq 0
check "run: the saturation is said, in French" grep -q "accéléromètre saturé" "$tmp/sat.err"
check "run: its warnings say « avertissement »" grep -q '^imubench : avertissement : ' "$tmp/sat.err"
sed 's/^imubench : avertissement : //' "$tmp/sat.err" >"$tmp/sat.warnings"
check "run: its warnings are French" no_english txt "$tmp/sat.warnings"
check "run: its report is French" no_english md "$tmp/sat/report.md"
"$bin" run "$src/scenarios/spin_36dps.yaml" --lang fr --no-video --duration 3 --set firmware.registers.CTRL3_C=0x02 \
  --set firmware.calibration_samples=100 --out "$tmp/inc" >"$tmp/inc.out" 2>"$tmp/inc.err"
check "run (CTRL3_C 0x02) exits 0" test $? -eq 0
check "run: IF_INC's explanation is French" grep -q "IF_INC est à 0" "$tmp/inc.err"
sed 's/^imubench: warning: //' "$tmp/inc.err" >"$tmp/inc.warnings"
check "run: the IF_INC warning is French" no_english txt "$tmp/inc.warnings"
check "run: the IF_INC report is French" no_english md "$tmp/inc/report.md"

# 3. A sweep: its index page, its summary line.
"$bin" sweep "$src/scenarios/spin_36dps.yaml" --param estimators.complementary.cutoff_hz=0.2:1:3 --set duration_s=6 --lang fr \
  --out "$tmp/sw" >"$tmp/sw.out" 2>"$tmp/sw.err"
check "sweep exits 0" test $? -eq 0
check "sweep: index.html is French" no_english html "$tmp/sw/index.html"
check "sweep: what it prints is French" no_english txt "$tmp/sw.out"

# 4. A replay of the rig run's truth (it has the gyro and accelerometer columns, and the truth to score against).
"$bin" replay --input "$tmp/vt/truth.csv" --rate 1000 --estimators madgwick,accel_tilt --lang fr --out "$tmp/rp" \
  >"$tmp/rp.out" 2>"$tmp/rp.err"
check "replay exits 0" test $? -eq 0
check "replay: what it prints is French" no_english txt "$tmp/rp.out" "$tmp/rp.err"

# 5. list: every scenario's French description.
"$bin" list --lang fr >"$tmp/list.out" 2>&1
check "list --lang fr exits 0" test $? -eq 0
check "list --lang fr: every description is French" no_english txt "$tmp/list.out"

# 6. score and simreal on a recording made of a run's truth (its q_* renamed true_q_*: the truth to score against).
"$bin" run "$src/scenarios/spin_36dps.yaml" --duration 6 --no-video --out "$tmp/recrun" >/dev/null 2>&1
mkdir -p "$tmp/rec"
sed '1s/,q_w,q_x,q_y,q_z,/,true_q_w,true_q_x,true_q_y,true_q_z,/' "$tmp/recrun/truth.csv" >"$tmp/rec/spin.csv"
"$bin" score "$tmp/rec" --rate 1000 --estimators madgwick,vqf --lang fr --out "$tmp/sco" >"$tmp/sco.out" 2>"$tmp/sco.err"
check "score exits 0" test $? -eq 0
check "score: what it prints is French" no_english txt "$tmp/sco.out" "$tmp/sco.err"
check "score: score.md is French" no_english md "$tmp/sco/score.md"
"$bin" simreal "$tmp/rec" --no-synthetic --estimators madgwick,vqf --jobs 1 --lang fr --out "$tmp/sr" >"$tmp/sr.out" 2>"$tmp/sr.err"
check "simreal exits 0" test $? -eq 0
check "simreal: what it prints is French" no_english txt "$tmp/sr.out" "$tmp/sr.err"
check "simreal: simreal.md is French" no_english md "$tmp/sr/simreal.md"

# 7. campaign: its page and what it prints.
printf 'scenarios: [%s]\nset: { duration_s: 3 }\nestimators: [madgwick]\ndevices: 2\npass: "tilt_rms_deg < 1"\n' \
  "$src/scenarios/spin_36dps.yaml" >"$tmp/camp.yaml"
"$bin" campaign "$tmp/camp.yaml" --lang fr --out "$tmp/camp" >"$tmp/camp.out" 2>"$tmp/camp.err"
check "campaign exits 0" test $? -eq 0
check "campaign: what it prints is French" no_english txt "$tmp/camp.out" "$tmp/camp.err"
check "campaign: campaign.md is French" no_english md "$tmp/camp/campaign.md"
check "campaign: index.html is French" no_english html "$tmp/camp/index.html"

# 8. report-all on a folder of one scenario, with its runs' index; worksheet for two students (their pages and the key).
mkdir -p "$tmp/cat"
sed 's/^duration_s: .*/duration_s: 4/' "$src/scenarios/spin_36dps.yaml" | sed 's/for_s: 5 }/for_s: 1 }/' >"$tmp/cat/spin.yaml"
"$bin" report-all --dir "$tmp/cat" --runs "$tmp/catruns" --lang fr >"$tmp/cat.out" 2>"$tmp/cat.err"
check "report-all exits 0" test $? -eq 0
check "report-all: what it prints is French" no_english txt "$tmp/cat.out" "$tmp/cat.err"
check "report-all: its index.html is French" no_english html "$tmp/catruns/index.html"
"$bin" worksheet "$src/scenarios/tp/s6_4_calibration.yaml" --student Alice --student Bob --lang fr --no-video \
  --out "$tmp/ws" >"$tmp/ws.out" 2>"$tmp/ws.err"
check "worksheet exits 0" test $? -eq 0
check "worksheet: what it prints is French" no_english txt "$tmp/ws.out" "$tmp/ws.err"
check "worksheet: the teacher's page is French" no_english html "$tmp/ws/index.html"
check "worksheet: the student's page is French" no_english html "$tmp/ws/students/Alice/worksheet.html"

# The check itself finds English: the same report in English is caught.
"$bin" run "$src/scenarios/spin_36dps.yaml" --lang en --no-video --duration 3 --out "$tmp/en" >/dev/null 2>&1
if no_english md "$tmp/en/report.md" >/dev/null; then
  echo "FAIL the English report is caught (the test can fail)"
  fail=1
else
  echo "ok   the English report is caught (the test can fail)"
fi

exit "$fail"
