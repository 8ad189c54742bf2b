// Two players stepping together (side_by_side.h).
#include "shadelab/app/side_by_side.h"

#include <algorithm>

#include "shadelab/error.h"

namespace shadelab::app {

namespace {

// The triangle record of `b` that is triangle record i of `a`: the same object, mesh triangle
// and clip part (the same index when the traces agree that far).
std::optional<std::uint32_t> same_triangle(const Trace& a, std::uint32_t i, const Trace& b) {
    const TriangleRecord& t = a.triangles[i];
    const auto same = [&](const TriangleRecord& u) {
        return u.object == t.object && u.triangle == t.triangle && u.clip_part == t.clip_part;
    };
    if (i < b.triangles.size() && same(b.triangles[i])) return i;
    for (std::uint32_t j = 0; j < b.triangles.size(); ++j)
        if (same(b.triangles[j])) return j;
    return std::nullopt;
}

// A player's final image as linear colours (the render's own image, else the last
// depth-passing pixel record of each pixel, the background elsewhere): what differing_pixels
// compares, as the grader does.
std::vector<glm::vec3> final_colours(const Player& p) {
    const std::size_t w = std::size_t(p.width()), h = std::size_t(p.height());
    const Image* image = p.rendered();
    if (image && std::size_t(image->width) == w && std::size_t(image->height) == h)
        return image->color;
    const Trace& t = p.trace();
    std::vector<glm::vec3> colours(w * h, p.background());
    for_each_written_pixel(t, [&](int x, int y, std::uint32_t i) {
        if (x >= 0 && y >= 0 && std::size_t(x) < w && std::size_t(y) < h)
            colours[std::size_t(y) * w + std::size_t(x)] = written_colour(t, i);
    });
    return colours;
}

std::optional<std::uint32_t> same_object(const Trace& a, std::uint32_t i, const Trace& b) {
    const std::uint32_t object = a.objects[i].object;
    if (i < b.objects.size() && b.objects[i].object == object) return i;
    for (std::uint32_t j = 0; j < b.objects.size(); ++j)
        if (b.objects[j].object == object) return j;
    return std::nullopt;
}

}  // namespace

StepMatch same_step(const Player& from, const Player& to) {
    if (from.empty() || to.empty() || from.step_count() == 0 || to.step_count() == 0) return {};
    const Trace &a = from.trace(), &b = to.trace();
    const Step s = from.current();
    const StepPlace at = from.place();
    const auto go = [&](RecordKind kind, std::uint32_t i, Follow how) {
        const std::optional<std::uint64_t> k = to.step_of({kind, i});
        return k ? StepMatch{k, how} : StepMatch{};
    };
    // The object, when nothing finer is found.
    const auto object = [&]() {
        const auto o = same_object(a, at.object, b);
        return o ? go(RecordKind::Objects, *o, Follow::Parent) : StepMatch{};
    };
    switch (s.kind) {
        case Grain::Object: {
            const auto o = same_object(a, s.record, b);
            return o ? go(RecordKind::Objects, *o, Follow::Same) : StepMatch{};
        }
        case Grain::Normal: {
            const NormalRecord& n = a.normals[s.record];
            const auto same = [&](const NormalRecord& m) {
                return m.object == n.object && m.vertex == n.vertex;
            };
            if (s.record < b.normals.size() && same(b.normals[s.record]))
                return go(RecordKind::Normals, s.record, Follow::Same);
            for (std::uint32_t j = 0; j < b.normals.size(); ++j)
                if (same(b.normals[j])) return go(RecordKind::Normals, j, Follow::Same);
            return object();
        }
        case Grain::Vertex: {
            const VertexRecord& v = a.vertices[s.record];
            // A clip vertex has no mesh vertex: the same record when it is a clip vertex of the
            // same object and edge there too.
            const auto same = [&](const VertexRecord& u) {
                return u.object == v.object && u.vertex == v.vertex &&
                       (v.vertex != kNone ||
                        (u.clip_from == v.clip_from && u.clip_to == v.clip_to));
            };
            if (s.record < b.vertices.size() && same(b.vertices[s.record]))
                return go(RecordKind::Vertices, s.record, Follow::Same);
            if (v.vertex != kNone)
                for (std::uint32_t j = 0; j < b.vertices.size(); ++j)
                    if (same(b.vertices[j])) return go(RecordKind::Vertices, j, Follow::Same);
            return object();
        }
        case Grain::Triangle: {
            const auto t = same_triangle(a, s.record, b);
            return t ? go(RecordKind::Triangles, *t, Follow::Same) : object();
        }
        case Grain::Scanline:
        case Grain::Pixel: {
            const auto t = same_triangle(a, at.triangle, b);
            if (!t) return object();
            const ScanlineRecord& sl = a.scanlines[at.scanline];
            const std::optional<std::uint32_t> row = seek_scanline(b, *t, sl.y);
            if (!row) return go(RecordKind::Triangles, *t, Follow::Parent);
            if (s.kind == Grain::Scanline) return go(RecordKind::Scanlines, *row, Follow::Same);
            const ScanlineRecord& other = b.scanlines[*row];
            const int column = sl.first_x + int(s.record - sl.first_pixel);
            const int q = column - int(other.first_x);
            if (q < 0 || q >= int(other.pixel_count))
                return go(RecordKind::Scanlines, *row, Follow::Parent);
            return go(RecordKind::Pixels, other.first_pixel + std::uint32_t(q), Follow::Same);
        }
    }
    return {};
}

void SideBySide::open(std::shared_ptr<Player> reference, std::shared_ptr<Player> student,
                      PairRole role) {
    if (!reference || !student || reference->empty() || student->empty())
        throw InputError(ErrorCode::BadArgument, "side by side", "both traces must be open");
    if (reference->width() != student->width() || reference->height() != student->height())
        throw InputError(
            ErrorCode::BadArgument, student->label(),
            "is " + std::to_string(student->width()) + "×" + std::to_string(student->height()) +
                " pixels but " + reference->label() + " is " + std::to_string(reference->width()) +
                "×" + std::to_string(reference->height()) +
                ": traces of different sizes cannot be compared pixel by pixel (render both "
                "at one size, e.g. shadelab render --size)");
    reference_ = std::move(reference);
    student_ = std::move(student);
    role_ = role;
    compared_generation_[0] = compared_generation_[1] = ~0ull;
    followed_k_ = followed_generation_ = ~0ull;
    compare();
    follow();
}

void SideBySide::close() {
    reference_.reset();
    student_.reset();
    first_.reset();
    mask_.clear();
    differing_ = 0;
}

void SideBySide::compare() {
    first_ = compare_traces(reference_->trace(), student_->trace());
    mask_ = differing_pixels(final_colours(*reference_), final_colours(*student_));
    differing_ = std::size_t(std::count(mask_.begin(), mask_.end(), std::uint8_t(1)));
    compared_generation_[0] = reference_->generation();
    compared_generation_[1] = student_->generation();
}

Follow SideBySide::follow() {
    if (!active()) return Follow::Missing;
    if (compared_generation_[0] != reference_->generation() ||
        compared_generation_[1] != student_->generation()) {
        if (reference_->width() != student_->width() ||
            reference_->height() != student_->height()) {
            close();
            return Follow::Missing;
        }
        compare();
        followed_k_ = ~0ull;
    }
    if (followed_k_ == reference_->step_index() && followed_generation_ == reference_->generation())
        return follow_;
    const StepMatch m = same_step(*reference_, *student_);
    if (m.step) student_->seek(*m.step);
    follow_ = m.how;
    followed_k_ = reference_->step_index();
    followed_generation_ = reference_->generation();
    return follow_;
}

bool SideBySide::step(Grain g, int dir) {
    if (!active()) return false;
    const bool moved = reference_->step(g, dir);
    follow();
    return moved;
}

void SideBySide::seek(std::uint64_t k) {
    if (!active()) return;
    reference_->seek(k);
    follow();
}

bool SideBySide::go_to_first_difference() {
    if (!active() || !first_ || first_->want_record.kind == RecordKind::None) return false;
    const std::optional<std::uint64_t> k = reference_->step_of(first_->want_record);
    if (!k) return false;
    reference_->seek(*k);
    if (const std::optional<std::uint64_t> j = student_->step_of(first_->got_record)) {
        student_->seek(*j);
        follow_ = Follow::Same;
        followed_k_ = reference_->step_index();
        followed_generation_ = reference_->generation();
    } else {
        follow();
    }
    return true;
}

bool SideBySide::differs_at(int x, int y) const {
    if (!active() || x < 0 || y < 0 || x >= reference_->width() || y >= reference_->height())
        return false;
    const std::size_t i = std::size_t(y) * std::size_t(reference_->width()) + std::size_t(x);
    return i < mask_.size() && mask_[i] != 0;
}

// --- the formula panel of the pair ---------------------------------------------------------
namespace {

bool same_kind(const DerivationLine& a, const DerivationLine& b) {
    return a.depth == b.depth && a.formula == b.formula && a.name == b.name && a.label == b.label;
}

void add(std::vector<ComparedLine>& out, const DerivationLine& l, const DerivationLine* other) {
    const std::vector<std::string> mine = to_text({l});
    const std::vector<std::string> theirs = other ? to_text({*other}) : std::vector<std::string>{};
    for (std::size_t i = 0; i < mine.size(); ++i) {
        // Printed line by line: a stacked formula's symbolic line agrees, its numbers may not.
        const bool differs = !other || mine.size() != theirs.size() || mine[i] != theirs[i];
        out.push_back({l.formula.has_value(), differs, mine[i]});
    }
}

}  // namespace

ComparedFormulas compare_formula_text(const Player& reference, const Player& student,
                                      Language lang) {
    ComparedFormulas out;
    if (reference.empty() || student.empty() || reference.step_count() == 0) return out;
    out.heading = to_string(reference.current_name());
    const DerivationOptions o = derivation_options(lang);
    const std::vector<DerivationLine> a = reference.formula_lines(o), b = student.formula_lines(o);
    // Each reference line with the next student line of the same formula (a few lines ahead
    // at most): the lines skipped over are the student's alone.
    constexpr std::size_t kLookAhead = 8;
    std::size_t j = 0;
    for (const DerivationLine& l : a) {
        std::size_t match = b.size();
        for (std::size_t k = j; k < b.size() && k < j + kLookAhead; ++k)
            if (same_kind(l, b[k])) {
                match = k;
                break;
            }
        if (match == b.size()) {
            add(out.reference, l, nullptr);
            continue;
        }
        for (; j < match; ++j) add(out.student, b[j], nullptr);
        add(out.reference, l, &b[match]);
        add(out.student, b[match], &l);
        j = match + 1;
    }
    for (; j < b.size(); ++j) add(out.student, b[j], nullptr);
    return out;
}

std::string difference_summary(const SideBySide& pair, Language lang) {
    if (!pair.active()) return "";
    const bool ja = lang != Language::English, en = lang != Language::Japanese;
    const auto say = [&](const std::string& j, const std::string& e) {
        return ja && en ? j + " (" + e + ")" : ja ? j : e;
    };
    const std::optional<TraceDifference>& d = pair.first_difference();
    std::string out;
    if (!d) {
        out = say("違いなし: 2 つのトレースはすべてのレコードで一致",
                  "no difference: the traces agree record by record");
    } else {
        std::string where = d->step ? to_string(*d->step)
                            : d->record_count
                                ? std::string(to_string(d->stage))
                                : "clip vertex record " + std::to_string(d->clip_vertex);
        out = say("最初の違い", "first difference") + ": " + where + " (" +
              std::string(to_string(d->stage)) + ")";
        if (!d->fields.empty()) {
            const FieldDifference& f = d->fields.front();
            const bool graded = pair.role() == PairRole::Graded;
            out += ": " + f.field + " " + (graded ? say("期待値", "expected") : say("左", "left")) +
                   " " + f.want + ", " + (graded ? say("結果", "got") : say("右", "right")) + " " +
                   f.got;
            if (d->fields.size() > 1)
                out += en && !ja ? " (and " + std::to_string(d->fields.size() - 1) + " more)"
                                 : " (他に " + std::to_string(d->fields.size() - 1) + " 個)";
        }
    }
    const std::size_t n = pair.differing_pixel_count();
    const std::size_t total =
        std::size_t(pair.reference().width()) * std::size_t(pair.reference().height());
    out += " · " + say("色の違う画素", "pixels whose colour differs") + ": " + std::to_string(n) +
           " / " + std::to_string(total);
    return out;
}

}  // namespace shadelab::app
