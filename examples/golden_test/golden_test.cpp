// A golden-image test in a project of its own, through verletbox's installed C++ package: the
// scene is run to t = 1 s, drawn, and compared with golden/marbles.png by the image diff.
// On a mismatch the actual frame and the diff image are written next to the build. The
// reference is rewritten only when VERLETBOX_UPDATE_GOLDENS=1 is set, never by the test itself
// on its own.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <verletbox/image_diff.h>
#include <verletbox/png.h>
#include <verletbox/render.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

namespace {

vbx::Rgba8Image frame_at(const vbx::Scene& scene, double t) {
    vbx::World world(scene);
    world.step(vbx::steps_for_time(scene, t, "t", false));
    vbx::FrameRenderer renderer(scene);
    return renderer.draw(world);
}

TEST(Marbles, FrameAtOneSecondMatchesItsGolden) {
    const vbx::Scene scene = vbx::load_scene_file(GOLDEN_DIR "/marbles.toml");
    const vbx::Rgba8Image actual = frame_at(scene, 1.0);
    const std::string reference_path = GOLDEN_DIR "/golden/marbles.png";
    if (const char* update = std::getenv("VERLETBOX_UPDATE_GOLDENS"); update && std::string(update) == "1") {
        vbx::write_png(actual, reference_path);
        GTEST_SKIP() << "reference written: " << reference_path;
    }
    const vbx::Rgba8Image reference = vbx::read_png(reference_path);
    ASSERT_EQ(reference.width, actual.width);
    ASSERT_EQ(reference.height, actual.height);
    vbx::Rgba8Image diff;
    const vbx::DiffResult r = vbx::diff_images(reference, actual, vbx::DiffOptions{}, &diff);
    if (r.mismatched > 0) {
        std::filesystem::create_directories(ACTUAL_DIR);
        vbx::write_png(actual, ACTUAL_DIR "/marbles.actual.png");
        vbx::write_png(diff, ACTUAL_DIR "/marbles.diff.png");
    }
    EXPECT_EQ(r.mismatched, 0) << "see " ACTUAL_DIR "/marbles.{actual,diff}.png";
}

// The golden would be worthless if a different frame passed too: a frame half a second
// earlier (the marbles still in the air) must not match it.
TEST(Marbles, AnEarlierFrameDoesNotMatch) {
    const vbx::Scene scene = vbx::load_scene_file(GOLDEN_DIR "/marbles.toml");
    const vbx::Rgba8Image reference = vbx::read_png(GOLDEN_DIR "/golden/marbles.png");
    const vbx::DiffResult r = vbx::diff_images(reference, frame_at(scene, 0.5), vbx::DiffOptions{});
    EXPECT_GT(r.mismatched, 100);
}

} // namespace
