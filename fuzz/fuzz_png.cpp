// libFuzzer harness for PNG input: decode under a small pixel limit, then what `diff` and the
// frame writer do with the pixels: diff against itself (must be identical) and against a copy
// with one pixel changed (must count it), encode, and decode the encoding again (must give the
// same pixels back). A decode error is the expected answer to a bad file.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <verletbox/image_diff.h>

#include "png_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vbx::PngLimits limits;
    limits.max_pixels = 1 << 20; // 1 MP keeps each run fast; the limit check itself is the same
    vbx::Rgba8Image a;
    std::string error;
    if (!vbx::decode_png(data, size, a.rgba, a.width, a.height, error, limits)) return 0;
    if (vbx::diff_images(a, a, {}).mismatched != 0) std::abort();
    vbx::Rgba8Image b = a, out;
    const int red = a.rgba[0];
    b.rgba[0] = static_cast<std::uint8_t>(red < 128 ? 255 : 0); // the first pixel's red, as far as it goes
    const vbx::DiffResult r = vbx::diff_images(a, b, {}, &out);
    if (r.max_channel_delta != std::max(red, 255 - red)) std::abort();
    const std::vector<std::uint8_t> png = vbx::encode_png(a.rgba.data(), a.width, a.height);
    vbx::Rgba8Image back;
    if (!vbx::decode_png(png.data(), png.size(), back.rgba, back.width, back.height, error, limits)) std::abort();
    if (back.rgba != a.rgba || back.width != a.width || back.height != a.height) std::abort();
    return 0;
}
