// The files read in this run, by filesystem identity (input_files.h).
#include "shadelab/formats/input_files.h"

#include <mutex>
#include <vector>

#include <sys/stat.h>

#include "shadelab/error.h"

namespace shadelab::formats {

namespace {

struct Input {
    dev_t device;
    ino_t inode;
    std::string path, what;
};

struct Inputs {
    std::mutex mutex;
    std::vector<Input> files;
};

Inputs& inputs() {
    static Inputs all;
    return all;
}

}  // namespace

void note_input(const std::filesystem::path& file, const std::string& what) {
    struct stat st {};
    if (file.empty() || ::stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
    Inputs& in = inputs();
    const std::lock_guard<std::mutex> lock(in.mutex);
    for (const Input& i : in.files)
        if (i.device == st.st_dev && i.inode == st.st_ino) return;
    in.files.push_back({st.st_dev, st.st_ino, file.string(), what});
}

void refuse_overwriting_input(const std::filesystem::path& output, const std::string& option) {
    struct stat st {};
    if (output.empty() || ::stat(output.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
    Inputs& in = inputs();
    const std::lock_guard<std::mutex> lock(in.mutex);
    for (const Input& i : in.files)
        if (i.device == st.st_dev && i.inode == st.st_ino)
            throw InputError(ErrorCode::BadArgument, option,
                             "'" + output.string() + "' is " + i.what + " ('" + i.path +
                                 "'), expected another file name: the output would replace it");
}

void forget_input(const std::filesystem::path& file) {
    struct stat st {};
    if (file.empty() || ::stat(file.c_str(), &st) != 0) return;
    Inputs& in = inputs();
    const std::lock_guard<std::mutex> lock(in.mutex);
    std::erase_if(in.files,
                  [&](const Input& i) { return i.device == st.st_dev && i.inode == st.st_ino; });
}

void forget_inputs() {
    Inputs& in = inputs();
    const std::lock_guard<std::mutex> lock(in.mutex);
    in.files.clear();
}

}  // namespace shadelab::formats
