// Wrapped lines kept per text, width and measure, for the frames that show them (wrap_cache.h).
#include "shadelab/app/wrap_cache.h"

#include <functional>

namespace shadelab::app {

std::size_t WrapCache::KeyHash::operator()(const Key& k) const {
    std::size_t h = std::hash<std::string>{}(k.text);
    auto mix = [&](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    mix(std::hash<float>{}(k.width));
    mix(std::hash<const void*>{}(k.measure.context));
    mix(std::hash<const void*>{}(k.measure.font));
    mix(std::hash<float>{}(k.measure.size));
    mix(std::hash<int>{}(k.measure.kind));
    return h;
}

const std::vector<std::string>& WrapCache::lines(std::string_view text, float width,
                                                 const MeasureKey& key, const MeasureText& measure,
                                                 std::uint64_t frame) {
    if (frame < frame_) {
        entries_.clear();
    } else if (frame > frame_) {
        // Kept: what this frame's predecessor looked up (a text shown every frame stays).
        for (auto it = entries_.begin(); it != entries_.end();)
            it = it->second.used + 1 < frame ? entries_.erase(it) : std::next(it);
    }
    frame_ = frame;
    probe_.text.assign(text);
    probe_.width = width;
    probe_.measure = key;
    auto it = entries_.find(probe_);
    if (it == entries_.end()) {
        ++wraps_;
        it = entries_.emplace(probe_, Entry{wrap_text(text, width, measure), frame}).first;
    }
    it->second.used = frame;
    return it->second.lines;
}

}  // namespace shadelab::app
