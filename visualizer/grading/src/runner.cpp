// The grader: `shadelab-grader --exercise NAME (--module FILE | --reference)` runs the checks
// (the exercise's Catch2 test cases) each in its own process with a time limit, and prints
// the results as JSON (results.h). A check's process that dies on a signal, runs past the
// limit or exits without a verdict counts as failed with the reason; the grader goes on.
// With --traces DIR it runs only the render checks (tagged kRenderCheckTag), each writing the
// reference's trace and the module's into DIR instead of comparing them (for `shadelab app
// --exercise`). --list writes the exercises as JSON lines (exercise_list.h).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <dlfcn.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/formats/output_file.h"
#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/grader.h"
#include "shadelab/grading/module.h"
#include "shadelab/grading/results.h"
#include "shadelab/grading/subprocess.h"

namespace {

using namespace shadelab;
using namespace shadelab::exercises;

// Writes every failed assertion of a check: its messages (the suites put expected, got,
// where and the hint there), an unexpected exception's text, or the expression that failed.
struct GradeReporter : Catch::StreamingReporterBase<GradeReporter> {
    using StreamingReporterBase::StreamingReporterBase;
    static std::string getDescription() { return "ShadeLab grading feedback"; }
    void assertionStarting(Catch::AssertionInfo const&) override {}
    bool assertionEnded(Catch::AssertionStats const& stats) override {
        const Catch::AssertionResult& r = stats.assertionResult;
        if (r.isOk()) return true;
        // The assertion's own message is the last of infoMessages (Catch copies it there).
        const bool threw = r.getResultType() == Catch::ResultWas::ThrewException;
        const bool fatal = r.getResultType() == Catch::ResultWas::FatalErrorCondition;
        if (threw)
            stream << say("Your function threw an exception: ", "関数が例外を投げました: ")
                   << r.getMessage() << "\n";
        if (fatal)
            stream << say("The check died: ", "チェックが異常終了しました: ") << r.getMessage()
                   << "\n";
        for (const Catch::MessageInfo& m : stats.infoMessages)
            if (!((threw || fatal) && m.message == r.getMessage())) stream << m.message << "\n";
        if (!threw && !fatal && r.hasExpression())
            stream << r.getExpressionInMacro() << " → " << r.getExpandedExpression() << "\n";
        stream.flush();
        return true;
    }
};

}  // namespace

CATCH_REGISTER_REPORTER("shadelab-grade", GradeReporter)

namespace {

std::string escaped_test_name(const std::string& name) {
    std::string out;
    for (char c : name) {
        if (std::strchr("\\,[]*\"~", c)) out += '\\';
        out += c;
    }
    return out;
}

double points_of(const Catch::TestCaseInfo& info) {
    for (const std::string& tag : info.tags)
        if (tag.rfind("points=", 0) == 0) return std::atof(tag.c_str() + 7);
    return 1.0;
}

bool has_tag(const Catch::TestCaseInfo& info, const std::string& wanted) {
    for (const std::string& tag : info.tags)
        if (tag == wanted) return true;
    return false;
}

std::string signal_text(int sig) {
    const char* name = sig == SIGSEGV   ? "SIGSEGV"
                       : sig == SIGFPE  ? "SIGFPE"
                       : sig == SIGABRT ? "SIGABRT"
                       : sig == SIGBUS  ? "SIGBUS"
                       : sig == SIGILL  ? "SIGILL"
                       : sig == SIGKILL ? "SIGKILL"
                                        : nullptr;
    std::string s = name ? name : "signal " + std::to_string(sig);
    return s + " (" + strsignal(sig) + ")";
}

// A check's name in the grader's language: the suites name their checks in English with
// four kinds of beginning, each with its Japanese.
std::string check_name(const std::string& en) {
    std::string ja = en;
    const std::string inside = "inside the rasterizer";
    if (en == "hand-worked cases") {
        ja = "手計算の例";
    } else if (en == "edge cases") {
        ja = "境界の場合";
    } else if (en.find(" generated cases") != std::string::npos) {
        ja = en.substr(0, en.find(' ')) + " 個の生成した例 (参照解と比較)";
    } else if (en.rfind(inside, 0) == 0) {
        ja = "ラスタライザの中で (" + en.substr(inside.size() + 1) + ")";
    }
    std::string name = say(en, ja);
    for (char& c : name)
        if (c == '\n') c = ' ';
    return name;
}

constexpr std::size_t kMaxOutput = 16 * 1024;  // of a check's feedback, kept

// Runs one check in a child process with the time limit; its feedback is what the child
// writes, at most kMaxOutput bytes of it.
CheckResult run_check(const Catch::TestCaseInfo& info, double time_limit, const char* argv0) {
    CheckResult result;
    result.name = info.name;
    for (const std::string& tag : info.tags)  // "edge_I: hand-worked cases" → "hand-worked cases"
        if (result.name.rfind(tag + ": ", 0) == 0) result.name.erase(0, tag.size() + 2);
    result.name = check_name(result.name);
    result.max_points = points_of(info);
    // The child runs the one test case with the grading reporter writing into the pipe.
    const std::string name = escaped_test_name(info.name);
    SubprocessOptions options;
    options.time_limit = time_limit;
    options.max_output = kMaxOutput;
    const SubprocessResult run = run_in_subprocess(
        [&] {
            const char* args[] = {argv0, "--reporter", "shadelab-grade", name.c_str(), nullptr};
            Catch::Session session;
            int code = session.applyCommandLine(4, args);
            if (code == 0) code = session.run();
            return code == 0 ? 0 : 1;
        },
        options);
    if (!run.started) {
        result.output = run.error;
        return result;
    }
    const int status = run.wait_status;
    const bool timed_out = run.timed_out;
    result.seconds = run.seconds;
    std::string output = run.output;
    if (run.truncated) output += "\n[…]";
    while (!output.empty() && output.back() == '\n') output.pop_back();
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", time_limit);
    // A grader built with AddressSanitizer: its handler reports a SEGV and exits with 1.
    const bool asan_segv = WIFEXITED(status) && WEXITSTATUS(status) != 0 &&
                           output.find("ERROR: AddressSanitizer: SEGV") != std::string::npos;
    if (timed_out) {
        result.status = CheckStatus::TimedOut;
        output = say("The check ran longer than the time limit of ", "チェックが制限時間 ") +
                 limit +
                 say(" s and was stopped: does your function loop forever?",
                     " 秒を超えたので止めました。関数が無限ループしていませんか?") +
                 (output.empty() ? "" : "\n" + output);
    } else if (WIFSIGNALED(status) || asan_segv) {
        result.status = CheckStatus::Crashed;
        output =
            say("The check crashed: ", "チェックがクラッシュしました: ") +
            (asan_segv ? "SIGSEGV (reported by AddressSanitizer)" : signal_text(WTERMSIG(status))) +
            say(". Look for an out-of-range index, a null pointer or endless recursion in "
                "your function.",
                "。関数の中の範囲外の添字、ヌルポインタ、終わらない再帰を探してください。") +
            (output.empty() ? "" : "\n" + output);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        result.status = CheckStatus::Passed;
        result.points = result.max_points;
        output.clear();
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 1 && !output.empty()) {
        result.status = CheckStatus::Failed;
    } else {
        result.status = CheckStatus::Error;
        output = say("The check ended without a verdict (exit status ",
                     "チェックが判定なしで終了しました (終了ステータス ") +
                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                 say("): does your function call exit()?", "): 関数が exit() を呼んでいませんか?") +
                 (output.empty() ? "" : "\n" + output);
    }
    result.output = output;
    return result;
}

int usage(const char* why) {
    std::fprintf(stderr,
                 "shadelab-grader: %s\n"
                 "usage: shadelab-grader --exercise NAME (--module FILE [--variant V] | "
                 "--reference)\n"
                 "                       [--time-limit SECONDS] [--lang ja|en|ja+en] [--out FILE]\n"
                 "                       [--images DIR] [--traces DIR]\n"
                 "       shadelab-grader --list\n",
                 why);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string exercise, module, variant, out, lang, images, traces;
    bool use_reference = false, list = false;
    double time_limit = 10.0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--exercise")
            exercise = value();
        else if (a == "--module")
            module = value();
        else if (a == "--variant")
            variant = value();
        else if (a == "--reference")
            use_reference = true;
        else if (a == "--time-limit")
            time_limit = std::atof(value().c_str());
        else if (a == "--lang")
            lang = value();
        else if (a == "--out")
            out = value();
        else if (a == "--images")
            images = value();
        else if (a == "--traces")
            traces = value();
        else if (a == "--list")
            list = true;
        else
            return usage(("unknown argument " + a).c_str());
    }
    set_lang(parse_language(lang).value_or(Language::English));
    if (list) {  // the exercises as JSON lines: name, starter, titles, points
        for (const ExerciseInfo& e : shadelab::exercises::exercises()) {
            ExerciseEntry entry{e.name, e.starter, e.title_en, e.title_ja, 0.0};
            for (const Catch::TestCase& tc :
                 Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
                if (has_tag(tc, e.name)) entry.points += points_of(tc);
            std::printf("%s\n", to_json(entry).c_str());
        }
        return 0;
    }
    const ExerciseInfo* info = find_exercise(exercise);
    if (!info) return usage(("no exercise named \"" + exercise + "\"").c_str());
    if (use_reference == !module.empty()) return usage("give --module FILE or --reference");
    if (!(time_limit > 0.0)) return usage("--time-limit must be > 0");

    StepFunctions table{};
    if (use_reference) {
        // The reference's entries for this exercise: every entry the suites call.
        table = reference_steps();
    } else {
        void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            std::fprintf(stderr, "shadelab-grader: %s\n", dlerror());
            return 3;
        }
        using Entry = int (*)(int, const char*, const char*, StepFunctions*);
        const auto entry = reinterpret_cast<Entry>(dlsym(handle, "shadelab_exercise_module"));
        if (!entry) {
            std::fprintf(stderr, "shadelab-grader: %s has no shadelab_exercise_module\n",
                         module.c_str());
            return 3;
        }
        if (entry(SHADELAB_EXERCISE_ABI, exercise.c_str(), variant.c_str(), &table) != 0) {
            std::fprintf(stderr, "shadelab-grader: %s has no exercise \"%s\"%s%s\n", module.c_str(),
                         exercise.c_str(), variant.empty() ? "" : ", variant ", variant.c_str());
            return 3;
        }
    }
    complete_steps(table);  // an entry the module leaves empty is the reference's
    set_candidate(table);
    // --traces: only the render checks, each writing its reference and student traces.
    if (!traces.empty())
        set_trace_output((std::filesystem::path(traces) / (exercise + "-")).string(), table);
    if (!images.empty())
        set_image_prefix((std::filesystem::path(images) / (exercise + "-")).string());

    ExerciseResult result;
    result.exercise = info->name;
    result.title = say(info->title_en, info->title_ja);
    for (const Catch::TestCase& tc : Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
        if (has_tag(tc, info->name) && (traces.empty() || has_tag(tc, kRenderCheckTag)))
            result.checks.push_back(run_check(tc, time_limit, argv[0]));
    const std::string json = to_json(result);
    if (out.empty()) {
        std::fwrite(json.data(), 1, json.size(), stdout);
    } else {
        try {
            formats::write_output_file(out, json);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "shadelab-grader: %s\n", e.what());
            return 3;
        }
    }
    return 0;
}
