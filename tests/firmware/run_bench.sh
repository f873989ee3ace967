#!/usr/bin/env bash
# Runs the AVR cycle bench under simavr and cross-checks it against the host. Usage: run_bench.sh SIMAVR ELF CROSSCHECK
set -euo pipefail
out="$(mktemp)"; trap 'rm -f "$out"' EXIT
timeout 120 "$1" -m atmega328p -f 16000000 "$2" >"$out" 2>&1
"$3" "$out"
