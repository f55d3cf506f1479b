#pragma once
// Work–precision measurements on the reference problems (docs/performance.md "Speed against error"): error against the
// closed form, work as force evaluations and wall time, over a geometric sweep of the step h.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reference_problems.h"

namespace vbx {

/// How a run ended. "unstable": ρ > 1 at this hω (see stability.h), so its error grows without
/// bound on a long enough run, whatever it is at the end of this one; "diverged": the state
/// went non-finite or ran away, and the run stopped at `steps`.
enum class RunStatus { ok, unstable, diverged };
std::string_view run_status_name(RunStatus s);

struct WorkPrecisionRow {
    std::string problem, integrator;
    double h = 0.0, h_omega = 0.0;
    std::int64_t steps = 0;
    RunStatus status = RunStatus::ok;
    double final_error = 0.0;      // |q(T) - q_exact(T)|: m, or rad for the pendulum
    double max_error = 0.0;        // max over every step
    double max_energy_error = 0.0; // max over every step of |E - E_exact| / |E₀|
    std::int64_t force_evals = 0;
    double wall_seconds = 0.0; // minimum over the repeats of the stepping alone (NaN if diverged)
    int repeats = 0;
};

/// One row: run to the scene's duration (rounded to whole steps) observing every step, then
/// `repeats` more unobserved runs for the wall time.
WorkPrecisionRow measure_work_precision(const ReferenceProblem& problem, const IntegratorChoice& choice, double h,
                                        int repeats);

/// An order fitted to the rows of one integrator on one problem.
struct OrderFit {
    std::optional<double> order; // none: see `note`
    double h_min = 0.0, h_max = 0.0;
    int points = 0;
    std::string note;
};
/// Least squares on log max-error vs log h over the asymptotic range: rows that did not
/// diverge, with max_error below 1e-1 of the motion's size (past that the error is no longer
/// small against the motion) and above the rounding floor, the 5 smallest h of them. "exact to
/// rounding" when every error is at the floor.
OrderFit fit_order(std::span<const WorkPrecisionRow> rows, double scale);

/// The theoretical order a fit is compared with: the method's order, 1 for a Verlet-family
/// method started with the slides' x₁ = x₀ + h v₀ (its start error is O(h²) in x₁, carried as
/// an O(h) velocity error).
/// What rounding alone can leave after `steps` steps on a motion of size `scale`.
double rounding_floor(std::int64_t steps, double scale);

int expected_order(const IntegratorChoice& choice);

/// Energy error of a long run, sampled on log-spaced steps (each sample is the maximum since
/// the previous one, so oscillating errors do not dip to zero between samples).
struct EnergySample {
    std::int64_t step = 0;
    double t = 0.0, energy_error = 0.0; // max |E - E_exact| / |E₀| over the window
};
struct EnergyRun {
    std::string problem, integrator;
    double h = 0.0;
    std::int64_t steps_asked = 0, steps_done = 0;
    RunStatus status = RunStatus::ok;
    std::vector<EnergySample> samples;
};
EnergyRun long_energy_run(const ReferenceProblem& problem, const IntegratorChoice& choice, double h, std::int64_t steps,
                          int samples);

/// The pendulum period measured from the first crossing of w = 0 (the slides' formula, from
/// rest), for the Verlet-start comparison: docs/physics.md "Integrators" says the slides' start is off by +h.
double first_crossing_period(const ReferenceProblem& pendulum, const IntegratorChoice& choice, double h);

} // namespace vbx
