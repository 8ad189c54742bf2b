// The lines wrap_text gives, kept from one frame to the next: a frame that changes neither a
// text nor its width (nor the font it is measured in) wraps nothing. Without a window: the
// caller names the frame and the measure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "shadelab/app/text_wrap.h"

namespace shadelab::app {

// What a measure depends on besides the text: the font, its size, and which of the caller's
// ways of measuring it is (rounded up to whole pixels or not), and the window system's context
// (a font of another context may come back at the same address).
struct MeasureKey {
    const void* context = nullptr;
    const void* font = nullptr;
    float size = 0.0f;
    int kind = 0;
    bool operator==(const MeasureKey&) const = default;
};

class WrapCache {
public:
    // wrap_text(text, width, measure), wrapped anew only for a text, width and measure not
    // looked up in this frame or the one before. When `frame` is a new frame, what was not
    // looked up in the frame before is dropped first (so the cache holds what two frames show);
    // a frame number lower than the last (a new context counting from 0) empties the cache.
    // The lines stay valid until the next frame's first lookup.
    const std::vector<std::string>& lines(std::string_view text, float width, const MeasureKey& key,
                                          const MeasureText& measure, std::uint64_t frame);
    std::uint64_t wraps() const { return wraps_; }  // how many times wrap_text ran
    std::size_t size() const { return entries_.size(); }

private:
    struct Key {
        std::string text;
        float width = 0.0f;
        MeasureKey measure;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    struct Entry {
        std::vector<std::string> lines;
        std::uint64_t used = 0;  // the last frame that looked it up
    };
    std::unordered_map<Key, Entry, KeyHash> entries_;
    std::uint64_t frame_ = 0;
    std::uint64_t wraps_ = 0;
    Key probe_;  // the lookup's key, its text's buffer reused from one lookup to the next
};

}  // namespace shadelab::app
