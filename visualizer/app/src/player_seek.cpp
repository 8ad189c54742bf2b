// The player's shortcuts (Space, arrows, Home/End, D) and seeking by a step's name as the
// command line's --seek gives it ("pixel 20,14", "scanline 14 of triangle 0").
#include <charconv>
#include <cstdio>
#include <sstream>

#include "shadelab/app/app.h"
#include "shadelab/error.h"

namespace shadelab::app {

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
        case Shortcut::ZoomToStep:  // the canvas frames the step (it knows its size), or fits
            if (ui.zoomed_to_step) {
                ui.zoom = 0.0f;
                ui.pan_x = ui.pan_y = -1.0f;
                ui.zoomed_to_step = false;
            } else {
                ui.zoom_to_step_requested = true;
            }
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

}  // namespace shadelab::app
