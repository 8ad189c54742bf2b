// The page's address (docs/web.md): what a link to the browser build says to open, as a URL's
// query — "?lesson=10&step=5", "?scene=single_triangle&seek=pixel%2020,14", "?tab=explorer",
// with "&lang=ja" — read into a WebAddress and written back from what is shown. Plain text
// work, without a window, so that tests run it on the desktop.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/language.h"

namespace shadelab::app {

struct AppState;

struct WebAddress {
    std::string lesson;                // a lesson's number ("10") or its file's stem; empty: none
    std::size_t step = 0;              // 1-based step of the lesson; 0: where the progress left it
    std::string scene;                 // a shipped scene's stem ("single_triangle"); empty: none
    std::string seek;                  // the player's step: a number or a name ("pixel 20,14")
    std::optional<Language> language;  // "lang": en, ja, ja+en
    bool explorer = false;             // "tab=explorer"
    int bench = 0;                     // "bench=N": scrub N frames and print the times
    bool operator==(const WebAddress&) const = default;
};

// "%20" and "+" as a space, "%2C" as a comma; a malformed escape is kept as it is.
std::string percent_decode(std::string_view text);
// Every byte but letters, digits and "-_.~," as %XX (a space as %20).
std::string percent_encode(std::string_view text);

// Reads a query ("?lesson=10&step=5", the "?" optional). Unknown keys are ignored, as a page
// ignores them; a value that is not one of its kind ("step=x", "lang=fr") is reported in
// `problems` (may be null) as "step: x is not a step number" and left out.
WebAddress parse_address(std::string_view query, std::vector<std::string>* problems = nullptr);
// The query of an address, keys in a fixed order ("?lesson=10&step=5&lang=ja"); "" for none.
std::string to_query(const WebAddress& a);

// The lesson file a key names among `files` (file names, sorted): the one whose stem equals
// the key, else the one whose stem starts with the key and "_" ("10" → "10_gouraud.json",
// "7" and "07" both → "07_transparency.json"); nullopt when none does.
std::optional<std::string> lesson_file_for(const std::vector<std::string>& files,
                                           const std::string& key);
// The key of a lesson file for a link: its stem's leading number ("10_gouraud" → "10"), else
// the stem.
std::string lesson_key(const std::string& file);

// What the page shows, as an address: the lesson and its step (with the language), else the
// player's scene and its step by name (pixel, scanline, triangle, vertex; else the step's
// number), else the explorer.
WebAddress address_of(const AppState& s);

}  // namespace shadelab::app
