#!/bin/sh
# A Gradescope autograder for ShadeLab's exercises, made by one command:
#   scripts/gradescope.sh autograder.zip       the zip to upload (Gradescope: "Zip file upload")
#   scripts/gradescope.sh --dir DIR            the same files in DIR, unzipped (the tests use it)
# It holds Gradescope's two scripts and this checkout (git archive of HEAD) as shadelab/:
#   setup.sh        run once when the image is built: the Debian packages and ShadeLab's build
#                   (so that grading needs no network)
#   run_autograder  run for every submission: the submitted exercise files (at any depth of
#                   /autograder/submission) with the course's CMakeLists.txt, graded into
#                   /autograder/results/results.json. AUTOGRADER_ROOT replaces /autograder.
# Run from the repository root.
set -eu
mode=zip
if [ "${1:-}" = "--dir" ]; then
    mode=dir
    shift
fi
out=${1:?usage: scripts/gradescope.sh OUT.zip | --dir DIR}
src=$(pwd)
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT

cat > "$stage/setup.sh" << 'EOF'
#!/bin/sh
# Gradescope's image step: ShadeLab's packages and its build, once.
set -eu
cd /autograder/source/shadelab
./scripts/setup.sh
cmake --preset default
cmake --build --preset default --target shadelab shadelab_grader
EOF

cat > "$stage/run_autograder" << 'EOF'
#!/bin/sh
# Gradescope's step for each submission: grade the submitted exercise files.
set -u
root=${AUTOGRADER_ROOT:-/autograder}
shadelab=$root/source/shadelab
results=$root/results
mkdir -p "$results"
work=$(mktemp -d)
cp "$shadelab/lessons/exercises/student/CMakeLists.txt" "$work/"
# The exercise files, wherever in the submission they are (a zip may hold a folder); the
# course's CMakeLists.txt, never the student's.
find "$root/submission" -name '*.cpp' -type f | while IFS= read -r f; do
    cp "$f" "$work/$(basename "$f")"
done
if ! "$shadelab/shadelab" grade --dir "$work" --format gradescope \
    --out "$results/results.json"; then
    # Nothing graded (no exercise file): a result that says so, rather than none.
    printf '%s\n' '{"score": 0, "output": "ShadeLab: the submission holds no exercise file (e.g. edge_I.cpp); `shadelab exercise list` names them.", "tests": []}' \
        > "$results/results.json"
fi
rm -rf "$work"
EOF
chmod +x "$stage/setup.sh" "$stage/run_autograder"
mkdir -p "$stage/shadelab"
git -C "$src" archive HEAD | tar -x -C "$stage/shadelab"

if [ "$mode" = dir ]; then
    mkdir -p "$out"
    cp -R "$stage/." "$out/"
else
    rm -f "$out"
    case $out in /*) target=$out ;; *) target=$src/$out ;; esac
    (cd "$stage" && zip -qr "$target" setup.sh run_autograder shadelab)
fi
echo "wrote $out: setup.sh, run_autograder, shadelab/"
