#!/bin/sh
# ui-bench.sh TRACKTURN-BINARY [KEYS] — keystroke-to-redraw timing of the
# interactive UI at 80x24 and 200x60 (make bench). Builds the small
# driver tests/bench/ui-bench.c (on the screen-test pty + libvterm harness)
# next to the binary and runs it; see that file for what is measured.
set -e
bin=${1:?usage: ui-bench.sh TRACKTURN-BINARY [KEYS]}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(dirname "$bin")/ui-bench
cc=${CC:-cc}
if [ ! -x "$out" ] || [ "$here/tests/bench/ui-bench.c" -nt "$out" ] || \
   [ "$here/tests/screen/harness.c" -nt "$out" ] || [ "$here/tests/screen/fieldnav.c" -nt "$out" ] || [ "$(dirname "$bin")/libtrackturn.a" -nt "$out" ]; then
  $cc -std=c17 -O2 -D_POSIX_C_SOURCE=200809L -D_XOPEN_SOURCE=700 -D_DEFAULT_SOURCE \
    -Wall -Wextra -Werror -I"$here/core" -I"$here/tests/screen" $(pkg-config --cflags vterm) \
    "$here/tests/bench/ui-bench.c" "$here/tests/screen/harness.c" "$here/tests/screen/fieldnav.c" "$(dirname "$bin")/libtrackturn.a" \
    -o "$out" $(pkg-config --libs vterm gsl inih) -lutil -lm
fi
exec "$out" "$bin" ${2:-50}
