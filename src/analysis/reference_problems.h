#pragma once
// The report's reference problems (docs/performance.md "Speed against error"): scenes from scenes/ whose motion has a
// closed form, and a runner that steps them with any integrator and step size through the same code `verletbox run`
// uses (the World for particles, the angle system for the pendulum).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <verletbox/scene.h>

#include "exact.h"
#include "integrators.h"
#include "pendulum.h"

namespace vbx {

class World;

/// An integrator as the report runs it: a method, its start, and for verlet-viscous the
/// drag moved from the force into δ = γh.
struct IntegratorChoice {
    std::string label; // "verlet", "verlet-slides-start", …
    Method method = Method::verlet;
    VerletStart start = VerletStart::second_order;
};

struct ReferenceProblem {
    enum class Truth { projectile, oscillator, pendulum };
    std::string name; // the scene file's stem: "spring"
    Scene scene;
    Truth truth = Truth::projectile;
    ProjectileExact projectile;
    OscillatorExact oscillator;
    PendulumExact pendulum;
    double mass = 1.0;  // kg (pendulum: bob mass)
    double ks = 0.0;    // oscillator: spring constant, N/m
    double omega = 0.0; // (linearised) natural angular frequency, rad/s; 0 for the projectile
    double zeta = 0.0;  // damping ratio
    double scale = 1.0; // size of the motion, for "error relative to the motion": m or rad
    bool velocity_forces = false;

    ExactPoint exact(double t) const;
    /// Total energy of a state (J): ½m|v|² + potential; the pendulum's m l²(½w² + ω₀²(1 - cos θ)).
    double energy(Vec2 q, Vec2 v) const;
    /// One line on what the truth is, for the report.
    std::string description() const;
};

/// Recognise a reference problem in a scene: one free particle under gravity alone, one on an
/// anchor spring of rest length 0 (damped along its line of motion or not), or a pendulum from
/// rest. Anything else is refused with std::invalid_argument naming what does not fit.
ReferenceProblem reference_problem(const Scene& scene);

/// The integrators that suit a problem, and for each one left out, why.
struct Suitability {
    std::vector<IntegratorChoice> run;
    std::vector<std::pair<std::string, std::string>> skipped; // label, reason
};
Suitability suitable_integrators(const ReferenceProblem& problem);

/// Steps a reference problem with one integrator and step h.
class ProblemRun {
public:
    ProblemRun(const ReferenceProblem& problem, const IntegratorChoice& choice, double h);
    ~ProblemRun();
    ProblemRun(const ProblemRun&) = delete;
    ProblemRun& operator=(const ProblemRun&) = delete;

    /// One step; throws RunError when the state becomes non-finite or runs away.
    void step();
    double time() const;
    std::int64_t force_evaluations() const;
    Vec2 position() const; // the pendulum's angle in x
    Vec2 velocity();       // at the current time (reconstructed where the method has none)

private:
    std::unique_ptr<World> world_;
    IntegratorSettings settings_;
    double h_;
    PendulumSystem pendulum_{1.0};
    IntegratorState angle_{1};
    bool synced_ = true;
};

} // namespace vbx
