// Google Benchmark micro-benchmarks of the three hot stages on a settled-looking pile:
// integration, grid build, and one relaxation pass (Gauss–Seidel and Jacobi), at 1 and 2
// threads. The state comes from the shipped pile scenes, run for 3 s first.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include <verletbox/image_diff.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "frame_draw.h"
#include "grid.h"
#include "png_io.h"
#include "relax.h"
#include "render_gl.h"
#include "simulation.h"

namespace {

std::string scene_for(std::int64_t n) {
    return std::string(VERLETBOX_SCENES_DIR) + (n >= 100000 ? "/pile_100k.toml" : "/pile_10k.toml");
}

// One pile state per size, made once: positions after 3 s and the circles in grid order.
struct PileState {
    vbx::Scene scene;
    std::vector<double> xy;
    vbx::UniformGrid grid;
    vbx::RelaxBodies bodies;
};

const PileState& pile(std::int64_t n) {
    static std::map<std::int64_t, std::unique_ptr<PileState>> cache;
    auto& slot = cache[n];
    if (!slot) {
        slot = std::make_unique<PileState>();
        slot->scene = vbx::load_scene_file(scene_for(n));
        vbx::World w(slot->scene, 2);
        for (int k = 0; k < 8 * 180; ++k) w.step();
        slot->xy.assign(w.positions().begin(), w.positions().end());
        slot->grid.build(slot->xy, 1.0);
        for (std::uint32_t i : slot->grid.order()) {
            slot->bodies.body.push_back({slot->xy[2 * i], slot->xy[2 * i + 1], 0.5, 1.0});
            slot->bodies.id.push_back(i);
        }
    }
    return *slot;
}

void BM_Integrate(benchmark::State& state) {
    vbx::Scene s = pile(state.range(0)).scene;
    s.collisions.reset(); // the integrate stage alone: Verlet under gravity
    vbx::World w(s, static_cast<unsigned>(state.range(1)));
    for (auto _ : state) w.step();
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(w.size()));
}

void BM_GridBuild(benchmark::State& state) {
    const PileState& p = pile(state.range(0));
    vbx::ThreadPool pool(static_cast<unsigned>(state.range(1)));
    vbx::UniformGrid grid;
    for (auto _ : state) {
        grid.build(p.xy, 1.0, &pool);
        benchmark::DoNotOptimize(grid.order().data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.xy.size() / 2));
}

template <vbx::RelaxMode Mode>
void BM_RelaxPass(benchmark::State& state) {
    const PileState& p = pile(state.range(0));
    vbx::ThreadPool pool(static_cast<unsigned>(state.range(1)));
    vbx::RelaxBodies b = p.bodies;
    for (auto _ : state) {
        state.PauseTiming();
        b.body = p.bodies.body; // every pass starts from the same overlaps
        state.ResumeTiming();
        vbx::relax_pass(Mode, p.grid, b, pool);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(b.size()));
}

// A 1280 × 720 (0.92 MP) frame of pile_5k after 3 s, coloured by speed: the PNG encoders
// compared on the same pixels in one run. Counters: bytes of the file.
const std::vector<std::uint8_t>& circle_frame() {
    static std::vector<std::uint8_t> rgba;
    if (rgba.empty()) {
        vbx::Scene s = vbx::load_scene_file(std::string(VERLETBOX_SCENES_DIR) + "/pile_5k.toml");
        vbx::World w(s, 2);
        for (int k = 0; k < 8 * 180; ++k) w.step();
        vbx::Renderer r(1280, 720, s.width, s.height, 0x101018);
        r.draw(vbx::frame_for_world(s, w, 1.0 / r.scale()));
        r.read_rgba(rgba);
    }
    return rgba;
}

template <vbx::PngEncoder Encoder>
void BM_EncodePng(benchmark::State& state) {
    const auto& rgba = circle_frame();
    std::size_t size = 0;
    for (auto _ : state) size = vbx::encode_png(rgba.data(), 1280, 720, Encoder).size();
    state.counters["bytes"] = static_cast<double>(size);
}
BENCHMARK(BM_EncodePng<vbx::PngEncoder::stb_default>)->Name("BM_EncodePng/stb_default")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePng<vbx::PngEncoder::fast>)->Name("BM_EncodePng/fast")->Unit(benchmark::kMillisecond);

// Two 1000 × 1000 frames of the Galton board 0.05 s apart: the diff alone, and PNG decoding.
const std::pair<vbx::Rgba8Image, vbx::Rgba8Image>& frame_pair() {
    static std::pair<vbx::Rgba8Image, vbx::Rgba8Image> pair;
    if (pair.first.rgba.empty()) {
        vbx::Scene s = vbx::load_scene_file(std::string(VERLETBOX_SCENES_DIR) + "/galton.toml");
        s.render = vbx::RenderDef{1000, 1000, 0x101018, vbx::ColorMode::particle};
        pair.first = {1000, 1000, vbx::render_at(s, 2.0, 2)};
        pair.second = {1000, 1000, vbx::render_at(s, 2.05, 2)};
    }
    return pair;
}

void BM_DiffImages(benchmark::State& state) {
    const auto& [a, b] = frame_pair();
    vbx::DiffOptions o;
    o.include_aa = state.range(0) != 0;
    std::int64_t mismatched = 0;
    for (auto _ : state) mismatched = vbx::diff_images(a, b, o).mismatched;
    state.counters["mismatched"] = static_cast<double>(mismatched);
}
BENCHMARK(BM_DiffImages)->ArgName("include_aa")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A golden test's usual case: the same frame with one pixel changed.
void BM_DiffNearlyIdentical(benchmark::State& state) {
    const vbx::Rgba8Image& a = frame_pair().first;
    vbx::Rgba8Image b = a;
    b.rgba[4 * (500 * 1000 + 500)] ^= 0x80;
    std::int64_t mismatched = 0;
    for (auto _ : state) mismatched = vbx::diff_images(a, b, {}).mismatched;
    state.counters["mismatched"] = static_cast<double>(mismatched);
}
BENCHMARK(BM_DiffNearlyIdentical)->Unit(benchmark::kMillisecond);

void BM_DecodePng(benchmark::State& state) {
    const auto& [a, b] = frame_pair();
    const std::string path = "/tmp/verletbox_bench_decode.png";
    vbx::write_file_atomic(path, vbx::encode_png(a.rgba.data(), 1000, 1000));
    std::vector<std::uint8_t> rgba;
    int w = 0, h = 0;
    std::string error;
    for (auto _ : state) vbx::read_png(path, rgba, w, h, error);
}
BENCHMARK(BM_DecodePng)->Unit(benchmark::kMillisecond);

void sizes(benchmark::internal::Benchmark* b) {
    for (std::int64_t n : {10000, 100000})
        for (std::int64_t t : {1, 2}) b->Args({n, t});
    b->ArgNames({"circles", "threads"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK(BM_Integrate)->Apply(sizes);
BENCHMARK(BM_GridBuild)->Apply(sizes);
BENCHMARK(BM_RelaxPass<vbx::RelaxMode::gauss_seidel>)->Name("BM_RelaxPass/gauss_seidel")->Apply(sizes);
BENCHMARK(BM_RelaxPass<vbx::RelaxMode::jacobi>)->Name("BM_RelaxPass/jacobi")->Apply(sizes);

} // namespace

BENCHMARK_MAIN();
