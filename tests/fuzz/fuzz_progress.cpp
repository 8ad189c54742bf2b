// libFuzzer target: the student's progress file through parse_progress (what read_progress
// calls once the file is read). A document it accepts is then written into a file of its own
// and updated by update_progress, as `lesson answer` does: the update must succeed or refuse
// with a located error, and every other lesson must read back exactly as it was.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "fuzz_common.h"
#include "shadelab/course/progress.h"

namespace {

namespace fs = std::filesystem;
using shadelab::course::LessonProgress;
using shadelab::course::Progress;

// A directory of this process's own under $TMPDIR (or /tmp), removed at exit.
struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::error_code ec;
        fs::path base = fs::temp_directory_path(ec);
        if (ec) base = "/tmp";
        std::string name = (base / "shadelab-fuzz-progress-XXXXXX").string();
        if (::mkdtemp(name.data()) == nullptr) {
            std::perror("fuzz_progress: mkdtemp");
            std::abort();
        }
        path = name;
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

bool same(const LessonProgress& a, const LessonProgress& b) {
    return a.step == b.step && a.answered == b.answered && a.attempts == b.attempts;
}

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "fuzz_progress: %s\n", what.c_str());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ScratchDir scratch;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Progress read;
    try {
        read = shadelab::course::parse_progress(text, shadelab::fuzz::kLabel);
    } catch (const shadelab::InputError& e) {
        shadelab::fuzz::check_error(e);
        return 0;
    }

    // The accepted document, updated as a writer updates it.
    const fs::path file = scratch.path / shadelab::fuzz::kLabel;
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(text.data(), std::streamsize(text.size()));
        if (!out) finding("cannot write " + file.string());
    }
    const std::string id = "fuzz_lesson";
    Progress after;
    try {
        after = shadelab::course::update_progress(file, id, [&](Progress& p) {
            LessonProgress& l = p.lessons[id];
            l.step = 3;
            l.answered.insert(1);
        });
    } catch (const shadelab::InputError& e) {
        // Refused (e.g. the document grew past the limit): located, and the file kept.
        if (std::string(e.what()).find(file.string()) == std::string::npos)
            finding(std::string("update refused without naming the file: ") + e.what());
        return 0;
    }
    const Progress again = shadelab::course::read_progress(file);
    for (const Progress* p : {static_cast<const Progress*>(&after), &again}) {
        for (const auto& [lesson, entry] : read.lessons) {
            if (lesson == id) continue;
            const auto it = p->lessons.find(lesson);
            if (it == p->lessons.end() || !same(it->second, entry))
                finding("the update changed the lesson \"" + lesson + "\"");
        }
        const auto mine = p->lessons.find(id);
        if (mine == p->lessons.end() || mine->second.step != 3 || !mine->second.answered.count(1))
            finding("the update was not kept");
        if (p->lessons.size() != read.lessons.size() + (read.lessons.count(id) ? 0 : 1))
            finding("the update added or dropped lessons");
    }
    return 0;
}
