// The figures' canvas: Cairo shapes, Pango text, and the writing of PDF, SVG and PNG.
#include "canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>
#include <pango/pangocairo.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "shadelab/error.h"
#include "shadelab/formats/output_file.h"

namespace shadelab::figures {

namespace {

void set(cairo_t* cr, Rgb c, double alpha = 1) {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void set_dash(cairo_t* cr, const std::vector<double>& dash) {
    cairo_set_dash(cr, dash.data(), int(dash.size()), 0);
}

bool starts_utf8(unsigned char c) {
    return (c & 0xC0) != 0x80;
}

// The UTF-8 character at s[i] (its bytes).
std::string_view char_at(std::string_view s, std::size_t i) {
    std::size_t j = i + 1;
    while (j < s.size() && !starts_utf8(static_cast<unsigned char>(s[j]))) ++j;
    return s.substr(i, j - i);
}

bool is_lower_greek(std::string_view ch) {
    // U+03B1..U+03C9 are CE B1..CF 89 in UTF-8.
    if (ch.size() != 2) return false;
    const auto a = static_cast<unsigned char>(ch[0]), b = static_cast<unsigned char>(ch[1]);
    return (a == 0xCE && b >= 0xB1) || (a == 0xCF && b <= 0x89);
}

bool is_alpha(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool is_alnum(char c) {
    return is_alpha(c) || (c >= '0' && c <= '9');
}

// A token after _ or ^: {…}, a run of letters and digits, or one character.
std::string_view script_token(std::string_view s, std::size_t& i) {
    if (i >= s.size()) return {};
    if (s[i] == '{') {
        const std::size_t end = s.find('}', i);
        if (end != std::string_view::npos) {
            const std::string_view t = s.substr(i + 1, end - i - 1);
            i = end + 1;
            return t;
        }
    }
    std::size_t j = i;
    while (j < s.size() && is_alnum(s[j])) ++j;
    if (j == i) j = i + char_at(s, i).size();
    const std::string_view t = s.substr(i, j - i);
    i = j;
    return t;
}

std::string math_run(std::string_view s);

// One piece: a single Latin letter or a lower-case Greek letter is a variable (italic); words,
// digits and signs are upright.
std::string math_run(std::string_view s) {
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (c == '_' || c == '^') {
            ++i;
            const std::string_view t = script_token(s, i);
            const char* tag = c == '_' ? "sub" : "sup";
            out += std::string("<") + tag + ">" + math_run(t) + "</" + tag + ">";
            continue;
        }
        if (is_alpha(c)) {
            std::size_t j = i;
            while (j < s.size() && is_alpha(s[j])) ++j;
            const std::string_view word = s.substr(i, j - i);
            out += word.size() == 1 ? "<i>" + std::string(word) + "</i>" : std::string(word);
            i = j;
            continue;
        }
        const std::string_view ch = char_at(s, i);
        i += ch.size();
        if (ch == "'")
            out += "\u2032";
        else if (ch == "&")
            out += "&amp;";
        else if (ch == "<")
            out += "&lt;";
        else if (ch == ">")
            out += "&gt;";
        else if (is_lower_greek(ch))
            out += "<i>" + std::string(ch) + "</i>";
        else
            out += ch;
    }
    return out;
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t s, const char* what) {
    if (s != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string(what) + ": " + cairo_status_to_string(s));
}

// The texts as an SVG layer: invisible (the drawn glyphs show them) but selectable and
// searchable, each at the place and size it was drawn.
std::string svg_text_layer(const std::vector<TextItem>& texts) {
    std::string out =
        "<g id=\"text\" fill=\"#000\" fill-opacity=\"0\" font-family=\"sans-serif\">\n";
    char buf[160];
    for (const TextItem& t : texts) {
        if (t.text.empty()) continue;
        std::snprintf(buf, sizeof buf,
                      "<text x=\"%.2f\" y=\"%.2f\" font-size=\"%.2f\" textLength=\"%.2f\" "
                      "lengthAdjust=\"spacingAndGlyphs\">",
                      t.x, t.y + t.h * 0.8, t.size, t.w);
        std::string text = t.text;
        for (char& c : text)
            if (c == '\n') c = ' ';
        out += buf + xml_escape(text) + "</text>\n";
    }
    return out + "</g>\n";
}

}  // namespace

std::string xml_escape(std::string_view s) {
    std::string out;
    for (char c : s) {
        if (c == '&')
            out += "&amp;";
        else if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

std::string math(std::string_view notation) {
    return math_run(notation);
}

std::string mixed(std::string_view text) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        std::size_t j = text.find(' ', i);
        if (j == std::string_view::npos) j = text.size();
        const std::string_view word = text.substr(i, j - i);
        const bool notation =
            word.find('_') != std::string_view::npos || word.find('^') != std::string_view::npos;
        out += notation ? math(word) : escape(word);
        if (j < text.size()) out += ' ';
        i = j + 1;
    }
    return out;
}

Page page_of(Size s) {
    // A 16:9 slide is 10 × 5.625 in (254 × 142.9 mm); an A4 column 85 × 63.75 mm (4:3).
    if (s == Size::Slide) return {720, 405, 720, 405};
    // A4 landscape, 297 × 210 mm: the slide's width, its height stretched to the page.
    if (s == Size::A4) return {720, 720 * 210.0 / 297.0, 297 / 25.4 * 72, 210 / 25.4 * 72};
    return {480, 360, 85 / 25.4 * 72, 63.75 / 25.4 * 72};
}

void require_font(const std::string& family) {
    FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
    if (!pattern)
        throw InputError(ErrorCode::BadArgument, "--font", "'" + family + "': not a font name");
    FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result;
    FcPattern* match = FcFontMatch(nullptr, pattern, &result);
    bool found = false;
    if (match) {
        FcChar8* name = nullptr;
        for (int k = 0; FcPatternGetString(match, FC_FAMILY, k, &name) == FcResultMatch; ++k)
            if (FcStrCmpIgnoreCase(name, reinterpret_cast<const FcChar8*>(family.c_str())) == 0)
                found = true;
        FcPatternDestroy(match);
    }
    FcPatternDestroy(pattern);
    if (!found)
        throw InputError(ErrorCode::MissingFile, "font '" + family + "'",
                         "no such font is installed (fc-list lists the installed ones); the "
                         "figures need a face with Japanese glyphs, e.g. IPAexGothic from the "
                         "Debian package fonts-ipaexfont-gothic");
}

Canvas::Canvas(cairo_t* cr, double width, double height, std::string font, Language language)
    : cr_(cr), width_(width), height_(height), font_(std::move(font)), language_(language) {}

std::string Canvas::tr(const std::string& en, const std::string& ja, bool two_lines) const {
    return pick(language_, en, ja, two_lines ? Joined::Lines : Joined::Slash);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, double w,
                  std::vector<double> dash) {
    polyline({x0, y0, x1, y1}, c, w, std::move(dash));
}

void Canvas::polyline(const std::vector<double>& xy, Rgb c, double w, std::vector<double> dash) {
    if (xy.size() < 4) return;
    cairo_save(cr_);
    cairo_move_to(cr_, xy[0], xy[1]);
    for (std::size_t i = 2; i + 1 < xy.size(); i += 2) cairo_line_to(cr_, xy[i], xy[i + 1]);
    set(cr_, c);
    cairo_set_line_width(cr_, w);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    set_dash(cr_, dash);
    cairo_stroke(cr_);
    cairo_restore(cr_);
}

void Canvas::arrow(double x0, double y0, double x1, double y1, Rgb c, double w, double head) {
    const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
    if (len < 1e-9) return;
    const double ux = dx / len, uy = dy / len;
    const double bx = x1 - ux * head, by = y1 - uy * head;  // the head's base
    line(x0, y0, bx + ux * head * 0.2, by + uy * head * 0.2, c, w);
    const double hw = head * 0.42;
    polygon({x1, y1, bx - uy * hw, by + ux * hw, bx + uy * hw, by - ux * hw}, &c, nullptr);
}

void Canvas::polygon(const std::vector<double>& xy, const Rgb* fill, const Rgb* stroke, double w,
                     double alpha) {
    if (xy.size() < 6) return;
    cairo_save(cr_);
    cairo_move_to(cr_, xy[0], xy[1]);
    for (std::size_t i = 2; i + 1 < xy.size(); i += 2) cairo_line_to(cr_, xy[i], xy[i + 1]);
    cairo_close_path(cr_);
    if (fill) {
        set(cr_, *fill, alpha);
        stroke ? cairo_fill_preserve(cr_) : cairo_fill(cr_);
    }
    if (stroke) {
        set(cr_, *stroke);
        cairo_set_line_width(cr_, w);
        cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
        cairo_stroke(cr_);
    }
    cairo_restore(cr_);
}

void Canvas::rect(double x, double y, double w, double h, const Rgb* fill, const Rgb* stroke,
                  double lw, double alpha) {
    polygon({x, y, x + w, y, x + w, y + h, x, y + h}, fill, stroke, lw, alpha);
}

void Canvas::circle(double x, double y, double r, const Rgb* fill, const Rgb* stroke, double w) {
    cairo_save(cr_);
    cairo_new_path(cr_);
    cairo_arc(cr_, x, y, r, 0, 2 * M_PI);
    if (fill) {
        set(cr_, *fill);
        stroke ? cairo_fill_preserve(cr_) : cairo_fill(cr_);
    }
    if (stroke) {
        set(cr_, *stroke);
        cairo_set_line_width(cr_, w);
        cairo_stroke(cr_);
    }
    cairo_restore(cr_);
}

void Canvas::arc(double x, double y, double r, double a0, double a1, Rgb c, double w) {
    cairo_save(cr_);
    cairo_new_path(cr_);
    if (a1 >= a0)
        cairo_arc(cr_, x, y, r, a0, a1);
    else
        cairo_arc_negative(cr_, x, y, r, a0, a1);
    set(cr_, c);
    cairo_set_line_width(cr_, w);
    cairo_stroke(cr_);
    cairo_restore(cr_);
}

namespace {

// <sub> and <sup> as spans of explicit size and rise: Pango's own scale them from a size in
// points at its resolution, which goes wrong on a scaled context with an absolute font size.
// The context's resolution is 72, so a span's size in points is in user units.
std::string scripts(const std::string& markup, double size) {
    std::string out;
    std::vector<double> sizes{size};
    std::vector<double> rises{0};
    std::size_t i = 0;
    while (i < markup.size()) {
        const bool open_sub = markup.compare(i, 5, "<sub>") == 0;
        const bool open_sup = markup.compare(i, 5, "<sup>") == 0;
        if (open_sub || open_sup) {
            const double cur = sizes.back();
            const double next = cur * 0.72;
            const double rise = rises.back() + (open_sub ? -0.16 * cur : 0.36 * cur);
            sizes.push_back(next);
            rises.push_back(rise);
            char buf[96];
            std::snprintf(buf, sizeof buf, "<span size=\"%d\" rise=\"%d\">",
                          int(next * PANGO_SCALE), int(rise * PANGO_SCALE));
            out += buf;
            i += 5;
            continue;
        }
        if (markup.compare(i, 6, "</sub>") == 0 || markup.compare(i, 6, "</sup>") == 0) {
            if (sizes.size() > 1) sizes.pop_back(), rises.pop_back();
            out += "</span>";
            i += 6;
            continue;
        }
        out += markup[i++];
    }
    return out;
}

PangoLayout* make_layout(cairo_t* cr, const std::string& font, const std::string& source,
                         double size, Face face, double max_width, double hanging) {
    const std::string markup = scripts(source, size);
    PangoLayout* layout = pango_cairo_create_layout(cr);
    pango_cairo_context_set_resolution(pango_layout_get_context(layout), 72);
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    pango_cairo_context_set_font_options(pango_layout_get_context(layout), options);
    cairo_font_options_destroy(options);
    pango_layout_context_changed(layout);
    const std::string family = face == Face::Math ? "DejaVu Serif," + font : font + ",DejaVu Sans";
    PangoFontDescription* desc = pango_font_description_from_string(family.c_str());
    pango_font_description_set_absolute_size(desc, size * PANGO_SCALE);
    pango_layout_set_font_description(layout, desc);
    pango_font_description_free(desc);
    GError* error = nullptr;
    if (!pango_parse_markup(markup.c_str(), -1, 0, nullptr, nullptr, nullptr, &error)) {
        const std::string message = error ? error->message : "?";
        if (error) g_error_free(error);
        g_object_unref(layout);
        throw std::logic_error("figure text is not valid Pango markup (" + message +
                               "): " + markup);
    }
    pango_layout_set_markup(layout, markup.c_str(), -1);
    if (max_width > 0) {
        pango_layout_set_width(layout, int(max_width * PANGO_SCALE));
        pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
        if (hanging > 0) pango_layout_set_indent(layout, -int(hanging * PANGO_SCALE));
    }
    return layout;
}

}  // namespace

Box Canvas::measure(const std::string& markup, double size, Face face, double max_width,
                    double hanging) {
    PangoLayout* layout = make_layout(cr_, font_, markup, size, face, max_width, hanging);
    PangoRectangle logical;
    pango_layout_get_extents(layout, nullptr, &logical);
    g_object_unref(layout);
    return {0, 0, double(logical.width) / PANGO_SCALE, double(logical.height) / PANGO_SCALE};
}

Box Canvas::text(const std::string& markup, double x, double y, Anchor a, double size, Rgb c,
                 Face face, double max_width, bool halo, double hanging) {
    PangoLayout* layout = make_layout(cr_, font_, markup, size, face, max_width, hanging);
    // Lines of a label anchored at its right (centre) are aligned right (centred).
    pango_layout_set_alignment(layout, a.x > 0.75   ? PANGO_ALIGN_RIGHT
                                       : a.x > 0.25 ? PANGO_ALIGN_CENTER
                                                    : PANGO_ALIGN_LEFT);
    PangoRectangle logical;
    pango_layout_get_extents(layout, nullptr, &logical);
    const double w = double(logical.width) / PANGO_SCALE, h = double(logical.height) / PANGO_SCALE;
    const double left = x - a.x * w, top = y - a.y * h;
    if (halo) {
        const double pad = size * 0.15;
        const Rgb white = kWhite;
        rect(left - pad, top, w + 2 * pad, h, &white, nullptr, 0, 0.78);
    }
    cairo_save(cr_);
    set(cr_, c);
    cairo_move_to(cr_, left - double(logical.x) / PANGO_SCALE, top);
    pango_cairo_show_layout(cr_, layout);
    cairo_restore(cr_);
    // The box in device units for the text layer and the tests.
    double dx = left, dy = top, dx1 = left + w, dy1 = top + h, ds = size, zero = 0;
    cairo_user_to_device(cr_, &dx, &dy);
    cairo_user_to_device(cr_, &dx1, &dy1);
    cairo_user_to_device_distance(cr_, &ds, &zero);
    texts_.push_back({pango_layout_get_text(layout), dx, dy, dx1 - dx, dy1 - dy, ds});
    g_object_unref(layout);
    return {left, top, w, h};
}

void Canvas::image(const std::vector<std::uint8_t>& rgb, int w, int h, double x, double y,
                   double dw, double dh, bool nearest) {
    if (w <= 0 || h <= 0) return;
    SurfacePtr img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
    cairo_surface_flush(img.get());
    unsigned char* data = cairo_image_surface_get_data(img.get());
    const int stride = cairo_image_surface_get_stride(img.get());
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const std::uint8_t* p = &rgb[(std::size_t(j) * std::size_t(w) + std::size_t(i)) * 3];
            auto* q = reinterpret_cast<std::uint32_t*>(data + j * stride) + i;
            *q = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
        }
    cairo_surface_mark_dirty(img.get());
    cairo_save(cr_);
    cairo_rectangle(cr_, x, y, dw, dh);
    cairo_clip(cr_);
    cairo_translate(cr_, x, y);
    cairo_scale(cr_, dw / w, dh / h);
    cairo_set_source_surface(cr_, img.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr_),
                             nearest ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_BEST);
    cairo_paint(cr_);
    cairo_restore(cr_);
}

std::vector<TextItem> write_pages(const std::filesystem::path& out, Format format, Size size,
                                  double dpi, const std::string& font, Language language, int pages,
                                  const std::function<void(Canvas&, int)>& draw) {
    require_font(font);
    const Page page = page_of(size);
    std::string bytes;
    SurfacePtr surface;
    if (format == Format::Png) {
        const int w = int(std::lround(page.width_pt * dpi / 72.0));
        const int h = int(std::lround(page.height_pt * dpi / 72.0));
        surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
        pages = 1;
    } else if (format == Format::Pdf) {
        surface.reset(cairo_pdf_surface_create_for_stream(append_bytes, &bytes, page.width_pt,
                                                          page.height_pt));
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "ShadeLab");
    } else {
        surface.reset(cairo_svg_surface_create_for_stream(append_bytes, &bytes, page.width_pt,
                                                          page.height_pt));
        cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
        pages = 1;
    }
    check(cairo_surface_status(surface.get()), "cairo surface");
    ContextPtr cr(cairo_create(surface.get()));
    std::vector<TextItem> texts;
    for (int k = 0; k < pages; ++k) {
        cairo_save(cr.get());
        if (format == Format::Png) cairo_scale(cr.get(), dpi / 72.0, dpi / 72.0);
        cairo_scale(cr.get(), page.width_pt / page.design_w, page.height_pt / page.design_h);
        cairo_set_source_rgb(cr.get(), 1, 1, 1);
        cairo_paint(cr.get());
        Canvas canvas(cr.get(), page.design_w, page.design_h, font, language);
        draw(canvas, k);
        for (TextItem t : canvas.texts()) {
            t.page = k;
            texts.push_back(std::move(t));
        }
        cairo_restore(cr.get());
        if (format == Format::Pdf) cairo_show_page(cr.get());
    }
    check(cairo_status(cr.get()), "cairo drawing");
    cr.reset();
    if (format == Format::Png) {
        cairo_surface_flush(surface.get());
        check(cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes), "PNG");
    } else {
        cairo_surface_finish(surface.get());
        check(cairo_surface_status(surface.get()), "cairo output");
    }
    surface.reset();
    if (format == Format::Svg) {
        const std::size_t end = bytes.rfind("</svg>");
        if (end != std::string::npos) bytes.insert(end, svg_text_layer(texts));
    }
    formats::write_output_file(out, bytes);
    return texts;
}

std::vector<std::uint8_t> draw_pixels(Size size, double dpi, const std::string& font,
                                      Language language, const std::function<void(Canvas&)>& draw,
                                      int& width, int& height) {
    require_font(font);
    const Page page = page_of(size);
    width = int(std::lround(page.width_pt * dpi / 72.0));
    height = int(std::lround(page.height_pt * dpi / 72.0));
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
    ContextPtr cr(cairo_create(surface.get()));
    cairo_scale(cr.get(), dpi / 72.0 * page.width_pt / page.design_w,
                dpi / 72.0 * page.height_pt / page.design_h);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    Canvas canvas(cr.get(), page.design_w, page.design_h, font, language);
    draw(canvas);
    check(cairo_status(cr.get()), "cairo drawing");
    cr.reset();
    cairo_surface_flush(surface.get());
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    std::vector<std::uint8_t> out(std::size_t(width) * std::size_t(height) * 4);
    for (int j = 0; j < height; ++j)
        std::copy(data + j * stride, data + j * stride + width * 4,
                  out.begin() + std::ptrdiff_t(j) * width * 4);
    return out;
}

}  // namespace shadelab::figures
