#!/bin/sh
# docs/update-guide.sh [BINARY] — re-run every example of docs/user-guide.md
# and paste its real output, so the numbers in the guide are the program's.
#
# An example is a ```console block whose first line is "$ trackturn ...";
# lines ending in "\" continue the command. Everything after the command
# up to the closing ``` is replaced by what the command prints (stdout and
# stderr), run in a scratch folder with BINARY (default build/trackturn)
# first on PATH, in the C.UTF-8 locale and without user presets.
set -eu
bin=${1:-build/trackturn}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
case $bin in /*) ;; *) bin=$root/$bin ;; esac
[ -x "$bin" ] || { echo "update-guide: $bin is not executable (run make first)" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trackturn-guide.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/bin" "$tmp/home" "$tmp/work"
# Examples run in a scratch folder (their -o files land there), with the
# source tree's docs/ and presets/ visible as in a checkout.
ln -s "$root/docs" "$tmp/work/docs"
ln -s "$root/presets" "$tmp/work/presets"
ln -s "$bin" "$tmp/bin/trackturn"
export PATH="$tmp/bin:$PATH" LC_ALL=C.UTF-8 HOME="$tmp/home" XDG_DATA_HOME="$tmp/home/data"
guide=docs/user-guide.md
awk -v tmp="$tmp" '
function run(cmd,   line, c) {
    c = "cd \"" tmp "/work\" && " cmd " 2>&1"
    while ((c | getline line) > 0) print line
    close(c)
}
/^```console$/ { print; state = "start"; next }
state == "start" && /^\$ trackturn/ { state = "cmd"; cmd = "" }
state == "cmd" {
    print
    line = $0
    if (cmd == "") sub(/^\$ /, "", line)
    cont = sub(/\\$/, "", line)
    cmd = cmd line
    if (!cont) { run(cmd); state = "skip" }
    next
}
state == "start" { state = ""; print; next }
state == "skip" && /^```$/ { print; state = ""; next }
state == "skip" { next }
{ print }
' "$guide" > "$tmp/guide.md"
cp "$tmp/guide.md" "$guide"
echo "update-guide: refreshed the examples in $guide"
