#!/bin/sh
# tests/golden/run.sh [--update] BINARY — golden tests of batch mode.
#
# Runs every case of tests/golden/cases and compares stdout, stderr and the
# exit status with the checked-in NAME.out and NAME.err; then checks figure
# export (SVG well-formed under xmllint, PNG through gnuplot or the
# "not installed" error) and that output files are written atomically.
# With --update it rewrites the .out/.err files instead of comparing
# (review the diff before committing!). Prints "golden: N passed, N failed".
set -u
update=0
if [ "${1:-}" = "--update" ]; then update=1; shift; fi
bin=${1:?usage: tests/golden/run.sh [--update] BINARY}
case $bin in /*) ;; *) bin=$(pwd)/$bin ;; esac
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root" || exit 1

tmp=$(mktemp -d "${TMPDIR:-/tmp}/trackturn-golden.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
# A pinned, clean environment: no user presets, C.UTF-8, no gnuplot override.
export LC_ALL=C.UTF-8 HOME="$tmp/home" XDG_DATA_HOME="$tmp/data" XDG_STATE_HOME="$tmp/state"
unset TRACKTURN_GNUPLOT LANG LC_NUMERIC
mkdir -p "$HOME"

passed=0; failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "golden: FAIL $1"; }

while IFS='|' read -r name want args; do
    case $name in ''|'#'*) continue ;; esac
    work="$tmp/case"; rm -rf "$work"; mkdir -p "$work"
    : > "$work/file"
    args=$(printf '%s' "$args" | sed "s|@TMP@|$work|g")
    # shellcheck disable=SC2086  # the arguments are meant to be split
    "$bin" $args > "$tmp/out" 2> "$tmp/err" < /dev/null
    rc=$?
    sed -i "s|$work|@TMP@|g" "$tmp/out" "$tmp/err"
    if [ $update = 1 ]; then
        cp "$tmp/out" "$here/$name.out"; cp "$tmp/err" "$here/$name.err"
        [ "$rc" = "$want" ] || echo "golden: note: $name exits $rc, cases says $want"
        continue
    fi
    if [ "$rc" != "$want" ]; then fail "$name: exit status $rc, expected $want"; sed 's/^/    /' "$tmp/err" | head -5; continue; fi
    if ! cmp -s "$tmp/out" "$here/$name.out"; then fail "$name: stdout differs"; diff -u "$here/$name.out" "$tmp/out" | head -20; continue; fi
    if ! cmp -s "$tmp/err" "$here/$name.err"; then fail "$name: stderr differs"; diff -u "$here/$name.err" "$tmp/err" | head -20; continue; fi
    pass
done < "$here/cases"
[ $update = 1 ] && { echo "golden: updated the .out/.err files in $here"; exit 0; }

# -o FILE writes the same bytes as stdout.
"$bin" --batch --format csv --sweep turn.slip_outer=0.05:0.9:0.05 -o "$tmp/sweep.csv" > "$tmp/o.out" 2>&1
if [ $? = 0 ] && [ ! -s "$tmp/o.out" ] && cmp -s "$tmp/sweep.csv" "$here/csv-slip-sweep.out"; then pass; else fail "-o FILE differs from stdout"; fi

# A run that fails leaves an existing file alone and no temporary behind.
echo old > "$tmp/keep.csv"
"$bin" --batch --format csv --set soil.cohesion=-1kPa -o "$tmp/keep.csv" 2> /dev/null
if [ $? = 65 ] && [ "$(cat "$tmp/keep.csv")" = old ] && [ -z "$(ls "$tmp" | grep 'keep.csv.tmp')" ]; then pass; else fail "failed run touched -o FILE"; fi

# Figures: well-formed SVG with axes, legend and the operating point.
for kind in slip sinkage torque; do
    svg="$tmp/$kind.svg"
    if ! "$bin" --batch --plot $kind -o "$svg" 2> "$tmp/err"; then fail "--plot $kind: exit status"; cat "$tmp/err"; continue; fi
    if ! xmllint --noout "$svg" 2> "$tmp/err"; then fail "--plot $kind: SVG not well-formed"; head -5 "$tmp/err"; continue; fi
    if grep -q '<path' "$svg" && grep -q 'operating point' "$svg" && grep -q 'kN·m' "$svg"; then pass
    else fail "--plot $kind: SVG lacks curves, legend or units"; fi
done
# The preset's figure, in a general turn, too.
if "$bin" --batch tests/golden/teaching.ini --plot slip -o "$tmp/t.svg" && xmllint --noout "$tmp/t.svg"; then pass; else fail "--plot slip of a preset"; fi

# Predicted kinematics (E4): the figure marks the predicted point and says
# the curves are the paper's model at imposed slip.
if "$bin" --batch --set model.kinematics=predicted --plot slip -o "$tmp/p.svg" 2> "$tmp/err" &&
   xmllint --noout "$tmp/p.svg" && grep -q 'predicted (E4)' "$tmp/p.svg" &&
   grep -q "paper&apos;s model at imposed slip" "$tmp/p.svg"; then pass
else fail "--plot slip in predicted mode"; cat "$tmp/err"; fi

# The field-check figure (E6): well-formed, one mark per run and track
# (filled squares for T_o, hollow ones for T_i; the legend adds one of
# each), every point named by its run, the 1:1 line.
runs=$(grep -v '^#' tests/data/field-example.csv | grep -c .); runs=$((runs - 1))
if "$bin" --batch --field-check tests/data/field-example.csv --plot field -o "$tmp/f.svg" 2> "$tmp/err" &&
   xmllint --noout "$tmp/f.svg" 2>> "$tmp/err"; then
    outer=$(grep -c '<rect x="[^"]*" y="[^"]*" width="[^"]*" height="[^"]*" fill="#1f5fa8"/>' "$tmp/f.svg")
    inner=$(grep -c '<rect x="[^"]*" y="[^"]*" width="[^"]*" height="[^"]*" fill="#fff" stroke="#c8312c"' "$tmp/f.svg")
    named=$(grep -c '<text [^>]*font-size="11"[^>]*>R[0-9]*</text>' "$tmp/f.svg")
    if [ "$outer" = $((runs + 1)) ] && [ "$inner" = $((runs + 1)) ] && [ "$named" = $((2 * runs)) ] &&
       grep -q '>1:1<' "$tmp/f.svg"; then pass
    else fail "--plot field: $outer outer and $inner inner marks, $named run names for $runs runs"; fi
else fail "--plot field: exit status or SVG"; cat "$tmp/err"; fi

# The user's sinkages and slip range (the words of :plot): one curve per
# depth and track, the x axis over the range, the operating point named.
if "$bin" --batch --plot 'slip Z0=5cm,10cm,15cm sigma=0.1:0.8' -o "$tmp/u.svg" 2> "$tmp/err" &&
   xmllint --noout "$tmp/u.svg" && [ "$(grep -c '<path fill="none"' "$tmp/u.svg")" = 6 ] &&
   grep -q '>0.1</text>' "$tmp/u.svg" && grep -q '>0.8</text>' "$tmp/u.svg" && ! grep -q '>0.9</text>' "$tmp/u.svg" &&
   grep -q 'Z0 = 15 cm' "$tmp/u.svg" && grep -q 'operating point, Z0 = 8 cm' "$tmp/u.svg"; then pass
else fail "--plot 'slip Z0=... sigma=...'"; cat "$tmp/err"; fi
"$bin" --batch --plot 'slip Z0=5cm,5cm' -o "$tmp/u2.svg" 2> "$tmp/err"
if [ $? = 64 ] && [ "$(head -1 "$tmp/err")" = "trackturn: --plot Z0=5cm,5cm: the sinkage '5cm' is given twice" ] &&
   [ ! -e "$tmp/u2.svg" ]; then pass; else fail "--plot with a sinkage twice"; cat "$tmp/err"; fi
"$bin" --batch --plot 'torque Z0=4cm' -o "$tmp/u3.svg" 2> "$tmp/err"
if [ $? = 0 ] && grep -q "note: Z0=LIST does not act on the torque plot" "$tmp/err"; then pass
else fail "--plot torque Z0: the note that it does not act"; cat "$tmp/err"; fi

# The top view: well-formed SVG with both patches, C, O, the heading and a
# colour scale in kPa; the same through PNG below.
if "$bin" --batch --plot top -o "$tmp/top.svg" 2> "$tmp/err" && xmllint --noout "$tmp/top.svg" 2>> "$tmp/err" &&
   grep -q 'C (vehicle centre)' "$tmp/top.svg" && grep -q 'O (turning centre)' "$tmp/top.svg" &&
   grep -q '>heading<' "$tmp/top.svg" && grep -q 'class="colour-scale"' "$tmp/top.svg" &&
   grep -q '(kPa)' "$tmp/top.svg" && grep -q 'τ<tspan dy="0.3em" font-size="75%">max</tspan><tspan dy="-0.3em">&#160;= 9.84 kPa' "$tmp/top.svg" &&
   [ "$(grep -c '<g class="patch"' "$tmp/top.svg")" = 2 ]; then pass
else fail "--plot top -o top.svg"; cat "$tmp/err"; fi
# Results and curves as JSON: the batch results, then the plot; the
# coinciding torque curves say so.
if "$bin" --batch --plot torque -o "$tmp/t.json" 2> "$tmp/err" && grep -q '^{"results": {' "$tmp/t.json" &&
   grep -q '"coincides_with": "T_o outer"' "$tmp/t.json" && tail -1 "$tmp/t.json" | grep -q '^}$'; then pass
else fail "--plot torque -o t.json"; cat "$tmp/err"; fi

# PNG: through gnuplot when installed; a clear error when not.
TRACKTURN_GNUPLOT=/nonexistent/gnuplot "$bin" --batch --plot slip -o "$tmp/x.png" 2> "$tmp/err"
if [ $? = 69 ] && grep -q 'needs gnuplot' "$tmp/err" && [ ! -e "$tmp/x.png" ]; then pass; else fail "PNG without gnuplot"; cat "$tmp/err"; fi
if command -v gnuplot > /dev/null 2>&1; then
    if "$bin" --batch --plot torque -o "$tmp/fig.png" 2> "$tmp/err" && [ "$(head -c 4 "$tmp/fig.png" | tail -c 3)" = PNG ]; then pass
    else fail "PNG through gnuplot"; cat "$tmp/err"; fi
    if "$bin" --batch --plot top -o "$tmp/top.png" 2> "$tmp/err" && [ "$(head -c 4 "$tmp/top.png" | tail -c 3)" = PNG ]; then pass
    else fail "top view PNG through gnuplot"; cat "$tmp/err"; fi
    if "$bin" --batch --field-check tests/data/field-example.csv --plot field -o "$tmp/field.png" 2> "$tmp/err" &&
       [ "$(head -c 4 "$tmp/field.png" | tail -c 3)" = PNG ]; then pass
    else fail "field PNG through gnuplot"; cat "$tmp/err"; fi
else
    echo "golden: gnuplot not installed, PNG export not exercised"
fi

# JSON outputs parse (python3's json module is a strict parser).
if command -v python3 > /dev/null 2>&1; then
    for j in "$here"/*json*.out; do
        [ -s "$j" ] || continue
        if python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$j" 2> "$tmp/err"; then pass
        else fail "$(basename "$j"): not valid JSON"; head -3 "$tmp/err"; fi
    done
fi

# The man page is clean under mandoc -Tlint.
if command -v mandoc > /dev/null 2>&1; then
    if mandoc -Tlint docs/trackturn.1 > "$tmp/err" 2>&1; then pass; else fail "mandoc -Tlint docs/trackturn.1"; cat "$tmp/err"; fi
fi

echo "golden: $passed passed, $failed failed"
[ $failed = 0 ]
