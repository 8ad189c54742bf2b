// `shadelab lesson list|check|show|answer`: the lessons on the command line, for a student
// without a display and for a lecturer checking a new lesson (docs/lesson-format.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/course/concealment.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/progress.h"
#include "shadelab/course/question.h"
#include "shadelab/course/step_text.h"
#include "shadelab/error.h"
#include "shadelab/formats/image_file.h"
#include "shadelab/formats/input_files.h"

namespace shadelab::cli {

namespace {

namespace fs = std::filesystem;

struct LessonArgs {
    std::vector<std::string> files;
    std::string file;
    std::string dir;
    int step = 0;  // 1-based; 0: every step (show)
    std::string answer;
    std::uint64_t attempt = 0;
    bool attempt_given = false;  // --attempt was on the command line (0 included)
    std::string image;
    int precision = 3;
    std::string lang;
    bool answers = false;  // show: the asked value and the whole derivation, as after Check
};

std::optional<std::uint64_t> given_attempt(const LessonArgs& a) {
    return a.attempt_given ? std::optional<std::uint64_t>(a.attempt) : std::nullopt;
}

void print(const std::string& text, const std::string& indent = "") {
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line =
            text.substr(start, end == std::string::npos ? std::string::npos : end - start);
        std::printf("%s%s\n", indent.c_str(), line.c_str());
        if (end == std::string::npos) break;
        start = end + 1;
    }
}

std::size_t step_index(const course::Lesson& lesson, int step, Language l) {
    if (step < 1 || std::size_t(step) > lesson.steps.size())
        throw InputError(
            ErrorCode::BadArgument, "--step",
            pick(l,
                 "step " + std::to_string(step) + " does not exist; the lesson has steps 1.." +
                     std::to_string(lesson.steps.size()),
                 "ステップ " + std::to_string(step) + " はない; このレッスンのステップは 1.." +
                     std::to_string(lesson.steps.size())));
    return std::size_t(step - 1);
}

// The path-traced image of a step that shows the rendering equation: beside --image.
fs::path path_trace_image(const std::string& image) {
    const fs::path p(image);
    return p.parent_path() / (p.stem().string() + "-pathtrace" + p.extension().string());
}

void show_step(const course::Lesson& lesson, std::size_t k, const LessonArgs& a, bool detail) {
    course::StepTextOptions o;
    o.language = chosen_language(a.lang);
    o.precision = a.precision;
    o.attempt = a.attempt;
    o.answers = a.answers;
    o.detail = detail;
    const course::StepText text = course::step_text(lesson, k, o);
    if (detail && !a.image.empty()) formats::write_png(a.image, text.image);
    if (text.path_trace && !a.image.empty())
        formats::write_png(path_trace_image(a.image), text.path_trace->image);
    for (const std::string& line : text.lines) std::printf("%s\n", line.c_str());
}

// The student's progress (progress.h): read, changed, written back. A progress file that
// cannot be read or written is said on stderr and otherwise left alone: the lesson goes on.
// Whether there is a progress file at all; when there is none (no HOME), said once.
bool progress_kept() {
    if (!course::progress_file().empty()) return true;
    static bool said = false;
    if (!said) std::fprintf(stderr, "shadelab: %s\n", course::progress_not_kept().c_str());
    said = true;
    return false;
}
course::Progress load_progress() {
    if (!progress_kept()) return {};
    try {
        return course::read_progress(course::progress_file());
    } catch (const InputError& e) {
        std::fprintf(stderr, "shadelab: progress not read: %s\n", e.what());
        return {};
    }
}
// `attempt`: the attempt an explicit --attempt posed the step's question with. For a question
// that draws random parameters it is kept as the lesson panel keeps its New numbers, so both
// come back to the same numbers; without --attempt the kept attempt is left as it is.
void save_progress(const course::Lesson& lesson, std::size_t step, bool correct,
                   std::optional<std::uint64_t> attempt) {
    if (!progress_kept()) return;
    const fs::path file = course::progress_file();
    try {
        // Under the file's lock, on what it holds now: another run's answers stay.
        course::update_progress(file, lesson.id, [&](course::Progress& p) {
            course::record(p, lesson, step, correct);
            const auto& question = lesson.steps[step].question;
            if (attempt && question && question->random)
                course::record_attempt(p, lesson, step, *attempt);
        });
    } catch (const InputError& e) {
        std::fprintf(stderr, "shadelab: progress not saved: %s\n", e.what());
    }
}

fs::path default_lesson_dir(const std::string& given) {
    if (!given.empty()) return given;
    std::error_code ec;
    if (fs::is_directory("lessons/lessons", ec)) return "lessons/lessons";
    return fs::path(SHADELAB_SOURCE_DIR) / "lessons" / "lessons";
}

void run_list(const LessonArgs& a) {
    const Language l = chosen_language(a.lang);
    const fs::path dir = default_lesson_dir(a.dir);
    const auto files = course::list_lessons(dir);
    if (files.empty())
        throw InputError(
            ErrorCode::MissingFile, dir.string(),
            pick(l, "no lesson files (*.json) here", "レッスンファイル (*.json) がない"));
    const course::Progress progress = load_progress();
    for (const fs::path& f : files) {
        const course::Lesson lesson = course::load_lesson(f, false);
        const std::string shown = fs::exists("lessons/lessons") || !a.dir.empty()
                                      ? f.string()
                                      : "lessons/lessons/" + f.filename().string();
        std::printf("%-44s %-6s %s (%zu %s, %s %s)\n", shown.c_str(), lesson.section.c_str(),
                    pick(first_language(l), lesson.title).c_str(), lesson.steps.size(),
                    pick(l, "steps", "ステップ").c_str(), course::summary(progress, lesson).c_str(),
                    pick(l, "answered", "正解").c_str());
    }
}

void run_check(const LessonArgs& a) {
    const Language l = chosen_language(a.lang);
    for (const std::string& file : a.files) {
        const course::Lesson lesson = course::load_lesson(file);
        course::check_answers_hidden(lesson);
        std::size_t questions = 0;
        for (const auto& s : lesson.steps) questions += s.question.has_value();
        std::printf(
            "%s: %s\n", file.c_str(),
            pick(l,
                 "ok, " + std::to_string(lesson.steps.size()) + " steps, " +
                     std::to_string(questions) + " questions, every reference found in the trace",
                 "OK: ステップ " + std::to_string(lesson.steps.size()) + ", 問題 " +
                     std::to_string(questions) + ", すべての参照がトレースにある")
                .c_str());
    }
}

// --image (and the path-traced image beside it) may replace no file the command reads: the
// lesson, its scene and the scene's OBJ files (noted when the lesson was loaded, input_files.h),
// nor the student's progress file.
void refuse_overwriting_inputs(const LessonArgs& a) {
    if (a.image.empty()) return;
    formats::note_input(course::progress_file(), "the progress file");
    formats::refuse_overwriting_input(a.image, "--image");
    formats::refuse_overwriting_input(path_trace_image(a.image), "--image");
}

void run_show(const LessonArgs& a) {
    formats::note_input(a.file, "the lesson file");
    const course::Lesson lesson = course::load_lesson(a.file);
    const Language l = chosen_language(a.lang);
    if (a.step > 0) {
        const std::size_t k = step_index(lesson, a.step, l);
        refuse_overwriting_inputs(a);
        show_step(lesson, k, a, true);
        save_progress(lesson, k, false, given_attempt(a));
        return;
    }
    std::printf("%s  %s\n", lesson.section.c_str(), pick(l, lesson.title).c_str());
    if (!lesson.summary.en.empty()) print(pick(l, lesson.summary), "  ");
    std::printf("\n");
    const course::Progress progress = load_progress();
    const auto mine = progress.lessons.find(lesson.id);
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        show_step(lesson, k, a, false);
        const bool done = mine != progress.lessons.end() && mine->second.answered.count(k) > 0;
        if (lesson.steps[k].question)
            std::printf("  %s\n",
                        done
                            ? pick(l, "(question answered right)", "（問題: 正解済み）").c_str()
                            : pick(l, "(a question: --step " + std::to_string(k + 1) + " shows it)",
                                   "（問題あり: --step " + std::to_string(k + 1) + " で表示）")
                                  .c_str());
        std::printf("\n");
    }
}

void run_answer(const LessonArgs& a) {
    const Language l = chosen_language(a.lang);
    const course::Lesson lesson = course::load_lesson(a.file);
    const std::size_t k = step_index(lesson, a.step, l);
    if (!lesson.steps[k].question)
        throw InputError(ErrorCode::BadArgument, "--step",
                         pick(l, "step " + std::to_string(a.step) + " asks no question",
                              "ステップ " + std::to_string(a.step) + " には問題がない"));
    const course::QuestionInstance q = course::pose(lesson, k, a.attempt);
    print(pick(l, q.prompt));
    const course::Feedback f = course::grade(q, a.answer, l);
    for (const std::string& line : f.lines) print(line);
    save_progress(lesson, k, f.correct, given_attempt(a));
    std::fflush(stdout);
    if (!f.correct) std::exit(3);  // a wrong answer: not an error, but scripts can tell
}

}  // namespace

void add_lesson_command(CLI::App& app) {
    CLI::App* lesson =
        app.add_subcommand("lesson", "Lessons: list, check, show a step, answer a question");
    lesson->require_subcommand(1);

    auto list = std::make_shared<LessonArgs>();
    CLI::App* li = lesson->add_subcommand("list", "List the lessons (lessons/lessons/*.json)");
    li->add_option("--dir", list->dir, "Directory of lesson files");
    add_lang_option(li, list->lang);
    li->callback([list] { run_list(*list); });

    auto check = std::make_shared<LessonArgs>();
    CLI::App* c =
        lesson->add_subcommand("check", "Load lessons and check every step against the trace");
    c->add_option("file", check->files, "Lesson files")->required();
    add_lang_option(c, check->lang);
    c->callback([check] { run_check(*check); });

    auto show = std::make_shared<LessonArgs>();
    CLI::App* s = lesson->add_subcommand(
        "show", "Print a lesson's narration, or one step with its derivation");
    s->add_option("file", show->file, "Lesson file")->required();
    s->add_option("--step", show->step,
                  "Step number (1-based): its narration, derivation, question")
        ->check(CLI::Range(1, 100000));
    CLI::Option* show_attempt = s->add_option(
        "--attempt", show->attempt, "Practise: draw the question's random parameters anew");
    s->add_option("--image", show->image, "With --step: write the step's render to this PNG");
    s->add_option("--precision", show->precision, "Decimals (default 3)")->check(CLI::Range(1, 9));
    s->add_flag("--answers", show->answers,
                "With --step: show the answer and what gives it (hidden while a question is open)");
    add_lang_option(s, show->lang);
    s->callback([show, show_attempt] {
        show->attempt_given = show_attempt->count() > 0;
        run_show(*show);
    });

    auto answer = std::make_shared<LessonArgs>();
    CLI::App* a = lesson->add_subcommand(
        "answer",
        "Answer a step's question: a number, a choice's id, or a pixel x,y (exit 3 if wrong)");
    a->add_option("file", answer->file, "Lesson file")->required();
    a->add_option("--step", answer->step, "Step number (1-based)")
        ->required()
        ->check(CLI::Range(1, 100000));
    a->add_option("answer", answer->answer, "The answer")->required();
    CLI::Option* answer_attempt = a->add_option(
        "--attempt", answer->attempt, "The attempt the question was drawn with (default 0)");
    add_lang_option(a, answer->lang);
    a->callback([answer, answer_attempt] {
        answer->attempt_given = answer_attempt->count() > 0;
        run_answer(*answer);
    });
}

}  // namespace shadelab::cli
