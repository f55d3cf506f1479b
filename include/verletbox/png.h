#pragma once
// PNG files of RGBA8 images, through verletbox's own encoder (docs/physics.md "Rendering"): written whole or
// not at all, read with the size limits of docs/safety.md.
#include <string>

#include <verletbox/image.h>

namespace vbx {

/// Write `image` to `path` (a temporary name in the same folder, then a rename). Throws
/// std::runtime_error when it cannot.
void write_png(const Rgba8Image& image, const std::string& path);

/// Read a PNG as RGBA8 (at most 64 MP and 256 MiB). Throws std::runtime_error naming the file
/// and what is wrong.
Rgba8Image read_png(const std::string& path);

} // namespace vbx
