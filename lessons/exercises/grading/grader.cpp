// The grading suites' toolkit (grader.h): the candidate, the words, comparisons with slips,
// and the render check that compares the candidate's trace with the reference's.
#include "grader.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "shadelab/derivation.h"
#include "shadelab/formats/image_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/trace.h"

namespace shadelab::exercises {

// [SECTION] the exercise and its candidate ----------------------------------------------------

namespace {
std::vector<ExerciseInfo>& registry() {
    static std::vector<ExerciseInfo> list;
    return list;
}
StepFunctions& candidate_table() {
    static StepFunctions table{};
    return table;
}
std::string& image_prefix() {
    static std::string prefix;
    return prefix;
}
Lang& lang_setting() {
    static Lang lang = Lang::English;
    return lang;
}
}  // namespace

ExerciseRegistrar::ExerciseRegistrar(ExerciseInfo info) {
    registry().push_back(std::move(info));
    std::sort(registry().begin(), registry().end(),
              [](const ExerciseInfo& a, const ExerciseInfo& b) { return a.name < b.name; });
}

const std::vector<ExerciseInfo>& exercises() {
    return registry();
}

const ExerciseInfo* find_exercise(const std::string& name) {
    for (const ExerciseInfo& e : registry())
        if (e.name == name) return &e;
    return nullptr;
}

const StepFunctions& candidate() {
    return candidate_table();
}

void set_candidate(const StepFunctions& table) {
    candidate_table() = table;
}

// [SECTION] words -----------------------------------------------------------------------------

void set_lang(Lang lang) {
    lang_setting() = lang;
}

std::string say(const std::string& en, const std::string& ja) {
    switch (lang_setting()) {
        case Lang::English:
            return en;
        case Lang::Japanese:
            return ja;
        case Lang::JapaneseEnglish:
            return ja == en ? ja : ja + "\n" + en;
    }
    return en;
}

std::string show(float v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", double(v));
    return buffer;
}

std::string show(glm::vec3 v) {
    return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}

std::string show(const FaceNormal& f) {
    return "{cross " + show(f.cross) + ", area " + show(f.area) + ", unit " +
           (f.unit ? show(*f.unit) : std::string("none")) + "}";
}

std::string show(EdgeWeights w) {
    return "{w_1 " + show(w.w_1) + ", w_2 " + show(w.w_2) + "}";
}

std::string show(SpanWeights w) {
    return "{w_a " + show(w.w_a) + ", w_b " + show(w.w_b) + "}";
}

// [SECTION] comparing -------------------------------------------------------------------------

bool close(float got, float want) {
    if (std::isnan(got) || std::isnan(want)) return false;
    if (std::isinf(want) || std::isinf(got)) return got == want;
    return std::abs(double(got) - double(want)) <= 1e-5 + 1e-4 * std::abs(double(want));
}
bool close(glm::vec3 got, glm::vec3 want) {
    return close(got.x, want.x) && close(got.y, want.y) && close(got.z, want.z);
}
bool close(const FaceNormal& got, const FaceNormal& want) {
    if (!close(got.cross, want.cross) || !close(got.area, want.area)) return false;
    if (got.unit.has_value() != want.unit.has_value()) return false;
    return !want.unit || close(*got.unit, *want.unit);
}
bool close(EdgeWeights got, EdgeWeights want) {
    return close(got.w_1, want.w_1) && close(got.w_2, want.w_2);
}
bool close(SpanWeights got, SpanWeights want) {
    return close(got.w_a, want.w_a) && close(got.w_b, want.w_b);
}
bool has_nan(float v) {
    return std::isnan(v);
}
bool has_nan(glm::vec3 v) {
    return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z);
}
bool has_nan(const FaceNormal& f) {
    return has_nan(f.cross) || has_nan(f.area) || (f.unit && has_nan(*f.unit));
}
bool has_nan(EdgeWeights w) {
    return has_nan(w.w_1) || has_nan(w.w_2);
}
bool has_nan(SpanWeights w) {
    return has_nan(w.w_a) || has_nan(w.w_b);
}
bool is_zero(float v) {
    return v == 0.0f;
}
bool is_zero(glm::vec3 v) {
    return v == glm::vec3(0.0f);
}
bool is_zero(const FaceNormal& f) {
    return is_zero(f.cross) && f.area == 0.0f && (!f.unit || is_zero(*f.unit));
}
bool is_zero(EdgeWeights w) {
    return w.w_1 == 0.0f && w.w_2 == 0.0f;
}
bool is_zero(SpanWeights w) {
    return w.w_a == 0.0f && w.w_b == 0.0f;
}

Verdict::Verdict(std::string what, std::vector<Slip> slips, std::string general_hint_en,
                 std::string general_hint_ja)
    : what_(std::move(what)),
      slips_(std::move(slips)),
      general_en_(std::move(general_hint_en)),
      general_ja_(std::move(general_hint_ja)),
      slip_matches_(slips_.size(), 0) {}

void Verdict::failed(const std::string& inputs, const std::string& want, const std::string& got,
                     bool nan, bool zero, const std::vector<bool>& matches) {
    ++failures_;
    if (nan) ++nan_;
    if (zero) ++zero_;
    for (std::size_t i = 0; i < matches.size(); ++i)
        if (matches[i]) ++slip_matches_[i];
    if (shown_.size() < 3) {
        shown_.push_back(say("for ", "入力 ") + inputs + ":\n    " + say("expected ", "期待値 ") +
                         what_ + " = " + want + "\n    " + say("got      ", "結果   ") + what_ +
                         " = " + got);
    }
}

std::string Verdict::hint() const {
    if (failures_ == 0) return "";
    if (nan_ > 0 && nan_ == failures_)
        return say(
            "Your function returns NaN (not a number): look for a division by zero or "
            "the square root of a negative number.",
            "関数が NaN (非数) を返しています。0 での割り算や負の数の平方根を探してください。");
    if (zero_ > 0 && zero_ == failures_)
        return say(
            "Your function returns 0 wherever it is wrong: is it still the starter? Write "
            "the formula where the comment says so.",
            "間違っている所ではすべて 0 を返しています。まだスターターのままではありませんか? "
            "コメントの場所に式を書いてください。");
    std::size_t best = slips_.size();
    int best_count = 0;
    for (std::size_t i = 0; i < slips_.size(); ++i) {
        if (slip_matches_[i] > best_count) best = i, best_count = slip_matches_[i];
    }
    if (best < slips_.size()) return say(slips_[best].hint_en, slips_[best].hint_ja);
    return say(general_en_, general_ja_);
}

std::string Verdict::message() const {
    if (failures_ == 0) return "";
    std::string m = what_ + ": " + std::to_string(failures_) + say(" of ", " / ") +
                    std::to_string(cases_) +
                    say(" cases differ from the reference.", " 件が参照解と異なります。") + "\n";
    for (const std::string& s : shown_) m += "  " + s + "\n";
    m += say("Hint: ", "ヒント: ") + hint();
    return m;
}

void Verdict::finish() const {
    if (failures_ > 0) {
        FAIL_CHECK(message());
    } else {
        SUCCEED(what_ + ": " + std::to_string(cases_) + " cases agree");
    }
}

Cases::Cases(unsigned seed) : state_(seed * 6364136223846793005ull + 1442695040888963407ull) {}

float Cases::uniform(float lo, float hi) {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    const double u = double(state_ >> 11) / double(1ull << 53);
    return lo + float(u) * (hi - lo);
}

glm::vec3 Cases::unit() {
    for (;;) {
        const glm::vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        const float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (l > 0.1f && l <= 1.0f) return v / l;
    }
}

glm::vec3 Cases::colour() {
    return {uniform(0, 1), uniform(0, 1), uniform(0, 1)};
}

// [SECTION] inside the rasterizer -------------------------------------------------------------

Scene load_lesson_scene(const std::string& file) {
    return formats::load_scene(std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons" / "scenes" /
                               file);
}

namespace {

struct FieldDiff {
    std::string field, want, got;
};
using Diffs = std::vector<FieldDiff>;

template <class T>
void field(Diffs& d, const char* name, T want, T got) {
    if constexpr (std::is_integral_v<T>) {
        if (want != got) d.push_back({name, std::to_string(want), std::to_string(got)});
    } else {
        if (!close(got, want)) d.push_back({name, show(want), show(got)});
    }
}

// A difference found: where, what, and the reference's derivation there.
struct Found {
    std::string where, stage;
    Diffs diffs;
    std::vector<std::string> derivation;
};

std::uint32_t material_of(const Trace& t, std::uint32_t object) {
    for (const ObjectRecord& o : t.objects)
        if (o.object == object) return o.material;
    return 0;
}

Diffs lighting_diffs(const Trace& a, std::uint32_t i, const Trace& b, std::uint32_t j) {
    Diffs d;
    const LightingRecord &x = a.lightings[i], &y = b.lightings[j];
    field(d, "N", x.N, y.N);
    for (std::uint32_t k = 0; k < a.header.light_count; ++k) {
        const LightTermRecord& p = a.light_terms[first_light_term(a, i) + k];
        const LightTermRecord& q = b.light_terms[first_light_term(b, j) + k];
        field(d, "R", p.R, q.R);
        field(d, "cos θ", p.cos_theta, q.cos_theta);
        field(d, "cos α", p.cos_alpha, q.cos_alpha);
        field(d, "cos^n α", p.cos_n_alpha, q.cos_n_alpha);
        field(d, "L_d (one light)", p.L_d, q.L_d);
        field(d, "L_r (one light)", p.L_r, q.L_r);
    }
    field(d, "L_d", x.L_d, y.L_d);
    field(d, "L_r", x.L_r, y.L_r);
    field(d, "L_c", x.L_c, y.L_c);
    field(d, "K_t", x.K_t, y.K_t);
    field(d, "L_p'", x.L_surface, y.L_surface);
    return d;
}

std::string triangle_name(const Trace& t, std::uint32_t tri) {
    StepName n;
    n.kind = StepName::Kind::MeshTriangle;
    n.object = t.triangles[tri].object;
    n.triangle = t.triangles[tri].triangle;
    return to_string(n);
}

// Walks both traces stage by stage; the first record whose fields differ is the answer.
std::optional<Found> first_difference(const Trace& a, const Trace& b, int& count) {
    std::optional<Found> found;
    auto note = [&](std::string where, std::string stage, Diffs d,
                    const std::function<std::vector<std::string>()>& derive) {
        if (d.empty()) return;
        ++count;
        if (!found) found = Found{std::move(where), std::move(stage), std::move(d), derive()};
    };
    // 1. The vertex normals.
    if (a.normals.size() == b.normals.size()) {
        for (std::size_t k = 0; k < a.normals.size() && !found; ++k) {
            const NormalRecord &x = a.normals[k], &y = b.normals[k];
            Diffs d;
            field(d, "Σ N_i", x.sum, y.sum);
            field(d, "N_v", x.N_v, y.N_v);
            field(d, "N_v / |N_v|", x.unit, y.unit);
            StepName n;
            n.kind = StepName::Kind::MeshVertex, n.object = x.object, n.vertex = x.vertex;
            note(to_string(n), "vertex normals", d, [&] {
                const RecordRef r = find_step(a, n);
                return r.kind == RecordKind::Vertices ? derive_vertex(a, r.index)
                                                      : std::vector<std::string>{};
            });
        }
    }
    if (found) return found;
    // 2. The vertices and their lightings (Gouraud: I_1, I_2, I_3).
    if (a.vertices.size() != b.vertices.size()) {
        return Found{say("the vertices", "頂点"),
                     "vertices",
                     {{"vertex records", std::to_string(a.vertices.size()),
                       std::to_string(b.vertices.size())}},
                     {}};
    }
    for (std::uint32_t k = 0; k < a.vertices.size(); ++k) {
        const VertexRecord &x = a.vertices[k], &y = b.vertices[k];
        Diffs d;
        field(d, "N", x.N, y.N);
        field(d, "x", x.x, y.x);
        field(d, "y", x.y, y.y);
        field(d, "I", x.I, y.I);
        field(d, "K_t", x.K_t, y.K_t);
        if (x.lighting != kNone && y.lighting != kNone) {
            const Diffs l = lighting_diffs(a, x.lighting, b, y.lighting);
            d.insert(d.begin(), l.begin(), l.end());
        }
        StepName n;
        n.kind = StepName::Kind::MeshVertex, n.object = x.object, n.vertex = x.vertex;
        const std::string where =
            x.vertex == kNone ? "clip vertex record " + std::to_string(k) : to_string(n);
        note(where, "vertices", d, [&] { return derive_vertex(a, k); });
    }
    if (found) return found;
    // 3. The triangles (flat: the face's lighting and I).
    if (a.triangles.size() != b.triangles.size()) {
        return Found{say("the triangles", "三角形"),
                     "triangles",
                     {{"triangle records", std::to_string(a.triangles.size()),
                       std::to_string(b.triangles.size())}},
                     {}};
    }
    for (std::uint32_t k = 0; k < a.triangles.size(); ++k) {
        const TriangleRecord &x = a.triangles[k], &y = b.triangles[k];
        Diffs d;
        if (x.lighting != kNone && y.lighting != kNone)
            d = lighting_diffs(a, x.lighting, b, y.lighting);
        field(d, "I (flat)", x.I_flat, y.I_flat);
        field(d, "outcome", x.outcome, y.outcome);
        field(d, "first row", x.first_y, y.first_y);
        field(d, "scanlines", x.scanline_count, y.scanline_count);
        note(triangle_name(a, k), "triangles", d, [&] {
            return x.lighting == kNone ? std::vector<std::string>{}
                                       : derive_lighting(a, x.lighting, material_of(a, x.object));
        });
    }
    if (found) return found;
    // 4. The scanlines, row by row within each triangle.
    for (std::uint32_t k = 0; k < a.triangles.size(); ++k) {
        const TriangleRecord &ta = a.triangles[k], &tb = b.triangles[k];
        for (std::uint32_t r = 0; r < std::min(ta.scanline_count, tb.scanline_count); ++r) {
            const std::uint32_t i = ta.first_scanline + r, j = tb.first_scanline + r;
            const ScanlineRecord &x = a.scanlines[i], &y = b.scanlines[j];
            Diffs d;
            field(d, "w_1 of edge 1–2 (y_p − y_2)/(y_1 − y_2)", x.w_a1, y.w_a1);
            field(d, "w_2 of edge 1–2 (y_1 − y_p)/(y_1 − y_2)", x.w_a2, y.w_a2);
            field(d, "w_1 of edge 1–3 (y_p − y_3)/(y_1 − y_3)", x.w_b1, y.w_b1);
            field(d, "w_3 of edge 1–3 (y_1 − y_p)/(y_1 − y_3)", x.w_b3, y.w_b3);
            field(d, "x_a", x.x_a, y.x_a);
            field(d, "x_b", x.x_b, y.x_b);
            const bool phong = ta.shading == std::uint32_t(ShadingMode::Phong);
            field(d, phong ? "N_a" : "I_a", x.I_a, y.I_a);
            field(d, phong ? "N_b" : "I_b", x.I_b, y.I_b);
            field(d, "K_t at a", x.K_t_a, y.K_t_a);
            field(d, "K_t at b", x.K_t_b, y.K_t_b);
            StepName n;
            n.kind = StepName::Kind::Scanline, n.object = ta.object, n.triangle = ta.triangle,
            n.y = x.y;
            note(to_string(n) + " (y_p = " + show(y_p(x)) + ", " +
                     (x.half ? say("lower half", "下半分") : say("upper half", "上半分")) + ")",
                 "scanlines", d, [&] { return derive_scanline(a, i); });
        }
    }
    if (found) return found;
    // 5. The pixels, column by column within each scanline (a span that ends one pixel
    // sooner because x_a moved in its last bits is not a difference), with Phong's lightings.
    for (std::uint32_t k = 0; k < a.triangles.size(); ++k) {
        const TriangleRecord &ta = a.triangles[k], &tb = b.triangles[k];
        for (std::uint32_t r = 0; r < std::min(ta.scanline_count, tb.scanline_count); ++r) {
            const ScanlineRecord& x = a.scanlines[ta.first_scanline + r];
            const ScanlineRecord& y = b.scanlines[tb.first_scanline + r];
            for (std::uint32_t p = 0; p < x.pixel_count; ++p) {
                const int column = x.first_x + int(p);
                const int q = column - y.first_x;
                if (q < 0 || q >= int(y.pixel_count)) continue;
                const std::uint32_t i = x.first_pixel + p, j = y.first_pixel + std::uint32_t(q);
                const PixelRecord &u = a.pixels[i], &v = b.pixels[j];
                Diffs d;
                const PixelPlace pa = locate_pixel(a, i), pb = locate_pixel(b, j);
                if (pa.lighting != kNone && pb.lighting != kNone)
                    d = lighting_diffs(a, pa.lighting, b, pb.lighting);
                field(d, "I_p", u.I_p, v.I_p);
                field(d, "z_p", u.z_p, v.z_p);
                if (pa.composite != kNone && pb.composite != kNone) {
                    field(d, "K_t", a.composites[pa.composite].K_t, b.composites[pb.composite].K_t);
                    field(d, "L_t", a.composites[pa.composite].L_t, b.composites[pb.composite].L_t);
                }
                StepName n;
                n.kind = StepName::Kind::Pixel, n.x = column, n.y = x.y;
                note(to_string(n) + say(" of ", " (") + triangle_name(a, k) + say("", ")") +
                         ", x_p = " + show(float(column) + 0.5f) + ", y_p = " + show(y_p(x)),
                     "pixels", d, [&] { return derive_pixel(a, i); });
            }
        }
    }
    return found;
}

// The derivation lines worth showing: at most `limit`, from the last lines (where the value
// at the difference is computed) back.
std::vector<std::string> tail(const std::vector<std::string>& lines, std::size_t limit) {
    if (lines.size() <= limit) return lines;
    return {lines.end() - std::ptrdiff_t(limit), lines.end()};
}

}  // namespace

std::string first_trace_difference(const Trace& want, const Trace& got) {
    int count = 0;
    const std::optional<Found> f = first_difference(want, got, count);
    if (!f) return "";
    std::string m = say("The first difference is at ", "最初の違いは ") + f->where +
                    say("", " です") + " (" + f->stage + "; " + std::to_string(count) +
                    say(" records of that stage differ", " 件のレコードが異なる") + "):\n";
    for (std::size_t i = 0; i < f->diffs.size() && i < 4; ++i) {
        const FieldDiff& d = f->diffs[i];
        m += "  " + d.field + ": " + say("expected ", "期待値 ") + d.want +
             say(", got ", "、結果 ") + d.got + "\n";
    }
    if (f->diffs.size() > 4)
        m += "  " + say("and ", "他に ") + std::to_string(f->diffs.size() - 4) +
             say(" more values", " 個の値") + "\n";
    if (!f->derivation.empty()) {
        m += say("The reference computes it there as:", "参照解ではそこを次のように計算します:") +
             "\n";
        for (const std::string& line : tail(f->derivation, 14)) m += "    " + line + "\n";
    }
    return m;
}

void set_image_prefix(const std::string& prefix) {
    image_prefix() = prefix;
}

Image side_by_side(const Image& want, const Image& got, std::size_t* differing) {
    const int w = want.width, h = want.height;
    const int scale = std::max(1, (240 + h - 1) / std::max(h, 1));
    const int gap = 4, panel_w = w * scale;
    Image out;
    out.width = 3 * panel_w + 2 * gap;
    out.height = h * scale;
    out.color.assign(std::size_t(out.width) * std::size_t(out.height), glm::vec3(0.5f));
    out.depth.assign(out.color.size(), 0.0f);
    std::size_t count = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            const glm::vec3 a = want.color[i];
            const glm::vec3 b = got.color.size() == want.color.size() ? got.color[i] : glm::vec3(0);
            const bool differs = !close(b, a);
            count += differs;
            const glm::vec3 marked = differs ? glm::vec3(1.0f, 0.0f, 1.0f) : 0.35f * a;
            for (int dy = 0; dy < scale; ++dy) {
                for (int dx = 0; dx < scale; ++dx) {
                    const std::size_t row = std::size_t(y * scale + dy) * std::size_t(out.width);
                    const int column = x * scale + dx;
                    out.color[row + std::size_t(column)] = a;
                    out.color[row + std::size_t(panel_w + gap + column)] = b;
                    out.color[row + std::size_t(2 * (panel_w + gap) + column)] = marked;
                }
            }
        }
    }
    if (differing) *differing = count;
    return out;
}

bool check_render(const RenderCase& c, const std::string& hint) {
    Scene scene = load_lesson_scene(c.scene_file);
    if (c.change) c.change(scene);
    RenderOptions want_options;
    want_options.shading = c.shading;
    want_options.width = c.width;
    want_options.height = c.height;
    RenderOptions got_options = want_options;
    got_options.steps = &candidate();
    Trace want, got;
    Image want_image, got_image;
    {
        TraceRecorder recorder(want);
        render(scene, want_options, want_image, recorder);
    }
    {
        TraceRecorder recorder(got);
        render(scene, got_options, got_image, recorder);
    }
    std::string difference = first_trace_difference(want, got);
    if (difference.empty()) {
        // The traces agree; the image must too (the pixels' colours are the last step).
        std::size_t differing = 0, first = 0;
        for (std::size_t i = 0; i < want_image.color.size(); ++i) {
            if (!close(got_image.color[i], want_image.color[i])) {
                if (differing++ == 0) first = i;
            }
        }
        if (differing > 0) {
            const int x = int(first % std::size_t(want_image.width));
            const int y = int(first / std::size_t(want_image.width));
            difference = say("The image differs at ", "画像が異なります: ") + "pixel (" +
                         std::to_string(x) + ", " + std::to_string(y) +
                         "): " + say("expected ", "期待値 ") + show(want_image.color[first]) +
                         say(", got ", "、結果 ") + show(got_image.color[first]) + " (" +
                         std::to_string(differing) + say(" pixels differ)", " 画素)") + "\n";
        }
    }
    const std::string scene_text =
        "lessons/scenes/" + c.scene_file +
        (c.shading ? ", " + std::string(to_string(*c.shading)) : std::string()) +
        (c.width ? ", " + std::to_string(c.width) + " × " + std::to_string(c.height) : "") +
        (c.change ? ", " + say(c.change_en, c.change_ja) : "");
    if (difference.empty()) {
        SUCCEED("the traces of " + scene_text + " agree");
        return true;
    }
    if (!image_prefix().empty()) {
        std::size_t differing = 0;
        const Image both = side_by_side(want_image, got_image, &differing);
        const std::string file =
            image_prefix() + std::filesystem::path(c.scene_file).stem().string() + ".png";
        try {
            formats::write_png(file, both);
            difference += say("Side by side (the reference | yours | the ",
                              "並べた画像 (参照解 | あなた | 異なる画素 ") +
                          std::to_string(differing) +
                          say(" differing pixels in magenta): ", " 個をマゼンタで): ") + file +
                          "\n";
        } catch (const std::exception& e) {
            difference += e.what() + std::string("\n");
        }
    }
    FAIL_CHECK(
        say("Your function inside the rasterizer, rendering ", "ラスタライザの中のあなたの関数 (") +
        scene_text + say(":", " の描画):") + "\n" + difference +
        (hint.empty() ? "" : say("Hint: ", "ヒント: ") + hint));
    return false;
}

}  // namespace shadelab::exercises
