#!/usr/bin/env bash
# Smoke test of scripts/plot_results.py: runs vbi_simulate on the two paper scenarios, makes the
# verification, passage and spectrum figures from the CSVs, checks that every PNG was written
# and is non-empty, and that bad input (an unknown column, a malformed CSV) exits with status 2.
#
# Usage, from the repository root:
#   bash test/scripts/plot_results_test.sh [BUILD_DIR] [BAG]
# BUILD_DIR defaults to .build; with a BAG recorded by paper_sprung_mass.launch record:=true the
# bag subcommand is tested too. Uses Debian's /usr/bin/python3 (numpy, scipy, matplotlib).
set -euo pipefail

BUILD="${1:-.build}"
BAG="${2:-}"
PY=/usr/bin/python3
SCRIPT=scripts/plot_results.py
SIM="$BUILD/devel/lib/vbi_monitor/vbi_simulate"
SPRUNG=config/scenarios/paper_sprung_mass.yaml
BAR=config/scenarios/paper_rigid_bar.yaml

fail() { echo "FAIL: $*" >&2; exit 1; }

[ -f "$SCRIPT" ] || fail "run from the repository root ($SCRIPT not found)"
[ -x "$SIM" ] || fail "$SIM not found: build first (bash scripts/build.sh) or give the build dir"
[ -x "$PY" ] || fail "$PY not found"

TMP="$(mktemp -d "${TMPDIR:-/tmp}/plot_results_test.XXXXXX")"
trap 'rm -rf "$TMP"' EXIT
export MPLCONFIGDIR="$TMP/mpl"   # keep matplotlib's cache out of $HOME

checks=0
# Runs the script, checks exit 0, that each expected PNG exists, is non-empty, is a PNG and was
# printed on stdout.  check_png "PNG1 [PNG2 ...]" ARGS...
check_png() {
  local pngs="$1"; shift
  local out
  out="$("$PY" "$SCRIPT" "$@")" || fail "plot_results.py $* exited with $?"
  for p in $pngs; do
    [ -s "$p" ] || fail "$p missing or empty after: plot_results.py $*"
    [ "$(head -c 4 "$p" | tail -c 3)" = "PNG" ] || fail "$p is not a PNG"
    grep -qxF "$p" <<<"$out" || fail "plot_results.py $* did not print $p (printed: $out)"
    checks=$((checks + 1))
  done
}

# Runs the script and checks it exits with status 2 and names WHAT in its message.
# check_error WHAT ARGS...
check_error() {
  local what="$1"; shift
  local rc=0
  "$PY" "$SCRIPT" "$@" >"$TMP/err.out" 2>"$TMP/err.txt" || rc=$?
  [ "$rc" -eq 2 ] || fail "plot_results.py $* exited with $rc, expected 2 ($(cat "$TMP/err.txt"))"
  grep -qF -- "$what" "$TMP/err.txt" ||
    fail "message of plot_results.py $* does not name '$what': $(cat "$TMP/err.txt")"
  checks=$((checks + 1))
}

echo "plot_results_test: simulating into $TMP"
# The passages as the paper's Figures 3 and 5 (duration auto: until the last wheel has left) ...
"$SIM" "$SPRUNG" --quiet --output "$TMP/sprung.csv" >/dev/null
"$SIM" "$BAR" --quiet --output "$TMP/bar.csv" >/dev/null
# ... and with free decay after the train has left (0.90 s and 1.71 s).
"$SIM" "$SPRUNG" --quiet --duration 6 --output "$TMP/sprung_decay.csv" >/dev/null
"$SIM" "$BAR" --quiet --duration 8 --output "$TMP/bar_decay.csv" >/dev/null

# Figures 3 and 5: against the first-mode solution.
check_png "$TMP/fig3.png" verification "$TMP/sprung.csv" --scenario "$SPRUNG" --out "$TMP/fig3.png"
check_png "$TMP/fig5.png" verification "$TMP/bar.csv" --scenario "$BAR" --out "$TMP/fig5.png"

# Figures 13-14: passage and free decay, filtered.
check_png "$TMP/passage_sprung.png" passage "$TMP/sprung_decay.csv" --sensor midspan \
  --highpass 0.5 --lowpass 20 --order 4 --t-split 0.9 --out "$TMP/passage_sprung.png"
check_png "$TMP/passage_bar.png" passage "$TMP/bar_decay.csv" --sensor midspan \
  --t-split 1.71 --out "$TMP/passage_bar.png"
check_png "$TMP/passage_bar_scn.png" passage "$TMP/bar_decay.csv" --sensor midspan \
  --scenario "$BAR" --separate --out "$TMP/passage_bar_scn.png"

# Figure 15: spectra, eigenfrequencies given and from vbi_simulate --modes.
check_png "$TMP/spectrum_sprung.png" spectrum "$TMP/sprung_decay.csv" --sensor midspan \
  --start 1.5 --duration 4 --modes 4.7779,19.1114,43.0007 --max-frequency 50 \
  --out "$TMP/spectrum_sprung.png"
check_png "$TMP/spectrum_bar.png" spectrum "$TMP/bar_decay.csv" --sensor midspan \
  --start 2.5 --duration 5 --scenario "$BAR" --simulator "$SIM" --out "$TMP/spectrum_bar.png"

# Bad input: exit status 2 with the file / column named.
check_error "nosuch.velocity" passage "$TMP/sprung_decay.csv" --sensor nosuch --t-split 0.9 \
  --out "$TMP/bad.png"
check_error "nosuch.velocity" spectrum "$TMP/sprung_decay.csv" --sensor nosuch --start 1 \
  --duration 2 --out "$TMP/bad.png"
check_error "nosuch.displacement" verification "$TMP/sprung.csv" --scenario "$SPRUNG" \
  --sensor nosuch --out "$TMP/bad.png"
printf 't,midspan.displacement,midspan.velocity\n0,0,0\n0.001,0,oops\n' >"$TMP/malformed.csv"
check_error "column 'midspan.velocity'" passage "$TMP/malformed.csv" --sensor midspan \
  --t-split 0.0005 --out "$TMP/bad.png"
check_error "$TMP/missing.csv" passage "$TMP/missing.csv" --sensor midspan --t-split 1 \
  --out "$TMP/bad.png"
check_error "wheel" verification "$TMP/sprung.csv" --scenario "$BAR" --out "$TMP/bad.png"
[ ! -e "$TMP/bad.png" ] || fail "a failed run wrote $TMP/bad.png"

if [ -n "$BAG" ]; then
  figs="$TMP/bag/figure13_velocity_passages.png $TMP/bag/figure14_free_decay_passage1.png"
  figs="$figs $TMP/bag/figure15_spectrum_passage1.png"
  check_png "$figs" bag "$BAG" --out-dir "$TMP/bag"
  check_error "/nowhere/sensors/midspan/velocity" bag "$BAG" --namespace /nowhere \
    --out-dir "$TMP/bag"
fi

echo "plot_results_test: OK ($checks checks)"
