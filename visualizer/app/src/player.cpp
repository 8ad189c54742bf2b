// The player's model: steps as index arithmetic over the trace, the image kept incrementally.
// See player.h.
#include "shadelab/app/player.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "shadelab/course/object_derivation.h"
#include "shadelab/error.h"
#include "shadelab/formats/read_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"

namespace shadelab::app {

namespace {

constexpr const char* kGrainNames[kGrainCount] = {"object",   "normal",   "vertex",
                                                  "triangle", "scanline", "pixel"};

}  // namespace

const char* grain_name(Grain g) {
    return kGrainNames[int(g)];
}

std::optional<Grain> parse_grain(std::string_view name) {
    for (int i = 0; i < kGrainCount; ++i)
        if (name == kGrainNames[i]) return Grain(i);
    return std::nullopt;
}

// What one opening or re-trace made, installed only once it is whole.
struct Player::Loaded {
    std::unique_ptr<Trace> trace;
    std::unique_ptr<Scene> scene;
    std::unique_ptr<Image> image;
    RenderStats stats;
    std::string label;
    glm::vec3 background{0.0f};
    double ms = 0.0;
};

namespace {

std::unique_ptr<Image> trace_scene(const Scene& scene, const PlayerRenderSettings& s, Trace& trace,
                                   RenderStats& stats, double& ms) {
    RenderOptions ro;
    ro.shading = s.shading;
    ro.width = s.width;
    ro.height = s.height;
    ro.shadows = s.shadows;
    auto image = std::make_unique<Image>();
    const auto t0 = std::chrono::steady_clock::now();
    TraceRecorder recorder(trace);
    stats = render(scene, ro, *image, recorder);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return image;
}

}  // namespace

Player::Player() = default;
Player::~Player() = default;

Scene& Player::scene() {
    if (!scene_) throw InputError(ErrorCode::BadArgument, label_, "a trace file has no scene");
    return *scene_;
}

void Player::open_file(const std::filesystem::path& file, std::string label) {
    // A scene is JSON text (its first non-blank byte is '{'); anything else is read as a trace,
    // whose reader names what is wrong with a file that is not one. A FIFO or a device is
    // refused before it is opened (reading one would block or never end).
    if (const std::string what = formats::not_regular_file(file); !what.empty())
        throw InputError(ErrorCode::MissingFile, file.string(),
                         "is " + what + ", expected a scene or a trace file");
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        std::error_code ec;
        throw InputError(ErrorCode::MissingFile, file.string(),
                         std::filesystem::exists(file, ec) ? "cannot be read" : "no such file");
    }
    char c = 0;
    while (in.get(c) && (c == ' ' || c == '\n' || c == '\r' || c == '\t')) {
    }
    in.close();
    if (label.empty()) label = file.string();
    if (c == '{')
        open_scene(formats::load_scene(file), std::move(label));
    else
        open_trace(formats::read_trace(file), std::move(label));
}

void Player::open_scene(Scene scene, std::string label) {
    auto next = std::make_unique<Loaded>();
    next->scene = std::make_unique<Scene>(std::move(scene));
    next->trace = std::make_unique<Trace>();
    next->background = next->scene->background;
    next->label = std::move(label);
    next->image = trace_scene(*next->scene, settings_, *next->trace, next->stats, next->ms);
    install(std::move(next), std::nullopt, 0);
}

void Player::open_trace(Trace trace, std::string label) {
    auto next = std::make_unique<Loaded>();
    next->trace = std::make_unique<Trace>(std::move(trace));
    next->label = std::move(label);
    install(std::move(next), std::nullopt, 0);
}

void Player::retrace() {
    if (!scene_) throw InputError(ErrorCode::BadArgument, label_, "a trace file has no scene");
    auto next = std::make_unique<Loaded>();
    next->trace = std::make_unique<Trace>();
    next->background = scene_->background;
    next->label = label_;
    try {
        next->image = trace_scene(*scene_, settings_, *next->trace, next->stats, next->ms);
    } catch (const InputError& e) {
        throw InputError(e.code(), e.place().empty() ? label_ : label_ + ": " + e.place(),
                         e.message());
    }
    // A copy: install may still refuse, and then the player keeps its scene.
    next->scene = std::make_unique<Scene>(*scene_);
    install(std::move(next), current_name(), k_);
}

namespace {

// The step tables walk the records as running sums: each object's normals, vertices and
// triangles follow the previous object's, each triangle's scanlines the previous triangle's
// (and are its own), each scanline's pixels the previous scanline's, covering every record.
// A trace that is well-formed but not so (two objects claiming the same triangles) is refused.
void check_record_order(const Trace& t, const std::string& file) {
    const auto refuse = [&](const std::string& what) {
        throw InputError(ErrorCode::Corrupt, file, what);
    };
    std::uint64_t n = 0, v = 0, tri = 0, s = 0, px = 0;
    for (std::size_t o = 0; o < t.objects.size(); ++o) {
        const ObjectRecord& ob = t.objects[o];
        const std::string at = "object " + std::to_string(o);
        if (ob.first_normal != n) refuse(at + ": first_normal is not " + std::to_string(n));
        if (ob.first_vertex != v) refuse(at + ": first_vertex is not " + std::to_string(v));
        if (ob.first_triangle != tri) refuse(at + ": first_triangle is not " + std::to_string(tri));
        n += ob.normal_count;
        v += ob.vertex_count;
        tri += ob.triangle_count;
    }
    if (n != t.normals.size() || v != t.vertices.size() || tri != t.triangles.size())
        refuse("the objects' normals, vertices and triangles do not cover the records");
    for (std::size_t i = 0; i < t.triangles.size(); ++i) {
        const TriangleRecord& tr = t.triangles[i];
        if (tr.first_scanline != s)
            refuse("triangle " + std::to_string(i) + ": first_scanline is not " +
                   std::to_string(s));
        for (std::uint64_t j = s; j < s + tr.scanline_count && j < t.scanlines.size(); ++j)
            if (t.scanlines[j].triangle != i)
                refuse("scanline " + std::to_string(j) + " names triangle " +
                       std::to_string(t.scanlines[j].triangle) + ", not its owner " +
                       std::to_string(i));
        s += tr.scanline_count;
    }
    if (s != t.scanlines.size()) refuse("the triangles' scanlines do not cover the records");
    for (std::size_t j = 0; j < t.scanlines.size(); ++j) {
        if (t.scanlines[j].first_pixel != px)
            refuse("scanline " + std::to_string(j) + ": first_pixel is not " + std::to_string(px));
        px += t.scanlines[j].pixel_count;
    }
    if (px != t.pixels.size()) refuse("the scanlines' pixels do not cover the records");
}

}  // namespace

// --- installing: the step tables, the pixel index, the final image --------------------------
void Player::install(std::unique_ptr<Loaded> next, const std::optional<StepName>& keep,
                     std::uint64_t fallback_k) {
    // What to find again in the new trace: the kind of the current step and its records.
    const bool had_trace = trace_ != nullptr;
    const Step old_step = had_trace ? current() : Step{};
    std::uint32_t old_mesh_vertex = kNone;
    if (had_trace && old_step.kind == Grain::Normal && old_step.record != kNone)
        old_mesh_vertex = trace_->normals[old_step.record].vertex;

    // Everything is built into locals first, then swapped in (moves that cannot throw): a
    // refusal or a failed allocation leaves the player as it was.
    const Trace& t = *next->trace;
    if (t.header.width > std::uint32_t(kMaxImageSide) ||
        t.header.height > std::uint32_t(kMaxImageSide))
        throw InputError(ErrorCode::LimitExceeded, next->label,
                         "image " + std::to_string(t.header.width) + "x" +
                             std::to_string(t.header.height) + " exceeds the largest side, " +
                             std::to_string(kMaxImageSide));
    const std::uint32_t w = t.header.width, h = t.header.height;
    check_record_order(t, next->label);
    std::vector<std::uint64_t> object_step(t.objects.size(), 0);
    std::vector<std::uint64_t> triangle_step(t.triangles.size(), 0);
    std::vector<std::uint64_t> scanline_step(t.scanlines.size(), 0);
    std::uint64_t k = 0;
    for (std::size_t o = 0; o < t.objects.size(); ++o) {
        const ObjectRecord& ob = t.objects[o];
        object_step[o] = k;
        k += 1 + std::uint64_t(ob.normal_count) + ob.vertex_count;
        for (std::uint32_t i = ob.first_triangle; i < ob.first_triangle + ob.triangle_count; ++i) {
            const TriangleRecord& tr = t.triangles[i];
            triangle_step[i] = k++;
            for (std::uint32_t s = tr.first_scanline; s < tr.first_scanline + tr.scanline_count;
                 ++s) {
                scanline_step[s] = k;
                k += 1 + std::uint64_t(t.scanlines[s].pixel_count);
            }
        }
    }
    std::vector<std::uint32_t> writer(std::size_t(w) * h, kNone);
    const std::uint8_t bg[3] = {to_byte(next->background.r), to_byte(next->background.g),
                                to_byte(next->background.b)};
    std::vector<std::uint8_t> rgb(writer.size() * 3);
    for (std::size_t i = 0; i < writer.size(); ++i) std::copy(bg, bg + 3, &rgb[3 * i]);
    std::vector<std::uint8_t> final_rgb;
    const bool have_final =
        next->image && next->image->width == int(w) && next->image->height == int(h);
    std::vector<std::uint32_t> final_writer;
    if (have_final) {
        final_rgb = to_rgb8(*next->image);  // the render's image is the last step's (tested)
    } else {
        // No render to show the end: every depth-passing pixel record, in order.
        final_writer = writer;
        final_rgb = rgb;
        for_each_written_pixel(t, [&](int x, int y, std::uint32_t i) {
            if (x < 0 || y < 0 || std::uint32_t(x) >= w || std::uint32_t(y) >= h) return;
            const std::size_t xy = std::size_t(y) * w + std::size_t(x);
            final_writer[xy] = i;
            const glm::vec3 c = written_colour(t, i);
            final_rgb[3 * xy + 0] = to_byte(c.r);
            final_rgb[3 * xy + 1] = to_byte(c.g);
            final_rgb[3 * xy + 2] = to_byte(c.b);
        });
    }

    if (!have_final) {
        rgb = final_rgb;  // shown: the end
        writer = std::move(final_writer);
    }

    // --- from here nothing throws until the seek ---
    trace_ = std::move(next->trace);
    scene_ = std::move(next->scene);
    image_ = std::move(next->image);
    stats_ = next->stats;
    label_ = std::move(next->label);
    background_ = next->background;
    last_trace_ms_ = next->ms;
    ++generation_;
    w_ = w;
    h_ = h;
    object_step_.swap(object_step);
    triangle_step_.swap(triangle_step);
    scanline_step_.swap(scanline_step);
    total_ = k;
    index_.reset();  // made when first asked for (a step back, the inspector)
    final_rgb_.swap(final_rgb);
    writer_.swap(writer);
    rgb_.swap(rgb);
    applied_ = have_final ? 0 : std::uint32_t(t.pixels.size());
    k_ = have_final || total_ == 0 ? 0 : total_ - 1;
    dirty_y0_ = 0;
    dirty_y1_ = int(h_);

    // Where to go: the same place if it still exists, else the same step number.
    constexpr std::uint64_t kNotFound = ~std::uint64_t(0);
    std::uint64_t target = kNotFound;
    if (keep && had_trace) {
        try {
            if (old_step.kind == Grain::Normal && old_mesh_vertex != kNone) {
                for (std::uint32_t i = 0; i < t.normals.size(); ++i)
                    if (t.normals[i].object == keep->object &&
                        t.normals[i].vertex == old_mesh_vertex)
                        target = step_of({RecordKind::Normals, i}).value_or(kNotFound);
            } else if (keep->kind == StepName::Kind::Pixel) {
                for (std::uint32_t r : records_at(keep->x, keep->y)) {
                    const TriangleRecord& tr =
                        t.triangles[t.scanlines[locate_pixel(t, r).scanline].triangle];
                    if (tr.object == keep->object && tr.triangle == keep->triangle)
                        target = step_of({RecordKind::Pixels, r}).value_or(kNotFound);
                }
                if (target == kNotFound) target = step_of(find_step(t, *keep)).value_or(kNotFound);
            } else {
                target = step_of(find_step(t, *keep)).value_or(kNotFound);
            }
        } catch (const InputError&) {
            target = kNotFound;  // it no longer exists: the same step number
        }
    }
    seek(target != kNotFound ? target : (keep ? fallback_k : 0));
}

// --- steps ---------------------------------------------------------------------------------
Step Player::step_at(std::uint64_t k) const {
    if (!trace_ || total_ == 0) return {};
    const Trace& t = *trace_;
    k = std::min(k, total_ - 1);
    const std::size_t o =
        std::size_t(std::upper_bound(object_step_.begin(), object_step_.end(), k) -
                    object_step_.begin()) -
        1;
    const ObjectRecord& ob = t.objects[o];
    const std::uint64_t local = k - object_step_[o];
    if (local == 0) return {Grain::Object, std::uint32_t(o)};
    if (local <= ob.normal_count)
        return {Grain::Normal, ob.first_normal + std::uint32_t(local - 1)};
    if (local <= std::uint64_t(ob.normal_count) + ob.vertex_count)
        return {Grain::Vertex, ob.first_vertex + std::uint32_t(local - 1 - ob.normal_count)};
    const auto tb = triangle_step_.begin() + ob.first_triangle;
    const auto tri =
        std::uint32_t(std::upper_bound(tb, tb + ob.triangle_count, k) - triangle_step_.begin()) - 1;
    if (triangle_step_[tri] == k) return {Grain::Triangle, tri};
    const TriangleRecord& tr = t.triangles[tri];
    const auto sb = scanline_step_.begin() + tr.first_scanline;
    const auto s =
        std::uint32_t(std::upper_bound(sb, sb + tr.scanline_count, k) - scanline_step_.begin()) - 1;
    if (scanline_step_[s] == k) return {Grain::Scanline, s};
    return {Grain::Pixel, t.scanlines[s].first_pixel + std::uint32_t(k - scanline_step_[s] - 1)};
}

namespace {

// The scanline holding pixel record p: the last one starting at or before it (an empty
// scanline starts where the next begins, so the last of equals is the one that holds p).
std::uint32_t scanline_of_pixel(const Trace& t, std::uint32_t p) {
    const auto it = std::upper_bound(
        t.scanlines.begin(), t.scanlines.end(), p,
        [](std::uint32_t v, const ScanlineRecord& r) { return v < r.first_pixel; });
    return std::uint32_t(it - t.scanlines.begin()) - 1;
}

template <class Range>
std::uint32_t object_holding(const Trace& t, std::uint32_t i, Range first) {
    std::uint32_t o = 0;
    for (std::uint32_t j = 0; j < t.objects.size(); ++j)
        if (first(t.objects[j]) <= i) o = j;
    return o;
}

}  // namespace

StepPlace Player::place_at(std::uint64_t k) const {
    StepPlace p;
    if (!trace_ || total_ == 0) return p;
    const Trace& t = *trace_;
    const Step s = step_at(k);
    switch (s.kind) {
        case Grain::Pixel:
            p.pixel = s.record;
            p.scanline = scanline_of_pixel(t, s.record);
            p.triangle = t.scanlines[p.scanline].triangle;
            break;
        case Grain::Scanline:
            p.scanline = s.record;
            p.triangle = t.scanlines[s.record].triangle;
            break;
        case Grain::Triangle:
            p.triangle = s.record;
            break;
        case Grain::Vertex:
            p.vertex = s.record;
            break;
        case Grain::Normal:
            p.normal = s.record;
            break;
        case Grain::Object:
            break;
    }
    const std::uint64_t kk = std::min(k, total_ - 1);
    p.object = std::uint32_t(std::upper_bound(object_step_.begin(), object_step_.end(), kk) -
                             object_step_.begin()) -
               1;
    return p;
}

std::optional<std::uint64_t> Player::step_of(RecordRef r) const {
    if (!trace_) return std::nullopt;
    const Trace& t = *trace_;
    const std::uint32_t i = r.index;
    switch (r.kind) {
        case RecordKind::Objects:
            if (i < t.objects.size()) return object_step_[i];
            break;
        case RecordKind::Normals:
            if (i < t.normals.size()) {
                const auto o =
                    object_holding(t, i, [](const ObjectRecord& b) { return b.first_normal; });
                return object_step_[o] + 1 + (i - t.objects[o].first_normal);
            }
            break;
        case RecordKind::Vertices:
            if (i < t.vertices.size()) {
                const auto o =
                    object_holding(t, i, [](const ObjectRecord& b) { return b.first_vertex; });
                return object_step_[o] + 1 + t.objects[o].normal_count +
                       (i - t.objects[o].first_vertex);
            }
            break;
        case RecordKind::Triangles:
            if (i < t.triangles.size()) return triangle_step_[i];
            break;
        case RecordKind::Scanlines:
            if (i < t.scanlines.size()) return scanline_step_[i];
            break;
        case RecordKind::Pixels:
            if (i < t.pixels.size()) {
                const std::uint32_t s = scanline_of_pixel(t, i);
                return scanline_step_[s] + 1 + (i - t.scanlines[s].first_pixel);
            }
            break;
        default:
            break;
    }
    return std::nullopt;
}

std::uint64_t Player::grain_count(Grain g) const {
    if (!trace_) return 0;
    const Trace& t = *trace_;
    switch (g) {
        case Grain::Object:
            return t.objects.size();
        case Grain::Normal:
            return t.normals.size();
        case Grain::Vertex:
            return t.vertices.size();
        case Grain::Triangle:
            return t.triangles.size();
        case Grain::Scanline:
            return t.scanlines.size();
        case Grain::Pixel:
            return t.pixels.size();
    }
    return 0;
}

namespace {
RecordKind kind_of(Grain g) {
    constexpr RecordKind kinds[kGrainCount] = {RecordKind::Objects,   RecordKind::Normals,
                                               RecordKind::Vertices,  RecordKind::Triangles,
                                               RecordKind::Scanlines, RecordKind::Pixels};
    return kinds[int(g)];
}
}  // namespace

bool Player::step(Grain g, int dir) {
    if (!trace_ || total_ == 0 || dir == 0) return false;
    // The records of one kind are in drawing order, so their steps increase with the index:
    // a binary search finds the next (or previous) one.
    const auto n = std::uint32_t(grain_count(g));
    const RecordKind kind = kind_of(g);
    std::uint32_t lo = 0, hi = n;  // first index whose step > k_ (dir > 0) or >= k_ (dir < 0)
    while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        const std::uint64_t s = *step_of({kind, mid});
        if (dir > 0 ? s <= k_ : s < k_)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (dir > 0) {
        if (lo >= n) return false;
        seek(*step_of({kind, lo}));
    } else {
        if (lo == 0) return false;
        seek(*step_of({kind, lo - 1}));
    }
    return true;
}

void Player::seek_to(const StepName& name) {
    if (!trace_) throw InputError(ErrorCode::BadArgument, "step", "nothing is open");
    const RecordRef r = find_step(*trace_, name, label_);
    if (const auto k = step_of(r)) seek(*k);
}

StepName Player::current_name() const {
    StepName n;
    if (!trace_ || total_ == 0) return n;
    const Trace& t = *trace_;
    const Step s = current();
    const StepPlace p = place();
    n.object = t.objects[p.object].object;
    switch (s.kind) {
        case Grain::Object:
            n.kind = StepName::Kind::WholeObject;
            break;
        case Grain::Normal:
            n.kind = StepName::Kind::MeshVertex;
            n.vertex = t.normals[s.record].vertex;
            break;
        case Grain::Vertex:
            n.kind = t.vertices[s.record].vertex == kNone ? StepName::Kind::WholeObject
                                                          : StepName::Kind::MeshVertex;
            n.vertex = t.vertices[s.record].vertex == kNone ? 0 : t.vertices[s.record].vertex;
            break;
        case Grain::Triangle:
            n.kind = StepName::Kind::MeshTriangle;
            n.triangle = t.triangles[s.record].triangle;
            break;
        case Grain::Scanline:
            n.kind = StepName::Kind::Scanline;
            n.triangle = t.triangles[p.triangle].triangle;
            n.y = t.scanlines[s.record].y;
            break;
        case Grain::Pixel: {
            n.kind = StepName::Kind::Pixel;
            n.triangle = t.triangles[p.triangle].triangle;
            const ScanlineRecord& sl = t.scanlines[p.scanline];
            n.x = sl.first_x + int(s.record - sl.first_pixel);
            n.y = sl.y;
            break;
        }
    }
    return n;
}

// --- the image -----------------------------------------------------------------------------
std::uint32_t Player::pixels_before(std::uint64_t k) const {
    const Trace& t = *trace_;
    if (k >= total_) return std::uint32_t(t.pixels.size());
    const Step s = step_at(k);
    if (s.kind == Grain::Pixel) return s.record;
    // The first scanline whose step is at or after k: its pixels are the first not before k.
    const auto it = std::lower_bound(scanline_step_.begin(), scanline_step_.end(), k);
    if (it == scanline_step_.end()) return std::uint32_t(t.pixels.size());
    return t.scanlines[std::size_t(it - scanline_step_.begin())].first_pixel;
}

const PixelIndex& Player::pixel_index() const {
    if (!index_) index_ = std::make_unique<PixelIndex>(make_pixel_index(*trace_));
    return *index_;
}

std::pair<int, int> Player::take_dirty_rows() {
    const std::pair<int, int> rows{dirty_y0_, dirty_y1_};
    dirty_y0_ = int(h_);
    dirty_y1_ = 0;
    return rows;
}

void Player::set_pixel_from(std::size_t xy, std::uint32_t record) {
    writer_[xy] = record;
    const int y = int(xy / w_);
    dirty_y0_ = std::min(dirty_y0_, y);
    dirty_y1_ = std::max(dirty_y1_, y + 1);
    const glm::vec3 c = record == kNone ? background_ : written_colour(*trace_, record);
    rgb_[3 * xy + 0] = to_byte(c.r);
    rgb_[3 * xy + 1] = to_byte(c.g);
    rgb_[3 * xy + 2] = to_byte(c.b);
}

void Player::apply_forward(std::uint32_t to) {
    const Trace& t = *trace_;
    if (applied_ >= to) return;
    // Walk the scanlines rather than locate each pixel: x and y follow from the span.
    std::uint32_t s = scanline_of_pixel(t, applied_);
    for (std::uint32_t i = applied_; i < to; ++i) {
        while (i >= t.scanlines[s].first_pixel + t.scanlines[s].pixel_count) ++s;
        if (!(t.pixels[i].flags & PixelDepthPass)) continue;
        const ScanlineRecord& sl = t.scanlines[s];
        const std::uint32_t x = sl.first_x + (i - sl.first_pixel), y = sl.y;
        if (x < w_ && y < h_) set_pixel_from(std::size_t(y) * w_ + x, i);
    }
    applied_ = to;
}

void Player::rewind(std::uint32_t to) {
    const Trace& t = *trace_;
    if (to >= applied_) return;
    if (applied_ - to > to) {  // the short way: a fresh image, then forwards
        for (std::size_t xy = 0; xy < writer_.size(); ++xy)
            if (writer_[xy] != kNone) set_pixel_from(xy, kNone);
        applied_ = 0;
        apply_forward(to);
        return;
    }
    std::uint32_t s = scanline_of_pixel(t, applied_ - 1);
    for (std::uint32_t i = applied_; i-- > to;) {
        while (i < t.scanlines[s].first_pixel) --s;
        const ScanlineRecord& sl = t.scanlines[s];
        const std::uint32_t x = sl.first_x + (i - sl.first_pixel), y = sl.y;
        if (x >= w_ || y >= h_) continue;
        const std::size_t xy = std::size_t(y) * w_ + x;
        if (writer_[xy] != i) continue;  // not the one shown (or already taken back)
        // The pixel's writer before `to`: the last depth-passing record there before it.
        std::uint32_t before = kNone;
        for (std::uint32_t r : seek_pixel(t, pixel_index(), int(x), int(y))) {
            if (r >= to) break;
            if (t.pixels[r].flags & PixelDepthPass) before = r;
        }
        set_pixel_from(xy, before);
    }
    applied_ = to;
}

void Player::seek(std::uint64_t k) {
    if (!trace_ || total_ == 0) {
        k_ = 0;
        return;
    }
    k_ = std::min(k, total_ - 1);
    const std::uint32_t want = pixels_before(k_ + 1);
    if (want > applied_)
        apply_forward(want);
    else
        rewind(want);
}

// --- the inspector -------------------------------------------------------------------------
std::vector<std::uint32_t> Player::records_at(int x, int y) const {
    if (!trace_ || x < 0 || y < 0 || std::uint32_t(x) >= w_ || std::uint32_t(y) >= h_) return {};
    return seek_pixel(*trace_, pixel_index(), x, y);
}

std::uint32_t Player::final_writer(int x, int y) const {
    std::uint32_t w = kNone;
    for (std::uint32_t r : records_at(x, y))
        if (trace_->pixels[r].flags & PixelDepthPass) w = r;
    return w;
}

// --- formulas ------------------------------------------------------------------------------
std::vector<DerivationLine> Player::formula_lines(const DerivationOptions& o) const {
    std::vector<DerivationLine> out;
    if (!trace_ || total_ == 0) return out;
    const Trace& t = *trace_;
    const Step s = current();
    const auto statement = [](std::string text, RecordRef r) {
        DerivationLine l;
        l.text = std::move(text);
        l.record = r;
        return l;
    };
    const bool ja = o.language != Language::English;
    switch (s.kind) {
        case Grain::Object:
            out = course::derive_object_lines(t, s.record, o, course::DerivationForm::Step);
            break;
        case Grain::Normal: {
            // The averaging lines of derive_vertex_lines, for the vertex record of this normal.
            const NormalRecord& n = t.normals[s.record];
            const ObjectRecord& ob = t.objects[place().object];
            for (std::uint32_t v = ob.first_vertex; v < ob.first_vertex + ob.vertex_count; ++v) {
                if (t.vertices[v].vertex != n.vertex) continue;
                for (DerivationLine& l : derive_vertex_lines(t, v, o))
                    if (l.record.kind == RecordKind::Normals) out.push_back(std::move(l));
                break;
            }
            if (out.empty())
                out.push_back(statement((ja ? "頂点 " : "vertex ") + std::to_string(n.vertex) +
                                            ": N_v = " + format_rgb(n.N_v, o.precision),
                                        {RecordKind::Normals, s.record}));
            break;
        }
        case Grain::Vertex:
            out = derive_vertex_lines(t, s.record, o);
            break;
        case Grain::Triangle:
            out = course::derive_triangle_lines(t, s.record, o, course::DerivationForm::Step);
            break;
        case Grain::Scanline:
            out = derive_scanline_lines(t, s.record, o);
            break;
        case Grain::Pixel:
            out = derive_pixel_lines(t, s.record, o);
            break;
    }
    return out;
}

}  // namespace shadelab::app
