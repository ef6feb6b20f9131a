#!/bin/sh
# summarise.sh LOG RC — add up the "SUITE: N passed, N failed" lines of a
# `make test` log and print the grand total as the last line.
log=$1; rc=${2:-1}
passed=0; failed=0
for line in $(sed -n 's/^[a-z-]*: \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1:\2/p' "$log"); do
    passed=$((passed + ${line%%:*})); failed=$((failed + ${line#*:}))
done
if [ "$rc" -ne 0 ] && [ "$failed" -eq 0 ]; then failed=1; echo "a test step failed to build or run (see above)"; fi
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$rc" -eq 0 ]
