// Drawing for the figures: a Cairo context with the figures' palette, line styles and
// Pango text in the lecture's notation. Every figure draws on a design page of fixed size
// (720 × 405 for a slide, 480 × 360 for a column) scaled to the output, so one layout serves
// both sizes and the text keeps its size relative to the drawing.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/figures/figure.h"
#include "shadelab/raster.h"

namespace shadelab::figures {

// Text for XML and HTML: & < > " as entities (the SVG's text, the index page).
std::string xml_escape(std::string_view s);

struct Rgb {
    double r = 0, g = 0, b = 0;
};
// Okabe & Ito's palette for colour-blind readers; each pair used together also differs in
// lightness (and the curves in dash pattern), so a greyscale print keeps them apart.
namespace okabe_ito {
inline constexpr Rgb black{0.0, 0.0, 0.0};
inline constexpr Rgb orange{0.902, 0.624, 0.0};
inline constexpr Rgb sky_blue{0.337, 0.706, 0.914};
inline constexpr Rgb green{0.0, 0.620, 0.451};  // bluish green
inline constexpr Rgb yellow{0.941, 0.894, 0.259};
inline constexpr Rgb blue{0.0, 0.447, 0.698};
inline constexpr Rgb vermillion{0.835, 0.369, 0.0};
inline constexpr Rgb purple{0.800, 0.475, 0.655};  // reddish purple
}  // namespace okabe_ito
inline constexpr Rgb kInk{0.10, 0.10, 0.12};
inline constexpr Rgb kGrey{0.45, 0.45, 0.48};
inline constexpr Rgb kLight{0.86, 0.86, 0.88};
inline constexpr Rgb kWhite{1, 1, 1};

// How text is anchored at its point: fractions of its box (0, 0 top-left; 0.5, 0.5 centre).
struct Anchor {
    double x = 0, y = 0;
};
struct Box {
    double x = 0, y = 0, w = 0, h = 0;
};

// One text as drawn, in device units (points) with its plain text: the SVG text layer and
// the tests read these.
struct TextItem {
    std::string text;
    double x = 0, y = 0, w = 0, h = 0, size = 0;  // box in points, font size in points
    int page = 0;
};

enum class Face { Text, Math };  // the text face (Japanese and Latin), the formulas' serif

class Canvas {
public:
    Canvas(cairo_t* cr, double width, double height, std::string font, Language language);
    cairo_t* cr() const { return cr_; }
    double width() const { return width_; }    // design units
    double height() const { return height_; }  // design units
    Language language() const { return language_; }
    // The text in the figure's language; ja+en gives "Japanese / English" (or two lines).
    std::string tr(const std::string& en, const std::string& ja, bool two_lines = false) const;
    // A short note (captions): Japanese for ja, English for en and ja+en.
    std::string note(const std::string& en, const std::string& ja) const {
        return language_ == Language::Japanese ? ja : en;
    }

    void line(double x0, double y0, double x1, double y1, Rgb c, double w = 1.2,
              std::vector<double> dash = {});
    void polyline(const std::vector<double>& xy, Rgb c, double w = 1.6,
                  std::vector<double> dash = {});
    void arrow(double x0, double y0, double x1, double y1, Rgb c, double w = 1.6, double head = 8);
    void polygon(const std::vector<double>& xy, const Rgb* fill, const Rgb* stroke, double w = 1.2,
                 double alpha = 1);
    void rect(double x, double y, double w, double h, const Rgb* fill, const Rgb* stroke,
              double lw = 1, double alpha = 1);
    void circle(double x, double y, double r, const Rgb* fill, const Rgb* stroke, double w = 1.2);
    void arc(double x, double y, double r, double a0, double a1, Rgb c, double w = 1.2);

    // Pango markup at (x, y), anchored; size in design units; max_width wraps (0: none).
    // halo: a white box behind the text (labels over lines). hanging: the wrapped lines
    // after the first are indented by this much (a formula's continuation).
    Box text(const std::string& markup, double x, double y, Anchor a = {}, double size = 13,
             Rgb c = kInk, Face face = Face::Text, double max_width = 0, bool halo = false,
             double hanging = 0);
    Box measure(const std::string& markup, double size = 13, Face face = Face::Text,
                double max_width = 0, double hanging = 0);
    // A rendered image, nearest-neighbour (pixels stay pixels) or smooth.
    void image(const std::vector<std::uint8_t>& rgb, int w, int h, double x, double y, double dw,
               double dh, bool nearest = true);

    const std::vector<TextItem>& texts() const { return texts_; }

private:
    cairo_t* cr_;
    double width_, height_;
    std::string font_;
    Language language_;
    std::vector<TextItem> texts_;
};

// Notation to Pango markup: "I_a" → I<sub>a</sub> with I in italic, "cos^n α" → cos<sup>n</sup>
// α, "L_p'" → L<sub>p</sub>′; words (cos, max) and numbers stay upright; & < > escaped.
std::string math(std::string_view notation);
// Text with notation in it: the words holding _ or ^ typeset as math(), the rest escaped
// ("走査線補間: I_a, I_b と I_p").
std::string mixed(std::string_view text);
// Plain text escaped for Pango markup, which takes XML's entities.
inline std::string escape(std::string_view text) {
    return xml_escape(text);
}

// The design page of a size (units) and its size in points.
struct Page {
    double design_w, design_h;  // design units
    double width_pt, height_pt;
};
Page page_of(Size s);

// Writes pages drawn by `draw(canvas, page_index)` to `out` in `format` (PNG: one file, page
// 0; PDF: every page; SVG: page 0), through a temporary file and a rename. Returns the texts
// drawn (all pages). The font is checked to exist first.
std::vector<TextItem> write_pages(const std::filesystem::path& out, Format format, Size size,
                                  double dpi, const std::string& font, Language language, int pages,
                                  const std::function<void(Canvas&, int)>& draw);
// The same into RGBA pixels (for GIF frames): width × height, 4 bytes per pixel (B, G, R, A).
std::vector<std::uint8_t> draw_pixels(Size size, double dpi, const std::string& font,
                                      Language language, const std::function<void(Canvas&)>& draw,
                                      int& width, int& height);
// Throws InputError(MissingFile) when fontconfig has no face of this family.
void require_font(const std::string& family);

}  // namespace shadelab::figures
