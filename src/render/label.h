#pragma once
// Text burnt into an RGBA8 image (stb_easy_font's glyph quads, filled on the CPU): the labels of
// compare's panels. No GL: it draws onto any image.
#include <cstdint>
#include <string>
#include <vector>

namespace vbx {

/// Draw `text` with its top left at (x, y) pixels (y down), each font pixel `scale` pixels wide,
/// in `rgb`, into `rgba` (width × height, 4 bytes a pixel). Clipped to the image. Returns the
/// text's width in pixels.
int draw_label(std::vector<std::uint8_t>& rgba, int width, int height, int x, int y, const std::string& text,
               std::uint32_t rgb, int scale = 2);

} // namespace vbx
