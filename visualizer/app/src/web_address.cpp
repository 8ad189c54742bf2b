// The page's address read and written (web_address.h).
#include "shadelab/app/web_address.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>

#include "shadelab/app/app.h"

namespace shadelab::app {

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// A positive whole number, all of `text`.
std::optional<long> whole_number(std::string_view text) {
    long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size() || v < 1) return std::nullopt;
    return v;
}

std::string stem_of(const std::string& file) {
    return std::filesystem::path(file).stem().string();
}

}  // namespace

std::string percent_decode(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '+') {
            out += ' ';
        } else if (text[i] == '%' && i + 2 < text.size() && hex_value(text[i + 1]) >= 0 &&
                   hex_value(text[i + 2]) >= 0) {
            out += char(hex_value(text[i + 1]) * 16 + hex_value(text[i + 2]));
            i += 2;
        } else {
            out += text[i];
        }
    }
    return out;
}

std::string percent_encode(std::string_view text) {
    static const char* digits = "0123456789ABCDEF";
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) || c == '-' || c == '_' || c == '.' || c == '~' || c == ',') {
            out += c;
        } else {
            out += '%';
            out += digits[u >> 4];
            out += digits[u & 15];
        }
    }
    return out;
}

WebAddress parse_address(std::string_view query, std::vector<std::string>* problems) {
    WebAddress a;
    const auto problem = [&](const std::string& key, const std::string& value,
                             const std::string& what) {
        if (problems) problems->push_back(key + ": " + value + " is not " + what);
    };
    if (!query.empty() && query.front() == '?') query.remove_prefix(1);
    while (!query.empty()) {
        const std::size_t amp = std::min(query.find('&'), query.size());
        const std::string_view pair = query.substr(0, amp);
        query.remove_prefix(std::min(amp + 1, query.size()));
        const std::size_t eq = std::min(pair.find('='), pair.size());
        const std::string key = percent_decode(pair.substr(0, eq));
        const std::string value =
            eq < pair.size() ? percent_decode(pair.substr(eq + 1)) : std::string();
        if (key == "lesson") {
            a.lesson = value;
        } else if (key == "step") {
            if (const auto n = whole_number(value))
                a.step = std::size_t(*n);
            else
                problem(key, value, "a step number (1, 2, ...)");
        } else if (key == "scene") {
            a.scene = value;
        } else if (key == "seek") {
            a.seek = value;
        } else if (key == "lang") {
            if (const auto l = parse_language(value))
                a.language = *l;
            else
                problem(key, value, "a language (en, ja, ja+en)");
        } else if (key == "tab") {
            if (value == "explorer")
                a.explorer = true;
            else if (value != "player")
                problem(key, value, "a tab (player, explorer)");
        } else if (key == "bench") {
            if (const auto n = whole_number(value))
                a.bench = int(std::min(*n, 100000L));
            else
                problem(key, value, "a number of frames");
        }
    }
    return a;
}

std::string to_query(const WebAddress& a) {
    std::string q;
    const auto add = [&](const char* key, const std::string& value) {
        q += (q.empty() ? "?" : "&") + std::string(key) + "=" + percent_encode(value);
    };
    if (!a.lesson.empty()) add("lesson", a.lesson);
    if (a.step > 0) add("step", std::to_string(a.step));
    if (!a.scene.empty()) add("scene", a.scene);
    if (!a.seek.empty()) add("seek", a.seek);
    if (a.explorer) add("tab", "explorer");
    if (a.language) add("lang", std::string(to_string(*a.language)));
    if (a.bench > 0) add("bench", std::to_string(a.bench));
    return q;
}

std::optional<std::string> lesson_file_for(const std::vector<std::string>& files,
                                           const std::string& key) {
    if (key.empty()) return std::nullopt;
    for (const std::string& f : files)
        if (stem_of(f) == key) return f;
    // "7" names "07_…": compare the leading numbers as numbers.
    const auto number = whole_number(key);
    for (const std::string& f : files) {
        const std::string stem = stem_of(f);
        const std::size_t us = stem.find('_');
        if (us == std::string::npos) continue;
        if (stem.compare(0, us, key) == 0) return f;
        if (number && whole_number(std::string_view(stem).substr(0, us)) == number) return f;
    }
    return std::nullopt;
}

std::string lesson_key(const std::string& file) {
    const std::string stem = stem_of(file);
    const std::size_t us = stem.find('_');
    if (us != std::string::npos && us > 0 &&
        std::all_of(stem.begin(), stem.begin() + long(us),
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        return stem.substr(0, us);
    return stem;
}

WebAddress address_of(const AppState& s) {
    WebAddress a;
    a.language = s.view.language;
    if (s.tab == Tab::Player && s.lesson.lesson) {
        a.lesson = lesson_key(s.lesson.lesson->file);
        a.step = s.lesson.step + 1;
        return a;
    }
    const Player& p = *s.player.player;
    if (s.tab == Tab::Player && !p.empty()) {
        a.scene = stem_of(p.label());
        const StepName n = p.current_name();
        const std::string of = " of object " + std::to_string(n.object);
        switch (n.kind) {
            case StepName::Kind::Pixel:
                a.seek = "pixel " + std::to_string(n.x) + "," + std::to_string(n.y);
                break;
            case StepName::Kind::Scanline:
                a.seek = "scanline " + std::to_string(n.y) + " of triangle " +
                         std::to_string(n.triangle) + of;
                break;
            case StepName::Kind::MeshTriangle:
                a.seek = "triangle " + std::to_string(n.triangle) + of;
                break;
            case StepName::Kind::MeshVertex:
                a.seek = "vertex " + std::to_string(n.vertex) + of;
                break;
            case StepName::Kind::WholeObject:
                a.seek = std::to_string(p.step_index());
                break;
        }
        return a;
    }
    a.explorer = true;
    return a;
}

}  // namespace shadelab::app
