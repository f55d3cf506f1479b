#pragma once
// Image comparison with pixelmatch 7's semantics (the tool image-diff tests are written
// against): a threshold on the YIQ colour delta, anti-aliased pixels detected from their 8
// neighbours and by default not counted, and a diff image with differences in red and
// anti-aliasing in yellow over a faded grey copy of the first image. Plus what its users ask
// for: ratio, max channel delta, PSNR, and an ignore mask.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <verletbox/image.h>

namespace vbx {

struct DiffOptions {
    double threshold = 0.1;           // 0 (exact) … 1, on the YIQ delta as pixelmatch scales it
    bool include_aa = false;          // count anti-aliased pixels as differences
    double alpha = 0.1;               // opacity of the grey copy of A in the diff image
    const Rgba8Image* mask = nullptr; // pixels where the mask is not black are ignored
};

struct DiffResult {
    std::int64_t mismatched = 0;  // pixels above the threshold, not anti-aliasing (pixelmatch's count)
    std::int64_t antialiased = 0; // above the threshold but taken for anti-aliasing
    std::int64_t ignored = 0;     // under the mask
    double ratio = 0.0;           // mismatched / compared pixels
    int max_channel_delta = 0;    // largest |A - B| over all channels of compared pixels
    double psnr = 0.0;            // dB over RGBA of compared pixels; +inf only when every byte is equal
};

/// Compare A and B (same size). Writes the diff image to `diff` when given.
DiffResult diff_images(const Rgba8Image& a, const Rgba8Image& b, const DiffOptions& options,
                       Rgba8Image* diff = nullptr);

} // namespace vbx
