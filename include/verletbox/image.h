#pragma once
// An RGBA8 image in memory: what frames are drawn to and what the image diff compares.
#include <cstdint>
#include <vector>

namespace vbx {

struct Rgba8Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // 4 bytes a pixel, top row first
};

} // namespace vbx
