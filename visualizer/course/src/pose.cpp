// Posing a question: the step's state with its random parameters drawn, its render, the
// step's target in the trace, and the answer read from the records (a number, the choices
// and the right one, the pixel), with the typical slips and the derivation.
//
// Index of this file
//   [SECTION] Choice questions
//   [SECTION] Pixel questions
//   [SECTION] Posing
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "question_internal.h"
#include "shadelab/course/step_view.h"
#include "shadelab/error.h"

namespace shadelab::course {

namespace {

std::string vertex_label(const Trace& t, std::uint32_t v) {
    const VertexRecord& r = t.vertices[v];
    const std::string at = "(" + num(r.x, 1) + ", " + num(r.y, 1) + ")";
    return r.vertex == kNone ? "clip vertex at " + at : "v" + std::to_string(r.vertex) + " " + at;
}

// Every pixel's final owner: the object and the pixel record that set its colour.
struct Owner {
    std::uint32_t object = kNone;
    std::uint32_t pixel = kNone;
};
std::vector<Owner> owners(const Trace& t) {
    std::vector<Owner> out(std::size_t(t.header.width) * t.header.height);
    for (const ScanlineRecord& sl : t.scanlines) {
        const std::uint32_t object = t.triangles[sl.triangle].object;
        for (std::uint32_t i = 0; i < sl.pixel_count; ++i) {
            const std::uint32_t p = sl.first_pixel + i;
            if (!(t.pixels[p].flags & PixelDepthPass)) continue;
            out[std::size_t(sl.y) * t.header.width + sl.first_x + i] = {object, p};
        }
    }
    return out;
}

// A number read from a colour (or a vector) in one channel: the same quantity in the two
// other channels, each the slip of a wrong channel (after the other slips: a value that is
// both is named by its formula).
void channel_slips(QuestionInstance& q, const std::string& place) {
    const bool vector = q.question.quantity == Quantity::N_v;
    switch (q.question.quantity) {
        case Quantity::I_p:
        case Quantity::L_d:
        case Quantity::L_r:
        case Quantity::L_c:
        case Quantity::L_t:
        case Quantity::I_a:
        case Quantity::I_b:
        case Quantity::I_vertex:
        case Quantity::N_v:
        case Quantity::model_L_d:
        case Quantity::model_L_r:
        case Quantity::model_L_c:
        case Quantity::model_L:
            break;
        default:
            return;
    }
    const std::string names = vector ? "xyz" : "rgb";
    const char asked = q.question.channel;
    for (char c : names) {
        if (c == asked) continue;
        QuestionInstance other = q;
        other.question.channel = c;
        other.slips.clear();
        switch (q.question.quantity) {
            case Quantity::I_a:
            case Quantity::I_b:
                number_at_scanline(other, place);
                break;
            case Quantity::I_vertex:
            case Quantity::N_v:
                number_at_vertex(other, place);
                break;
            case Quantity::model_L_d:
            case Quantity::model_L_r:
            case Quantity::model_L_c:
            case Quantity::model_L:
                number_from_angles(other);
                break;
            default:
                number_at_pixel(other, place);
                break;
        }
        add_slip(q,
                 {std::string("別のチャンネル (") + c + "、問われたのは " + asked + ")",
                  std::string("the ") + c + " channel for the asked " + asked},
                 quantity_label(other).en, other.expected);
    }
}

}  // namespace

// ------------------------------------------------------------------------------------------
// [SECTION] Choice questions
// ------------------------------------------------------------------------------------------

void pose_choice(QuestionInstance& q, const std::string& place) {
    const Trace& t = q.rendered.trace;
    switch (q.question.quantity) {
        case Quantity::vertex_1:
        case Quantity::vertex_2:
        case Quantity::vertex_3: {
            const ScanlineRecord& sl = t.scanlines[q.record->index];
            const TriangleRecord& tri = t.triangles[sl.triangle];
            const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
            const std::size_t k = q.question.quantity == Quantity::vertex_1   ? 0
                                  : q.question.quantity == Quantity::vertex_2 ? 1
                                                                              : 2;
            for (std::uint32_t v : tri.v) {
                const std::string id = t.vertices[v].vertex == kNone
                                           ? "c" + std::to_string(v)
                                           : "v" + std::to_string(t.vertices[v].vertex);
                // The choice's id names the vertex; its label says where it is on screen.
                const std::string at =
                    "(" + num(t.vertices[v].x, 1) + ", " + num(t.vertices[v].y, 1) + ")";
                if (v == role[k]) q.correct_choice = q.choices.size();
                q.choices.push_back({id, {"画面上 " + at, "on screen at " + at}});
            }
            const bool upper = sl.half == 0;
            q.reason = {
                std::string("頂点 1 は交差する 2 辺が共有する頂点: "
                            "中間の頂点より上では一番上、下では一番下。") +
                    "この走査線 y_p = " + num(y_p(sl), 1) + " は" + (upper ? "上半分" : "下半分") +
                    "なので 1 = " + vertex_label(t, role[0]) + ", 2 = " + vertex_label(t, role[1]) +
                    ", 3 = " + vertex_label(t, role[2]),
                std::string(
                    "vertex 1 is the one both crossed edges share: the top vertex above the "
                    "middle vertex, the bottom one below it. Scanline y_p = ") +
                    num(y_p(sl), 1) + " is in the " + (upper ? "upper" : "lower") +
                    " half, so 1 = " + vertex_label(t, role[0]) +
                    ", 2 = " + vertex_label(t, role[1]) + ", 3 = " + vertex_label(t, role[2])};
            derive_why(q, *q.record);
            break;
        }
        case Quantity::transparent_end: {
            const Material m = question_material(q);
            if (m.K_0 == m.K_1) no_source(place, "K_0 = K_1: neither end is more transparent");
            const float head_on = transmission_K_t(m.K_0, m.K_1, m.p, 1.0f);
            const float grazing = transmission_K_t(m.K_0, m.K_1, m.p, 0.0f);
            q.choices = {{"K_0", {"β = 0°、正面", "β = 0°, head-on"}},
                         {"K_1", {"β = 90°、輪郭", "β = 90°, at the rim"}}};
            q.correct_choice = head_on > grazing ? 0 : 1;
            const std::string numbers = "K_t(β = 0°) = " + num(head_on) +
                                        ", K_t(β = 90°) = " + num(grazing) +
                                        " (K_0 = " + num(m.K_0) + ", K_1 = " + num(m.K_1) +
                                        ", p = " + format_exponent(m.p) + ")";
            q.reason = {
                "式 L_t = K_t · L_b + (1 − K_t) · L_p' では K_t は背景の重み: K_t が大きいほど"
                "透けて見える。" +
                    numbers +
                    "。スライドの「K_t = 1 で不透明」という"
                    "ラベルは式と逆になっている",
                "in L_t = K_t · L_b + (1 − K_t) · L_p', K_t weighs the background: the larger "
                "K_t, the more you see through. " +
                    numbers +
                    ". The slide's label "
                    "\"K_t = 1: opaque\" says the opposite of its formula"};
            break;
        }
        case Quantity::costliest_mode: {
            const ShadingMode modes[3] = {ShadingMode::Flat, ShadingMode::Gouraud,
                                          ShadingMode::Phong};
            std::uint64_t counts[3] = {};
            std::string list;
            for (int i = 0; i < 3; ++i) {
                RenderOptions o = q.state.options;
                o.shading = modes[i];
                Image image;
                counts[i] = render(q.state.scene, o, image).lighting_evaluations;
                q.choices.push_back({std::string(to_string(modes[i])),
                                     {mode_name_ja(modes[i]), i == 0   ? "flat shading"
                                                              : i == 1 ? "Gouraud shading"
                                                                       : "Phong shading"}});
                list += (i ? ", " : "") + std::string(to_string(modes[i])) + " " +
                        std::to_string(counts[i]);
            }
            q.correct_choice = std::size_t(std::max_element(counts, counts + 3) - counts);
            q.mode_counts.assign(counts, counts + 3);
            q.reason = {"局所照明モデルの評価回数: " + list +
                            "（フラットは面ごと、グーローは頂点ごと、フォンは画素ごと）",
                        "evaluations of the local model: " + list +
                            " (flat: once per face, Gouraud: per vertex, Phong: per pixel)"};
            break;
        }
        case Quantity::conceptual: {
            // The lesson's own options; the feedback says why of the one picked and the right one.
            for (std::size_t i = 0; i < q.question.options.size(); ++i) {
                const ConceptOption& o = q.question.options[i];
                q.choices.push_back({o.id, o.label});
                if (o.correct) {
                    q.correct_choice = i;
                    q.reason = o.why;
                }
            }
            break;
        }
        case Quantity::in_shadow: {
            const std::uint32_t k = pixel_lighting(t, q.record->index, place);
            if (t.header.light_count == 0) no_source(place, "the scene has no light");
            const LightTermRecord& lt = t.light_terms[first_light_term(t, k)];
            q.choices = {{"yes", {"影の中", "in shadow"}}, {"no", {"光が届く", "lit"}}};
            const bool blocked = ShadowResult(lt.shadow) == ShadowResult::Blocked;
            q.correct_choice = blocked ? 0 : 1;
            q.reason = {
                blocked ? "光源とこの点の間に遮る物がある: L_d = L_r = 0、残るのは環境光 L_c だけ"
                        : "光源からこの点が見える: 影ではない",
                blocked ? "an occluder lies between the light and this point: L_d = L_r = 0, "
                          "only the ambient L_c remains"
                        : "the light sees this point: it is not in shadow"};
            derive_why(q, *q.record);
            break;
        }
        default:
            break;
    }
}

// ------------------------------------------------------------------------------------------
// [SECTION] Pixel questions
// ------------------------------------------------------------------------------------------

void pose_pixel(QuestionInstance& q, const std::string& place) {
    const std::uint32_t object = q.question.object.value_or(0);
    std::uint32_t best = kNone, best_diffuse = kNone;
    float best_value = -1.0f, best_diffuse_value = -1.0f;
    if (q.question.quantity == Quantity::highlight) {
        // Where the highlight is under Phong shading: the largest L_r over the object.
        StepState st = q.state;
        st.options.shading = ShadingMode::Phong;
        q.rendered = render_state(st);
        const Trace& t = q.rendered.trace;
        const std::vector<Owner> own = owners(t);
        for (std::size_t i = 0; i < own.size(); ++i) {
            if (own[i].object != object) continue;
            const PixelPlace at = locate_pixel(t, own[i].pixel);
            if (at.lighting == kNone) continue;
            const LightingRecord& r = t.lightings[at.lighting];
            const float L_r = r.L_r.x + r.L_r.y + r.L_r.z, L_d = r.L_d.x + r.L_d.y + r.L_d.z;
            if (L_r > best_value) best_value = L_r, best = own[i].pixel;
            if (L_d > best_diffuse_value) best_diffuse_value = L_d, best_diffuse = own[i].pixel;
        }
        if (best == kNone || best_value <= 0.0f)
            no_source(place, "object " + std::to_string(object) + " has no highlight in the image");
        q.reason = {
            "ハイライトは R が視点を向く所 (cos α が最大、L_r = K_r · L_p · cos^n α が最大)",
            "the highlight is where R points at the viewer (cos α largest, so "
            "L_r = K_r · L_p · cos^n α largest)"};
    } else {
        const Trace& t = q.rendered.trace;
        const std::vector<Owner> own = owners(t);
        for (std::size_t i = 0; i < own.size(); ++i) {
            if (own[i].object != object) continue;
            const glm::vec3 c = q.rendered.image.color[i];
            const float v = c.x + c.y + c.z;
            if (v > best_value) best_value = v, best = own[i].pixel;
        }
        if (best == kNone)
            no_source(place, "object " + std::to_string(object) + " is not in the image");
        q.reason = {"画像の中でこの物体の最も明るい画素",
                    "the brightest pixel of this object in the image"};
    }
    const Trace& t = q.rendered.trace;
    const PixelPlace at = locate_pixel(t, best);
    q.x = at.x;
    q.y = at.y;
    q.record = RecordRef{RecordKind::Pixels, best};
    diffuse_pixel_slip(q, t, best_diffuse);
    derive_why(q, *q.record);
}

// ------------------------------------------------------------------------------------------
// [SECTION] Posing
// ------------------------------------------------------------------------------------------

QuestionInstance pose(const Lesson& lesson, std::size_t step, std::uint64_t attempt,
                      Rendered* same_state) {
    const Step& s = lesson.steps.at(step);
    const std::string place = lesson.file + ": /steps/" + std::to_string(step) + "/question";
    if (!s.question) throw InputError(ErrorCode::BadArgument, place, "the step asks no question");
    QuestionInstance q;
    q.step = step;
    q.attempt = attempt;
    q.question = *s.question;
    q.state = state_at(lesson, step);
    if (q.question.random) draw_random(q, lesson, place);
    q.prompt = q.question.prompt;
    if (!q.drawn.empty()) {
        q.prompt.ja += "（" + q.drawn_ja + "）";
        q.prompt.en += " (" + q.drawn + ")";
    }
    if (same_state && !q.question.random)
        q.rendered = std::move(*same_state);
    else
        q.rendered = render_state(q.state);
    if (s.target) q.record = find_step(q.rendered.trace, *s.target, place);
    switch (q.question.kind) {
        case QuestionKind::Number:
            switch (q.question.quantity) {
                case Quantity::x_a:
                case Quantity::x_b:
                case Quantity::I_a:
                case Quantity::I_b:
                case Quantity::N_a:
                case Quantity::N_b:
                    number_at_scanline(q, place);
                    derive_why(q, *q.record);
                    break;
                case Quantity::I_vertex:
                case Quantity::m:
                case Quantity::N_v:
                    number_at_vertex(q, place);
                    derive_why(q, *q.record);
                    break;
                case Quantity::lighting_evaluations:
                    number_of_evaluations(q);
                    break;
                case Quantity::model_L_d:
                case Quantity::model_L_r:
                case Quantity::model_L_c:
                case Quantity::model_K_t:
                case Quantity::model_L:
                    number_from_angles(q);
                    break;
                default:
                    number_at_pixel(q, place);
                    derive_why(q, *q.record);
                    break;
            }
            break;
        case QuestionKind::Choice:
            pose_choice(q, place);
            break;
        case QuestionKind::Pixel:
            pose_pixel(q, place);
            break;
    }
    if (q.question.kind == QuestionKind::Number && !std::isfinite(q.expected))
        no_source(place, "the computed answer is not a finite number");
    if (q.question.kind == QuestionKind::Number) channel_slips(q, place);
    return q;
}

ShownStep shown_step(const Lesson& lesson, std::size_t step, std::uint64_t attempt) {
    ShownStep out;
    if (lesson.steps.at(step).question) {
        out.question = pose(lesson, step, attempt);
        out.state = out.question->state;
        out.rendered = out.question->rendered;
    } else {
        out.state = state_at(lesson, step);
        out.rendered = render_state(out.state);
    }
    return out;
}

}  // namespace shadelab::course
