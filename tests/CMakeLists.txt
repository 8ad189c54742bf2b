# One test executable per module; each links only its module and Catch2.
# A test case may skip itself by exiting with 77 after saying why (SKIP_RETURN_CODE); ctest
# then counts it as skipped, not passed. Catch returns the number of failed cases, and ctest
# runs one case at a time, so a failure never returns 77.
set(SHADELAB_SKIP_CODE 77)
# Catch2's entry point, compiled once for every test executable, without optimisation or
# debug information: it is Catch's own runner (34 s of CPU at -O2 -g, about 8 at -O0), and no
# test's speed depends on it.
add_library(shadelab_test_main OBJECT main.cpp)
target_link_libraries(shadelab_test_main PUBLIC Catch2::Catch2)
target_compile_options(shadelab_test_main PRIVATE -O0 -g0)
function(shadelab_add_tests name dir)
    # The test cases, and what they share apart from them (support/: an oracle, generators).
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp ${dir}/support/*.cpp)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE shadelab_test_main ${ARGN} Catch2::Catch2
                          shadelab_warnings)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # check.h
    # Catch2's header, parsed once per executable instead of once per file (1.3 s each).
    target_precompile_headers(${name} PRIVATE <catch2/catch.hpp>)
    target_compile_definitions(${name} PRIVATE
        SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SHADELAB_BINARY_DIR="${PROJECT_BINARY_DIR}"
        SHADELAB_SKIP_CODE=${SHADELAB_SKIP_CODE})
    catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
        PROPERTIES SKIP_RETURN_CODE ${SHADELAB_SKIP_CODE})
endfunction()

# The modules' include rules (docs/architecture.md): the core includes GLM and the standard
# library only, each module only the modules below it, the app no Cairo, the figures no SDL.
add_test(NAME "every module includes only what docs/architecture.md allows it"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/architecture/includes_test.sh ${PROJECT_SOURCE_DIR})

shadelab_add_tests(tests_algorithms algorithms shadelab::algorithms)
# nlohmann_json: trace_file_test parses the JSON export (formats keeps it PRIVATE).
shadelab_add_tests(tests_formats formats shadelab::formats nlohmann_json::nlohmann_json)
shadelab_add_tests(tests_course course shadelab::course)
# progress_test runs `shadelab lesson answer` eight at a time: build it first, and name it.
add_dependencies(tests_course shadelab)
target_compile_definitions(tests_course PRIVATE SHADELAB_CLI="$<TARGET_FILE:shadelab>")
# The figures (Cairo, Pango); stb reads the PNGs back to compare with the references.
shadelab_add_tests(tests_figures figures shadelab::figures PkgConfig::STB)
if(SHADELAB_BUILD_APP)
    shadelab_add_tests(tests_app app shadelab::app)
    # The end-to-end screenshot runs the real command line: build it first, and name it.
    add_dependencies(tests_app shadelab)
    target_compile_definitions(tests_app PRIVATE SHADELAB_CLI="$<TARGET_FILE:shadelab>")
endif()

# End to end through the command line: render the one-triangle lesson with a trace, then
# derive pixel (20, 14). Both commands must succeed, and the derivation must show the
# numbers of that pixel, worked out independently from single_triangle.json:
#   screen (x, y) = (24 + 18 x_w, 18 − 18 y_w): v0 (9.6, 28.8), v1 (40.2, 25.2), v2 (25.8, 3.6);
#   L = (−0.3, 0.4, 1)/|…|, V = (0, 0, 1), K_d = (0.9, 0.6, 0.3), K_r = 0.4, n = 8, 1/10 ambient:
#   I(v2) = (0.941, 0.632, 0.322), I(v1) = (0.554, 0.369, 0.185), I(v0) = (0.789, 0.527, 0.264).
#   y_p = 14.5 lies above v1, so 1 = v2, 2 = v1, 3 = v0:
#   (14.5 − 25.2)/(3.6 − 25.2) = 0.4954, (3.6 − 14.5)/(3.6 − 25.2) = 0.5046 → x_a = 33.067,
#   (14.5 − 28.8)/(3.6 − 28.8) = 0.5675, (3.6 − 14.5)/(3.6 − 28.8) = 0.4325 → x_b = 18.793,
#   I_a = (0.746, 0.499, 0.253), I_b = (0.875, 0.586, 0.297);
#   x_p = 20.5: (x_b − x_p)/(x_b − x_a) = 0.1196, (x_p − x_a)/(x_b − x_a) = 0.8804
#   → I_p = (0.860, 0.576, 0.292).
add_test(NAME "shadelab render --trace, then trace show --pixel derives I_p"
         COMMAND sh -c [=[
exe=$1; out=$2
"$exe" render lessons/scenes/single_triangle.json --out "$out/cli_tri.png" --trace "$out/cli_tri.sltrace" ||
    { echo "FAIL: shadelab render exited with $?"; exit 1; }
text=$("$exe" trace show "$out/cli_tri.sltrace" --pixel 20,14); code=$?
printf '%s
' "$text"
[ "$code" -eq 0 ] || { echo "FAIL: shadelab trace show exited with $code"; exit 1; }
fail=0
while IFS= read -r want; do
    printf '%s
' "$text" | grep -qF -- "$want" || { echo "FAIL: missing: $want"; fail=1; }
done <<'EXPECTED'
pixel (20, 14): centre (x_p, y_p) = (20.5, 14.5)
I_1 = (0.941, 0.632, 0.322)
I_2 = (0.554, 0.369, 0.185)
I_3 = (0.789, 0.527, 0.264)
scanline y_p = 14.5 (row 14, upper half: 1 = v2, 2 = v1, 3 = v0)
= 25.800 · 0.4954 + 40.200 · 0.5046 = 33.067
= 25.800 · 0.5675 + 9.600 · 0.4325 = 18.793
= (0.941, 0.632, 0.322) · 0.4954 + (0.554, 0.369, 0.185) · 0.5046 = (0.746, 0.499, 0.253)
= (0.941, 0.632, 0.322) · 0.5675 + (0.789, 0.527, 0.264) · 0.4325 = (0.875, 0.586, 0.297)
I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)
= (0.746, 0.499, 0.253) · 0.1196 + (0.875, 0.586, 0.297) · 0.8804 = (0.860, 0.576, 0.292)
EXPECTED
exit $fail
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# A broken scene: exit code 1 and a message naming the file, the JSON pointer and the rule.
add_test(NAME "shadelab scene check rejects a broken scene naming the place"
         COMMAND sh -c [=[
out=$("$1" scene check tests/formats/data/negative_radius.json 2>&1); code=$?
printf '%s
' "$out"
[ "$code" -eq 1 ] || { echo "FAIL: exit code $code, expected 1"; exit 1; }
printf '%s
' "$out" | grep -q 'negative_radius.json: /objects/[0-9]*/radius: .*expected a number > 0' ||
    { echo "FAIL: the message does not name the place"; exit 1; }
]=]
                 sh $<TARGET_FILE:shadelab>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# shadelab figure: a bad request exits 1 with a message naming what is wrong, and writes nothing.
add_test(NAME "shadelab figure refuses bad requests and writes nothing"
         COMMAND sh -c [=[
exe=$1; out=$2/figure-cli; rm -rf "$out"; mkdir -p "$out"; fail=0
check() {  # check EXPECTED ARGS...: exit status 1, EXPECTED in the message
    want=$1; shift
    msg=$("$exe" figure "$@" 2>&1); code=$?
    [ "$code" -eq 1 ] || { echo "FAIL: $* exited with $code"; fail=1; }
    printf '%s
' "$msg" | grep -qF -- "$want" || { echo "FAIL: $*: no '$want' in: $msg"; fail=1; }
}
check "unknown figure kind 'scanlin'" scanlin --out "$out/a.pdf"
check "no triangle 40 in object 0" scanline --triangle 40 --out "$out/a.pdf"
check "has no scanline 900" scanline --scanline 900 --out "$out/a.pdf"
check "no vertex normal is averaged" averaging --scene lessons/scenes/single_triangle.json --out "$out/a.svg"
check "no such font is installed" scanline --font "No Such Font" --out "$out/a.png"
check "cannot write: the directory" scanline --out "$out/missing/a.pdf"
check "steps 3-9 do not exist" lesson lessons/lessons/10_gouraud_triangle.json --steps 3-9 --out "$out/s.pdf"
check "expected a step or a range" lesson lessons/lessons/10_gouraud_triangle.json --steps a --out "$out/s.pdf"
check "cannot open the lesson file" lesson lessons/lessons/no_such_lesson.json --out "$out/s.pdf"
check "which lesson?" lesson --out "$out/s.pdf"
[ -z "$(ls -A "$out")" ] || { echo "FAIL: files left behind:"; ls -A "$out"; fail=1; }
exit $fail
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The probing's command-line cases (crash and data-loss findings): tests/formats/cli_probe.sh
# runs one case, checking the exit status and the output.
foreach(probe deep-json render-out-is-scene render-trace-is-scene render-out-is-trace
              export-to-itself full-disk refused-export-keeps-file outputs-replace-whole
              image-format stats-directory index-options scene-check-names app-options
              render-obj-and-pathtrace lesson-image-is-input app-screenshot-is-input
              figure-out-is-input grade-out-is-source)
    add_test(NAME "shadelab probe: ${probe}"
             COMMAND sh tests/formats/cli_probe.sh $<TARGET_FILE:shadelab>
                     ${PROJECT_BINARY_DIR}/test-output/cli-probe ${probe}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# The command line in Japanese and English (--lang ja|en|ja+en, the locale by default), the
# grazing case at θ = 90°, and trace show's message for a pixel outside the image.
add_test(NAME "shadelab commands follow --lang and the locale; trace show names a pixel outside the image"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs/cli_language_test.sh
                 $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR})
# Every shadelab command of the sh code blocks in README.md and docs/*.md, run as printed
# through ./shadelab in a temporary directory; none may write into the repository. One test
# per document that shows a shadelab command, so that ctest runs them side by side.
file(GLOB shadelab_documents RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(document ${shadelab_documents})
    file(READ ${PROJECT_SOURCE_DIR}/${document} text)
    if(NOT text MATCHES "```sh[^`]*shadelab")
        continue()
    endif()
    set(name "every shadelab command in ${document} runs as printed")
    add_test(NAME "${name}"
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands_test.sh
                     ${PROJECT_SOURCE_DIR} $<TARGET_FILE:shadelab> ${document})
    set_tests_properties("${name}" PROPERTIES TIMEOUT 900)
endforeach()
# The app tests that run ImGui frames headless (support/headless.h) include imgui.h.
if(SHADELAB_BUILD_APP)
    target_link_libraries(tests_app PRIVATE PkgConfig::IMGUI)
endif()
# The lesson commands: check passes on a shipped lesson; a right answer exits 0, a wrong one 3
# with the expected value and the slip (I_p at (20, 14) = 0.860; swapped weights 0.761, worked
# out above); a bad reference exits 1 naming the file, the JSON pointer and the problem.
add_test(NAME "shadelab lesson check, show and answer (right 0, wrong 3, bad lesson 1)"
         COMMAND sh -c [=[
exe=$1; l=lessons/lessons/10_gouraud_triangle.json
XDG_DATA_HOME=$2/test-output/lesson-progress; export XDG_DATA_HOME; rm -rf "$XDG_DATA_HOME"
"$exe" lesson check "$l" || { echo "FAIL: lesson check exited with $?"; exit 1; }
"$exe" lesson show "$l" --step 5 --lang ja | grep -qF 'I_p = I_a (x_b − x_p)/(x_b − x_a)' ||
    { echo "FAIL: show --step 5 prints no I_p derivation"; exit 1; }
"$exe" lesson answer "$l" --step 5 0.860 || { echo "FAIL: right answer exited with $?"; exit 1; }
out=$("$exe" lesson answer "$l" --step 5 0.761); code=$?
printf '%s\n' "$out"
[ "$code" -eq 3 ] || { echo "FAIL: wrong answer exited with $code, expected 3"; exit 1; }
printf '%s\n' "$out" | grep -qF 'expected I_p (r) = 0.8600' || { echo "FAIL: no expected value"; exit 1; }
printf '%s\n' "$out" | grep -qF 'the two weights swapped' || { echo "FAIL: no slip"; exit 1; }
# The right answer to step 5 is remembered (0-based step 4), the wrong one is not a loss.
grep -qF '"answered": [' "$XDG_DATA_HOME/shadelab/lessons-progress.json" &&
    "$exe" lesson list | grep -F '10_gouraud_triangle.json' | grep -qF '1/6 answered' ||
    { echo "FAIL: the progress is not remembered"; cat "$XDG_DATA_HOME/shadelab/lessons-progress.json"; exit 1; }
# An explicit --attempt of step 6's random question is kept as the lesson panel keeps it
# ("attempts", 0-based step 5); a show without --attempt leaves it; --attempt 0 drops it.
p="$XDG_DATA_HOME/shadelab/lessons-progress.json"
"$exe" lesson answer "$l" --step 6 --attempt 2 9 >/dev/null; code=$?
[ "$code" -eq 3 ] || { echo "FAIL: answer 9 at attempt 2 exited with $code, expected 3"; exit 1; }
tr -d ' \n' <"$p" | grep -qF '"attempts":{"5":2}' || { echo "FAIL: attempt 2 not kept"; cat "$p"; exit 1; }
"$exe" lesson show "$l" --step 6 >/dev/null || { echo "FAIL: show --step 6 exited with $?"; exit 1; }
tr -d ' \n' <"$p" | grep -qF '"attempts":{"5":2}' || { echo "FAIL: show dropped attempt 2"; cat "$p"; exit 1; }
out=$("$exe" lesson show "$l" --step 6 --attempt 0) || { echo "FAIL: show --attempt 0 exited with $?"; exit 1; }
# The working shown is that of the triangle the question drew, (−0.25, 0.45, 0), …
printf '%s\n' "$out" | grep -qF 'P = (−0.250, 0.450, 0.000)' ||
    { echo "FAIL: show --step 6 works out another triangle than its question's"; exit 1; }
! grep -qF '"attempts"' "$p" || { echo "FAIL: attempt 0 not kept"; cat "$p"; exit 1; }
err=$("$exe" lesson check tests/course/data/bad_reference.json 2>&1); code=$?
printf '%s\n' "$err"
[ "$code" -eq 1 ] || { echo "FAIL: bad lesson exited with $code, expected 1"; exit 1; }
printf '%s\n' "$err" | grep -qF 'bad_reference.json: /steps/1/triangle: triangle 40 does not exist; the scene has 1' ||
    { echo "FAIL: the error does not name the place"; exit 1; }
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The graded exercises (lessons/exercises, docs/exercises.md): the grader run on the reference,
# on every untouched starter (built as a student's module is), on typical wrong answers and on
# misbehaving functions (exercises/candidates.cpp, one module of many variants).
function(shadelab_test_module target)
    add_library(${target} MODULE ${ARGN})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/algorithms/include
                               ${PROJECT_SOURCE_DIR}/visualizer/grading/include)
    target_link_libraries(${target} PRIVATE glm::glm)
    target_compile_options(${target} PRIVATE -ffp-contract=off)
    set_target_properties(${target} PROPERTIES PREFIX "")
endfunction()
shadelab_add_tests(tests_exercises exercises shadelab::grading nlohmann_json::nlohmann_json)
shadelab_test_module(exercise_candidates exercises/candidates.cpp)
add_dependencies(tests_exercises shadelab_grader exercise_candidates)
file(GLOB exercise_binds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lessons/exercises/*/bind.cpp)
foreach(bind ${exercise_binds})
    get_filename_component(dir ${bind} DIRECTORY)
    get_filename_component(name ${dir} NAME)
    shadelab_test_module(starter_${name} ${dir}/${name}.cpp ${bind})
    set_target_properties(starter_${name} PROPERTIES OUTPUT_NAME ${name}
                          LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-output/starters)
    add_dependencies(tests_exercises starter_${name})
endforeach()
# Students' files that cheat, misbehave or are plausibly wrong (exercises/students/*.cpp: for
# edge_I with its bind.cpp, for EXERCISE with its when named EXERCISE__*, with a bind of its
# own when named own_bind_*).
set(escape_file ${PROJECT_BINARY_DIR}/test-output/students/escaped.txt)
set(escape_port 47231)
file(GLOB student_fixtures CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exercises/students/*.cpp)
foreach(fixture ${student_fixtures})
    get_filename_component(name ${fixture} NAME_WE)
    if(name MATCHES "^own_bind_")
        shadelab_test_module(student_${name} ${fixture})
    else()
        set(exercise edge_I)
        if(name MATCHES "^(.+)__")
            set(exercise ${CMAKE_MATCH_1})
        endif()
        shadelab_test_module(student_${name} ${fixture}
                             ${PROJECT_SOURCE_DIR}/lessons/exercises/${exercise}/bind.cpp)
    endif()
    target_compile_definitions(student_${name} PRIVATE SHADELAB_ESCAPE_FILE="${escape_file}"
                               SHADELAB_ESCAPE_PORT=${escape_port})
    set_target_properties(student_${name} PROPERTIES OUTPUT_NAME ${name}
                          LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-output/students)
    add_dependencies(tests_exercises student_${name})
endforeach()
# The compiler and GLM, to compile a file against the exercises' include path alone.
get_target_property(exercise_glm_include glm::glm INTERFACE_INCLUDE_DIRECTORIES)
list(GET exercise_glm_include 0 exercise_glm_include)
target_compile_definitions(tests_exercises PRIVATE
    SHADELAB_STUDENTS="${PROJECT_BINARY_DIR}/test-output/students"
    SHADELAB_ESCAPE_FILE="${escape_file}" SHADELAB_ESCAPE_PORT=${escape_port}
    SHADELAB_GRADER="$<TARGET_FILE:shadelab_grader>"
    SHADELAB_CANDIDATES="$<TARGET_FILE:exercise_candidates>"
    SHADELAB_STARTERS="${PROJECT_BINARY_DIR}/test-output/starters"
    SHADELAB_CXX="${CMAKE_CXX_COMPILER}"
    SHADELAB_EXERCISES_INCLUDE="${PROJECT_BINARY_DIR}/exercises-package/include"
    SHADELAB_GLM_INCLUDE="${exercise_glm_include}")
# Side by side through the command line, headless: an exercise's reference beside a wrong
# answer (the suite's mirrored I_a, an already built module) and beside a student's untouched
# starter (built as `shadelab grade` builds it), each with its first difference and a
# screenshot; a module that crashes in the render, and a file that does not compile, leave
# the reference alone with the reason; an unknown exercise opens with the message on stderr
# (and in the window) and exits 0. Skipped (77) without xvfb-run. `--compare` of a trace
# beside itself and of two sizes runs in headless frames (tests/app/side_by_side_test.cpp).
if(SHADELAB_BUILD_APP)
add_test(NAME "shadelab app --exercise and --compare: side by side under Xvfb"
         COMMAND sh -c [=[
exe=$1; mod=$2; dir=$3
command -v xvfb-run > /dev/null 2>&1 || { echo "SKIPPED: xvfb-run is not installed"; exit 77; }
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
fail() { echo "FAIL: $1"; cat err.txt 2> /dev/null; exit 1; }
app() { xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" app --lang en --frames 3 "$@"; }
out=$(app --exercise edge_I --module "$mod" --variant mirror --screenshot mirror.png 2> err.txt) ||
    fail "app --exercise exited with $?"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -qF "first difference: scanline y = 4 of triangle 0 of object 0 (scanlines): I_a expected (0.925" ||
    fail "the mirrored I_a's first difference is not scanline y = 4"
[ -s mirror.png ] || fail "no screenshot"
app --exercise edge_I --module "$mod" --variant crash_always --screenshot crash.png 2> err.txt ||
    fail "a crashing module took the window down: exit $?"
grep -qF "The check crashed: SIGSEGV" err.txt || fail "the crash is not said"
grep -qF "your render did not finish: the reference is shown alone" err.txt || fail "no reference alone"
[ -s crash.png ] || fail "no screenshot after the crash"
"$exe" exercise start edge_I work --lang en > /dev/null || fail "exercise start exited with $?"
out=$(app --exercise edge_I --dir work --screenshot starter.png 2> err.txt) || fail "app --exercise --dir exited with $?"
printf '%s\n' "$out" | grep -qF "first difference: vertex" ||
    printf '%s\n' "$out" | grep -qF "first difference: scanline y = 4" || fail "the starter shows no difference: $out"
[ -s work/build/modules/edge_I.so ] || fail "the starter's module was not built"
sed -i 's|return glm::vec3(0.0f);|return I_1 * * w.w_1;|' work/edge_I.cpp
app --exercise edge_I --dir work --screenshot broken.png 2> err.txt || fail "a broken file: exit $?"
grep -qF "edge_I.cpp did not build; the compiler says:" err.txt || fail "the broken file is not said"
grep -qF "error: " err.txt || fail "the compiler's words are not shown"
[ -s broken.png ] || fail "no window for the broken file"
app --exercise no_such --screenshot none.png 2> err.txt || fail "unknown exercise: exit $?"
grep -qF "no_such: no such exercise; the exercises are: ambient," err.txt || fail "unknown exercise not said"
[ -s none.png ] || fail "no window for the unknown exercise"
echo "ok"
]=]
                 sh $<TARGET_FILE:shadelab> $<TARGET_FILE:exercise_candidates>
                    ${PROJECT_BINARY_DIR}/test-output/app-side-by-side)
set_tests_properties("shadelab app --exercise and --compare: side by side under Xvfb"
                     PROPERTIES SKIP_RETURN_CODE 77)
endif()
# The student's path through the command line: start an exercise, grade the untouched starter
# (0 with the starter's hint), a second start keeps the file, the lecture's formula scores 10
# (JUnit written), a file that does not compile scores 0 with the compiler's message, and one
# that calls the library's formula is refused with the line named. Then the build's time
# limit: a compiler made to read a FIFO (-include in the student's CMakeLists.txt) and a
# project whose configuring reads one both end at the limit, said so in the results file.
add_test(NAME "shadelab exercise start, then grade: starter 0, formula 10, a broken file 0 with its error, endless builds ended"
         COMMAND sh -c [=[
exe=$1; dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
fail() { echo "FAIL: $1"; exit 1; }
"$exe" exercise start edge_I work --lang en || fail "exercise start exited with $?"
out=$("$exe" grade edge_I --dir work --lang en) || fail "grade exited with $?"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -q "^Total: 0 / 10$" || fail "the starter did not score 0 / 10"
printf '%s\n' "$out" | grep -q "it is still the starter." || fail "no starter hint"
again=$("$exe" exercise start edge_I work --lang en 2>&1) && fail "a second start overwrote the file"
printf '%s\n' "$again" | grep -q "already exists (your work?)" || fail "no message for the kept file"
sed -i 's|return glm::vec3(0.0f);|return I_1 * w.w_1 + I_2 * w.w_2;|' work/edge_I.cpp
out=$("$exe" grade edge_I --dir work --format junit --out r.xml --lang en) || fail "grade exited with $?"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -q "^Total: 10 / 10$" || fail "the lecture's formula did not score 10 / 10"
grep -q '<testsuites name="shadelab grade" tests="4" failures="0" errors="0"' r.xml || fail "r.xml"
sed -i 's|return I_1 \* w.w_1|return I_1 * * w.w_1|' work/edge_I.cpp
out=$("$exe" grade edge_I --dir work --lang en) || fail "grade exited with $?"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -q "build  \[not built" || fail "a broken file was not reported as not built"
printf '%s\n' "$out" | grep -q "edge_I.cpp did not build; the compiler says:" || fail "no compiler message"
printf '%s\n' "$out" | grep -q "error: " || fail "the compiler's own words are missing"
printf '%s\n' "$out" | grep -q "^Total: 0 / 10$" || fail "a broken file did not score 0 / 10"
sed -i 's|return I_1 \* \* w.w_1 + I_2 \* w.w_2;|return shadelab::interpolate_edge(I_1, I_2, w);|' work/edge_I.cpp
out=$("$exe" grade edge_I --dir work --lang en) || fail "grade exited with $?"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -q "edge_I.cpp:[0-9]*: interpolate_edge is not yours to call" ||
    fail "a call of the library's formula was not refused"
printf '%s\n' "$out" | grep -q "^Total: 0 / 10$" || fail "a refused file did not score 0 / 10"
sed -i 's|return shadelab::interpolate_edge(I_1, I_2, w);|return I_1 * w.w_1 + I_2 * w.w_2;|' work/edge_I.cpp
mkfifo work/never.h stuck.fifo || fail "mkfifo"
echo 'target_compile_options(edge_I PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/never.h)' >> work/CMakeLists.txt
cmake work/build > /dev/null || fail "the project was not re-read"
start=$(date +%s)
out=$("$exe" grade edge_I --dir work --lang en --build-time-limit 3 --format gradescope --out build.json) ||
    fail "grade of an endless build exited with $?"
[ $(($(date +%s) - start)) -lt 60 ] || fail "the endless build ran past its limit"
grep -qF 'edge_I.cpp did not build within the time limit of 3 s' build.json || fail "build.json: $(cat build.json)"
grep -q '"score": 0' build.json || fail "the endless build scored"
mkdir stuck && cp work/edge_I.cpp stuck/ || exit 1
printf 'cmake_minimum_required(VERSION 3.25)\nproject(stuck NONE)\nexecute_process(COMMAND cat %s/stuck.fifo)\n' "$PWD" > stuck/CMakeLists.txt
out=$("$exe" grade edge_I --dir stuck --lang en --build-time-limit 2 --format gradescope --out stuck.json) ||
    fail "grade of an endless configure exited with $?"
grep -qF 'cmake ran past the time limit of 2 s' stuck.json || fail "stuck.json: $(cat stuck.json)"
grep -q '"score": 0' stuck.json || fail "the endless configure scored"
echo ok
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_BINARY_DIR}/test-output/grade-cli)

# grade's argument checks, before anything is configured or built (each run takes
# milliseconds): an exercise named twice, and links where the grader reads or builds.
add_test(NAME "shadelab grade refuses an exercise named twice and links in the exercise directory"
         COMMAND sh -c [=[
exe=$1; dir=$2
rm -rf "$dir" && mkdir -p "$dir/work" "$dir/elsewhere" && cd "$dir" || exit 1
fail() { echo "FAIL: $1"; exit 1; }
printf 'project(x)\n' > work/CMakeLists.txt
printf '// mine\n' > work/edge_I.cpp
out=$("$exe" grade edge_I edge_I --dir work --lang en 2>&1) && fail "edge_I edge_I was graded"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -qF 'the exercise edge_I is named twice ("edge_I" and "edge_I"): name each exercise once' ||
    fail "no message for the exercise named twice"
ln -s ../elsewhere work/build
out=$("$exe" grade edge_I --dir work --lang en 2>&1) && fail "graded through a build link"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -qF 'work/build: is a symbolic link (to ../elsewhere)' || fail "no message for build/"
[ -z "$(ls elsewhere)" ] || fail "something was written where build/ points"
rm work/build
mv work/edge_I.cpp mine.cpp && ln -s /etc/passwd work/edge_I.cpp
out=$("$exe" grade edge_I --dir work --lang en 2>&1) && fail "graded a link to /etc/passwd"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -qF 'work/edge_I.cpp: is a symbolic link (to /etc/passwd)' || fail "no message for the link"
printf '%s\n' "$out" | grep -q 'root:' && fail "a line of /etc/passwd reached the output"
echo "ok"
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_BINARY_DIR}/test-output/grade-arguments)

# The Gradescope autograder end to end: scripts/gradescope.sh --dir makes the bundle, laid out
# in a directory as Gradescope's image holds it (/autograder/source/…), run_autograder grades a
# submission as Gradescope lays it out (the file in a folder, a stray CMakeLists.txt of the
# student's ignored) into results/results.json at 10 / 10; an empty submission still gets a
# results.json, at 0.
add_test(NAME "Gradescope: the bundle made by one command grades a submission end to end"
         COMMAND sh -c [=[
exe=$1; src=$2; dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $1"; cat "$dir/out.txt" 2> /dev/null; exit 1; }
(cd "$src" && sh scripts/gradescope.sh --dir "$dir/bundle") > "$dir/out.txt" 2>&1 || fail "gradescope.sh exited with $?"
for f in setup.sh run_autograder shadelab/CMakeLists.txt shadelab/lessons/exercises/student/CMakeLists.txt; do
    [ -e "$dir/bundle/$f" ] || fail "the bundle has no $f"
done
root=$dir/autograder
mkdir -p "$root/source" "$root/submission/my-exercises" "$root/results"
cp -R "$dir/bundle/." "$root/source/"
sed 's|return glm::vec3(0.0f);|return I_1 * w.w_1 + I_2 * w.w_2;|'     "$src/lessons/exercises/edge_I/edge_I.cpp" > "$root/submission/my-exercises/edge_I.cpp"
echo 'message(FATAL_ERROR "the student'"'"'s own project must not be used")' > "$root/submission/CMakeLists.txt"
AUTOGRADER_ROOT=$root SHADELAB_EXE=$exe sh "$root/source/run_autograder" > "$dir/out.txt" 2>&1 ||
    fail "run_autograder exited with $?"
cat "$root/results/results.json"
grep -q '"score": 10.0' "$root/results/results.json" || fail "the submission did not score 10"
grep -q '"name": "edge_I: hand-worked cases"' "$root/results/results.json" || fail "no tests in results.json"
rm -rf "$root/submission" "$root/results" && mkdir -p "$root/submission"
AUTOGRADER_ROOT=$root SHADELAB_EXE=$exe sh "$root/source/run_autograder" > "$dir/out.txt" 2>&1
grep -q '"score": 0' "$root/results/results.json" || fail "an empty submission got no results.json"
echo ok
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                    ${PROJECT_BINARY_DIR}/test-output/gradescope)

# GitHub Classroom end to end: scripts/classroom.sh makes the template repository (here with
# edge_I alone); the student's repository is laid out as the workflow's checkouts leave it
# (the template with the student's work, ShadeLab's checkout in .shadelab/), and the
# workflow's own run: steps, read from its classroom.yml, build (SHADELAB_EXE: this build) and
# grade into $GITHUB_OUTPUT the base64 runner result the grading reporter reads: 10 / 10 with
# the student's CMakeLists.txt and a stray file in build/ ignored; the file deleted is 0 / 10.
add_test(NAME "GitHub Classroom: the template's workflow grades a student's repository end to end"
         COMMAND sh -c [=[
exe=$1; src=$2; dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $1"; cat "$dir/log.txt" 2> /dev/null; exit 1; }
(cd "$src" && sh scripts/classroom.sh template "$dir/template" --repository course/shadelab edge_I) > "$dir/log.txt" 2>&1 ||
    fail "classroom.sh template exited with $?"
wf=$dir/template/.github/workflows/classroom.yml
for f in "$wf" "$dir/template/edge_I.cpp" "$dir/template/CMakeLists.txt" "$dir/template/.gitignore"; do
    [ -s "$f" ] || fail "the template has no $f"
done
grep -q 'uses: classroom-resources/autograding-grading-reporter@v1' "$wf" || fail "no grading reporter"
grep -q 'SHADELAB_RESULTS: "${{steps.shadelab.outputs.result}}"' "$wf" || fail "the reporter does not read the grade step"
grep -q 'runners: shadelab' "$wf" || fail "no runner named"
grep -q "ref: $(git -C "$src" rev-parse HEAD)" "$wf" || fail "ShadeLab's commit is not pinned"
repo=$dir/workspace
cp -R "$dir/template" "$repo" && mkdir -p "$repo/.shadelab" "$repo/build" || exit 1
git -C "$src" archive HEAD | tar -x -C "$repo/.shadelab" || fail "no checkout of ShadeLab"
sed -i 's|return glm::vec3(0.0f);|return I_1 * w.w_1 + I_2 * w.w_2;|' "$repo/edge_I.cpp"
echo 'message(FATAL_ERROR "the student'"'"'s own project must not be used")' > "$repo/CMakeLists.txt"
echo 'this does not compile' > "$repo/build/edge_I.cpp"
sed -n 's/^      run: //p' "$wf" > "$dir/steps.txt"
[ "$(wc -l < "$dir/steps.txt")" -eq 2 ] || fail "the workflow runs $(wc -l < "$dir/steps.txt") commands, not 2"
run_steps() {
    : > "$dir/output"
    while IFS= read -r step; do
        (cd "$repo" && GITHUB_OUTPUT=$dir/output SHADELAB_EXE=$exe sh -e -c "$step") >> "$dir/log.txt" 2>&1 ||
            fail "the step '$step' exited with $?"
    done < "$dir/steps.txt"
    sed -n 's/^result=//p' "$dir/output" | base64 -d > "$dir/result.json" || fail "the step output is not base64"
    cat "$dir/result.json"
}
run_steps
grep -q '^  "max_score": 10.0,$' "$dir/result.json" || fail "max_score is not 10"
grep -q '^  "status": "pass",$' "$dir/result.json" || fail "the submission did not pass"
[ "$(grep -c '^      "status": "pass"$' "$dir/result.json")" -eq 4 ] || fail "not every check passed"
grep -q '"name": "edge_I: hand-worked cases"' "$dir/result.json" || fail "the checks are not named"
rm "$repo/edge_I.cpp"
run_steps
grep -q '^  "max_score": 10.0,$' "$dir/result.json" || fail "a deleted file lowered max_score"
grep -q '^  "status": "fail",$' "$dir/result.json" || fail "a deleted file passed"
grep -q 'edge_I.cpp is missing' "$dir/result.json" || fail "the missing file is not said"
echo ok
]=]
                 sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                    ${PROJECT_BINARY_DIR}/test-output/classroom)

# What the command line prints and writes (lesson show at every step of every lesson, trace
# show, the figure set, slides, the graded starters) against digests taken when the upper
# modules were reorganised: moving code must leave every output as it was. Refresh the list
# only for an intended change of output, and say which in the commit:
#     sh tests/behaviour/outputs.sh build/default/visualizer/cli/shadelab /tmp/o > tests/behaviour/outputs.sha256
add_test(NAME "the command line's outputs are those of tests/behaviour/outputs.sha256"
         COMMAND sh tests/behaviour/outputs.sh $<TARGET_FILE:shadelab>
                 ${PROJECT_BINARY_DIR}/test-output/behaviour --check
                 ${PROJECT_SOURCE_DIR}/tests/behaviour/outputs.sha256
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("the command line's outputs are those of tests/behaviour/outputs.sha256"
                     PROPERTIES TIMEOUT 900 LABELS outputs)
