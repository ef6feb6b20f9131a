#!/bin/sh
# summarise.sh LOG RC — add up the "SUITE: N passed, N failed[, N skipped]"
# lines of a `make test` log and print the grand total as the last line.
log=$1; rc=${2:-1}
passed=0; failed=0; skipped=0
for line in $(sed -n 's/^[a-z-]*: \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed\(, \([0-9][0-9]*\) skipped\)\{0,1\}$/\1:\2:\4/p' "$log"); do
    p=${line%%:*}; rest=${line#*:}; f=${rest%%:*}; s=${rest#*:}
    passed=$((passed + p)); failed=$((failed + f)); skipped=$((skipped + ${s:-0}))
done
if [ "$rc" -ne 0 ] && [ "$failed" -eq 0 ]; then failed=1; echo "a test step failed to build or run (see above)"; fi
echo "total: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ] && [ "$rc" -eq 0 ]
