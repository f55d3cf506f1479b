#include "label.h"

#include <algorithm>
#include <cmath>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace vbx {

int draw_label(std::vector<std::uint8_t>& rgba, int width, int height, int x, int y, const std::string& text,
               std::uint32_t rgb, int scale) {
    // stb_easy_font: 4 vertices a quad, each x, y, z (float) and 4 colour bytes; axis-aligned
    // rectangles in font pixels, y down.
    struct Vertex {
        float x, y, z;
        unsigned char c[4];
    };
    std::vector<Vertex> quads(4 * 1000);
    std::string copy = text;
    const int n = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, quads.data(),
                                      static_cast<int>(quads.size() * sizeof(Vertex)));
    const std::uint8_t r = (rgb >> 16) & 0xff, g = (rgb >> 8) & 0xff, b = rgb & 0xff;
    for (int q = 0; q < n; ++q) {
        const Vertex* v = &quads[static_cast<std::size_t>(4 * q)];
        const int x0 = x + static_cast<int>(std::lround(v[0].x * static_cast<float>(scale)));
        const int y0 = y + static_cast<int>(std::lround(v[0].y * static_cast<float>(scale)));
        const int x1 = x + static_cast<int>(std::lround(v[2].x * static_cast<float>(scale)));
        const int y1 = y + static_cast<int>(std::lround(v[2].y * static_cast<float>(scale)));
        for (int py = std::max(0, y0); py < std::min(height, y1); ++py)
            for (int px = std::max(0, x0); px < std::min(width, x1); ++px) {
                std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(py) * width + px)];
                p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
            }
    }
    return stb_easy_font_width(copy.data()) * scale;
}

} // namespace vbx
