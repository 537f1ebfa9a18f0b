#!/usr/bin/env bash
# The plugins see the SDK and nothing else (issue 12): every quoted include in plugins/ is
# the plugin's own header (no folder) or an SDK header (sdk/, params/ParamSchema.h,
# params/ParamSpec.h, util/Result.h), and no built plugin library needs telar_core or
# telar_physics. Usage: SdkOnlyCheck.sh PLUGIN_SOURCE_DIR PLUGIN_BUILD_DIR
set -euo pipefail
src=$1
built=$2
status=0
while IFS= read -r line; do
    file=${line%%:*}
    inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$line")
    case $inc in
    */*) ;;
    *) continue ;; # the plugin's own header
    esac
    case $inc in
    sdk/*.h | params/ParamSchema.h | params/ParamSpec.h | util/Result.h) ;;
    *)
        echo "$file: includes \"$inc\", which is not part of the plugin SDK" >&2
        status=1
        ;;
    esac
done < <(grep -rn --include='*.h' --include='*.cpp' '^#include "' "$src")
count=0
while IFS= read -r so; do
    count=$((count + 1))
    needed=$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
    if grep -qE 'telar_(core|physics)' <<<"$needed"; then
        echo "$so: links $(grep -E 'telar_(core|physics)' <<<"$needed" | tr '\n' ' ')beyond the SDK" >&2
        status=1
    fi
    grep -q 'libtelar_sdk' <<<"$needed" || { echo "$so: does not link telar_sdk" >&2; status=1; }
done < <(find "$built" -name '*.so')
[ "$count" -gt 0 ] || { echo "no plugin library under $built" >&2; exit 1; }
[ "$status" -ne 0 ] || echo "$count plugins include and link the SDK only"
exit "$status"
