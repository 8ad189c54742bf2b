// The UI text table: every label in both languages; the bilingual form.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "shadelab/app/app.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;

namespace {
bool has_non_ascii(std::string_view s) {
    for (unsigned char c : s)
        if (c >= 0x80) return true;
    return false;
}
}  // namespace

TEST_CASE("Every UI text exists in Japanese and English", "[app][labels]") {
    std::set<std::string_view> ids;
    for (const TextEntry& e : kTexts) {
        INFO("text id " << e.id);
        CHECK_FALSE(e.ja.empty());
        CHECK_FALSE(e.en.empty());
        CHECK(has_non_ascii(e.ja));  // the Japanese column holds Japanese (or Greek) text
        CHECK(ids.insert(e.id).second);
    }
    CHECK(ids.size() == static_cast<std::size_t>(Text::Count));
}

TEST_CASE("Every formula term and every shortcut has a description", "[app][labels]") {
    for (int t = 0; t <= static_cast<int>(FormulaTerm::L); ++t) {
        const Text d = term_description(static_cast<FormulaTerm>(t));
        CHECK_FALSE(label(d, Language::English).empty());
    }
    for (const ShortcutInfo& k : kShortcuts)
        CHECK_FALSE(label(k.description, Language::Japanese).empty());
}

TEST_CASE("Japanese with English states a shared symbol once", "[app][labels]") {
    CHECK(label(Text::DiffuseK, Language::JapaneseEnglish) ==
          "K_d 拡散反射係数 (diffuse coefficient)");
    CHECK(label(Text::Theta, Language::JapaneseEnglish) ==
          "θ: 法線 N と光源方向 L (normal N to light L)");
    CHECK(label(Text::K0, Language::JapaneseEnglish) == "K_0 (β = 0 での K_t) (K_t at β = 0)");
    CHECK(label(Text::Angles, Language::Japanese) == "角度");
    CHECK(label(Text::Angles, Language::English) == "Angles");
    // Widget ids do not change with the language.
    CHECK_THAT(widget_label(Text::Theta, Language::Japanese), Contains("##Theta"));
    CHECK_THAT(widget_label(Text::Theta, Language::English), Contains("##Theta"));
}
