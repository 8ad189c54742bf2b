// The figure kinds, their default scenes, the shared helpers and make_figure: prepare (load,
// render, trace, check the selection), then write the pages, the frames or the GIF.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "figures_internal.h"
#include "shadelab/derivation.h"
#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"

namespace shadelab::figures {

namespace {

struct KindName {
    Kind kind;
    std::string_view name;
};
constexpr KindName kKindNames[] = {
    {Kind::Scanline, "scanline"},
    {Kind::Averaging, "averaging"},
    {Kind::Reflection, "reflection"},
    {Kind::Transparency, "transparency"},
    {Kind::ReflectionSequence, "sequence"},
    {Kind::Shadings, "shadings"},
    {Kind::MachBands, "mach-bands"},
    {Kind::Flagship, "flagship"},
    {Kind::RenderingEquation, "rendering-equation"},
    {Kind::GouraudPhong, "gouraud-phong"},
    {Kind::Lesson, "lesson"},
};

}  // namespace

std::string_view to_string(Kind k) {
    for (const KindName& n : kKindNames)
        if (n.kind == k) return n.name;
    return "?";
}

std::optional<Kind> parse_kind(std::string_view name) {
    for (const KindName& n : kKindNames)
        if (n.name == name) return n.kind;
    return std::nullopt;
}

std::string kind_names() {
    std::string out;
    for (const KindName& n : kKindNames) out += (out.empty() ? "" : ", ") + std::string(n.name);
    return out;
}

std::string_view to_string(Format f) {
    return f == Format::Pdf ? "pdf" : f == Format::Svg ? "svg" : "png";
}
std::string_view to_string(Size s) {
    return s == Size::Slide ? "slide" : s == Size::Column ? "column" : "a4";
}
std::filesystem::path default_scene(Kind k, const std::filesystem::path& lessons_dir) {
    const std::filesystem::path scenes = lessons_dir / "scenes";
    switch (k) {
        case Kind::Scanline:
        case Kind::Reflection:
            return scenes / "single_triangle.json";
        case Kind::Averaging:  // the pyramid's apex: four faces, four different normals
            return scenes / "normal_fan.json";
        case Kind::Shadings:
        case Kind::MachBands:
            return scenes / "coarse_sphere.json";
        case Kind::GouraudPhong:  // lesson 15's triangle, its highlight between the vertices
            return scenes / "highlight_triangle.json";
        case Kind::ReflectionSequence:
        case Kind::Flagship:
        case Kind::Transparency:
        case Kind::RenderingEquation:
        case Kind::Lesson:  // a lesson names its own scene
            return scenes / "four_spheres.json";
    }
    return scenes / "four_spheres.json";
}

Traced render_traced(const Scene& scene, const RenderOptions& options, TraceOptions trace_options) {
    Traced t;
    TraceRecorder recorder(t.trace, trace_options);
    t.stats = render(scene, options, t.image, recorder);
    return t;
}

Image render_plain(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Image image;
    const RenderStats s = render(scene, options, image);
    if (stats) *stats = s;
    return image;
}

std::vector<std::uint8_t> to_rgb(const Image& image) {
    return to_rgb8(image);
}

std::string rgb_text(glm::vec3 v) {
    return format_rgb(v, 3);
}

Rgb to_colour(glm::vec3 v) {
    return {std::clamp(double(v.r), 0.0, 1.0), std::clamp(double(v.g), 0.0, 1.0),
            std::clamp(double(v.b), 0.0, 1.0)};
}

Box frame(Canvas& c, const std::string& title_en, const std::string& title_ja,
          const std::string& caption) {
    const double margin = 18;
    Box title =
        c.text("<b>" + mixed(c.language() == Language::English ? title_en : title_ja) + "</b>",
               margin, 12, {}, 17, kInk, Face::Text, c.width() - 2 * margin);
    if (c.language() == Language::JapaneseEnglish) {
        // Both languages: the English title under the Japanese one, smaller.
        const Box en = c.text(mixed(title_en), margin, title.y + title.h, {}, 11.5, kGrey,
                              Face::Text, c.width() - 2 * margin);
        title.h = en.y + en.h - title.y;
    }
    double bottom = c.height() - 8;
    if (!caption.empty()) {
        const Box cap = c.text(caption, margin, c.height() - 8, {0, 1}, 9, kGrey, Face::Text,
                               c.width() - 2 * margin);
        bottom = cap.y - 4;
    }
    return {margin, title.y + title.h + 6, c.width() - 2 * margin,
            bottom - (title.y + title.h + 6)};
}

std::vector<double> spread(const std::vector<double>& at, double gap, double lo, double hi) {
    std::vector<std::size_t> order(at.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });
    std::vector<double> pos(at.size());
    for (std::size_t k = 0; k < order.size(); ++k) pos[k] = at[order[k]];
    // Relax: forward push, backward push, clamp to the range.
    for (int pass = 0; pass < 50; ++pass) {
        bool moved = false;
        for (std::size_t k = 1; k < pos.size(); ++k) {
            if (pos[k] - pos[k - 1] < gap - 1e-9) {
                const double mid = (pos[k] + pos[k - 1]) / 2;
                pos[k - 1] = mid - gap / 2;
                pos[k] = mid + gap / 2;
                moved = true;
            }
        }
        if (!pos.empty()) {
            if (pos.front() < lo) {
                const double d = lo - pos.front();
                for (double& p : pos) p += d;
            }
            if (pos.back() > hi) {
                const double d = pos.back() - hi;
                for (double& p : pos) p -= d;
            }
        }
        if (!moved) break;
    }
    std::vector<double> out(at.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[order[k]] = pos[k];
    return out;
}

namespace {

Drawing prepare(const Request& r, const SceneInput& in) {
    switch (r.kind) {
        case Kind::Scanline:
            return prepare_scanline(r, in);
        case Kind::Averaging:
            return prepare_averaging(r, in);
        case Kind::Reflection:
            return prepare_reflection(r, in);
        case Kind::Transparency:
            return prepare_transparency(r, in);
        case Kind::ReflectionSequence:
            return prepare_reflection_sequence(r, in);
        case Kind::Shadings:
            return prepare_shadings(r, in);
        case Kind::MachBands:
            return prepare_mach_bands(r, in);
        case Kind::Flagship:
            return prepare_flagship(r, in);
        case Kind::RenderingEquation:
            return prepare_rendering_equation(r, in);
        case Kind::GouraudPhong:
            return prepare_gouraud_phong(r, in);
        case Kind::Lesson:
            return prepare_lesson(r);
    }
    throw InputError(ErrorCode::BadArgument, "figure", "unknown kind");
}

std::string lower_extension(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return ext;
}

// The output's directory must exist and be a directory: said before anything is drawn.
void check_output_path(const std::filesystem::path& out) {
    if (out.empty()) throw InputError(ErrorCode::BadArgument, "--out", "no output file given");
    std::error_code ec;
    if (std::filesystem::is_directory(out, ec))
        throw InputError(ErrorCode::MissingFile, out.string(),
                         "is a directory, expected a file name");
    const std::filesystem::path dir = out.parent_path().empty() ? "." : out.parent_path();
    if (!std::filesystem::is_directory(dir, ec))
        throw InputError(ErrorCode::MissingFile, out.string(),
                         "cannot write: the directory '" + dir.string() + "' does not exist");
}

}  // namespace

namespace {

SceneInput load_input(const Request& r, const std::filesystem::path& lessons_dir) {
    SceneInput in;
    const std::filesystem::path scene =
        r.scene.empty() ? default_scene(r.kind, lessons_dir) : r.scene;
    in.label = r.scene.empty() ? "lessons/scenes/" + scene.filename().string() : scene.string();
    in.name = scene.filename().string();
    in.scene = formats::load_scene(scene);
    return in;
}

void check_request(const Request& r) {
    check_output_path(r.out);
    const bool gif = lower_extension(r.out) == ".gif";
    if (r.kind == Kind::Lesson && gif)
        throw InputError(ErrorCode::BadArgument, r.out.string(),
                         "lesson slides are written as PDF, SVG or PNG, not as a GIF");
    if (gif && !r.steps)
        throw InputError(ErrorCode::BadArgument, r.out.string(),
                         "a GIF is written for a step sequence only (--steps)");
    if (r.kind != Kind::Lesson && r.lesson_steps)
        throw InputError(ErrorCode::BadArgument, "--steps",
                         "a range of steps (A-B) chooses a lesson's slides: figure lesson FILE");
    if (r.kind == Kind::Lesson && r.size == Size::Column)
        throw InputError(ErrorCode::BadArgument, "--size",
                         "lesson slides are drawn as slide (16:9) or a4 (a handout page)");
    if (r.kind != Kind::Lesson && r.size == Size::A4)
        throw InputError(ErrorCode::BadArgument, "--size",
                         "a4 is the lesson slides' handout page; the figures are drawn as "
                         "slide or column");
    if (r.steps && r.kind != Kind::Scanline)
        throw InputError(ErrorCode::BadArgument, "--steps",
                         "step sequences are made of the scanline figure only");
    if (!(r.dpi >= 10 && r.dpi <= 1200))
        throw InputError(ErrorCode::OutOfRange, "--dpi", "expected 10 to 1200");
    require_font(r.font);
}

Written write_drawing(const Request& r, const Drawing& d) {
    Written w;
    const Page page = page_of(r.size);
    w.page_width = page.width_pt;
    w.page_height = page.height_pt;
    // A PNG's boxes are in its pixels: back to points, as the PDF's and the SVG's are.
    const double to_pt = r.format == Format::Png ? 72.0 / r.dpi : 1.0;
    int pages_kept = 0;
    auto keep = [&](const std::vector<TextItem>& texts) {
        for (const TextItem& t : texts) {
            w.texts.push_back(t.text);
            w.boxes.push_back(
                {t.text, t.x * to_pt, t.y * to_pt, t.w * to_pt, t.h * to_pt, pages_kept + t.page});
        }
        ++pages_kept;
    };
    if (lower_extension(r.out) == ".gif") {
        std::vector<std::vector<std::uint8_t>> frames;
        int width = 0, height = 0;
        for (int k = 0; k < d.pages; ++k)
            frames.push_back(draw_pixels(
                r.size, r.dpi, r.font, r.language, [&](Canvas& c) { d.draw(c, k); }, width,
                height));
        write_gif(r.out, frames, width, height, 60);
        w.files.push_back(r.out);
    } else if (r.format == Format::Pdf || d.pages == 1) {
        keep(write_pages(r.out, r.format, r.size, r.dpi, r.font, r.language, d.pages, d.draw));
        w.files.push_back(r.out);
    } else {
        // One numbered file per step: out_001.png, out_002.png, …
        const std::filesystem::path stem = r.out.parent_path() / r.out.stem();
        const std::string ext = r.out.extension().string();
        for (int k = 0; k < d.pages; ++k) {
            char number[16];
            std::snprintf(number, sizeof number, "_%03d", k + 1);
            const std::filesystem::path file = stem.string() + number + ext;
            keep(write_pages(file, r.format, r.size, r.dpi, r.font, r.language, 1,
                             [&](Canvas& c, int) { d.draw(c, k); }));
            w.files.push_back(file);
        }
    }
    return w;
}

std::string shell_word(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+./,=") == std::string::npos)
        return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

Written make_figure(const Request& r, const std::filesystem::path& lessons_dir) {
    check_request(r);
    if (r.kind == Kind::Lesson) return write_drawing(r, prepare_lesson(r));
    const SceneInput in = load_input(r, lessons_dir);
    return write_drawing(r, prepare(r, in));
}

std::string command_line(const Request& r) {
    std::string s = "shadelab figure " + std::string(to_string(r.kind));
    if (r.kind == Kind::Lesson) s += " " + shell_word(r.lesson.string());
    if (r.lesson_steps) {
        const auto [first, last] = *r.lesson_steps;
        s += " --steps " + std::to_string(first) +
             (first == last ? std::string() : "-" + std::to_string(last));
    }
    if (!r.scene.empty()) s += " --scene " + shell_word(r.scene.string());
    const Selection& q = r.selection;
    if (q.object) s += " --object " + std::to_string(*q.object);
    if (q.triangle) s += " --triangle " + std::to_string(*q.triangle);
    if (q.scanline) s += " --scanline " + std::to_string(*q.scanline);
    if (q.pixel) s += " --pixel " + std::to_string(*q.pixel);
    if (q.vertex) s += " --vertex " + std::to_string(*q.vertex);
    if (q.row) s += " --row " + std::to_string(*q.row);
    if (r.steps) {
        s += std::string(" --steps ") + (r.steps->pixels ? "pixels" : "scanlines");
        if (r.steps->first) s += " --first " + std::to_string(*r.steps->first);
        if (r.steps->last) s += " --last " + std::to_string(*r.steps->last);
    }
    if (r.grid && !r.steps) s += " --grid";
    if (!r.formulas) s += " --no-formulas";
    s += " --lang " + std::string(to_string(r.language));
    if (r.size != Size::Slide) s += " --size " + std::string(to_string(r.size));
    if (r.format == Format::Png) {
        char dpi[32];
        std::snprintf(dpi, sizeof dpi, " --dpi %g", r.dpi);
        s += dpi;
    }
    return s + " --out " + shell_word(r.out.string());
}

void prepare_set_directory(const std::filesystem::path& dir) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec)) return;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError(
            ErrorCode::MissingFile, dir.string(),
            "cannot make the figures' folder" + (ec ? ": " + ec.message() : std::string()));
}

std::vector<SetEntry> make_figure_set(
    const std::filesystem::path& dir, const std::filesystem::path& lessons_dir, Size size,
    double dpi, const std::function<void(const SetEntry&, int, int)>& progress) {
    prepare_set_directory(dir);
    require_font(Request{}.font);
    const Language languages[] = {Language::Japanese, Language::English};
    const Format formats[] = {Format::Pdf, Format::Svg, Format::Png};
    const int total = int(std::size(kAllKinds)) * 6 + 4 + 4;
    std::vector<SetEntry> out;
    auto file_of = [&](const std::string& stem, Language l, const char* ext) {
        return dir / (stem + "." + (l == Language::Japanese ? "ja" : "en") + ext);
    };
    using clock = std::chrono::steady_clock;
    auto seconds = [](clock::time_point a) {
        return std::chrono::duration<double>(clock::now() - a).count();
    };
    for (Kind k : kAllKinds) {
        Request base;
        base.kind = k;
        base.size = size;
        base.dpi = dpi;
        if (k == Kind::Scanline) base.grid = true;
        auto start = clock::now();
        const SceneInput in = load_input(base, lessons_dir);
        const Drawing d = prepare(base, in);
        for (Language l : languages)
            for (Format f : formats) {
                Request r = base;
                r.language = l;
                r.format = f;
                r.out = file_of(std::string(to_string(k)), l,
                                f == Format::Pdf   ? ".pdf"
                                : f == Format::Svg ? ".svg"
                                                   : ".png");
                const Written w = write_drawing(r, d);
                out.push_back({r, seconds(start), w.files});
                if (progress) progress(out.back(), int(out.size()), total);
                start = clock::now();
            }
    }
    // The scanline sweep of the one-triangle lesson: a PDF of pages and a GIF, per language.
    Request sweep;
    sweep.kind = Kind::Scanline;
    sweep.size = size;
    sweep.dpi = std::min(dpi, 96.0);
    sweep.steps = Steps{};
    auto start = clock::now();
    const SceneInput in = load_input(sweep, lessons_dir);
    const Drawing d = prepare(sweep, in);
    for (Language l : languages)
        for (const char* ext : {".pdf", ".gif"}) {
            Request r = sweep;
            r.language = l;
            r.format = std::string(ext) == ".pdf" ? Format::Pdf : Format::Png;
            r.out = file_of("scanline-steps", l, ext);
            const Written w = write_drawing(r, d);
            out.push_back({r, seconds(start), w.files});
            if (progress) progress(out.back(), int(out.size()), total);
            start = clock::now();
        }
    // One lesson's slides (the one-triangle Gouraud lesson), prepared (loaded, posed,
    // rendered) once: every slide as a PDF, and the first step's (the title, the question,
    // its answer: the first three pages) as numbered PNGs for the index, per language.
    Request slides;
    slides.kind = Kind::Lesson;
    slides.size = Size::Slide;
    slides.dpi = std::min(dpi, 72.0);
    slides.lesson = lessons_dir / "lessons" / "10_gouraud_triangle.json";
    start = clock::now();
    const Drawing lesson = prepare_lesson(slides);
    const Drawing first_step{3, lesson.draw};
    for (Language l : languages)
        for (const char* ext : {".pdf", ".png"}) {
            Request r = slides;
            r.language = l;
            r.format = std::string(ext) == ".pdf" ? Format::Pdf : Format::Png;
            if (r.format == Format::Png) r.lesson_steps = std::array<int, 2>{1, 1};
            r.out = file_of("lesson-10", l, ext);
            const Written w = write_drawing(r, r.format == Format::Pdf ? lesson : first_step);
            out.push_back({r, seconds(start), w.files});
            if (progress) progress(out.back(), int(out.size()), total);
            start = clock::now();
        }
    write_index(dir, out);
    return out;
}

}  // namespace shadelab::figures
