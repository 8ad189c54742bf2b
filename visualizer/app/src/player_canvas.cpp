// The canvas: the image as drawn up to the current step (the rest dimmed), zoom and pan,
// the pixel grid, the step's overlays (edges, vertices 1, 2, 3, the scanline's a and b, the
// pixel P), and side by side the differing pixels tinted and outlined.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "player_ui.h"
#include "shadelab/app/label_layout.h"
#include "shadelab/app/layout_probe.h"

namespace shadelab::app::player_ui {

namespace {

const ImU32 kEdge = IM_COL32(255, 220, 60, 255);
const ImU32 kScan = IM_COL32(90, 200, 255, 255);
const ImU32 kPoint = IM_COL32(255, 110, 200, 255);
const ImU32 kInspect = IM_COL32(80, 255, 160, 255);

std::string num(float v, int precision = 3) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", precision, double(v));
    return b;
}

// A label's value: "?" while the open question hides the quantity `name`.
std::string shown(const course::Concealment* hide, const std::string& name, std::string value) {
    if (hide && std::find(hide->hidden.begin(), hide->hidden.end(), name) != hide->hidden.end())
        return "?";
    return value;
}

// The canvas image: pixels written so far in their colours, those still to come dimmed, and
// (side by side) the pixels whose final colours differ tinted magenta. Only the rows that
// changed since the last frame are composed and uploaded again.
void update_canvas_texture(Gpu& gpu, CanvasCache& cache, Player& p,
                           const std::vector<std::uint8_t>* mask) {
    const int w = p.width(), h = p.height();
    const int marked = mask ? 1 : 0;
    const bool fresh = cache.shown_generation != p.generation() || cache.texture_w != w ||
                       cache.texture_h != h || !cache.texture || cache.marked != marked;
    const std::pair<int, int> rows = p.take_dirty_rows();
    const int y0 = fresh ? 0 : rows.first, y1 = fresh ? h : rows.second;
    cache.shown_k = p.step_index();
    cache.shown_generation = p.generation();
    cache.marked = marked;
    if (y0 >= y1) return;
    const std::vector<std::uint8_t>& now = p.image_rgb8();
    const std::vector<std::uint8_t>& last = p.final_rgb8();
    cache.display.resize(now.size());
    const bool tint = mask && mask->size() == std::size_t(w) * std::size_t(h);
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            const bool written = p.written_by(x, y) != kNone;
            const bool differs = tint && (*mask)[i];
            for (int c = 0; c < 3; ++c) {
                const int v = written ? now[3 * i + c] : last[3 * i + c] * 3 / 10;
                // Magenta over the pixel's own colour, (255, 0, 255) at 40 %: the shading
                // still shows through; the canvas outlines the regions too.
                const int magenta = c == 1 ? 0 : 255;
                cache.display[3 * i + c] = std::uint8_t(differs ? (3 * v + 2 * magenta) / 5 : v);
            }
        }
    if (fresh) {
        upload(gpu, cache.texture, cache.texture_w, cache.texture_h, w, h, cache.display.data());
    } else {
        gpu.update_texture(cache.texture, y0, w, y1 - y0,
                           cache.display.data() + std::size_t(y0) * w * 3);
    }
}

// What zoom-to-step frames, in image pixels: the scanline's span (a pixel's too) with room
// for its labels, the triangle, or the vertex; none at the coarser steps.
struct StepFrame {
    float cx, cy, w, h;
};
std::optional<StepFrame> step_frame(const Player& p) {
    const Trace& t = p.trace();
    const StepPlace at = p.place();
    if (at.scanline != kNone) {
        const ScanlineRecord& sl = t.scanlines[at.scanline];
        const float x0 = std::min(sl.x_a, sl.x_b), x1 = std::max(sl.x_a, sl.x_b);
        const float span = std::max(x1 - x0, 4.0f);
        return StepFrame{(x0 + x1) * 0.5f, y_p(sl), span * 1.6f, span * 0.8f};
    }
    if (at.triangle != kNone) {
        const TriangleRecord& tr = t.triangles[at.triangle];
        if (tr.v[0] == kNone || tr.v[1] == kNone || tr.v[2] == kNone) return std::nullopt;
        float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
        for (std::uint32_t v : tr.v) {
            x0 = std::min(x0, t.vertices[v].x), x1 = std::max(x1, t.vertices[v].x);
            y0 = std::min(y0, t.vertices[v].y), y1 = std::max(y1, t.vertices[v].y);
        }
        return StepFrame{(x0 + x1) * 0.5f, (y0 + y1) * 0.5f, std::max(x1 - x0, 4.0f) * 1.4f,
                         std::max(y1 - y0, 4.0f) * 1.4f};
    }
    if (at.vertex != kNone)
        return StepFrame{t.vertices[at.vertex].x, t.vertices[at.vertex].y, 16.0f, 16.0f};
    return std::nullopt;
}

// A label of the canvas: its point, colour, preferred side (label_layout.h) and text; the
// second part goes on a line of its own when one line would take much of the canvas.
struct CanvasLabel {
    ImVec2 point;
    ImU32 colour;
    int prefer;
    std::string first, second;
};

// The labels placed apart inside the canvas (`origin`, `size`): at the panel's text size when
// they fit, else smaller; a leader line to each that had to move away from its point. When
// the image (`image`, on screen) leaves room on the canvas, the labels keep off it where they
// can, in text down to 0.85 of the panel's size if that uncovers it (presentation mode's
// half-width canvas, a small image in a large panel).
void draw_labels(ImDrawList* dl, const std::vector<CanvasLabel>& all, ImVec2 origin, ImVec2 size,
                 float canvas_h, float fs, LabelBox image) {
    if (all.empty() || size.x < 8.0f || size.y < 8.0f) return;
    const LabelBox area{origin.x + 2.0f, origin.y + 2.0f, origin.x + size.x - 2.0f,
                        origin.y + size.y - 2.0f};
    ImFont* font = ImGui::GetFont();
    // Only the labels of points on the canvas (`canvas_h` tall; zoomed in, the others are off
    // it); the labels keep to `size`.
    std::vector<CanvasLabel> labels;
    for (const CanvasLabel& l : all)
        if (l.point.x >= area.x0 && l.point.x <= area.x1 && l.point.y >= area.y0 &&
            l.point.y <= origin.y + canvas_h)
            labels.push_back(l);
    image = {std::max(image.x0, area.x0), std::max(image.y0, area.y0), std::min(image.x1, area.x1),
             std::min(image.y1, area.y1)};
    const float area_size = (area.x1 - area.x0) * (area.y1 - area.y0);
    const float image_size =
        std::max(image.x1 - image.x0, 0.0f) * std::max(image.y1 - image.y0, 0.0f);
    const bool room = area_size - image_size >= 0.15f * area_size;  // else covering is no choice
    std::vector<std::string> texts(labels.size()), best_texts;
    std::vector<LabelPlace> places, best;
    float px = fs, best_px = fs, best_cover = FLT_MAX;
    for (int attempt = 0; attempt < 10; ++attempt, px = std::max(px * 0.85f, 9.0f)) {
        std::vector<LabelRequest> req;
        for (std::size_t i = 0; i < labels.size(); ++i) {
            const CanvasLabel& l = labels[i];
            texts[i] = l.first;
            if (!l.second.empty()) {
                const std::string one = l.first + " " + l.second;
                const bool split =
                    font->CalcTextSizeA(px, FLT_MAX, 0.0f, one.c_str()).x > 0.45f * size.x;
                texts[i] = split ? l.first + "\n" + l.second : one;
            }
            const ImVec2 ts = font->CalcTextSizeA(px, FLT_MAX, 0.0f, texts[i].c_str());
            req.push_back({l.point.x, l.point.y, ts.x + 4.0f, ts.y + 2.0f, l.prefer});
        }
        places = place_labels(req, area, 6.0f, room ? &image : nullptr);
        if (!std::all_of(places.begin(), places.end(),
                         [](const LabelPlace& p) { return p.placed; }))
            continue;
        float cover = 0.0f;
        for (const LabelPlace& p : places) cover += p.covers;
        if (cover < best_cover) {
            best_cover = cover, best = places, best_texts = texts, best_px = px;
        }
        if (cover <= 0.02f * image_size || px * 0.85f < 0.8f * fs) break;
    }
    if (!best.empty()) places = best, texts = best_texts, px = best_px;
    LayoutProbe& probe = layout_probe();
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const LabelBox& b = places[i].box;
        if (places[i].leader) {
            float nx = 0, ny = 0;
            nearest_on_box(b, labels[i].point.x, labels[i].point.y, nx, ny);
            dl->AddLine(labels[i].point, ImVec2(nx, ny), labels[i].colour, 1.5f);
        }
        dl->AddRectFilled(ImVec2(b.x0, b.y0), ImVec2(b.x1, b.y1), IM_COL32(0, 0, 0, 170), 3.0f);
        dl->AddText(font, px, ImVec2(b.x0 + 2.0f, b.y0 + 1.0f), labels[i].colour, texts[i].c_str());
        ImGui::LogText("%s\n", texts[i].c_str());  // a log of the window (tests) holds them too
        if (probe.enabled)
            probe.labels.push_back({texts[i],
                                    {b.x0, b.y0, b.x1, b.y1},
                                    {origin.x, origin.y, origin.x + size.x, origin.y + size.y}});
    }
}

}  // namespace

// One canvas: `p`'s image and the overlays of its step. Side by side the two canvases share
// the zoom, the pan and the inspected pixel; a double click seeks the reference (ui.player),
// which the other side follows.
void draw_canvas_of(PlayerUi& ui, Player& p, CanvasCache& cache,
                    const std::vector<std::uint8_t>* mask, const char* id, Language lang,
                    ImVec2 size) {
    const Trace& t = p.trace();
    update_canvas_texture(*ui.gpu, cache, p, mask);
    ImGui::BeginChild(id, size, true,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    if (avail.x < 8 || avail.y < 8 || p.width() == 0) {
        ImGui::EndChild();
        return;
    }
    const float w = float(p.width()), h = float(p.height());
    const float fit = std::min(avail.x / w, avail.y / h);
    if (ui.zoom_to_step_requested && &p == ui.player.get()) {  // Z: frame the current step
        ui.zoom_to_step_requested = false;
        if (const std::optional<StepFrame> f = step_frame(p)) {
            ui.zoom = std::clamp(std::min(avail.x / f->w, avail.y / f->h), fit, 256.0f);
            ui.pan_x = f->cx;
            ui.pan_y = f->cy;
            ui.zoomed_to_step = true;
        }
    }
    float z = ui.zoom > 0.0f ? ui.zoom : fit;
    float cx = ui.pan_x >= 0.0f ? ui.pan_x : w * 0.5f, cy = ui.pan_y >= 0.0f ? ui.pan_y : h * 0.5f;
    const ImVec2 centre{origin.x + avail.x * 0.5f, origin.y + avail.y * 0.5f};
    ImGui::InvisibleButton("canvas_hit", avail,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const ImGuiIO& io = ImGui::GetIO();
    const auto image_at = [&](ImVec2 s) {
        return ImVec2(cx + (s.x - centre.x) / z, cy + (s.y - centre.y) / z);
    };
    if (ImGui::IsItemHovered()) {
        if (io.MouseWheel != 0.0f) {  // zoom about the point under the mouse
            const ImVec2 under = image_at(io.MousePos);
            z = std::clamp(z * std::pow(1.25f, io.MouseWheel), fit * 0.25f, 256.0f);
            cx = under.x - (io.MousePos.x - centre.x) / z;
            cy = under.y - (io.MousePos.y - centre.y) / z;
            ui.zoom = z;
        }
        const ImVec2 at = image_at(io.MousePos);
        const int px = int(std::floor(at.x)), py = int(std::floor(at.y));
        if (px >= 0 && py >= 0 && px < p.width() && py < p.height()) {
            if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                Player& lead = *ui.player;
                const std::uint32_t r = lead.final_writer(px, py);
                if (r != kNone) lead.seek(*lead.step_of({RecordKind::Pixels, r}));
            } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
                ui.inspect_x = px;
                ui.inspect_y = py;
                ui.view = PlayerView::Inspector;
                ui.view_requested = true;
            }
            // Not before the pointer moves: at start it may rest anywhere over the canvas.
            if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) ui.pointer_moved = true;
            if (ui.pointer_moved) ImGui::SetTooltip("(%d, %d)", px, py);
        }
    }
    if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
                                  ImGui::IsMouseDragging(ImGuiMouseButton_Middle))) {
        cx -= io.MouseDelta.x / z;
        cy -= io.MouseDelta.y / z;
        ui.zoom = z;
    }
    if (ui.zoom > 0.0f) {
        ui.pan_x = cx;
        ui.pan_y = cy;
    }
    const auto S = [&](float x, float y) {
        return ImVec2(centre.x + (x - cx) * z, centre.y + (y - cy) * z);
    };
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(origin, ImVec2(origin.x + avail.x, origin.y + avail.y), true);
    dl->AddImage(texture_id(cache.texture), S(0, 0), S(w, h));
    // Grid lines and pixel centres once a pixel is large enough to see them.
    if (z >= 8.0f) {
        const ImVec2 a = image_at(origin),
                     b = image_at(ImVec2(origin.x + avail.x, origin.y + avail.y));
        const int x0 = std::max(0, int(a.x)), x1 = std::min(p.width(), int(b.x) + 1);
        const int y0 = std::max(0, int(a.y)), y1 = std::min(p.height(), int(b.y) + 1);
        const ImU32 grid = IM_COL32(128, 128, 128, 90);
        for (int x = x0; x <= x1; ++x)
            dl->AddLine(S(float(x), float(y0)), S(float(x), float(y1)), grid);
        for (int y = y0; y <= y1; ++y)
            dl->AddLine(S(float(x0), float(y)), S(float(x1), float(y)), grid);
        // The centres as 3 × 3 squares: two triangles each, where an anti-aliased circle
        // took some thirty, which software OpenGL set up one by one every frame.
        if (z >= 14.0f)
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) {
                    const ImVec2 c = S(x + 0.5f, y + 0.5f);
                    dl->AddRectFilled(ImVec2(std::floor(c.x) - 1.0f, std::floor(c.y) - 1.0f),
                                      ImVec2(std::floor(c.x) + 2.0f, std::floor(c.y) + 2.0f),
                                      IM_COL32(200, 200, 200, 120));
                }
    }
    // Side by side: the differing pixels' regions outlined, each edge between a differing
    // pixel and one that agrees (or the image's border), over the visible part.
    if (mask && mask->size() == std::size_t(p.width()) * std::size_t(p.height())) {
        const ImVec2 a = image_at(origin),
                     b = image_at(ImVec2(origin.x + avail.x, origin.y + avail.y));
        const int x0 = std::max(0, int(a.x)), x1 = std::min(p.width(), int(b.x) + 1);
        const int y0 = std::max(0, int(a.y)), y1 = std::min(p.height(), int(b.y) + 1);
        const auto on = [&](int x, int y) {
            return x >= 0 && y >= 0 && x < p.width() && y < p.height() &&
                   (*mask)[std::size_t(y) * std::size_t(p.width()) + std::size_t(x)] != 0;
        };
        const ImU32 line = IM_COL32(255, 40, 255, 255);
        const float thick = std::clamp(z * 0.12f, 1.0f, 3.0f);
        int segments = 0;  // a mask like noise would give more lines than help: the tint stays
        for (int y = y0; y < y1 && segments < 20000; ++y)
            for (int x = x0; x < x1; ++x) {
                if (!on(x, y)) continue;
                const float fx = float(x), fy = float(y);
                if (!on(x - 1, y)) dl->AddLine(S(fx, fy), S(fx, fy + 1), line, thick), ++segments;
                if (!on(x + 1, y))
                    dl->AddLine(S(fx + 1, fy), S(fx + 1, fy + 1), line, thick), ++segments;
                if (!on(x, y - 1)) dl->AddLine(S(fx, fy), S(fx + 1, fy), line, thick), ++segments;
                if (!on(x, y + 1))
                    dl->AddLine(S(fx, fy + 1), S(fx + 1, fy + 1), line, thick), ++segments;
            }
    }
    // The overlays of the current step: the marks here, their labels placed after; while a
    // question is open, without what it asks (the labels concealed before they are laid out).
    const course::Concealment* hide = ui.conceal ? &*ui.conceal : nullptr;
    const StepPlace at = p.place();
    const float fs = ImGui::GetFontSize();
    std::vector<CanvasLabel> labels;
    const auto add_label = [&](ImVec2 point, ImU32 colour, int prefer, std::string first,
                               std::string second = "") {
        if (hide) {
            first = course::conceal_text(std::move(first), *hide);
            second = course::conceal_text(std::move(second), *hide);
        }
        labels.push_back({point, colour, prefer, std::move(first), std::move(second)});
    };
    if (at.triangle != kNone) {
        const TriangleRecord& tr = t.triangles[at.triangle];
        const ShadingMode mode = ShadingMode(tr.shading);
        const auto V = [&](std::uint32_t v) { return S(t.vertices[v].x, t.vertices[v].y); };
        if (at.scanline != kNone) {
            const ScanlineRecord& sl = t.scanlines[at.scanline];
            const float yp = y_p(sl);
            dl->AddLine(S(0, yp), S(w, yp), IM_COL32(90, 200, 255, 110), 1.0f);
            dl->AddLine(S(sl.x_a, yp), S(sl.x_b, yp), kScan, 2.0f);
            const bool phong = mode == ShadingMode::Phong;
            const std::string ia = phong ? "N_a" : "I_a", ib = phong ? "N_b" : "I_b";
            dl->AddCircleFilled(S(sl.x_a, yp), 4.5f, kScan);
            dl->AddCircleFilled(S(sl.x_b, yp), 4.5f, kScan);
            if (at.pixel != kNone) {
                const PixelRecord& px = t.pixels[at.pixel];
                const int x = sl.first_x + int(at.pixel - sl.first_pixel);
                dl->AddRect(S(float(x), float(sl.y)), S(x + 1.0f, sl.y + 1.0f), kPoint, 0.0f, 0,
                            2.5f);
                dl->AddCircleFilled(S(x + 0.5f, yp), 3.5f, kPoint);
                add_label(S(x + 0.5f, yp), kPoint, 0,
                          "P (" + std::to_string(x) + ", " + std::to_string(sl.y) + "):",
                          "I_p = " + shown(hide, "I_p", format_rgb(px.I_p)) +
                              ((px.flags & PixelDepthPass) ? "" : "  (hidden)"));
            }
            // a and b labelled on their outer sides, the scanline's y_p at the left edge.
            const bool a_left = sl.x_a < sl.x_b;
            add_label(S(sl.x_a, yp), kScan, a_left ? 2 : 0,
                      "a: x_a = " + shown(hide, "x_a", num(sl.x_a)) + ",",
                      ia + " = " + shown(hide, ia, format_rgb(sl.I_a)));
            add_label(S(sl.x_b, yp), kScan, a_left ? 1 : 3,
                      "b: x_b = " + shown(hide, "x_b", num(sl.x_b)) + ",",
                      ib + " = " + shown(hide, ib, format_rgb(sl.I_b)));
        }
        if (tr.v[0] != kNone && tr.v[1] != kNone && tr.v[2] != kNone) {
            for (int i = 0; i < 3; ++i) dl->AddLine(V(tr.v[i]), V(tr.v[(i + 1) % 3]), kEdge, 2.0f);
            // Vertices 1, 2, 3 in their scanline roles (upper half before the first scanline).
            std::array<std::uint32_t, 3> roles = {tr.top, tr.mid, tr.bottom};
            if (at.scanline != kNone) roles = scanline_roles(t, t.scanlines[at.scanline]);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = roles[std::size_t(k)];
                if (v == kNone) continue;
                const VertexRecord& vr = t.vertices[v];
                // While a question asks for the roles, the vertices are named by their mesh
                // numbers (the choices' ids) and not by their roles.
                const bool roles_hidden = hide && hide->roles;
                const std::string mesh =
                    "v" + (vr.vertex == kNone ? std::string("*") : std::to_string(vr.vertex));
                std::string text = roles_hidden ? mesh : std::to_string(k + 1);
                if (mode == ShadingMode::Gouraud)
                    text += ": " +
                            (roles_hidden ? std::string("I") : "I_" + std::to_string(k + 1)) +
                            " = " + shown(hide, "I", format_rgb(vr.I));
                else if (mode == ShadingMode::Phong)
                    text += ": N = " + shown(hide, "N", format_rgb(vr.N));
                dl->AddCircleFilled(V(v), 4.0f, kEdge);
                add_label(V(v), kEdge, 0, text);
            }
        }
        if (at.scanline != kNone) {
            const float yp = y_p(t.scanlines[at.scanline]);
            add_label(ImVec2(std::max(origin.x + 2.0f, S(0, yp).x), S(0, yp).y), kScan, 0,
                      "y_p = " + num(yp, 1));
        }
    }
    if (at.vertex != kNone) {  // a vertex step: the vertex, and its I (Gouraud)
        const VertexRecord& vr = t.vertices[at.vertex];
        const ImVec2 pos = S(vr.x, vr.y);
        dl->AddCircle(pos, 7.0f, kPoint, 0, 2.5f);
        std::string text =
            "v" + (vr.vertex == kNone ? std::string("*") : std::to_string(vr.vertex));
        if (vr.lighting != kNone) text += ": I = " + shown(hide, "I", format_rgb(vr.I));
        add_label(pos, kPoint, 0, text);
    }
    // The hint along the bottom (a tooltip when the canvas is too narrow for it); the labels
    // keep above it.
    const std::string hint = label(Text::CanvasHint, lang);
    char zoom_text[32];
    std::snprintf(zoom_text, sizeof zoom_text, "×%.1f", double(z));
    const bool hint_fits =
        ImGui::CalcTextSize((hint + "  " + zoom_text).c_str()).x + 8.0f <= avail.x;
    const float hint_h = ImGui::GetTextLineHeight() + 6.0f;
    const ImVec2 image0 = S(0, 0), image1 = S(w, h);
    draw_labels(dl, labels, origin, ImVec2(avail.x, avail.y - hint_h), avail.y, fs,
                LabelBox{image0.x, image0.y, image1.x, image1.y});
    if (ui.inspect_x >= 0)
        dl->AddRect(S(float(ui.inspect_x), float(ui.inspect_y)),
                    S(ui.inspect_x + 1.0f, ui.inspect_y + 1.0f), kInspect, 0.0f, 0, 2.0f);
    dl->PopClipRect();
    ImGui::SetCursorScreenPos(ImVec2(origin.x + 4, origin.y + avail.y - hint_h + 2.0f));
    if (hint_fits) {
        ImGui::TextColored(kDimText, "%s  %s", hint.c_str(), zoom_text);
    } else {
        ImGui::TextColored(kDimText, "%s (?)", zoom_text);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", hint.c_str());
    }
    probe_item("canvas hint");
    ImGui::EndChild();
}

void draw_canvas(PlayerUi& ui, Language lang, ImVec2 size) {
    draw_canvas_of(ui, *ui.player, ui.canvas, nullptr, "canvas", lang, size);
}

}  // namespace shadelab::app::player_ui
