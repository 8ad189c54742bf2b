// The project's own files from any working directory (project_files.h).
#include "shadelab/formats/project_files.h"

namespace shadelab::formats {

namespace fs = std::filesystem;

const fs::path& project_dir() {
    static const fs::path dir = SHADELAB_SOURCE_DIR;
    return dir;
}

std::string resolve_input_path(const std::string& given, const fs::path& project) {
    std::error_code ec;
    // The lessons, the test data the docs name and the preset's build (a module the docs name).
    const bool ours = given.rfind("lessons/", 0) == 0 || given.rfind("tests/", 0) == 0 ||
                      given.rfind("build/", 0) == 0;
    if (!ours || fs::exists(given, ec)) return given;
    const fs::path found = project / given;
    return fs::is_regular_file(found, ec) ? found.string() : given;
}

std::string resolve_input_path(const std::string& given) {
    return resolve_input_path(given, project_dir());
}

fs::path lessons_folder(const std::string& name) {
    const fs::path here = fs::path("lessons") / name;
    std::error_code ec;
    if (fs::is_directory(here, ec)) return fs::absolute(here, ec);
    const fs::path project = project_dir() / "lessons" / name;
    if (fs::is_directory(project, ec)) return project;
    return fs::current_path(ec);  // neither (an installed copy, the browser's files)
}

}  // namespace shadelab::formats
