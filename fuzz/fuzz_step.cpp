// libFuzzer harness for the engine behind the loader: a scene that loads must also run. Any
// bytes through the loader as fuzz_scene does; a small particle scene that loads is then
// stepped, once on one thread and once on two, and the two runs are checked against what the
// README promises of every scene:
// - World's constructor accepts what the loader accepted (its std::invalid_argument would
//   reach the user without a file, line and column);
// - the runs are bit-identical whatever the thread count (the same state hash after every
//   step, and the same step at which a state goes non-finite, if one does: RunError is the
//   documented answer to that, exit code 3);
// - with the window's walls on, every moving circle ends each step inside the window;
// - static circles never move, bit for bit.
// Anything else escaping, a sanitizer report, a hang or a broken promise (abort) is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <verletbox/errors.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "scene_text.h"

namespace {

// Small enough that an input runs within seconds under the sanitizers even where the initial
// separation takes its 20,000 passes (140 circles placed partly outside their window took 10 s
// for the two worlds); the engine's paths do not change with size below the thresholds in
// src/core/constants.h.
constexpr std::size_t kMaxFuzzParticles = 64;
constexpr std::int64_t kMaxFuzzSteps = 32;

// Every circle that moves ends each step inside the window: its centre within [r, size − r] on
// each axis, or at the middle of an axis narrower than the circle (the clamp's rule). The clamp
// computes those bounds as these comparisons do, so the test is exact.
bool inside_window(const vbx::Scene& s, const vbx::World& w) {
    const auto x = w.positions();
    const auto r = w.radii();
    const auto fixed = w.fixed();
    auto on_axis = [](double c, double radius, double size) {
        return 2.0 * radius > size ? c == 0.5 * size : c >= radius && c <= size - radius;
    };
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (fixed[i]) continue; // static circles stay where the scene put them
        if (!on_axis(x[2 * i], r[i], s.width) || !on_axis(x[2 * i + 1], r[i], s.height)) return false;
    }
    return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > vbx::kMaxSceneBytes) return 0; // read_scene_text refuses these before parsing
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    vbx::Scene scene;
    try {
        scene = vbx::load_scene_string(text, "fuzz.toml");
    } catch (const vbx::SceneError&) {
        return 0;
    }
    if (scene.pendulum || scene.particles.empty() || scene.particles.size() > kMaxFuzzParticles) return 0;
    const bool walls = scene.collisions && scene.collisions->window;
    vbx::World one(scene, 1), two(scene, 2);
    std::vector<double> pinned; // the static circles' centres, as the scene placed them
    for (const vbx::ParticleDef& p : scene.particles)
        if (p.fixed) pinned.insert(pinned.end(), {p.position.x, p.position.y});
    auto static_circles_stayed = [&] {
        const auto x = one.positions();
        for (std::size_t i = 0, k = 0; i < one.size(); ++i) {
            if (!one.fixed()[i]) continue;
            if (!(x[2 * i] == pinned[k] && x[2 * i + 1] == pinned[k + 1])) return false;
            k += 2;
        }
        return true;
    };
    const std::int64_t steps = std::min<std::int64_t>(scene.steps(), kMaxFuzzSteps);
    for (std::int64_t k = 0; k < steps; ++k) {
        bool failed_one = false, failed_two = false;
        try {
            one.step();
        } catch (const vbx::RunError&) {
            failed_one = true;
        }
        try {
            two.step();
        } catch (const vbx::RunError&) {
            failed_two = true;
        }
        if (failed_one != failed_two) std::abort(); // a thread count changed the outcome
        if (failed_one) return 0;
        if (one.state_hash() != two.state_hash()) std::abort(); // a thread count changed the state
        if (walls && !inside_window(scene, one)) std::abort();
        if (!static_circles_stayed()) std::abort();
    }
    return 0;
}
