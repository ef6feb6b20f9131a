#!/bin/sh
# run-valgrind.sh BUILD_DIR — the batch front end and the core's unit tests
# under valgrind (memcheck, leaks), one line "valgrind: N passed, N failed".
b=$1
if ! command -v valgrind >/dev/null 2>&1; then
    echo "FAIL valgrind is not installed (make test installs it)"
    echo "valgrind: 0 passed, 1 failed"
    exit 1
fi
passed=0; failed=0
run() {
    name=$1; shift
    if valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
        "$@" >/dev/null 2>"$b/valgrind-$name.log"; then
        passed=$((passed + 1)); echo "ok   valgrind $name"
    else
        failed=$((failed + 1)); echo "FAIL valgrind $name (see $b/valgrind-$name.log)"
        tail -n 20 "$b/valgrind-$name.log"
    fi
}
run batch-default "$b/trackturn" --batch --format json
run batch-sweep "$b/trackturn" --batch --sweep turn.slip_outer=0.1:0.9:0.2 --format csv
run batch-preset "$b/trackturn" --batch paddy-38-pivot
for t in test_patch test_model test_units test_scenario test_preset test_bekker test_uncertainty test_loads; do
    if [ -x "$b/tests/$t" ]; then run "$t" "$b/tests/$t"
    else failed=$((failed + 1)); echo "FAIL valgrind $t: $b/tests/$t was not built"; fi
done
echo "valgrind: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
