// The figures: their numbers are the trace's records (read back from the SVG's text), their
// labels are text, their pictures match stored references, and every bad request gets its
// error with nothing half-written left behind.
#include <fstream>
#include <regex>
#include <sstream>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "shadelab/derivation.h"
#include "shadelab/error.h"
#include "shadelab/figures/figure.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/normals.h"
#include "shadelab/raster.h"

#include "figure_test_files.h"

#define STB_IMAGE_IMPLEMENTATION
#include "png_compare.h"

namespace fs = std::filesystem;
using namespace shadelab;
using namespace shadelab::figures;
using shadelab::test::has_text;

namespace {

const fs::path kSource = SHADELAB_SOURCE_DIR;
const fs::path kLessons = kSource / "lessons";

fs::path out_dir() {
    const fs::path d = fs::path(SHADELAB_BINARY_DIR) / "test-output" / "figures";
    fs::create_directories(d);
    return d;
}

Request svg_request(Kind k, const std::string& name) {
    Request r;
    r.kind = k;
    r.format = Format::Svg;
    r.language = Language::English;
    r.out = out_dir() / (name + ".svg");
    return r;
}

}  // namespace

TEST_CASE(
    "figures: scanline figure: its numbers are the trace's records and the lecture's worked "
    "values") {
    // Row 14, pixel 20 of the one-triangle lesson, worked out by hand in tests/CMakeLists.txt:
    // screen v0 (9.6, 28.8), v1 (40.2, 25.2), v2 (25.8, 3.6); y_p = 14.5 above v1, so
    // 1 = v2, 2 = v1, 3 = v0; I(v2) = (0.941, 0.632, 0.322), I(v1) = (0.554, 0.369, 0.185),
    // I(v0) = (0.789, 0.527, 0.264); x_a = 33.067, x_b = 18.793,
    // I_a = (0.746, 0.499, 0.253), I_b = (0.875, 0.586, 0.297), x_p = 20.5,
    // I_p = (0.860, 0.576, 0.292).
    Request r = svg_request(Kind::Scanline, "scanline_14_20");
    r.selection.scanline = 14;
    r.selection.pixel = 20;
    r.grid = true;
    make_figure(r, kLessons);
    const std::vector<std::string> t = test::svg_texts(r.out);
    CHECK(has_text(t, "I1 = (0.941, 0.632, 0.322)"));
    CHECK(has_text(t, "I2 = (0.554, 0.369, 0.185)"));
    CHECK(has_text(t, "I3 = (0.789, 0.527, 0.264)"));
    CHECK(has_text(t, "y1 = 3.60"));
    CHECK(has_text(t, "y2 = 25.20"));
    CHECK(has_text(t, "y3 = 28.80"));
    CHECK(has_text(t, "yp = 14.5"));
    CHECK(has_text(t, "xa = 33.07"));
    CHECK(has_text(t, "xb = 18.79"));
    CHECK(has_text(t, "xp = 20.5"));
    CHECK(has_text(t, "Ia = (0.746, 0.499, 0.253)"));
    CHECK(has_text(t, "Ib = (0.875, 0.586, 0.297)"));
    CHECK(has_text(t, "Ip = (0.860, 0.576, 0.292)"));
    // The formulas as the derivation substitutes them.
    CHECK(has_text(t,
                   "= (0.746, 0.499, 0.253) · 0.1196 + (0.875, 0.586, 0.297) · 0.8804 = "
                   "(0.860, 0.576, 0.292)"));

    // And against the records of an independent traced render, for the default row.
    Request d = svg_request(Kind::Scanline, "scanline_default");
    make_figure(d, kLessons);
    const std::vector<std::string> td = test::svg_texts(d.out);
    const Scene scene = load_scene(kLessons / "scenes" / "single_triangle.json");
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(scene, {}, img, rec);
    const TriangleRecord& tri = trace.triangles.at(0);
    const int lo = trace.scanlines[tri.first_scanline].y;
    const int hi = trace.scanlines[tri.first_scanline + tri.scanline_count - 1].y;
    const auto s = seek_scanline(trace, 0, (lo + hi) / 2);
    REQUIRE(s);
    const ScanlineRecord& sl = trace.scanlines[*s];
    CHECK(has_text(td, "Ia = " + format_rgb(sl.I_a)));
    CHECK(has_text(td, "Ib = " + format_rgb(sl.I_b)));
    CHECK(has_text(td, "xa = " + format_number(sl.x_a, 2)));
    CHECK(has_text(td, "xb = " + format_number(sl.x_b, 2)));
    const std::uint32_t p = sl.first_pixel + sl.pixel_count / 2;
    CHECK(has_text(td, "Ip = " + format_rgb(trace.pixels[p].I_p)));
}

TEST_CASE("figures: averaging figure: each N_i and N_v are the face normals and their mean") {
    // Vertex 34 of the coarse sphere (8 stacks × 12 slices, r = 1 at the origin), recomputed
    // here with the algorithms' own averaging, independent of the trace and the figure.
    Request r = svg_request(Kind::Averaging, "averaging_34");
    r.scene = kLessons / "scenes" / "coarse_sphere.json";
    r.selection.vertex = 34;
    make_figure(r, kLessons);
    const std::vector<std::string> t = test::svg_texts(r.out);
    const Scene scene = load_scene(kLessons / "scenes" / "coarse_sphere.json");
    const NormalAveraging avg = average_vertex_normals(scene.objects[0].mesh);
    const VertexNormalRecord& v = avg.vertices.at(34);
    REQUIRE(v.m == 6);
    auto vec = [](glm::vec3 a) {
        return "(" + format_number(a.x, 3) + ", " + format_number(a.y, 3) + ", " +
               format_number(a.z, 3) + ")";
    };
    for (std::uint32_t k = 0; k < v.m; ++k) {
        const NormalContribution& c = avg.contributions[v.first_contribution + k];
        CHECK(has_text(t, "N" + std::to_string(k + 1) + " = " + vec(c.N_i)));
        CHECK(has_text(t, "face " + std::to_string(c.face)));
    }
    // N_v = Σ N_i / 6, and the unit normal.
    glm::vec3 sum(0.0f);
    for (std::uint32_t k = 0; k < v.m; ++k) sum += avg.contributions[v.first_contribution + k].N_i;
    CHECK(has_text(t, "= " + vec(sum / 6.0f)));
    CHECK(has_text(t, "N = Nv / |Nv| = " + vec(glm::normalize(sum))));
}

TEST_CASE("figures: averaging figure: by default a clean fan, four faces with four normals") {
    // The pyramid's apex (lessons/scenes/normal_fan.json): apex (0, 0.5, 0), base corners
    // (±1, 0, ±1). Face 0 = (apex, (−1, 0, 1), (1, 0, 1)): (−1, −0.5, 1) × (1, −0.5, 1) =
    // (0, 2, 1), unit (0, 0.894, 0.447); the others turned by 90° about y. Their mean is
    // (0, 0.894, 0), unit (0, 1, 0). No two faces share a normal (a sphere's quads split in
    // two would show each normal twice).
    Request r = svg_request(Kind::Averaging, "averaging_default");
    make_figure(r, kLessons);
    const std::vector<std::string> t = test::svg_texts(r.out);
    CHECK(has_text(t, "N1 = (0.000, 0.894, 0.447)"));
    CHECK(has_text(t, "N2 = (0.447, 0.894, 0.000)"));
    CHECK(has_text(t, "N3 = (0.000, 0.894, −0.447)"));
    CHECK(has_text(t, "N4 = (−0.447, 0.894, 0.000)"));
    CHECK(has_text(t, "= (0.000, 0.894, 0.000)"));
    CHECK(has_text(t, "N = Nv / |Nv| = (0.000, 1.000, 0.000)"));
    CHECK_FALSE(has_text(t, "N5 ="));
}

TEST_CASE("figures: Gouraud meets Phong: the same pixel's I_p under both, as lesson 15 works it") {
    // Lesson 15, steps 7 and 8: pixel (32, 25) of the highlight triangle, I_p (b) = 0.93681
    // under Phong (the local model at N_p) and 0.43073 under Gouraud (the vertices' I
    // interpolated); r and g as the trace records them.
    Request r = svg_request(Kind::GouraudPhong, "gouraud_phong");
    make_figure(r, kLessons);
    const std::vector<std::string> t = test::svg_texts(r.out);
    CHECK(has_text(t, "Ip at P (32, 25) = (0.552, 0.717, 0.937)"));
    CHECK(has_text(t, "Ip at P (32, 25) = (0.129, 0.258, 0.431)"));
    CHECK(has_text(t, "row 25: brightness"));
}

TEST_CASE("figures: every figure's SVG holds its labels as text, in Japanese and in English") {
    struct Want {
        Kind kind;
        const char* en;
        const char* ja;
    };
    const Want wants[] = {
        {Kind::Scanline, "Scanline interpolation", "走査線補間"},
        {Kind::Averaging, "Vertex normal", "頂点法線"},
        {Kind::Reflection, "Specular (Phong)", "鏡面反射（フォン）"},
        {Kind::Transparency, "The slide's labelling: a question", "スライドの表記についての問い"},
        {Kind::ReflectionSequence, "diffuse only", "拡散反射のみ"},
        {Kind::Shadings, "highlight lost", "ハイライトが消える"},
        {Kind::MachBands, "Mach bands", "マッハバンド"},
        {Kind::Flagship, "4. Shading", "4. シェーディング"},
        {Kind::RenderingEquation, "three-point reflectance", "3点間反射伝達率"},
        {Kind::GouraudPhong, "Gouraud meets Phong", "グーローとフォン"},
    };
    for (const Want& w : wants) {
        for (Language l : {Language::English, Language::Japanese}) {
            Request r = svg_request(w.kind, std::string(to_string(w.kind)) + "_" +
                                                (l == Language::English ? "en" : "ja"));
            r.language = l;
            make_figure(r, kLessons);
            INFO(r.out.string());
            CHECK(has_text(test::svg_texts(r.out), l == Language::English ? w.en : w.ja));
        }
    }
}

TEST_CASE("figures: each figure's PNG matches its stored reference within tolerance") {
    // References: tests/figures/data/KIND.png, 30 dpi, English, slide size (about 310 × 175
    // pixels). Tolerance: the mean absolute difference over all channels at most 2 (of 255)
    // and at most 1% of the pixels off by more than 64 in some channel: anti-aliasing and
    // glyph rasterising may move by a level, a misplaced label or curve moves far more.
    // SHADELAB_UPDATE_FIGURE_REFERENCES=1 rewrites the references (then look at them).
    const bool update = test::updating_figure_references();
    for (Kind k : kAllKinds) {
        Request r;
        r.kind = k;
        r.format = Format::Png;
        r.dpi = 30;
        r.language = Language::English;
        const fs::path ref =
            kSource / "tests" / "figures" / "data" / (std::string(to_string(k)) + ".png");
        r.out = update ? ref : out_dir() / (std::string(to_string(k)) + "_30dpi.png");
        make_figure(r, kLessons);
        if (update) continue;
        INFO(to_string(k));
        test::check_png_matches(r.out, ref);
    }
}

TEST_CASE("figures: step sequences: one PDF page, one numbered PNG or one GIF frame per step") {
    Request r;
    r.kind = Kind::Scanline;
    r.steps = Steps{false, 10, 14};  // rows 10 to 14 of the one-triangle lesson: 5 steps
    r.format = Format::Pdf;
    r.out = out_dir() / "sweep.pdf";
    make_figure(r, kLessons);
    const std::string pdf = test::read_file_text(r.out);
    const std::regex page("/Type /Page\\b(?!s)");
    CHECK(std::distance(std::sregex_iterator(pdf.begin(), pdf.end(), page),
                        std::sregex_iterator()) == 5);

    r.format = Format::Png;
    r.dpi = 30;
    r.out = out_dir() / "sweep.png";
    const Written w = make_figure(r, kLessons);
    REQUIRE(w.files.size() == 5);
    CHECK(w.files[0].filename() == "sweep_001.png");
    CHECK(fs::exists(out_dir() / "sweep_005.png"));

    r.out = out_dir() / "sweep.gif";
    make_figure(r, kLessons);
    CHECK(test::read_file_text(r.out).substr(0, 6) == "GIF89a");
}

TEST_CASE("figures: bad requests: each gets its error, and no file is left half-written") {
    auto error_of = [](const Request& r) -> std::string {
        try {
            make_figure(r, kLessons);
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    const fs::path keep = test::make_kept_file(out_dir(), "figures");
    Request r;
    r.out = keep;

    CHECK_FALSE(parse_kind("scanlin").has_value());
    r.selection.triangle = 40;
    CHECK_THAT(error_of(r), Catch::Contains("no triangle 40 in object 0") &&
                                Catch::Contains("it has 1 triangles"));
    r.selection = {};
    r.selection.scanline = 900;
    CHECK_THAT(error_of(r), Catch::Contains("has no scanline 900: its scanlines are rows"));
    r.selection = {};
    r.selection.scanline = 14;
    r.selection.pixel = 99;
    CHECK_THAT(error_of(r), Catch::Contains("has no pixel 99: its span is columns"));
    r.selection = {};

    Request a = r;
    a.kind = Kind::Averaging;
    a.scene = kLessons / "scenes" / "single_triangle.json";  // its normals are given
    CHECK_THAT(error_of(a), Catch::Contains("no vertex normal is averaged"));
    Request t = r;
    t.kind = Kind::Transparency;
    t.scene = kLessons / "scenes" / "coarse_sphere.json";
    CHECK_THAT(error_of(t), Catch::Contains("no transparent material in this scene"));
    Request s = r;
    s.kind = Kind::Shadings;
    s.scene = kLessons / "scenes" / "single_triangle.json";
    CHECK_THAT(error_of(s), Catch::Contains("the scene has no sphere"));

    Request f = r;
    f.font = "No Such Font Family";
    CHECK_THAT(error_of(f),
               Catch::Contains("font 'No Such Font Family'") && Catch::Contains("no such font"));

    Request u = r;
    u.out = keep / "x.pdf";  // a directory that is a file
    CHECK_THAT(error_of(u), Catch::Contains("cannot write: the directory"));
    u.out = out_dir();  // a directory
    CHECK_THAT(error_of(u), Catch::Contains("is a directory"));

    // The file named by every failed request is untouched, and no temporary file is left.
    test::check_kept_file_untouched(keep);
}

TEST_CASE("figures: figure specs: read with defaults, errors named by file and JSON pointer") {
    const fs::path dir = out_dir();
    const auto ok = load_spec(test::write_text_file(dir / "ok.json", R"({"version": 1, "figures": [
        {"kind": "scanline", "selection": {"scanline": 14, "pixel": 20}, "language": "ja",
         "size": "column", "out": "fig1.svg"},
        {"kind": "mach-bands", "selection": {"row": 100}, "out": "fig7.png", "dpi": 72}]})"));
    REQUIRE(ok.size() == 2);
    CHECK(ok[0].kind == Kind::Scanline);
    CHECK(ok[0].format == Format::Svg);
    CHECK(ok[0].size == Size::Column);
    CHECK(ok[0].language == Language::Japanese);
    CHECK(ok[0].out == dir / "fig1.svg");
    CHECK(ok[0].selection.pixel == 20);
    CHECK(ok[1].selection.row == 100);
    CHECK(ok[1].dpi == 72);

    auto error_of = [&](const std::string& name, const std::string& text) -> std::string {
        try {
            load_spec(test::write_text_file(dir / name, text));
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    // The messages are the scene loader's (one JSON reader serves scenes, lessons and specs).
    CHECK_THAT(error_of("kind.json", R"({"figures": [{"kind": "scanlin", "out": "a.pdf"}]})"),
               Catch::Contains("kind.json: /figures/0/kind: unknown value, expected one of "
                               "\"scanline\", \"averaging\"") &&
                   Catch::Contains("got \"scanlin\" (did you mean \"scanline\"?)"));
    CHECK_THAT(
        error_of("key.json", R"({"figures": [{"kind": "scanline", "out": "a.pdf", "colour": 1}]})"),
        Catch::Contains("key.json: /figures/0/colour: unknown key, expected one of kind, scene,") &&
            Catch::Contains("got \"colour\""));
    CHECK_THAT(error_of("sel.json",
                        R"({"kind": "scanline", "out": "a.pdf", "selection": {"triangle": -1}})"),
               Catch::Contains("sel.json: /selection/triangle: out of range, expected an integer "
                               "in [0, 4294967294], got -1"));
    CHECK_THAT(error_of("out.json", R"({"kind": "scanline"})"),
               Catch::Contains("out.json: /out: missing key, expected the file to write"));
    CHECK_THAT(error_of("syntax.json", "{\"kind\": \"scanline\",\n  \"out\": }"),
               Catch::Contains("syntax.json:2:10: JSON syntax error"));
    CHECK_THAT(error_of("lang.json", R"({"kind": "scanline", "out": "a.pdf", "language": "fr"})"),
               Catch::Contains("lang.json: /language: unknown value, expected one of \"ja\", "
                               "\"en\", \"ja+en\", got \"fr\""));
    CHECK_THAT(error_of("twice.json",
                        "{\"kind\": \"scanline\",\n \"out\": \"a.pdf\",\n"
                        " \"kind\": \"flagship\"}"),
               Catch::Contains("twice.json:3:2: duplicate key \"kind\" at the top level "
                               "(first at line 1)"));
    CHECK_THAT(error_of("deep.json", std::string(100000, '[') + std::string(100000, ']')),
               Catch::Contains("deep.json:1:9: JSON nested deeper than 8 levels "
                               "(kMaxSpecJsonDepth in shadelab/figures/figure.h)"));
    CHECK_THAT(error_of("new.json", R"({"version": 2, "figures": []})"),
               Catch::Contains("new.json: /version: version 2 is newer than this build reads"));
}

TEST_CASE("figures: every font of a PDF is embedded, the Japanese face among them") {
    // Each font descriptor Cairo writes must carry its font program (/FontFile2 for TrueType,
    // /FontFile3 for CFF): a descriptor without one is a font the reader has to supply.
    for (Kind k : {Kind::Scanline, Kind::Transparency, Kind::Flagship}) {
        Request r;
        r.kind = k;
        r.language = Language::JapaneseEnglish;
        r.out = out_dir() / (std::string(to_string(k)) + "_fonts.pdf");
        make_figure(r, kLessons);
        const std::string pdf = test::read_file_text(r.out);
        auto count = [&](const std::string& what) {
            std::size_t n = 0;
            for (std::size_t at = pdf.find(what); at != std::string::npos;
                 at = pdf.find(what, at + 1))
                ++n;
            return n;
        };
        INFO(r.out.string());
        CHECK(count("/Type /FontDescriptor") > 0);
        CHECK(count("/FontFile") == count("/Type /FontDescriptor"));
        CHECK(count("IPAexGothic") > 0);
    }
}
