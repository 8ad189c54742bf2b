// Configuring and building a student's exercise project with cmake (student_build.h).
#include "shadelab/grading/student_build.h"

#include <vector>

#include "shadelab/error.h"
#include "shadelab/grading/subprocess.h"

namespace shadelab::exercises {

namespace fs = std::filesystem;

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

void configure_exercises(const fs::path& dir, Language lang) {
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
        if (run_program({"cmake", "-S", dir.string(), "-B", build.string(),
                         "-DShadeLabExercises_DIR=" + std::string(SHADELAB_EXERCISES_PACKAGE)},
                        output) != 0)
            throw InputError(ErrorCode::BadArgument, (dir / "CMakeLists.txt").string(),
                             pick(lang, "cmake could not configure the project:\n",
                                  "cmake がプロジェクトを構成できなかった:\n") +
                                 last_lines(output, 30));
    }
}

ModuleBuild build_exercise_module(const fs::path& dir, const ExerciseEntry& e, Language lang) {
    const fs::path build = dir / "build";
    const fs::path source = dir / e.starter;
    if (!fs::exists(source))
        return {{},
                pick(lang,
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
                    pick(lang, source.string() + " did not build; the compiler says:\n",
                         source.string() + " がビルドできなかった。コンパイラの出力:\n") +
                        last_lines(output, 40)};
    }
    return {build / "modules" / (e.name + ".so"), ""};
}

}  // namespace shadelab::exercises
