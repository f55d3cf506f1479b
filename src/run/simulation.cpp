#include "simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include <verletbox/errors.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "atomic_file.h"
#include "frame_draw.h"
#include "frame_output.h"
#include "hash.h"
#include "integrators.h"
#include "pendulum.h"
#include "png_io.h"
#include "render_gl.h"

namespace vbx {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// A line on stderr rewritten in place: due once a second has gone by, then at most every
/// 0.25 s; cleared when it ends.
class StatusLine {
public:
    explicit StatusLine(bool enabled) : enabled_(enabled), start_(Clock::now()) {}
    StatusLine(const StatusLine&) = delete;
    StatusLine& operator=(const StatusLine&) = delete;
    ~StatusLine() {
        if (shown_) std::fprintf(stderr, "\r%*s\r", width_, "");
    }
    bool enabled() const { return enabled_; }
    double elapsed() const { return seconds_since(start_); }
    /// Whether to show() now (and, if so, the next one is 0.25 s away).
    bool due() {
        if (!enabled_) return false;
        const double t = elapsed();
        if (t < 1.0 || t - last_ < 0.25) return false;
        last_ = t;
        return true;
    }
    void show(const std::string& text) {
        std::fprintf(stderr, "\r%s   ", text.c_str());
        width_ = std::max(width_, static_cast<int>(text.size()) + 3);
        shown_ = true;
    }

private:
    bool enabled_;
    Clock::time_point start_;
    double last_ = 0.0;
    bool shown_ = false;
    int width_ = 0;
};

/// "step 120000/1000000 (12%), 3.1 s left" on stderr once the run has taken a second; for a
/// rendered run "frame 120/600, 41.3 frames/s, 11.6 s left".
class Progress {
public:
    Progress(bool enabled, std::int64_t total, int substeps, bool frames)
        : line_(enabled), total_(total), substeps_(substeps), frames_(frames) {}
    void update(std::int64_t done) {
        if ((done & 63) != 0 || !line_.due()) return;
        const double elapsed = line_.elapsed();
        const double frac = static_cast<double>(done) / static_cast<double>(total_);
        const double left = elapsed * (1.0 - frac) / frac;
        if (frames_) {
            const std::int64_t f = done / substeps_, ft = (total_ + substeps_ - 1) / substeps_;
            line_.show(fmt::format("frame {}/{}, {:.1f} frames/s, {:.1f} s left", f, ft,
                                   static_cast<double>(f) / elapsed, left));
        } else {
            line_.show(fmt::format("step {}/{} ({:3.0f}%), {:.1f} s left", done, total_, 100.0 * frac, left));
        }
    }

private:
    StatusLine line_;
    std::int64_t total_;
    int substeps_;
    bool frames_;
};

/// The separation of circles placed overlapping, before the first step, watched: on a
/// terminal "separating overlapping circles: pass 5200 of at most 20000, 12.0 s" on stderr once
/// it has taken a second (a jam of 100,000 circles spends most of a minute there before the
/// step line can start), cleared when it ends; and a stop asked for (Ctrl-C) ends it there,
/// through SeparationStopped, before any output exists.
struct SeparationStopped {};
class SeparationWatch {
public:
    SeparationWatch(bool line, const std::atomic<bool>* stop) : line_(line), stop_(stop) {}
    /// The World's callback (empty when there is nothing to watch: the solver then calls none).
    SeparationProgress callback() {
        if (!line_.enabled() && !stop_) return {};
        return [this](int passes, int cap) {
            if (stop_ && stop_->load()) throw SeparationStopped{};
            if (line_.due())
                line_.show(fmt::format("separating overlapping circles: pass {} of at most {}, {:.1f} s", passes, cap,
                                       line_.elapsed()));
        };
    }

private:
    StatusLine line_;
    const std::atomic<bool>* stop_;
};

/// Rendering for a run: the renderer and wherever its frames go, with the time each part took.
class FrameOutput {
public:
    FrameOutput(const Scene& s, const RunOptions& o) {
        const RenderDef r = s.render.value_or(RenderDef{});
        renderer_ = std::make_unique<Renderer>(r.width, r.height, s.width, s.height, r.background, o.gl);
        if (!o.frames_dir.empty())
            writer_ = std::make_unique<FrameWriter>(o.frames_dir, r.width, r.height, o.encode_threads);
        if (!o.video.empty())
            video_ = std::make_unique<VideoPipe>(o.video, r.width, r.height, 1.0 / s.frame_interval());
    }
    double pixel() const { return 1.0 / renderer_->scale(); }
    void write(const FrameDraw& frame) {
        auto t0 = Clock::now();
        renderer_->draw(frame);
        std::vector<std::uint8_t> rgba;
        renderer_->read_rgba(rgba); // waits for the GL work: drawing time lands here
        auto t1 = Clock::now();
        timing_.render += std::chrono::duration<double>(t1 - t0).count();
        if (video_) video_->write(rgba);
        if (writer_) writer_->submit(frames_, std::move(rgba));
        timing_.wait += seconds_since(t1);
        ++frames_;
    }
    void finish() {
        if (writer_) writer_->finish();
        if (video_) video_->finish();
        if (writer_) timing_.encode = writer_->encode_seconds();
    }
    std::int64_t frames() const { return frames_; }
    RenderTiming& timing() { return timing_; }
    std::string describe() const { return renderer_->context().describe(); }

private:
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<FrameWriter> writer_;
    std::unique_ptr<VideoPipe> video_;
    RenderTiming timing_;
    std::int64_t frames_ = 0;
};

bool wants_frames(const RunOptions& o) { return !o.frames_dir.empty() || !o.video.empty(); }
bool stop_requested(const RunOptions& o) { return o.stop && o.stop->load(); }

// A frame is every `substeps` steps, plus the last step.
bool is_frame(std::int64_t step, std::int64_t total, int substeps) { return step % substeps == 0 || step == total; }

/// Steps 1 … total: step(k), then at each frame output(); stops after the frame in hand when
/// options.stop is set. Returns whether it stopped early; `simulate` accumulates step time.
template <class Step, class Output>
bool drive(const Scene& s, const RunOptions& o, std::int64_t total, bool rendering, double& simulate, Step&& step,
           Output&& output) {
    Progress progress(o.progress, total, s.substeps, rendering);
    for (std::int64_t k = 1; k <= total; ++k) {
        const auto t0 = Clock::now();
        step(k);
        simulate += seconds_since(t0);
        if (is_frame(k, total, s.substeps)) {
            output();
            if (stop_requested(o)) return true;
        }
        progress.update(k);
    }
    return false;
}

/// Wait for the frames in flight and record where their time went.
void collect_frames(FrameOutput* frames, double simulate, RunSummary& r) {
    if (!frames) return;
    frames->finish();
    frames->timing().simulate = simulate;
    r.timing = frames->timing();
    r.frames_written = frames->frames();
    r.gl_description = frames->describe();
}

std::int64_t total_steps(const Scene& s, const RunOptions& o) {
    return o.duration ? std::max<std::int64_t>(1, steps_for_time(s, *o.duration, "duration", true)) : s.steps();
}

} // namespace

std::string separation_warning(const World& world) {
    const InitialSeparation sep = world.initial_separation();
    if (sep.passes == 0) return {};
    const OverlapStats o = world.overlap_stats();
    if (!(o.max_overlap_fraction > kSeparationLeftOverlap)) return {};
    const std::string how = sep.stopped_at_cap
                                ? fmt::format("stopped at its cap of {} passes", sep.cap)
                                : fmt::format("ended after {} passes, the circles no longer moving,", sep.passes);
    return fmt::format("the separation before the first step {} with {} pair(s) still overlapping, by up to {:.3g} m "
                       "({:.3g} % of the smaller radius): the steps push them apart, and that push can become speed "
                       "the scene did not start with",
                       how, o.overlapping, o.max_overlap, 100.0 * o.max_overlap_fraction);
}

namespace {

RunSummary run_world(const Scene& s, const RunOptions& o) {
    RunSummary r;
    std::optional<World> made;
    {
        SeparationWatch separating(o.progress, o.stop); // its line cleared before any warning
        try {
            made.emplace(s, o.threads, separating.callback());
        } catch (const SeparationStopped&) {
            r.interrupted = true; // at t = 0, nothing written
            return r;
        }
    }
    World& world = *made;
    if (s.collisions) r.separation = world.initial_separation();
    if (o.warn)
        if (const std::string w = separation_warning(world); !w.empty()) o.warn(w);
    const std::int64_t total = total_steps(s, o);
    std::unique_ptr<AtomicFile> csv;
    auto write_frame = [&] {
        if (!csv) return;
        const auto x = world.positions();
        const auto v = world.velocities();
        auto& out = csv->stream();
        for (std::size_t i = 0; i < world.size(); ++i)
            out << fmt::format("{:.15g},{},{:.15g},{:.15g},{:.15g},{:.15g}\n", world.time(), i, x[2 * i], x[2 * i + 1],
                               v[2 * i], v[2 * i + 1]);
        csv->check(); // a full disk stops the run at the frame it fills, not at the end
    };
    if (!o.state_csv.empty()) {
        csv = std::make_unique<AtomicFile>(o.state_csv);
        csv->stream() << "t,id,x,y,vx,vy\n";
    }
    std::unique_ptr<FrameOutput> frames;
    if (wants_frames(o)) frames = std::make_unique<FrameOutput>(s, o);
    // The settled figure: kinetic energy averaged over the frames of the run's last second (an
    // instant in a pile swings 10–100× within seconds).
    const double settle_from = static_cast<double>(total) * s.h - kSettleWindow;
    double ke_sum = 0.0;
    std::int64_t ke_frames = 0;
    auto output_frame = [&] {
        write_frame();
        if (frames) frames->write(frame_for_world(s, world, frames->pixel()));
        if (world.time() >= settle_from - 0.5 * s.h) {
            ke_sum += world.kinetic_energy();
            ++ke_frames;
        }
    };
    r.energy_initial = world.kinetic_energy() + world.potential_energy();
    output_frame();
    const auto start = Clock::now();
    double simulate = 0.0;
    r.interrupted = drive(
        s, o, total, frames != nullptr, simulate, [&](std::int64_t) { world.step(); }, output_frame);
    r.wall_seconds = seconds_since(start);
    collect_frames(frames.get(), simulate, r);
    r.energy_final = world.kinetic_energy() + world.potential_energy();
    r.steps = world.steps_taken();
    r.final_time = world.time();
    r.particles = world.size();
    r.force_evaluations = world.force_evaluations();
    r.state_hash = world.state_hash();
    r.kinetic_energy = world.kinetic_energy();
    r.kinetic_energy_last_s_mean = ke_frames ? ke_sum / static_cast<double>(ke_frames) : r.kinetic_energy;
    if (s.collisions) r.overlaps = world.overlap_stats();
    if (csv && !r.interrupted) csv->commit(); // an interrupted run leaves no partial CSV
    return r;
}

RunSummary run_pendulum(const Scene& s, const RunOptions& o) {
    const PendulumDef& p = *s.pendulum;
    PendulumSystem sys{p.g / p.length};
    IntegratorState st(1);
    st.x[0] = p.theta0;
    st.v[0] = p.omega0;
    PeriodDetector detector;
    detector.observe(0.0, st.v[0]);
    const std::int64_t total = total_steps(s, o);
    std::unique_ptr<AtomicFile> csv;
    auto write_frame = [&] {
        if (!csv) return;
        csv->stream() << fmt::format("{:.15g},{:.15g},{:.15g}\n", st.t, st.x[0], st.v[0]);
        csv->check();
    };
    if (!o.state_csv.empty()) {
        csv = std::make_unique<AtomicFile>(o.state_csv);
        csv->stream() << "t,theta,w\n";
    }
    // E = m l² (½w² + (g/l)(1 - cos θ)), J.
    const double scale = p.bob_mass * p.length * p.length;
    RunSummary r;
    std::unique_ptr<FrameOutput> frames;
    if (wants_frames(o)) frames = std::make_unique<FrameOutput>(s, o);
    auto output_frame = [&] {
        write_frame();
        if (frames) frames->write(frame_for_pendulum(s, st.x[0], frames->pixel()));
    };
    r.energy_initial = scale * pendulum_energy(sys.g_over_l, st.x[0], st.v[0]);
    output_frame();
    const auto start = Clock::now();
    double simulate = 0.0;
    auto advance = [&](std::int64_t k) {
        step(s.integrator, s.h, sys, st);
        sync_velocity(s.integrator, s.h, sys, st); // w at every step, for the crossing detector
        if (!std::isfinite(st.x[0]) || !std::isfinite(st.v[0]))
            throw RunError(fmt::format("step {} (t = {:g} s): the pendulum's state is non-finite (theta = {}, w = {})",
                                       k, st.t, st.x[0], st.v[0]));
        detector.observe(st.t, st.v[0]);
    };
    r.interrupted = drive(s, o, total, frames != nullptr, simulate, advance, output_frame);
    r.wall_seconds = seconds_since(start);
    collect_frames(frames.get(), simulate, r);
    r.energy_final = scale * pendulum_energy(sys.g_over_l, st.x[0], st.v[0]);
    r.kinetic_energy = 0.5 * scale * st.v[0] * st.v[0];
    r.steps = st.step;
    r.final_time = st.t;
    r.particles = 1;
    r.force_evaluations = st.force_evals;
    StateHash hash;
    hash.add(st.x);
    hash.add(st.v);
    r.state_hash = hash.hex();
    PendulumResult pr;
    pr.period_numeric = detector.period_from_first_crossing();
    pr.period_numeric_crossings = detector.period_from_crossings();
    pr.period_exact = pendulum_period_exact(p.length, p.g, p.theta0);
    pr.period_small_angle = pendulum_period_small_angle(p.length, p.g);
    pr.crossings = detector.crossings().size();
    r.pendulum = pr;
    if (csv && !r.interrupted) csv->commit();
    return r;
}

} // namespace

std::vector<std::uint8_t> render_at(const Scene& s, double t, unsigned threads, bool progress, GlBackend gl) {
    const std::int64_t steps = steps_for_time(s, t, "time", false);
    Progress shown(progress, std::max<std::int64_t>(steps, 1), s.substeps, false);
    const RenderDef rd = s.render.value_or(RenderDef{});
    Renderer renderer(rd.width, rd.height, s.width, s.height, rd.background, gl);
    std::vector<std::uint8_t> rgba;
    if (s.pendulum) {
        const PendulumDef& p = *s.pendulum;
        PendulumSystem sys{p.g / p.length};
        IntegratorState st(1);
        st.x[0] = p.theta0;
        st.v[0] = p.omega0;
        for (std::int64_t k = 0; k < steps; ++k) {
            step(s.integrator, s.h, sys, st);
            shown.update(k + 1);
        }
        renderer.draw(frame_for_pendulum(s, st.x[0], 1.0 / renderer.scale()));
    } else {
        std::optional<SeparationWatch> separating(std::in_place, progress, nullptr);
        World world(s, threads, separating->callback());
        separating.reset();
        for (std::int64_t k = 0; k < steps; ++k) {
            world.step();
            shown.update(k + 1);
        }
        renderer.draw(frame_for_world(s, world, 1.0 / renderer.scale()));
    }
    renderer.read_rgba(rgba);
    return rgba;
}

void render_frame_at(const Scene& s, double t, const std::string& png_path, unsigned threads, bool progress,
                     GlBackend gl) {
    const RenderDef rd = s.render.value_or(RenderDef{});
    AtomicFile out(png_path); // opened before the stepping, so an unwritable place fails at once
    const std::vector<std::uint8_t> rgba = render_at(s, t, threads, progress, gl);
    const std::vector<std::uint8_t> png = encode_png(rgba.data(), rd.width, rd.height);
    out.stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.commit();
}

namespace {

std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

} // namespace

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
    RunSummary r = scene.pendulum ? run_pendulum(scene, options) : run_world(scene, options);
    r.scene = scene.source;
    r.integrator = std::string(method_name(scene.integrator.method));
    return r;
}

std::string summary_json(const RunSummary& r) {
    std::string scene;
    for (char c : r.scene) {
        if (c == '"' || c == '\\') scene += '\\';
        scene += c;
    }
    std::string out = "{\n";
    out += fmt::format("  \"scene\": \"{}\",\n  \"integrator\": \"{}\",\n  \"particles\": {},\n", scene, r.integrator,
                       r.particles);
    out += fmt::format("  \"steps\": {},\n  \"final_time\": {},\n  \"state_hash\": \"{}\",\n", r.steps,
                       json_number(r.final_time), r.state_hash);
    out += fmt::format("  \"energy_initial\": {},\n  \"energy_final\": {},\n", json_number(r.energy_initial),
                       json_number(r.energy_final));
    out += fmt::format("  \"force_evaluations\": {},\n  \"wall_time_s\": {},\n  \"kinetic_energy\": {}",
                       r.force_evaluations, json_number(r.wall_seconds), json_number(r.kinetic_energy));
    if (!r.pendulum)
        out += fmt::format(",\n  \"kinetic_energy_last_s_mean\": {}", json_number(r.kinetic_energy_last_s_mean));
    if (r.overlaps) {
        const OverlapStats& o = *r.overlaps;
        out += fmt::format(",\n  \"max_overlap\": {},\n  \"mean_overlap\": {},\n", json_number(o.max_overlap),
                           json_number(o.mean_overlap));
        out += fmt::format("  \"max_overlap_radius_fraction\": {},\n  \"mean_overlap_radius_fraction\": {},\n",
                           json_number(o.max_overlap_fraction), json_number(o.mean_overlap_fraction));
        out += fmt::format("  \"overlapping_pairs\": {},\n  \"contacts\": {}", o.overlapping, o.contacts);
    }
    if (r.separation)
        out += fmt::format(",\n  \"separation_passes\": {},\n  \"separation_stopped_at_cap\": {}", r.separation->passes,
                           r.separation->stopped_at_cap ? "true" : "false");
    if (r.timing) {
        const RenderTiming& t = *r.timing;
        out += fmt::format(",\n  \"frames_written\": {},\n  \"gl\": \"{}\",\n", r.frames_written, r.gl_description);
        out += fmt::format("  \"time_simulate_s\": {},\n  \"time_render_readback_s\": {},\n", json_number(t.simulate),
                           json_number(t.render));
        out += fmt::format("  \"time_encode_s\": {},\n  \"time_waiting_for_encoder_s\": {}", json_number(t.encode),
                           json_number(t.wait));
    }
    if (r.pendulum) {
        const PendulumResult& p = *r.pendulum;
        out += fmt::format(",\n  \"period_numeric\": {},\n  \"period_numeric_crossings\": {},\n",
                           json_number(p.period_numeric), json_number(p.period_numeric_crossings));
        out += fmt::format("  \"period_exact\": {},\n  \"period_small_angle\": {},\n  \"crossings\": {}",
                           json_number(p.period_exact), json_number(p.period_small_angle), p.crossings);
    }
    out += "\n}\n";
    return out;
}

} // namespace vbx
