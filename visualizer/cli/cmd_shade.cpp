// `shadelab shade`: the classroom calculator. Evaluates the local model (lecture §4.3) for one
// light given by angles or vectors, and prints every term via formula.h.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "commands.h"
#include "lang.h"
#include "shadelab/error.h"
#include "shadelab/formula.h"
#include "shadelab/lighting.h"

namespace shadelab::cli {

namespace {

// --- Parsing the values: every bad value names its option --------------------------------
float parse_number(const std::string& option, const std::string& text) {
    const char* begin = text.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (text.empty() || end == begin || *end != '\0')
        throw InputError(ErrorCode::BadArgument, option, "expected a number, got '" + text + "'");
    if (!std::isfinite(v))
        throw InputError(ErrorCode::OutOfRange, option, "expected a finite number, got " + text);
    return static_cast<float>(v);
}

std::vector<float> parse_list(const std::string& option, const std::string& text) {
    std::vector<float> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        out.push_back(parse_number(option, text.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

// One number for all channels, or r,g,b.
glm::vec3 parse_channels(const std::string& option, const std::string& text) {
    const std::vector<float> v = parse_list(option, text);
    if (v.size() == 1) return glm::vec3(v[0]);
    if (v.size() == 3) return {v[0], v[1], v[2]};
    throw InputError(ErrorCode::BadArgument, option,
                     "expected one number or r,g,b, got '" + text + "'");
}

// X,Y,Z, normalised; a zero vector has no direction.
glm::vec3 parse_direction(const std::string& option, const std::string& text) {
    const std::vector<float> v = parse_list(option, text);
    if (v.size() != 3)
        throw InputError(ErrorCode::BadArgument, option, "expected X,Y,Z, got '" + text + "'");
    const glm::vec3 d{v[0], v[1], v[2]};
    const float len = glm::length(d);
    if (!(len > 1e-12f))
        throw InputError(ErrorCode::OutOfRange, option, "a zero-length vector has no direction");
    return d / len;
}

void check_range(const std::string& option, glm::vec3 v, float lo, float hi,
                 const std::string& expected) {
    for (int c = 0; c < 3; ++c)
        if (!(v[c] >= lo && v[c] <= hi))
            throw InputError(ErrorCode::OutOfRange, option,
                             "expected " + expected + ", got " + format_number(v[c]));
}
void check_range(const std::string& option, float v, float lo, float hi,
                 const std::string& expected) {
    check_range(option, glm::vec3(v), lo, hi, expected);
}

constexpr float kInf = INFINITY;

struct Options {
    std::string theta = "45", alpha = "20", beta = "30";  // degrees
    std::string normal, light, view;                      // X,Y,Z instead of the angles
    std::string K_d = "0.8", K_r = "0.5", n = "10";       // the lecture's defaults (lighting.h)
    bool schlick = false;
    std::string ambient = "fraction:0.1";
    std::string L_p = "1";
    bool transparent = false;
    std::string K_0 = "0.9", K_1 = "0.2", p = "2", L_b = "0";
    bool in_shadow = false;
    std::string lang;  // ja | en | ja+en; empty: the locale's (lang.h)
    int precision = 3;
};

void run_shade(const Options& o, const std::vector<bool>& transparency_given) {
    // The material, checked value by value.
    Material m;
    m.name = "shade";
    m.K_d = parse_channels("--Kd", o.K_d);
    check_range("--Kd", m.K_d, 0.0f, 1.0f, "K_d in [0, 1]");
    m.K_r = parse_channels("--Kr", o.K_r);
    check_range("--Kr", m.K_r, 0.0f, 1.0f, "K_r in [0, 1]");
    m.specular = o.schlick ? SpecularModel::Schlick : SpecularModel::Constant;
    m.n = parse_number("--n", o.n);
    check_range("--n", m.n, 0.0f, kInf, "n >= 0");

    // Ambient: fraction:F or constant:C (C one number or r,g,b).
    const std::size_t colon = o.ambient.find(':');
    const std::string kind = o.ambient.substr(0, colon);
    const std::string value = colon == std::string::npos ? "" : o.ambient.substr(colon + 1);
    if (kind == "fraction") {
        m.ambient = AmbientMode::Fraction;
        m.ambient_fraction = value.empty() ? 0.1f : parse_number("--ambient", value);
        check_range("--ambient", m.ambient_fraction, 0.0f, 1.0f, "a fraction in [0, 1]");
    } else if (kind == "constant") {
        m.ambient = AmbientMode::Constant;
        if (!value.empty()) m.ambient_constant = parse_channels("--ambient", value);
        check_range("--ambient", m.ambient_constant, 0.0f, kInf, "a constant >= 0");
    } else {
        throw InputError(ErrorCode::BadArgument, "--ambient",
                         "expected fraction:F or constant:C, got '" + o.ambient + "'");
    }

    // Transparency: on with --transparent or any of its parameters.
    m.transparent = o.transparent;
    for (bool given : transparency_given) m.transparent = m.transparent || given;
    m.K_0 = parse_number("--K0", o.K_0);
    check_range("--K0", m.K_0, 0.0f, 1.0f, "K_0 in [0, 1]");
    m.K_1 = parse_number("--K1", o.K_1);
    check_range("--K1", m.K_1, 0.0f, 1.0f, "K_1 in [0, 1]");
    m.p = parse_number("--p", o.p);
    check_range("--p", m.p, 0.0f, kInf, "p >= 0");
    const glm::vec3 L_b = parse_channels("--Lb", o.L_b);
    check_range("--Lb", L_b, 0.0f, kInf, "L_b >= 0");
    const glm::vec3 L_p = parse_channels("--Lp", o.L_p);
    check_range("--Lp", L_p, 0.0f, kInf, "L_p >= 0");

    const Language lang = chosen_language(o.lang);

    // The point: from vectors (N, L, V) or from the three angles.
    LocalModel model;
    std::string where;
    if (!o.normal.empty()) {
        const glm::vec3 N = parse_direction("--normal", o.normal);
        const glm::vec3 L = parse_direction("--light", o.light);
        const glm::vec3 V = parse_direction("--view", o.view);
        const LightSample light{L, L_p, o.in_shadow};
        model = evaluate_local_model(m, N, V, std::span<const LightSample>(&light, 1), L_b);
        auto vec = [](glm::vec3 v) {
            return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " +
                   format_number(v.z) + ")";
        };
        where = "N = " + vec(N) + ", L = " + vec(L) + ", V = " + vec(V) +
                ", R = 2(N·L)N − L = " + vec(model.lights[0].R);
    } else {
        const float theta = parse_number("--theta", o.theta);
        const float alpha = parse_number("--alpha", o.alpha);
        const float beta = parse_number("--beta", o.beta);
        model = local_model_from_angles(m, theta, alpha, beta, L_p, L_b);
        if (o.in_shadow) {
            // Same cosines, but no direct light reaches the point.
            LightTerms& t = model.lights[0];
            const glm::vec3 L = t.L, R = t.R;
            t = light_terms(m, t.cos_theta, t.cos_alpha, L_p, true);
            t.L = L;
            t.R = R;
            finish_local_model(m, model);
        }
        where = "θ = " + format_number(theta, 1) + "°, α = " + format_number(alpha, 1) +
                "°, β = " + format_number(beta, 1) + "° (" +
                pick(lang, "independent inputs", "独立した入力") + ")";
    }

    // The report: inputs, then every term, in the lecture's terms.
    std::printf(
        "%s (lecture §4.3), %s%s: %s\n", pick(lang, "Local model", "局所照明モデル").c_str(),
        pick(lang, "one light", "光源 1 つ").c_str(),
        o.in_shadow ? (", " + pick(lang, "in shadow", "影の中")).c_str() : "", where.c_str());
    const std::string specular =
        o.schlick ? pick(lang, "Schlick K_r(θ), K_r0", "シュリック近似 K_r(θ), K_r0")
                  : pick(lang, "constant", "定数");
    const std::string ambient = pick(lang, "ambient", "環境光") + " " + o.ambient;
    const std::string transparency =
        m.transparent
            ? pick(lang, "transparent", "透明") + " (K_0 = " + format_number(m.K_0) +
                  ", K_1 = " + format_number(m.K_1) + ", p = " + format_exponent(m.p) + ")"
            : pick(lang, "opaque", "不透明");
    std::printf("%s: K_d %s, K_r %s (%s), n = %s, %s, %s\n", pick(lang, "Material", "材質").c_str(),
                o.K_d.c_str(), o.K_r.c_str(), specular.c_str(), format_exponent(m.n).c_str(),
                ambient.c_str(), transparency.c_str());
    FormulaOptions fo;
    fo.precision = o.precision;
    for (const FormulaLine& l : format_local_model(m, model, fo))
        std::printf("  %s\n", to_text(l, lang, o.precision).c_str());
}

}  // namespace

void add_shade_command(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand(
        "shade",
        "The classroom calculator: every term of the local model (lecture §4.3) with the numbers "
        "substituted. Channels are r,g,b; one line when all three agree.");
    auto* theta = sub->add_option("--theta", o->theta, "θ: normal N to light L, degrees")
                      ->capture_default_str();
    auto* alpha = sub->add_option("--alpha", o->alpha, "α: reflection R to view V, degrees")
                      ->capture_default_str();
    auto* beta =
        sub->add_option("--beta", o->beta, "β: view V to normal N, degrees")->capture_default_str();
    auto* normal = sub->add_option("--normal", o->normal,
                                   "N as X,Y,Z (normalised); "
                                   "instead of the angles");
    auto* light = sub->add_option("--light", o->light, "L (towards the light) as X,Y,Z");
    auto* view = sub->add_option("--view", o->view, "V (towards the viewer) as X,Y,Z");
    normal->needs(light, view)->excludes(theta, alpha, beta);
    light->needs(normal, view);
    view->needs(normal, light);
    sub->add_option("--Kd", o->K_d, "K_d in [0, 1]: one number or r,g,b")->capture_default_str();
    sub->add_option("--Kr", o->K_r, "K_r in [0, 1] (K_r0 at θ = 0 with --schlick)")
        ->capture_default_str();
    sub->add_flag("--schlick", o->schlick, "K_r(θ) = K_r0 + (1 − K_r0)(1 − cos θ)^5");
    sub->add_option("--n", o->n, "specular exponent n >= 0 (lecture: 0–10)")->capture_default_str();
    sub->add_option("--ambient", o->ambient,
                    "fraction:F (L_c = F·(L_d + L_r)) or constant:C (C one number or r,g,b)")
        ->capture_default_str();
    sub->add_option("--Lp", o->L_p, "light intensity L_p >= 0: one number or r,g,b")
        ->capture_default_str();
    sub->add_flag("--transparent", o->transparent,
                  "use L_t = K_t·L_b + (1 − K_t)·L_p' (implied by --K0 --K1 --p --Lb)");
    auto* K0 = sub->add_option("--K0", o->K_0, "K_t at β = 0, in [0, 1]")->capture_default_str();
    auto* K1 = sub->add_option("--K1", o->K_1, "K_t at β = 90°, in [0, 1]")->capture_default_str();
    auto* p = sub->add_option("--p", o->p, "transparency strength p >= 0")->capture_default_str();
    auto* Lb = sub->add_option("--Lb", o->L_b, "brightness behind L_b: one number or r,g,b")
                   ->capture_default_str();
    sub->add_flag("--in-shadow", o->in_shadow, "the point is in shadow: no L_d, no L_r");
    add_lang_option(sub, o->lang);
    sub->add_option("--precision", o->precision, "digits after the decimal point")
        ->capture_default_str()
        ->check(CLI::Range(0, 9));
    sub->callback([o, K0, K1, p, Lb] {
        run_shade(*o, {K0->count() > 0, K1->count() > 0, p->count() > 0, Lb->count() > 0});
    });
}

}  // namespace shadelab::cli
