#include <verletbox/image_diff.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace vbx {

namespace {

// YIQ coefficients (Kotsarenko and Ramos, "Measuring perceived color difference using YIQ NTSC
// transmission color space in mobile applications", 2010), as pixelmatch uses them.
constexpr double kY[3] = {0.29889531, 0.58662247, 0.11448223};
constexpr double kI[3] = {0.59597799, -0.27417610, -0.32180189};
constexpr double kQ[3] = {0.21147017, -0.52261711, 0.31114694};
// The largest possible YIQ delta: threshold t accepts deltas up to 35215 t².
constexpr double kMaxYiq = 35215.0;

struct View {
    const std::uint8_t* px;
    const std::uint32_t* word; // the same bytes as one 32-bit value a pixel, for equality
    int width, height;
};

std::vector<std::uint32_t> words(const Rgba8Image& img) {
    std::vector<std::uint32_t> w(static_cast<std::size_t>(img.width) * img.height);
    std::memcpy(w.data(), img.rgba.data(), w.size() * 4);
    return w;
}

/// Squared YIQ distance between pixel k of p and pixel m of q (byte offsets), signed as
/// pixelmatch signs it: negative when the first pixel is the brighter one. With y_only, the
/// signed brightness difference alone. Translucent pixels are blended over
/// pixelmatch 7's fixed pattern of two backgrounds (48 or 207 per channel, by position).
double colour_delta(const std::uint8_t* p, const std::uint8_t* q, std::size_t k, std::size_t m, bool y_only) {
    const double a1 = p[k + 3], a2 = q[m + 3];
    double d[3] = {static_cast<double>(p[k]) - q[m], static_cast<double>(p[k + 1]) - q[m + 1],
                   static_cast<double>(p[k + 2]) - q[m + 2]};
    const double da = a1 - a2;
    if (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0 && da == 0.0) return 0.0;
    if (a1 < 255.0 || a2 < 255.0) {
        const auto kk = static_cast<double>(k);
        const double bg[3] = {48.0 + 159.0 * static_cast<double>(k % 2),
                              48.0 + 159.0 * static_cast<double>(static_cast<std::int64_t>(kk / 1.618033988749895) % 2),
                              48.0 +
                                  159.0 * static_cast<double>(static_cast<std::int64_t>(kk / 2.618033988749895) % 2)};
        for (int c = 0; c < 3; ++c) d[c] = (p[k + c] * a1 - q[m + c] * a2 - bg[c] * da) / 255.0;
    }
    const double y = d[0] * kY[0] + d[1] * kY[1] + d[2] * kY[2];
    if (y_only) return y;
    const double i = d[0] * kI[0] + d[1] * kI[1] + d[2] * kI[2];
    const double qq = d[0] * kQ[0] + d[1] * kQ[1] + d[2] * kQ[2];
    const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * qq * qq;
    return y > 0.0 ? -delta : delta;
}

/// Three or more of the 8 neighbours (pixels off the image count as one) have exactly this colour.
bool many_siblings(const std::uint32_t* w, int x1, int y1, int width, int height) {
    const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    const int x2 = std::min(x1 + 1, width - 1), y2 = std::min(y1 + 1, height - 1);
    const std::uint32_t v = w[static_cast<std::size_t>(y1) * width + x1];
    int same = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    for (int x = x0; x <= x2; ++x)
        for (int y = y0; y <= y2; ++y) {
            if (x == x1 && y == y1) continue;
            same += v == w[static_cast<std::size_t>(y) * width + x];
            if (same > 2) return true;
        }
    return false;
}

/// Whether pixel (x1, y1) of `img` looks like anti-aliasing (Vysniauskas, "Anti-aliased Pixel
/// and Intensity Slope Detector", 2009): among its neighbours it has both a darker and a
/// brighter one, at most two equal ones, and its darkest or brightest neighbour sits in a flat
/// area (3+ equal siblings) in both images.
bool antialiased(const View& img, const View& other, int x1, int y1) {
    const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    const int x2 = std::min(x1 + 1, img.width - 1), y2 = std::min(y1 + 1, img.height - 1);
    const std::size_t centre = 4 * (static_cast<std::size_t>(y1) * img.width + x1);
    int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    double lo = 0.0, hi = 0.0;
    int lo_x = 0, lo_y = 0, hi_x = 0, hi_y = 0;
    for (int x = x0; x <= x2; ++x)
        for (int y = y0; y <= y2; ++y) {
            if (x == x1 && y == y1) continue;
            const double d =
                colour_delta(img.px, img.px, centre, 4 * (static_cast<std::size_t>(y) * img.width + x), true);
            if (d == 0.0) {
                if (++zeroes > 2) return false;
            } else if (d < lo) {
                lo = d, lo_x = x, lo_y = y;
            } else if (d > hi) {
                hi = d, hi_x = x, hi_y = y;
            }
        }
    if (lo == 0.0 || hi == 0.0) return false;
    return (many_siblings(img.word, lo_x, lo_y, img.width, img.height) &&
            many_siblings(other.word, lo_x, lo_y, img.width, img.height)) ||
           (many_siblings(img.word, hi_x, hi_y, img.width, img.height) &&
            many_siblings(other.word, hi_x, hi_y, img.width, img.height));
}

void paint(Rgba8Image& out, std::size_t pos, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    out.rgba[pos] = r;
    out.rgba[pos + 1] = g;
    out.rgba[pos + 2] = b;
    out.rgba[pos + 3] = 255;
}

// A's brightness, faded towards white by `alpha`.
void paint_grey(const std::uint8_t* a, std::size_t pos, double alpha, Rgba8Image& out) {
    const double y = a[pos] * kY[0] + a[pos + 1] * kY[1] + a[pos + 2] * kY[2];
    const double v = 255.0 + (y - 255.0) * alpha * a[pos + 3] / 255.0;
    const auto g = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    paint(out, pos, g, g, g);
}

} // namespace

DiffResult diff_images(const Rgba8Image& a, const Rgba8Image& b, const DiffOptions& o, Rgba8Image* diff) {
    const int w = a.width, h = a.height;
    const std::vector<std::uint32_t> wa = words(a), wb = words(b);
    const View va{a.rgba.data(), wa.data(), w, h}, vb{b.rgba.data(), wb.data(), w, h};
    if (diff) {
        diff->width = w;
        diff->height = h;
        diff->rgba.assign(a.rgba.size(), 0);
    }
    const double max_delta = kMaxYiq * o.threshold * o.threshold;
    DiffResult r;
    double squared_error = 0.0;
    std::int64_t compared = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x, pos = 4 * i;
            if (o.mask && (o.mask->rgba[pos] | o.mask->rgba[pos + 1] | o.mask->rgba[pos + 2]) != 0) {
                ++r.ignored;
                if (diff) paint(*diff, pos, 0, 0, 255); // ignored: blue
                continue;
            }
            ++compared;
            if (wa[i] == wb[i]) { // equal pixels (the most): nothing to measure
                if (diff) paint_grey(a.rgba.data(), pos, o.alpha, *diff);
                continue;
            }
            for (int c = 0; c < 4; ++c) { // alpha too: pixels that differ only in it are not "identical"
                const int d = std::abs(static_cast<int>(a.rgba[pos + c]) - static_cast<int>(b.rgba[pos + c]));
                r.max_channel_delta = std::max(r.max_channel_delta, d);
                squared_error += static_cast<double>(d) * d;
            }
            const double delta = colour_delta(a.rgba.data(), b.rgba.data(), pos, pos, false);
            if (std::abs(delta) > max_delta) {
                const bool aa = antialiased(va, vb, x, y) || antialiased(vb, va, x, y);
                if (!o.include_aa && aa) {
                    ++r.antialiased;
                    if (diff) paint(*diff, pos, 255, 255, 0);
                } else {
                    ++r.mismatched;
                    if (diff) paint(*diff, pos, 255, 0, 0);
                }
            } else if (diff) {
                paint_grey(a.rgba.data(), pos, o.alpha, *diff);
            }
        }
    r.ratio = compared ? static_cast<double>(r.mismatched) / static_cast<double>(compared) : 0.0;
    const double mse = compared ? squared_error / (4.0 * static_cast<double>(compared)) : 0.0;
    r.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return r;
}

} // namespace vbx
