# Sourced by the browser tests: sets `chrome` to the first headless Chromium in PATH, or exits 77 (ctest: skipped)
# saying what is not tested. Usage: . find_chromium.sh "WHAT is not tested in a browser"
chrome=""
for c in chromium-headless-shell chromium chromium-browser; do
  if command -v "$c" >/dev/null 2>&1; then chrome="$(command -v "$c")"; break; fi
done
if [ -z "$chrome" ]; then
  echo "SKIP: no headless Chromium in PATH (apt-get install chromium-headless-shell): $1"
  exit 77
fi
