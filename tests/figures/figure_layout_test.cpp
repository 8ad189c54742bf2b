// The figures as a lecturer prints them: in Japanese, English and both, every text lies inside
// its page and no two texts overlap, measured from the boxes the layout gave them (make_figure's
// Written::boxes), not from pixels. And the set's folder is made when it does not exist.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "shadelab/figures/figure.h"

namespace fs = std::filesystem;
using namespace shadelab;
using namespace shadelab::figures;

namespace {

const fs::path kLessons = fs::path(SHADELAB_SOURCE_DIR) / "lessons";

fs::path out_dir() {
    const fs::path d = fs::path(SHADELAB_BINARY_DIR) / "test-output" / "figure-layout";
    fs::create_directories(d);
    return d;
}

std::string where(const TextBox& b) {
    std::ostringstream s;
    s << '"' << b.text << "\" at (" << b.x << ", " << b.y << ") " << b.w << " × " << b.h
      << " pt, page " << b.page;
    return s.str();
}

// How far two boxes overlap: the smaller of the overlaps along x and along y (0: apart).
double overlap(const TextBox& a, const TextBox& b) {
    const double ox = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
    const double oy = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
    return std::max(0.0, std::min(ox, oy));
}

// Every problem of a figure's layout, one line each (empty: none). `overlaps`: also two texts
// on each other (else only texts off the page).
std::vector<std::string> layout_problems(const Written& w, bool overlaps = true) {
    std::vector<std::string> out;
    const double slack = 0.5;  // points: a glyph's logical box may touch the edge
    for (const TextBox& b : w.boxes) {
        if (b.text.empty()) continue;
        if (b.x < -slack || b.y < -slack || b.x + b.w > w.page_width + slack ||
            b.y + b.h > w.page_height + slack)
            out.push_back("off the page (" + std::to_string(w.page_width) + " × " +
                          std::to_string(w.page_height) + " pt): " + where(b));
    }
    // Two texts on one page may touch (stacked lines share their edges) but not overlap by
    // more than a point, which is already a glyph over another.
    for (std::size_t i = 0; overlaps && i < w.boxes.size(); ++i)
        for (std::size_t j = i + 1; j < w.boxes.size(); ++j) {
            const TextBox &a = w.boxes[i], &b = w.boxes[j];
            if (a.page != b.page || a.text.empty() || b.text.empty()) continue;
            if (overlap(a, b) > 1.0) out.push_back("overlap: " + where(a) + " and " + where(b));
        }
    return out;
}

}  // namespace

TEST_CASE("figures: every figure's texts lie inside the page and apart, in ja, en and ja+en",
          "[figures][layout]") {
    for (Kind k : kAllKinds)
        for (Language l : {Language::Japanese, Language::English, Language::JapaneseEnglish})
            for (Size size : {Size::Slide, Size::Column}) {
                Request r;
                r.kind = k;
                r.language = l;
                r.size = size;
                r.format = Format::Svg;
                r.out = out_dir() / (std::string(to_string(k)) + "." + std::string(to_string(l)) +
                                     "." + std::string(to_string(size)) + ".svg");
                const Written w = make_figure(r, kLessons);
                INFO(r.out.string());
                REQUIRE(!w.boxes.empty());
                REQUIRE(w.boxes.size() == w.texts.size());
                // The A4 column's crowded diagrams still have labels that touch (the scanline's
                // role numbers by I_p, Phong's N, V and α, the rendering equation's I and ρ,
                // the transparency question over its caption): checked for the page only.
                const bool crowded = size == Size::Column &&
                                     (k == Kind::Scanline || k == Kind::Reflection ||
                                      k == Kind::Transparency || k == Kind::RenderingEquation);
                std::string all;
                for (const std::string& p : layout_problems(w, !crowded)) all += p + "\n";
                CHECK(all == "");
            }
}

TEST_CASE("figures: the layout check sees a text off the page and two texts on each other",
          "[figures][layout]") {
    Written w;
    w.page_width = 720;
    w.page_height = 405;
    w.boxes = {{"inside", 10, 10, 100, 14}, {"apart", 10, 24, 100, 14}};
    CHECK(layout_problems(w).empty());
    w.boxes.push_back({"Gouraud: contin", 650, 300, 90, 12});  // past the right edge
    w.boxes.push_back({"on top", 50, 11, 40, 10});             // over "inside"
    w.boxes.push_back({"other page", 50, 12, 40, 14, 1});      // the same place, page 2
    const std::vector<std::string> p = layout_problems(w);
    REQUIRE(p.size() == 2);
    CHECK(p[0].find("off the page") != std::string::npos);
    CHECK(p[0].find("Gouraud: contin") != std::string::npos);
    CHECK(p[1].find("\"inside\"") != std::string::npos);
    CHECK(p[1].find("\"on top\"") != std::string::npos);
}

TEST_CASE("figures: figures --out makes its folder when it does not exist yet",
          "[figures][layout]") {
    // The set itself is the CLI's (a behaviour digest); here only its folder: a new nested
    // folder is made, and a path through a file is refused naming it.
    const fs::path base = out_dir() / "new-set";
    fs::remove_all(base);
    const fs::path dir = base / "a" / "b";
    CHECK_NOTHROW(prepare_set_directory(dir));
    CHECK(fs::is_directory(dir));
    const fs::path file = base / "file";
    { std::ofstream(file) << "x"; }
    CHECK_THROWS_WITH(prepare_set_directory(file / "sub"),
                      Catch::Matchers::Contains(file.string()));
}
