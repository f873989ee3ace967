#!/usr/bin/env bash
# imubench campaign end to end (issue 28): percentiles against an analytic distribution, the local run against the same
# campaign planned, run by GNU parallel and collected (byte-identical), a missing run listed in retry.txt and completed
# by it, and bad specs refused at their line and key. Usage: campaign_test.sh BUILT_IMUBENCH SOURCE_DIR
set -u
bin="$(realpath "$1")"; src="$(realpath "$2")"
export IMUBENCH_HOME="$src"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passes=$((passes+1)); else echo "FAIL: $name"; fails=$((fails+1)); fi
}
near() {  # near GOT WANT REL_TOL: GOT is a number and |got - want| <= tol * want
  awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN { if (g !~ /^-?[0-9]+(\.[0-9]+)?$/) exit 1; d = g - w; if (d < 0) d = -d; exit !(d <= t * w) }'
}
stat_of() {  # stat_of FILE ESTIMATOR COLUMN_NAME: the value of that column on the estimator's row
  awk -F, -v e="$2" -v c="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next } $0 ~ ","e"," { print $k; exit }' "$1"
}

# 1. The distribution a device draw makes, known in closed form. A flat board at rest, every chip error off but the
# accelerometer's zero-g offset (Gaussian, sigma 0.04 g per axis): accel_tilt's tilt error is the angle of the offset's
# horizontal part, atan(sqrt(bx^2 + by^2) / (1 + bz)), a Rayleigh distribution of sigma atan(0.04) = 2.2906 deg to first
# order. Its quantiles: Q(p) = sigma sqrt(-2 ln(1 - p)), so p50 = 2.697, p95 = 5.607 deg; its mean sigma sqrt(pi/2) = 2.871.
# 400 devices: the sample p50 and p95 have a standard error of 3.5-3.6 %, the mean 2.6 %; the tolerances are 3.4 of them.
cat >"$tmp/flat.yaml" <<'YAML'
name: flat
description: flat at rest, only the accelerometer offset drawn
duration_s: 3
setup: table
motion:
  - { hold_s: 3 }
chip:
  errors: { gyro_noise_dps_rthz: 0, accel_noise_g_rthz: 0, accel_scale: 0, accel_cross_axis: 0, accel_bias_tempco_g_per_c: 0,
            accel_scale_tempco_per_c: 0 }
firmware: { calibrate_accel: false }
estimators: [accel_tilt]
outputs: { video: false }
YAML
cat >"$tmp/rayleigh.yaml" <<YAML
scenarios: [$tmp/flat.yaml]
devices: 400
metric: tilt_rms_deg
pass: "tilt_rms_deg < 2.6"
YAML
"$bin" campaign "$tmp/rayleigh.yaml" --jobs 2 --out "$tmp/ray" >"$tmp/ray.out" 2>&1
check "the Rayleigh campaign runs (exit 0)" test $? -eq 0
st="$tmp/ray/campaign_stats.csv"
check "400 runs of accel_tilt" test "$(stat_of "$st" accel_tilt runs)" = 400
p50="$(stat_of "$st" accel_tilt p50_tilt_rms_deg)"; p95="$(stat_of "$st" accel_tilt p95_tilt_rms_deg)"
mean="$(stat_of "$st" accel_tilt mean_tilt_rms_deg)"; yield="$(stat_of "$st" accel_tilt yield_fraction)"
check "p50 $p50 is the Rayleigh median 2.697 deg (12 %)" near "$p50" 2.697 0.12
check "p95 $p95 is the Rayleigh 95th percentile 5.607 deg (12 %)" near "$p95" 5.607 0.12
check "mean $mean is sigma sqrt(pi/2) = 2.871 deg (9 %)" near "$mean" 2.871 0.09
# P(tilt < 2.6 deg) = 1 - exp(-2.6^2 / (2 sigma^2)) = 0.4754; its standard error over 400 devices is 0.025.
check "yield $yield is 1 - exp(-x^2 / 2 sigma^2) = 0.475 at 2.6 deg (+-0.085)" \
  awk -v y="$yield" 'BEGIN { exit !(y >= 0.39 && y <= 0.56) }'
check "yield is the share of the rows below the criterion" test "$yield" = "$(awk -F, 'NR > 1 { n++; if ($4 < 2.6) k++ } END { printf "%.6f", k / n }' "$tmp/ray/campaign.csv")"
check "an ECDF plot is drawn" test -s "$tmp/ray/ecdf_flat.png"
check "index.html links the stats" grep -q 'campaign_stats.csv' "$tmp/ray/index.html"

# 2. The same campaign three ways: here, planned + GNU parallel + --collect, and collected with a run missing then
# completed from retry.txt. Byte-identical outputs.
cat >"$tmp/grid.yaml" <<YAML
scenarios: [$tmp/flat.yaml, scenarios/spin_36dps.yaml]
set: { duration_s: 3 }
param: { estimators.complementary.cutoff_hz: "0.1:1:2" }
estimators: [complementary, accel_tilt]
devices: 3
YAML
"$bin" campaign "$tmp/grid.yaml" --jobs 2 --out "$tmp/local" >/dev/null 2>&1
check "the grid campaign runs here" test -s "$tmp/local/campaign.csv"
check "2 scenarios x 2 values x 3 devices x 2 estimators = 24 rows" test "$(($(wc -l <"$tmp/local/campaign.csv") - 1))" -eq 24
check "the grid's values are in campaign.csv" bash -c "cut -d, -f2 '$tmp/local/campaign.csv' | sort -u | tr '\n' ' ' | grep -q '^0.1 1 estimators'"
"$bin" campaign "$tmp/grid.yaml" --plan "$tmp/plan" >/dev/null 2>&1
check "--plan writes 12 job lines" test "$(wc -l <"$tmp/plan/jobs.txt")" -eq 12
check "--plan writes a Slurm array of the lines" grep -q '^#SBATCH --array=0-11%64$' "$tmp/plan/slurm.sbatch"
check "the job lines are self-contained (absolute paths)" bash -c "! grep -v \"^'/\" '$tmp/plan/jobs.txt'"
if command -v parallel >/dev/null; then
  parallel --will-cite --jobs 2 <"$tmp/plan/jobs.txt"
  check "GNU parallel ran every line" test "$(ls "$tmp/plan/runs" | wc -l)" -eq 12
else
  echo "FAIL: GNU parallel (Debian parallel) is not installed"; fails=$((fails+1))
  bash "$tmp/plan/jobs.txt"
fi
"$bin" campaign --collect "$tmp/plan" --out "$tmp/coll" >/dev/null 2>&1
check "--collect exits 0 when every run is there" test $? -eq 0
for f in campaign.csv campaign_stats.csv campaign.md index.html ecdf_flat.png ecdf_spin_36dps.png; do
  check "collected $f is the local $f" cmp -s "$tmp/local/$f" "$tmp/coll/$f"
done
check "no retry.txt when complete" test ! -e "$tmp/coll/retry.txt"
# A killed run leaves no runs/K (only a hidden partial that --collect does not take); here run 5 is simply gone.
rm -rf "$tmp/plan/runs/5"
mkdir "$tmp/plan/runs/.5.partial-999-0"; echo "scenario" >"$tmp/plan/runs/.5.partial-999-0/run.csv"
"$bin" campaign --collect "$tmp/plan" --out "$tmp/part" >/dev/null 2>"$tmp/part.err"
check "--collect with a run missing exits 1" test $? -eq 1
check "... names run 5" grep -q '(5)' "$tmp/part.err"
check "... writes its line to retry.txt" bash -c "test \"\$(wc -l <'$tmp/part/retry.txt')\" -eq 1 && grep -q -- '--run 5 ' '$tmp/part/retry.txt'"
check "... and the rows of the others (22)" test "$(($(wc -l <"$tmp/part/campaign.csv") - 1))" -eq 22
bash "$tmp/part/retry.txt"
"$bin" campaign --collect "$tmp/plan" --out "$tmp/coll2" >/dev/null 2>&1
check "after retry.txt, --collect is complete" test $? -eq 0
check "... and byte-identical to the local run" cmp -s "$tmp/local/campaign_stats.csv" "$tmp/coll2/campaign_stats.csv"

# Runs with no estimate (shorter than the calibration) are said, left out of the statistics, and fail the yield.
printf 'scenarios: [%s]\nset: { duration_s: 1.5 }\ndevices: 2\npass: "tilt_rms_deg < 1"\n' "$tmp/flat.yaml" >"$tmp/short.yaml"
"$bin" campaign "$tmp/short.yaml" --out "$tmp/short" >/dev/null 2>"$tmp/short.err"
check "a campaign of unscored runs still exits 0" test $? -eq 0
check "... and says so" grep -q "accel_tilt: 2 of 2 runs not scored" "$tmp/short.err"
check "... scored_runs 0, yield 0" test "$(stat_of "$tmp/short/campaign_stats.csv" accel_tilt scored_runs),$(stat_of "$tmp/short/campaign_stats.csv" accel_tilt yield_fraction)" = "0,0.000000"

# 3. Bad specs: exit 2 naming the file, line, column and key; nothing written.
bad() {  # bad NAME EXPECTED_MESSAGE YAML
  printf '%s\n' "$3" >"$tmp/bad.yaml"
  "$bin" campaign "$tmp/bad.yaml" --out "$tmp/badout" >/dev/null 2>"$tmp/bad.err"
  local rc=$?
  check "$1: exit 2 ($rc)" test "$rc" -eq 2
  check "$1: '$2' in: $(cat "$tmp/bad.err")" grep -qF -- "$2" "$tmp/bad.err"
  check "$1: nothing written" test ! -e "$tmp/badout"
}
bad "unknown key" "bad.yaml:2:1: key 'devics': unknown key; did you mean 'devices'?" "scenarios: [$tmp/flat.yaml]
devics: 3"
bad "devices missing" "key 'devices'" "scenarios: [$tmp/flat.yaml]"
bad "devices out of range" "bad.yaml:2:10: key 'devices'" "scenarios: [$tmp/flat.yaml]
devices: 0"
bad "a bad grid" "bad.yaml:3:46: key 'param.estimators.complementary.cutoff_hz'" "scenarios: [$tmp/flat.yaml]
devices: 2
param: { estimators.complementary.cutoff_hz: \"1:0:3\" }"
bad "a grid key the scenario refuses" "bad.yaml:3:10: key 'param.estimators.complementary.cutof_hz'" "scenarios: [$tmp/flat.yaml]
devices: 2
param: { estimators.complementary.cutof_hz: [1, 2] }"
bad "a set the scenario refuses" "bad.yaml:3:20: key 'set.duration_s': --set duration_s=-1: key 'duration_s': value -1 is out of range" "scenarios: [$tmp/flat.yaml]
devices: 2
set: { duration_s: -1 }"
bad "a missing scenario" "bad.yaml:1:13: key 'scenarios.0'" "scenarios: [nosuch.yaml]
devices: 2"
bad "a pass on another metric" "bad.yaml:3:7: key 'pass'" "scenarios: [$tmp/flat.yaml]
devices: 2
pass: \"tilt_max_deg < 1\""
bad "the seed is the devices" "key 'set.seed'" "scenarios: [$tmp/flat.yaml]
devices: 2
set: { seed: 3 }"

echo "campaign: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
