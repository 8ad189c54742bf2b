// Configuring and building a student's exercise project with cmake (student_build.h).
#include "shadelab/grading/student_build.h"

#include <cstdio>
#include <vector>

#include "shadelab/error.h"
#include "shadelab/grading/source_check.h"
#include "shadelab/grading/subprocess.h"

namespace shadelab::exercises {

namespace fs = std::filesystem;

namespace {

// cmake run with a time limit in a sandbox of its own (no network; limits on memory, file
// size; every process it starts ended with it); its standard input is /dev/null.
int run_build_step(const std::vector<std::string>& args, std::string& output, double time_limit,
                   bool& timed_out) {
    SubprocessOptions options;
    options.time_limit = time_limit;
    options.max_output = std::size_t(1) << 20;
    options.sandbox.enabled = true;
    options.sandbox.cpu_seconds = time_limit;  // each process's own
    options.sandbox.memory = std::size_t(4) << 30;
    options.sandbox.file_size = std::size_t(512) << 20;
    options.sandbox.namespaces = true;
    const SubprocessResult run = run_subprocess(args, options);
    output += run.output;
    if (run.truncated) output += "\n[…]\n";
    timed_out = run.timed_out;
    return run.shell_status();
}

std::string seconds_text(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", s);
    return buffer;
}

}  // namespace

std::string first_errors(const std::string& text, int count) {
    // The first line that reports an error: ": error:", ": fatal error:", then any "error".
    std::size_t at = std::string::npos;
    for (const char* mark : {": error:", ": fatal error:", "error"}) {
        const std::size_t found = text.find(mark);
        if (found != std::string::npos && (at == std::string::npos || found < at)) {
            at = found;
            if (std::string(mark) != "error") break;
        }
    }
    if (at == std::string::npos) return last_lines(text, count);
    std::size_t begin = text.rfind('\n', at);
    begin = begin == std::string::npos ? 0 : begin + 1;
    // The compiler's "In function …" line just before, when there is one.
    if (begin > 1) {
        const std::size_t previous = text.rfind('\n', begin - 2);
        const std::size_t p = previous == std::string::npos ? 0 : previous + 1;
        if (text.substr(p, begin - p).find(": In ") != std::string::npos) begin = p;
    }
    std::size_t end = begin;
    for (int k = 0; k < count && end != std::string::npos && end < text.size(); ++k) {
        end = text.find('\n', end);
        if (end != std::string::npos) ++end;
    }
    return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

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

void configure_exercises(const fs::path& dir, Language lang, double time_limit) {
    if (!fs::is_regular_file(dir / "CMakeLists.txt"))
        throw InputError(ErrorCode::MissingFile, dir.string(),
                         pick(lang,
                              "has no CMakeLists.txt: start an exercise first, e.g. `shadelab "
                              "exercise start edge_I " +
                                  dir.string() + "`",
                              "に CMakeLists.txt がない: まず演習を始める (例: `shadelab "
                              "exercise start edge_I " +
                                  dir.string() + "`)"));
    const fs::path build = dir / "build";
    // Configure once (again only when the cache is missing): the package of this build.
    if (!fs::exists(build / "CMakeCache.txt")) {
        std::string output;
        bool timed_out = false;
        if (run_build_step({"cmake", "-S", dir.string(), "-B", build.string(),
                            "-DShadeLabExercises_DIR=" + std::string(SHADELAB_EXERCISES_PACKAGE)},
                           output, time_limit, timed_out) != 0)
            throw InputError(
                ErrorCode::BadArgument, (dir / "CMakeLists.txt").string(),
                (timed_out ? pick(lang,
                                  "cmake ran past the time limit of " + seconds_text(time_limit) +
                                      " s:\n",
                                  "cmake が制限時間 " + seconds_text(time_limit) + " 秒を超えた:\n")
                           : pick(lang, "cmake could not configure the project:\n",
                                  "cmake がプロジェクトを構成できなかった:\n")) +
                    first_errors(output, 30));
    }
}

ModuleBuild build_exercise_module(const fs::path& dir, const ExerciseEntry& e, Language lang,
                                  double time_limit) {
    const fs::path build = dir / "build";
    const fs::path source = dir / e.starter;
    if (!fs::exists(source))
        return {{},
                pick(lang,
                     source.string() + " is missing: `shadelab exercise start " + e.name + " " +
                         dir.string() + "` copies the starter there",
                     source.string() + " がない: `shadelab exercise start " + e.name + " " +
                         dir.string() + "` でスターターをコピーする")};
    const std::string refused = refused_source(source, e, lang);
    if (!refused.empty()) return {{}, refused};
    std::string output;
    bool timed_out = false;
    // A new file needs the project's list of modules re-read: cmake . does it.
    if (run_build_step({"cmake", "--build", build.string(), "--target", e.name}, output, time_limit,
                       timed_out) != 0 &&
        !timed_out) {
        std::string again;
        run_build_step({"cmake", build.string()}, again, time_limit, timed_out);
        output.clear();
        if (!timed_out &&
            run_build_step({"cmake", "--build", build.string(), "--target", e.name}, output,
                           time_limit, timed_out) != 0 &&
            !timed_out)
            return {{},
                    pick(lang, source.string() + " did not build; the compiler says:\n",
                         source.string() + " がビルドできなかった。コンパイラの出力:\n") +
                        first_errors(output, 40)};
    }
    if (timed_out)
        return {{},
                pick(lang,
                     source.string() + " did not build within the time limit of " +
                         seconds_text(time_limit) +
                         " s (does it #include something that never ends, such as /dev/stdin?)",
                     source.string() + " のビルドが制限時間 " + seconds_text(time_limit) +
                         " 秒以内に終わらなかった (/dev/stdin など終わらないものを #include "
                         "していませんか?)")};
    return {build / "modules" / (e.name + ".so"), ""};
}

}  // namespace shadelab::exercises
