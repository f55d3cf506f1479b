// The image diff's own behaviour, on images made here: exact counts where the answer is known.
// (Its counts were checked against pixelmatch 7.1 itself on rendered frame pairs and on random
// translucent images while it was written: identical on every pair; the tests need no Node.)
#include <gtest/gtest.h>

#include <cmath>

#include <verletbox/image_diff.h>

#include "render_gl.h"

namespace vbx {
namespace {

Rgba8Image flat(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Rgba8Image img{w, h, {}};
    for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
    return img;
}

void set(Rgba8Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * img.width + x);
    img.rgba[i] = r, img.rgba[i + 1] = g, img.rgba[i + 2] = b;
}

TEST(ImageDiff, IdenticalImagesMatch) {
    const Rgba8Image a = flat(40, 30, 10, 20, 30);
    Rgba8Image diff;
    const DiffResult r = diff_images(a, a, {}, &diff);
    EXPECT_EQ(r.mismatched, 0);
    EXPECT_EQ(r.max_channel_delta, 0);
    EXPECT_TRUE(std::isinf(r.psnr));
    // The diff image is the faded grey copy: 255 + (Y - 255) · 0.1.
    const double y = 10 * 0.29889531 + 20 * 0.58662247 + 30 * 0.11448223;
    EXPECT_EQ(diff.rgba[0], std::lround(255.0 + (y - 255.0) * 0.1));
}

// One changed pixel in a flat field is one mismatch (it has 8 equal neighbours: not
// anti-aliasing), painted red; PSNR from its squared error.
TEST(ImageDiff, OneChangedPixel) {
    const Rgba8Image a = flat(50, 40, 100, 100, 100);
    Rgba8Image b = a;
    set(b, 20, 10, 200, 100, 100);
    Rgba8Image diff;
    const DiffResult r = diff_images(a, b, {}, &diff);
    EXPECT_EQ(r.mismatched, 1);
    EXPECT_EQ(r.max_channel_delta, 100);
    EXPECT_NEAR(r.ratio, 1.0 / 2000.0, 1e-15);
    // MSE over RGBA = 100² / (4 · 2000).
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / (10000.0 / 8000.0)), 1e-9);
    const std::size_t i = 4 * (10 * 50 + 20);
    EXPECT_EQ(diff.rgba[i], 255);
    EXPECT_EQ(diff.rgba[i + 1], 0);
    // Below the threshold (a delta of 10 in red: YIQ delta ~ 0.5053·9 + … ≪ 352) it is not counted.
    Rgba8Image c = a;
    set(c, 20, 10, 110, 100, 100);
    EXPECT_EQ(diff_images(a, c, {}).mismatched, 0);
    DiffOptions exact;
    exact.threshold = 0.0;
    EXPECT_EQ(diff_images(a, c, exact).mismatched, 1);
}

// A circle moved by a third of a pixel changes only its anti-aliased rim: not counted by
// default, counted with include_aa.
TEST(ImageDiff, ShiftedAntiAliasedEdgeCountedOnlyWithIncludeAa) {
    auto circle = [](double x) {
        Renderer r(64, 64, 64.0, 64.0, 0x101018);
        r.draw({{}, {{static_cast<float>(x), 32.0f, 12.0f, {250, 200, 60, 255}, 0.0f}}});
        Rgba8Image img{64, 64, {}};
        r.read_rgba(img.rgba);
        return img;
    };
    const Rgba8Image a = circle(32.0), b = circle(32.33);
    const DiffResult plain = diff_images(a, b, {});
    DiffOptions with_aa;
    with_aa.include_aa = true;
    const DiffResult counted = diff_images(a, b, with_aa);
    EXPECT_EQ(plain.mismatched, 0);
    EXPECT_GT(plain.antialiased, 0);
    EXPECT_GT(counted.mismatched, 0);
    EXPECT_EQ(counted.mismatched, plain.antialiased);
    // Moved by 3 pixels, the difference is real: counted either way.
    EXPECT_GT(diff_images(a, circle(35.0), {}).mismatched, 10);
}

// A mask (non-black where ignored) removes a changed region from the count.
TEST(ImageDiff, MaskExcludesRegion) {
    const Rgba8Image a = flat(30, 30, 0, 0, 0);
    Rgba8Image b = a, mask = flat(30, 30, 0, 0, 0);
    for (int y = 5; y < 10; ++y)
        for (int x = 5; x < 10; ++x) {
            set(b, x, y, 255, 255, 255);
            set(mask, x, y, 255, 255, 255);
        }
    EXPECT_EQ(diff_images(a, b, {}).mismatched, 25);
    DiffOptions masked;
    masked.mask = &mask;
    const DiffResult r = diff_images(a, b, masked);
    EXPECT_EQ(r.mismatched, 0);
    EXPECT_EQ(r.ignored, 25);
    EXPECT_EQ(r.max_channel_delta, 0);
}

// A picture that differs only in alpha is not "identical": its PSNR is finite (over RGBA) and
// its max channel delta is the alpha step. Truth: MSE = 124² · 10 / (4 · 2000) by hand.
TEST(ImageDiff, AlphaOnlyDifferenceHasFinitePsnr) {
    const Rgba8Image a = flat(50, 40, 100, 100, 100);
    Rgba8Image b = a;
    for (int x = 0; x < 10; ++x) b.rgba[4 * (10 * 50 + x) + 3] = 131;
    const DiffResult r = diff_images(a, b, {});
    EXPECT_EQ(r.max_channel_delta, 124);
    ASSERT_TRUE(std::isfinite(r.psnr));
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / (124.0 * 124.0 * 10.0 / 8000.0)), 1e-9);
}

} // namespace
} // namespace vbx
