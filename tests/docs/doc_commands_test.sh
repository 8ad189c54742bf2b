#!/bin/sh
# Every command shown in the sh code blocks of README.md and docs/*.md runs as printed:
# through the ./shadelab launcher, in a temporary directory (one per block, so a block's
# commands see each other's files), with exit status 0, and without writing anything into
# the repository (git status --porcelain --ignored before and after; see repo_state).
#   Only the shadelab commands run, and `mkdir` (the blocks make their out/ directory);
#   other tools shown next to them (convert, a bench binary, cmake) are named and skipped.
#   `shadelab app` without --screenshot needs a screen: skipped. With --screenshot it runs
#   under xvfb-run when that exists.
#   A `shadelab bench` command runs with its --frames lowered to 2: the test checks that the
#   command works as printed, not how fast (that is the benchmark's work).
# Usage: doc_commands_test.sh SOURCE_DIR [SHADELAB_EXE [DOCUMENT]]; SHADELAB_EXE defaults to
# the launcher's own choice (build/default); DOCUMENT (README.md, docs/player.md, …) runs that
# document's commands alone, and all of them without it. Exits non-zero when a command fails.
set -u
src=$(cd "$1" && pwd)
if [ $# -ge 2 ] && [ -n "$2" ]; then
    SHADELAB_EXE="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
    export SHADELAB_EXE
fi
documents="$src/README.md $src/docs/*.md"
[ $# -ge 3 ] && documents="$src/$3"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# `shadelab` on the PATH is the launcher, as a user who linked it into ~/.local/bin has it.
mkdir -p "$tmp/bin" "$tmp/cmds"
ln -s "$src/shadelab" "$tmp/bin/shadelab"
PATH="$tmp/bin:$PATH"
export PATH
unset LC_ALL LC_MESSAGES LANG  # the documented outputs are the English ones
# Lesson progress and the like go to a home of the test's own, never the user's.
XDG_DATA_HOME="$tmp/data"
export XDG_DATA_HOME

# One file per logical command: backslash continuations joined, a for/while/if block kept
# whole; named FfileBblock_Ccommand.sh, its first line "# FILE:LINE".
fileno=0
# shellcheck disable=SC2086
for md in $documents; do
    [ -f "$md" ] || { echo "FAIL: no such document: $md"; exit 1; }
    fileno=$((fileno + 1))
    awk -v out="$tmp/cmds" -v name="${md#"$src"/}" -v fileno="$fileno" '
        BEGIN { block = 0 }
        /^```sh[[:space:]]*$/ { inside = 1; block++; n = 0; next }
        /^```/ { inside = 0; next }
        !inside { next }
        {
            line = $0
            if (pending == "") start = FNR
            if (line ~ /\\$/) { pending = pending substr(line, 1, length(line) - 1) " "; next }
            line = pending line
            pending = ""
            if (line ~ /^[[:space:]]*(#|$)/ && depth == 0) next
            if (line ~ /^[[:space:]]*(for|while|until|if)[[:space:]]/) depth++
            if (line ~ /^[[:space:]]*(done|fi)([[:space:];]|$)/) depth--
            buffer = buffer line "\n"
            if (buffer_start == "") buffer_start = start
            if (depth > 0) next
            file = sprintf("%s/F%02dB%03d_C%03d.sh", out, fileno, block, ++n)
            printf "# %s:%d\n%s", name, buffer_start, buffer > file
            close(file)
            buffer = ""
            buffer_start = ""
        }' "$md"
done

# The repository's state: every ignored entry, and every changed or new file outside the
# source code (edits made there while the test runs are not the commands' doing).
repo_state() {
    git -C "$src" status --porcelain --ignored |
        grep -vE '^(\?\?| ?[MADRCU]) +(algorithms|visualizer|tests|bench|scripts|\.ci)/|^ ?[MADRCU] +(CMakeLists\.txt|CMakePresets\.json)$' ||
        true
}
before=$(repo_state)
failures=0
ran=0
blocks=$(ls "$tmp/cmds" | sed 's/_C.*//' | sort -u)
for b in $blocks; do
    # Only blocks that show the shadelab command (not the set-up and build blocks).
    grep -qE '(^|[[:space:];&|(])shadelab([[:space:]]|$)' "$tmp/cmds/$b"_C*.sh || continue
    work="$tmp/work/$b"
    mkdir -p "$work"
    for f in "$tmp/cmds/$b"_C*.sh; do
        where=$(head -n 1 "$f" | cut -c3-)
        cmd=$(tail -n +2 "$f")
        # The program of the command (after any VAR=value), to skip what is not installed.
        prog=$(printf '%s\n' "$cmd" | head -n 1 | sed -E 's/^[[:space:]]*([A-Za-z_][A-Za-z_0-9]*=[^[:space:]]*[[:space:]]+)*//; s/[[:space:]].*//')
        case "$prog" in
            for | while | until | if) prog=sh ;;
        esac
        if ! printf '%s\n' "$cmd" | grep -qE '(^|[[:space:];&|(])shadelab([[:space:]]|$)'; then
            case "$prog" in
                mkdir) ;;
                *)
                    echo "not a shadelab command, not run: $where: $cmd"
                    continue
                    ;;
            esac
        fi
        if printf '%s\n' "$cmd" | grep -qE 'shadelab +app( |$)'; then
            if ! printf '%s\n' "$cmd" | grep -q -- '--screenshot'; then
                echo "skipped (needs a screen): $where: $cmd"
                continue
            fi
            if ! command -v xvfb-run > /dev/null 2>&1; then
                echo "skipped (no xvfb-run): $where: $cmd"
                continue
            fi
            case "$prog" in
                xvfb-run) ;;
                *) cmd="xvfb-run -a -s \"-screen 0 1600x1000x24\" $cmd" ;;
            esac
        fi
        if ! (cd "$work" && command -v "$prog" > /dev/null 2>&1); then
            echo "skipped ($prog not found): $where: $cmd"
            continue
        fi
        if printf '%s\n' "$cmd" | grep -qE 'shadelab +bench( |$)'; then
            cmd=$(printf '%s\n' "$cmd" | sed -E 's/--frames [0-9]+/--frames 2/g')
        fi
        ran=$((ran + 1))
        if (cd "$work" && sh -c "set -e
$cmd") > "$f.log" 2>&1; then
            echo "ok: $where: $cmd"
        else
            echo "FAIL (exit $?): $where: $cmd"
            sed 's/^/    /' "$f.log" | tail -n 20
            failures=$((failures + 1))
        fi
    done
done
# The printed outputs: in the other code blocks (```text, ```), a line "$ shadelab …" and the
# lines under it up to the next "$ " line or the block's end are a command and what it prints.
# Each runs from its own temporary directory and must print those lines (standard output and
# error together; the checkout's path, which the program prints for an input it found there,
# read as the path the docs give; "…" for what is left out). The block's other "$ " commands
# before it (a file damaged with head, …) run first. `shadelab app` and commands shown
# without their output are not run here.
mkdir -p "$tmp/outputs"
awk -v out="$tmp/outputs" '
    BEGIN { n = 0 }
    /^```sh[[:space:]]*$/ { skip = 1; next }
    /^```/ {
        if (inside || skip) { inside = 0; skip = 0; cmd = ""; next }
        inside = 1; cmd = ""; setup = ""; next
    }
    !inside { next }
    /^\$ / {
        cmd = ""
        if ($0 ~ /^\$ shadelab / && $0 !~ /^\$ shadelab app /) {
            n++; cmd = sprintf("%s/O%03d", out, n)
            printf "%s:%d\n", FILENAME, FNR > (cmd ".where")
            printf "%s%s\n", setup, substr($0, 3) > (cmd ".cmd")
            printf "" > (cmd ".want")
        } else if ($0 !~ /^\$ (echo|shadelab)/) {
            setup = setup substr($0, 3) "\n"  # set-up of the block (a damaged copy, …)
        }
        next
    }
    cmd != "" { print > (cmd ".want") }
' $(echo "$documents") || true
for c in "$tmp"/outputs/O*.cmd; do
    [ -f "$c" ] || continue
    base=${c%.cmd}
    where=$(sed "s|^$src/||" "$base.where")
    [ -s "$base.want" ] || continue
    work="$tmp/work/output-$(basename "$base")"
    mkdir -p "$work"
    (cd "$work" && sh -c "$(cat "$c")") 2>&1 | sed "s|$src/||g" > "$base.got"
    # Each wanted line must be printed, in order; a line of "…" alone stands for lines left
    # out (any number, then the next wanted line), and a line ending in "…" for its rest.
    if awk 'function same(line, have,   k) {
                sub(/[[:space:]]+$/, "", line); sub(/[[:space:]]+$/, "", have)
                k = index(line, "…")
                if (k > 0) return substr(have, 1, k - 1) == substr(line, 1, k - 1)
                return have == line
            }
            NR == FNR { want[FNR] = $0; w = FNR; next }
            { got[FNR] = $0; g = FNR }
            END {
                j = 1; gap = 0
                for (i = 1; i <= w; i++) {
                    line = want[i]
                    if (line ~ /^[[:space:]]*…[[:space:]]*$/) { gap = 1; continue }
                    while (gap && j <= g && !same(line, got[j])) j++
                    if (j > g || !same(line, got[j])) exit 1
                    j++; gap = 0
                }
            }' "$base.want" "$base.got"; then
        echo "ok (output): $where: $(cat "$c")"
    else
        echo "FAIL (output differs): $where: $(cat "$c")"
        diff "$base.want" "$base.got" | head -n 12 | sed 's/^/    /'
        failures=$((failures + 1))
    fi
    ran=$((ran + 1))
done

after=$(repo_state)
if [ "$before" != "$after" ]; then
    echo "FAIL: the commands changed the repository (git status --porcelain --ignored):"
    printf '%s\n' "$before" > "$tmp/before"
    printf '%s\n' "$after" > "$tmp/after"
    diff "$tmp/before" "$tmp/after" | sed 's/^/    /'
    failures=$((failures + 1))
fi
if [ "$ran" -eq 0 ]; then
    echo "FAIL: no shadelab command found in the documentation"
    failures=$((failures + 1))
fi
if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s) among $ran commands"
    exit 1
fi
echo "DOC-COMMANDS-PASSED ($ran commands)"
