// The views beside the canvas, one per tab: the inspector of a pixel, the parameters (which
// re-trace), the normal averaging at a vertex in an orbit view, the lighting at the lit point;
// and the comparison of flat, Gouraud and Phong, drawn in the canvas's place.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/course/step_view.h"
#include "shadelab/formula.h"

namespace shadelab::app::player_ui {

void draw_inspector(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    if (ui.inspect_x < 0) {
        wrapped_line(label(Text::InspectorHint, lang), kDimText);
        return;
    }
    const std::uint32_t writer = p.final_writer(ui.inspect_x, ui.inspect_y);
    if (writer != kNone) {
        if (ImGui::Button(
                (fit_caption(label(Text::SeekToWriter, lang), row_width()) + "###seekwriter")
                    .c_str()))
            p.seek(*p.step_of({RecordKind::Pixels, writer}));
        probe_item("seek to writer");
    }
    // Each record line wrapped to the panel (never inside a number), so that its last word,
    // "written" or "hidden", is never cut at the edge.
    ImGui::BeginChild("inspector_text", ImVec2(0, 0), false);
    for (const std::string& l :
         inspector_text(p, ui.inspect_x, ui.inspect_y, lang, ui.conceal ? &*ui.conceal : nullptr)) {
        ImGui::BeginGroup();
        wrapped_line(l, ImGui::GetStyle().Colors[ImGuiCol_Text]);
        ImGui::EndGroup();
        probe_item("inspector line");
    }
    ImGui::EndChild();
}

void draw_parameters(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    if (!p.has_scene()) {
        ImGui::TextColored(kDimText, "%s", label(Text::NoScene, lang).c_str());
        return;
    }
    Scene& scene = p.scene();
    bool changed = false;
    // Shading mode: the scene's, or one for the whole render.
    const char* modes[] = {"flat", "gouraud", "phong"};
    int mode = p.settings().shading ? int(*p.settings().shading) + 1 : 0;
    const std::string scene_modes = label(Text::SceneModes, lang);
    const char* items[] = {scene_modes.c_str(), modes[0], modes[1], modes[2]};
    if (ImGui::Combo((label(Text::ShadingLabel, lang) + "###shading").c_str(), &mode, items, 4)) {
        p.settings().shading =
            mode == 0 ? std::nullopt : std::optional<ShadingMode>(ShadingMode(mode - 1));
        changed = true;
    }
    int* size = ui.size_field.data();
    if (ui.size_generation != p.generation()) {
        size[0] = p.width();
        size[1] = p.height();
        ui.size_generation = p.generation();
    }
    ImGui::SetNextItemWidth(10.0f * ImGui::GetFontSize());
    ImGui::InputInt2((label(Text::ImageSize, lang) + "###size").c_str(), size);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::Apply, lang) + "###applysize").c_str())) {
        p.settings().width = std::clamp(size[0], 1, kMaxImageSide);
        p.settings().height = std::clamp(size[1], 1, kMaxImageSide);
        changed = true;
    }
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        Material& mat = scene.materials[m];
        ImGui::PushID(int(m));
        if (ImGui::CollapsingHeader((label(Text::Material, lang) + ": " + mat.name).c_str(),
                                    m == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            changed |= ImGui::ColorEdit3(label(Text::DiffuseK, lang).c_str(), &mat.K_d.x);
            bool schlick = mat.specular == SpecularModel::Schlick;
            if (ImGui::Checkbox(label(Text::KrSchlick, lang).c_str(), &schlick)) {
                mat.specular = schlick ? SpecularModel::Schlick : SpecularModel::Constant;
                changed = true;
            }
            float kr = mat.K_r.r;
            if (ImGui::SliderFloat(label(Text::KrValue, lang).c_str(), &kr, 0.0f, 1.0f, "%.3f")) {
                mat.K_r = glm::vec3(kr);
                changed = true;
            }
            changed |= ImGui::SliderFloat(label(Text::Exponent, lang).c_str(), &mat.n, 0.0f, 100.0f,
                                          "%.2f");
            int amb = mat.ambient == AmbientMode::Constant ? 1 : 0;
            // Both drawn every frame (|| would skip the second on the frame the first is clicked).
            const bool to_fraction =
                ImGui::RadioButton(label(Text::AmbientFraction, lang).c_str(), &amb, 0);
            const bool to_constant =
                ImGui::RadioButton(label(Text::AmbientConstant, lang).c_str(), &amb, 1);
            if (to_fraction || to_constant) {
                mat.ambient = amb ? AmbientMode::Constant : AmbientMode::Fraction;
                changed = true;
            }
            if (mat.ambient == AmbientMode::Constant) {
                float c = mat.ambient_constant.r;
                if (ImGui::SliderFloat(label(Text::ConstantValue, lang).c_str(), &c, 0.0f, 1.0f,
                                       "%.3f")) {
                    mat.ambient_constant = glm::vec3(c);
                    changed = true;
                }
            } else {
                changed |= ImGui::SliderFloat(label(Text::FractionValue, lang).c_str(),
                                              &mat.ambient_fraction, 0.0f, 1.0f, "%.3f");
            }
            if (mat.transparent) {
                changed |=
                    ImGui::SliderFloat(label(Text::K0, lang).c_str(), &mat.K_0, 0.0f, 1.0f, "%.3f");
                changed |=
                    ImGui::SliderFloat(label(Text::K1, lang).c_str(), &mat.K_1, 0.0f, 1.0f, "%.3f");
                changed |= ImGui::SliderFloat(label(Text::TransparencyP, lang).c_str(), &mat.p,
                                              0.0f, 10.0f, "%.2f");
            }
        }
        ImGui::PopID();
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        Light& l = scene.lights[i];
        ImGui::PushID(1000 + int(i));
        if (ImGui::CollapsingHeader((label(Text::Light, lang) + ": " + l.name).c_str())) {
            if (l.type == LightType::Point)
                changed |= ImGui::DragFloat3(label(Text::LightPosition, lang).c_str(),
                                             &l.position.x, 0.05f);
            else
                changed |= ImGui::DragFloat3(label(Text::LightDirection, lang).c_str(),
                                             &l.direction.x, 0.01f);
            float lp = l.L_p.r;
            if (ImGui::SliderFloat(label(Text::LightIntensity, lang).c_str(), &lp, 0.0f, 2.0f,
                                   "%.3f")) {
                l.L_p = glm::vec3(lp);
                changed = true;
            }
        }
        ImGui::PopID();
    }
    ImGui::TextColored(kDimText, "%s", label(Text::TessellationNote, lang).c_str());
    ImGui::TextColored(kDimText, "%s: %.1f ms", label(Text::TracedIn, lang).c_str(),
                       p.last_trace_ms());
    if (changed) ui.retrace_requested = true;
}

// The faces around a vertex, their N_i and the mean N_v, in a small orbit view.
void draw_normals(PlayerUi& ui, Language lang, ImVec2 size) {
    const Player& p = *ui.player;
    const Trace& t = p.trace();
    const StepPlace at = p.place();
    // The normal record: this step's, the vertex's, or vertex 1 of the current triangle.
    std::uint32_t normal = at.normal;
    std::uint32_t vertex_record = at.vertex;
    if (normal == kNone && vertex_record == kNone && at.triangle != kNone) {
        const TriangleRecord& tr = t.triangles[at.triangle];
        vertex_record =
            at.scanline != kNone ? scanline_roles(t, t.scanlines[at.scanline])[0] : tr.top;
    }
    if (normal == kNone && vertex_record != kNone && t.vertices[vertex_record].vertex != kNone) {
        const VertexRecord& v = t.vertices[vertex_record];
        for (std::uint32_t i = 0; i < t.normals.size(); ++i)
            if (t.normals[i].object == v.object && t.normals[i].vertex == v.vertex) normal = i;
    }
    if (normal == kNone || t.normals[normal].m == 0) {
        ImGui::TextColored(kDimText, "%s", label(Text::NoNormal, lang).c_str());
        return;
    }
    const NormalRecord& n = t.normals[normal];
    // The vertex's position and the faces' corners, from the triangle records of the object.
    glm::vec3 P{0.0f};
    std::vector<std::array<glm::vec3, 3>> faces;
    for (std::uint32_t c = n.first_contribution; c < n.first_contribution + n.m; ++c) {
        const std::uint32_t face = t.contributions[c].face;
        std::array<glm::vec3, 3> corners{};
        bool found = false;
        for (const ObjectRecord& ob : t.objects) {
            if (ob.object != n.object) continue;
            for (std::uint32_t i = ob.first_triangle;
                 i < ob.first_triangle + ob.triangle_count && !found; ++i) {
                const TriangleRecord& tr = t.triangles[i];
                if (tr.triangle != face || tr.clip_part != 0 || tr.v[0] == kNone) continue;
                for (int k = 0; k < 3; ++k) {
                    const VertexRecord& vr = t.vertices[tr.v[k]];
                    corners[std::size_t(k)] = vr.P;
                    if (vr.vertex == n.vertex) P = vr.P;
                }
                found = true;
            }
        }
        faces.push_back(found ? corners : std::array<glm::vec3, 3>{});
    }
    float radius = 1e-6f;
    for (const auto& f : faces)
        for (const glm::vec3& c : f) radius = std::max(radius, glm::length(c - P));
    ImGui::Text("%s, m = %u: N_v = %s", formula_text(Formula::NormalAverage).c_str(), n.m,
                format_rgb(n.N_v).c_str());
    ImGui::TextColored(kDimText, "%s", label(Text::OrbitHint, lang).c_str());
    ImGui::BeginChild("orbit", size, true, ImGuiWindowFlags_NoScrollbar);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    ImGui::InvisibleButton("orbit_drag", ImVec2(std::max(avail.x, 8.0f), std::max(avail.y, 8.0f)));
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        ui.orbit_yaw += ImGui::GetIO().MouseDelta.x * 0.01f;
        ui.orbit_pitch =
            std::clamp(ui.orbit_pitch + ImGui::GetIO().MouseDelta.y * 0.01f, -1.5f, 1.5f);
    }
    // Seen from above the tangent plane: yaw turns about N_v, pitch is the elevation.
    const glm::vec3 N = glm::length(n.unit) > 0.5f ? n.unit : glm::vec3(0, 0, 1);
    const glm::vec3 e1 = glm::normalize(
        glm::cross(N, std::abs(N.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 e2 = glm::cross(N, e1);
    const float cy = std::cos(ui.orbit_yaw), sy = std::sin(ui.orbit_yaw);
    const float cp = std::cos(ui.orbit_pitch), sp = std::sin(ui.orbit_pitch);
    const float scale = 0.42f * std::min(avail.x, avail.y) / radius;
    const ImVec2 c{o.x + avail.x * 0.5f, o.y + avail.y * 0.6f};
    const auto view = [&](glm::vec3 q) {  // (screen x, screen y up, depth towards the eye)
        const glm::vec3 d = q - P;
        const float a0 = glm::dot(d, e1), b0 = glm::dot(d, e2), h = glm::dot(d, N);
        const float a = cy * a0 - sy * b0, b = sy * a0 + cy * b0;
        return glm::vec3(a, h * cp + b * sp, h * sp - b * cp);
    };
    const auto S = [&](glm::vec3 v) { return ImVec2(c.x + v.x * scale, c.y - v.y * scale); };
    ImDrawList* dl = ImGui::GetWindowDrawList();
    std::vector<std::size_t> order(faces.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const auto depth = [&](std::size_t i) {
        return view((faces[i][0] + faces[i][1] + faces[i][2]) / 3.0f).z;
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return depth(a) < depth(b); });
    const float fs = ImGui::GetFontSize();
    for (std::size_t i : order) {
        const auto& f = faces[i];
        const ImVec2 a = S(view(f[0])), b = S(view(f[1])), d = S(view(f[2]));
        dl->AddTriangleFilled(a, b, d, IM_COL32(120, 140, 170, 110));
        dl->AddTriangle(a, b, d, IM_COL32(200, 210, 230, 200), 1.0f);
        const glm::vec3 centroid = (f[0] + f[1] + f[2]) / 3.0f;
        const glm::vec3 N_i = t.contributions[n.first_contribution + i].N_i;
        const ImVec2 from = S(view(centroid)), to = S(view(centroid + N_i * radius * 0.45f));
        dl->AddLine(from, to, IM_COL32(255, 200, 80, 255), 2.0f);
        dl->AddCircleFilled(to, 3.0f, IM_COL32(255, 200, 80, 255));
        tag(dl, ImVec2(to.x + 3, to.y - fs * 0.5f), IM_COL32(255, 200, 80, 255),
            "N_" + std::to_string(i + 1));
    }
    const ImVec2 base = S(view(P)), tip = S(view(P + n.unit * radius * 0.8f));
    dl->AddLine(base, tip, IM_COL32(120, 255, 140, 255), 4.0f);
    dl->AddCircleFilled(tip, 5.0f, IM_COL32(120, 255, 140, 255));
    dl->AddCircleFilled(base, 4.0f, IM_COL32(255, 255, 255, 255));
    tag(dl, ImVec2(tip.x + 6, tip.y - fs), IM_COL32(120, 255, 140, 255), "N_v");
    ImGui::EndChild();
}

// N, L, R, V with θ and α at the current lit point, in the explorer's diagram.
void draw_lighting(const PlayerUi& ui, Language lang, ImVec2 size) {
    const Player& p = *ui.player;
    const Trace& t = p.trace();
    const StepPlace at = p.place();
    std::uint32_t lighting = kNone;
    if (at.pixel != kNone) lighting = locate_pixel(t, at.pixel).lighting;
    if (lighting == kNone && at.vertex != kNone) lighting = t.vertices[at.vertex].lighting;
    if (lighting == kNone && at.triangle != kNone) {
        const TriangleRecord& tr = t.triangles[at.triangle];
        lighting = tr.lighting;
        if (lighting == kNone) {  // Gouraud: vertex 1's lighting on this scanline
            const std::uint32_t v =
                at.scanline != kNone ? scanline_roles(t, t.scanlines[at.scanline])[0] : tr.top;
            if (v != kNone) lighting = t.vertices[v].lighting;
        }
    }
    if (lighting == kNone || t.header.light_count == 0) {
        ImGui::TextColored(kDimText, "%s", label(Text::NoLitPoint, lang).c_str());
        return;
    }
    const LightingRecord& r = t.lightings[lighting];
    const LightTermRecord& l = t.light_terms[first_light_term(t, lighting)];
    const auto deg = [](float c) {
        return std::acos(std::clamp(c, -1.0f, 1.0f)) * 180.0f / std::numbers::pi_v<float>;
    };
    ExplorerState e;
    e.theta_deg = deg(l.cos_theta);
    e.alpha_deg = deg(l.cos_alpha);
    e.beta_deg = deg(r.cos_beta);
    ImGui::Text("P = %s", format_rgb(r.P).c_str());
    ImGui::Text("N = %s, L = %s", format_rgb(r.N).c_str(), format_rgb(l.L).c_str());
    ImGui::Text("R = %s, V = %s", format_rgb(l.R).c_str(), format_rgb(r.V).c_str());
    ImGui::Text("cos θ = %.3f (θ = %.1f°), cos α = %.3f (α = %.1f°)", double(l.cos_theta),
                double(e.theta_deg), double(l.cos_alpha), double(e.alpha_deg));
    draw_lighting_diagram(e, lang, size.x,
                          std::max(size.y - 4.5f * ImGui::GetFrameHeightWithSpacing(), 60.0f));
}

// Flat, Gouraud and Phong side by side with their row profiles.
void draw_compare(PlayerUi& ui, Language lang, ImVec2 size) {
    Player& p = *ui.player;
    ImGui::BeginChild("compare", size, true);
    if (!p.has_scene()) {
        ImGui::TextColored(kDimText, "%s", label(Text::NoScene, lang).c_str());
        ImGui::EndChild();
        return;
    }
    if (!ui.comparison) ui.comparison = std::make_shared<Comparison>();
    Comparison& c = *ui.comparison;
    if (c.generation != p.generation()) {
        RenderOptions ro;
        ro.width = p.settings().width;
        ro.height = p.settings().height;
        ro.shadows = p.settings().shadows;
        std::vector<course::ModeRender> modes = course::compare_modes(p.scene(), ro);
        for (std::size_t m = 0; m < 3; ++m) {
            c.stats[m] = modes[m].stats;
            c.images[m] = std::move(modes[m].image);
            const std::vector<std::uint8_t> rgb = to_rgb8(c.images[m]);
            int tw = 0, th = 0;
            upload(*ui.gpu, c.textures[m], tw, th, c.images[m].width, c.images[m].height,
                   rgb.data());
        }
        c.generation = p.generation();
    }
    const Image& first = c.images[0];
    if (first.width <= 0 || first.height <= 0) {  // nothing drawn: no row to clamp to
        ImGui::EndChild();
        return;
    }
    int row = ui.profile_row;
    if (row < 0) {
        const StepPlace at = p.place();
        row = at.scanline != kNone ? p.trace().scanlines[at.scanline].y : first.height / 2;
    }
    row = std::clamp(row, 0, first.height - 1);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float img_w = (avail.x - 2 * gap) / 3.0f;
    const float img_h = std::min(img_w * first.height / float(first.width), avail.y * 0.55f);
    const float shown_w = img_h * first.width / float(first.height);
    // The modes as the lessons name them (フラット, グーロー, フォン; ja+en both).
    const ShadingMode modes[3] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    const char* names_en[3] = {"flat", "Gouraud", "Phong"};
    std::string names[3];
    for (int m = 0; m < 3; ++m)
        names[m] = pick(lang, names_en[m], course::mode_name_ja(modes[m]), Joined::Parentheses);
    const ImU32 colours[3] = {IM_COL32(255, 120, 90, 255), IM_COL32(90, 200, 255, 255),
                              IM_COL32(140, 255, 120, 255)};
    for (int m = 0; m < 3; ++m) {
        if (m) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + shown_w);
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colours[m]), "%s: %s %s",
                           names[m].c_str(), label(Text::LightingEvaluations, lang).c_str(),
                           course::count_text(c.stats[std::size_t(m)].lighting_evaluations,
                                              ui.conceal ? &*ui.conceal : nullptr)
                               .c_str());
        ImGui::PopTextWrapPos();
        const ImVec2 a = ImGui::GetCursorScreenPos();
        ImGui::Image(texture_id(c.textures[std::size_t(m)]), ImVec2(shown_w, img_h));
        const float yline = a.y + (row + 0.5f) * img_h / first.height;
        ImGui::GetWindowDrawList()->AddLine(ImVec2(a.x, yline), ImVec2(a.x + shown_w, yline),
                                            colours[m], 1.5f);
        ImGui::EndGroup();
    }
    ImGui::SetNextItemWidth(-1.0f);
    int shown_row = row;
    if (ImGui::SliderInt((label(Text::CompareRow, lang) + "###row").c_str(), &shown_row, 0,
                         first.height - 1))
        ui.profile_row = shown_row;
    ImGui::TextColored(kDimText, "%s", label(Text::CompareRow, lang).c_str());
    // The profiles over one plot: flat steps, Gouraud kinks, Phong's smooth highlight.
    const ImVec2 pa = ImGui::GetCursorScreenPos();
    const ImVec2 pr = ImGui::GetContentRegionAvail();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(pa, ImVec2(pa.x + pr.x, pa.y + pr.y), IM_COL32(20, 20, 24, 255));
    float top = 0.05f;
    std::array<std::vector<float>, 3> prof;
    for (std::size_t m = 0; m < 3; ++m) {  // (R + G + B)/3 of each column
        for (const course::RowSample& col : course::row_profile(c.images[m], row).columns)
            prof[m].push_back((col.I_p.r + col.I_p.g + col.I_p.b) / 3.0f);
        for (float v : prof[m]) top = std::max(top, v);
    }
    const auto P = [&](std::size_t x, float v) {
        return ImVec2(pa.x + (x + 0.5f) * pr.x / first.width,
                      pa.y + pr.y - 4 - v / top * (pr.y - 8));
    };
    for (int m = 0; m < 3; ++m) {
        const auto& v = prof[std::size_t(m)];
        for (std::size_t x = 1; x < v.size(); ++x)
            dl->AddLine(P(x - 1, v[x - 1]), P(x, v[x]), colours[m], 1.5f);
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "y = %d, max %.3f", row, double(top));
    dl->AddText(ImVec2(pa.x + 4, pa.y + 2), IM_COL32(200, 200, 200, 255), buf);
    ImGui::Dummy(pr);
    ImGui::EndChild();
}

}  // namespace shadelab::app::player_ui
