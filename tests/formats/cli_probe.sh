#!/bin/sh
# Command-line cases of the probing (crash and data-loss findings), one per ctest entry:
#     sh tests/formats/cli_probe.sh SHADELAB WORKDIR CASE
# Run from the repository root. Each case checks the exit status AND the output, and exits
# non-zero with "FAIL: ..." on the first mismatch.
shadelab=$1
work=$2/$3
case=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
scene=lessons/scenes/single_triangle.json

fail() { echo "FAIL: $*"; exit 1; }

# run CMD...: runs it, keeping its output in $out and its status in $code.
run() {
    out=$("$@" 2>&1)
    code=$?
    printf '%s\n' "$out" | head -c 2000
}
expect_code() { [ "$code" -eq "$1" ] || fail "exit status $code, expected $1"; }
expect_failure() { [ "$code" -ne 0 ] || fail "exit status 0, expected a failure"; }
expect_text() { printf '%s' "$out" | grep -q -- "$1" || fail "the output does not say '$1'"; }

# Inputs to write over, copied (never the repository's own files): a lesson beside its scene,
# and a scene naming an OBJ file, laid out as under lessons/.
copy_inputs() {
    mkdir -p "$work/lessons" "$work/scenes" "$work/models"
    lesson=$work/lessons/10_gouraud_triangle.json
    lesson_scene=$work/scenes/single_triangle.json
    cp lessons/lessons/10_gouraud_triangle.json "$lesson"
    cp $scene "$lesson_scene"
    obj=$work/models/t.obj
    printf 'v -0.8 -0.6 0\nv 0.9 -0.4 0\nv 0.1 0.8 0\nf 1 2 3\n' > "$obj"
    obj_scene=$work/scenes/obj.json
    sed 's|"type": "triangles",|"type": "obj", "file": "../models/t.obj",|; /"vertices"\|"triangles"\|"normals"/d' \
        $scene > "$obj_scene"
    XDG_DATA_HOME=$work/data; export XDG_DATA_HOME  # the run's own progress, never the user's
}
# refused OPTION FILE CMD...: CMD must exit 1 saying that OPTION's output would replace FILE,
# and leave FILE byte for byte as it was.
refused() {
    option=$1; file=$2; shift 2
    cp "$file" "$work/kept"
    run "$@"
    expect_code 1
    expect_text "$option: '.*' is .*$(basename "$file")'), expected another file name: the output would replace it"
    cmp -s "$file" "$work/kept" || fail "$file was changed by: $*"
}

# deep FILE PREFIX SUFFIX: a JSON text nested 100 000 deep between PREFIX and SUFFIX.
deep() {
    { printf '%s' "$2"
      awk 'BEGIN { for (i = 0; i < 100000; i++) printf "["; for (i = 0; i < 100000; i++) printf "]" }'
      printf '%s' "$3"; } > "$1"
}
head_json='{"format": "shadelab-scene", "version": 1, "lights": [], "objects": [{"type": "sphere", "radius": 1}]'

case $case in
deep-json)
    deep "$work/deep.json" "" ""
    run "$shadelab" scene check "$work/deep.json"
    expect_code 1
    expect_text "deep.json:1:65: JSON nested deeper than 64 levels"
    for key in image name description; do
        deep "$work/deep_$key.json" "$head_json, \"$key\": " "}"
        run "$shadelab" scene check "$work/deep_$key.json"
        expect_code 1
        expect_text "deep_$key.json:1:[0-9]*: JSON nested deeper than 64 levels"
    done ;;
render-out-is-scene)
    cp $scene "$work/s.json"
    run "$shadelab" render "$work/s.json" --out "$work/s.json"
    expect_code 1
    expect_text "--out: .* is the scene file"
    cmp -s $scene "$work/s.json" || fail "the scene was changed"
    # The same file under another spelling.
    run "$shadelab" render "$work/s.json" --out "$work/../$case/s.json"
    expect_code 1
    expect_text "is the scene file"
    cmp -s $scene "$work/s.json" || fail "the scene was changed" ;;
render-trace-is-scene)
    cp $scene "$work/s.json"
    run "$shadelab" render "$work/s.json" --out "$work/p.png" --trace "$work/s.json"
    expect_code 1
    expect_text "--trace: .* is the scene file"
    cmp -s $scene "$work/s.json" || fail "the scene was changed"
    [ ! -e "$work/p.png" ] || fail "an image was written although the command was refused" ;;
render-out-is-trace)
    run "$shadelab" render $scene --out "$work/p.png" --trace "$work/p.png"
    expect_code 1
    expect_text "--trace: .* is also the --out image" ;;
export-to-itself)
    run "$shadelab" render $scene --out "$work/p.png" --trace "$work/t.sltrace"
    expect_code 0
    cp "$work/t.sltrace" "$work/copy.sltrace"
    run "$shadelab" trace export "$work/t.sltrace" -o "$work/t.sltrace"
    expect_code 1
    expect_text "--out: .* is the trace file"
    cmp -s "$work/t.sltrace" "$work/copy.sltrace" || fail "the trace was changed"
    run "$shadelab" trace stats "$work/t.sltrace"
    expect_code 0 ;;
full-disk)
    printf 'old' > "$work/keep.png"
    run "$shadelab" render $scene --out /dev/full
    expect_code 1
    expect_text "/dev/full: cannot be written: No space left on device"
    run "$shadelab" render $scene --out "$work/p.png" --trace /dev/full
    expect_code 1
    expect_text "/dev/full: cannot be written"
    run "$shadelab" render $scene --out "$work/p.png" --trace "$work/t.sltrace"
    expect_code 0
    run "$shadelab" trace export "$work/t.sltrace" -o /dev/full
    expect_code 1
    expect_text "/dev/full: cannot be written"
    # A device that takes the bytes is written in place, not replaced.
    run "$shadelab" render $scene --out /dev/null --trace /dev/null
    expect_code 0
    [ -c /dev/null ] || fail "/dev/null is no longer a device" ;;
refused-export-keeps-file)
    run "$shadelab" render $scene --size 1600x1200 --out "$work/big.png" --trace "$work/big.sltrace"
    expect_code 0
    printf 'the old export' > "$work/old.json"
    run "$shadelab" trace export "$work/big.sltrace" -o "$work/old.json"
    expect_code 1
    expect_text "JSON export stops at 200000"
    [ "$(cat "$work/old.json")" = "the old export" ] || fail "the old export was changed"
    [ -z "$(ls -A "$work" | grep tmp)" ] || fail "a temporary file was left behind" ;;
outputs-replace-whole)
    # An existing output is replaced by a complete new file (through a rename).
    printf 'old' > "$work/p.png"
    ln -s p.png "$work/link.png"
    run "$shadelab" render $scene --out "$work/link.png"
    expect_code 0
    [ -L "$work/link.png" ] || fail "the symbolic link was replaced"
    head -c 8 "$work/p.png" | od -An -c | grep -q "P   N   G" || fail "p.png is not a PNG"
    [ "$(ls -A "$work" | wc -l)" -eq 2 ] || fail "a temporary file was left behind" ;;
image-format)
    for name in x.svg x.pdf x.JPG; do
        run "$shadelab" render $scene --out "$work/$name"
        expect_code 1
        expect_text "cannot write \.[a-zA-Z]* images, expected a \.png file name"
        [ ! -e "$work/$name" ] || fail "$name was written"
    done
    run "$shadelab" render $scene --out "$work/x.PNG"
    expect_code 0 ;;
stats-directory)
    run "$shadelab" trace stats "$work"
    expect_code 1
    expect_text "$work: is a directory, expected a trace file"
    run "$shadelab" trace export "$work"
    expect_code 1
    expect_text "is a directory" ;;
index-options)
    trace="--out $work/p.png --trace $work/t.sltrace"
    run "$shadelab" render $scene $trace --triangle 4294967296
    expect_failure
    expect_text "--triangle: expected an index in \[0, 4294967294\], got '4294967296'"
    run "$shadelab" render $scene $trace --object -2
    expect_failure
    expect_text "--object: expected an index in \[0, 4294967294\], got '-2'"
    run "$shadelab" render $scene $trace --triangle -1
    expect_failure
    expect_text "--triangle: expected an index"
    run "$shadelab" render $scene $trace --trace-max-mb nan
    expect_failure
    expect_text "--trace-max-mb: expected a finite number, got 'nan'"
    run "$shadelab" render $scene $trace --triangle 0
    expect_code 0
    run "$shadelab" trace show "$work/t.sltrace" --vertex -1
    expect_failure
    expect_text "--vertex: expected an index" ;;
render-obj-and-pathtrace)
    # The OBJ file a scene names is an input too; pathtrace's outputs are refused as render's.
    copy_inputs
    refused --out "$obj" "$shadelab" render "$obj_scene" --out "$obj"
    refused --trace "$obj" "$shadelab" render "$obj_scene" --out "$work/p.png" --trace "$obj"
    [ ! -e "$work/p.png" ] || fail "an image was written although the command was refused"
    refused --out "$lesson_scene" "$shadelab" pathtrace "$lesson_scene" --spp 1 --out "$lesson_scene"
    refused --local "$obj" "$shadelab" pathtrace "$obj_scene" --spp 1 --out "$work/p.png" --local "$obj"
    ln -s ../models/t.obj "$work/scenes/link.png"
    refused --out "$obj" "$shadelab" render "$obj_scene" --out "$work/scenes/link.png"
    [ -L "$work/scenes/link.png" ] || fail "the link was replaced" ;;
lesson-image-is-input)
    copy_inputs
    refused --image "$lesson" "$shadelab" lesson show "$lesson" --step 1 --image "$lesson"
    refused --image "$lesson_scene" "$shadelab" lesson show "$lesson" --step 1 --image "$lesson_scene"
    refused --image "$lesson" "$shadelab" lesson show "$lesson" --step 1 --image "$work/scenes/../lessons/10_gouraud_triangle.json"
    ln -s ../lessons/10_gouraud_triangle.json "$work/scenes/lesson.png"
    refused --image "$lesson" "$shadelab" lesson show "$lesson" --step 1 --image "$work/scenes/lesson.png"
    run "$shadelab" lesson answer "$lesson" --step 5 0.860
    expect_code 0
    progress=$XDG_DATA_HOME/shadelab/lessons-progress.json
    refused --image "$progress" "$shadelab" lesson show "$lesson" --step 1 --image "$progress"
    grep -q '"answered": \[' "$progress" || fail "the progress lost its answer"
    run "$shadelab" lesson show "$lesson" --step 1 --image "$work/step1.png"
    expect_code 0 ;;
app-screenshot-is-input)
    # Refused before any window opens: no display is needed.
    copy_inputs
    refused --screenshot "$lesson_scene" "$shadelab" app "$lesson_scene" --screenshot "$lesson_scene"
    refused --screenshot "$obj" "$shadelab" app "$obj_scene" --screenshot "$obj"
    refused --screenshot "$lesson" "$shadelab" app --lesson "$lesson" --screenshot "$lesson"
    refused --screenshot "$lesson_scene" "$shadelab" app --lesson "$lesson" --screenshot "$lesson_scene"
    refused --screenshot "$lesson_scene" "$shadelab" app "$obj_scene" --compare "$lesson_scene" --screenshot "$lesson_scene" ;;
figure-out-is-input)
    copy_inputs
    refused --out "$lesson_scene" "$shadelab" figure scanline --scene "$lesson_scene" --format pdf --out "$lesson_scene"
    refused --out "$obj" "$shadelab" figure scanline --scene "$obj_scene" --format pdf --out "$obj"
    refused --out "$lesson" "$shadelab" figure lesson "$lesson" --format pdf --out "$lesson"
    refused --out "$lesson_scene" "$shadelab" figure lesson "$lesson" --format pdf --out "$lesson_scene"
    printf 'pixels,threads\n' > "$work/scaling.csv"
    refused --out "$work/scaling.csv" "$shadelab" figure scaling --csv "$work/scaling.csv" --format pdf --out "$work/scaling.csv"
    # A spec: an entry's out that is the entry's scene, the spec itself, or its lesson's scene;
    # refused before any entry is drawn.
    printf '{"version": 1, "figures": [
      {"kind": "scanline", "scene": "scenes/single_triangle.json", "out": "first.pdf"},
      {"kind": "scanline", "scene": "scenes/obj.json", "format": "pdf", "out": "models/t.obj"}]}' > "$work/spec.json"
    refused out "$obj" "$shadelab" figure --spec "$work/spec.json"
    [ ! -e "$work/first.pdf" ] || fail "the spec's first figure was drawn although the spec was refused"
    printf '{"version": 1, "figures": [{"kind": "lesson", "lesson": "lessons/10_gouraud_triangle.json",
      "format": "pdf", "out": "scenes/single_triangle.json"}]}' > "$work/spec2.json"
    refused out "$lesson_scene" "$shadelab" figure --spec "$work/spec2.json"
    printf '{"version": 1, "figures": [{"kind": "scanline", "format": "pdf", "out": "spec3.json"}]}' > "$work/spec3.json"
    refused out "$work/spec3.json" "$shadelab" figure --spec "$work/spec3.json" ;;
grade-out-is-source)
    # Refused before the student's project is configured or built.
    run "$shadelab" exercise start edge_I "$work/g" --lang en
    expect_code 0
    refused --out "$work/g/edge_I.cpp" "$shadelab" grade edge_I --dir "$work/g" --out "$work/g/edge_I.cpp"
    refused --out "$work/g/CMakeLists.txt" "$shadelab" grade edge_I --dir "$work/g" --out "$work/g/CMakeLists.txt"
    refused --out "$work/g/edge_I.cpp" "$shadelab" grade --dir "$work/g" --format junit --out "$work/g/../g/edge_I.cpp"
    [ ! -e "$work/g/build" ] || fail "the project was configured although the command was refused" ;;
app-options)
    # The app's --size and --inspect are read before any window opens: a malformed value is
    # an error, not the scene's size or no pixel.
    run "$shadelab" app $scene --size 0x0
    expect_failure
    expect_text "--size: expected WIDTHxHEIGHT with 1..8192 pixels per side, got '0x0'"
    run "$shadelab" app $scene --inspect 3,x
    expect_failure
    expect_text "--inspect: expected X,Y (two pixel indices >= 0), got '3,x'"
    ;;
scene-check-names)
    # Names holding terminal escapes and new lines are printed escaped, long ones cut.
    long=$(awk 'BEGIN { for (i = 0; i < 5000; i++) printf "n" }')
    printf '{"format": "shadelab-scene", "version": 1, "name": "evil\\u001b[2J%s",
      "lights": [{"name": "l\\n2"}], "materials": [{"name": "m\\u0007"}],
      "objects": [{"type": "sphere", "radius": 1, "name": "o\\tx"}]}' "$long" > "$work/names.json"
    run "$shadelab" scene check "$work/names.json" --lang en
    expect_code 0
    expect_text 'scene      evil\\u001b\[2Jn\{52\}…$'
    expect_text '0  o\\tx  sphere'
    expect_text '0  l\\n2  point'
    expect_text 'm\\u0007'
    printf '%s' "$out" | tr -d '\n' | grep -q "$(printf '\033')" && fail "an escape byte was printed"
    [ "$(printf '%s' "$out" | wc -c)" -lt 3000 ] || fail "the long name was printed in full" ;;
*)
    fail "unknown case $case" ;;
esac
echo "PASS: $case"
