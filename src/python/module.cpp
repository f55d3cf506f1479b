// The Python module `verletbox._core` (README "Python"): bindings over the public C++ library
// and nothing of its own. The package `verletbox` (python/verletbox/) re-exports it and adds
// the pytest golden helper.
//
// Views and copies: World.positions, .masses and .radii are read-only NumPy views of the
// world's own arrays (no copy; positions change as the world steps, and writing to any of them
// raises ValueError); World.velocities and .fixed are copies (velocities are reconstructed on
// read for the Verlet family). Images are copies. The GIL is released while stepping, drawing,
// diffing and comparing.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>

#include <verletbox/errors.h>
#include <verletbox/image_diff.h>
#include <verletbox/kernels.h>
#include <verletbox/png.h>
#include <verletbox/render.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "compare.h"

namespace py = pybind11;

namespace vbx {
namespace {

// A world and the scene it was made from, which says how to draw it.
struct PyWorld {
    std::shared_ptr<const Scene> scene;
    World world;
    PyWorld(std::shared_ptr<const Scene> s, unsigned threads, const SeparationProgress& progress = {})
        : scene(std::move(s)), world(*scene, threads, progress) {}
};

unsigned checked_threads(int threads) {
    if (threads < 1 || threads > 256) throw py::value_error("threads must be in 1..256");
    return static_cast<unsigned>(threads);
}

std::shared_ptr<const Scene> world_scene(const Scene& s) {
    if (s.pendulum) throw py::value_error(s.source + ": a pendulum scene is an angle system, not particles");
    return std::make_shared<const Scene>(s);
}

// A read-only view of `data` (n rows of `cols` doubles) that keeps `owner` alive.
py::array_t<double> view(std::span<const double> data, std::size_t cols, py::handle owner) {
    const auto rows = static_cast<py::ssize_t>(data.size() / cols);
    py::array_t<double> a(cols == 1 ? std::vector<py::ssize_t>{rows} : std::vector<py::ssize_t>{rows, 2},
                          cols == 1 ? std::vector<py::ssize_t>{8} : std::vector<py::ssize_t>{16, 8}, data.data(),
                          owner);
    a.attr("setflags")(py::arg("write") = false);
    return a;
}

// A path given as str or os.PathLike.
std::string path_of(const py::object& p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

template <class E>
E enum_from(const std::string& name, const char* what) {
    if (auto v = from_name<E>(name)) return *v;
    std::string all;
    for (auto n : names_of<E>()) all += (all.empty() ? "" : ", ") + std::string(n);
    throw py::value_error(std::string(what) + ": '" + name + "' is not one of: " + all);
}

Rgba8Image image_from(py::object obj, const char* what) {
    if (py::isinstance<py::str>(obj) || py::hasattr(obj, "__fspath__")) return read_png(path_of(obj));
    auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(obj);
    if (!a || a.ndim() != 3 || a.shape(2) != 4 || a.shape(0) < 1 || a.shape(1) < 1)
        throw py::value_error(std::string(what) + ": an image is a path or an H x W x 4 uint8 array");
    Rgba8Image im{static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)), {}};
    im.rgba.assign(a.data(), a.data() + a.size());
    return im;
}

py::array_t<std::uint8_t> array_from(const Rgba8Image& im) {
    py::array_t<std::uint8_t> a(
        {static_cast<py::ssize_t>(im.height), static_cast<py::ssize_t>(im.width), py::ssize_t{4}});
    std::copy(im.rgba.begin(), im.rgba.end(), a.mutable_data());
    return a;
}

GlBackend backend_from(const std::optional<std::string>& name) {
    if (!name) return default_gl_backend();
    const auto b = gl_backend_from_name(*name);
    if (!b || !gl_backend_built(*b)) throw py::value_error("backend: '" + *name + "' is not built (osmesa, egl)");
    return *b;
}

Rgba8Image draw(const Scene& scene, const World& world, std::optional<std::pair<int, int>> size, GlBackend b) {
    int w = 0, h = 0;
    if (size) {
        std::tie(w, h) = *size;
        if (w < 1 || h < 1 || w > 16384 || h > 16384) throw py::value_error("size: width and height in 1..16384");
    }
    py::gil_scoped_release release;
    FrameRenderer r(scene, b, w, h);
    return r.draw(world);
}

py::dict overlap_dict(const OverlapStats& o) {
    py::dict d;
    d["overlapping"] = o.overlapping;
    d["contacts"] = o.contacts;
    d["max_overlap"] = o.max_overlap;
    d["mean_overlap"] = o.mean_overlap;
    d["max_overlap_fraction"] = o.max_overlap_fraction;
    d["mean_overlap_fraction"] = o.mean_overlap_fraction;
    return d;
}

void set_particles(WorldDef& d, py::array_t<double, py::array::c_style | py::array::forcecast> pos,
                   std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>> vel,
                   std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>> mass,
                   std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>> radius,
                   double restitution, double friction) {
    if (pos.ndim() != 2 || pos.shape(1) != 2) throw py::value_error("positions: an N x 2 array");
    const auto n = static_cast<std::size_t>(pos.shape(0));
    auto check = [n](const auto& a, std::size_t cols, const char* what) {
        if (!a) return;
        const bool ok = cols == 2 ? (a->ndim() == 2 && a->shape(1) == 2 && static_cast<std::size_t>(a->shape(0)) == n)
                                  : (a->ndim() == 1 && static_cast<std::size_t>(a->shape(0)) == n);
        if (!ok)
            throw py::value_error(std::string(what) + (cols == 2 ? ": an N x 2 array" : ": N values") +
                                  ", N = " + std::to_string(n));
    };
    check(vel, 2, "velocities");
    check(mass, 1, "masses");
    check(radius, 1, "radii");
    d.particles.assign(n, ParticleDef{});
    for (std::size_t i = 0; i < n; ++i) {
        ParticleDef& p = d.particles[i];
        p.position = {pos.at(i, 0), pos.at(i, 1)};
        if (vel) p.velocity = {vel->at(i, 0), vel->at(i, 1)};
        if (mass) p.mass = mass->at(i);
        if (radius) p.radius = radius->at(i);
        p.restitution = restitution;
        p.friction = friction;
    }
}

} // namespace
} // namespace vbx

PYBIND11_MODULE(_core, m) {
    using namespace vbx;
    m.doc() = "verletbox: a 2D circle-collision sandbox (README \"Python\")";

    // C++ errors as Python ones: SceneError and RunError are defined in verletbox/__init__.py
    // (SceneError carries file, line, column and key); UsageError and invalid_argument are
    // ValueError; runtime_error (files, GL) is OSError's sibling RuntimeError.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const SceneError& e) {
            py::object cls = py::module_::import("verletbox").attr("SceneError");
            py::object err = cls(e.what(), e.file(), e.line(), e.column(), e.key(), e.reason());
            PyErr_SetObject(cls.ptr(), err.ptr());
        } catch (const RunError& e) {
            py::object cls = py::module_::import("verletbox").attr("RunError");
            PyErr_SetString(cls.ptr(), e.what());
        } catch (const UsageError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });

    py::class_<CollisionDef>(m, "CollisionDef", "What [collisions] declares")
        .def(py::init<>())
        .def_readwrite("passes", &CollisionDef::passes)
        .def_property(
            "mode", [](const CollisionDef& c) { return std::string(name_of(c.mode)); },
            [](CollisionDef& c, const std::string& s) { c.mode = enum_from<RelaxMode>(s, "mode"); })
        .def_property(
            "split", [](const CollisionDef& c) { return std::string(name_of(c.split)); },
            [](CollisionDef& c, const std::string& s) { c.split = enum_from<MassSplit>(s, "split"); })
        .def_property(
            "response", [](const CollisionDef& c) { return std::string(name_of(c.response)); },
            [](CollisionDef& c, const std::string& s) { c.response = enum_from<ContactResponse>(s, "response"); })
        .def_readwrite("circles", &CollisionDef::circles)
        .def_readwrite("window", &CollisionDef::window)
        .def_readwrite("restitution_threshold", &CollisionDef::restitution_threshold)
        .def_readwrite("wall_restitution", &CollisionDef::wall_restitution)
        .def_readwrite("wall_friction", &CollisionDef::wall_friction)
        .def_readwrite("warm_start", &CollisionDef::warm_start);

    py::class_<WorldDef, std::shared_ptr<WorldDef>>(m, "WorldDef",
                                                    "A world as plain data, the same definition the C++ API uses")
        .def(py::init<>())
        .def_readwrite("width", &WorldDef::width)
        .def_readwrite("height", &WorldDef::height)
        .def_readwrite("h", &WorldDef::h)
        .def_property(
            "method", [](const WorldDef& d) { return std::string(method_name(d.integrator.method)); },
            [](WorldDef& d, const std::string& s) {
                const auto mth = method_from_name(s);
                if (!mth) throw py::value_error("method: '" + s + "' is not an integrator");
                d.integrator.method = *mth;
            })
        .def_property(
            "gravity",
            [](const WorldDef& d) -> std::optional<std::pair<double, double>> {
                if (!d.forces.gravity) return std::nullopt;
                return std::pair{d.forces.gravity->x, d.forces.gravity->y};
            },
            [](WorldDef& d, std::optional<std::pair<double, double>> g) {
                if (g)
                    d.forces.gravity = Vec2{g->first, g->second};
                else
                    d.forces.gravity.reset();
            })
        .def_property(
            "viscosity", [](const WorldDef& d) { return d.forces.viscosity; },
            [](WorldDef& d, std::optional<double> c) { d.forces.viscosity = c; })
        .def_readwrite("collisions", &WorldDef::collisions)
        .def_property_readonly("particle_count", [](const WorldDef& d) { return d.particles.size(); })
        .def("set_particles", &set_particles, py::arg("positions"), py::arg("velocities") = py::none(),
             py::arg("masses") = py::none(), py::arg("radii") = py::none(), py::arg("restitution") = 0.0,
             py::arg("friction") = 0.0,
             "Particles from NumPy arrays: positions N x 2, velocities N x 2, masses N, radii N")
        .def(
            "add_spring",
            [](WorldDef& d, std::uint32_t a, std::uint32_t b, double ks, double rest, double kd) {
                d.forces.springs.push_back({a, b, ks, rest, kd});
            },
            py::arg("a"), py::arg("b"), py::arg("ks"), py::arg("rest"), py::arg("kd") = 0.0)
        .def(
            "add_anchor",
            [](WorldDef& d, std::uint32_t i, std::pair<double, double> at, double ks, double rest, double kd) {
                d.forces.anchors.push_back({i, Vec2{at.first, at.second}, ks, rest, kd});
            },
            py::arg("particle"), py::arg("anchor"), py::arg("ks"), py::arg("rest"), py::arg("kd") = 0.0)
        .def("check", &check_world_def, "Why the definition cannot make a world, or '' when it can");

    py::class_<Scene, WorldDef, std::shared_ptr<Scene>>(m, "Scene", "A scene file's contents")
        .def_readonly("source", &Scene::source)
        .def_readwrite("duration", &Scene::duration)
        .def_readonly("substeps", &Scene::substeps)
        .def("set_substeps", &Scene::set_substeps, py::arg("n"),
             "Run n steps a frame over the same frames: h becomes frame_interval / n")
        .def_property_readonly("steps", &Scene::steps)
        .def_property_readonly("frame_interval", &Scene::frame_interval)
        .def_property_readonly("render_size", [](const Scene& s) {
            const RenderDef r = s.render.value_or(RenderDef{});
            return std::pair{r.width, r.height};
        });

    m.def(
        "load_scene", [](py::object path) { return std::make_shared<Scene>(load_scene_file(path_of(path))); },
        py::arg("path"), "Read a scene file; SceneError names file, line, column and key");
    m.def(
        "scene_from_toml",
        [](const std::string& text, const std::string& name) {
            return std::make_shared<Scene>(load_scene_string(text, name));
        },
        py::arg("text"), py::arg("name") = "<string>", "A scene from TOML text; `name` stands for the file");

    py::class_<PyWorld>(m, "World", "The particle world, stepped one h at a time")
        // separation_progress(passes, cap) is called after each pass of the separation before
        // the first step, with the GIL held (construction does not release it).
        .def(py::init([](const Scene& s, int threads, const SeparationProgress& progress) {
                 return std::make_unique<PyWorld>(world_scene(s), checked_threads(threads), progress);
             }),
             py::arg("scene"), py::arg("threads") = 1, py::arg("separation_progress") = py::none())
        .def(py::init([](const WorldDef& d, int threads, const SeparationProgress& progress) {
                 auto s = std::make_shared<Scene>();
                 static_cast<WorldDef&>(*s) = d;
                 s->source = "<WorldDef>";
                 return std::make_unique<PyWorld>(std::move(s), checked_threads(threads), progress);
             }),
             py::arg("definition"), py::arg("threads") = 1, py::arg("separation_progress") = py::none())
        .def(
            "step",
            [](PyWorld& w, std::int64_t n) {
                if (n < 0) throw py::value_error("n must be >= 0");
                py::gil_scoped_release release;
                w.world.step(n);
            },
            py::arg("n") = 1, "Advance n steps of h (the GIL is released)")
        .def_property_readonly("time", [](const PyWorld& w) { return w.world.time(); })
        .def_property_readonly("steps_taken", [](const PyWorld& w) { return w.world.steps_taken(); })
        .def("__len__", [](const PyWorld& w) { return w.world.size(); })
        .def_property_readonly(
            "positions", [](py::object self) { return view(self.cast<PyWorld&>().world.positions(), 2, self); },
            "N x 2, m: a read-only view that follows the world as it steps")
        .def_property_readonly(
            "masses", [](py::object self) { return view(self.cast<PyWorld&>().world.masses(), 1, self); },
            "N, kg: a read-only view")
        .def_property_readonly(
            "radii", [](py::object self) { return view(self.cast<PyWorld&>().world.radii(), 1, self); },
            "N, m: a read-only view")
        .def_property_readonly(
            "velocities",
            [](const PyWorld& w) {
                const auto v = w.world.velocities();
                py::array_t<double> a({static_cast<py::ssize_t>(v.size() / 2), py::ssize_t{2}});
                std::copy(v.begin(), v.end(), a.mutable_data());
                return a;
            },
            "N x 2, m/s: a copy (reconstructed at the current time for the Verlet family)")
        .def_property_readonly(
            "fixed",
            [](const PyWorld& w) {
                const auto f = w.world.fixed();
                py::array_t<bool> a(static_cast<py::ssize_t>(f.size()));
                for (std::size_t i = 0; i < f.size(); ++i) a.mutable_at(i) = f[i] != 0;
                return a;
            },
            "N: a copy; True for static circles")
        .def("kinetic_energy", [](const PyWorld& w) { return w.world.kinetic_energy(); })
        .def("potential_energy", [](const PyWorld& w) { return w.world.potential_energy(); })
        .def("overlap_stats", [](const PyWorld& w) { return overlap_dict(w.world.overlap_stats()); })
        .def(
            "initial_separation",
            [](const PyWorld& w) {
                const InitialSeparation s = w.world.initial_separation();
                py::dict d;
                d["passes"] = s.passes;
                d["cap"] = s.cap;
                d["stopped_at_cap"] = s.stopped_at_cap;
                return d;
            },
            "How the separation of circles placed overlapping went before the first step: passes, cap, "
            "stopped_at_cap")
        .def("state_hash", [](const PyWorld& w) { return w.world.state_hash(); })
        .def_property_readonly("scene", [](const PyWorld& w) { return std::make_shared<Scene>(*w.scene); });

    m.def(
        "render",
        [](py::object what, std::optional<std::pair<int, int>> size, std::optional<std::string> backend) {
            const GlBackend b = backend_from(backend);
            if (py::isinstance<PyWorld>(what)) {
                const PyWorld& w = what.cast<const PyWorld&>();
                return array_from(draw(*w.scene, w.world, size, b));
            }
            if (py::isinstance<Scene>(what)) {
                const PyWorld w(world_scene(what.cast<const Scene&>()), 1);
                return array_from(draw(*w.scene, w.world, size, b));
            }
            throw py::value_error("render: give a World or a Scene");
        },
        py::arg("what"), py::arg("size") = py::none(), py::arg("backend") = py::none(),
        "The world now, or the scene at t = 0, as an H x W x 4 uint8 array; size = (width, height)");

    m.def(
        "write_png",
        [](py::object image, py::object where) {
            const Rgba8Image im = image_from(std::move(image), "image");
            const std::string path = path_of(where);
            py::gil_scoped_release release;
            write_png(im, path);
        },
        py::arg("image"), py::arg("path"), "Write an H x W x 4 uint8 array as a PNG (whole or not at all)");
    m.def(
        "read_png", [](py::object path) { return array_from(read_png(path_of(path))); }, py::arg("path"));

    py::class_<DiffResult>(m, "DiffResult", "The counts of `verletbox diff`")
        .def_readonly("mismatched", &DiffResult::mismatched)
        .def_readonly("antialiased", &DiffResult::antialiased)
        .def_readonly("ignored", &DiffResult::ignored)
        .def_readonly("ratio", &DiffResult::ratio)
        .def_readonly("max_channel_delta", &DiffResult::max_channel_delta)
        .def_readonly("psnr", &DiffResult::psnr)
        .def("__repr__", [](const DiffResult& r) {
            return "DiffResult(mismatched=" + std::to_string(r.mismatched) +
                   ", antialiased=" + std::to_string(r.antialiased) + ", ratio=" + std::to_string(r.ratio) + ")";
        });

    m.def(
        "diff",
        [](py::object a, py::object b, double threshold, bool include_aa, py::object mask, py::object diff_out) {
            if (!(threshold >= 0.0 && threshold <= 1.0)) throw py::value_error("threshold must be in [0, 1]");
            const Rgba8Image ia = image_from(std::move(a), "a"), ib = image_from(std::move(b), "b");
            if (ia.width != ib.width || ia.height != ib.height)
                throw py::value_error("a and b differ in size: " + std::to_string(ia.width) + "x" +
                                      std::to_string(ia.height) + " and " + std::to_string(ib.width) + "x" +
                                      std::to_string(ib.height));
            std::optional<Rgba8Image> im;
            if (!mask.is_none()) {
                im = image_from(std::move(mask), "mask");
                if (im->width != ia.width || im->height != ia.height)
                    throw py::value_error("mask: not the images' size");
            }
            DiffOptions o;
            o.threshold = threshold;
            o.include_aa = include_aa;
            o.mask = im ? &*im : nullptr;
            Rgba8Image d;
            DiffResult r;
            {
                py::gil_scoped_release release;
                r = diff_images(ia, ib, o, diff_out.is_none() ? nullptr : &d);
            }
            if (!diff_out.is_none()) write_png(d, path_of(diff_out));
            return r;
        },
        py::arg("a"), py::arg("b"), py::arg("threshold") = 0.1, py::arg("include_aa") = false,
        py::arg("mask") = py::none(), py::arg("diff_out") = py::none(),
        "Compare two images (paths or H x W x 4 uint8 arrays) with pixelmatch 7's semantics");

    m.def(
        "compare",
        [](const Scene& s, std::int64_t frames, int threads) {
            CompareOptions o;
            o.frames = frames;
            o.threads = checked_threads(threads);
            if (frames < 0) throw py::value_error("frames must be >= 0 (0: the scene's duration)");
            std::string json;
            {
                py::gil_scoped_release release;
                json = compare_json(s, compare_scene(s, o));
            }
            return py::module_::import("json").attr("loads")(json);
        },
        py::arg("scene"), py::arg("frames") = 0, py::arg("threads") = 1,
        "Run the scene in verletbox and Box2D 2.4.1: the numbers of `verletbox compare --json`");

    m.def(
        "kernels", [] { return std::string(name_of(active_kernels())); },
        "The instruction set the hot loops run on now: 'baseline' or 'x86-64-v3'");
    m.def(
        "best_kernels", [] { return std::string(name_of(best_kernels())); },
        "The best instruction set this CPU and build run the hot loops on");
    m.def(
        "use_kernels",
        [](const std::string& name) {
            const std::optional<Kernels> k = from_name<Kernels>(name);
            if (!k) throw py::value_error("kernels must be 'baseline' or 'x86-64-v3' (got '" + name + "')");
            use_kernels(*k); // std::invalid_argument (ValueError) when the CPU cannot run them
        },
        py::arg("name"),
        "Run the hot loops on `name` from now on, in every world (the same results bit for bit; for "
        "measuring one against the other)");

    m.attr("gl_backends") = [] {
        py::list l;
        for (GlBackend b : {GlBackend::osmesa, GlBackend::egl})
            if (gl_backend_built(b)) l.append(std::string(gl_backend_name(b)));
        return l;
    }();
}
