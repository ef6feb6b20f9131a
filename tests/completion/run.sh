#!/bin/bash
# tests/completion/run.sh BINARY — the bash completion of trackturn
# (tui/batch/trackturn.bash-completion) in bash with bash-completion loaded:
# it is registered, completes options, the keys of --set and --sweep and
# the words of a choice, formats, plot kinds and preset names, and its key,
# choice and option lists are the program's own (from its JSON output, its
# messages and --help). Prints "completion: N passed, N failed".
set -u
bin=${1:?usage: tests/completion/run.sh BINARY}
case $bin in /*) ;; *) bin=$(pwd)/$bin ;; esac
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
script=${COMPLETION_SCRIPT:-$root/tui/batch/trackturn.bash-completion}
passed=0; failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "completion: FAIL $1"; }
finish() { echo "completion: $passed passed, $failed failed"; [ $failed = 0 ]; exit; }

if [ ! -r /usr/share/bash-completion/bash_completion ]; then
    fail "bash-completion is not installed (make test installs it)"; finish
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trackturn-completion.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
export HOME="$tmp/home" XDG_DATA_HOME="$tmp/data"
mkdir -p "$HOME" "$XDG_DATA_HOME/trackturn/presets"
echo '[vehicle]' > "$XDG_DATA_HOME/trackturn/presets/my-field.ini"
# the binary under test first on PATH, as "trackturn"
mkdir -p "$tmp/bin"; ln -s "$bin" "$tmp/bin/trackturn"; PATH="$tmp/bin:$PATH"

# shellcheck disable=SC1091
. /usr/share/bash-completion/bash_completion
# shellcheck disable=SC1090
. "$script"
# compopt only works inside a completion that readline started: note its options
compopt() { COMPOPT="$*"; }

# complete_line LINE: GOT = what TAB offers at the end of LINE, one word a
# line, sorted (run in this shell, so that COMPOPT is seen too).
# COMP_WORDS is cut as readline cuts it: at blanks, and each run of the
# word-break characters = and : is a word of its own (checked against bash).
complete_line() {
    local line=$1 word="" c i
    COMP_WORDS=()
    for ((i = 0; i < ${#line}; i++)); do
        c=${line:i:1}
        if [[ $c == ' ' ]]; then
            [[ -n $word ]] && COMP_WORDS+=("$word"); word=""
        elif [[ $c == [=:] ]]; then
            if [[ -n $word && $word != *[=:] ]]; then COMP_WORDS+=("$word"); word=""; fi
            word+=$c
        else
            if [[ -n $word && $word == *[=:] ]]; then COMP_WORDS+=("$word"); word=""; fi
            word+=$c
        fi
    done
    COMP_WORDS+=("$word")         # the word being completed, maybe empty
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMP_LINE=$line; COMP_POINT=${#line}
    COMPREPLY=(); COMPOPT=""
    _trackturn trackturn "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
    GOT=$(printf '%s\n' "${COMPREPLY[@]}" | sort)
}
# expect LINE WORD... : TAB at the end of LINE offers exactly WORD...
expect() {
    local line=$1; shift
    local want
    complete_line "$line"
    want=$(printf '%s\n' "$@" | sort)
    if [ "$GOT" = "$want" ]; then pass
    else fail "'$line<TAB>': got [$(echo $GOT)], expected [$(echo $want)]"; fi
}

if [ "$(complete -p trackturn 2> /dev/null)" = "complete -F _trackturn trackturn" ]; then pass
else fail "complete -p trackturn: '$(complete -p trackturn 2>&1)'"; fi

expect "trackturn --f"                    --format --field-check
expect "trackturn --set turn.mo"          turn.mode=
if [ "${COMPOPT:-}" = "-o nospace" ]; then pass; else fail "a key= is completed without a space after it"; fi
expect "trackturn -s soil.k_"             soil.k_c= soil.k_phi=
expect "trackturn --set turn.mode="       brake pivot general straight
expect "trackturn --set turn.mode=p"      pivot
expect "trackturn --set=turn.mode=st"     straight
expect "trackturn --set model.centrifugal=" off on
expect "trackturn --set soil.cohesion="   # a number: nothing to offer
expect "trackturn --sweep turn.s"         turn.slip_outer= turn.skid_inner= turn.sinkage= \
                                          turn.sinkage_inner= turn.sprocket_speed_outer= \
                                          turn.sprocket_speed_inner=
expect "trackturn --sweep turn.mod"       # a choice is not swept
expect "trackturn --format "              table csv json
expect "trackturn -f j"                   json
expect "trackturn --plot s"               slip sinkage
expect "trackturn --batch paddy-38"       paddy-38-brake paddy-38-pivot
expect "trackturn my-f"                   my-field
expect "trackturn --version "             # nothing after --version
expect "trackturn --explain Md"           Md_outer Md_inner
expect "trackturn --baseline paddy-38"    paddy-38-brake paddy-38-pivot

# the lists are the program's: keys from its JSON output, the words of each
# choice from its message for a bad one, the options from --help
keys=$("$bin" --batch --format json | sed -n 's/.*{"key": "\([a-z_.]*\)".*/\1/p' | sort)
complete_line "trackturn --set "; listed=$(echo "$GOT" | sed 's/=$//')
if [ -n "$keys" ] && [ "$keys" = "$listed" ]; then pass
else fail "--set keys differ from the program's: $(diff <(echo "$keys") <(echo "$listed") | grep '^[<>]' | tr '\n' ' ')"; fi
bad=0
for k in $keys; do
    msg=$("$bin" --batch --set "$k=zz-not-a-value" 2>&1 > /dev/null)
    case $msg in
        *"not a choice"*) want=$(echo "${msg##*allowed one of }" | tr -d ',' | tr ' ' '\n' | sort) ;;
        *) want="" ;;
    esac
    complete_line "trackturn --set $k="
    if [ "$GOT" != "$want" ]; then bad=1; fail "--set $k=: completes [$(echo $GOT)], the program allows [$(echo $want)]"; fi
done
[ $bad = 0 ] && pass
# the results --explain takes: the names its message for an unknown one lists
results=$("$bin" --batch --explain no-such-result 2>&1 | sed -n 's/.*explain one of: //p' | tr ' ' '\n' | sort)
complete_line "trackturn --explain "
if [ -n "$results" ] && [ "$results" = "$GOT" ]; then pass
else fail "--explain results differ from the program's: $(diff <(echo "$results") <(echo "$GOT") | grep '^[<>]' | tr '\n' ' ')"; fi
opts=$("$bin" --help | grep -o -- '--[a-z][a-z-]*' | sort -u)
complete_line "trackturn --"; listed=$GOT
if [ "$opts" = "$listed" ]; then pass
else fail "options differ from --help: $(diff <(echo "$opts") <(echo "$listed") | grep '^[<>]' | tr '\n' ' ')"; fi
finish
