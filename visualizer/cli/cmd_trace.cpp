// `shadelab trace show|stats|export FILE`: read a trace file and explain what it holds.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/derivation.h"
#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/output_file.h"
#include "shadelab/formats/trace_file.h"

namespace shadelab::cli {

namespace {

struct TraceArgs {
    std::string file, pixel, scanline, out, format = "json";
    std::int64_t vertex = -1;
    bool all = false;
    int precision = 3;
    std::string lang;  // show: ja | en | ja+en; empty: the locale's (lang.h)
};

void print_lines(const std::vector<std::string>& lines) {
    for (const std::string& l : lines) std::printf("%s\n", l.c_str());
}

void run_show(const TraceArgs& a) {
    const Trace trace = formats::read_trace(a.file);
    DerivationOptions o;
    o.precision = a.precision;
    o.language = chosen_language(a.lang);
    if (!a.pixel.empty()) {
        int x = 0, y = 0;
        parse_xy(a.pixel, "--pixel", x, y);
        const Language lang = chosen_language(a.lang);
        const std::string at = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
        const std::string size =
            std::to_string(trace.header.width) + "×" + std::to_string(trace.header.height);
        if (std::uint32_t(x) >= trace.header.width || std::uint32_t(y) >= trace.header.height)
            throw InputError(ErrorCode::BadArgument, "--pixel",
                             pick(lang, "pixel " + at + " is outside the " + size + " image",
                                  "画素 " + at + " は " + size + " の画像の外にある"));
        const PixelIndex index = make_pixel_index(trace);
        const auto hits = seek_pixel(trace, index, x, y);
        if (hits.empty())
            throw InputError(
                ErrorCode::BadArgument, "--pixel",
                pick(lang,
                     "no pixel record at " + at +
                         ": nothing drawn there, or outside the traced region",
                     "画素 " + at + " の記録なし: 何も描かれていないか、トレースした範囲の外"));
        // By default the record that decided the colour: the last one written.
        std::vector<std::uint32_t> shown;
        if (a.all) {
            shown = hits;
        } else {
            shown = {hits.back()};
            for (auto it = hits.rbegin(); it != hits.rend(); ++it)
                if (trace.pixels[*it].flags & PixelDepthPass) {
                    shown = {*it};
                    break;
                }
        }
        if (!a.all && hits.size() > 1)
            std::printf(
                "(%s)\n\n",
                pick(lang,
                     std::to_string(hits.size()) +
                         " triangles touch this pixel; showing the one that set its colour; --all "
                         "shows every one",
                     "この画素には " + std::to_string(hits.size()) +
                         " 個の三角形が重なる; 色を決めた三角形を表示 (--all ですべて表示)")
                    .c_str());
        for (std::size_t i = 0; i < shown.size(); ++i) {
            if (i) std::printf("\n----\n\n");
            print_lines(derive_pixel(trace, shown[i], o));
        }
        return;
    }
    if (!a.scanline.empty()) {
        int t = 0, y = 0;
        parse_xy(a.scanline, "--scanline", t, y);
        const auto s = seek_scanline(trace, std::uint32_t(t), y);
        if (!s)
            throw InputError(ErrorCode::BadArgument, "--scanline",
                             "triangle record " + std::to_string(t) + " has no scanline at row " +
                                 std::to_string(y));
        print_lines(derive_scanline(trace, *s, o));
        return;
    }
    if (a.vertex >= 0) {
        if (std::uint64_t(a.vertex) >= trace.vertices.size())
            throw InputError(
                ErrorCode::BadArgument, "--vertex",
                "the trace holds " + std::to_string(trace.vertices.size()) + " vertex records");
        print_lines(derive_vertex(trace, std::uint32_t(a.vertex), o));
        return;
    }
    throw InputError(ErrorCode::BadArgument, "trace show",
                     "give --pixel X,Y, --scanline T,Y or --vertex N");
}

void run_stats(const TraceArgs& a) {
    formats::TraceFileInfo info;
    const Trace t = formats::read_trace(a.file, &info);
    const TraceHeader& h = t.header;
    const Language lang = chosen_language(a.lang);
    const std::string mode(to_string(ShadingMode(h.shading)));
    const std::string level(to_string(TraceLevel(h.level)));
    const std::string size = std::to_string(h.width) + "x" + std::to_string(h.height);
    const std::string lights = std::to_string(h.light_count);
    std::printf("%s: %s\n", a.file.c_str(),
                pick(lang,
                     size + ", " + mode + " shading, " + lights + " light" +
                         (h.light_count == 1 ? "" : "s") + ", recorded down to " + level +
                         (h.truncated ? " (TRUNCATED)" : ""),
                     size + ", " + mode + " シェーディング, 光源 " + lights + " 個, " + level +
                         " まで記録" + (h.truncated ? "（上限で打ち切り）" : ""))
                    .c_str());
    // Each section: its records, their bytes in memory, and what they take in the file
    // (compressed, from version 3 on). info.stored[0] is the header's.
    std::size_t section = 1;
    auto row = [&](const char* name, const char* name_ja, std::size_t n, std::size_t record) {
        const std::string label = pick(lang, name, name_ja);
        const std::size_t pad = label.size() - display_width(label);  // wide characters
        std::printf("  %-*s %10zu %s  %10s  %10s %s\n", int(14 + pad), label.c_str(), n,
                    pick(lang, "records", "件").c_str(),
                    format_bytes(std::uint64_t(n) * record).c_str(),
                    format_bytes(info.stored[section++]).c_str(),
                    pick(lang, "in the file", "(ファイル内)").c_str());
    };
    row("materials", "材質", t.materials.size(), sizeof(MaterialRecord));
    row("lights", "光源", t.lights.size(), sizeof(LightRecord));
    row("objects", "物体", t.objects.size(), sizeof(ObjectRecord));
    row("normals", "頂点法線", t.normals.size(), sizeof(NormalRecord));
    row("contributions", "面法線の寄与", t.contributions.size(), sizeof(NormalContribution));
    row("vertices", "頂点", t.vertices.size(), sizeof(VertexRecord));
    row("lightings", "照明計算", t.lightings.size(), sizeof(LightingRecord));
    row("light terms", "光源ごとの項", t.light_terms.size(), sizeof(LightTermRecord));
    row("triangles", "三角形", t.triangles.size(), sizeof(TriangleRecord));
    row("scanlines", "走査線", t.scanlines.size(), sizeof(ScanlineRecord));
    row("pixels", "画素", t.pixels.size(), sizeof(PixelRecord));
    row("composites", "透過合成", t.composites.size(), sizeof(CompositeRecord));
    std::size_t outcome[4] = {}, written = 0, hidden = 0, shadowed = 0;
    for (const TriangleRecord& r : t.triangles) ++outcome[std::min<std::uint32_t>(r.outcome, 3)];
    for (const PixelRecord& p : t.pixels) (p.flags & PixelDepthPass ? written : hidden)++;
    for (const LightTermRecord& l : t.light_terms)
        shadowed += ShadowResult(l.shadow) == ShadowResult::Blocked;
    const auto n = [](std::size_t v) { return std::to_string(v); };
    std::printf("  %s\n",
                pick(lang,
                     "triangles: " + n(outcome[0]) + " drawn, " + n(outcome[1]) + " zero-area, " +
                         n(outcome[2]) + " behind the camera, " + n(outcome[3]) + " off screen",
                     "三角形: 描画 " + n(outcome[0]) + ", 面積 0 " + n(outcome[1]) +
                         ", カメラの後ろ " + n(outcome[2]) + ", 画面外 " + n(outcome[3]))
                    .c_str());
    std::printf(
        "  %s\n",
        pick(lang, "pixels: " + n(written) + " written, " + n(hidden) + " hidden by the depth test",
             "画素: 書き込み " + n(written) + ", 深度テストで隠れる " + n(hidden))
            .c_str());
    std::printf("  %s\n", pick(lang,
                               "lighting evaluations: " + n(t.lightings.size()) + " (" +
                                   n(shadowed) + " light terms in shadow)",
                               "照明計算: " + n(t.lightings.size()) + " 回（影の中の光源項 " +
                                   n(shadowed) + "）")
                              .c_str());
    // Both sizes: the records in memory (what the player holds) and the file (version 3
    // stores the sections compressed), each per pixel record.
    auto per_pixel = [&](std::uint64_t bytes) {
        if (t.pixels.empty()) return std::string();
        char per[64];
        std::snprintf(per, sizeof per, "%.1f", double(bytes) / double(t.pixels.size()));
        return pick(lang, std::string(", ") + per + " bytes per pixel record",
                    std::string(", 画素記録あたり ") + per + " バイト");
    };
    const std::string version = std::to_string(info.version);
    std::printf("  %s\n", (pick(lang, "total in memory ", "合計 メモリ上 ") +
                           format_bytes(t.byte_size()) + per_pixel(t.byte_size()))
                              .c_str());
    std::printf("  %s\n", (pick(lang, "the file (version " + version + ") ",
                                "ファイル (版 " + version + ") ") +
                           format_bytes(info.file_bytes) + per_pixel(info.file_bytes))
                              .c_str());
}

void run_export(const TraceArgs& a) {
    if (a.format != "json")
        throw InputError(ErrorCode::BadArgument, "--format",
                         "only json is supported, got '" + a.format + "'");
    formats::note_input(a.file, "the trace file");
    formats::refuse_overwriting_input(a.out, "--out");
    const Trace t = formats::read_trace(a.file);
    if (a.out.empty()) {
        formats::export_trace_json(t, std::cout);
        std::cout.flush();
        if (!std::cout)
            throw InputError(ErrorCode::MissingFile, "standard output", "cannot be written");
        return;
    }
    // The whole document first (the export may refuse a large trace), then the file through
    // a temporary file and a rename: a refused or failed export leaves the old file whole.
    std::ostringstream json;
    formats::export_trace_json(t, json);
    formats::write_output_file(a.out, json.view());
}

}  // namespace

void add_trace_command(CLI::App& app) {
    CLI::App* trace = app.add_subcommand("trace", "Inspect a trace file (.sltrace)");
    trace->require_subcommand(1);

    auto show = std::make_shared<TraceArgs>();
    CLI::App* s =
        trace->add_subcommand("show", "Print the derivation of a pixel, scanline or vertex");
    s->add_option("file", show->file, "Trace file")->required();
    s->add_option("--pixel", show->pixel, "X,Y: the full derivation of that pixel");
    s->add_option("--scanline", show->scanline, "T,Y: scanline at row Y of triangle record T");
    s->add_option("--vertex", show->vertex, "N: vertex record N (normal averaging and lighting)")
        ->check(index_validator());
    s->add_flag("--all", show->all, "With --pixel: every triangle that touched the pixel");
    s->add_option("--precision", show->precision, "Decimals (default 3)")->check(CLI::Range(1, 9));
    add_lang_option(s, show->lang);
    s->callback([show] { run_show(*show); });

    auto stats = std::make_shared<TraceArgs>();
    CLI::App* st = trace->add_subcommand("stats", "Count the records of each level and their size");
    st->add_option("file", stats->file, "Trace file")->required();
    add_lang_option(st, stats->lang);
    st->callback([stats] { run_stats(*stats); });

    auto exp = std::make_shared<TraceArgs>();
    CLI::App* e = trace->add_subcommand("export", "Write the trace as JSON (small traces)");
    e->add_option("file", exp->file, "Trace file")->required();
    e->add_option("--format", exp->format, "json (the only one)");
    e->add_option("--out,-o", exp->out, "Output file (default: standard output)");
    e->callback([exp] { run_export(*exp); });
}

}  // namespace shadelab::cli
