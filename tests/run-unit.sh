#!/bin/sh
# run-unit.sh LABEL BINARY... — run cmocka test binaries, print one
# "LABEL: N passed, N failed, N skipped" line (counts of cmocka test cases)
# and name every skipped test, so a skip is never silent.
label=$1; shift
passed=0; failed=0; skipped=0; skipped_names=""; rc=0
for t in "$@"; do
    out=$("$t" 2>&1); st=$?
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    s=$(printf '%s\n' "$out" | sed -n 's/^\[  SKIPPED \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    passed=$((passed + ${p:-0}))
    if [ "$st" -ne 0 ] && [ -z "$f" ]; then f=1; echo "$t: exited with status $st"; fi
    failed=$((failed + ${f:-0}))
    skipped=$((skipped + ${s:-0}))
    # the names: "[  SKIPPED ] NAME" lines that are not the count line
    for n in $(printf '%s\n' "$out" | sed -n 's/^\[  SKIPPED \] \([A-Za-z_][A-Za-z0-9_]*\)$/\1/p' | sort -u); do
        skipped_names="$skipped_names $(basename "$t"):$n"
    done
    [ "$st" -ne 0 ] && rc=1
done
[ "$skipped" -gt 0 ] && echo "$label: skipped:$skipped_names"
echo "$label: $passed passed, $failed failed, $skipped skipped"
exit $rc
