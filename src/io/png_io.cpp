#include "png_io.h"

#include <verletbox/png.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <zlib.h>

#include "atomic_file.h"

// stb_image_write's deflate is slow (a 0.9 MP frame: 83 ms at its defaults). Its hook for
// another compressor takes zlib here: level 1 with the run-length strategy, which on frames of
// flat colour and anti-aliased edges compresses about as well as level 8 and far faster
// (measured in docs/performance.md "Rendering and PNG encoding").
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

namespace {

std::uint32_t be32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

/// What decode_png needs to know of a PNG's chunks before stb sees it.
struct PngLayout {
    int colour_type = -1;
    std::size_t palette_pos = 0, palette_len = 0; // the PLTE chunk (offset 0: none)
    bool empty_data_chunk = false;                // a zero-length IDAT (legal, and UB in stb)
};

PngLayout layout_of(const std::uint8_t* data, std::size_t size) {
    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    PngLayout l;
    if (size < 8 || std::memcmp(data, kSignature, 8) != 0) return l;
    for (std::size_t pos = 8; pos + 8 <= size;) {
        const std::size_t len = be32(data + pos);
        const std::uint8_t* type = data + pos + 4;
        // Checked first: stb reads an empty chunk whose CRC is cut off too.
        if (std::memcmp(type, "IDAT", 4) == 0 && len == 0) l.empty_data_chunk = true;
        if (pos + 12 > size || len > size - pos - 12) break; // truncated: stb says so
        if (std::memcmp(type, "IHDR", 4) == 0 && len >= 10) l.colour_type = data[pos + 8 + 9];
        if (std::memcmp(type, "PLTE", 4) == 0 && l.palette_pos == 0) l.palette_pos = pos, l.palette_len = len;
        pos += 12 + len;
    }
    return l;
}

/// The PNG without its zero-length IDAT chunks: stb 2.27 copies them with memcpy(NULL, …, 0),
/// undefined behaviour that UBSan reports (found by fuzz_png).
std::vector<std::uint8_t> without_empty_data_chunks(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> out(data, data + 8);
    std::size_t pos = 8;
    for (; pos + 8 <= size;) {
        const std::size_t len = be32(data + pos);
        const bool empty_data = len == 0 && std::memcmp(data + pos + 4, "IDAT", 4) == 0;
        if (pos + 12 > size || len > size - pos - 12) { // truncated (an empty chunk loses its CRC's rest)
            if (empty_data) pos = size;
            break;
        }
        if (!empty_data) out.insert(out.end(), data + pos, data + pos + 12 + len);
        pos += 12 + len;
    }
    out.insert(out.end(), data + pos, data + size); // a truncated tail, as it was
    return out;
}

/// The PNG with its palette padded to 256 entries of one grey `fill`, CRC included.
std::vector<std::uint8_t> padded_palette(const std::uint8_t* data, std::size_t size, std::size_t pos, std::size_t len,
                                         std::uint8_t fill) {
    std::vector<std::uint8_t> out(data, data + pos);
    put_be32(out, 768);
    const std::size_t chunk = out.size();
    out.insert(out.end(), data + pos + 4, data + pos + 8 + len); // "PLTE" and the entries
    out.resize(chunk + 4 + 768, fill);
    put_be32(out, static_cast<std::uint32_t>(crc32(0, out.data() + chunk, 4 + 768)));
    out.insert(out.end(), data + pos + 12 + len, data + size);
    return out;
}

bool stb_decode(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& rgba, int& width, int& height,
                std::string& error) {
    int channels = 0;
    unsigned char* pixels = stbi_load_from_memory(data, static_cast<int>(size), &width, &height, &channels, 4);
    if (!pixels) {
        error = stbi_failure_reason() ? stbi_failure_reason() : "unreadable";
        return false;
    }
    rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
    stbi_image_free(pixels);
    return true;
}

} // namespace

bool decode_png(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& rgba, int& width, int& height,
                std::string& error, const PngLimits& limits) {
    if (size > limits.max_bytes || size > static_cast<std::size_t>(INT32_MAX)) {
        error = "the file is larger than " + std::to_string(limits.max_bytes) + " bytes";
        return false;
    }
    int channels = 0;
    if (!stbi_info_from_memory(data, static_cast<int>(size), &width, &height, &channels)) {
        error = stbi_failure_reason() ? stbi_failure_reason() : "not a PNG";
        return false;
    }
    const std::int64_t pixels = std::int64_t{width} * height;
    if (pixels > limits.max_pixels) {
        error = std::to_string(width) + " x " + std::to_string(height) + " = " + std::to_string(pixels) +
                " pixels, more than the limit of " + std::to_string(limits.max_pixels) + " (--max-pixels raises it)";
        return false;
    }
    // A zero-length IDAT chunk is dropped before stb sees it (see without_empty_data_chunks).
    PngLayout layout = layout_of(data, size);
    std::vector<std::uint8_t> cleaned;
    if (layout.empty_data_chunk) {
        cleaned = without_empty_data_chunks(data, size);
        data = cleaned.data();
        size = cleaned.size();
        layout = layout_of(data, size);
    }
    // A palette shorter than 256 entries: an index past it is read by stb from uninitialised
    // memory. Decoded twice with the missing entries black, then white: any pixel that differs
    // used an index past the palette.
    const std::size_t pos = layout.palette_pos, len = layout.palette_len;
    if (layout.colour_type == 3 && pos != 0 && len % 3 == 0 && len < 768) {
        const std::vector<std::uint8_t> black = padded_palette(data, size, pos, len, 0x00);
        const std::vector<std::uint8_t> white = padded_palette(data, size, pos, len, 0xff);
        std::vector<std::uint8_t> other;
        if (!stb_decode(black.data(), black.size(), rgba, width, height, error) ||
            !stb_decode(white.data(), white.size(), other, width, height, error))
            return false;
        if (other != rgba) {
            error = "a pixel's palette index is past the palette's " + std::to_string(len / 3) + " entries";
            return false;
        }
        return true;
    }
    return stb_decode(data, size, rgba, width, height, error);
}

bool read_png(const std::string& path, std::vector<std::uint8_t>& rgba, int& width, int& height, std::string& error,
              const PngLimits& limits) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        error = std::strerror(errno);
        return false;
    }
    std::vector<std::uint8_t> bytes;
    struct stat st {};
    bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    if (!ok) error = "not a regular file";
    if (ok && static_cast<std::size_t>(st.st_size) > limits.max_bytes) {
        error = "the file is larger than " + std::to_string(limits.max_bytes) + " bytes";
        ok = false;
    }
    if (ok) {
        bytes.resize(static_cast<std::size_t>(st.st_size));
        std::size_t got = 0;
        while (ok && got < bytes.size()) {
            const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                error = n == 0 ? "the file shrank while read" : std::strerror(errno);
                ok = false;
            } else {
                got += static_cast<std::size_t>(n);
            }
        }
    }
    ::close(fd);
    return ok && decode_png(bytes.data(), bytes.size(), rgba, width, height, error, limits);
}

void write_png(const Rgba8Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != 4u * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
        throw std::runtime_error(path + ": the image's size does not match its pixels");
    write_file_atomic(path, encode_png(image.rgba.data(), image.width, image.height));
}

Rgba8Image read_png(const std::string& path) {
    Rgba8Image image;
    std::string error;
    if (!read_png(path, image.rgba, image.width, image.height, error)) throw std::runtime_error(path + ": " + error);
    return image;
}

} // namespace vbx
