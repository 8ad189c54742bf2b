// The grader: `shadelab-grader --exercise NAME (--module FILE | --reference)` runs the checks
// (the exercise's Catch2 test cases) each in its own sandboxed process (sandbox.h) with a time
// limit, and prints the results as JSON (results.h). This process never loads the module:
// a first child loads it and checks its table (every graded entry given, in the module, not
// the reference's), then each check's child loads it again and runs the check. A check
// passes only on the verdict its child writes on a private channel (subprocess.h); one that
// dies on a signal, runs past the limit or ends without that verdict counts as failed with
// the reason; the grader goes on. The results are written after every child has ended.
// With --traces DIR it runs only the render checks (tagged kRenderCheckTag), each writing the
// reference's trace and the module's into DIR instead of comparing them (for `shadelab app
// --exercise`). --list writes the exercises as JSON lines (exercise_list.h).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <dlfcn.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "shadelab/formats/output_file.h"
#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/grader.h"
#include "shadelab/grading/module.h"
#include "shadelab/grading/results.h"
#include "shadelab/grading/sandbox.h"
#include "shadelab/grading/subprocess.h"

namespace {

using namespace shadelab;
using namespace shadelab::exercises;

// What the reporter writes: the check's feedback, sent on the verdict channel.
std::string& feedback() {
    static std::string text;
    return text;
}

// Writes every failed assertion of a check into feedback(): its messages (the suites put expected,
// got, where and the hint there), an unexpected exception's text, or the expression that failed.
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
        std::ostringstream text;
        if (threw)
            text << say("Your function threw an exception: ", "関数が例外を投げました: ")
                 << r.getMessage() << "\n";
        if (fatal)
            text << say("The check died: ", "チェックが異常終了しました: ") << r.getMessage()
                 << "\n";
        for (const Catch::MessageInfo& m : stats.infoMessages)
            if (!((threw || fatal) && m.message == r.getMessage())) text << m.message << "\n";
        if (!threw && !fatal && r.hasExpression())
            text << r.getExpressionInMacro() << " → " << r.getExpandedExpression() << "\n";
        feedback() += text.str();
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

constexpr std::size_t kMaxOutput = 16 * 1024;   // of what a check's process prints, kept
constexpr std::size_t kShownOutput = 4 * 1024;  // of that, shown with a failed check

// How the grader runs the student's code: which module, the limits, where it may write.
struct Grading {
    std::string module, variant;  // empty module: the reference
    const ExerciseInfo* info = nullptr;
    double time_limit = 10.0;
    std::size_t memory = std::size_t(1) << 30;
    std::string scratch;         // the checks' writable directory (made here)
    std::string images, traces;  // where the checks' pictures and traces end up
};

SubprocessOptions check_options(const Grading& g) {
    SubprocessOptions options;
    options.time_limit = g.time_limit;
    options.max_output = kMaxOutput;
    SandboxLimits& s = options.sandbox;
    s.enabled = true;
    s.cpu_seconds = g.time_limit + 1.0;
    s.memory = g.memory;
    s.file_size = std::size_t(64) << 20;
    s.no_processes = true;
    s.namespaces = true;
    s.private_files = true;
    s.drop_user = true;
    s.read_dir = SHADELAB_SOURCE_DIR;
    s.scratch = g.scratch;
    return options;
}

// A table entry by its name in StepFunctions, as an address (null: empty or no such entry).
const void* entry_of(const StepFunctions& t, const std::string& name) {
    const void* p = nullptr;
#define SHADELAB_ENTRY_(n) \
    if (name == #n) std::memcpy(&p, &t.n, sizeof p);
    SHADELAB_ENTRY_(face_normal)
    SHADELAB_ENTRY_(vertex_normal)
    SHADELAB_ENTRY_(diffuse)
    SHADELAB_ENTRY_(reflect)
    SHADELAB_ENTRY_(cos_n_alpha)
    SHADELAB_ENTRY_(specular)
    SHADELAB_ENTRY_(ambient)
    SHADELAB_ENTRY_(transmission)
    SHADELAB_ENTRY_(composite)
    SHADELAB_ENTRY_(edge_weights)
    SHADELAB_ENTRY_(edge_x)
    SHADELAB_ENTRY_(edge_I)
    SHADELAB_ENTRY_(span_weights)
    SHADELAB_ENTRY_(span_I)
    SHADELAB_ENTRY_(phong_normal)
#undef SHADELAB_ENTRY_
    return p;
}

// Only the exercise's own entries of `t`, the rest empty.
StepFunctions only_graded(const StepFunctions& t, const ExerciseInfo& info) {
    StepFunctions out{};
#define SHADELAB_KEEP_(n)                       \
    for (const std::string& f : info.functions) \
        if (f == #n) out.n = t.n;
    SHADELAB_KEEP_(face_normal)
    SHADELAB_KEEP_(vertex_normal)
    SHADELAB_KEEP_(diffuse)
    SHADELAB_KEEP_(reflect)
    SHADELAB_KEEP_(cos_n_alpha)
    SHADELAB_KEEP_(specular)
    SHADELAB_KEEP_(ambient)
    SHADELAB_KEEP_(transmission)
    SHADELAB_KEEP_(composite)
    SHADELAB_KEEP_(edge_weights)
    SHADELAB_KEEP_(edge_x)
    SHADELAB_KEEP_(edge_I)
    SHADELAB_KEEP_(span_weights)
    SHADELAB_KEEP_(span_I)
    SHADELAB_KEEP_(phong_normal)
#undef SHADELAB_KEEP_
    return out;
}

// In a sandboxed child: the module loaded and its table taken, each graded entry checked
// (given, a function of the module's own, not the reference's). `error` says what is wrong.
struct Loaded {
    StepFunctions table{};
    std::string error;
};
constexpr const char* kModuleCopy = "student-module.so";  // in the scratch directory

Loaded load_candidate(const Grading& g, const std::string& scratch) {
    Loaded l;
    if (g.module.empty()) {
        l.table = reference_steps();
        return l;
    }
    // The module's copy in the scratch directory: where the sandbox can read it whatever
    // its path outside (a directory under /tmp is hidden by the scratch there).
    const std::string copy = (std::filesystem::path(scratch) / kModuleCopy).string();
    void* handle = dlopen(copy.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        std::string why = dlerror();
        if (why.rfind(copy, 0) == 0) why.replace(0, copy.size(), g.module);
        l.error = say("Your module does not load: ", "モジュールを読み込めません: ") + why;
        return l;
    }
    using Entry = int (*)(int, const char*, const char*, StepFunctions*);
    void* symbol = dlsym(handle, "shadelab_exercise_module");
    if (!symbol) {
        l.error = g.module +
                  say(" has no shadelab_exercise_module", " に shadelab_exercise_module がない");
        return l;
    }
    Entry entry = nullptr;
    std::memcpy(&entry, &symbol, sizeof entry);
    const std::string& name = g.info->name;
    if (entry(SHADELAB_EXERCISE_ABI, name.c_str(), g.variant.c_str(), &l.table) != 0) {
        l.error = g.module + say(" has no exercise \"", " に演習 \"") + name + "\"" +
                  (g.variant.empty() ? "" : ", variant " + g.variant);
        return l;
    }
    Dl_info own{};
    dladdr(symbol, &own);
    for (const std::string& f : g.info->functions) {
        const void* p = entry_of(l.table, f);
        Dl_info where{};
        if (!p) {
            l.error += say("Your module gives no function for " + f +
                               " (its entry is empty): define the function the starter declares.",
                           f + " の関数がありません "
                               "(空のエントリ)。スターターが宣言する関数を定義してください。") +
                       "\n";
        } else if (p == entry_of(reference_steps(), f)) {
            l.error += say("Your " + f + " is the reference's own function: write the formula.",
                           f + " が参照解の関数そのものです。式を書いてください。") +
                       "\n";
        } else if (!dladdr(p, &where) || where.dli_fbase != own.dli_fbase) {
            l.error += say("Your " + f + " is not a function of your module (it points into ",
                           f + " があなたのモジュールの関数ではありません (") +
                       (where.dli_fname ? where.dli_fname : "?") + say(").", " を指す)。") + "\n";
        }
    }
    if (!l.error.empty()) l.error.pop_back();
    l.table = only_graded(l.table, *g.info);
    return l;
}

// The files a check's child left in the scratch directory moved to where they belong:
// pictures (.png) to --images, traces (.sltrace) to --traces. Only regular files.
void collect_outputs(const Grading& g) {
    if (g.scratch.empty()) return;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(g.scratch, ec)) {
        const std::filesystem::path p = e.path();
        const std::string ext = p.extension().string();
        const std::string& to = ext == ".png" ? g.images : ext == ".sltrace" ? g.traces : "";
        std::error_code ignored;
        if (p.filename() == kModuleCopy) continue;
        if (!to.empty() && e.is_regular_file(ignored) && !e.is_symlink(ignored))
            std::filesystem::copy_file(p, std::filesystem::path(to) / p.filename(),
                                       std::filesystem::copy_options::overwrite_existing, ignored);
        std::filesystem::remove_all(p, ignored);
    }
}

std::string limit_text(double seconds) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", seconds);
    return limit;
}

// What a check's process printed, to go with its feedback (bounded).
std::string printed(const SubprocessResult& run) {
    std::string out = run.output;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    if (out.empty()) return "";
    if (out.size() > kShownOutput || run.truncated) out = out.substr(0, kShownOutput) + "\n[…]";
    return "\n" + say("What your code printed:", "あなたのコードの出力:") + "\n" + out;
}

// The status of a child that gave no verdict: crashed, timed out or ended early (`what`
// names it in the message: a check, or the module's loading).
CheckResult without_verdict(const SubprocessResult& run, double time_limit, bool loading) {
    CheckResult result;
    const int status = run.wait_status;
    // A grader built with AddressSanitizer: its handler reports a SEGV and exits with 1.
    const bool asan_segv = WIFEXITED(status) && WEXITSTATUS(status) != 0 &&
                           run.output.find("ERROR: AddressSanitizer: SEGV") != std::string::npos;
    const bool cpu = WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU;
    const std::string when = loading
                                 ? say(" while your module was loaded (code that runs at load "
                                       "time: a global's constructor)",
                                       " (モジュールの読み込み中: 大域変数のコンストラクタなど)")
                                 : "";
    if (!run.started) {
        result.status = CheckStatus::Error;
        result.output = say("The grader could not start the check: ",
                            "採点プログラムがチェックを開始できませんでした: ") +
                        run.error;
    } else if (run.timed_out || cpu) {
        result.status = CheckStatus::TimedOut;
        result.output =
            say("The check ran longer than the time limit of ", "チェックが制限時間 ") +
            limit_text(time_limit) + say(" s and was stopped", " 秒を超えたので止めました") + when +
            say(": does your function loop forever?", "。関数が無限ループしていませんか?");
    } else if (run.cut_off || (WIFSIGNALED(status) && WTERMSIG(status) == SIGPIPE)) {
        result.status = CheckStatus::Crashed;
        result.output = say("Your code printed more than the grader reads (",
                            "コードの出力が採点プログラムの読む量 (") +
                        std::to_string(kMaxOutput / 1024) +
                        say(" KiB) and was stopped", " KiB) を超えたので止めました") + when + ".";
    } else if (WIFSIGNALED(status) || asan_segv) {
        result.status = CheckStatus::Crashed;
        result.output =
            say("The check crashed: ", "チェックがクラッシュしました: ") +
            (asan_segv ? "SIGSEGV (reported by AddressSanitizer)" : signal_text(WTERMSIG(status))) +
            when +
            say(". Look for an out-of-range index, a null pointer or endless recursion in "
                "your function.",
                "。関数の中の範囲外の添字、ヌルポインタ、終わらない再帰を探してください。");
    } else {
        result.status = CheckStatus::Error;
        result.output =
            say("The check ended without a verdict (exit status ",
                "チェックが判定なしで終了しました (終了ステータス ") +
            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" + when +
            say(": does your code call exit()? Only the grader's own verdict counts.",
                ": コードが exit() を呼んでいませんか? 採点プログラム自身の判定だけが有効です。");
        if (run.verdict_forged)
            result.output += "\n" + say("Something else was written where the verdict goes.",
                                        "判定の通り道に別のものが書かれました。");
    }
    result.output += printed(run);
    return result;
}

// Loads the module in a sandboxed child and checks its table: empty when it may be graded,
// else the check every check gets (its status and reason). `notes` gets what the sandbox gave.
std::optional<CheckResult> probe(const Grading& g, std::string& notes) {
    const SubprocessResult run = run_with_verdict(
        [&](const VerdictChannel& channel) {
            const Loaded l = load_candidate(g, channel.sandbox.scratch);
            write_verdict(channel,
                          l.error.empty() ? "ok\n" + channel.sandbox.notes : "refused\n" + l.error);
            return 0;
        },
        check_options(g));
    collect_outputs(g);
    if (!run.verdict_given || !run.exited() || run.exit_code() != 0)
        return without_verdict(run, g.time_limit, true);
    const std::size_t eol = run.verdict.find('\n');
    const std::string word = run.verdict.substr(0, eol);
    const std::string rest = eol == std::string::npos ? "" : run.verdict.substr(eol + 1);
    if (word == "ok") {
        notes = rest;
        return std::nullopt;
    }
    CheckResult refused;
    refused.status = CheckStatus::Error;
    refused.output = rest;
    return refused;
}

// Runs one check in a sandboxed child with the time limit. It passes only on the verdict
// the child writes on its channel after the check ran; its feedback travels there too.
CheckResult run_check(const Catch::TestCaseInfo& info, const Grading& g, const char* argv0) {
    CheckResult result;
    result.name = info.name;
    for (const std::string& tag : info.tags)  // "edge_I: hand-worked cases" → "hand-worked cases"
        if (result.name.rfind(tag + ": ", 0) == 0) result.name.erase(0, tag.size() + 2);
    result.id = result.name;
    result.name = check_name(result.name);
    result.max_points = points_of(info);
    // The child runs the one test case with the grading reporter writing into feedback().
    const std::string name = escaped_test_name(info.name);
    const SubprocessResult run = run_with_verdict(
        [&](const VerdictChannel& channel) {
            const Loaded l = load_candidate(g, channel.sandbox.scratch);
            if (!l.error.empty()) {
                write_verdict(channel, "refused\n" + l.error);
                return 0;
            }
            StepFunctions table = l.table;
            complete_steps(table);  // the entries not graded are the reference's
            set_candidate(table);
            const std::filesystem::path scratch = channel.sandbox.scratch;
            if (!g.traces.empty())
                set_trace_output((scratch / (g.info->name + "-")).string(), table);
            if (!g.images.empty()) set_image_prefix((scratch / (g.info->name + "-")).string());
            const char* args[] = {argv0, "--reporter", "shadelab-grade", name.c_str(), nullptr};
            Catch::Session session;
            int code = session.applyCommandLine(4, args);
            if (code == 0) code = session.run();
            // The pictures are named where they will be once moved out of the scratch directory.
            std::string text = feedback();
            const std::string from = (scratch / "").string(), to = g.images + "/";
            for (std::size_t at = 0;
                 !g.images.empty() && (at = text.find(from, at)) != std::string::npos;
                 at += to.size())
                text.replace(at, from.size(), to);
            write_verdict(channel, std::string(code == 0 ? "passed" : "failed") + "\n" + text);
            return 0;
        },
        check_options(g));
    collect_outputs(g);
    result.seconds = run.seconds;
    if (!run.verdict_given || run.timed_out || !run.exited() || run.exit_code() != 0) {
        CheckResult bad = without_verdict(run, g.time_limit, false);
        result.status = bad.status;
        result.output = bad.output;
        return result;
    }
    const std::size_t eol = run.verdict.find('\n');
    const std::string word = run.verdict.substr(0, eol);
    std::string text = eol == std::string::npos ? "" : run.verdict.substr(eol + 1);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    if (word == "passed") {
        result.status = CheckStatus::Passed;
        result.points = result.max_points;
    } else if (word == "failed") {
        result.status = CheckStatus::Failed;
        result.output =
            (text.empty() ? say("The check failed.", "チェックが失敗しました。") : text) +
            printed(run);
    } else {
        result.status = CheckStatus::Error;
        result.output = text;
    }
    return result;
}

int usage(const char* why) {
    std::fprintf(stderr,
                 "shadelab-grader: %s\n"
                 "usage: shadelab-grader --exercise NAME (--module FILE [--variant V] | "
                 "--reference)\n"
                 "                       [--time-limit SECONDS] [--memory-limit MIB]\n"
                 "                       [--lang ja|en|ja+en] [--out FILE]\n"
                 "                       [--images DIR] [--traces DIR] [--starter-unchanged]\n"
                 "       shadelab-grader --list\n",
                 why);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    // No process of the same user may read this one's memory or descriptors (/proc/PID/fd)
    // or attach to it: the results are this process's alone.
    prctl(PR_SET_DUMPABLE, 0);
    std::string exercise, module, variant, out, lang, images, traces;
    bool use_reference = false, list = false;
    double time_limit = 10.0, memory_mib = 1024.0;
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
        else if (a == "--memory-limit")
            memory_mib = std::atof(value().c_str());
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
        else if (a == "--starter-unchanged")
            set_starter_unchanged(true);
        else
            return usage(("unknown argument " + a).c_str());
    }
    set_lang(parse_language(lang).value_or(Language::English));
    if (list) {  // the exercises as JSON lines: name, starter, titles, points, checks
        for (const ExerciseInfo& e : shadelab::exercises::exercises()) {
            ExerciseEntry entry{e.name, e.starter, e.title_en, e.title_ja, 0.0, {}, e.functions};
            for (const Catch::TestCase& tc :
                 Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
                if (has_tag(tc, e.name)) {
                    entry.points += points_of(tc);
                    std::string id = tc.name;
                    if (id.rfind(e.name + ": ", 0) == 0) id.erase(0, e.name.size() + 2);
                    entry.checks.push_back({id, points_of(tc)});
                }
            std::printf("%s\n", to_json(entry).c_str());
        }
        return 0;
    }
    const ExerciseInfo* info = find_exercise(exercise);
    if (!info) return usage(("no exercise named \"" + exercise + "\"").c_str());
    if (use_reference == !module.empty()) return usage("give --module FILE or --reference");
    if (!(time_limit > 0.0)) return usage("--time-limit must be > 0");
    if (!(memory_mib > 0.0)) return usage("--memory-limit must be > 0 (MiB)");

    Grading g;
    g.module = module.empty() ? "" : std::filesystem::absolute(module).string();
    g.variant = variant;
    g.info = info;
    g.time_limit = time_limit;
    g.memory = std::size_t(memory_mib * 1024.0 * 1024.0);
    g.images = images;
    g.traces = traces;
    // The checks' scratch directory: the one place their files go (moved out after each).
    std::string scratch_template =
        (std::filesystem::temp_directory_path() / "shadelab-grade-XXXXXX").string();
    if (!mkdtemp(scratch_template.data())) {
        std::fprintf(stderr, "shadelab-grader: cannot make a scratch directory in %s\n",
                     std::filesystem::temp_directory_path().c_str());
        return 3;
    }
    g.scratch = scratch_template;
    if (geteuid() == 0 && chown(g.scratch.c_str(), sandbox_uid(), sandbox_uid()) != 0)
        std::fprintf(stderr, "shadelab-grader: cannot give %s to the sandbox's user\n",
                     g.scratch.c_str());
    if (!g.module.empty()) {
        std::error_code copied;
        std::filesystem::copy_file(g.module, std::filesystem::path(g.scratch) / kModuleCopy,
                                   copied);
        if (copied) {
            std::fprintf(stderr, "shadelab-grader: cannot read the module %s: %s\n",
                         g.module.c_str(), copied.message().c_str());
            std::filesystem::remove_all(g.scratch, copied);
            return 3;
        }
    }

    ExerciseResult result;
    result.exercise = info->name;
    result.title = say(info->title_en, info->title_ja);
    std::vector<const Catch::TestCase*> checks;
    for (const Catch::TestCase& tc : Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
        if (has_tag(tc, info->name) && (traces.empty() || has_tag(tc, kRenderCheckTag)))
            checks.push_back(&tc);
    // The module loaded once in a child of its own first: what its loading does (print, end
    // the process, hang) and a table that may not be graded count against every check.
    const std::optional<CheckResult> refused = probe(g, result.sandbox);
    for (const Catch::TestCase* tc : checks) {
        if (refused) {
            CheckResult c = *refused;
            c.id = tc->name.substr(tc->name.find(": ") + 2);
            c.name = check_name(c.id);
            c.max_points = points_of(*tc);
            result.checks.push_back(c);
        } else {
            result.checks.push_back(run_check(*tc, g, argv[0]));
        }
    }
    std::error_code ec;
    std::filesystem::remove_all(g.scratch, ec);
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
