#!/bin/sh
# tests/golden/run.sh [--update] BINARY — golden tests of batch mode.
#
# Runs every case of tests/golden/cases and compares the exit status and
# stderr (messages, byte for byte) with NAME.err and stdout with NAME.out:
# words, punctuation and layout byte for byte, numbers to the tolerances of
# tests/golden/tolerances (golden-cmp, built next to BINARY by the Makefile;
# GOLDEN_CMP overrides). Then shows the comparison can fail, checks figure
# export (SVG well-formed under xmllint, PNG through gnuplot and the "not
# installed" error), JSON syntax, the man page, and that output files are
# written atomically. A tool that is missing is a failure, not a skip.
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
gcmp=${GOLDEN_CMP:-$(dirname "$bin")/golden-cmp}
tolerances="$here/tolerances"
if [ $update = 0 ] && [ ! -x "$gcmp" ]; then
    echo "golden: FAIL no comparison tool $gcmp (make $(dirname "$bin")/golden-cmp)"
    echo "golden: 0 passed, 1 failed"
    exit 1
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/trackturn-golden.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
# A pinned, clean environment: no user presets, C.UTF-8, no gnuplot override.
export LC_ALL=C.UTF-8 HOME="$tmp/home" XDG_DATA_HOME="$tmp/data" XDG_STATE_HOME="$tmp/state"
unset TRACKTURN_GNUPLOT LANG LC_NUMERIC
mkdir -p "$HOME"

passed=0; failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "golden: FAIL $1"; }
# have TOOL WHAT: a check whose tool is missing fails (make test installs it)
have() { command -v "$1" > /dev/null 2>&1 || { fail "$1 is not installed: $2 not checked"; return 1; }; }
mkdir -p "$tmp/outs"

while IFS='|' read -r name want args; do
    case $name in ''|'#'*) continue ;; esac
    work="$tmp/case"; rm -rf "$work"; mkdir -p "$work"
    : > "$work/file"
    args=$(printf '%s' "$args" | sed "s|@TMP@|$work|g")
    # shellcheck disable=SC2086  # the arguments are meant to be split
    "$bin" $args > "$tmp/out" 2> "$tmp/err" < /dev/null
    rc=$?
    sed -i "s|$work|@TMP@|g" "$tmp/out" "$tmp/err"
    cp "$tmp/out" "$tmp/outs/$name.out"
    if [ $update = 1 ]; then
        cp "$tmp/out" "$here/$name.out"; cp "$tmp/err" "$here/$name.err"
        [ "$rc" = "$want" ] || echo "golden: note: $name exits $rc, cases says $want"
        continue
    fi
    if [ "$rc" != "$want" ]; then fail "$name: exit status $rc, expected $want"; sed 's/^/    /' "$tmp/err" | head -5; continue; fi
    if ! "$gcmp" -t "$tolerances" "$here/$name.out" "$tmp/out" > "$tmp/cmp"; then
        fail "$name: stdout differs"; sed 's/^/    /' "$tmp/cmp"; continue
    fi
    if ! cmp -s "$tmp/err" "$here/$name.err"; then fail "$name: stderr differs"; diff -u "$here/$name.err" "$tmp/err" | head -20; continue; fi
    pass
done < "$here/cases"
[ $update = 1 ] && { echo "golden: updated the .out/.err files in $here"; exit 0; }

# The comparison itself: round-off and the near-zero floor pass; a number
# moved beyond its tolerance, a changed word, a changed count, a changed
# spacing and a missing line fail. Each variant is made from a golden file
# by an edit that reads its numbers from the file, so that regenerated
# goldens keep the checks meaningful (an edit that does not apply fails).
variant() {     # variant EXPECT(0|1) WHAT GOLDEN COMMAND...  (COMMAND: stdin -> stdout)
    want=$1 what=$2 golden=$here/$3; shift 3
    "$@" < "$golden" > "$tmp/variant"
    if cmp -s "$tmp/variant" "$golden"; then fail "comparison check '$what': the edit did not apply"; return; fi
    "$gcmp" -t "$tolerances" "$golden" "$tmp/variant" > "$tmp/cmp"
    st=$?
    if [ "$st" = "$want" ]; then pass
    else fail "comparison check '$what': golden-cmp exit status $st, expected $want"; sed 's/^/    /' "$tmp/cmp"; fi
}
# csv COLUMN 'EXPRESSION of v': the first data row's COLUMN (by its header) set to it
csv() { awk -F, -v OFS=, -v col="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i }
    NR == 2 && c { v = $c; $c = '"$2"' } { print }'; }
# json KEY FACTOR: the first "KEY": number scaled by FACTOR
json() { awk -v key="\"$1\": " -v f="$2" '!done && (p = index($0, key)) {
    rest = substr($0, p + length(key)); match(rest, /^-?[0-9.]+(e[-+]?[0-9]+)?/)
    $0 = substr($0, 1, p - 1) key sprintf("%.17g", substr(rest, 1, RLENGTH) * f) substr(rest, RLENGTH + 1)
    done = 1 } { print }'; }
# table LABEL HOW: the outer-track value of the results row LABEL with its
# last digit moved by one (HOW=last) or its first digit by one (HOW=first),
# printed in the same width
table() { awk -v label="$1" -v how="$2" '$1 == label && !done { t = $(NF - 1)
    if (how == "last") { k = length(t) } else { k = match(t, /[1-9]/) }
    d = substr(t, k, 1) + 0; d = (d == 9) ? 8 : d + 1
    u = substr(t, 1, k - 1) d substr(t, k + 1); p = index($0, " " t " ")
    $0 = substr($0, 1, p) u substr($0, p + 1 + length(t)); done = 1 } { print }'; }
variant 0 "CSV round-off, 1e-15 relative" csv-slip-sweep.out csv MT_outer 'sprintf("%.17g", v * (1 + 1e-15))'
variant 0 "CSV near-zero force"           csv-slip-sweep.out csv Fx_inner '"-5.6843418860808015e-14"'
variant 0 "table rounding boundary"       default-table.out  table M_T last
variant 1 "CSV moment +1e-7 relative"     csv-slip-sweep.out csv MT_outer 'sprintf("%.17g", v * (1 + 1e-7))'
variant 1 "CSV status word"               csv-slip-sweep.out csv status '"no"'
variant 1 "JSON moment +1e-8 relative"    json-set.out       json MT 1.00000001
variant 1 "JSON key"                      json-set.out       sed 's/"Md":/"Mb":/'
variant 1 "table moment"                  default-table.out  table M_T first
variant 1 "table count"                   default-table.out  awk '{ if (!done && match($0, /\([0-9]+ parameters/)) {
    n = substr($0, RSTART + 1, RLENGTH - 12) + 1; $0 = substr($0, 1, RSTART) n substr($0, RSTART + RLENGTH - 11); done = 1 } print }'
variant 1 "table word"                    default-table.out  sed 's/janosi-hanamoto/janosi-hanamota/'
variant 1 "table spacing"                 default-table.out  sed 's/^Results: paper/Results:  paper/'
variant 1 "table line dropped"            default-table.out  sed '/^Accuracy/d'

# -o FILE writes the same bytes as stdout.
"$bin" --batch --format csv --sweep turn.slip_outer=0.05:0.9:0.05 > "$tmp/stdout.csv" 2> /dev/null
"$bin" --batch --format csv --sweep turn.slip_outer=0.05:0.9:0.05 -o "$tmp/sweep.csv" > "$tmp/o.out" 2>&1
if [ $? = 0 ] && [ ! -s "$tmp/o.out" ] && cmp -s "$tmp/sweep.csv" "$tmp/stdout.csv"; then pass; else fail "-o FILE differs from stdout"; fi

# A run that fails leaves an existing file alone and no temporary behind.
echo old > "$tmp/keep.csv"
"$bin" --batch --format csv --set soil.cohesion=-1kPa -o "$tmp/keep.csv" 2> /dev/null
if [ $? = 65 ] && [ "$(cat "$tmp/keep.csv")" = old ] && [ -z "$(ls "$tmp" | grep 'keep.csv.tmp')" ]; then pass; else fail "failed run touched -o FILE"; fi

# A word after --sensitivity that is neither a result nor a preset: the
# preset's message (its folders vary, so not a golden case), then what the
# results are.
"$bin" --batch --sensitivity torque > /dev/null 2> "$tmp/err"
if [ $? = 66 ] && grep -q "^trackturn: preset 'torque' not found (looked in " "$tmp/err" &&
   grep -q "^trackturn: --sensitivity torque: read as the preset, since it is no result either (--sensitivity ranks turning_radius, yaw_rate," "$tmp/err"
then pass; else fail "--sensitivity torque: neither a result nor a preset"; cat "$tmp/err"; fi

# Figures: well-formed SVG with axes, legend and the operating point.
if have xmllint "SVG figures"; then
for kind in slip sinkage torque; do
    svg="$tmp/$kind.svg"
    if ! "$bin" --batch --plot $kind -o "$svg" 2> "$tmp/err"; then fail "--plot $kind: exit status"; cat "$tmp/err"; continue; fi
    if ! xmllint --noout "$svg" 2> "$tmp/err"; then fail "--plot $kind: SVG not well-formed"; head -5 "$tmp/err"; continue; fi
    if grep -q '<path' "$svg" && grep -q 'operating point' "$svg" && grep -q 'kN·m' "$svg"; then pass
    else fail "--plot $kind: SVG lacks curves, legend or units"; fi
done
# The preset's figure, in a general turn, too.
if "$bin" --batch tests/golden/teaching.ini --plot slip -o "$tmp/t.svg" 2> "$tmp/err" && xmllint --noout "$tmp/t.svg"; then pass; else fail "--plot slip of a preset"; cat "$tmp/err"; fi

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
fi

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

# The preset name "default" is the built-in scenario, as with no preset,
# even when a preset file of that name exists (said on stderr).
mkdir -p "$XDG_DATA_HOME/trackturn/presets"
printf '[soil]\ncohesion = 9kPa\n' > "$XDG_DATA_HOME/trackturn/presets/default.ini"
"$bin" --batch > "$tmp/d1" 2> "$tmp/d1.err"
"$bin" --batch default > "$tmp/d2" 2> "$tmp/d2.err"
if [ $? = 0 ] && cmp -s "$tmp/d1" "$tmp/d2" && [ ! -s "$tmp/d1.err" ] &&
   [ "$(cat "$tmp/d2.err")" = "trackturn: note: 'default' is the built-in scenario; the preset file $XDG_DATA_HOME/trackturn/presets/default.ini is loaded by its path" ]; then pass
else fail "--batch default is not the built-in scenario"; cat "$tmp/d2.err"; fi
rm -f "$XDG_DATA_HOME/trackturn/presets/default.ini"

# PNG: through gnuplot when installed; a clear error when not.
TRACKTURN_GNUPLOT=/nonexistent/gnuplot "$bin" --batch --plot slip -o "$tmp/x.png" 2> "$tmp/err"
if [ $? = 69 ] && grep -q 'needs gnuplot' "$tmp/err" && [ ! -e "$tmp/x.png" ]; then pass; else fail "PNG without gnuplot"; cat "$tmp/err"; fi
if have gnuplot "PNG export"; then
    if "$bin" --batch --plot torque -o "$tmp/fig.png" 2> "$tmp/err" && [ "$(head -c 4 "$tmp/fig.png" | tail -c 3)" = PNG ]; then pass
    else fail "PNG through gnuplot"; cat "$tmp/err"; fi
    if "$bin" --batch --plot top -o "$tmp/top.png" 2> "$tmp/err" && [ "$(head -c 4 "$tmp/top.png" | tail -c 3)" = PNG ]; then pass
    else fail "top view PNG through gnuplot"; cat "$tmp/err"; fi
    if "$bin" --batch --field-check tests/data/field-example.csv --plot field -o "$tmp/field.png" 2> "$tmp/err" &&
       [ "$(head -c 4 "$tmp/field.png" | tail -c 3)" = PNG ]; then pass
    else fail "field PNG through gnuplot"; cat "$tmp/err"; fi
fi

# JSON outputs of this run parse (python3's json module is a strict parser).
if have python3 "JSON syntax"; then
    for j in "$tmp"/outs/*json*.out; do
        [ -s "$j" ] || continue
        if python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$j" 2> "$tmp/err"; then pass
        else fail "$(basename "$j"): not valid JSON"; head -3 "$tmp/err"; fi
    done
fi

# The man page is clean under mandoc -Tlint.
if have mandoc "the man page"; then
    if mandoc -Tlint docs/trackturn.1 > "$tmp/err" 2>&1; then pass; else fail "mandoc -Tlint docs/trackturn.1"; cat "$tmp/err"; fi
fi

echo "golden: $passed passed, $failed failed"
[ $failed = 0 ]
