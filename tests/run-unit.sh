#!/bin/sh
# run-unit.sh LABEL BINARY... — run cmocka test binaries, print one
# "LABEL: N passed, N failed" line (counts of cmocka test cases).
label=$1; shift
passed=0; failed=0; rc=0
for t in "$@"; do
    out=$("$t" 2>&1); st=$?
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    passed=$((passed + ${p:-0}))
    if [ "$st" -ne 0 ] && [ -z "$f" ]; then f=1; echo "$t: exited with status $st"; fi
    failed=$((failed + ${f:-0}))
    [ "$st" -ne 0 ] && rc=1
done
echo "$label: $passed passed, $failed failed"
exit $rc
