// Rendering: circles where the world says, y up, partly drawn at the edge, static circles told
// apart; PNGs lossless and byte-identical run to run; the encoder against stb's own.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "frame_draw.h"
#include "png_io.h"
#include "render_gl.h"

namespace vbx {
namespace {

// A 4 × 2 m window on 200 × 100 pixels: 50 pixels per metre, no letterbox.
constexpr const char* kScene = R"(
[world]
width = 4.0
height = 2.0
[time]
h = 0.01
duration = 0.01
[[particles]]          # id 0: upper left
pos = [1.0, 1.5]
radius = 0.25
[[particles]]          # id 1: centred on the bottom-right corner: a quarter shows
pos = [4.0, 0.0]
radius = 0.5
[[particles]]          # id 2: static
pos = [3.0, 1.0]
radius = 0.3
static = true
[render]
width = 200
height = 100
background = "#102030"
)";

struct Image {
    std::vector<std::uint8_t> rgba;
    int width = 0, height = 0;
    // (px, py) with py counted from the top, as in the PNG.
    std::array<int, 4> at(int px, int py) const {
        const std::size_t i = 4 * (static_cast<std::size_t>(py) * width + px);
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
};

Image render(const Scene& s) {
    World w(s);
    Renderer r(s.render->width, s.render->height, s.width, s.height, s.render->background);
    r.draw(frame_for_world(s, w, 1.0 / r.scale()));
    Image img{{}, s.render->width, s.render->height};
    r.read_rgba(img.rgba);
    return img;
}

std::array<int, 4> colour_of(const DrawCircle& c) { return {c.rgba[0], c.rgba[1], c.rgba[2], 255}; }

TEST(Render, CirclesWhereTheWorldSaysYUp) {
    const Scene s = load_scene_string(kScene, "render.toml");
    const Image img = render(s);
    World w(s);
    const FrameDraw f = frame_for_world(s, w, 0.02);
    const std::array<int, 4> background{0x10, 0x20, 0x30, 255};
    // World (1, 1.5) → pixel (50, 100 - 75 = 25): the top-left part of the image, so y is up.
    EXPECT_EQ(img.at(50, 25), colour_of(f.circles[0]));
    EXPECT_EQ(img.at(50, 75), background); // the mirror place below is empty
    // The circle's radius is 12.5 px: 10 px out it is filled, 15 px out it is background.
    EXPECT_EQ(img.at(60, 25), colour_of(f.circles[0]));
    EXPECT_EQ(img.at(66, 25), background);
    // Its edge is anti-aliased: a pixel on the rim is between the two colours.
    const auto rim = img.at(62, 25);
    EXPECT_NE(rim, colour_of(f.circles[0]));
    EXPECT_NE(rim, background);
    // The corner circle is drawn partly: its quarter inside the image is filled.
    EXPECT_EQ(img.at(199, 99), colour_of(f.circles[1]));
    EXPECT_EQ(img.at(185, 90), colour_of(f.circles[1]));
    EXPECT_EQ(img.at(170, 99), background); // 30 px left of the corner: outside r = 25 px
    // The static circle: a dark fill (0.45 of its colour) and a light rim.
    const auto centre = img.at(150, 50);
    EXPECT_NEAR(centre[0], 0.45 * f.circles[2].rgba[0], 1.0); // one level of rounding
    const auto ring = img.at(150 + 13, 50);                   // pixel centre 13.5 px out; 15 px radius, rim at 13.75 px
    EXPECT_GT(ring[0], 180);
    // Elsewhere, background.
    EXPECT_EQ(img.at(100, 90), background);
}

// The window keeps its aspect ratio: a square world in a wide image is centred, letterboxed.
TEST(Render, AspectRatioKept) {
    Scene s = load_scene_string(kScene, "render.toml");
    s.width = 2.0; // 2 × 2 m in 200 × 100 px: 50 px/m, 50 px of margin on each side
    Renderer r(200, 100, s.width, s.height, 0);
    EXPECT_DOUBLE_EQ(r.scale(), 50.0);
    EXPECT_DOUBLE_EQ(r.offset_x(), 50.0);
    EXPECT_DOUBLE_EQ(r.offset_y(), 0.0);
}

// The PNG round-trips exactly and the same scene gives the same bytes twice.
TEST(Png, LosslessAndDeterministic) {
    const Scene s = load_scene_string(kScene, "render.toml");
    const Image a = render(s), b = render(s);
    EXPECT_EQ(a.rgba, b.rgba);
    const auto fast = encode_png(a.rgba.data(), a.width, a.height, PngEncoder::fast);
    EXPECT_EQ(fast, encode_png(b.rgba.data(), b.width, b.height, PngEncoder::fast));
    const std::string path = ::testing::TempDir() + "/verletbox_png_roundtrip.png";
    write_file_atomic(path, fast);
    Image back;
    std::string error;
    ASSERT_TRUE(read_png(path, back.rgba, back.width, back.height, error)) << error;
    EXPECT_EQ(back.width, 200);
    EXPECT_EQ(back.rgba, a.rgba);
    // stb's default encoder decodes to the same pixels too.
    const auto slow = encode_png(a.rgba.data(), a.width, a.height, PngEncoder::stb_default);
    write_file_atomic(path, slow);
    ASSERT_TRUE(read_png(path, back.rgba, back.width, back.height, error)) << error;
    EXPECT_EQ(back.rgba, a.rgba);
}

// The pendulum is a rod from the pivot to the bob: at θ = 90° the bob is level with the pivot.
TEST(Render, PendulumRodAndBob) {
    Scene s = load_scene_string(R"(
[world]
width = 4.0
height = 2.0
[time]
h = 0.01
duration = 1.0
[pendulum]
length = 1.0
theta0_deg = 90.0
pivot = [2.0, 1.0]
bob_radius = 0.2
[render]
width = 200
height = 100
)",
                                "p.toml");
    const FrameDraw f = frame_for_pendulum(s, s.pendulum->theta0, 0.02);
    ASSERT_EQ(f.lines.size(), 1u);
    EXPECT_NEAR(f.lines[0].x1, 3.0, 1e-6);
    EXPECT_NEAR(f.lines[0].y1, 1.0, 1e-6);
    Renderer r(200, 100, s.width, s.height, 0);
    r.draw(f);
    Image img{{}, 200, 100};
    r.read_rgba(img.rgba);
    EXPECT_EQ(img.at(150, 50), colour_of(f.circles[1])); // the bob at world (3, 1)
    EXPECT_GT(img.at(125, 50)[0], 100);                  // the rod between pivot and bob
}

} // namespace
} // namespace vbx
