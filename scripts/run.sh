#!/bin/sh
# Sets everything up, builds, and opens the first lesson beside the step-through player (the
# explorer is its other tab). The command line
# is ./shadelab at the top of the repository; on a terminal this offers, once, to link it into
# ~/.local/bin so that `shadelab` works in any directory (as the README's examples are written).
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default
cmake --build --preset default --target shadelab

root=$(pwd)
link="$HOME/.local/bin/shadelab"
if [ "$(readlink -f "$(command -v shadelab 2> /dev/null || echo /nonexistent)")" != "$root/shadelab" ]; then
    if [ -t 0 ] && [ -t 1 ] && [ ! -e "$link" ]; then
        printf 'Link %s/shadelab as %s, so that `shadelab` works in any directory? [y/N] ' \
            "$root" "$link"
        read -r answer || answer=
        case "$answer" in
            y | Y | yes)
                mkdir -p "$HOME/.local/bin"
                ln -s "$root/shadelab" "$link"
                echo "Linked. (~/.local/bin is on the PATH after the next login, or now with"
                echo "  export PATH=\"\$HOME/.local/bin:\$PATH\")"
                ;;
            *) echo "The command line stays $root/shadelab." ;;
        esac
    else
        echo "The command line: $root/shadelab (e.g. $root/shadelab shade --theta 45)."
    fi
fi
exec ./shadelab app --lesson lessons/lessons/01_what_is_shading.json --grain scanline "$@"
