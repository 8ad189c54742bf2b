#!/bin/sh
# GitHub Classroom for ShadeLab's exercises: the assignment's template repository, made by one
# command, and the steps its workflow runs on every push of a student's repository.
#   scripts/classroom.sh template DIR --repository OWNER/NAME [--ref REF] [EXERCISE…]
#       writes the template repository into DIR: the exercises' starters (all ten, or those
#       named), the course's CMakeLists.txt, .gitignore and .github/workflows/classroom.yml.
#       OWNER/NAME is this ShadeLab repository on GitHub, REF the commit the workflow grades
#       with (default: HEAD's). Run from the repository root.
# The workflow checks the student's repository out, and ShadeLab at REF into .shadelab/, then:
#   sh .shadelab/scripts/classroom.sh build   ShadeLab's packages and its build (cached by REF);
#                                             SHADELAB_EXE=/path/to/shadelab uses that build
#   sh .shadelab/scripts/classroom.sh grade EXERCISE…
#       the assignment's exercises graded from the student's files (any *.cpp of the repository
#       outside .shadelab/ and build/) with the course's CMakeLists.txt, never the student's (a
#       file deleted is an exercise at 0, not one fewer); prints result=<base64 JSON> for
#       $GITHUB_OUTPUT: the runner result that Classroom's grading reporter reads, one test
#       per check with its points
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)  # the ShadeLab checkout this script belongs to

template() {
    out=${1:?usage: scripts/classroom.sh template DIR --repository OWNER/NAME [--ref REF] [EXERCISE…]}
    shift
    repository=""
    ref=$(git -C "$here" rev-parse HEAD)
    while [ $# -gt 0 ]; do
        case $1 in
        --repository) repository=${2:?--repository OWNER/NAME}; shift 2 ;;
        --ref) ref=${2:?--ref REF}; shift 2 ;;
        *) break ;;
        esac
    done
    [ -n "$repository" ] || { echo "classroom.sh: --repository OWNER/NAME is needed (ShadeLab on GitHub)" >&2; exit 2; }
    if [ $# -eq 0 ]; then
        set -- $(ls "$here/lessons/exercises" | while read -r e; do
            [ -f "$here/lessons/exercises/$e/bind.cpp" ] && echo "$e"
        done)
    fi
    mkdir -p "$out/.github/workflows"
    for e in "$@"; do
        [ -f "$here/lessons/exercises/$e/bind.cpp" ] || { echo "classroom.sh: $e: no such exercise" >&2; exit 2; }
        cp "$here/lessons/exercises/$e/$e.cpp" "$out/"
    done
    cp "$here/lessons/exercises/student/CMakeLists.txt" "$out/"
    printf 'build/\n.shadelab/\n' > "$out/.gitignore"
    cat > "$out/.github/workflows/classroom.yml" << EOF
# GitHub Classroom's autograding for ShadeLab's exercises (made by ShadeLab's
# scripts/classroom.sh): every push builds ShadeLab (the commit below) and grades the
# exercise files of this repository, one test per check with its points.
name: Autograding Tests
'on':
- push
- repository_dispatch
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    steps:
    - name: Checkout code
      uses: actions/checkout@v4
    - name: Checkout ShadeLab
      uses: actions/checkout@v4
      with:
        repository: $repository
        ref: $ref
        path: .shadelab
    - name: Cache ShadeLab's build
      uses: actions/cache@v4
      with:
        path: .shadelab/build
        key: shadelab-build-$ref
    - name: Build ShadeLab
      run: sh .shadelab/scripts/classroom.sh build
    - name: Grade the exercises
      id: shadelab
      run: sh .shadelab/scripts/classroom.sh grade $* >> "\$GITHUB_OUTPUT"
    - name: Autograding Reporter
      uses: classroom-resources/autograding-grading-reporter@v1
      env:
        SHADELAB_RESULTS: "\${{steps.shadelab.outputs.result}}"
      with:
        runners: shadelab
EOF
    echo "wrote $out: $* (starters), CMakeLists.txt, .gitignore, .github/workflows/classroom.yml"
}

build() {
    if [ -n "${SHADELAB_EXE:-}" ]; then
        echo "classroom.sh: SHADELAB_EXE=$SHADELAB_EXE: using that build" >&2
        return
    fi
    cd "$here"
    ./scripts/setup.sh
    cmake --preset default
    cmake --build --preset default --target shadelab shadelab_grader
}

grade() {
    [ $# -gt 0 ] || { echo "classroom.sh grade: name the assignment's exercises" >&2; exit 2; }
    repo=$(pwd)
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    mkdir "$work/exercises"
    cp "$here/lessons/exercises/student/CMakeLists.txt" "$work/exercises/"
    find "$repo" \( -path "$repo/.shadelab" -o -path "$repo/.git" -o -name build \) -prune -o \
        -name '*.cpp' -type f -print | while IFS= read -r f; do
        cp "$f" "$work/exercises/$(basename "$f")"
    done
    # The score table goes to the log (standard error); standard output is the step's output.
    if ! "$here/shadelab" grade "$@" --dir "$work/exercises" --format classroom \
        --out "$work/results.json" >&2; then
        printf '%s\n' '{"version": 1, "status": "error", "max_score": 0, "tests": [{"name": "ShadeLab", "status": "error", "score": 0, "message": "shadelab grade could not grade (its words are in the log above)"}]}' \
            > "$work/results.json"
    fi
    printf 'result=%s\n' "$(base64 -w 0 "$work/results.json")"
}

case ${1:-} in
template) shift; template "$@" ;;
build) build ;;
grade) shift; grade "$@" ;;
*) echo "usage: scripts/classroom.sh template DIR --repository OWNER/NAME [--ref REF] [EXERCISE…] | build | grade EXERCISE…" >&2; exit 2 ;;
esac
