// `shadelab grade [EXERCISE…]` and `shadelab exercise list|start`: the graded exercises
// (docs/exercises.md). grade has the grading module (visualizer/grading) configure and build
// the student's CMake project (the directory `exercise start` filled), one module per
// exercise, and run shadelab-grader on each (every check in its own process with a time
// limit), then prints or writes the results: a score table with the feedback, Gradescope's
// results.json, GitHub Classroom's runner result or JUnit XML.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/output_file.h"
#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/results.h"
#include "shadelab/grading/student_build.h"
#include "shadelab/grading/student_grade.h"

namespace shadelab::cli {

namespace fs = std::filesystem;

namespace {

using exercises::ExerciseEntry;
using exercises::ExerciseResult;
using exercises::find_entry;
using exercises::list_exercises;

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(ErrorCode::MissingFile, file.string(), "cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

fs::path exercises_source() {
    return fs::path(SHADELAB_SOURCE_DIR) / "lessons" / "exercises";
}

// [SECTION] shadelab exercise list | start -----------------------------------------------------

struct ExerciseArgs {
    std::string name, dir = "my-exercises", lang;
    bool force = false;
};

void run_list(const ExerciseArgs& a) {
    const Language lang = chosen_language(a.lang);
    const std::vector<ExerciseEntry> list = list_exercises();
    std::printf("%s\n", pick(lang, "The exercises (shadelab exercise start NAME [DIR]):",
                             "演習の一覧 (shadelab exercise start NAME [DIR]):")
                            .c_str());
    for (const ExerciseEntry& e : list) {
        const std::string title = pick(lang, e.title_en, e.title_ja);
        std::printf("  %-16s %3g  %s\n", e.name.c_str(), e.points, title.c_str());
    }
}

void run_start(const ExerciseArgs& a) {
    const Language lang = chosen_language(a.lang);
    const std::vector<ExerciseEntry> list = list_exercises();
    const ExerciseEntry& e = find_entry(list, a.name, lang);
    const fs::path dir = a.dir;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw InputError(
            ErrorCode::BadArgument, dir.string(),
            pick(lang, "cannot create the directory: ", "ディレクトリを作れない: ") + ec.message());
    const fs::path starter = dir / e.starter;
    if (fs::exists(starter) && !a.force)
        throw InputError(
            ErrorCode::BadArgument, starter.string(),
            pick(lang,
                 "already exists (your work?); kept as it is. Grade it with `shadelab "
                 "grade " +
                     e.name + " --dir " + dir.string() + "`, or start over with --force",
                 "すでにある (あなたの作業?) のでそのままにした。採点は `shadelab grade " + e.name +
                     " --dir " + dir.string() + "`、やり直すなら --force"));
    // --force in the shipped exercise's own directory: the starter is not copied over itself.
    const fs::path source = exercises_source() / e.name / e.starter;
    formats::note_input(source, "the exercise's shipped starter");
    formats::refuse_overwriting_input(starter, "dir");
    formats::write_output_file(starter, read_text(source));
    const fs::path project = dir / "CMakeLists.txt";
    if (!fs::exists(project))
        formats::write_output_file(project,
                                   read_text(exercises_source() / "student" / "CMakeLists.txt"));
    const fs::path ignore = dir / ".gitignore";
    if (!fs::exists(ignore)) formats::write_output_file(ignore, "build/\n");
    const std::string grade = "shadelab grade " + e.name + " --dir " + dir.string();
    std::printf("%s\n", pick(lang, "Started exercise " + e.name + ": " + e.title_en,
                             "演習 " + e.name + " を始めました: " + e.title_ja)
                            .c_str());
    std::printf(
        "%s\n",
        pick(lang, "  wrote " + starter.string() + " (and the project's " + project.string() + ")",
             "  " + starter.string() + " を書きました (プロジェクトの " + project.string() + " も)")
            .c_str());
    std::printf("%s\n",
                pick(lang,
                     "Next: write the formula in " + starter.string() +
                         " where its comment says so (the comment at the top has the contract and "
                         "the lecture's formula), then grade it:",
                     "次に: " + starter.string() +
                         " のコメントの場所に式を書き (冒頭のコメントに契約と講義の式があります)、"
                         "採点します:")
                    .c_str());
    std::printf("  %s\n", grade.c_str());
}

// [SECTION] shadelab grade ---------------------------------------------------------------------

struct GradeArgs {
    std::vector<std::string> exercises;
    std::string dir = "my-exercises", format = "text", out, lang, images;
    double time_limit = 10.0, build_time_limit = 300.0;
};

// The file written: --out, else (gradescope, classroom, junit) results.json or results.xml;
// none for a text table on the terminal.
std::string output_of(const GradeArgs& a) {
    if (!a.out.empty() || a.format == "text") return a.out;
    return a.format == "junit" ? "results.xml" : "results.json";
}

// The exercises named on the command line, each once: `grade edge_I edge_I` used to build and
// grade it twice, and count it twice in the total and in the results' files.
void refuse_named_twice(const std::vector<std::string>& names,
                        const std::vector<const ExerciseEntry*>& chosen, Language lang) {
    for (std::size_t i = 0; i < chosen.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (chosen[i] == chosen[j])
                throw InputError(
                    ErrorCode::BadArgument, "grade",
                    pick(lang,
                         "the exercise " + chosen[i]->name + " is named twice (\"" + names[j] +
                             "\" and \"" + names[i] + "\"): name each exercise once",
                         "演習 " + chosen[i]->name + " が 2 回指定された (\"" + names[j] +
                             "\" と \"" + names[i] + "\"): 各演習は 1 回だけ指定する"));
}

// What the build reads and writes is the exercise directory's own: its build directory and
// the chosen exercises' files may not be symbolic links (a submission's `build -> elsewhere`
// would have the build write wherever it points; an `edge_I.cpp -> /etc/passwd` would have the
// compiler quote that file's lines in the feedback).
void refuse_links(const fs::path& dir, const std::vector<const ExerciseEntry*>& chosen,
                  Language lang) {
    std::vector<fs::path> own = {dir / "build", dir / "CMakeLists.txt"};
    for (const ExerciseEntry* e : chosen) own.push_back(dir / e->starter);
    for (const fs::path& p : own) {
        std::error_code ec;
        if (!fs::is_symlink(p, ec)) continue;
        const std::string to = fs::read_symlink(p, ec).string();
        throw InputError(
            ErrorCode::BadArgument, p.string(),
            pick(lang,
                 "is a symbolic link (to " + to +
                     "); the exercise directory's files and its build directory must be its "
                     "own: replace the link by the file or directory itself",
                 "はシンボリックリンク (" + to +
                     " へ) です。演習ディレクトリのファイルとビルドディレクトリはそれ自身のもので"
                     "なければならない: リンクを実物に置き換える"));
    }
}

void run_grade(const GradeArgs& a) {
    const Language lang = chosen_language(a.lang);
    const fs::path dir = a.dir;
    if (!fs::is_regular_file(dir / "CMakeLists.txt"))
        exercises::configure_exercises(dir, lang);  // says why
    const std::vector<ExerciseEntry> list = list_exercises();
    std::vector<const ExerciseEntry*> chosen;
    for (const std::string& name : a.exercises) chosen.push_back(&find_entry(list, name, lang));
    refuse_named_twice(a.exercises, chosen, lang);
    if (chosen.empty()) {  // every exercise with its file in DIR
        for (const ExerciseEntry& e : list)
            if (fs::exists(dir / e.starter)) chosen.push_back(&e);
        if (chosen.empty())
            throw InputError(
                ErrorCode::MissingFile, dir.string(),
                pick(lang, "holds no exercise file; `shadelab exercise list` shows them",
                     "に演習のファイルがない。`shadelab exercise list` で一覧"));
    }
    refuse_links(dir, chosen, lang);
    // The score table or the results may replace none of the student's files.
    note_student_sources(a.dir);
    formats::refuse_overwriting_input(output_of(a), "--out");
    // A project that does not configure (within the build's time limit too) is every chosen
    // exercise not built, with cmake's words: the results are written all the same.
    std::string not_configured;
    try {
        exercises::configure_exercises(dir, lang, a.build_time_limit);
    } catch (const InputError& e) {
        not_configured = e.what();
    }
    const exercises::StudentGrading how{lang, a.time_limit, a.images, a.build_time_limit};
    std::vector<ExerciseResult> results;
    for (const ExerciseEntry* e : chosen)
        results.push_back(not_configured.empty()
                              ? exercises::grade_student_exercise(dir, *e, how)
                              : exercises::not_built_result(*e, lang, not_configured));
    const std::string table =
        exercises::to_text(results, lang != Language::English, lang != Language::Japanese);
    if (a.format == "text") {
        if (a.out.empty()) {
            std::fwrite(table.data(), 1, table.size(), stdout);
        } else {
            formats::write_output_file(a.out, table);
        }
        return;
    }
    const std::string out = output_of(a);
    formats::write_output_file(out,
                               a.format == "gradescope"  ? exercises::to_gradescope_json(results)
                               : a.format == "classroom" ? exercises::to_classroom_json(results)
                                                         : exercises::to_junit_xml(results));
    std::fwrite(table.data(), 1, table.size(), stdout);
    std::printf("%s %s\n", pick(lang, "Wrote", "書き出し:").c_str(), out.c_str());
}

}  // namespace

void add_grade_command(CLI::App& app) {
    auto args = std::make_shared<GradeArgs>();
    CLI::App* cmd = app.add_subcommand(
        "grade", "Grade your exercises: build your files and run each check in its own process");
    cmd->add_option("exercises", args->exercises,
                    "The exercises to grade (default: every exercise file in --dir)");
    cmd->add_option("--dir", args->dir, "Your exercises' directory (default: my-exercises)");
    cmd->add_option("--format", args->format,
                    "text (a score table), gradescope (results.json), classroom (GitHub "
                    "Classroom's runner result) or junit (XML)")
        ->check(CLI::IsMember({"text", "gradescope", "classroom", "junit"}));
    cmd->add_option("--out", args->out,
                    "Where to write (default: the terminal for text, results.json for gradescope, "
                    "results.xml for junit)");
    cmd->add_option("--images", args->images,
                    "Where a render that differs is written as a PNG: the reference, yours and the "
                    "differing pixels side by side");
    cmd->add_option("--time-limit", args->time_limit, "Seconds each check may run (default 10)")
        ->check(CLI::Range(0.1, 600.0));
    cmd->add_option("--build-time-limit", args->build_time_limit,
                    "Seconds configuring or building each file may take (default 300)")
        ->check(CLI::Range(1.0, 3600.0));
    add_lang_option(cmd, args->lang);
    cmd->callback([args] { run_grade(*args); });
}

void add_exercise_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("exercise", "The graded exercises: list them, start one");
    cmd->require_subcommand(1);
    auto list_args = std::make_shared<ExerciseArgs>();
    CLI::App* list = cmd->add_subcommand("list", "List the exercises and their points");
    add_lang_option(list, list_args->lang);
    list->callback([list_args] { run_list(*list_args); });
    auto start_args = std::make_shared<ExerciseArgs>();
    CLI::App* start =
        cmd->add_subcommand("start", "Copy an exercise's starter file into DIR and say what next");
    start->add_option("name", start_args->name, "The exercise (see: shadelab exercise list)")
        ->required();
    start->add_option("dir", start_args->dir, "Where you work (default: my-exercises)");
    start->add_flag("--force", start_args->force, "Overwrite the file if it is already there");
    add_lang_option(start, start_args->lang);
    start->callback([start_args] { run_start(*start_args); });
}

}  // namespace shadelab::cli
