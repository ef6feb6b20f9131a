#!/bin/sh
# tests/install/run.sh BUILD_DIR — make install and make uninstall with
# DESTDIR into a temporary folder: install writes the program, the man page,
# the bash completion and the presets, and the installed program finds its
# presets; uninstall then leaves exactly what was there before (nothing at
# all in an empty DESTDIR; folders and files that were there stay, even an
# empty folder). Prints "install: N passed, N failed".
set -u
b=${1:?usage: tests/install/run.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../.." || exit 1
make=${MAKE:-make}
passed=0; failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "install: FAIL $1"; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trackturn-install.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
listing() { (cd "$1" && find . | LC_ALL=C sort); }
run_make() { $make --no-print-directory B="$b" "$@" > "$tmp/make.log" 2>&1 || { cat "$tmp/make.log"; return 1; }; }

# An empty DESTDIR: everything lands under usr/local, and all of it goes again.
d=$tmp/empty; mkdir "$d"
if run_make install DESTDIR="$d"; then pass; else fail "make install DESTDIR=$d"; fi
for f in bin/trackturn share/man/man1/trackturn.1 share/bash-completion/completions/trackturn \
         share/trackturn/presets/paddy-38-pivot.ini; do
    [ -f "$d/usr/local/$f" ] || fail "not installed: usr/local/$f"
done
n=$(ls presets/*.ini | wc -l); m=$(ls "$d"/usr/local/share/trackturn/presets/*.ini 2> /dev/null | wc -l)
if [ "$n" = "$m" ]; then pass; else fail "$m presets installed of $n"; fi
if [ -x "$d/usr/local/bin/trackturn" ] && [ "$(stat -c %a "$d/usr/local/bin/trackturn")" = 755 ] &&
   [ "$(stat -c %a "$d/usr/local/share/man/man1/trackturn.1")" = 644 ]; then pass
else fail "modes of the installed files"; fi
# the staged program finds the presets beside it (PREFIX/share/trackturn)
if HOME=$tmp XDG_DATA_HOME=$tmp/none "$d/usr/local/bin/trackturn" --batch paddy-38-pivot > "$tmp/out" 2>&1 &&
   grep -q 'paddy-38-pivot' "$tmp/out"; then pass
else fail "the installed program does not find its preset"; head -3 "$tmp/out"; fi
if run_make uninstall DESTDIR="$d"; then pass; else fail "make uninstall DESTDIR=$d"; fi
left=$(cd "$d" && find . -mindepth 1)
if [ -z "$left" ]; then pass; else fail "left after uninstall: $(echo $left)"; fi

# A DESTDIR with folders and a file of its own, one folder empty: they stay.
d=$tmp/used; mkdir -p "$d/usr/local/bin" "$d/usr/local/share/man/man1"
echo other > "$d/usr/local/bin/other-tool"
before=$(listing "$d")
run_make install DESTDIR="$d" || fail "make install DESTDIR=$d"
[ -f "$d/usr/local/bin/trackturn" ] || fail "not installed beside other-tool"
run_make uninstall DESTDIR="$d" || fail "make uninstall DESTDIR=$d"
after=$(listing "$d")
if [ "$before" = "$after" ]; then pass
else fail "uninstall did not restore the folder: $(echo "$before" > "$tmp/b"; echo "$after" | diff "$tmp/b" - | grep '^[<>]' | tr '\n' ' ')"; fi

# Uninstalling twice is harmless and removes nothing else.
if run_make uninstall DESTDIR="$d" && [ "$(listing "$d")" = "$before" ]; then pass
else fail "a second uninstall"; fi

echo "install: $passed passed, $failed failed"
[ $failed = 0 ]
