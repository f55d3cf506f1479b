// Golden images: each frame of the manifest tests/golden/golden.toml is rendered and compared
// with its reference by the image diff, through the library (`verletbox golden check` runs the
// same manifest through the command, a CTest test). References change only through
// `verletbox golden update` (tools/update-goldens).
//
// Tolerance (the manifest's, for every image): the diff's default YIQ threshold (0.1, a delta of ~19 on the 0–255
// scale) and anti-aliased pixels not counted, with no mismatched pixel allowed. llvmpipe output can differ by 1–3
// levels between CPU vendors, far below that threshold; a circle moved by a pixel is far above it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <verletbox/golden.h>
#include <verletbox/image_diff.h>
#include <verletbox/render.h>
#include <verletbox/scene_load.h>

#include "png_io.h"
#include "simulation.h"

namespace vbx {
namespace {

namespace fs = std::filesystem;

using Golden = GoldenImage;
} // namespace
// For test names and messages (found by argument-dependent lookup in GoldenImage's namespace).
inline void PrintTo(const GoldenImage& g, std::ostream* os) { *os << g.name; }
namespace {

const GoldenManifest& manifest() {
    static const GoldenManifest m =
        load_golden_manifest(std::string(VERLETBOX_SOURCE_DIR) + "/tests/golden/golden.toml");
    return m;
}

std::vector<Golden> goldens() { return manifest().images; }

class GoldenFrame : public ::testing::TestWithParam<Golden> {};

Scene golden_scene(const Golden& g) {
    Scene scene = load_scene_file(g.scene);
    RenderDef render = scene.render.value_or(RenderDef{});
    render.width = g.width;
    render.height = g.height;
    scene.render = render;
    return scene;
}

TEST_P(GoldenFrame, MatchesReference) {
    const Golden& g = GetParam();
    const Scene scene = golden_scene(g);
    Rgba8Image actual{g.width, g.height, render_at(scene, g.time, 2)};

    Rgba8Image reference;
    std::string error;
    const std::string ref_path = manifest().references + "/" + g.name + ".png";
    ASSERT_TRUE(read_png(ref_path, reference.rgba, reference.width, reference.height, error))
        << ref_path << ": " << error << " (verletbox golden update tests/golden/golden.toml writes it)";
    ASSERT_EQ(reference.width, g.width);
    ASSERT_EQ(reference.height, g.height);
    // Frames are opaque (docs/physics.md "Rendering"): every alpha byte 255, in the frame and its reference.
    for (const Rgba8Image* im : {&actual, &reference}) {
        std::size_t translucent = 0;
        for (std::size_t i = 3; i < im->rgba.size(); i += 4) translucent += im->rgba[i] != 255;
        EXPECT_EQ(translucent, 0u) << g.name << (im == &actual ? ": frame" : ": reference");
    }

    Rgba8Image diff;
    DiffOptions options;
    options.threshold = g.threshold;
    options.include_aa = g.include_aa;
    const DiffResult r = diff_images(reference, actual, options, &diff);
    if (r.mismatched > g.max_mismatched) {
        const fs::path out = fs::path(VERLETBOX_GOLDEN_OUT);
        fs::create_directories(out);
        const std::string actual_path = (out / (g.name + ".actual.png")).string();
        const std::string diff_path = (out / (g.name + ".diff.png")).string();
        write_file_atomic(actual_path, encode_png(actual.rgba.data(), g.width, g.height));
        write_file_atomic(diff_path, encode_png(diff.rgba.data(), g.width, g.height));
        ADD_FAILURE() << g.name << ": " << r.mismatched << " mismatched pixels (max channel delta "
                      << r.max_channel_delta << ")\n  reference " << ref_path << "\n  actual    " << actual_path
                      << "\n  diff      " << diff_path << "\n  if the change is intended: tools/update-goldens";
    }
}

// The EGL back end draws the same bytes as OSMesa (docs/architecture.md): both render into
// the same RGBA8 framebuffer object with the same rasteriser, so no tolerance is needed.
TEST_P(GoldenFrame, EglAndOsMesaGiveTheSameBytes) {
    if (!gl_backend_built(GlBackend::egl) || !gl_backend_built(GlBackend::osmesa))
        GTEST_SKIP() << "built without both back ends";
    const Golden& g = GetParam();
    const Scene scene = golden_scene(g);
    const std::vector<std::uint8_t> osmesa = render_at(scene, g.time, 2, false, GlBackend::osmesa);
    const std::vector<std::uint8_t> egl = render_at(scene, g.time, 2, false, GlBackend::egl);
    ASSERT_EQ(osmesa.size(), egl.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < osmesa.size(); ++i) differ += osmesa[i] != egl[i];
    EXPECT_EQ(differ, 0u) << g.name << ": bytes that differ between the back ends";
    // Not a blank pair: the frame shows the scene (more than the background colour).
    std::size_t lit = 0;
    for (std::size_t i = 0; i < egl.size(); i += 4)
        lit += egl[i] != egl[0] || egl[i + 1] != egl[1] || egl[i + 2] != egl[2];
    EXPECT_GT(lit, 50u) << g.name;
}

INSTANTIATE_TEST_SUITE_P(Goldens, GoldenFrame, ::testing::ValuesIn(goldens()),
                         [](const auto& test_info) { return test_info.param.name; });

TEST(Goldens, ListCoversTheCanonicalScenes) {
    std::set<std::string> names;
    for (const Golden& g : goldens()) names.insert(g.name);
    for (const char* n : {"drop", "head_on", "pendulum_90", "chain", "galton", "pile"})
        EXPECT_TRUE(names.count(n)) << n;
}

} // namespace
} // namespace vbx
