#!/bin/sh
# tests/layers/run.sh BUILD_DIR — the layer rule of docs/architecture.md,
# checked on the program's object files: no two files call each other,
# directly or around a loop. nm lists what each object defines (T, D, B,
# R, C) and needs (U); a call edge a -> b is a symbol a needs and b
# defines; a cycle is a pair that reach each other in the transitive
# closure (Warshall's algorithm: a few dozen files). Test, sanitizer,
# fuzz and bench objects are left out. Prints each file in a cycle with
# the files it reaches, and "layers: N passed, M failed".
build=${1:-build}
objs=$(find "$build" -name '*.o' | grep -v -e '/tests' -e asan -e fuzz -e bench | sort)
if [ -z "$objs" ]; then
    echo "layers: no object files under $build"
    echo "layers: 0 passed, 1 failed"
    exit 1
fi
# shellcheck disable=SC2086
for o in $objs; do
    nm -P "$o" | awk -v o="${o#"$build"/}" '$2 ~ /^[TDBRC]$/ {print "D", o, $1} $2 == "U" {print "U", o, $1}'
done | awk '
    $1 == "D" && !($3 in def) { def[$3] = $2 }
    $1 == "D" { files[$2] = 1 }
    $1 == "U" { need[++n] = $2 SUBSEP $3; files[$2] = 1 }
    END {
        for (k = 1; k <= n; k++) {
            split(need[k], p, SUBSEP)
            if ((p[2] in def) && def[p[2]] != p[1]) { r[p[1], def[p[2]]] = 1; via[p[1], def[p[2]]] = p[2] }
        }
        nf = 0
        for (f in files) name[++nf] = f
        for (k = 1; k <= nf; k++) for (i = 1; i <= nf; i++) if (r[name[i], name[k]])
            for (j = 1; j <= nf; j++) if (r[name[k], name[j]]) r[name[i], name[j]] = 1
        bad = 0
        for (i = 1; i <= nf; i++) for (j = 1; j <= nf; j++)
            if (i != j && r[name[i], name[j]] && r[name[j], name[i]]) {
                line = "cycle: " name[i] " reaches " name[j] " and back"
                if ((name[i], name[j]) in via) line = line " (" name[i] " calls " via[name[i], name[j]] ")"
                print line
                bad = 1
            }
        if (bad) { print "layers: 0 passed, 1 failed"; exit 1 }
        printf "layers: no call cycle among %d object files\n", nf
        print "layers: 1 passed, 0 failed"
    }'
