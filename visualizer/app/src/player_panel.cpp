// The step-through player's window: canvas, timeline, formula, algorithm, inspector,
// parameters, the normal-averaging and lighting views, and the three-way comparison. What
// the panels say comes from the plain functions at the top (player_panel.h), which the tests
// call too; the state at step k is the Player's (player.h), never a copy of the trace.
// Index: [SECTION] texts · [SECTION] helpers · [SECTION] canvas · [SECTION] timeline
//        · [SECTION] formula and algorithm · [SECTION] views · [SECTION] the window
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <SDL_opengl.h>
#include <imgui.h>

#include <glm/geometric.hpp>

#include "shadelab/app/app.h"
#include "shadelab/app/text_wrap.h"
#include "shadelab/error.h"
#include "shadelab/formula.h"

namespace shadelab::app {

// --- [SECTION] texts -----------------------------------------------------------------------
namespace {

Text grain_text(Grain g) {
    constexpr Text texts[kGrainCount] = {Text::GrainObject,   Text::GrainNormal,
                                         Text::GrainVertex,   Text::GrainTriangle,
                                         Text::GrainScanline, Text::GrainPixel};
    return texts[int(g)];
}

std::string step_heading(const Player& p, Language lang) {
    const Step s = p.current();
    return label(Text::StepLabel, lang) + " " + std::to_string(p.step_index()) + " / " +
           std::to_string(p.step_count() ? p.step_count() - 1 : 0) + " · " +
           label(grain_text(s.kind), lang) + ": " + to_string(p.current_name());
}

}  // namespace

std::vector<std::pair<bool, std::string>> formula_panel_text(const Player& p, Language lang) {
    std::vector<std::pair<bool, std::string>> out;
    if (p.empty() || p.step_count() == 0) return out;
    out.emplace_back(false, step_heading(p, lang));
    for (const DerivationLine& l : p.formula_lines(derivation_options(lang)))
        for (std::string& t : to_text({l})) out.emplace_back(l.formula.has_value(), std::move(t));
    return out;
}

const std::vector<AlgorithmLine>& algorithm_lines(ShadingMode mode) {
    using G = Grain;
    using F = Formula;
    static const std::vector<AlgorithmLine> flat = {
        {0, G::Object, true, "各物体について:", "for each object:", {}},
        {1, G::Normal, true, "各頂点の法線（フラットでは使わない）",
         "each vertex normal (flat shading does not use it)", F::NormalAverage},
        {1,
         G::Vertex,
         true,
         "各頂点を画面へ投影 (x, y, z)",
         "each vertex projected to the screen (x, y, z)",
         {}},
        {1, G::Triangle, true, "各三角形: 面の単位法線 N、重心で一度だけ照明:",
         "each triangle: its unit normal N, lit once at its centroid:", F::LocalModel},
        {2, G::Scanline, true,
         "各走査線 y_p = y + 0.5:", "each scanline y_p = y + 0.5:", F::EdgeXa},
        {2, G::Scanline, false, "", "", F::EdgeXb},
        {3, G::Pixel, true, "各画素 x_p: I_p = I（面の値）、z_p が手前なら書く",
         "each pixel x_p: I_p = I (the face's); write it if z_p is nearer", F::Depth},
    };
    static const std::vector<AlgorithmLine> gouraud = {
        {0, G::Object, true, "各物体について:", "for each object:", {}},
        {1, G::Normal, true,
         "各頂点 v の法線の平均:", "each vertex v: its normal, averaged:", F::NormalAverage},
        {2, G::Normal, false, "", "", F::UnitNormal},
        {1, G::Vertex, true, "各頂点を投影し、頂点で照明 (I_1, I_2, I_3):",
         "each vertex projected and lit there (I_1, I_2, I_3):", F::LocalModel},
        {1,
         G::Triangle,
         true,
         "各三角形（中間の頂点で上下に分ける）",
         "each triangle (split at its middle vertex)",
         {}},
        {2, G::Scanline, true, "各走査線 y_p（1 = 交わる 2 辺の共有頂点）:",
         "each scanline y_p (1 = the vertex both crossed edges share):", F::EdgeXa},
        {3, G::Scanline, false, "", "", F::EdgeXb},
        {3, G::Scanline, false, "", "", F::EdgeA},
        {3, G::Scanline, false, "", "", F::EdgeB},
        {3, G::Pixel, true, "各画素 x_p = x + 0.5（x_a から x_b まで）:",
         "each pixel x_p = x + 0.5 from x_a to x_b:", F::Span},
        {4, G::Pixel, false, "z_p が深度バッファより手前なら I_p を書く:",
         "write I_p if z_p is nearer than the depth buffer:", F::Depth},
    };
    static const std::vector<AlgorithmLine> phong = {
        {0, G::Object, true, "各物体について:", "for each object:", {}},
        {1, G::Normal, true,
         "各頂点 v の法線の平均:", "each vertex v: its normal, averaged:", F::NormalAverage},
        {2, G::Normal, false, "", "", F::UnitNormal},
        {1,
         G::Vertex,
         true,
         "各頂点を画面へ投影 (x, y, z)",
         "each vertex projected to the screen (x, y, z)",
         {}},
        {1,
         G::Triangle,
         true,
         "各三角形（中間の頂点で上下に分ける）",
         "each triangle (split at its middle vertex)",
         {}},
        {2, G::Scanline, true, "各走査線 y_p: 辺上の x と法線:",
         "each scanline y_p: x and the normal on the edges:", F::EdgeXa},
        {3, G::Scanline, false, "", "", F::EdgeNa},
        {3, G::Scanline, false, "", "", F::EdgeNb},
        {3, G::Pixel, true, "各画素 x_p: 法線を補間して正規化:",
         "each pixel x_p: the normal interpolated, normalised:", F::NormalSpan},
        {4, G::Pixel, false, "z_p が手前なら、画素で照明して書く:",
         "if z_p is nearer: light the pixel with N_p and write it:", F::LocalModel},
    };
    switch (mode) {
        case ShadingMode::Flat:
            return flat;
        case ShadingMode::Gouraud:
            return gouraud;
        case ShadingMode::Phong:
            return phong;
    }
    return gouraud;
}

int algorithm_current_line(ShadingMode mode, Grain g) {
    const auto& lines = algorithm_lines(mode);
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].grain == g && lines[i].runs_step) return int(i);
    return -1;
}

ShadingMode current_mode(const Player& p) {
    if (p.empty() || p.step_count() == 0) return ShadingMode::Gouraud;
    const StepPlace at = p.place();
    if (at.triangle != kNone) return ShadingMode(p.trace().triangles[at.triangle].shading);
    return ShadingMode(p.trace().objects[at.object].shading);
}

std::vector<std::string> inspector_text(const Player& p, int x, int y, Language lang) {
    std::vector<std::string> out;
    if (p.empty()) return out;
    const Trace& t = p.trace();
    const bool ja = lang != Language::English;
    char head[96];
    std::snprintf(head, sizeof head, "%s (%d, %d)", ja ? "画素" : "pixel", x, y);
    out.emplace_back(head);
    const std::vector<std::uint32_t> records = p.records_at(x, y);
    if (records.empty()) {
        out.emplace_back(ja ? "記録なし: 何も描かれていない（背景）か、トレースの範囲外"
                            : "no record: nothing drawn here (background), or outside the trace");
        return out;
    }
    out.push_back(label(Text::RecordsAtPixel, lang) + ":");
    for (std::uint32_t r : records) {
        const PixelRecord& px = t.pixels[r];
        const PixelPlace at = locate_pixel(t, r);
        const TriangleRecord& tr = t.triangles[t.scanlines[at.scanline].triangle];
        const char* what = (px.flags & PixelDepthPass)   ? "written"
                           : (px.flags & PixelBeyondFar) ? "beyond far"
                                                         : "hidden";
        char line[256];
        std::snprintf(line, sizeof line,
                      "  #%u  object %u, triangle %u  z_p = %.4f  I_p = %s  %s%s", r, tr.object,
                      tr.triangle, double(px.z_p), format_rgb(px.I_p).c_str(), what,
                      (px.flags & PixelTransparent) ? " (composited)" : "");
        out.emplace_back(line);
    }
    std::uint32_t decided = p.final_writer(x, y);
    if (decided == kNone) decided = records.back();
    out.emplace_back("");
    for (std::string& l : derive_pixel(t, decided, derivation_options(lang)))
        out.push_back(std::move(l));
    return out;
}

std::vector<float> row_profile(const Image& image, int y) {
    std::vector<float> out;
    if (y < 0 || y >= image.height) return out;
    out.reserve(std::size_t(image.width));
    for (int x = 0; x < image.width; ++x) {
        const glm::vec3 c = image.color[std::size_t(y) * image.width + x];
        out.push_back((c.r + c.g + c.b) / 3.0f);
    }
    return out;
}

namespace {
Grain coarser(Grain g) {
    return g == Grain::Object ? g : Grain(int(g) - 1);
}
}  // namespace

void player_shortcut(PlayerUi& ui, int key) {
    Player& p = *ui.player;
    if (p.empty()) return;
    switch (Shortcut(key)) {
        case Shortcut::PlayPause:
            ui.playing = !ui.playing;
            if (ui.playing && p.step_index() + 1 >= p.step_count())
                p.seek(0);  // again from the top
            break;
        case Shortcut::StepForward:
            p.step(ui.grain, +1);
            break;
        case Shortcut::StepBack:
            p.step(ui.grain, -1);
            break;
        case Shortcut::CoarserForward:
            p.step(coarser(ui.grain), +1);
            break;
        case Shortcut::CoarserBack:
            p.step(coarser(ui.grain), -1);
            break;
        case Shortcut::First:
            p.seek(0);
            break;
        case Shortcut::Last:
            p.seek(p.step_count());
            break;
        case Shortcut::FirstDifference:
            if (ui.pair && ui.pair->active()) {
                ui.playing = false;
                ui.pair->go_to_first_difference();
            }
            break;
        default:
            break;
    }
    if (ui.pair && ui.pair->active()) ui.pair->follow();
}

void seek_by_text(Player& p, const std::string& text) {
    const auto bad = [&](const std::string& why) {
        return InputError(ErrorCode::BadArgument, "--seek",
                          "\"" + text + "\": " + why +
                              "; expected a step number, \"end\", \"pixel X,Y\", \"scanline Y\", "
                              "\"scanline Y of triangle T\", \"triangle T\", \"vertex V\" or "
                              "\"object O\" (each may end in \"of object N\")");
    };
    if (p.empty()) throw bad("nothing is open");
    std::istringstream in(text);
    std::string word;
    in >> word;
    if (word == "end") return p.seek(p.step_count());
    std::uint64_t k = 0;
    if (std::from_chars(word.data(), word.data() + word.size(), k).ec == std::errc() &&
        word.find_first_not_of("0123456789") == std::string::npos) {
        if (k >= p.step_count())
            throw bad("the trace has steps 0.." + std::to_string(p.step_count() - 1));
        return p.seek(k);
    }
    StepName n;
    std::string rest;
    std::getline(in, rest);
    int a = 0, b = 0;
    unsigned object = 0;
    const std::size_t of = rest.find("of object");
    if (of != std::string::npos && std::sscanf(rest.c_str() + of, "of object %u", &object) != 1)
        throw bad("the object is not a number");
    n.object = object;
    unsigned triangle = 0;
    const std::size_t of_triangle = rest.find("of triangle");
    if (of_triangle != std::string::npos &&
        std::sscanf(rest.c_str() + of_triangle, "of triangle %u", &triangle) != 1)
        throw bad("the triangle is not a number");
    if (of_triangle != std::string::npos && word != "scanline")
        throw bad("only a scanline is named \"of triangle T\"");
    if (word == "scanline" && of_triangle != std::string::npos &&
        std::sscanf(rest.c_str(), " %d", &a) == 1) {
        // Row y of that triangle: the trace's own names (find_step).
        n.kind = StepName::Kind::Scanline;
        n.triangle = triangle;
        n.y = a;
    } else if (word == "pixel" && std::sscanf(rest.c_str(), " %d , %d", &a, &b) == 2) {
        n.kind = StepName::Kind::Pixel;
        n.x = a;
        n.y = b;
    } else if (word == "triangle" && std::sscanf(rest.c_str(), " %d", &a) == 1 && a >= 0) {
        n.kind = StepName::Kind::MeshTriangle;
        n.triangle = std::uint32_t(a);
    } else if (word == "vertex" && std::sscanf(rest.c_str(), " %d", &a) == 1 && a >= 0) {
        n.kind = StepName::Kind::MeshVertex;
        n.vertex = std::uint32_t(a);
    } else if (word == "object" && std::sscanf(rest.c_str(), " %d", &a) == 1 && a >= 0) {
        n.kind = StepName::Kind::WholeObject;
        n.object = std::uint32_t(a);
    } else if (word == "scanline" && std::sscanf(rest.c_str(), " %d", &a) == 1) {
        // The first scanline at row y of that object, in drawing order.
        const Trace& t = p.trace();
        for (std::uint32_t s = 0; s < t.scanlines.size(); ++s)
            if (t.scanlines[s].y == a && t.triangles[t.scanlines[s].triangle].object == object)
                return p.seek(*p.step_of({RecordKind::Scanlines, s}));
        throw bad("no scanline at row " + std::to_string(a) + " of object " +
                  std::to_string(object));
    } else {
        throw bad("not a step");
    }
    try {
        p.seek_to(n);
    } catch (const InputError& e) {
        throw bad(e.message());
    }
}

// --- [SECTION] helpers ---------------------------------------------------------------------
namespace {

const ImVec4 kHeading{0.55f, 0.80f, 1.00f, 1.0f};
const ImVec4 kDimText{0.62f, 0.62f, 0.66f, 1.0f};
const ImVec4 kError{1.00f, 0.45f, 0.40f, 1.0f};
const ImVec4 kHighlight{1.00f, 0.85f, 0.30f, 1.0f};
const ImU32 kEdge = IM_COL32(255, 220, 60, 255);
const ImU32 kScan = IM_COL32(90, 200, 255, 255);
const ImU32 kPoint = IM_COL32(255, 110, 200, 255);
const ImU32 kInspect = IM_COL32(80, 255, 160, 255);

std::string num(float v, int precision = 3) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", precision, double(v));
    return b;
}

// Text with a dark backing, so that it reads over any image; kept inside the clip rectangle.
void tag(ImDrawList* dl, ImVec2 at, ImU32 colour, const std::string& text) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 lo = dl->GetClipRectMin(), hi = dl->GetClipRectMax();
    at.x = std::max(lo.x + 2.0f, std::min(at.x, hi.x - size.x - 2.0f));
    at.y = std::max(lo.y + 1.0f, std::min(at.y, hi.y - size.y - 1.0f));
    dl->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(at.x + size.x + 2, at.y + size.y + 1),
                      IM_COL32(0, 0, 0, 170), 3.0f);
    dl->AddText(at, colour, text.c_str());
}

// One line of text wrapped to the panel (text_wrap.h: never inside a number), its
// continuation lines indented under its first.
void wrapped_line(const std::string& text, const ImVec4& colour) {
    const std::size_t lead = std::min(text.find_first_not_of(' '), text.size());
    const std::string indent = text.substr(0, lead), more = indent + "    ";
    const float width =
        std::max(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(more.c_str()).x,
                 4.0f * ImGui::GetFontSize());
    const MeasureText measure = [](std::string_view t) {
        return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
    };
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    const std::vector<std::string> lines =
        wrap_text(std::string_view(text).substr(lead), width, measure);
    if (lines.empty()) ImGui::TextUnformatted("");
    for (std::size_t i = 0; i < lines.size(); ++i)
        ImGui::TextUnformatted(((i ? more : indent) + lines[i]).c_str());
    ImGui::PopStyleColor();
}

void heading(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, kHeading);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopStyleColor();
    ImGui::Separator();
}

void upload(unsigned& texture, int& tw, int& th, int w, int h, const std::uint8_t* rgb) {
    if (!texture) {
        GLuint t = 0;
        glGenTextures(1, &t);
        texture = t;
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // pixels stay pixels
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (tw != w || th != h) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
        tw = w;
        th = h;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    }
}

ImTextureID texture_id(unsigned t) {
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t));
}

// The canvas image: pixels written so far in their colours, those still to come dimmed, and
// (side by side) the pixels whose final colours differ tinted magenta. Only the rows that
// changed since the last frame are composed and uploaded again.
void update_canvas_texture(CanvasCache& cache, Player& p, const std::vector<std::uint8_t>* mask) {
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
        upload(cache.texture, cache.texture_w, cache.texture_h, w, h, cache.display.data());
    } else {
        glBindTexture(GL_TEXTURE_2D, cache.texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, w, y1 - y0, GL_RGB, GL_UNSIGNED_BYTE,
                        cache.display.data() + std::size_t(y0) * w * 3);
    }
}

// --- [SECTION] canvas ----------------------------------------------------------------------
// One canvas: `p`'s image and the overlays of its step. Side by side the two canvases share
// the zoom, the pan and the inspected pixel; a double click seeks the reference (ui.player),
// which the other side follows.
void draw_canvas_of(PlayerUi& ui, Player& p, CanvasCache& cache,
                    const std::vector<std::uint8_t>* mask, const char* id, Language lang,
                    ImVec2 size) {
    const Trace& t = p.trace();
    update_canvas_texture(cache, p, mask);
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
            ImGui::SetTooltip("(%d, %d)", px, py);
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
        if (z >= 14.0f)
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    dl->AddCircleFilled(S(x + 0.5f, y + 0.5f), 1.5f, IM_COL32(200, 200, 200, 120));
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
    // The overlays of the current step.
    const StepPlace at = p.place();
    const float fs = ImGui::GetFontSize();
    if (at.triangle != kNone) {
        const TriangleRecord& tr = t.triangles[at.triangle];
        const ShadingMode mode = ShadingMode(tr.shading);
        const auto V = [&](std::uint32_t v) { return S(t.vertices[v].x, t.vertices[v].y); };
        if (tr.v[0] != kNone && tr.v[1] != kNone && tr.v[2] != kNone) {
            for (int i = 0; i < 3; ++i) dl->AddLine(V(tr.v[i]), V(tr.v[(i + 1) % 3]), kEdge, 2.0f);
            // Vertices 1, 2, 3 in their scanline roles (upper half before the first scanline).
            std::array<std::uint32_t, 3> roles = {tr.top, tr.mid, tr.bottom};
            if (at.scanline != kNone) roles = scanline_roles(t, t.scanlines[at.scanline]);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = roles[std::size_t(k)];
                if (v == kNone) continue;
                const VertexRecord& vr = t.vertices[v];
                std::string text = std::to_string(k + 1);
                if (mode == ShadingMode::Gouraud)
                    text += ": I_" + std::to_string(k + 1) + " = " + format_rgb(vr.I);
                else if (mode == ShadingMode::Phong)
                    text += ": N = " + format_rgb(vr.N);
                const ImVec2 pos = V(v);
                dl->AddCircleFilled(pos, 4.0f, kEdge);
                tag(dl, ImVec2(pos.x + 6, pos.y - fs - 2), kEdge, text);
            }
        }
        if (at.scanline != kNone) {
            const ScanlineRecord& sl = t.scanlines[at.scanline];
            const float yp = y_p(sl);
            dl->AddLine(S(0, yp), S(w, yp), IM_COL32(90, 200, 255, 110), 1.0f);
            dl->AddLine(S(sl.x_a, yp), S(sl.x_b, yp), kScan, 2.0f);
            const bool phong = mode == ShadingMode::Phong;
            const std::string ia = phong ? "N_a" : "I_a", ib = phong ? "N_b" : "I_b";
            dl->AddCircleFilled(S(sl.x_a, yp), 4.5f, kScan);
            dl->AddCircleFilled(S(sl.x_b, yp), 4.5f, kScan);
            // a and b labelled on their outer sides, the scanline's y_p at the left edge.
            const bool a_left = sl.x_a < sl.x_b;
            const std::string ta =
                "a: x_a = " + num(sl.x_a) + ", " + ia + " = " + format_rgb(sl.I_a);
            const std::string tb =
                "b: x_b = " + num(sl.x_b) + ", " + ib + " = " + format_rgb(sl.I_b);
            const float wa = ImGui::CalcTextSize(ta.c_str()).x,
                        wb = ImGui::CalcTextSize(tb.c_str()).x;
            const ImVec2 pa = S(sl.x_a, yp), pb = S(sl.x_b, yp);
            tag(dl, ImVec2(a_left ? pa.x - wa - 8 : pa.x + 8, pa.y - fs - 6), kScan, ta);
            tag(dl, ImVec2(a_left ? pb.x + 8 : pb.x - wb - 8, pb.y + 6), kScan, tb);
            tag(dl, ImVec2(std::max(origin.x + 4, S(0, yp).x + 4), S(0, yp).y - fs - 2), kScan,
                "y_p = " + num(yp, 1));
            if (at.pixel != kNone) {
                const PixelRecord& px = t.pixels[at.pixel];
                const int x = sl.first_x + int(at.pixel - sl.first_pixel);
                dl->AddRect(S(float(x), float(sl.y)), S(x + 1.0f, sl.y + 1.0f), kPoint, 0.0f, 0,
                            2.5f);
                dl->AddCircleFilled(S(x + 0.5f, yp), 3.5f, kPoint);
                const std::string tp = "P (" + std::to_string(x) + ", " + std::to_string(sl.y) +
                                       "): I_p = " + format_rgb(px.I_p) +
                                       ((px.flags & PixelDepthPass) ? "" : "  (hidden)");
                tag(dl, ImVec2(S(x + 0.5f, yp).x + 8, S(x + 0.5f, yp).y - 2.2f * fs), kPoint, tp);
            }
        }
    }
    if (at.vertex != kNone) {  // a vertex step: the vertex, and its I (Gouraud)
        const VertexRecord& vr = t.vertices[at.vertex];
        const ImVec2 pos = S(vr.x, vr.y);
        dl->AddCircle(pos, 7.0f, kPoint, 0, 2.5f);
        std::string text =
            "v" + (vr.vertex == kNone ? std::string("*") : std::to_string(vr.vertex));
        if (vr.lighting != kNone) text += ": I = " + format_rgb(vr.I);
        tag(dl, ImVec2(pos.x + 10, pos.y - fs - 4), kPoint, text);
    }
    if (ui.inspect_x >= 0)
        dl->AddRect(S(float(ui.inspect_x), float(ui.inspect_y)),
                    S(ui.inspect_x + 1.0f, ui.inspect_y + 1.0f), kInspect, 0.0f, 0, 2.0f);
    dl->PopClipRect();
    ImGui::SetCursorScreenPos(ImVec2(origin.x + 4, origin.y + avail.y - fs - 4));
    ImGui::TextColored(kDimText, "%s  ×%.1f", label(Text::CanvasHint, lang).c_str(), double(z));
    ImGui::EndChild();
}

void draw_canvas(PlayerUi& ui, Language lang, ImVec2 size) {
    draw_canvas_of(ui, *ui.player, ui.canvas, nullptr, "canvas", lang, size);
}

// --- [SECTION] timeline --------------------------------------------------------------------
void draw_timeline(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    const auto key = [&](Shortcut k) { player_shortcut(ui, int(k)); };
    if (ImGui::Button("|<")) key(Shortcut::First);
    ImGui::SameLine();
    if (ImGui::Button("<<")) key(Shortcut::CoarserBack);
    ImGui::SameLine();
    if (ImGui::Button(" < ")) key(Shortcut::StepBack);
    ImGui::SameLine();
    const std::string play =
        (ui.playing ? label(Text::Pause, lang) : label(Text::Play, lang)) + "###play";
    if (ImGui::Button(play.c_str(), ImVec2(7.0f * ImGui::GetFontSize(), 0)))
        key(Shortcut::PlayPause);
    ImGui::SameLine();
    if (ImGui::Button(" > ")) key(Shortcut::StepForward);
    ImGui::SameLine();
    if (ImGui::Button(">>")) key(Shortcut::CoarserForward);
    ImGui::SameLine();
    if (ImGui::Button(">|")) key(Shortcut::Last);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(9.0f * ImGui::GetFontSize());
    const std::string grain = label(grain_text(ui.grain), lang);
    if (ImGui::BeginCombo((label(Text::GrainLabel, lang) + "###grain").c_str(), grain.c_str())) {
        for (int g = 0; g < kGrainCount; ++g) {
            const std::string name = label(grain_text(Grain(g)), lang) + " (" +
                                     std::to_string(p.grain_count(Grain(g))) + ")";
            if (ImGui::Selectable(name.c_str(), int(ui.grain) == g)) ui.grain = Grain(g);
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(
        std::max(6.0f * ImGui::GetFontSize(), ImGui::GetContentRegionAvail().x * 0.5f));
    ImGui::SliderFloat((label(Text::Speed, lang) + "###speed").c_str(), &ui.speed, 0.5f, 200000.0f,
                       "%.1f", ImGuiSliderFlags_Logarithmic);
    // The scrub bar over the whole render.
    std::uint64_t k = p.step_index();
    const std::uint64_t lo = 0, hi = p.step_count() ? p.step_count() - 1 : 0;
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderScalar("###scrub", ImGuiDataType_U64, &k, &lo, &hi,
                            (label(Text::StepLabel, lang) + " %llu").c_str()))
        p.seek(k);
    // Jumps by number.
    const float field = 3.5f * ImGui::GetFontSize();
    const auto jump = [&](const std::string& what) {
        try {
            seek_by_text(p, what);
            ui.message.clear();
        } catch (const InputError& e) {
            ui.message = e.what();
        }
    };
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jt", &ui.jump_triangle, 0);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::JumpTriangle, lang) + "###gotri").c_str()))
        jump("triangle " + std::to_string(ui.jump_triangle) + " of object " +
             std::to_string(p.current_name().object));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jy", &ui.jump_y, 0);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::JumpScanline, lang) + "###goscan").c_str())) {
        // Row y of the current triangle when it crosses it, else the first at that row.
        const StepPlace at = p.place();
        std::optional<std::uint32_t> s;
        if (at.triangle != kNone) s = seek_scanline(p.trace(), at.triangle, ui.jump_y);
        if (s)
            p.seek(*p.step_of({RecordKind::Scanlines, *s}));
        else
            jump("scanline " + std::to_string(ui.jump_y) + " of object " +
                 std::to_string(p.current_name().object));
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jx", &ui.jump_x, 0);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jpy", &ui.jump_py, 0);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::JumpPixel, lang) + "###gopix").c_str()))
        jump("pixel " + std::to_string(ui.jump_x) + "," + std::to_string(ui.jump_py));
}

// --- [SECTION] formula and algorithm -------------------------------------------------------
void draw_formula(PlayerUi& ui, Language lang, ImVec2 size) {
    const Player& p = *ui.player;
    ImGui::BeginChild("formula", size, true);
    heading(label(Text::FormulaPanel, lang));
    if (ui.formula_k != p.step_index() || ui.formula_generation != p.generation() ||
        ui.formula_lang != lang) {
        ui.formula_text = formula_panel_text(p, lang);
        ui.formula_k = p.step_index();
        ui.formula_generation = p.generation();
        ui.formula_lang = lang;
    }
    for (std::size_t i = 0; i < ui.formula_text.size(); ++i) {
        const auto& [formula, text] = ui.formula_text[i];
        wrapped_line(text, i == 0 ? kHighlight : formula ? ImVec4(1, 1, 1, 1) : kDimText);
    }
    ImGui::EndChild();
}

void draw_algorithm(PlayerUi& ui, Language lang, ImVec2 size) {
    const Player& p = *ui.player;
    ImGui::BeginChild("algorithm", size, true);
    const ShadingMode mode = current_mode(p);
    heading(label(Text::AlgorithmPanel, lang) + " · " + std::string(to_string(mode)));
    const Grain now = p.current().kind;
    const int current = algorithm_current_line(mode, now);
    const auto& lines = algorithm_lines(mode);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const AlgorithmLine& l = lines[i];
        std::string text(std::size_t(2 * l.indent), ' ');
        const std::string words = lang == Language::English ? l.en : l.ja;
        if (!words.empty()) text += words;
        if (l.formula) text += (words.empty() ? "" : "  ") + formula_text(*l.formula);
        const bool on = l.grain == now;
        // The highlight goes under the text: drawn on the lower channel after the text.
        dl->ChannelsSplit(2);
        dl->ChannelsSetCurrent(1);
        ImGui::BeginGroup();
        wrapped_line(text, on ? kHighlight : ImVec4(0.85f, 0.85f, 0.85f, 1));
        ImGui::EndGroup();
        if (on) {
            dl->ChannelsSetCurrent(0);
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            dl->AddRectFilled(
                ImVec2(a.x - 4, a.y), ImVec2(b.x + 6, b.y),
                int(i) == current ? IM_COL32(120, 90, 10, 255) : IM_COL32(70, 55, 10, 255));
        }
        dl->ChannelsMerge();
        if (int(i) == current && ui.algorithm_grain != int(now)) {  // keep the line in view
            ImGui::SetScrollHereY(0.4f);
            ui.algorithm_grain = int(now);
        }
    }
    ImGui::EndChild();
}

// --- [SECTION] views -----------------------------------------------------------------------
void draw_inspector(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    if (ui.inspect_x < 0) {
        ImGui::TextColored(kDimText, "%s", label(Text::InspectorHint, lang).c_str());
        return;
    }
    const std::uint32_t writer = p.final_writer(ui.inspect_x, ui.inspect_y);
    if (writer != kNone &&
        ImGui::Button((label(Text::SeekToWriter, lang) + "###seekwriter").c_str()))
        p.seek(*p.step_of({RecordKind::Pixels, writer}));
    ImGui::BeginChild("inspector_text", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
    for (const std::string& l : inspector_text(p, ui.inspect_x, ui.inspect_y, lang))
        ImGui::TextUnformatted(l.c_str());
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
        for (int m = 0; m < 3; ++m) {
            RenderOptions ro;
            ro.shading = ShadingMode(m);
            ro.width = p.settings().width;
            ro.height = p.settings().height;
            ro.shadows = p.settings().shadows;
            c.stats[std::size_t(m)] = render(p.scene(), ro, c.images[std::size_t(m)]);
            const std::vector<std::uint8_t> rgb = to_rgb8(c.images[std::size_t(m)]);
            int tw = 0, th = 0;
            upload(c.textures[std::size_t(m)], tw, th, c.images[std::size_t(m)].width,
                   c.images[std::size_t(m)].height, rgb.data());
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
    const char* names[3] = {"flat", "Gouraud", "Phong"};
    const ImU32 colours[3] = {IM_COL32(255, 120, 90, 255), IM_COL32(90, 200, 255, 255),
                              IM_COL32(140, 255, 120, 255)};
    for (int m = 0; m < 3; ++m) {
        if (m) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + shown_w);
        ImGui::TextColored(
            ImGui::ColorConvertU32ToFloat4(colours[m]), "%s: %s %llu", names[m],
            label(Text::LightingEvaluations, lang).c_str(),
            static_cast<unsigned long long>(c.stats[std::size_t(m)].lighting_evaluations));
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
    for (int m = 0; m < 3; ++m) {
        prof[std::size_t(m)] = row_profile(c.images[std::size_t(m)], row);
        for (float v : prof[std::size_t(m)]) top = std::max(top, v);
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

// --- side by side: the reference | the student's, one timeline ----------------------------
const ImVec4 kMagenta{1.00f, 0.30f, 1.00f, 1.0f};
const ImVec4 kAgree{0.45f, 0.90f, 0.55f, 1.0f};

// The status, the button and the legend, then the two canvases with their names.
void draw_pair(PlayerUi& ui, Language lang, ImVec2 size) {
    SideBySide& pair = *ui.pair;
    ImGui::BeginChild("pair", size, false, ImGuiWindowFlags_NoScrollbar);
    const bool differs = pair.first_difference().has_value() || pair.differing_pixel_count() > 0;
    ImGui::PushStyleColor(ImGuiCol_Text, differs ? kMagenta : kAgree);
    ImGui::TextWrapped("%s", difference_summary(pair, lang).c_str());
    ImGui::PopStyleColor();
    ImGui::BeginDisabled(!pair.first_difference() ||
                         pair.first_difference()->want_record.kind == RecordKind::None);
    if (ImGui::Button((label(Text::FirstDifference, lang) + "###firstdiff").c_str()))
        player_shortcut(ui, int(Shortcut::FirstDifference));
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox((label(Text::MarkDifferences, lang) + "###mark").c_str(), &ui.mark_differences);
    // The legend: a swatch of the tint, and what it means.
    const ImVec2 sw = ImGui::GetCursorScreenPos();
    const float box = ImGui::GetTextLineHeight();
    ImGui::GetWindowDrawList()->AddRectFilled(
        ImVec2(sw.x, sw.y + 2), ImVec2(sw.x + box, sw.y + box + 2), IM_COL32(255, 0, 255, 255));
    ImGui::Dummy(ImVec2(box, box));
    ImGui::SameLine();
    ImGui::TextColored(kDimText, "%s", label(Text::DifferLegend, lang).c_str());
    const Follow how = pair.last_follow();
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float half = std::floor((ImGui::GetContentRegionAvail().x - gap) * 0.5f);
    const std::vector<std::uint8_t>* mask = ui.mark_differences ? &pair.mask() : nullptr;
    // The names above each canvas, the student's with how it follows.
    const auto name = [&](const Player& p, const ImVec4& colour, const char* note) {
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + half);
        ImGui::TextColored(colour, "%s", p.label().c_str());
        if (note) ImGui::TextColored(kError, "%s", note);
        ImGui::PopTextWrapPos();
        ImGui::EndGroup();
    };
    const std::string follow_note = how == Follow::Parent    ? label(Text::FollowParent, lang)
                                    : how == Follow::Missing ? label(Text::FollowMissing, lang)
                                                             : std::string();
    const float y0 = ImGui::GetCursorPosY();
    name(pair.reference(), kHeading, nullptr);
    ImGui::SameLine(half + gap);
    ImGui::SetCursorPosY(y0);
    name(pair.student(), kHeading, follow_note.empty() ? nullptr : follow_note.c_str());
    const float canvas_h = ImGui::GetContentRegionAvail().y;
    draw_canvas_of(ui, pair.reference(), ui.canvas, mask, "canvas", lang, ImVec2(half, canvas_h));
    ImGui::SameLine();
    draw_canvas_of(ui, pair.student(), ui.student_canvas, mask, "student_canvas", lang,
                   ImVec2(half, canvas_h));
    ImGui::EndChild();
}

// The formula panel side by side: the reference's derivation at the step and the student's,
// the lines whose numbers differ marked.
void draw_pair_formula(PlayerUi& ui, Language lang, ImVec2 size) {
    SideBySide& pair = *ui.pair;
    ImGui::BeginChild("formula", size, true);
    heading(label(Text::FormulaPanel, lang));
    if (ui.compared_k != pair.reference().step_index() ||
        ui.compared_student_k != pair.student().step_index() || ui.compared_lang != lang ||
        ui.formula_generation != pair.reference().generation()) {
        ui.compared = compare_formula_text(pair.reference(), pair.student(), lang);
        ui.compared_scroll = true;  // bring the first differing line into view
        ui.compared_k = pair.reference().step_index();
        ui.compared_student_k = pair.student().step_index();
        ui.compared_lang = lang;
        ui.formula_generation = pair.reference().generation();
    }
    wrapped_line(step_heading(pair.reference(), lang), kHighlight);
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float half = std::floor((ImGui::GetContentRegionAvail().x - gap) * 0.5f);
    const auto column = [&](const char* id, const std::vector<ComparedLine>& lines,
                            const std::string& title) {
        ImGui::BeginChild(id, ImVec2(half, 0.0f), false, ImGuiWindowFlags_HorizontalScrollbar);
        ImGui::TextColored(kHeading, "%s", title.c_str());
        ImDrawList* dl = ImGui::GetWindowDrawList();
        bool scrolled = false;
        for (const ComparedLine& l : lines) {
            if (l.differs && ui.compared_scroll && !scrolled) {
                ImGui::SetScrollHereY(0.2f);
                scrolled = true;
            }
            if (!l.differs) {
                wrapped_line(l.text, l.formula ? ImVec4(1, 1, 1, 1) : kDimText);
                continue;
            }
            // A differing line: magenta on a dark magenta band, drawn under the text.
            dl->ChannelsSplit(2);
            dl->ChannelsSetCurrent(1);
            ImGui::BeginGroup();
            wrapped_line("\u2260 " + l.text, kMagenta);
            ImGui::EndGroup();
            dl->ChannelsSetCurrent(0);
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            dl->AddRectFilled(ImVec2(a.x - 2, a.y), ImVec2(b.x + 4, b.y),
                              IM_COL32(80, 20, 80, 255));
            dl->ChannelsMerge();
        }
        ImGui::EndChild();
    };
    column("formula_reference", ui.compared.reference, pair.reference().label());
    ImGui::SameLine();
    column("formula_student", ui.compared.student,
           pair.student().label() + " · " + to_string(pair.student().current_name()));
    ui.compared_scroll = false;
    ImGui::EndChild();
}

void draw_open_dialog(AppState& s, Language lang) {
    PlayerUi& ui = s.player;
    if (ui.open_dialog) {
        ImGui::OpenPopup("###open");
        ui.open_dialog = false;
        if (ui.dialog_dir.empty()) {
            std::error_code ec;
            ui.dialog_dir = std::filesystem::current_path(ec).string();
        }
    }
    ImGui::SetNextWindowSize(ImVec2(40.0f * ImGui::GetFontSize(), 24.0f * ImGui::GetFontSize()),
                             ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal((label(Text::OpenTitle, lang) + "###open").c_str())) return;
    ImGui::TextUnformatted(ui.dialog_dir.c_str());
    ImGui::SetNextItemWidth(-8.0f * ImGui::GetFontSize());
    const bool enter = ImGui::InputText("###path", ui.path_field.data(), ui.path_field.size(),
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    bool open = ImGui::Button((label(Text::MenuOpen, lang) + "###openbtn").c_str()) || enter;
    ImGui::SameLine();
    if (ImGui::Button((label(Text::Cancel, lang) + "###cancel").c_str()))
        ImGui::CloseCurrentPopup();
    ImGui::BeginChild("files", ImVec2(0, 0), true);
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<fs::directory_entry> entries;
    for (const auto& e : fs::directory_iterator(ui.dialog_dir, ec)) entries.push_back(e);
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.path() < b.path(); });
    if (ImGui::Selectable("..")) ui.dialog_dir = fs::path(ui.dialog_dir).parent_path().string();
    for (const auto& e : entries) {
        const std::string name = e.path().filename().string();
        std::error_code ec2;
        const bool dir = e.is_directory(ec2);
        const std::string ext = e.path().extension().string();
        if (!dir && ext != ".json" && ext != ".sltrace") continue;
        if (ImGui::Selectable((dir ? name + "/" : name).c_str(), false,
                              ImGuiSelectableFlags_DontClosePopups)) {
            if (dir) {
                ui.dialog_dir = e.path().string();
            } else {
                std::snprintf(ui.path_field.data(), ui.path_field.size(), "%s",
                              e.path().string().c_str());
                open = true;
            }
        }
    }
    ImGui::EndChild();
    if (open && ui.path_field[0]) {
        open_in_player(s, ui.path_field.data());
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace

// --- [SECTION] the window ------------------------------------------------------------------
bool open_in_player(AppState& s, const std::string& file) {
    try {
        s.player.player->open_file(file);
        s.player.pair.reset();  // another file: no longer side by side
        s.player.message.clear();
        s.player.playing = false;
        s.player.inspect_x = s.player.inspect_y = -1;
        s.player.zoom = 0.0f;
        s.player.pan_x = s.player.pan_y = -1.0f;
        s.tab = Tab::Player;
        return true;
    } catch (const std::exception& e) {  // InputError, or no memory for a huge trace
        s.player.message = e.what();
        std::fprintf(stderr, "shadelab app: %s\n", e.what());
        s.tab = Tab::Player;
        return false;
    }
}

bool open_side_by_side(AppState& s, const std::string& reference, const std::string& student,
                       const std::string& reference_label, const std::string& student_label) {
    PlayerUi& ui = s.player;
    const auto fail = [&](const std::string& why) {
        ui.message = why;
        std::fprintf(stderr, "shadelab app: %s\n", why.c_str());
        return false;
    };
    s.tab = Tab::Player;
    auto left = std::make_shared<Player>(), right = std::make_shared<Player>();
    try {
        left->open_file(reference, reference_label);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    ui.player = left;  // the reference, alone until the other side opens too
    ui.pair.reset();
    ui.playing = false;
    ui.inspect_x = ui.inspect_y = -1;
    ui.zoom = 0.0f;
    ui.pan_x = ui.pan_y = -1.0f;
    ui.message.clear();
    try {
        right->open_file(student, student_label);
        auto pair = std::make_shared<SideBySide>();
        pair->open(left, right);
        ui.pair = std::move(pair);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    return true;
}

void advance_player(AppState& s, double dt) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    if (!ui.playing || p.empty()) return;
    ui.carry += std::min(dt, 0.1) * double(ui.speed);  // a stalled frame does not owe a burst
    int steps = int(std::min(ui.carry, 1e6));
    ui.carry -= steps;
    // Pixels at high speed: jump straight to the n-th next pixel record.
    if (ui.grain == Grain::Pixel && steps > 1) {
        const Step now = p.current();
        if (now.kind == Grain::Pixel) {
            const std::uint64_t to = std::uint64_t(now.record) + std::uint64_t(steps);
            if (to < p.trace().pixels.size()) {
                p.seek(*p.step_of({RecordKind::Pixels, std::uint32_t(to)}));
                return;
            }
        }
    }
    for (; steps > 0; --steps)
        if (!p.step(ui.grain, +1)) {
            ui.playing = false;
            break;
        }
    if (ui.pair && ui.pair->active()) ui.pair->follow();
}

void draw_player(AppState& s) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    const Language lang = effective_language(s);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImVec2 pos = vp->WorkPos, size = vp->WorkSize;
    if (s.lesson.lesson) {  // a lesson open: its panel on the left, the player beside it
        const float lesson_width = vp->WorkSize.x * kLessonPanelShare;
        pos.x += lesson_width;
        size.x -= lesson_width;
    }
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(size);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::Begin("###player", nullptr, flags);
    if (ui.pair && !ui.pair->active()) ui.pair.reset();
    if (ui.pair) ui.pair->follow();  // the student's side to the reference's step
    if (ui.retrace_requested) {
        ui.retrace_requested = false;
        try {
            p.retrace();
            ui.message.clear();
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    ImGui::PushStyleColor(ImGuiCol_Text, kHeading);
    ImGui::TextUnformatted(label(Text::PlayerTitle, lang).c_str());
    ImGui::PopStyleColor();
    if (!p.empty()) {
        ImGui::SameLine();
        ImGui::TextColored(kDimText, "  %s · %d×%d · %llu steps · %.1f MB%s", p.label().c_str(),
                           p.width(), p.height(), static_cast<unsigned long long>(p.step_count()),
                           double(p.trace().byte_size()) / 1e6,
                           p.trace().header.truncated ? " · truncated" : "");
    }
    if (!s.font_message.empty()) ImGui::TextColored(kDimText, "%s", s.font_message.c_str());
    if (!ui.message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kError);
        ImGui::TextWrapped("%s", ui.message.c_str());
        ImGui::PopStyleColor();
        ImGui::SameLine();
        if (ImGui::SmallButton("×###dismiss")) ui.message.clear();
    }
    if (p.empty() || p.step_count() == 0) {
        ImGui::TextUnformatted(label(Text::NothingOpen, lang).c_str());
        if (ImGui::Button((label(Text::MenuOpen, lang) + "###open_empty").c_str()))
            ui.open_dialog = true;
        draw_open_dialog(s, lang);
        ImGui::End();
        return;
    }
    if (p.trace().header.truncated)
        ImGui::TextColored(kError, "%s", label(Text::TruncatedTrace, lang).c_str());
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& style = ImGui::GetStyle();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float left_w = std::floor(avail.x * 0.5f);
    const float timeline_h =
        3.0f * ImGui::GetFrameHeightWithSpacing() + 2.0f * style.WindowPadding.y;
    ImGui::BeginChild("left", ImVec2(left_w, 0.0f), false);
    const float canvas_h = ImGui::GetContentRegionAvail().y - timeline_h - style.ItemSpacing.y;
    if (ui.pair)
        draw_pair(ui, lang, ImVec2(0.0f, canvas_h));
    else if (ui.view == PlayerView::Compare)
        draw_compare(ui, lang, ImVec2(0.0f, canvas_h));
    else
        draw_canvas(ui, lang, ImVec2(0.0f, canvas_h));
    ImGui::BeginChild("timeline", ImVec2(0.0f, 0.0f), true);
    draw_timeline(ui, lang);
    ImGui::EndChild();
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("right", ImVec2(0.0f, 0.0f), false);
    const float right_h = ImGui::GetContentRegionAvail().y;
    const bool big_view = ui.view == PlayerView::Normals || ui.view == PlayerView::Lighting;
    const float algo_h = std::min(
        big_view || ui.pair ? right_h * 0.2f : right_h * 0.3f,
        (algorithm_lines(current_mode(p)).size() + 2.6f) * ImGui::GetTextLineHeightWithSpacing());
    const float formula_h = std::max(right_h * (ui.pair    ? 0.55f
                                                : big_view ? 0.32f
                                                           : 0.40f),
                                     8.0f * fs);
    if (ui.pair)
        draw_pair_formula(ui, lang, ImVec2(0.0f, formula_h));
    else
        draw_formula(ui, lang, ImVec2(0.0f, formula_h));
    draw_algorithm(ui, lang, ImVec2(0.0f, algo_h));
    if (ImGui::BeginTabBar("views")) {
        const struct {
            PlayerView v;
            Text name;
        } tabs[] = {{PlayerView::Inspector, Text::Inspector},
                    {PlayerView::Parameters, Text::Parameters},
                    {PlayerView::Normals, Text::NormalsView},
                    {PlayerView::Lighting, Text::LightingView},
                    {PlayerView::Compare, Text::Compare}};
        for (const auto& tab : tabs) {
            const ImGuiTabItemFlags f =
                ui.view_requested && ui.view == tab.v ? ImGuiTabItemFlags_SetSelected : 0;
            const std::string name = label(tab.name, lang) + "###view" + std::to_string(int(tab.v));
            if (ImGui::BeginTabItem(name.c_str(), nullptr, f)) {
                if (!ui.view_requested) ui.view = tab.v;
                const ImVec2 room = ImGui::GetContentRegionAvail();
                ImGui::BeginChild("view", ImVec2(0, 0), false,
                                  ImGuiWindowFlags_HorizontalScrollbar);
                switch (tab.v) {
                    case PlayerView::Inspector:
                        draw_inspector(ui, lang);
                        break;
                    case PlayerView::Parameters:
                        draw_parameters(ui, lang);
                        break;
                    case PlayerView::Normals:
                        draw_normals(
                            ui, lang,
                            ImVec2(0.0f,
                                   std::max(room.y - 3.0f * ImGui::GetTextLineHeightWithSpacing(),
                                            60.0f)));
                        break;
                    case PlayerView::Lighting:
                        draw_lighting(ui, lang, room);
                        break;
                    case PlayerView::Compare:
                        ImGui::TextWrapped("%s", label(Text::CompareRow, lang).c_str());
                        break;
                }
                ImGui::EndChild();
                ImGui::EndTabItem();
            }
        }
        ui.view_requested = false;
        ImGui::EndTabBar();
    }
    ImGui::EndChild();
    draw_open_dialog(s, lang);
    ImGui::End();
}

}  // namespace shadelab::app
