// stb_image_write exactly as shipped (adaptive filters, its own deflate at level 8): the
// baseline the fast encoder in png_io.cpp is measured against.
#include <cstdint>
#include <stdexcept>
#include <vector>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace vbx {

std::vector<std::uint8_t> encode_png_stb_default(const std::uint8_t* rgba, int width, int height) {
    std::vector<std::uint8_t> out;
    auto append = [](void* context, void* data, int size) {
        auto* o = static_cast<std::vector<std::uint8_t>*>(context);
        o->insert(o->end(), static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &out, width, height, 4, rgba, 4 * width))
        throw std::runtime_error("PNG encoding failed");
    return out;
}

} // namespace vbx
