#pragma once
// Time integrators of docs/physics.md "Integrators", written once for any system of generalised coordinates q
// (the particle world's 2N coordinates, the pendulum's one angle) with q'' = A(t, q, q').
//
// A System provides
//     void acceleration(double t, std::span<const double> q, std::span<const double> v,
//                       std::span<double> a);
// `v` is empty when the system's forces do not use velocity and the method has none to give.
// It may also provide
//     std::span<const double> constant_acceleration();
// non-empty when A depends on neither t, q nor q' (gravity alone): the Verlet family then reads
// it where it is instead of having it copied into the state every step.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <verletbox/integrator_def.h>

namespace vbx {

/// The integrator's memory of the past: what each method needs, nothing it does not.
struct IntegratorState {
    double t = 0.0;
    std::int64_t step = 0;
    std::vector<double> x;                             // q at t
    std::vector<double> v;                             // q' at t where the method carries it (see velocity_is_state)
    std::vector<double> x_prev;                        // Verlet family: q at t - h; staggered: q at t - h/2
    std::vector<double> v_prev;                        // staggered: q' at t - h/2; leapfrog: q' at t - h/2
    std::vector<double> a, tmp_x, tmp_v, sum_x, sum_v; // scratch, sized once
    bool a_valid = false;                              // velocity Verlet: `a` holds A(t, x, v)
    std::int64_t force_evals = 0;

    explicit IntegratorState(std::size_t dof = 0);
    std::size_t dof() const { return x.size(); }
    /// Positions changed outside the integrator (collisions): drop cached accelerations.
    void positions_changed() { a_valid = false; }
};

// ---------------------------------------------------------------------------------------------

/// Runs fn(begin, end) over [0, n): here in one piece; the World passes one that splits it
/// across threads. The integrators' loops are elementwise, so the split never changes a bit.
struct SerialLoop {
    template <class Fn>
    void operator()(std::size_t n, Fn&& fn) const {
        fn(std::size_t{0}, n);
    }
};

namespace detail {
/// for i in [0, n): body(i), through the loop runner.
template <class Loop, class Body>
void each(const Loop& loop, std::size_t n, Body&& body) {
    loop(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) body(i);
    });
}

template <class System>
void eval(System& sys, IntegratorState& st, double t, std::span<const double> x, std::span<const double> v,
          std::span<double> a) {
    sys.acceleration(t, x, v, a);
    ++st.force_evals;
}

// A(t, x, v) for a step that reads it once, right after: the system's constant accelerations
// in place when it has them (one force evaluation all the same), else written to `a`.
template <class System>
std::span<const double> eval_once(System& sys, IntegratorState& st, double t, std::span<const double> x,
                                  std::span<const double> v, std::span<double> a) {
    if constexpr (requires { sys.constant_acceleration(); }) {
        if (const std::span<const double> c = sys.constant_acceleration(); !c.empty()) {
            ++st.force_evals;
            return c;
        }
    }
    eval(sys, st, t, x, v, a);
    return a;
}

// x_1 from x_0, v_0: the start every member of the Verlet family shares.
template <class System, class Loop>
void verlet_start(const IntegratorSettings& s, double h, System& sys, IntegratorState& st, const Loop& loop) {
    st.x_prev = st.x;
    if (s.start == VerletStart::slides) {
        each(loop, st.dof(), [&](std::size_t i) { st.x[i] += h * st.v[i]; });
        return;
    }
    eval(sys, st, st.t, st.x, st.v, st.a);
    each(loop, st.dof(), [&](std::size_t i) { st.x[i] += h * st.v[i] + 0.5 * h * h * st.a[i]; });
}

// x_{i+1} = x_i + (1 - δ)(x_i - x_{i-1}) + h² a; δ = 0 is plain Verlet (the Taylor sum gives
// the minus sign in 2x_i - x_{i-1}; the slide's "+" is a typo).
template <class Loop>
void verlet_update(IntegratorState& st, double h, double delta, std::span<const double> a, const Loop& loop) {
    const double keep = 1.0 - delta;
    each(loop, st.dof(), [&](std::size_t i) {
        const double next = st.x[i] + keep * (st.x[i] - st.x_prev[i]) + h * h * a[i];
        st.x_prev[i] = st.x[i];
        st.x[i] = next;
    });
}

template <class Loop>
void backward_velocity(IntegratorState& st, double h, std::vector<double>& out, const Loop& loop) {
    each(loop, st.dof(), [&](std::size_t i) { out[i] = (st.x[i] - st.x_prev[i]) / h; });
}
} // namespace detail

/// Advance the state by one step h.
template <class System, class Loop = SerialLoop>
void step(const IntegratorSettings& s, double h, System& sys, IntegratorState& st, const Loop& loop = {}) {
    using detail::each;
    using detail::eval;
    const std::size_t n = st.dof();
    const bool first = st.step == 0;
    const std::span<const double> none;

    switch (s.method) {
    case Method::euler:
        eval(sys, st, st.t, st.x, st.v, st.a);
        each(loop, n, [&](std::size_t i) {
            st.x[i] += h * st.v[i];
            st.v[i] += h * st.a[i];
        });
        break;

    case Method::verlet:
    case Method::verlet_viscous:
        if (first) {
            detail::verlet_start(s, h, sys, st, loop);
            break;
        }
        detail::verlet_update(st, h, s.method == Method::verlet_viscous ? s.delta : 0.0,
                              detail::eval_once(sys, st, st.t, st.x, none, st.a), loop);
        break;

    case Method::verlet_backward:
        if (first) {
            detail::verlet_start(s, h, sys, st, loop);
            break;
        }
        if (s.velocity_forces) detail::backward_velocity(st, h, st.v, loop);
        detail::verlet_update(
            st, h, 0.0,
            detail::eval_once(sys, st, st.t, st.x, s.velocity_forces ? std::span<const double>(st.v) : none, st.a),
            loop);
        break;

    case Method::verlet_pc:
        if (first) {
            detail::verlet_start(s, h, sys, st, loop);
            break;
        }
        if (s.velocity_forces) {
            // Predict: v̄_i = (x_i - x_{i-1})/h, x̄_{i+1} = 2x_i - x_{i-1} + h² A(t_i, x_i, v̄_i).
            detail::backward_velocity(st, h, st.tmp_v, loop);
            eval(sys, st, st.t, st.x, st.tmp_v, st.a);
            // Correct: v_i = (x̄_{i+1} - x_{i-1}) / 2h, which is (x_i - x_{i-1})/h + (h/2) a.
            each(loop, n, [&](std::size_t i) {
                const double predicted = 2.0 * st.x[i] - st.x_prev[i] + h * h * st.a[i];
                st.v[i] = (predicted - st.x_prev[i]) / (2.0 * h);
            });
            eval(sys, st, st.t, st.x, st.v, st.a);
            detail::verlet_update(st, h, 0.0, st.a, loop);
        } else { // no force uses v: nothing to predict
            detail::verlet_update(st, h, 0.0, detail::eval_once(sys, st, st.t, st.x, none, st.a), loop);
        }
        break;

    case Method::leapfrog:
        // v_prev holds v_{i-½}; the first kick is a half step from v_0: v_½ = v_0 + (h/2) a_0.
        eval(sys, st, st.t, st.x, first ? std::span<const double>(st.v) : none, st.a);
        each(loop, n, [&](std::size_t i) {
            const double kick = first ? 0.5 * h : h;
            st.v_prev[i] = (first ? st.v[i] : st.v_prev[i]) + kick * st.a[i];
            st.x[i] += h * st.v_prev[i];
        });
        break;

    case Method::staggered: {
        // Half steps H = h/2 with the two-step rule q_{k+2} = q_k + h q'_{k+1},
        // q'_{k+2} = q'_k + h A(t_{k+1}, q_{k+1}, q'_{k+1}); (x_prev, v_prev) is the state at t - h/2.
        const double half = 0.5 * h;
        if (first) { // x_1 = x_0 + (h/2) v_0, v_1 = v_0 + (h/2) A(0, x_0, v_0)
            eval(sys, st, st.t, st.x, st.v, st.a);
            each(loop, n, [&](std::size_t i) {
                st.x_prev[i] = st.x[i] + half * st.v[i];
                st.v_prev[i] = st.v[i] + half * st.a[i];
            });
        } else { // (x, v) at t+h/2 from (x_prev, v_prev) at t-h/2 and A at t
            eval(sys, st, st.t, st.x, st.v, st.a);
            each(loop, n, [&](std::size_t i) {
                const double xh = st.x_prev[i] + h * st.v[i];
                const double vh = st.v_prev[i] + h * st.a[i];
                st.x_prev[i] = xh;
                st.v_prev[i] = vh;
            });
        }
        // Now (x, v) at t and (x_prev, v_prev) at t + h/2: the second half step reaches t + h.
        eval(sys, st, st.t + half, st.x_prev, st.v_prev, st.a);
        each(loop, n, [&](std::size_t i) {
            const double x_next = st.x[i] + h * st.v_prev[i];
            const double v_next = st.v[i] + h * st.a[i];
            st.x[i] = x_next;
            st.v[i] = v_next;
        });
        break;
    }

    case Method::rk4: {
        // k_j = (v_j, A(t_j, x_j, v_j)); sums weighted 1, 2, 2, 1.
        auto stage = [&](double tj, double w, double scale) {
            eval(sys, st, tj, st.tmp_x, st.tmp_v, st.a);
            each(loop, n, [&](std::size_t i) {
                st.sum_x[i] += w * st.tmp_v[i];
                st.sum_v[i] += w * st.a[i];
            });
            if (scale > 0.0)
                each(loop, n, [&](std::size_t i) {
                    const double vi = st.tmp_v[i];
                    st.tmp_x[i] = st.x[i] + scale * vi;
                    st.tmp_v[i] = st.v[i] + scale * st.a[i];
                });
        };
        st.tmp_x = st.x;
        st.tmp_v = st.v;
        std::fill(st.sum_x.begin(), st.sum_x.end(), 0.0);
        std::fill(st.sum_v.begin(), st.sum_v.end(), 0.0);
        stage(st.t, 1.0, 0.5 * h);
        stage(st.t + 0.5 * h, 2.0, 0.5 * h);
        stage(st.t + 0.5 * h, 2.0, h);
        stage(st.t + h, 1.0, 0.0);
        each(loop, n, [&](std::size_t i) {
            st.x[i] += h / 6.0 * st.sum_x[i];
            st.v[i] += h / 6.0 * st.sum_v[i];
        });
        break;
    }

    case Method::velocity_verlet:
        if (!st.a_valid) eval(sys, st, st.t, st.x, st.v, st.a);
        each(loop, n, [&](std::size_t i) {
            st.x[i] += h * st.v[i] + 0.5 * h * h * st.a[i];
            st.tmp_v[i] = st.v[i] + h * st.a[i]; // predicted v for velocity-dependent forces
        });
        eval(sys, st, st.t + h, st.x, s.velocity_forces ? std::span<const double>(st.tmp_v) : none, st.sum_v);
        each(loop, n, [&](std::size_t i) {
            st.v[i] += 0.5 * h * (st.a[i] + st.sum_v[i]);
            st.a[i] = st.sum_v[i];
        });
        st.a_valid = true;
        break;
    }

    ++st.step;
    st.t = static_cast<double>(st.step) * h; // no accumulated round-off in t
}

/// Make `v` the velocity at t for methods that do not carry it (second-order accurate:
/// v_i = (x_i - x_{i-1})/h + (h/2) a_i for the Verlet family, v_{i-½} + (h/2) a_i for leapfrog).
/// Costs one force evaluation, not counted as integration work. Returns evaluations made.
template <class System>
int sync_velocity(const IntegratorSettings& s, double h, System& sys, IntegratorState& st) {
    if (velocity_is_state(s.method) || st.step == 0) return 0;
    const std::size_t n = st.dof();
    if (s.method == Method::leapfrog) {
        sys.acceleration(st.t, st.x, {}, st.a);
        for (std::size_t i = 0; i < n; ++i) st.v[i] = st.v_prev[i] + 0.5 * h * st.a[i];
        return 1;
    }
    detail::backward_velocity(st, h, st.tmp_v, SerialLoop{});
    sys.acceleration(st.t, st.x, st.tmp_v, st.a);
    // verlet-viscous integrates x'' = A - (δ/h) x': its drag belongs in the half-step term too.
    const double drag = s.method == Method::verlet_viscous ? s.delta / h : 0.0;
    for (std::size_t i = 0; i < n; ++i) st.v[i] = st.tmp_v[i] + 0.5 * h * (st.a[i] - drag * st.tmp_v[i]);
    return 1;
}

} // namespace vbx
