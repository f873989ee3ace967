#!/usr/bin/env bash
# report.html in a real browser: headless Chromium opens a short catalogue run's page with #selftest, the page checks
# itself (no script error, every plot drawn: a canvas of its box's size with ink on it, hiding an estimator changes the
# plot and showing it restores it, a zoom of one plot moves every other, the video's duration is the run's, seeking the
# video moves every plot's cursor there, a click on a plot seeks the video) and writes its verdict into the DOM, which
# Chromium dumps. The console must hold no error either. A copy of the page pointed at a missing video must FAIL (the
# test can fail). A screenshot is kept: OUT/report.png.
#   report_html_test.sh IMUBENCH SOURCE_DIR OUT_DIR
# Exit 77 (ctest: skipped) when no headless Chromium is installed.
set -u
bin="$1"
src="$2"
out="$3"
. "$(dirname "$0")/find_chromium.sh" "report.html not tested in a browser"
rm -rf "$out"
mkdir -p "$out"
fail=0
check() {  # check NAME COMMAND...
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi
}
# A short catalogue run with its video (3 s, 10 fps, small frames): report.html beside video.mp4.
"$bin" run "$src/scenarios/spin_36dps.yaml" --duration 3 --set outputs.video.fps=10 --set outputs.video.width=160 \
  --set outputs.video.height=120 --out "$out/run" --force >/dev/null 2>"$out/run.err"
check "the run exits 0" test $? -eq 0
check "report.html written" test -s "$out/run/report.html"
check "no network reference in the page" bash -c "! grep -Eq '(src|href)=\"(https?:)?//' '$out/run/report.html'"
browse() {  # browse PAGE_URL DOM_OUT LOG_OUT [extra args]: the DOM after the page settled (virtual time: timers run at once)
  local url="$1" dom="$2" log="$3"
  shift 3
  timeout 90 "$chrome" --headless --no-sandbox --disable-gpu --no-first-run --mute-audio --hide-scrollbars \
    --user-data-dir="$out/profile" --enable-logging=stderr --v=0 --window-size=1400,1000 --virtual-time-budget=20000 \
    "$@" --dump-dom "$url" >"$dom" 2>"$log"
}
browse "file://$out/run/report.html#selftest" "$out/dom.html" "$out/chromium.log"
check "Chromium ran" test -s "$out/dom.html"
verdict="$(sed -n '/<pre id="selftest">/,/<\/pre>/p' "$out/dom.html" | sed 's/<[^>]*>//g')"
printf '%s\n' "$verdict" | sed 's/^/    /'
check "the page's self-test passed" grep -q '^SELFTEST PASS' <<<"$verdict"
check "every plot checked" bash -c "[ \$(grep -c '^ok   plot [0-9]*: [0-9]* inked' <<<'$verdict') -ge 9 ]"
check "the estimator toggle checked" grep -q '^ok   hiding .* changes plot 0' <<<"$verdict"
check "the video's duration checked" grep -q '^ok   video duration 3 s, the run 3 s' <<<"$verdict"
check "a zoom of one plot moves the others" grep -q '^ok   zooming plot 0 to ' <<<"$verdict"
check "the video's position moves every plot's cursor" grep -q '^ok   the video sought to 1.5 s' <<<"$verdict"
check "a click on a plot seeks the video" grep -q '^ok   a click on plot 1 at 0.75 s seeks the video to 0.75 s' <<<"$verdict"
check "no console error" bash -c "! grep -E 'CONSOLE.*(Uncaught|rror)' '$out/chromium.log'"
# The test can fail: the same page with its video missing.
sed 's|src="video.mp4"|src="missing.mp4"|' "$out/run/report.html" >"$out/run/broken.html"
browse "file://$out/run/broken.html#selftest" "$out/broken_dom.html" "$out/broken.log"
check "a page without its video fails its self-test" grep -q 'SELFTEST FAIL' "$out/broken_dom.html"
# A screenshot for a person to look at.
timeout 90 "$chrome" --headless --no-sandbox --disable-gpu --no-first-run --mute-audio --hide-scrollbars \
  --user-data-dir="$out/profile" --window-size=1400,1600 --virtual-time-budget=10000 \
  --screenshot="$out/report.png" "file://$out/run/report.html" >/dev/null 2>&1
check "screenshot kept: $out/report.png" bash -c "[ \$(stat -c %s '$out/report.png' 2>/dev/null || echo 0) -gt 20000 ]"
# The page's Content-Security-Policy: an inline event handler smuggled into it does not run (its own scripts do).
sed 's|<body>|<body><img src="nothere.png" onerror="document.title=\x27PWNED\x27">|' "$out/run/report.html" >"$out/run/injected.html"
browse "file://$out/run/injected.html" "$out/injected_dom.html" "$out/injected.log"
check "an injected inline handler is blocked by the page's CSP" bash -c "! grep -q '<title>PWNED' '$out/injected_dom.html' && grep -q '<title>' '$out/injected_dom.html'"
# A student's sketch (PIL): the serial monitor and the LCD beside the video, its printed angles against the truth.
"$bin" run "$src/scenarios/wedge_45.yaml" --sketch "$src/sketches/students/lcd_roulis_tangage" --duration 3 \
  --set outputs.video.fps=10 --set outputs.video.width=160 --set outputs.video.height=120 \
  --set 'outputs.serial={angles: {roll: roulis, pitch: tangage, convention: choice1}}' --out "$out/sketch" --force \
  >/dev/null 2>"$out/sketch.err"
check "the sketch run exits 0" test $? -eq 0
browse "file://$out/sketch/report.html#selftest" "$out/sketch_dom.html" "$out/sketch_chromium.log"
verdict="$(sed -n '/<pre id="selftest">/,/<\/pre>/p' "$out/sketch_dom.html" | sed 's/<[^>]*>//g')"
printf '%s\n' "$verdict" | sed 's/^/    /'
check "the sketch page's self-test passed" grep -q '^SELFTEST PASS' <<<"$verdict"
check "the serial monitor follows the time" grep -q '^ok   the serial monitor at ' <<<"$verdict"
check "its printed angles are plotted" grep -q 'your sketch: pitch (tangage, choice1)' "$out/sketch/report.html"
check "the LCD pane is there" grep -q '<pre id="lcd">' "$out/sketch/report.html"
timeout 90 "$chrome" --headless --no-sandbox --disable-gpu --no-first-run --mute-audio --hide-scrollbars \
  --user-data-dir="$out/profile" --window-size=1400,1400 --virtual-time-budget=10000 \
  --screenshot="$out/sketch.png" "file://$out/sketch/report.html" >/dev/null 2>&1
check "screenshot kept: $out/sketch.png" bash -c "[ \$(stat -c %s '$out/sketch.png' 2>/dev/null || echo 0) -gt 20000 ]"
rm -rf "$out/profile"
exit $fail
