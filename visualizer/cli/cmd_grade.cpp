// `shadelab grade [EXERCISE…]` and `shadelab exercise list|start`: the graded exercises
// (docs/exercises.md). grade configures and builds the student's CMake project (the
// directory `exercise start` filled), one module per exercise, then runs shadelab-grader on
// each (every check in its own process with a time limit) and prints or writes the results:
// a score table with the feedback, Gradescope's results.json or JUnit XML.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "exercise_build.h"
#include "lang.h"
#include "results.h"
#include "shadelab/error.h"
#include "shadelab/formats/output_file.h"

namespace shadelab::cli {

namespace fs = std::filesystem;

// Runs a program (no shell), its standard output and error into `output`; the exit status,
// or 127 when it could not be started.
int run_program(const std::vector<std::string>& args, std::string& output) {
    int fds[2];
    if (pipe(fds) != 0) return 127;
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) return 127;
    if (pid == 0) {
        close(fds[0]);
        dup2(fds[1], STDOUT_FILENO);
        dup2(fds[1], STDERR_FILENO);
        close(fds[1]);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        std::fprintf(stderr, "cannot run %s\n", args[0].c_str());
        _exit(127);
    }
    close(fds[1]);
    char buffer[4096];
    ssize_t n;
    while ((n = read(fds[0], buffer, sizeof buffer)) > 0) output.append(buffer, std::size_t(n));
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The last `count` lines of a text (a compiler's errors come last).
std::string last_lines(const std::string& text, int count) {
    // Back over `count` line ends (the text's own last newline ends its last line); a text of
    // fewer lines is given whole.
    std::size_t at = text.size();
    for (int k = 0; k <= count; ++k) {
        if (at == 0) return text;
        at = text.rfind('\n', at - 1);
        if (at == std::string::npos) return text;
    }
    return text.substr(at + 1);
}

// The exercises the grader knows (shadelab-grader --list: one JSON object per line).
std::vector<ExerciseEntry> list_exercises() {
    std::string output;
    if (run_program({SHADELAB_GRADER, "--list"}, output) != 0)
        throw InputError(ErrorCode::MissingFile, SHADELAB_GRADER,
                         "the grader did not run (build it: cmake --build build/default --target "
                         "shadelab_grader): " +
                             output);
    std::vector<ExerciseEntry> list;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        // {"name": "…", "starter": "…", "title_en": "…", "title_ja": "…", "points": 10}
        auto text = [&](const std::string& key) {
            const std::size_t at = line.find("\"" + key + "\": \"");
            if (at == std::string::npos) return std::string();
            const std::size_t start = at + key.size() + 5;
            return line.substr(start, line.find('"', start) - start);
        };
        ExerciseEntry e{text("name"), text("starter"), text("title_en"), text("title_ja"), 0.0};
        const std::size_t p = line.find("\"points\": ");
        if (p != std::string::npos) e.points = std::atof(line.c_str() + p + 10);
        if (!e.name.empty()) list.push_back(e);
    }
    return list;
}

const ExerciseEntry& find_entry(const std::vector<ExerciseEntry>& list, const std::string& name,
                                Lang lang) {
    for (const ExerciseEntry& e : list)
        if (e.name == name) return e;
    std::string names;
    for (const ExerciseEntry& e : list) names += (names.empty() ? "" : ", ") + e.name;
    throw InputError(
        ErrorCode::BadArgument, name,
        tr(lang, "no such exercise; the exercises are: ", "そのような演習はない。演習: ") + names);
}

void configure_exercises(const fs::path& dir, Lang lang) {
    if (!fs::is_regular_file(dir / "CMakeLists.txt"))
        throw InputError(ErrorCode::MissingFile, dir.string(),
                         tr(lang,
                            "has no CMakeLists.txt: start an exercise first, e.g. `shadelab "
                            "exercise start edge_I " +
                                dir.string() + "`",
                            "に CMakeLists.txt がない: まず演習を始める (例: `shadelab exercise "
                            "start edge_I " +
                                dir.string() + "`)"));
    const fs::path build = dir / "build";
    // Configure once (again only when the cache is missing): the package of this build.
    if (!fs::exists(build / "CMakeCache.txt")) {
        std::string output;
        if (run_program({"cmake", "-S", dir.string(), "-B", build.string(),
                         "-DShadeLabExercises_DIR=" + std::string(SHADELAB_EXERCISES_PACKAGE)},
                        output) != 0)
            throw InputError(ErrorCode::BadArgument, (dir / "CMakeLists.txt").string(),
                             tr(lang, "cmake could not configure the project:\n",
                                "cmake がプロジェクトを構成できなかった:\n") +
                                 last_lines(output, 30));
    }
}

ModuleBuild build_exercise_module(const fs::path& dir, const ExerciseEntry& e, Lang lang) {
    const fs::path build = dir / "build";
    const fs::path source = dir / e.starter;
    if (!fs::exists(source))
        return {{},
                tr(lang,
                   source.string() + " is missing: `shadelab exercise start " + e.name + " " +
                       dir.string() + "` copies the starter there",
                   source.string() + " がない: `shadelab exercise start " + e.name + " " +
                       dir.string() + "` でスターターをコピーする")};
    std::string output;
    // A new file needs the project's list of modules re-read: cmake . does it.
    if (run_program({"cmake", "--build", build.string(), "--target", e.name}, output) != 0) {
        std::string again;
        run_program({"cmake", build.string()}, again);
        output.clear();
        if (run_program({"cmake", "--build", build.string(), "--target", e.name}, output) != 0)
            return {{},
                    tr(lang, source.string() + " did not build; the compiler says:\n",
                       source.string() + " がビルドできなかった。コンパイラの出力:\n") +
                        last_lines(output, 40)};
    }
    return {build / "modules" / (e.name + ".so"), ""};
}

namespace {

using exercises::CheckResult;
using exercises::CheckStatus;
using exercises::ExerciseResult;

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
    const Lang lang = parse_lang(a.lang);
    const std::vector<ExerciseEntry> list = list_exercises();
    std::printf("%s\n", tr(lang, "The exercises (shadelab exercise start NAME [DIR]):",
                           "演習の一覧 (shadelab exercise start NAME [DIR]):")
                            .c_str());
    for (const ExerciseEntry& e : list) {
        const std::string title = tr(lang, e.title_en, e.title_ja);
        std::printf("  %-16s %3g  %s\n", e.name.c_str(), e.points, title.c_str());
    }
}

void run_start(const ExerciseArgs& a) {
    const Lang lang = parse_lang(a.lang);
    const std::vector<ExerciseEntry> list = list_exercises();
    const ExerciseEntry& e = find_entry(list, a.name, lang);
    const fs::path dir = a.dir;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw InputError(
            ErrorCode::BadArgument, dir.string(),
            tr(lang, "cannot create the directory: ", "ディレクトリを作れない: ") + ec.message());
    const fs::path starter = dir / e.starter;
    if (fs::exists(starter) && !a.force)
        throw InputError(
            ErrorCode::BadArgument, starter.string(),
            tr(lang,
               "already exists (your work?); kept as it is. Grade it with `shadelab "
               "grade " +
                   e.name + " --dir " + dir.string() + "`, or start over with --force",
               "すでにある (あなたの作業?) のでそのままにした。採点は `shadelab grade " + e.name +
                   " --dir " + dir.string() + "`、やり直すなら --force"));
    formats::write_output_file(starter, read_text(exercises_source() / e.name / e.starter));
    const fs::path project = dir / "CMakeLists.txt";
    if (!fs::exists(project))
        formats::write_output_file(project,
                                   read_text(exercises_source() / "student" / "CMakeLists.txt"));
    const fs::path ignore = dir / ".gitignore";
    if (!fs::exists(ignore)) formats::write_output_file(ignore, "build/\n");
    const std::string grade = "shadelab grade " + e.name + " --dir " + dir.string();
    std::printf("%s\n", tr(lang, "Started exercise " + e.name + ": " + e.title_en,
                           "演習 " + e.name + " を始めました: " + e.title_ja)
                            .c_str());
    std::printf(
        "%s\n",
        tr(lang, "  wrote " + starter.string() + " (and the project's " + project.string() + ")",
           "  " + starter.string() + " を書きました (プロジェクトの " + project.string() + " も)")
            .c_str());
    std::printf("%s\n",
                tr(lang,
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
    double time_limit = 10.0;
};

// One exercise's checks all at 0: its file did not build (or its module did not load).
ExerciseResult not_built(const ExerciseEntry& e, Lang lang, const std::string& why) {
    ExerciseResult r;
    r.exercise = e.name;
    r.title = tr(lang, e.title_en, e.title_ja);
    CheckResult c;
    c.name = tr(lang, "build", "ビルド");
    c.max_points = e.points;
    c.status = CheckStatus::NotBuilt;
    c.output = why;
    r.checks.push_back(c);
    return r;
}

void run_grade(const GradeArgs& a) {
    const Lang lang = parse_lang(a.lang);
    const fs::path dir = a.dir;
    if (!fs::is_regular_file(dir / "CMakeLists.txt")) configure_exercises(dir, lang);  // says why
    const std::vector<ExerciseEntry> list = list_exercises();
    std::vector<const ExerciseEntry*> chosen;
    for (const std::string& name : a.exercises) chosen.push_back(&find_entry(list, name, lang));
    if (chosen.empty()) {  // every exercise with its file in DIR
        for (const ExerciseEntry& e : list)
            if (fs::exists(dir / e.starter)) chosen.push_back(&e);
        if (chosen.empty())
            throw InputError(ErrorCode::MissingFile, dir.string(),
                             tr(lang, "holds no exercise file; `shadelab exercise list` shows them",
                                "に演習のファイルがない。`shadelab exercise list` で一覧"));
    }
    std::error_code ec;
    const std::string lang_name = lang == Lang::Japanese          ? "ja"
                                  : lang == Lang::JapaneseEnglish ? "ja+en"
                                                                  : "en";
    configure_exercises(dir, lang);
    std::vector<ExerciseResult> results;
    for (const ExerciseEntry* e : chosen) {
        const ModuleBuild built = build_exercise_module(dir, *e, lang);
        if (!built.error.empty()) {
            results.push_back(not_built(*e, lang, built.error));
            continue;
        }
        const fs::path& module = built.module;
        char limit[32];
        std::snprintf(limit, sizeof limit, "%g", a.time_limit);
        std::string json;
        std::vector<std::string> grader = {SHADELAB_GRADER, "--exercise",    e->name,
                                           "--module",      module.string(), "--lang",
                                           lang_name,       "--time-limit",  limit};
        if (!a.images.empty()) {
            fs::create_directories(a.images, ec);
            grader.insert(grader.end(), {"--images", a.images});
        }
        const int code = run_program(grader, json);
        try {
            if (code != 0) throw std::runtime_error(json);
            results.push_back(exercises::exercise_result_from_json(json));
        } catch (const std::exception& error) {
            results.push_back(not_built(*e, lang,
                                        tr(lang, "the grader could not load the module: ",
                                           "採点プログラムがモジュールを読み込めなかった: ") +
                                            error.what()));
        }
    }
    const std::string table =
        exercises::to_text(results, lang != Lang::English, lang != Lang::Japanese);
    if (a.format == "text") {
        if (a.out.empty()) {
            std::fwrite(table.data(), 1, table.size(), stdout);
        } else {
            formats::write_output_file(a.out, table);
        }
        return;
    }
    const bool gradescope = a.format == "gradescope";
    const std::string out = !a.out.empty() ? a.out : gradescope ? "results.json" : "results.xml";
    formats::write_output_file(out, gradescope ? exercises::to_gradescope_json(results)
                                               : exercises::to_junit_xml(results));
    std::fwrite(table.data(), 1, table.size(), stdout);
    std::printf("%s %s\n", tr(lang, "Wrote", "書き出し:").c_str(), out.c_str());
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
                    "text (a score table), gradescope (results.json) or junit (XML)")
        ->check(CLI::IsMember({"text", "gradescope", "junit"}));
    cmd->add_option("--out", args->out,
                    "Where to write (default: the terminal for text, results.json for gradescope, "
                    "results.xml for junit)");
    cmd->add_option("--images", args->images,
                    "Where a render that differs is written as a PNG: the reference, yours and the "
                    "differing pixels side by side");
    cmd->add_option("--time-limit", args->time_limit, "Seconds each check may run (default 10)")
        ->check(CLI::Range(0.1, 600.0));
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
