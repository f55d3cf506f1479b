#include "work_precision.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <verletbox/errors.h>

#include "fit.h"
#include "stability.h"

namespace vbx {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::int64_t steps_for(const ReferenceProblem& p, double h) {
    return std::max<std::int64_t>(1, std::llround(p.scene.duration / h));
}

/// The status the step has before it is run: unstable when ρ(hω) > 1 on the problem's
/// (linearised) oscillator. The projectile has no frequency: every h is stable.
RunStatus linear_status(const ReferenceProblem& p, const IntegratorChoice& c, double h) {
    if (p.omega == 0.0) return RunStatus::ok;
    return measured_spectral_radius(c.method, h * p.omega, p.zeta) > 1.0 + kStabilityTolerance ? RunStatus::unstable
                                                                                               : RunStatus::ok;
}

/// A run's errors against the truth at its current time: position (m or rad), and energy
/// relative to the initial energy's size e0.
struct StepErrors {
    double position, energy;
};
StepErrors errors_now(const ReferenceProblem& p, ProblemRun& run, double e0) {
    const ExactPoint truth = p.exact(run.time());
    return {length(run.position() - truth.q),
            std::abs(p.energy(run.position(), run.velocity()) - p.energy(truth.q, truth.v)) / e0};
}

double initial_energy_size(const ReferenceProblem& p) {
    const ExactPoint start = p.exact(0.0);
    return std::abs(p.energy(start.q, start.v));
}

} // namespace

std::string_view run_status_name(RunStatus s) {
    switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::unstable: return "unstable";
    case RunStatus::diverged: return "diverged";
    }
    return "?";
}

WorkPrecisionRow measure_work_precision(const ReferenceProblem& p, const IntegratorChoice& c, double h, int repeats) {
    WorkPrecisionRow r;
    r.problem = p.name;
    r.integrator = c.label;
    r.h = h;
    r.h_omega = h * p.omega;
    r.status = linear_status(p, c, h);
    r.repeats = repeats;
    const std::int64_t n = steps_for(p, h);

    ProblemRun run(p, c, h);
    const double e0 = initial_energy_size(p);
    try {
        for (std::int64_t k = 0; k < n; ++k) {
            run.step();
            const StepErrors err = errors_now(p, run, e0);
            // NaN compares false: a non-finite error would be lost by max, so it ends the run.
            if (!std::isfinite(err.position) || !std::isfinite(err.energy)) throw RunError("non-finite error");
            r.max_error = std::max(r.max_error, err.position);
            r.max_energy_error = std::max(r.max_energy_error, err.energy);
            r.final_error = err.position;
        }
        r.steps = n;
    } catch (const RunError&) {
        r.status = RunStatus::diverged;
        r.steps = static_cast<std::int64_t>(std::llround(run.time() / h));
        r.final_error = r.max_error = r.max_energy_error = std::numeric_limits<double>::infinity();
        r.force_evals = run.force_evaluations();
        r.wall_seconds = kNaN;
        return r;
    }
    r.force_evals = run.force_evaluations();

    r.wall_seconds = std::numeric_limits<double>::infinity();
    for (int i = 0; i < repeats; ++i) {
        ProblemRun timed(p, c, h);
        const auto start = std::chrono::steady_clock::now();
        for (std::int64_t k = 0; k < n; ++k) timed.step();
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        r.wall_seconds = std::min(r.wall_seconds, s);
    }
    return r;
}

double rounding_floor(std::int64_t steps, double scale) {
    // Rounding of n steps, about ε of the motion each, adds up like a random walk in a
    // one-step method (√n ε) and like n^1.5 ε in the two-step Verlet form, where each rounding
    // of x becomes a velocity error (measured: Verlet minus leapfrog on the 170° pendulum is
    // 1.3e-8 of the motion after 98,304 steps; n^1.5 ε is 6.8e-9). Ten times that, and never
    // under 1e-10 of the motion.
    const double n = static_cast<double>(steps);
    return std::max(1e-10, 10.0 * n * std::sqrt(n) * std::numeric_limits<double>::epsilon()) * scale;
}

OrderFit fit_order(std::span<const WorkPrecisionRow> rows, double scale) {
    std::vector<const WorkPrecisionRow*> usable;
    bool any_finite = false, all_below_floor = true;
    for (const WorkPrecisionRow& r : rows) {
        if (r.status == RunStatus::diverged) continue;
        any_finite = true;
        const double floor = rounding_floor(r.steps, scale);
        if (r.max_error >= floor) all_below_floor = false;
        if (r.max_error > floor && r.max_error < 1e-1 * scale) usable.push_back(&r);
    }
    OrderFit f;
    if (any_finite && all_below_floor) {
        f.note = "exact to rounding (every error at the rounding floor)";
        return f;
    }
    std::sort(usable.begin(), usable.end(), [](auto* a, auto* b) { return a->h < b->h; });
    if (usable.size() > 5) usable.resize(5);
    f.points = static_cast<int>(usable.size());
    if (usable.size() < 3) {
        f.note = "fewer than 3 steps in the asymptotic range";
        return f;
    }
    std::vector<double> hs, es;
    for (auto* r : usable) {
        hs.push_back(r->h);
        es.push_back(r->max_error);
    }
    f.order = fitted_order(hs, es);
    f.h_min = hs.front();
    f.h_max = hs.back();
    return f;
}

int expected_order(const IntegratorChoice& c) {
    if (method_info(c.method).verlet_family && c.start == VerletStart::slides) return 1;
    return method_order(c.method);
}

EnergyRun long_energy_run(const ReferenceProblem& p, const IntegratorChoice& c, double h, std::int64_t steps,
                          int samples) {
    EnergyRun e;
    e.problem = p.name;
    e.integrator = c.label;
    e.h = h;
    e.steps_asked = steps;
    e.status = linear_status(p, c, h);
    ProblemRun run(p, c, h);
    const double e0 = initial_energy_size(p);
    // Sample ends n_j = steps^(j/samples), rounded and made strictly increasing.
    std::int64_t next_sample = 1;
    int j = 0;
    double window_max = 0.0;
    try {
        for (std::int64_t k = 1; k <= steps; ++k) {
            run.step();
            const double err = errors_now(p, run, e0).energy;
            if (!std::isfinite(err)) throw RunError("non-finite energy");
            window_max = std::max(window_max, err);
            e.steps_done = k;
            if (k == next_sample || k == steps) {
                e.samples.push_back({k, run.time(), window_max});
                window_max = 0.0;
                while (next_sample <= k && j < samples) {
                    ++j;
                    next_sample = std::llround(std::pow(static_cast<double>(steps), static_cast<double>(j) / samples));
                }
                if (next_sample <= k) next_sample = steps;
            }
        }
    } catch (const RunError&) {
        e.status = RunStatus::diverged;
    }
    return e;
}

double first_crossing_period(const ReferenceProblem& p, const IntegratorChoice& c, double h) {
    ProblemRun run(p, c, h);
    PeriodDetector detector;
    detector.observe(0.0, 0.0);
    const std::int64_t n = steps_for(p, h);
    for (std::int64_t k = 0; k < n && detector.crossings().empty(); ++k) {
        run.step();
        detector.observe(run.time(), run.velocity().x);
    }
    return detector.period_from_first_crossing();
}

} // namespace vbx
