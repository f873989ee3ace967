#!/usr/bin/env bash
# imubench worksheet and grade --worksheets as a teacher meets them (docs/tp.en.md): every TP scenario gives each
# student a worksheet without any answer in it (every file searched, the xlsx unzipped), a key whose values are the run's
# own (recomputed here from the key's imu.csv), neighbours with different devices, one wrong cell flagged and only that
# one, and bad input refused with its file and line, nothing written. Usage: worksheet_test.sh BUILT_IMUBENCH SOURCE_DIR
set -u
bin="$1"; src="$2"
export IMUBENCH_HOME="$src"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passes=0; fails=0
pass() { passes=$((passes+1)); }
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
check() { local what="$1"; shift; if "$@"; then pass; else fail "$what"; fi; }
tp="$src/scenarios/tp"
# The xlsx is a zip: without unzip its answers could not be searched, and the test would prove nothing.
command -v unzip >/dev/null 2>&1 || { echo "FAIL: unzip not in PATH (apt-get install unzip; the launcher installs it)"; exit 1; }
lean=(--no-video --set outputs.plots=false --set outputs.report=false)

# The key's value of a cell.
keyval() { awk -F, -v c="$2" '$1 == c { print $2 }' "$1"; }
# |a - b| <= tol
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }

# No key value in any of a student's files: whole tokens (a measured sample printed with 6 decimals is not the key's mean
# printed with 3), the xlsx unzipped. Values shorter than 4 characters ("2", "0.0") are too common to search for; each
# run's key has many longer ones (checked: at least 5 searched).
no_answer_in() {  # STUDENT_DIR KEY_CSV
  local sdir="$1" key="$2" flat="$tmp/flat" n=0 leak=""
  rm -rf "$flat"; mkdir -p "$flat"
  cp -r "$sdir"/. "$flat/"
  for x in "$flat"/*.xlsx; do
    [ -e "$x" ] || continue
    mkdir "$x.d" && unzip -q "$x" -d "$x.d" && rm "$x" || { echo "cannot unzip $x"; return 1; }
  done
  while IFS=, read -r cell value _; do
    [ "$cell" = cell ] && continue
    [ ${#value} -ge 4 ] || continue
    n=$((n+1))
    # As the key writes it, everywhere; with a decimal comma, where a comma is no field separator (not in a CSV).
    local hits
    hits="$(grep -rlaFw -- "$value" "$flat"; grep -rlaFw --exclude='*.csv' -- "${value/./,}" "$flat")"
    [ -z "$hits" ] || leak="$leak $cell=$value($(echo "$hits" | sed "s|$flat/||" | tr '\n' ' '))"
  done <"$key"
  [ "$n" -ge 5 ] || { echo "only $n key values searched in $sdir"; return 1; }
  [ -z "$leak" ] || { echo "answers in $sdir:$leak"; return 1; }
}

# 1. §5.1 wedges, with its plots (measurements.png searched too), two students, French.
"$bin" worksheet "$tp/s5_1_wedges.yaml" --student Alice --student "Élodie" --lang fr --no-video \
  --set outputs.report=false --out "$tmp/w" >"$tmp/stdout" 2>"$tmp/stderr" || fail "worksheet s5_1_wedges: $(cat "$tmp/stderr")"
for n in Alice Élodie; do
  for f in worksheet.csv worksheet.xlsx worksheet.html measurements.csv measurements.png; do
    check "students/$n/$f" test -s "$tmp/w/students/$n/$f"
  done
  for f in key.csv key.xlsx imu.csv truth.csv tables.xlsx scenario.yaml metrics.json; do check "key/$n/$f" test -s "$tmp/w/key/$n/$f"; done
  check "no truth, no calibrated columns in the student's folder" \
    bash -c "! ls '$tmp/w/students/$n' | grep -q truth && ! head -1 '$tmp/w/students/$n/measurements.csv' | grep -q cal_"
  check "worksheet.csv: the key's cells, blank" \
    bash -c "diff <(echo cell,value; tail -n +2 '$tmp/w/key/$n/key.csv' | cut -d, -f1 | sed 's/\$/,/') '$tmp/w/students/$n/worksheet.csv'"
  no_answer_in "$tmp/w/students/$n" "$tmp/w/key/$n/key.csv" && pass || fail "an answer in students/$n"
done
check "index.html: the teacher's page links each student's worksheet and key" \
  bash -c "grep -q 'students/%C3%89lodie/worksheet.html' '$tmp/w/index.html' && grep -q 'key/Alice/key.csv' '$tmp/w/index.html'"
check "seed stated on the worksheet (FNV-1a of the name)" \
  grep -q "graine $(awk -F, '$1 == "Alice" { print $2 }' "$tmp/w/class.csv")" "$tmp/w/students/Alice/worksheet.html"
check "the xlsx's sheets are protected, its answer cells unlocked" \
  bash -c "unzip -p '$tmp/w/students/Alice/worksheet.xlsx' xl/worksheets/sheet2.xml | grep -q '<sheetProtection' &&
           unzip -p '$tmp/w/students/Alice/worksheet.xlsx' xl/styles.xml | grep -q 'locked=\"0\"'"
check "worksheet.html: its script runs under the page's CSP nonce, nothing inline without it" \
  bash -c "grep -q \"script-src 'nonce-\" '$tmp/w/students/Alice/worksheet.html' && ! grep -q 'unsafe-inline.*script\|onclick=' '$tmp/w/students/Alice/worksheet.html'"

# The page's script (under its CSP nonce) saves the filled cells as worksheet.csv: run in node against a minimal DOM
# (no browser here), a decimal comma quoted, every cell in the page's order, the header first.
html="$tmp/w/students/Alice/worksheet.html"
if command -v node >/dev/null 2>&1; then
  nonce=$(grep -o "script-src 'nonce-[0-9a-f]*'" "$html" | sed "s/.*nonce-//; s/'//")
  check "the script tag carries the CSP's nonce" grep -q "<script nonce=\"$nonce\">" "$html"
  sed -n '/<script nonce=/,/<\/script>/p' "$html" | sed 's/<script nonce="[0-9a-f]*">//; s/<\/script>//' >"$tmp/page.js"
  grep -o 'data-cell="[^"]*"' "$html" | sed 's/data-cell="//; s/"$//' >"$tmp/cells.txt"
  cat >"$tmp/dom.js" <<'JS'
const fs = require('fs');
const cells = fs.readFileSync(process.argv[3], 'utf8').trim().split('\n');
const inputs = cells.map((c, i) => ({ dataset: { cell: c }, value: i === 0 ? '0,71' : i === 1 ? ' 45 ' : '',
                                      addEventListener() {} }));
let onSave = null, saved = null, name = null;
global.localStorage = { getItem: () => null, setItem() {} };
global.Blob = function (parts) { this.text = parts.join(''); };
global.URL = { createObjectURL: (b) => { saved = b.text; return 'blob:x'; } };
global.document = {
  body: { dataset: { student: 'Alice', scenario: 's' }, appendChild() {} },
  querySelectorAll: () => inputs,
  getElementById: (id) => (id === 'save' ? { addEventListener: (e, f) => { onSave = f; } } : null),
  createElement: () => ({ click() { name = this.download; }, remove() {} }),
};
eval(fs.readFileSync(process.argv[2], 'utf8'));
onSave();
const want = ['cell,value', cells[0] + ',"0,71"', cells[1] + ',45'].concat(cells.slice(2).map((c) => c + ',')).join('\n') + '\n';
if (name !== 'worksheet.csv' || saved !== want) { console.log('saved as', name, JSON.stringify(saved)); process.exit(1); }
JS
  check "worksheet.html saves the filled worksheet.csv" node "$tmp/dom.js" "$tmp/page.js" "$tmp/cells.txt"
else
  echo "note: node not in PATH: worksheet.html's script not run"
fi

# The key's values are the run's: the mean of ax_g over the last second of the hold at pitch +45° (t 6.5-7.5 s in
# s5_1_wedges.yaml), recomputed from the key's own imu.csv; and the physics: -sin 45° within the zero-g level's 4 sigma.
k="$tmp/w/key/Alice"
mean_ax=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
                   $c["t_s"] >= 6.5 && $c["t_s"] < 7.5 { s += $c["ax_g"]; n++ } END { printf "%.6f", s / n }' "$k/imu.csv")
check "key Ax at pitch +45 ($(keyval "$k/key.csv" verification.pitch_p45.Ax)) is the run's mean ($mean_ax)" \
  near "$(keyval "$k/key.csv" verification.pitch_p45.Ax)" "$mean_ax" 0.0005
check "key Ax at pitch +45 is -sin 45° within 0.16 g" near "$(keyval "$k/key.csv" verification.pitch_p45.Ax)" -0.7071 0.16
check "key tables match the report's table (tables.xlsx holds the same mean)" \
  bash -c "unzip -p '$k/tables.xlsx' xl/worksheets/sheet1.xml | grep -q '<v>$(printf '%s' "$mean_ax" | sed 's/0*$//' | cut -c1-6)'"
# Neighbours differ: the same hold's Ay (a zero-g offset, ±40 mg typ.) beyond its tolerance.
ay_a=$(keyval "$tmp/w/key/Alice/key.csv" verification.flat.Ay); ay_e=$(keyval "$tmp/w/key/Élodie/key.csv" verification.flat.Ay)
not_near() { ! near "$@"; }
check "Alice's and Élodie's devices differ (flat Ay $ay_a vs $ay_e)" not_near "$ay_a" "$ay_e" 0.0111

# 2. Grading: Alice hands in her key with one cell changed (and one with an unquoted decimal comma); Élodie hers as a French spreadsheet saves it (';', decimal
# comma, a unit after a number); Bob has a key and hands in nothing.
"$bin" worksheet "$tp/s5_1_wedges.yaml" --student Bob "${lean[@]}" --out "$tmp/wb" >/dev/null 2>&1 || fail "worksheet Bob"
cp -r "$tmp/wb/key/Bob" "$tmp/w/key/Bob"
mkdir -p "$tmp/hand/Alice" "$tmp/hand/Élodie"
{ echo cell,value; tail -n +2 "$tmp/w/key/Alice/key.csv" | cut -d, -f1,2; } |
  sed 's/^\(verification.flat.Az\),.*/\1,0.900/; s/^\(verification.flat.Ay\),\(-*\)0\.\(.*\)$/\1,\20,\3/' >"$tmp/hand/Alice/worksheet.csv"
{ echo 'cell;value'; tail -n +2 "$tmp/w/key/Élodie/key.csv" | awk -F, '{ v = $2; sub(/\./, ",", v); print $1 ";" v }'; } |
  sed 's/^\(verification.flat.Ax;.*\)$/\1 g/' >"$tmp/hand/Élodie/worksheet.csv"
"$bin" grade "$tmp/hand" --worksheets --key "$tmp/w/key" --lang en --out "$tmp/g" >"$tmp/stdout" 2>"$tmp/stderr" || fail "grade: $(cat "$tmp/stderr")"
g="$tmp/g/grade.csv"
check "grade.csv header" bash -c "head -1 '$g' | grep -qx 'student,cell,value,expected,tolerance,ok,unit,reason'"
check "Alice: exactly the changed cell flagged" \
  bash -c "[ \"\$(awk -F, '\$1 == \"Alice\" && \$6 == 0 { print \$2 }' '$g')\" = verification.flat.Az ]"
check "Élodie: every cell right (decimal comma, ';', units read)" \
  bash -c "grep -q '^Élodie *25/25\$' '$tmp/stdout' && [ \"\$(grep -c '^Élodie,' '$g')\" = 25 ]"
check "Bob: not handed in, every cell 0 with the reason" \
  bash -c "[ \"\$(grep -c '^Bob,.*,0,[^,]*,no worksheet.csv handed in' '$g')\" = 25 ]"
for f in grade.md grade.xlsx index.html; do check "grade/$f" test -s "$tmp/g/$f"; done
check "index.html: a row per student" bash -c "[ \"\$(grep -c '^<tr><td>' '$tmp/g/index.html')\" = 3 ]"
# An empty and an unreadable cell: ok 0 with a reason, not an error.
sed -i 's/^\(verification.flat.Ay\),.*/\1,/; s/^\(verification.flat.Ax\),.*/\1,zéro virgule/' "$tmp/hand/Alice/worksheet.csv"
"$bin" grade "$tmp/hand" --worksheets --key "$tmp/w/key" --lang en --out "$tmp/g2" >/dev/null 2>&1 || fail "grade with empty cells"
check "empty cell: ok 0, left empty" grep -q '^Alice,verification.flat.Ay,,.*,0,g,left empty' "$tmp/g2/grade.csv"
check "unreadable cell: ok 0, not a number" grep -q '^Alice,verification.flat.Ax,zéro virgule,.*,0,g,unreadable' "$tmp/g2/grade.csv"

# 3. Every other TP: cells of their kind, no answer in the student's files, key values from the run.
"$bin" worksheet "$tp/s5_1_full_scale.yaml" --student Alice "${lean[@]}" --out "$tmp/fs" >/dev/null 2>&1 || fail "worksheet s5_1_full_scale"
check "full scale: the key's is the chip's ±2 g (CTRL1_XL 0x60)" [ "$(keyval "$tmp/fs/key/Alice/key.csv" range.accel.full_scale)" = 2 ]
check "full scale: ax saturates at 32767 x 0.061 mg" near "$(keyval "$tmp/fs/key/Alice/key.csv" range.ax.max)" 1.9988 0.0006
check "full scale: the run's own minimum" near "$(keyval "$tmp/fs/key/Alice/key.csv" range.ax.min)" \
  "$(awk -F, 'NR > 1 { if (m == "" || $11 < m) m = $11 } END { print m }' "$tmp/fs/students/Alice/measurements.csv")" 0.0005
no_answer_in "$tmp/fs/students/Alice" "$tmp/fs/key/Alice/key.csv" && pass || fail "an answer in s5_1_full_scale's student files"
check "full scale: no '±2 g' in the student's files" bash -c "! grep -rqa '±2 g\|±2g\|2 g)' '$tmp/fs/students/Alice'"
for s in s6_4_calibration s9_4_integration s8_5_1_verification; do
  "$bin" worksheet "$tp/$s.yaml" --student Alice --student Bob "${lean[@]}" --out "$tmp/$s" >/dev/null 2>"$tmp/stderr" ||
    fail "worksheet $s: $(cat "$tmp/stderr")"
  no_answer_in "$tmp/$s/students/Alice" "$tmp/$s/key/Alice/key.csv" && pass || fail "an answer in $s's student files"
done
c="$tmp/s6_4_calibration/key"
differ=0
for ax in Gx Gy Gz Ax Ay Az; do
  near "$(keyval "$c/Alice/key.csv" calibration.$ax.offset_lsb)" "$(keyval "$c/Bob/key.csv" calibration.$ax.offset_lsb)" \
    "$(keyval "$c/Alice/key.csv" calibration.$ax.offset_lsb | awk '{ print 3 + 0.02 * ($1 < 0 ? -$1 : $1) }')" || differ=$((differ+1))
done
check "two students get different offsets ($differ of 6 beyond the tolerance)" [ "$differ" -ge 5 ]
# The calibration offset is the mean of the raw samples the firmware averaged (its first 500, at rest).
gz=$(awk -F, 'NR > 1 && NR <= 501 { s += $4 } END { printf "%.2f", s / 500 }' "$c/Alice/imu.csv")
check "calibration Gz offset ($(keyval "$c/Alice/key.csv" calibration.Gz.offset_lsb)) is the mean of the raw samples ($gz)" \
  near "$(keyval "$c/Alice/key.csv" calibration.Gz.offset_lsb)" "$gz" 3
i="$tmp/s9_4_integration/key/Alice/key.csv"
check "integration: the turn is 180° (±1°, the course's 36 °/s × 5 s)" near "$(keyval "$i" segments.seg1_rate.turned_gyro)" 180 1
check "integration: the mean rate 36 °/s" near "$(keyval "$i" segments.seg1_rate.Gz_mean)" 36 0.5
check "the same student has the same device in every TP (Gz offset, §6.4 and §9.4)" \
  near "$(keyval "$c/Alice/key.csv" calibration.Gz.offset_lsb)" "$(keyval "$i" calibration.Gz.offset_lsb)" 0.5
# Same name, same bytes.
"$bin" worksheet "$tp/s6_4_calibration.yaml" --student Alice --student Bob "${lean[@]}" --out "$tmp/again" >/dev/null 2>&1
check "same names, same bytes (students/ and the keys' key.csv)" \
  bash -c "diff -r '$tmp/again/students' '$tmp/s6_4_calibration/students' && cmp '$tmp/again/key/Bob/key.csv' '$c/Bob/key.csv'"

# 4. Bad input: exit 2, one message naming the file (and line), no output directory.
bad() {  # NAME FRAGMENT -- COMMAND...
  local name="$1" want="$2"; shift 3
  rm -rf "$tmp/bad"
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  if [ "$rc" -eq 2 ] && grep -qF -- "$want" "$tmp/stderr" && [ ! -e "$tmp/bad" ] && [ "$(wc -l <"$tmp/stderr")" -eq 1 ]; then pass
  else fail "[$name] exit $rc, stderr: $(cat "$tmp/stderr") (expected '$want')"; fi
}
mkdir -p "$tmp/hand2/Zoé"; echo cell,value >"$tmp/hand2/Zoé/worksheet.csv"
bad "hand-in of a student without a key" "hand2/Zoé: no key for the student 'Zoé'" -- \
  "$bin" grade "$tmp/hand2" --worksheets --key "$tmp/w/key" --out "$tmp/bad"
bad "missing key folder" "$tmp/nokey: no such folder" -- "$bin" grade "$tmp/hand" --worksheets --key "$tmp/nokey" --out "$tmp/bad"
bad "--key naming the worksheet's folder" "w/key/key.csv: missing (expected the answer key imubench worksheet wrote; --key names" -- \
  "$bin" grade "$tmp/hand" --worksheets --key "$tmp/w" --out "$tmp/bad"
printf 'cell,value\nverification.flat.Ax,0.1\nverification.flat.Ay 0.02\n' >"$tmp/hand/Alice/worksheet.csv"
bad "malformed worksheet.csv" "hand/Alice/worksheet.csv:3: expected 'cell,value'" -- \
  "$bin" grade "$tmp/hand" --worksheets --key "$tmp/w/key" --out "$tmp/bad"
printf 'cell,value\nverification.flat.Axx,0.1\n' >"$tmp/hand/Alice/worksheet.csv"
bad "unknown cell" "hand/Alice/worksheet.csv:2: key 'cell': 'verification.flat.Axx'" -- \
  "$bin" grade "$tmp/hand" --worksheets --key "$tmp/w/key" --out "$tmp/bad"
printf 'Alice\nBob\n\nAlice\n' >"$tmp/class.txt"
bad "a name twice in the class list" "class.txt:4: the student 'Alice' is already on line 1" -- \
  "$bin" worksheet "$tp/s6_4_calibration.yaml" --class "$tmp/class.txt" "${lean[@]}" --out "$tmp/bad"
bad "a name that is no folder" "the student name '../x'" -- \
  "$bin" worksheet "$tp/s6_4_calibration.yaml" --student ../x "${lean[@]}" --out "$tmp/bad"
bad "--set seed" "the seed is each student's own" -- \
  "$bin" worksheet "$tp/s6_4_calibration.yaml" --student A --set seed=3 "${lean[@]}" --out "$tmp/bad"
bad "unknown sheet" "--sheets: unknown table 'verif'" -- \
  "$bin" worksheet "$tp/s6_4_calibration.yaml" --student A --sheets verif "${lean[@]}" --out "$tmp/bad"
bad "missing class file" "$tmp/none.txt: cannot read the class list" -- \
  "$bin" worksheet "$tp/s6_4_calibration.yaml" --class "$tmp/none.txt" "${lean[@]}" --out "$tmp/bad"

echo "worksheet: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
