#pragma once
// PNG files: encoding frames fast, writing them atomically, and reading them back.
#include <cstdint>
#include <string>
#include <vector>

namespace vbx {

enum class PngEncoder {
    fast,        // stb_image_write, filter "sub", its deflate replaced by zlib level 1 (Z_RLE)
    stb_default, // stb_image_write as shipped: adaptive filters, its own deflate at level 8
};

/// Encode RGBA8 pixels (top row first) as a PNG.
std::vector<std::uint8_t> encode_png(const std::uint8_t* rgba, int width, int height,
                                     PngEncoder encoder = PngEncoder::fast);

/// Write bytes to `path` under a temporary name in the same folder, then rename: the file
/// appears whole or not at all. Throws std::runtime_error on failure.
void write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

/// What a PNG input may be (docs/safety.md): the pixel count is read from the header and
/// refused before anything is decoded, so a small file cannot ask for gigabytes.
struct PngLimits {
    std::int64_t max_pixels = std::int64_t{64} << 20; // 64 MP: 256 MiB of RGBA8
    std::size_t max_bytes = std::size_t{256} << 20;   // the file itself
};

/// Decode a PNG to RGBA8. False (with `error` set) when the file cannot be read, is not a
/// regular file, is past `limits`, or is malformed (including a palette index past the
/// palette, which decoders otherwise read from uninitialised memory).
bool read_png(const std::string& path, std::vector<std::uint8_t>& rgba, int& width, int& height, std::string& error,
              const PngLimits& limits = {});
/// read_png on bytes in memory.
bool decode_png(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& rgba, int& width, int& height,
                std::string& error, const PngLimits& limits = {});

} // namespace vbx
