// A world built in code, with no scene file: a row of bouncing balls falls into a box, and the
// last state is written as a PNG. Build it from verletbox's tree (target world_in_code) or
// against the installed package (examples/golden_test/CMakeLists.txt shows the find_package).
//
//     world_in_code OUT.png [--gl osmesa|egl]
#include <cstdio>
#include <exception>
#include <string>

#include <verletbox/png.h>
#include <verletbox/render.h>
#include <verletbox/world.h>

int main(int argc, char** argv) {
    if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--gl")) {
        std::fprintf(stderr, "usage: world_in_code OUT.png [--gl osmesa|egl]\n");
        return 2;
    }
    const auto backend = argc == 4 ? vbx::gl_backend_from_name(argv[3]) : vbx::default_gl_backend();
    if (!backend) {
        std::fprintf(stderr, "world_in_code: unknown back end '%s'\n", argv[3]);
        return 2;
    }
    try {
        vbx::Scene scene; // a Scene is a WorldDef plus how to draw it
        scene.width = 4.0;
        scene.height = 3.0;
        scene.h = 1.0 / 240;
        scene.integrator.method = vbx::Method::verlet;
        scene.forces.gravity = vbx::Vec2{0.0, -9.81};
        scene.collisions = vbx::CollisionDef{};   // the default contact model
        scene.collisions->wall_restitution = 0.6; // walls give back 60 % of the approach speed
        for (int i = 0; i < 12; ++i)
            scene.particles.push_back({.position = {0.3 + 0.3 * i, 2.0 + 0.05 * (i % 3)},
                                       .velocity = {0.5 * (i % 2 ? 1 : -1), 0.0},
                                       .mass = 1.0,
                                       .radius = 0.12,
                                       .restitution = 0.6});
        scene.render = vbx::RenderDef{.width = 400, .height = 300};

        vbx::World world(scene);
        world.step(480); // 2 s
        vbx::FrameRenderer renderer(scene, *backend);
        vbx::write_png(renderer.draw(world), argv[1]);
        std::printf("t = %.2f s, kinetic energy %.4g J, %zu contacts; wrote %s with %s\n", world.time(),
                    world.kinetic_energy(), world.overlap_stats().contacts, argv[1], renderer.describe().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "world_in_code: %s\n", e.what());
        return 1;
    }
}
