#!/bin/sh
# The modules' include rules (docs/architecture.md): each module includes only the ShadeLab
# modules below it and its own libraries. Every #include of every source and header of a
# module is checked; a line that breaks a rule is printed with its file and line number.
# Usage: includes_test.sh SOURCE_DIR
set -u
cd "$1" || exit 1
failures=0

# check MODULE_DIR ALLOWED_SHADELAB_MODULES FORBIDDEN_SYSTEM_HEADERS
#   ALLOWED: the shadelab/<module>/ directories the module may include ("" for none; the
#            core's own headers, shadelab/<file>.h, every module may include);
#   FORBIDDEN: an extended regular expression of system headers the module may not include.
check() {
    dir=$1 allowed=$2 forbidden=$3
    lines=$(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]' "$dir" --include='*.cpp' --include='*.h')
    printf '%s\n' "$lines" | while IFS= read -r line; do
        [ -n "$line" ] || continue
        header=$(printf '%s\n' "$line" | sed -E 's/^[^#]*#[[:space:]]*include[[:space:]]*[<"]([^>"]*)[>"].*/\1/')
        case "$header" in
        shadelab/*/*)
            module=${header#shadelab/}
            module=${module%%/*}
            case " $allowed " in
            *" $module "*) ;;
            *) echo "FAIL: $line: $dir may not include shadelab/$module/ (allowed: ${allowed:-none})" ;;
            esac
            ;;
        esac
        if [ -n "$forbidden" ] && printf '%s\n' "$header" | grep -qE "$forbidden"; then
            echo "FAIL: $line: $dir may not include <$header>"
        fi
    done
}

# The core: GLM and the standard library, nothing else (no file, window, JSON or paper).
core=$(check algorithms "" '.')
core=$(printf '%s\n' "$core" | grep -vE "may not include <(glm/[^>]*|shadelab/[a-z_]+\.h|[a-z_]+|internal\.h|workers\.h|step_policy\.h|raster/[a-z_]+\.h|\.\./step_policy\.h)>$" || true)
report=$(
    printf '%s\n' "$core"
    check visualizer/formats "formats" '^(SDL|imgui|backends/|cairo|pango|catch2/)'
    check visualizer/course "formats course" '^(SDL|imgui|backends/|cairo|pango|catch2/|CLI/)'
    check visualizer/figures "formats course figures" '^(SDL|imgui|backends/|catch2/|CLI/)'
    check visualizer/grading "formats grading" '^(SDL|imgui|backends/|cairo|pango|CLI/)'
    check visualizer/app "formats course app" '^(cairo|pango|catch2/|CLI/)'
)
report=$(printf '%s\n' "$report" | grep -v '^$' || true)
if [ -n "$report" ]; then
    printf '%s\n' "$report"
    failures=$(printf '%s\n' "$report" | wc -l)
fi
count=$(grep -rhE '^[[:space:]]*#[[:space:]]*include' algorithms visualizer --include='*.cpp' --include='*.h' | wc -l)
if [ "$failures" -ne 0 ]; then
    echo "$failures include(s) break the module rules"
    exit 1
fi
[ "$count" -gt 300 ] || { echo "FAIL: only $count includes found: wrong directory?"; exit 1; }
echo "ok: $count includes follow the module rules"
