#!/usr/bin/env bash
# RunpathCheck.sh DIR...: fails when any ELF file under the folders has an RPATH or RUNPATH
# entry that is empty or relative (neither absolute nor $ORIGIN-based). An empty entry (as
# CMake's build-tree padding "lib:::" makes) or a relative one makes the loader search the
# current directory, so a library planted beside a scene file would run before main.
set -euo pipefail
bad=0 checked=0
while IFS= read -r -d '' f; do
    head -c 4 "$f" 2>/dev/null | grep -q $'^\x7fELF' || continue
    checked=$((checked + 1))
    paths=$(readelf -d "$f" 2>/dev/null | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]$/\2/p')
    [ -n "$paths" ] || continue
    # Split on ':' keeping empty fields (a leading, trailing or doubled colon).
    IFS=: read -r -a entries <<<"$paths:"
    n=$(($(tr -cd ':' <<<"$paths" | wc -c) + 1))
    for ((i = 0; i < n; i++)); do
        e=${entries[i]-}
        case $e in
        /* | '$ORIGIN' | '$ORIGIN/'*) ;;
        *)
            echo "RunpathCheck: $f: RUNPATH '$paths' has an empty or relative entry '$e'" >&2
            bad=1
            ;;
        esac
    done
done < <(find "$@" -type f \( -perm -u+x -o -name '*.so' -o -name '*.so.*' \) -print0)
if [ "$checked" -eq 0 ]; then
    echo "RunpathCheck: no ELF file found under $*" >&2
    exit 1
fi
[ "$bad" -eq 0 ] || exit 1
echo "RunpathCheck: $checked ELF files, every RUNPATH entry absolute or \$ORIGIN-relative"
