#include "png_io.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <zlib.h>

#include "atomic_file.h"

// stb_image_write's deflate is slow (a 0.9 MP frame: 83 ms at its defaults). Its hook for
// another compressor takes zlib here: level 1 with the run-length strategy, which on frames of
// flat colour and anti-aliased edges compresses about as well as level 8 and far faster
// (measured in README "PNG encoding").
static unsigned char* vbx_zlib_compress(unsigned char* data, int length, int* out_length, int /*quality*/) {
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) return nullptr;
    const uLong bound = deflateBound(&z, static_cast<uLong>(length));
    auto* out = static_cast<unsigned char*>(std::malloc(bound));
    if (!out) {
        deflateEnd(&z);
        return nullptr;
    }
    z.next_in = data;
    z.avail_in = static_cast<uInt>(length);
    z.next_out = out;
    z.avail_out = static_cast<uInt>(bound);
    const int rc = deflate(&z, Z_FINISH);
    *out_length = static_cast<int>(z.total_out);
    deflateEnd(&z);
    if (rc != Z_STREAM_END) {
        std::free(out);
        return nullptr;
    }
    return out;
}

#define STBIW_ZLIB_COMPRESS vbx_zlib_compress
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>

namespace vbx {

// Defined in png_stb_default.cpp: stb_image_write compiled without the hook.
std::vector<std::uint8_t> encode_png_stb_default(const std::uint8_t* rgba, int width, int height);

namespace {
void append(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}
} // namespace

std::vector<std::uint8_t> encode_png(const std::uint8_t* rgba, int width, int height, PngEncoder encoder) {
    if (encoder == PngEncoder::stb_default) return encode_png_stb_default(rgba, width, height);
    // Filter 1 ("sub", the difference to the left neighbour): flat runs become zeros, which
    // the run-length deflate folds; choosing a filter per row (stb's default) costs 5 passes.
    stbi_write_force_png_filter = 1;
    std::vector<std::uint8_t> out;
    out.reserve(static_cast<std::size_t>(width) * height / 8);
    if (!stbi_write_png_to_func(append, &out, width, height, 4, rgba, 4 * width))
        throw std::runtime_error("PNG encoding failed");
    return out;
}

void write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    AtomicFile file(path);
    file.stream().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    file.commit();
}

bool read_png(const std::string& path, std::vector<std::uint8_t>& rgba, int& width, int& height, std::string& error) {
    int channels = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels) {
        error = stbi_failure_reason() ? stbi_failure_reason() : "unreadable";
        return false;
    }
    rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
    stbi_image_free(pixels);
    return true;
}

} // namespace vbx
