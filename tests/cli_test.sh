#!/usr/bin/env bash
# The CLI as a user meets it: a run directory on success; exit code 2, one message naming file/line/key, and no run
# directory on bad input. Usage: cli_test.sh BUILT_IMUBENCH SOURCE_DIR
set -u
bin="$(realpath "$1")"; src="$(realpath "$2")"  # absolute: some cases run in other folders
export IMUBENCH_HOME="$src"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passes=$((passes+1)); else echo "FAIL: $name"; fails=$((fails+1)); fi
}

"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/spin" --duration 1 --set motion.0.hold_s=1 >"$tmp/out" 2>"$tmp/err"
check "run exits 0" test $? -eq 0
check "truth.csv exists" test -s "$tmp/spin/truth.csv"
check "scenario.yaml exists" test -s "$tmp/spin/scenario.yaml"
check "truth header carries units" grep -q '^t_s,q_w,q_x,q_y,q_z,roll_deg,pitch_deg,yaw_deg,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g,pos_x_m,pos_y_m,pos_z_m,joint_yaw_deg,joint_roll_deg,joint_pitch_deg,temp_c$' "$tmp/spin/truth.csv"
check "1000 rows for 1 s at 1 kHz" test "$(($(wc -l <"$tmp/spin/truth.csv") - 1))" -eq 1000
check "resolved scenario records the duration" grep -q 'duration_s: 1$' "$tmp/spin/scenario.yaml"
check "no partial directory left" test -z "$(ls -A "$tmp" | grep partial)"

# Same seed, same bytes.
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/spin2" --duration 1 --set motion.0.hold_s=1 >/dev/null 2>&1
check "same scenario, same bytes" cmp -s "$tmp/spin/truth.csv" "$tmp/spin2/truth.csv"


check "imu.csv exists" test -s "$tmp/spin/imu.csv"
check "imu header carries units" grep -q '^t_s,raw_gx_lsb,raw_gy_lsb,raw_gz_lsb,raw_ax_lsb,raw_ay_lsb,raw_az_lsb,raw_temp_lsb,gx_dps,gy_dps,gz_dps,ax_g,ay_g,az_g,temp_c,pot_roll_adc,pot_pitch_adc,new_g_bit,new_xl_bit,cal_gx_dps,cal_gy_dps,cal_gz_dps,cal_ax_g,cal_ay_g,cal_az_g,pot_roll_deg,pot_pitch_deg$' "$tmp/spin/imu.csv"
check "416 Hz for 1 s: 415-416 chip samples" test "$(($(wc -l <"$tmp/spin/imu.csv") - 1))" -ge 415
check "same scenario, same imu bytes" cmp -s "$tmp/spin/imu.csv" "$tmp/spin2/imu.csv"
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/spin3" --duration 1 --set motion.0.hold_s=1 --seed 2 >/dev/null 2>&1
check "another seed, other noise" bash -c "! cmp -s '$tmp/spin/imu.csv' '$tmp/spin3/imu.csv'"
check "another seed, same truth" cmp -s "$tmp/spin/truth.csv" "$tmp/spin3/truth.csv"

# A register value with reserved bits is refused before the run; a wrong firmware address is an error naming the key.
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/misuse" --duration 0.2 --set firmware.registers.CTRL2_G=0x6D >/dev/null 2>"$tmp/err"
check "reserved bits refused with 2" test $? -eq 2
check "reserved bits named" grep -q "firmware.registers.CTRL2_G.*reserved bits 0x01" "$tmp/err"
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/addr" --duration 0.2 --set firmware.address=0x6B >/dev/null 2>"$tmp/err"
check "wrong firmware address exits 2" test $? -eq 2
check "wrong address named" grep -q "firmware.address 0x6B" "$tmp/err"
check "no run directory for a wrong address" test ! -e "$tmp/addr"

check "estimates.csv exists" test -s "$tmp/spin/estimates.csv"
check "estimates header: every estimator with units" grep -q '^t_s,accel_tilt_q_w,accel_tilt_q_x,accel_tilt_q_y,accel_tilt_q_z,accel_tilt_roll_deg,accel_tilt_pitch_deg,accel_tilt_yaw_deg,gyro_naive_q_w' "$tmp/spin/estimates.csv"
check "same scenario, same estimates bytes" cmp -s "$tmp/spin/estimates.csv" "$tmp/spin2/estimates.csv"
check "estimates header: each estimator's own angles, units in names" grep -q ',accel_tilt_own_roll_deg,accel_tilt_own_pitch_deg,accel_tilt_own_yaw_deg,accel_tilt_own_singular_bit,gyro_naive_own_roll_deg' "$tmp/spin/estimates.csv"
check "tables.xlsx is a spreadsheet (a zip)" bash -c "head -c 2 '$tmp/spin/tables.xlsx' | grep -q PK"
check "same scenario, same tables.xlsx bytes" cmp -s "$tmp/spin/tables.xlsx" "$tmp/spin2/tables.xlsx"
check "same scenario, same metrics bytes" cmp -s "$tmp/spin/metrics.json" "$tmp/spin2/metrics.json"
check "another seed, other metrics" bash -c "! cmp -s '$tmp/spin/metrics.json' '$tmp/spin3/metrics.json'"

# Replay: a truth file replays directly; bad rows are errors naming line and column, and leave nothing.
"$bin" replay --input "$tmp/spin/truth.csv" --rate 1000 --estimators madgwick,kalman --set estimators.madgwick.beta=0.2 --out "$tmp/rp" >/dev/null 2>"$tmp/err"
check "replay exits 0" test $? -eq 0
check "replay writes one row per input row" test "$(wc -l <"$tmp/rp/estimates.csv")" -eq "$(wc -l <"$tmp/spin/truth.csv")"
check "replay records the parameter" grep -q 'beta: 0.2' "$tmp/rp/replay.yaml"
printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g\n0,0,0,0,0,0,1\n0.01,0,abc,0,0,0,1\n' >"$tmp/bad.csv"
"$bin" replay --input "$tmp/bad.csv" --rate 100 --out "$tmp/rpbad" >/dev/null 2>"$tmp/err"
check "replay of text exits 2" test $? -eq 2
check "replay names line and column" grep -q "bad.csv:3:3 (gyro_y_dps): expected a number, got 'abc'" "$tmp/err"
check "no directory for a bad replay" test ! -e "$tmp/rpbad"
printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g\n0,0,0,0,0,0\n' >"$tmp/short.csv"
"$bin" replay --input "$tmp/short.csv" --rate 100 --out "$tmp/rpbad" >/dev/null 2>"$tmp/err"
check "missing column named" grep -q "short.csv:1: missing column 'acc_z_g'" "$tmp/err"
printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g\n0.02,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n' >"$tmp/back.csv"
"$bin" replay --input "$tmp/back.csv" --rate 100 --out "$tmp/rpbad" >/dev/null 2>"$tmp/err"
check "time going back named" grep -q "back.csv:3:1 (t_s): time does not increase" "$tmp/err"
"$bin" replay --input "$tmp/spin/truth.csv" --rate 100 --estimators nosuch --out "$tmp/rpbad" >/dev/null 2>"$tmp/err"
check "unknown estimator exits 2" test $? -eq 2
check "unknown estimator listed" grep -q "unknown estimator 'nosuch'" "$tmp/err"

# Video, plots, report: a 2 s run at 10 fps gives a 2 s MP4 of 20 frames at the configured size; the PNGs decode.
"$bin" run "$src/scenarios/rig_sweep.yaml" --out "$tmp/vid" --duration 2 --set outputs.video.fps=10 \
  --set outputs.video.width=320 --set outputs.video.height=240 --set firmware.calibration_samples=100 >/dev/null 2>&1
check "video run exits 0" test $? -eq 0
probe="$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=width,height,nb_read_frames,codec_name,pix_fmt -show_entries format=duration -of default=nw=1 "$tmp/vid/video.mp4" 2>&1)"
check "video is H.264" grep -q '^codec_name=h264$' <<<"$probe"
check "video is yuv420p" grep -q '^pix_fmt=yuv420p$' <<<"$probe"
check "video is 320x240" bash -c "grep -q '^width=320$' <<<'$probe' && grep -q '^height=240$' <<<'$probe'"
check "video has 20 frames" grep -q '^nb_read_frames=20$' <<<"$probe"
check "video lasts 2 s" grep -q '^duration=2.0' <<<"$probe"
for png in angles errors raw; do
  check "$png.png decodes" bash -c "ffprobe -v error -show_entries stream=codec_name -of csv=p=0 '$tmp/vid/$png.png' | grep -q png"
done
check "report has the metrics table" grep -q '^| estimator | tilt RMS' "$tmp/vid/report.md"
check "report shows the plots" grep -q '!\[angles\](angles.png)' "$tmp/vid/report.md"
for png in rates quaternion; do
  check "$png.png decodes" bash -c "ffprobe -v error -show_entries stream=codec_name -of csv=p=0 '$tmp/vid/$png.png' | grep -q png"
done
check "the plots' data files are removed" bash -c "! ls -A '$tmp/vid' | grep -q '^\.plot-'"
check "report.html written" test -s "$tmp/vid/report.html"
check "report.html fetches nothing" bash -c "! grep -Eq '(src|href)=\"(https?:)?//' '$tmp/vid/report.html'"
check "report.html embeds the video" grep -q '<video id="video" src="video.mp4"' "$tmp/vid/report.html"
check "report.html has report.md's metrics table" bash -c "tr -d '\\n' < '$tmp/vid/report.html' | grep -q '<th>estimator</th><th>tilt RMS'"
check "metrics.json names every estimator" grep -q '"vqf": {' "$tmp/vid/metrics.json"
"$bin" run "$src/scenarios/rig_sweep.yaml" --out "$tmp/novid" --duration 1 --no-video >/dev/null 2>&1
check "--no-video writes no MP4" test ! -e "$tmp/novid/video.mp4"
check "the rig draws pots.png (potentiometers vs joints)" bash -c "ffprobe -v error -show_entries stream=codec_name -of csv=p=0 '$tmp/novid/pots.png' | grep -q png"
check "a table run has no potentiometer plot" test ! -e "$tmp/spin/pots.png"
"$bin" run "$src/scenarios/static_flat.yaml" --out "$tmp/allan" --duration 30 --set motion.0.hold_s=30 --no-video >/dev/null 2>&1
check "static run draws allan.png" bash -c "ffprobe -v error -show_entries stream=codec_name -of csv=p=0 '$tmp/allan/allan.png' | grep -q png"

# Sweep: the same grid gives the same bytes whatever --jobs; the PNG decodes; the best value is printed.
"$bin" sweep "$src/scenarios/spin_36dps.yaml" --param estimators.complementary.cutoff_hz=0.1:1:3 --seeds 2 --jobs 1 --out "$tmp/sw1" >"$tmp/sw1.out" 2>&1
check "sweep exits 0" test $? -eq 0
"$bin" sweep "$src/scenarios/spin_36dps.yaml" --param estimators.complementary.cutoff_hz=0.1:1:3 --seeds 2 --jobs 2 --out "$tmp/sw2" >/dev/null 2>&1
check "sweep: same bytes with 1 or 2 jobs" cmp -s "$tmp/sw1/sweep.csv" "$tmp/sw2/sweep.csv"
check "sweep: 3 values x 2 seeds" test "$(($(wc -l <"$tmp/sw1/sweep.csv") - 1))" -eq 6
check "sweep prints the best value" grep -q '^best estimators.complementary.cutoff_hz = ' "$tmp/sw1.out"
check "sweep.png decodes" bash -c "ffprobe -v error -show_entries stream=codec_name -of csv=p=0 '$tmp/sw1/sweep.png' | grep -q png"
# On a pure translation the gyro sees no rotation, so the lower a complementary filter's cut-off, the less of the
# accelerometer's disturbance reaches the tilt: the grid's lowest value wins, and the summary must not call it an optimum.
"$bin" sweep "$src/scenarios/translation.yaml" --param estimators.complementary.cutoff_hz=0.1:1:3 --jobs 2 --out "$tmp/swedge" >"$tmp/swedge.out" 2>&1
check "sweep: a best value at the grid's edge is said to be no optimum" \
  grep -q "^best estimators.complementary.cutoff_hz = 0.1, at the grid's lower bound, so not an optimum: extend the grid below it" "$tmp/swedge.out"
check "sweep: index.html says it too" grep -q "lower bound, so not an optimum" "$tmp/swedge/index.html"
check "sweep: an edge is said only at an edge" bash -c "b=\$(sed -n 's/^best [^=]*= \([0-9.]*\).*/\1/p' '$tmp/sw1.out'); \
  if [ \"\$b\" = 0.1 ] || [ \"\$b\" = 1 ]; then grep -q 'bound, so not an optimum' '$tmp/sw1.out'; else ! grep -q 'bound' '$tmp/sw1.out'; fi"
"$bin" sweep "$src/scenarios/spin_36dps.yaml" --param estimators.complementary.cutoff_hz=-1:1:3 --out "$tmp/swbad" >/dev/null 2>"$tmp/err"
check "sweep with an out-of-range value exits 2" test $? -eq 2
check "sweep names the bad value" grep -q "estimators.complementary.cutoff_hz" "$tmp/err"
check "no sweep directory for a bad grid" test ! -e "$tmp/swbad"

# An existing non-empty --out is refused unless --force.
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/spin" --duration 0.1 >/dev/null 2>"$tmp/err"
check "existing --out refused with 2" test $? -eq 2
check "refusal says --force" grep -q -- '--force' "$tmp/err"
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/spin" --duration 0.1 --force >/dev/null 2>&1
check "--force replaces" test "$(($(wc -l <"$tmp/spin/truth.csv") - 1))" -eq 100
check "a run directory holds the marker --force looks for" test -f "$tmp/spin/.imubench-output"
# --force replaces only what imubench wrote: a folder of the user's, or one holding the current directory, is kept.
mkdir -p "$tmp/mine/sub"; echo thesis >"$tmp/mine/thesis.txt"; cp "$src/scenarios/spin_36dps.yaml" "$tmp/mine/"
"$bin" run "$tmp/mine/spin_36dps.yaml" --out "$tmp/mine" --duration 0.1 --force >/dev/null 2>"$tmp/err"
check "--force on a folder imubench did not write: exit 2" test $? -eq 2
check "... saying why" grep -q "is not a directory imubench wrote" "$tmp/err"
check "... and every file of it kept" bash -c "[ -s '$tmp/mine/thesis.txt' ] && [ -d '$tmp/mine/sub' ] && [ -s '$tmp/mine/spin_36dps.yaml' ] && [ ! -e '$tmp/mine/truth.csv' ]"
(cd "$tmp/spin" && "$bin" run "$src/scenarios/spin_36dps.yaml" --out . --duration 0.1 --force >/dev/null 2>"$tmp/err")
check "--force --out . from inside a run directory: exit 2" test $? -eq 2
check "... saying why" grep -q "holds the current directory" "$tmp/err"
check "... and the run kept" test -s "$tmp/spin/truth.csv"

# Bad scenario: exit 2, file:line and key in one message, no run directory.
printf 'name: bad\ndescription: d\nduration_s: 2\nsetup: rig\nmotion:\n  - { hold_s: 1, colour: red }\n' >"$tmp/bad.yaml"
"$bin" run "$tmp/bad.yaml" --out "$tmp/badrun" >/dev/null 2>"$tmp/err"
check "bad scenario exits 2" test $? -eq 2
check "message names file:line and key" grep -q "bad.yaml:6:.*key 'motion.0.colour'" "$tmp/err"
check "one line of message" test "$(wc -l <"$tmp/err")" -eq 1
check "no run directory for a bad scenario" test ! -e "$tmp/badrun"

"$bin" run "$tmp/missing.yaml" --out "$tmp/m" >/dev/null 2>"$tmp/err"
check "missing file exits 2" test $? -eq 2
check "missing file named" grep -q "missing.yaml: cannot read" "$tmp/err"

"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/s3" --set duration_s=-3 >/dev/null 2>"$tmp/err"
check "bad --set exits 2" test $? -eq 2
check "bad --set named" grep -q -- "--set duration_s=-3" "$tmp/err"

# SIGTERM mid-run: 143 and no run directory.
"$bin" run "$src/scenarios/static_flat.yaml" --out "$tmp/term" --duration 600 --set motion.0.hold_s=600 >/dev/null 2>&1 &
pid=$!; sleep 1; kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM exits 143" test $rc -eq 143
check "no run directory after SIGTERM" test ! -e "$tmp/term"
check "no partial directory after SIGTERM" test -z "$(ls -A "$tmp" | grep partial)"
"$bin" run "$src/scenarios/static_flat.yaml" --out "$tmp/int" --duration 600 --no-video >/dev/null 2>&1 &
pid=$!; sleep 1; kill -INT $pid; wait $pid; rc=$?
check "SIGINT exits 130" test $rc -eq 130
check "no run directory after SIGINT" test ! -e "$tmp/int"

# The chip's and the run's small honesty defects (issue 12, part 3).
check "416 Hz both: every row has new gyro and accel data" test -z "$(tail -n +2 "$tmp/spin/imu.csv" | awk -F, '$18 != 1 || $19 != 1')"
check "temperature valid from the first read (as after the first 52 Hz refresh)" \
  awk -F, 'NR == 2 { a = $8 } NR == 40 { b = $8 } END { exit !(a == b) }' "$tmp/spin/imu.csv"
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/mixed" --duration 20 --set motion.0.hold_s=20 --no-video \
  --set firmware.registers.CTRL2_G=0x4C >/dev/null 2>&1
check "gyro 104 Hz, accel 416 Hz: no two rows share t_s" test -z "$(tail -n +2 "$tmp/mixed/imu.csv" | cut -d, -f1 | uniq -d)"
check "gyro 104 Hz, accel 416 Hz: accel new in every row, gyro in one of four" \
  awk -F, 'NR > 1 { n++; g += $18; x += $19 } END { exit !(n > 8000 && x == n && g * 4 <= n && g * 4 > n - 4) }' "$tmp/mixed/imu.csv"
# spin_36dps calibrates for 1.5 s: a 1 s run has no estimate.
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/noest" --duration 1 --no-video >"$tmp/noest.out" 2>/dev/null
check "no estimate: summary says so" grep -q '^accel_tilt  *not scored: no estimate$' "$tmp/noest.out"
check "no estimate: metrics are null" grep -q '"tilt_rms_deg": null' "$tmp/noest/metrics.json"
check "no estimate: report says so" grep -q 'not finished when the run ended at 1.000 s, so there is no estimate' "$tmp/noest/report.md"
for c3 in 0x02 0x00; do
  "$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/ifinc$c3" --duration 3 --set motion.0.hold_s=3 --no-video \
    --set firmware.registers.CTRL3_C=$c3 >"$tmp/ifinc.out" 2>"$tmp/ifinc.err"
  check "CTRL3_C=$c3: the run warns that IF_INC is off" grep -q "IF_INC is off (CTRL3_C $c3): .*OUTX_L_G (0x22) 6 times" "$tmp/ifinc.err"
  check "CTRL3_C=$c3: not scored in the summary" grep -q '^gyro_naive  *not scored: IF_INC is off' "$tmp/ifinc.out"
  check "CTRL3_C=$c3: metrics.json null and says why" bash -c "grep -q '\"tilt_rms_deg\": null' '$tmp/ifinc$c3/metrics.json' && grep -q 'IF_INC is off' '$tmp/ifinc$c3/metrics.json'"
  check "CTRL3_C=$c3: report says the estimates are meaningless" grep -q '^\*\*IF_INC is off.*meaningless' "$tmp/ifinc$c3/report.md"
done
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/sleep" --duration 0.5 --no-video --set firmware.registers.CTRL4_C=0xC0 >"$tmp/sleep.out" 2>"$tmp/sleep.err"
check "SLEEP_G: the gyro is not described as running at 416 Hz" bash -c "grep -q '^gyro:  sleep' '$tmp/sleep.out' && ! grep -q '^gyro:  416 Hz' '$tmp/sleep.out'"
check "SLEEP_G: the run warns that the gyro gave no sample" grep -q 'gyro produced no sample (SLEEP_G' "$tmp/sleep.err"
"$bin" run "$src/scenarios/wedge_45.yaml" --out "$tmp/nocal" --duration 4 --set motion.0.hold_s=4 --no-video \
  --set firmware.calibration_samples=0 >/dev/null 2>&1
check "calibration_samples=0: the report does not say after calibration" bash -c "! grep -q 'after calibration' '$tmp/nocal/report.md'"
check "calibration_samples=0: the report says no calibration was done" grep -q '^## Metrics (no calibration' "$tmp/nocal/report.md"
"$bin" run "$src/scenarios/wedge_45.yaml" --out "$tmp/wedgecal" --duration 4 --set motion.0.hold_s=4 --no-video \
  --set firmware.calibrate_accel=false --set outputs.lang=en >/dev/null 2>&1
"$bin" run "$src/scenarios/wedge_45.yaml" --out "$tmp/fr" --duration 4 --set motion.0.hold_s=4 --no-video \
  --set firmware.calibrate_accel=false --lang fr >/dev/null 2>&1
check "calibration_samples=0: the verification table is there" grep -q '^| roll [-0-9.]*°, pitch 4[0-9.]*° | ' "$tmp/nocal/report.md"
check "calibrate_accel false: no accelerometer offsets claimed" bash -c "grep -q 'the accelerometer is not calibrated' '$tmp/wedgecal/report.md' && ! grep -q 'Z rectified' '$tmp/wedgecal/report.md'"
check "--lang fr: the report in French" bash -c "grep -q '^## Étalonnage' '$tmp/fr/report.md' && grep -q 'TANGAGE' '$tmp/fr/report.md'"
check "--lang fr: the CSVs do not change" cmp -s "$tmp/fr/estimates.csv" "$tmp/wedgecal/estimates.csv"
printf 'name: short\ndescription: d\nduration_s: 3\nsetup: table\nmotion:\n  - { hold_s: 3 }\n' >"$tmp/short.yaml"
"$bin" sweep "$tmp/short.yaml" --param firmware.calibration_samples=100:2000:2 --out "$tmp/swcal" >"$tmp/swcal.out" 2>&1
check "sweep: a value with no estimate is never best" grep -q '^best firmware.calibration_samples = 100[:,]' "$tmp/swcal.out"
"$bin" sweep "$tmp/short.yaml" --param firmware.calibration_samples=1000:2000:2 --out "$tmp/swnone" >"$tmp/swnone.out" 2>&1
check "sweep: no estimate anywhere, no best value" grep -q 'firmware.calibration_samples=1000:2000:2: no value gave accel_tilt a score' "$tmp/swnone.out"
# --- Issue 11: nothing lost, nothing injected ---------------------------------------------------------------------------
tiny='name: tiny
description: d
duration_s: 0.3
setup: table
motion:
  - { hold_s: 0.3 }
firmware: { calibration_samples: 10 }
'
printf '%s' "$tiny" >"$tmp/tiny.yaml"
# PIL: the sketch calibrates itself, so imu.csv's calibrated columns stay empty (never zeros), even with 0 samples; a
# host-only key is named as ignored.
"$bin" run "$src/scenarios/pil_rig_sweep.yaml" --duration 1 --no-video --set firmware.calibration_samples=0 \
  --set firmware.gyro_sensitivity_mdps_lsb=61.04 --out "$tmp/pil0" >/dev/null 2>"$tmp/err"
check "pil: no calibrated values of the host's in imu.csv" bash -c "[ \"\$(sed -n 3p '$tmp/pil0/imu.csv' | cut -d, -f20-25)\" = ',,,,,' ]"
check "pil: firmware.gyro_sensitivity_mdps_lsb named as ignored" grep -q "ignored: .*firmware.gyro_sensitivity_mdps_lsb" "$tmp/err"
# A key of the other firmware mode is said, not silently dropped.
"$bin" run "$tmp/tiny.yaml" --set 'firmware.press={pin: 4, at_s: 0.1, hold_s: 0.1}' --out "$tmp/press" --no-video >/dev/null 2>"$tmp/err"
check "host mode says it ignores firmware.press" grep -q "warning: firmware.press: the buttons are the sketch's" "$tmp/err"
# Paths are argv elements, never shell text: quotes, spaces and semicolons in --out, with plots and video.
mkdir -p "$tmp/inj"
(cd "$tmp/inj" && "$bin" run "$tmp/tiny.yaml" --out "x';touch PWNED;' y" --set outputs.video.width=64 \
  --set outputs.video.height=48 --set outputs.video.fps=10 >/dev/null 2>"$tmp/err")
check "--out with quotes and a semicolon exits 0" test $? -eq 0
check "nothing injected" test ! -e "$tmp/inj/PWNED"
check "plots drawn under that name" test -s "$tmp/inj/x';touch PWNED;' y/angles.png"
check "video encoded under that name" test -s "$tmp/inj/x';touch PWNED;' y/video.mp4"
mkdir -p "$tmp/o'brien"
(cd "$tmp/o'brien" && "$bin" run "$tmp/tiny.yaml" --no-video >/dev/null 2>&1)
check "default --out under a folder with an apostrophe" bash -c "ls '$tmp'/o\\'brien/runs/tiny-*/errors.png >/dev/null"
long="$tmp/$(printf 'a%.0s' $(seq 250))"
"$bin" run "$tmp/tiny.yaml" --out "$long" --no-video >/dev/null 2>&1
check "a 250-character --out name is accepted" test -s "$long/truth.csv"

# The final rename never replaces what the run did not own.
slow='name: slow
description: d
duration_s: 100
setup: table
motion:
  - { hold_s: 100 }
outputs: { plots: false, report: false }
'
printf '%s' "$slow" >"$tmp/slow.yaml"
"$bin" run "$tmp/slow.yaml" --out "$tmp/X" --no-video >/dev/null 2>"$tmp/err" &
pid=$!
for _ in $(seq 600); do ls -A "$tmp" | grep -q '^\.X\.partial-' && break; sleep 0.05; done
mkdir "$tmp/X"; echo important >"$tmp/X/precious.txt"
wait $pid; rc=$?
check "a directory made during the run: exit 2" test $rc -eq 2
check "... naming it" grep -q "$tmp/X: appeared or changed while the run was being written" "$tmp/err"
check "... and its file is kept" bash -c "[ \"\$(ls -A '$tmp/X')\" = precious.txt ] && grep -q important '$tmp/X/precious.txt'"
"$bin" run "$tmp/slow.yaml" --out "$tmp/Y" --no-video >/dev/null 2>"$tmp/e1" & p1=$!
"$bin" run "$tmp/slow.yaml" --out "$tmp/Y" --no-video --seed 2 >/dev/null 2>"$tmp/e2" & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
check "two runs to one --out: one exits 0, the other 2" bash -c "[ '$r1 $r2' = '0 2' ] || [ '$r1 $r2' = '2 0' ]"
check "... the other names the path" bash -c "cat '$tmp/e1' '$tmp/e2' | grep -q '$tmp/Y: appeared or changed'"
check "... one complete run is there" test -s "$tmp/Y/metrics.json"
"$bin" run "$tmp/tiny.yaml" --out "$tmp/F" --no-video >/dev/null 2>&1; echo old >"$tmp/F/a"
"$bin" run "$tmp/slow.yaml" --out "$tmp/F" --force --no-video >/dev/null 2>"$tmp/err" &
pid=$!
for _ in $(seq 600); do ls -A "$tmp" | grep -q '^\.F\.partial-' && break; sleep 0.05; done
mv "$tmp/F" "$tmp/F.orig"; mkdir "$tmp/F"; echo new >"$tmp/F/b"
wait $pid; rc=$?
check "--force never removes a directory put in place of the accepted one" bash -c "[ $rc -eq 2 ] && [ \"\$(ls -A '$tmp/F')\" = b ] && [ -s '$tmp/F.orig/a' ]"
mkdir -p "$tmp/empty"; "$bin" run "$tmp/tiny.yaml" --out "$tmp/empty" --no-video >/dev/null 2>&1
check "an empty directory is filled" test -s "$tmp/empty/truth.csv"
ln -s "$tmp/empty2" "$tmp/link"; mkdir -p "$tmp/empty2"
"$bin" run "$tmp/tiny.yaml" --out "$tmp/link" --no-video >/dev/null 2>&1
check "a link to an empty directory: the run goes where it points" bash -c "[ -L '$tmp/link' ] && [ -s '$tmp/empty2/truth.csv' ]"
# A killed writer leaves its marker written (the writer locks it, then writes it) and unlocked; a marker still empty,
# or none yet, is a writer starting at this instant (kept; removed only once a day old).
mkdir -p "$tmp/st/.old.partial-$$" "$tmp/st/.live.partial-$$" "$tmp/st/.starting.partial-$$"
printf 'imubench output directory: `--force` may replace it as a whole\nformat 1\nwritten by host %s, pid %s\n' \
  "$(hostname)" "$$" >"$tmp/st/.old.partial-$$/.imubench-output"
: >"$tmp/st/.starting.partial-$$/.imubench-output"
"$bin" run "$tmp/tiny.yaml" --out "$tmp/st/new" --no-video >/dev/null 2>&1
check "stale partial directory (its marker's lock free, though its PID lives) removed" test ! -e "$tmp/st/.old.partial-$$"
check "partial directory still being made (no marker yet) kept" test -d "$tmp/st/.live.partial-$$"
check "partial directory still being made (its marker empty, not locked yet) kept" test -d "$tmp/st/.starting.partial-$$"

# Writers check their writes.
mkdir -p "$tmp/cat"; cp "$tmp/tiny.yaml" "$tmp/cat/"
"$bin" report-all --dir "$tmp/cat" --out /dev/full >/dev/null 2>"$tmp/err"
check "report-all --out /dev/full fails" test $? -ne 0
check "... naming it" grep -q '/dev/full: write error' "$tmp/err"
"$bin" list --dir "$tmp/cat" >/dev/full 2>"$tmp/err"
check "stdout on /dev/full fails" test $? -ne 0

# Stop signals at any stage: 130/143, nothing that looks complete, children reaped.
child_of() {  # child_of PID NAME: waits (up to 60 s) for a child NAME of PID and prints its pid
  for _ in $(seq 1200); do pgrep -P "$1" "$2" && return 0; sleep 0.05; done; return 1
}
reap() {  # reap PID: its exit status, waiting at most 30 s (then SIGKILL: an ignored stop fails instead of hanging)
  for _ in $(seq 600); do kill -0 "$1" 2>/dev/null || break; sleep 0.05; done
  kill -KILL "$1" 2>/dev/null; wait "$1"
}
long_plots='name: lp
description: d
duration_s: 120
setup: table
motion:
  - { hold_s: 120 }
outputs: { report: false }
'
printf '%s' "$long_plots" >"$tmp/lp.yaml"
"$bin" run "$tmp/lp.yaml" --out "$tmp/sg1" --no-video >/dev/null 2>&1 &
pid=$!; g=$(child_of $pid gnuplot | tr '\n' ' '); kill -TERM $pid; reap $pid; rc=$?  # one or two (two plots at a time)
check "SIGTERM while gnuplot draws: 143" test $rc -eq 143
check "... gnuplot was running" test -n "$g"
check "... and is reaped" bash -c "for p in $g; do kill -0 \$p 2>/dev/null && exit 1; done; exit 0"
check "... no run directory" bash -c "[ ! -e '$tmp/sg1' ] && ! ls -A '$tmp' | grep -q '^\.sg1\.'"
setsid "$bin" run "$tmp/lp.yaml" --out "$tmp/sg2" --no-video >/dev/null 2>&1 &
pid=$!; g=$(child_of $pid gnuplot); kill -INT -- -$pid; reap $pid; rc=$?
check "Ctrl-C to the process group during plots: 130" test $rc -eq 130
check "... no run directory" test ! -e "$tmp/sg2"
setsid "$bin" run "$tmp/lp.yaml" --out "$tmp/sg3" --set outputs.plots=false --set outputs.video.width=64 --set outputs.video.height=48 >/dev/null 2>&1 &
pid=$!; f=$(child_of $pid ffmpeg); sleep 0.5; kill -INT -- -$pid; reap $pid; rc=$?
check "Ctrl-C to the process group during the video: 130" test $rc -eq 130
check "... ffmpeg was running and is reaped" bash -c "[ -n '$f' ] && ! kill -0 '$f' 2>/dev/null"
check "... no run directory" test ! -e "$tmp/sg3"
mkfifo "$tmp/fifo.yaml"
"$bin" run "$tmp/fifo.yaml" --out "$tmp/sg4" >/dev/null 2>&1 &
pid=$!; sleep 0.5; kill -TERM $pid; reap $pid; rc=$?
check "SIGTERM while waiting for a FIFO scenario: 143" test $rc -eq 143
"$bin" run <(cat "$tmp/tiny.yaml") --out "$tmp/sg5" --no-video >/dev/null 2>&1
check "a scenario from a pipe runs" test -s "$tmp/sg5/truth.csv"
"$bin" sweep "$tmp/slow.yaml" --param estimators.complementary.alpha=0.9:0.99:10000 --seeds 100 --out "$tmp/sg6" >/dev/null 2>&1 &
pid=$!; sleep 1; kill -TERM $pid; reap $pid; rc=$?
check "SIGTERM during a large sweep: 143" test $rc -eq 143
check "... no sweep directory" test ! -e "$tmp/sg6"

# outputs.plots.estimators chooses the plotted ones; --lang fr: the page and the plots in French.
"$bin" run "$tmp/tiny.yaml" --out "$tmp/pe" --no-video --lang fr --set 'outputs.plots.estimators=[madgwick, accel_tilt]' >/dev/null 2>&1
check "plots.estimators: two estimators plotted" bash -c "grep -o 'est:\[[^]]*\]' '$tmp/pe/report.html' | grep -q '^est:\[{name:\"madgwick\",heading:true},{name:\"accel_tilt\",heading:false}\]\$' || grep -o 'est:\[[^]]*\]' '$tmp/pe/report.html' | grep -q '^est:\[{name:\"accel_tilt\",heading:false},{name:\"madgwick\",heading:true}\]\$'"
check "... every estimator still runs" test "$(head -1 "$tmp/pe/estimates.csv" | tr ',' '\n' | grep -c '_q_w$')" -eq "$(head -1 "$tmp/spin/estimates.csv" | tr ',' '\n' | grep -c '_q_w$')"
check "... and scenario.yaml says which" grep -q 'plots: {enabled: true, estimators: \[madgwick, accel_tilt\]}' "$tmp/pe/scenario.yaml"
check "--lang fr: report.html in French" bash -c "grep -q '<html lang=\"fr\">' '$tmp/pe/report.html' && grep -q 'ROULIS' '$tmp/pe/report.html' && grep -q 'temps \[s\]' '$tmp/pe/report.html'"

# --set keeps the other estimators, --estimators keeps the file's parameters.
"$bin" run "$tmp/tiny.yaml" --out "$tmp/est1" --no-video --set estimators.madgwick.beta=0.2 >/dev/null 2>&1
all_est="$(head -1 "$tmp/spin/estimates.csv" | tr ',' '\n' | grep -c '_q_w$')"  # a run with the default: every estimator
check "--set below estimators keeps all $all_est" test "$(head -1 "$tmp/est1/estimates.csv" | tr ',' '\n' | grep -c '_q_w$')" -eq "$all_est"
check "... and sets the parameter" grep -q 'madgwick: {beta: 0.2,' "$tmp/est1/scenario.yaml"
printf '%s' "$tiny" >"$tmp/est.yaml"; printf 'estimators: { madgwick: { beta: 0.9 }, kalman: {} }\n' >>"$tmp/est.yaml"
"$bin" run "$tmp/est.yaml" --out "$tmp/est2" --no-video --estimators madgwick >/dev/null 2>&1
check "--estimators keeps the file's parameters" grep -q 'madgwick: {beta: 0.9,' "$tmp/est2/scenario.yaml"
check "... and selects" bash -c "! grep -q kalman '$tmp/est2/scenario.yaml'"
"$bin" replay --input "$tmp/est1/truth.csv" --rate 1000 --set estimators.madgwick.beta=0.2 --out "$tmp/est3" >/dev/null 2>&1
check "replay --set below estimators keeps all $all_est" test "$(head -1 "$tmp/est3/estimates.csv" | tr ',' '\n' | grep -c '_q_w$')" -eq "$all_est"

# Inputs that used to fail only at the end now give the run and a warning.
"$bin" run "$tmp/tiny.yaml" --out "$tmp/l1" --no-video --duration 0.001 >/dev/null 2>"$tmp/err"
check "--duration 0.001: a run without plots" bash -c "[ -s '$tmp/l1/truth.csv' ] && grep -q 'warning: no plots: the run has 1 truth row' '$tmp/err'"
"$bin" run "$tmp/tiny.yaml" --out "$tmp/l2" --no-video --set firmware.registers.CTRL1_XL=0x00 --set firmware.registers.CTRL2_G=0x00 >/dev/null 2>"$tmp/err"
check "both sensors powered down: a run with a warning" bash -c "[ -s '$tmp/l2/angles.png' ] && grep -q 'both sensors are in power-down' '$tmp/err'"
mkdir -p "$tmp/bin"; ln -s "$(command -v ffmpeg)" "$tmp/bin/ffmpeg"
env PATH="$tmp/bin" "$bin" run "$tmp/tiny.yaml" --out "$tmp/l3" --set outputs.video.width=64 --set outputs.video.height=48 >/dev/null 2>"$tmp/err"
check "gnuplot missing from PATH: the run without plots" bash -c "[ -s '$tmp/l3/video.mp4' ] && ! ls '$tmp/l3' | grep -q png && grep -q 'no plots: gnuplot: not found in PATH' '$tmp/err'"
env PATH="$tmp/nobin" "$bin" run "$tmp/tiny.yaml" --out "$tmp/l4" >/dev/null 2>"$tmp/err"
check "ffmpeg missing from PATH: the run without video" bash -c "[ -s '$tmp/l4/truth.csv' ] && [ ! -e '$tmp/l4/video.mp4' ] && grep -q 'no video: ffmpeg not found' '$tmp/err'"

# One number rule: decimal unless 0x/0b.
"$bin" run "$tmp/tiny.yaml" --out "$tmp/n1" --no-video --seed 00012 --set firmware.calibration_samples=010 \
  --set firmware.loop_hz=0x64 --set firmware.registers.CTRL2_G=0b01101100 >/dev/null 2>&1
check "--seed 00012 is 12" grep -q '^seed: 12$' "$tmp/n1/scenario.yaml"
check "010 is 10 for an integer key" grep -q 'calibration_samples: 10$' "$tmp/n1/scenario.yaml"
check "0x64 is 100 for a number key" grep -q 'loop_hz: 100$' "$tmp/n1/scenario.yaml"
check "0b01101100 is 0x6C" grep -q 'CTRL2_G: 0x6c' "$tmp/n1/scenario.yaml"
printf '\xEF\xBB\xBFt_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g\n0,0,0,0,0,0,1\n0.01,1e-320,0,0,0,0,1\n' >"$tmp/bom.csv"
"$bin" replay --input "$tmp/bom.csv" --rate 100 --out "$tmp/n2" >/dev/null 2>"$tmp/err"
check "replay CSV with a UTF-8 BOM and a subnormal 1e-320" bash -c "[ \"\$(wc -l <'$tmp/n2/estimates.csv')\" -eq 3 ]"

# The run's summary in the course's language (issue 15): --lang fr and outputs.lang, the decimal comma; English default.
"$bin" run "$tmp/tiny.yaml" --out "$tmp/fr1" --no-video --lang fr >"$tmp/fr.out" 2>&1
check "--lang fr: summary names ROULIS and TANGAGE" bash -c "grep -q 'ROULIS' '$tmp/fr.out' && grep -q 'TANGAGE' '$tmp/fr.out'"
check "--lang fr: the metrics table in French" grep -q '^estimateur  *incl. RMS  *incl. max  *cap RMS$' "$tmp/fr.out"
check "--lang fr: decimal comma" grep -qE '^madgwick  *[0-9]+,[0-9]{3}°' "$tmp/fr.out"
check "--lang fr: étalonnage" grep -q 'étalonnage terminé à [0-9]*,[0-9]* s' "$tmp/fr.out"
check "--lang fr: the chip configuration in French, decimal comma" bash -c "grep -qE '^accéléromètre : [0-9]+ Hz, ±[0-9]+ g \([0-9]+,[0-9]{3} mg/LSB\), .*filtre anti-repliement' '$tmp/fr.out' && grep -q '^gyromètre : ' '$tmp/fr.out' && ! grep -q 'anti-alias' '$tmp/fr.out'"
check "--lang fr: CSV files unchanged" bash -c "head -1 '$tmp/fr1/estimates.csv' | grep -q '^t_s,' && ! grep -q '[0-9],[0-9]*°' '$tmp/fr1/estimates.csv'"
"$bin" run "$tmp/tiny.yaml" --out "$tmp/fr2" --no-video --set outputs.lang=en >"$tmp/en.out" 2>&1
check "outputs.lang=en: English summary" bash -c "grep -q '^estimator  *tilt RMS  *tilt max  *heading RMS$' '$tmp/en.out' && ! grep -q ROULIS '$tmp/en.out'"
mkdir -p "$tmp/cat"; cp "$tmp/tiny.yaml" "$tmp/cat/"
"$bin" report-all --dir "$tmp/cat" --lang fr >/dev/null 2>"$tmp/err"
check "report-all --lang fr runs" test $? -eq 0
"$bin" report-all --dir "$tmp/cat" --lang xx >/dev/null 2>"$tmp/err"
check "report-all --lang xx: exit 2" test $? -eq 2
check "report-all --lang xx: the message names outputs.lang" grep -q 'outputs.lang' "$tmp/err"

"$bin" list >"$tmp/list" 2>&1
check "list exits 0" test $? -eq 0
check "list shows spin_36dps with its description" grep -q 'spin_36dps.yaml.*36 °/s' "$tmp/list"

# grade: a class of three (a good sketch, one that does not compile on a known line, a folder without a sketch) on the
# 45° wedge; its pitch reads atan2(sin 45°, cos 45°) = 45° (choice 1), ±2° for seed 1's uncalibrated bias.
mkdir -p "$tmp/class/alice" "$tmp/class/bob" "$tmp/class/carol"
cat >"$tmp/class/alice/alice.ino" <<'INO'
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);

void setup() {
  Serial.begin(115200);
  myIMU.begin();
  delay(50);  // the chip's first sample
}

void loop() {
  float ax = myIMU.readFloatAccelX();
  float ay = myIMU.readFloatAccelY();
  float az = myIMU.readFloatAccelZ();
  Serial.print("roulis:");
  Serial.print(atan2(ay, sqrt(ax * ax + az * az)) * 180 / PI);
  Serial.print(",tangage:");
  Serial.println(atan2(-ax, az) * 180 / PI);
  delay(100);
}
INO
printf 'void setup() {\n  Serial.begin(9600);\n}\nvoid loop() {\n  Serial.println(angle);\n}\n' >"$tmp/class/bob/bob.ino"
printf 'nothing here yet\n' >"$tmp/class/carol/README.txt"
printf 'the class list\n' >"$tmp/class/notes.txt"
gset=(--scenario "$src/scenarios/wedge_45.yaml" --set duration_s=4
      --set 'outputs.serial={angles: {roll: roulis, pitch: tangage, convention: choice1}}')
"$bin" grade "$tmp/class" "${gset[@]}" --out "$tmp/grade1" >"$tmp/grade.out" 2>"$tmp/err"
check "grade: exit 0 with a sketch that does not build" test $? -eq 0
check "grade: grade.csv's header" bash -c "head -1 '$tmp/grade1/grade.csv' | grep -qx 'student,compiled,error,flash_bytes,ram_bytes,lines,value_lines,labels,loop_hz,roll_label,roll_samples,roll_rms_deg,roll_max_deg,roll_still_rms_deg,pitch_label,pitch_samples,pitch_rms_deg,pitch_max_deg,pitch_still_rms_deg,warnings'"
check "grade: three rows in name order" bash -c "[ \"\$(tail -n +2 '$tmp/grade1/grade.csv' | cut -d, -f1 | tr '\n' ' ')\" = 'alice bob carol ' ]"
check "grade: alice compiled, pitch RMS under 2°" awk -F, '$1 == "alice" { ok = $2 == 1 && $4 > 0 && $6 > 10 && $8 == "roulis|tangage" && $15 == "tangage" && $16 > 10 && $17 != "" && $17 < 2 } END { exit !ok }' "$tmp/grade1/grade.csv"
check "grade: bob did not compile, the error names bob.ino:5:" bash -c "grep '^bob,0,' '$tmp/grade1/grade.csv' | grep -q 'bob.ino:5:[0-9]*: error:'"
check "grade: carol has no sketch" grep -q '^carol,0,no sketch' "$tmp/grade1/grade.csv"
check "grade: alice's run directory with its report" bash -c "[ -s '$tmp/grade1/runs/alice/serial.txt' ] && [ -s '$tmp/grade1/runs/alice/metrics.json' ] && [ ! -e '$tmp/grade1/runs/bob' ]"
check "grade: index.html links alice's report and shows bob's error" bash -c "grep -q 'href=\"runs/alice/report' '$tmp/grade1/index.html' && grep -q '^<pre>bob: the sketch does not compile' '$tmp/grade1/index.html' && grep -q '^bob/bob.ino:5:[0-9]*: error:' '$tmp/grade1/index.html'"
check "grade: grade.md and grade.xlsx" bash -c "grep -q '^| alice | yes |' '$tmp/grade1/grade.md' && head -c 2 '$tmp/grade1/grade.xlsx' | grep -q PK"
check "grade: the file in the class folder is a note" grep -q 'note: notes.txt: a file directly in the class folder, ignored' "$tmp/err"
check "grade: the summary names the output" grep -q "grade directory: $tmp/grade1 " "$tmp/grade.out"
"$bin" grade "$tmp/class" "${gset[@]}" --jobs 1 --out "$tmp/grade2" >/dev/null 2>&1
check "grade: same class, same grade.csv and grade.md bytes (any --jobs)" bash -c "cmp -s '$tmp/grade1/grade.csv' '$tmp/grade2/grade.csv' && cmp -s '$tmp/grade1/grade.md' '$tmp/grade2/grade.md'"
"$bin" grade "$tmp/class" "${gset[@]}" --out "$tmp/grade1" >/dev/null 2>"$tmp/err"
check "grade: an existing OUT refused without --force (exit 2)" test $? -eq 2
"$bin" grade "$tmp/noclass" "${gset[@]}" --out "$tmp/grade3" >/dev/null 2>"$tmp/err"
check "grade: a missing DIR is exit 2 and no OUT" bash -c "[ $? -eq 2 ] && [ ! -e '$tmp/grade3' ] && grep -q 'noclass: no such folder' '$tmp/err'"
"$bin" grade "$tmp/class" "${gset[@]}" --set duration_s=abc --out "$tmp/grade4" >/dev/null 2>"$tmp/err"
check "grade: a bad --set is exit 2 naming it, and no OUT" bash -c "[ $? -eq 2 ] && [ ! -e '$tmp/grade4' ] && grep -q duration_s '$tmp/err'"
check "grade: no partial directory left" test -z "$(ls -A "$tmp" | grep partial)"
# Nothing scored is never reported as perfect: a replay whose every row is outside the mask has null figures, says so,
# and warns (issue 24, item 7).
printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g,true_q_w,true_q_x,true_q_y,true_q_z,movement\n' >"$tmp/mask0.csv"
for i in 0 1 2 3 4 5 6 7 8 9; do printf '0.0%s,0,0,0,0,0,1,1,0,0,0,0\n' "$i" >>"$tmp/mask0.csv"; done
"$bin" replay --input "$tmp/mask0.csv" --rate 100 --out "$tmp/mask0" >"$tmp/mask0.out" 2>"$tmp/err"
check "replay: nothing inside the mask is exit 0" test $? -eq 0
check "replay: its tilt RMS is null with not_scored, never 0" bash -c "grep -q '\"tilt_rms_deg\": null' '$tmp/mask0/metrics.json' && grep -q 'not_scored' '$tmp/mask0/metrics.json' && ! grep -q '\"tilt_rms_deg\": 0' '$tmp/mask0/metrics.json'"
check "replay: the summary says not scored and warns" bash -c "grep -q 'not scored' '$tmp/mask0.out' && grep -q 'nothing scored' '$tmp/err'"
# File names as cells (issue 24, item 8): score.csv quotes and neutralises a name a spreadsheet would run as a formula
# or split at its comma; score.md escapes its '|'.
mkdir -p "$tmp/inj"
cp "$tmp/mask0.csv" "$tmp/inj/=1+2|a,b.csv"
sed -i 's/,0$/,1/' "$tmp/inj/=1+2|a,b.csv"
"$bin" score "$tmp/inj" --rate 100 --estimators madgwick --out "$tmp/inj_out" >/dev/null 2>"$tmp/err"
check "score: a formula-like file name is quoted and neutralised in score.csv" \
  grep -qx '"'"'"'=1+2|a,b.csv",10,0,0.0000,0.0000' "$tmp/inj_out/score.csv"
check "score: its '|' is escaped in score.md" grep -qF '| =1+2\|a,b.csv | 10 |' "$tmp/inj_out/score.md"
# grade: a class of ten (the corpus's students' sketches, one folder each as a student hands it in) on the wedge: every
# one compiles and prints; the choice-1 one reads the wedge's pitch, 45° within seed 1's uncalibrated bias (±2°) but for
# its first line, read before the chip's first sample (0°: a 45° error): RMS <= sqrt((45² + n·2²) / n).
mkdir -p "$tmp/class10"
for s in acc_choix1_atan2 acc_traceur_choix2 acc_choix3_independants gyro_lacet_millis gyro_dt_fixe_micros \
         madgwick_micros kalman_roulis_tangage complementaire_recursif lcd_roulis_tangage potentiometres_vs_acc; do
  cp -r "$src/sketches/students/$s" "$tmp/class10/$s"
done
"$bin" grade "$tmp/class10" --scenario "$src/scenarios/wedge_45.yaml" --set duration_s=4 \
  --set 'outputs.serial={angles: {roll: ROULIS Acc, pitch: TANGAGE Acc, convention: choice1}}' --out "$tmp/grade10" \
  >"$tmp/grade10.out" 2>"$tmp/err"
check "grade: a class of ten, exit 0" test $? -eq 0
check "grade: ten rows, every sketch compiled and printed" \
  awk -F, 'NR > 1 { n++; if ($2 == 1 && $7 > 0) ok++ } END { exit !(n == 10 && ok == 10) }' "$tmp/grade10/grade.csv"
check "grade: the choice-1 sketch reads the wedge's 45° pitch" \
  awk -F, '$1 == "acc_choix1_atan2" { ok = $15 == "TANGAGE Acc" && $16 > 10 && $17 != "" && $17 < sqrt((2025 + $16 * 4) / $16) } END { exit !ok }' "$tmp/grade10/grade.csv"

# --set of a text key keeps the value as written ('#' is not a comment there); quoted, it is the quoted text.
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/desc" --no-video --duration 1 --set motion.0.hold_s=1 \
  --set 'description=Run #3 with beta 0.2' >/dev/null 2>&1
check "--set description keeps '#3 with beta 0.2'" grep -qF 'Run #3 with beta 0.2' "$tmp/desc/scenario.yaml"
check "--set description: the report says it whole" grep -qF 'Run #3 with beta 0.2' "$tmp/desc/report.md"
"$bin" run "$src/scenarios/spin_36dps.yaml" --out "$tmp/desc2" --no-video --duration 1 --set motion.0.hold_s=1 \
  --set 'description="quoted: yes"' >/dev/null 2>&1
check "--set description=\"…\" is the quoted text" grep -qE '^description: .?quoted: yes.?$' "$tmp/desc2/scenario.yaml"

# Issue 24, item 3: SIGINT while a .csv.gz inflates (4 GiB of blank lines from a few MB) is obeyed at once: 130,
# nothing written. The process is stopped as soon as it has the file open, signalled, continued: the signal lands while
# it reads (the reader looks at the stop flag every 64 KiB; the 256 MiB bound would end it with exit 2 otherwise).
yes "$(printf '%1023s' '')" | head -n 1024 | gzip -c >"$tmp/sb.gz"
for _ in $(seq 12); do cat "$tmp/sb.gz" "$tmp/sb.gz" >"$tmp/sb2.gz"; mv "$tmp/sb2.gz" "$tmp/sb.gz"; done
{ printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g\n' | gzip -c; cat "$tmp/sb.gz"; } >"$tmp/sigbomb.csv.gz"
"$bin" replay --input "$tmp/sigbomb.csv.gz" --rate 100 --out "$tmp/sigout" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 2000); do ls -l /proc/$pid/fd 2>/dev/null | grep -q sigbomb && break; sleep 0.005; done
kill -STOP $pid; kill -INT $pid; kill -CONT $pid
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
kill -KILL $pid 2>/dev/null; wait $pid; rc=$?
check "SIGINT while a .csv.gz inflates: 130 within 5 s" test $rc -eq 130
check "... no output directory" bash -c "[ ! -e '$tmp/sigout' ] && ! ls -A '$tmp' | grep -q '^\.sigout\.'"
rm -f "$tmp"/sb*.gz "$tmp/sigbomb.csv.gz"
# Issue 24, item 12: simreal's kinds file: an entry given twice is warned of with both lines, a recording without a kind
# is named (both once, on stderr; the run goes on).
mkdir -p "$tmp/sr"
for r in a b; do
  { printf 't_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g,true_q_w,true_q_x,true_q_y,true_q_z,movement\n'
    for i in $(seq 0 199); do printf '%d.%02d,0,0,0,0,0,1,1,0,0,0,%d\n' $((i / 100)) $((i % 100)) $((i >= 50)); done; } >"$tmp/sr/$r.csv"
done
printf 'file,kind\na,slow\nc,fast\na,fast\n' >"$tmp/sr_kinds.csv"
"$bin" simreal "$tmp/sr" --kinds "$tmp/sr_kinds.csv" --estimators madgwick --no-synthetic --jobs 1 >/dev/null 2>"$tmp/err"
check "simreal with a kinds file repeating an entry and missing a recording: exit 0" test $? -eq 0
check "... the repeated entry is warned of with both lines" \
  grep -qF "sr_kinds.csv:4: 'a' is given a kind again (first at line 2, 'slow'): 'fast' is used" "$tmp/err"
check "... the recording without a kind is named" \
  grep -qF "sr_kinds.csv: no kind for 1 recording of $tmp/sr (counted as 'unknown'): b.csv" "$tmp/err"
echo "cli: $passes passed, $fails failed"
test $fails -eq 0
