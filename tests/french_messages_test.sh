#!/usr/bin/env bash
# Error messages in the person's language (issue 26 item 4): each bad input is given three times - in English (LANG=C),
# with --lang fr (where the verb has the option) and with LANG=fr_FR.UTF-8 - and
#   - the exit code is the same, and not 0; one line on stderr each time;
#   - the English line is exactly what it was before French existed (the text below);
#   - the place is kept: what precedes the first ": " (FILE:LINE:COL, --set ARG, a path) is byte-identical, and a
#     "key 'a.b': " becomes "clé 'a.b' : " with the same key path;
#   - --lang fr and LANG=fr_FR.UTF-8 say the same thing, and it is not the English text;
#   - the French line holds no English word (a word list), once the place, the quoted values (« », '', ``), the
#     identifiers and paths, and the C library's strerror() text (which stays as the library gives it) are set aside;
#   - a French fragment the case must show (the hints and lists are translated too).
# Usage: french_messages_test.sh BUILT_IMUBENCH SOURCE_DIR
set -u
bin="$1"; src="$2"
export IMUBENCH_HOME="$src"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passes=0; fails=0
good='name: t
description: d
duration_s: 1
setup: table
motion:
  - { hold_s: 1 }
'
scenario() { printf '%s' "$1" >"$tmp/s.yaml"; }
# English words that have no business in a French sentence (none of them is a French word).
english='the of is not expected cannot got with must and or an to in has have no be are was does did you mean unknown
missing value key file directory folder should only which this that from for at it its than more less use given listed
twice empty found read write create exists allowed error warning needs need there their one'
# The C library's strerror() texts a message may end with, and yaml-cpp's and MuJoCo's own message after "YAML
# invalide : " or "impossible de charger le modèle : " (they stay as the libraries give them).
strip_strerror() {
  sed -E 's/(No such file or directory|Not a directory|Is a directory|Permission denied|File exists|Directory not empty)//g
          s/(YAML invalide|YAML valide|impossible de charger le modèle) : .*/\1/'
}
# What is left of a French line for the word check: no place, no quoted value, no identifier or path.
prose() {
  local line="$1"
  line="${line#imubench: }"; line="${line#imubench : }"  # French puts a space before the colon
  line="${line#erreur : }"
  line="${line#*: }"  # the place
  printf '%s\n' "$line" | strip_strerror |
    sed -E "s/«[^»]*»//g; s/'[^']*'//g; s/\`[^\`]*\`//g; s/\"[^\"]*\"//g" |
    tr ' ' '\n' | grep -vE '[/._0-9=<>{}()\[\]*-]|[A-Z]{2}|^--' | tr -c "[:alpha:]\n\200-\377" '\n' |
    tr '[:upper:]' '[:lower:]' | grep -v '^$'
}
# The place: what precedes the first ": " (after "imubench: " or "imubench : " and an "error: "/"erreur : " word).
place() {
  local line="${1#imubench: }"
  line="${line#imubench : }"
  line="${line#error: }"; line="${line#erreur : }"
  printf '%s' "${line%%: *}"
}
# in_lang LANG COMMAND...: the command (a function or a program) with only LANG saying the language.
in_lang() { (unset LC_ALL LC_MESSAGES; export LANG="$1"; shift; "$@"); }
keypath() { sed -nE "s/^[^ ]*: (key|clé) '([^']*)'.*/\2/p" <<<"$1"; }

# case_ NAME LANGFLAG EXPECTED_ENGLISH FRENCH_FRAGMENT -- COMMAND...
#   LANGFLAG: yes if the verb takes --lang fr; EXPECTED_ENGLISH: the whole English line (with $tmp expanded), or its
#   beginning followed by * where a library's own text ends it.
case_() {
  local name="$1" langflag="$2" want_en="$3" want_fr="$4"; shift 5
  local ok=1
  rm -rf "$tmp/out"
  in_lang C "$@" >/dev/null 2>"$tmp/en"; local rc_en=$?
  rm -rf "$tmp/out"
  in_lang fr_FR.UTF-8 "$@" >/dev/null 2>"$tmp/fr_env"; local rc_env=$?
  local rc_flag=$rc_env
  if [ "$langflag" = yes ]; then
    rm -rf "$tmp/out"
    in_lang C "$@" --lang fr >/dev/null 2>"$tmp/fr_flag"; rc_flag=$?
  else
    cp "$tmp/fr_env" "$tmp/fr_flag"
  fi
  local en fr frf
  en="$(cat "$tmp/en")"; fr="$(cat "$tmp/fr_env")"; frf="$(cat "$tmp/fr_flag")"
  [ "$rc_en" -ne 0 ] || { echo "FAIL [$name]: exit 0"; ok=0; }
  [ "$rc_en" -eq "$rc_env" ] && [ "$rc_en" -eq "$rc_flag" ] ||
    { echo "FAIL [$name]: exit codes en $rc_en, LANG=fr $rc_env, --lang fr $rc_flag"; ok=0; }
  for f in en fr_env fr_flag; do
    [ "$(wc -l <"$tmp/$f")" -eq 1 ] || { echo "FAIL [$name]: $(wc -l <"$tmp/$f") lines on stderr ($f)"; ok=0; }
  done
  local same=0
  if [ "${want_en%\*}" != "$want_en" ]; then [ "${en#"${want_en%\*}"}" != "$en" ] && same=1  # a library's text follows
  else [ "$en" = "$want_en" ] && same=1; fi
  [ $same -eq 1 ] || { echo "FAIL [$name]: the English line changed:"; echo "  got:  $en"; echo "  want: $want_en"; ok=0; }
  [ "$fr" = "$frf" ] || { echo "FAIL [$name]: LANG=fr_FR.UTF-8 and --lang fr differ:"; echo "  $fr"; echo "  $frf"; ok=0; }
  [ "$fr" != "$en" ] || { echo "FAIL [$name]: the French line is the English one: $fr"; ok=0; }
  [ "$(place "$fr")" = "$(place "$en")" ] ||
    { echo "FAIL [$name]: the place changed: '$(place "$en")' -> '$(place "$fr")'"; ok=0; }
  local k
  k="$(keypath "${en#imubench: }")"
  if [ -n "$k" ]; then
    grep -qF -- "$(place "$en"): clé '$k' : " <<<"$fr" || { echo "FAIL [$name]: no \"clé '$k' : \" after the place: $fr"; ok=0; }
  fi
  grep -qF -- "$want_fr" <<<"$fr" || { echo "FAIL [$name]: the French line lacks '$want_fr': $fr"; ok=0; }
  local w bad=""
  for w in $(prose "$fr"); do
    for e in $english; do [ "$w" = "$e" ] && bad="$bad $w"; done
  done
  [ -z "$bad" ] || { echo "FAIL [$name]: English in the French line (${bad# }): $fr"; ok=0; }
  if [ $ok -eq 1 ]; then passes=$((passes+1)); else fails=$((fails+1)); fi
}
run() { "$bin" run "$tmp/s.yaml" --out "$tmp/out" --no-video "$@"; }
S="$tmp/s.yaml"

scenario "$good"'motoin: []
'; case_ "unknown key, did you mean" yes \
  "imubench: $S:7:1: key 'motoin': unknown key; did you mean 'motion'? (expected one of: name, description, description_fr, duration_s, seed, setup, temperature, physics, motion, chip, firmware, estimators, outputs)" \
  "clé inconnue ; vouliez-vous dire « motion » ? (clés possibles : name, description," -- run
scenario "${good/duration_s: 1/duration_s: one}"; case_ "wrong type" yes \
  "imubench: $S:3:13: key 'duration_s': expected a number, got 'one'" "un nombre est attendu, pas « one »" -- run
scenario "${good/duration_s: 1/duration_s: -1}"; case_ "out of range" yes \
  "imubench: $S:3:13: key 'duration_s': value -1 is out of range (> 0 and <= 86400)" \
  "la valeur -1 est hors limites (> 0 et <= 86400)" -- run
scenario "$good"'firmware: { clock: sundial }
'; case_ "not one of the choices" yes \
  "imubench: $S:7:20: key 'firmware.clock': expected millis, micros or exact, got 'sundial'" \
  "« sundial » n'est pas admis (au choix : millis, micros ou exact)" -- run
scenario "${good/setup: table/setup: tabel}"; case_ "unknown setup" yes \
  "imubench: $S:4:8: key 'setup': unknown setup 'tabel' (expected one of: rig, table, wedge, motor_bench, hand)" \
  "montage inconnu « tabel » (au choix : rig, table, wedge, motor_bench, hand)" -- run
printf 'name: t\ndescription: d\nduration_s: 1\nsetup: table\nmotion:\n  - { move: { roll_deg: 10 }, for_s: 1 }\n' >"$S"
case_ "a joint the setup lacks" yes \
  "imubench: $S:6:15: key 'motion.0.move.roll_deg': setup 'table' has no joint 'roll' (joints: x, y, yaw)" \
  "le montage « table » n'a pas d'articulation « roll » (articulations : x, y, yaw)" -- run
scenario "$good"'firmware: { registers: { CTRL2_G: 0x6D } }
'; case_ "reserved register bits" yes \
  "imubench: $S:7:35: key 'firmware.registers.CTRL2_G': value 0x6D sets reserved bits 0x01 (they must be 0, datasheet §9)" \
  "la valeur 0x6D met à 1 les bits réservés 0x01 (ils doivent rester à 0, datasheet §9)" -- run
printf 'name: t\ndescription: d\nduration_s: 1\nsetup: table\n' >"$S"
case_ "missing required key" yes "imubench: $S:1:1: key 'motion': missing (required)" "manquante (obligatoire)" -- run
scenario "$good"'duration_s: 2
'; case_ "duplicate key" yes "imubench: $S:7:1: key 'duration_s': duplicate key" "clé en double" -- run
scenario 'name: t
description: [unclosed
'; case_ "malformed YAML" yes "imubench: $S:3:1: not valid YAML: end of sequence flow not found" "YAML invalide : " -- run
case_ "missing scenario file" yes \
  "imubench: $tmp/nothere.yaml: cannot read scenario file: No such file or directory" \
  "impossible de lire le fichier de scénario : No such file or directory" -- "$bin" run "$tmp/nothere.yaml" --out "$tmp/out"
mkdir -p "$tmp/adir"
case_ "a directory as scenario" yes \
  "imubench: $tmp/adir: is a directory, not a scenario file (e.g. scenarios/spin_36dps.yaml; \`list\` shows them)" \
  "c'est un dossier, pas un fichier de scénario" -- "$bin" run "$tmp/adir" --out "$tmp/out"
scenario "$good"; case_ "--set without =" yes "imubench: --set seed: expected key.path=value" \
  "forme attendue : clé.chemin=valeur" -- run --set seed
scenario "$good"; case_ "--set past a list's end" yes \
  "imubench: --set motion.5.hold_s=1: 'motion' is a list of 1 items; '5' is not an index into it" \
  "« motion » est une liste de longueur 1 ; « 5 » n'en est pas un indice" -- run --set motion.5.hold_s=1
scenario "$good"; case_ "--set of an unknown key" yes \
  "imubench: --set physics.timestep=0.002: key 'physics.timestep': unknown key; did you mean 'timestep_s'? (expected one of: timestep_s, blend_s)" \
  "clé inconnue ; vouliez-vous dire « " -- run --set physics.timestep=0.002
scenario "$good"; case_ "--seed out of range" yes \
  "imubench: --set seed=-4: key 'seed': value -4 is out of range (0 to 9223372036854775807)" \
  "la valeur -4 est hors limites (de 0 à 9223372036854775807)" -- run --seed -4
scenario "$good"; mkdir -p "$tmp/full" && touch "$tmp/full/x"
case_ "output directory not empty" yes \
  "imubench: $tmp/full: exists and is not empty (use --force to replace it)" \
  "existe et n'est pas vide (--force pour le remplacer)" -- "$bin" run "$S" --out "$tmp/full" --no-video
ln -sfn "$tmp/nowhere" "$tmp/dangling"
case_ "a dangling link as output" yes \
  "imubench: $tmp/dangling: a symbolic link to $tmp/nowhere, which does not exist (remove the link or create its target)" \
  "un lien symbolique vers $tmp/nowhere, qui n'existe pas (supprimez le lien ou créez sa cible)" -- \
  "$bin" run "$S" --out "$tmp/dangling" --no-video
scenario "$good"; case_ "a sketch that does not exist" yes \
  "imubench: --set firmware.sketch=\"$tmp/nosketch/nosketch.ino\": key 'firmware.sketch': no such sketch: $tmp/nosketch/nosketch.ino (expected an .ino file or a sketch folder)" \
  "sketch introuvable : $tmp/nosketch/nosketch.ino (un fichier .ino ou un dossier de sketch est attendu)" -- \
  run --sketch "$tmp/nosketch/nosketch.ino"
scenario "$good"; case_ "sweep: a grid too large" yes \
  "imubench: --param estimators.complementary.alpha=0.9:0.99:10000 --seeds 10000: 100000000 runs; a sweep is at most 1,000,000 runs" \
  "100000000 calculs ; un balayage fait au plus 1 000 000 calculs" -- \
  "$bin" sweep "$S" --param estimators.complementary.alpha=0.9:0.99:10000 --seeds 10000 --out "$tmp/out"
case_ "report-all: no scenario" yes "imubench: --dir $tmp/adir: no scenario files (*.yaml)" \
  "aucun fichier de scénario (*.yaml)" -- "$bin" report-all --dir "$tmp/adir"

scenario "$good"'outputs: { video: { width: 641 } }
'; case_ "odd video width" yes \
  "imubench: $S:7:28: key 'outputs.video.width': value 641 is odd; frames are even (H.264 with yuv420p)" \
  "la valeur 641 est impaire ; les images ont des dimensions paires (H.264 en yuv420p)" -- run
scenario "$good"'---
name: second
'; case_ "a second YAML document" yes \
  "imubench: $S:7: a second YAML document starts here (a scenario file holds one; no '---' or '...' inside it)" \
  "un second document YAML commence ici (un fichier de scénario n'en contient qu'un ;" -- run
scenario "$good"; case_ "--estimators naming one twice" yes "imubench: --estimators madgwick,madgwick: estimator 'madgwick' listed twice" \
  "l'estimateur « madgwick » figure deux fois" -- run --estimators madgwick,madgwick
scenario "$good"; case_ "sweep: an unknown metric" yes \
  "imubench: --metric nosuch: expected tilt_rms_deg, tilt_max_deg, heading_rms_deg, total_rms_deg, final_tilt_deg, or roll_rms_deg, pitch_rms_deg, yaw_rms_deg (a sketch's printed angles)" \
  "métrique inconnue (au choix : tilt_rms_deg, tilt_max_deg, heading_rms_deg, total_rms_deg, final_tilt_deg, ou roll_rms_deg" -- \
  "$bin" sweep "$S" --param estimators.complementary.alpha=0.9:0.99:3 --metric nosuch --out "$tmp/out"
printf 't_s,true_q_w,true_q_x,true_q_z\n0,1,0,0\n1,1,0,0\n' >"$tmp/pose.csv"
printf 'name: t\ndescription: d\nduration_s: 1\nsetup: hand\nmotion:\n  - { trajectory: { file: pose.csv }, for_s: 1 }\n' >"$S"
case_ "a pose file without a column" yes \
  "imubench: $S:6:27: key 'motion.0.trajectory.file': $tmp/pose.csv:1: missing column 'true_q_y' (or q_y)" \
  "$tmp/pose.csv:1: colonne « true_q_y » manquante (ou q_y)" -- run

scenario "$good"; mkdir -p "$tmp/home/scenarios"
case_ "a model file missing (IMUBENCH_HOME)" yes "imubench: $tmp/home/models/table.xml: cannot load model: *" \
  "$tmp/home/models/table.xml: impossible de charger le modèle : " -- \
  env IMUBENCH_HOME="$tmp/home" "$bin" run "$S" --out "$tmp/out" --no-video

# replay, score, simreal: --lang fr where the verb has it, else LANG=fr_FR.UTF-8 alone.
has_lang() { "$bin" "$1" --help 2>/dev/null | grep -q -- '--lang'; }
rl=no; has_lang replay && rl=yes
sl=no; has_lang score && sl=yes
printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g\n0,0,0,0,0,0,1\n0.01,0,nan,0,0,0,1\n' >"$tmp/r.csv"
case_ "replay: NaN in the CSV" $rl "imubench: $tmp/r.csv:3:3 (gyro_y_dps): nan is not a finite number" \
  "nan n'est pas un nombre fini" -- "$bin" replay --input "$tmp/r.csv" --rate 100 --out "$tmp/out"
printf 't_s,gyro_x_dps\n0,0\n' >"$tmp/r.csv"
case_ "replay: a missing column" $rl "imubench: $tmp/r.csv:1: missing column 'gyro_y_dps' in the header" \
  "colonne « gyro_y_dps » absente de l'en-tête" -- "$bin" replay --input "$tmp/r.csv" --rate 100 --out "$tmp/out"
case_ "replay: not a regular file" $rl \
  "imubench: /dev/null: not a regular file (expected a CSV log): a character device" \
  "n'est pas un fichier ordinaire (journal CSV) : un périphérique en mode caractère" -- \
  "$bin" replay --input /dev/null --rate 100 --out "$tmp/out"
truncate -s 300M "$tmp/sparse.csv"
case_ "replay: a file over the input bound" $rl \
  "imubench: $tmp/sparse.csv: 314,572,800 bytes; an input is at most 256 MiB of text once decompressed and 1,048,576 lines (docs/robustness.md)" \
  "314 572 800 octets ; une entrée fait au plus 256 MiB de texte une fois décompressée et 1 048 576 lignes" -- \
  "$bin" replay --input "$tmp/sparse.csv" --rate 100 --out "$tmp/out"
rm -f "$tmp/sparse.csv"
case_ "score: not a directory" $sl "imubench: $tmp/r.csv: not a directory" "n'est pas un dossier" -- \
  "$bin" score "$tmp/r.csv" --rate 100

echo "french_messages: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
