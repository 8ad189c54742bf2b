// The launch: the player, the lesson and the view as the command line asks (RunOptions),
// once the window is up (app_run.h).
#include <cstdio>

#include "app_run.h"

namespace shadelab::app::run {

namespace {

// The render the command line asks for (a mode, an image size), set before opening.
void set_render_options(Player& p, const RunOptions& o) {
    if (o.shading) p.settings().shading = *o.shading;
    if (o.image_width > 0 && o.image_height > 0) {
        p.settings().width = o.image_width;
        p.settings().height = o.image_height;
    }
}

// The player as the command line asks: the grain, the step, the inspected pixel, the view,
// the zoom.
void setup_player(AppState& s, const RunOptions& o) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    const auto fail = [&](const std::string& m) {
        ui.message = m;
        std::fprintf(stderr, "shadelab app: %s\n", m.c_str());
    };
    if (p.empty()) return;
    if (o.grain) ui.grain = *o.grain;
    if (!o.seek.empty()) {
        try {
            seek_by_text(p, o.seek);
        } catch (const std::exception& e) {
            fail(e.what());
        }
    }
    if (o.inspect) {
        ui.inspect_x = o.inspect->x;
        ui.inspect_y = o.inspect->y;
    }
    if (o.view) {
        ui.view = *o.view;
        ui.view_requested = true;
    }
    ui.playing = o.play;
    if (o.zoom > 0.0f) {
        ui.zoom = o.zoom;
        // Centred on what the step is about: the pixel, the scanline's span, the triangle.
        const StepPlace at = p.place();
        const Trace& t = p.trace();
        if (at.pixel != kNone) {
            const PixelPlace pp = locate_pixel(t, at.pixel);
            ui.pan_x = float(pp.x) + 0.5f;
            ui.pan_y = float(pp.y) + 0.5f;
        } else if (at.scanline != kNone) {
            ui.pan_x = 0.5f * (t.scanlines[at.scanline].x_a + t.scanlines[at.scanline].x_b);
            ui.pan_y = y_p(t.scanlines[at.scanline]);
        } else if (ui.inspect_x >= 0) {
            ui.pan_x = float(ui.inspect_x) + 0.5f;
            ui.pan_y = float(ui.inspect_y) + 0.5f;
        }
    }
}

}  // namespace

void launch(AppState& s, const RunOptions& o, bool driving, BenchClock& bench) {
    if (!o.open.empty()) {
        set_render_options(*s.player.player, o);
        bench.rss_before = resident_bytes();
        const auto t0 = std::chrono::steady_clock::now();
        if (o.compare.empty() && !o.open_label.empty()) {  // named (an exercise's reference)
            try {
                s.player.player->open_file(o.open, o.open_label);
            } catch (const std::exception& e) {
                s.player.message = e.what();
                std::fprintf(stderr, "shadelab app: %s\n", e.what());
            }
            s.tab = Tab::Player;
        } else if (o.compare.empty())
            open_in_player(s, o.open);
        else if (open_side_by_side(s, o.open, o.compare, o.open_label, o.compare_label,
                                   o.graded ? PairRole::Graded : PairRole::Compared))
            std::printf("side by side: %s\n",  // what the window's status line says, for logs
                        difference_summary(*s.player.pair, Language::English).c_str());
        bench.open_ms = ms_since(t0);
        bench.rss_after = resident_bytes();
    }
    if (!o.lesson.empty() && !driving) {
        try {
            open_student_lesson(s.lesson, o.lesson, s.player);
            s.tab = Tab::Player;
        } catch (const std::exception& e) {
            s.player.message = e.what();
            std::fprintf(stderr, "shadelab app: %s\n", e.what());
        }
    }
    if (driving) s.tab = Tab::Player;
    setup_player(s, o);
    s.view.present = o.present;
    if (o.first_difference && s.player.pair)
        player_shortcut(s.player, int(Shortcut::FirstDifference));
    if (!o.message.empty()) {  // said by the caller (why a side is missing): shown first
        s.tab = Tab::Player;
        s.player.message =
            s.player.message.empty() ? o.message : o.message + "\n" + s.player.message;
        std::fprintf(stderr, "shadelab app: %s\n", o.message.c_str());
    }
}

}  // namespace shadelab::app::run
