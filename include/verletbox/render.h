#pragma once
// Drawing a scene's world off-screen to RGBA8 images, as `verletbox run --out` and `frame` do
// (docs/physics.md "Rendering"). Each FrameRenderer owns an OpenGL context on the thread that made it.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <verletbox/image.h>
#include <verletbox/scene.h>
#include <verletbox/world.h>

namespace vbx {

/// Where the OpenGL context comes from. Both draw with Mesa's llvmpipe on a machine without a GPU.
enum class GlBackend {
    osmesa, // OSMesa (libOSMesa): Debian 12's Mesa has it; Mesa 25.1 and later do not
    egl,    // EGL on Mesa's surfaceless platform, drawing into a framebuffer object (libEGL)
};

std::string_view gl_backend_name(GlBackend b);
std::optional<GlBackend> gl_backend_from_name(std::string_view name);
/// Whether this build has the back end (each is built when its headers are found, unless
/// VERLETBOX_OSMESA or VERLETBOX_EGL is OFF).
bool gl_backend_built(GlBackend b);
/// OSMesa when built, else EGL.
GlBackend default_gl_backend();

class FrameRenderer {
public:
    /// Frames of `scene` (copied) at its [render] size, or width × height when both are given.
    /// Throws std::runtime_error when the back end cannot give an OpenGL 3.3 core context.
    explicit FrameRenderer(const Scene& scene, GlBackend backend = default_gl_backend(), int width = 0, int height = 0);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// The world at its current state (a world made from this scene).
    Rgba8Image draw(const World& world);
    /// "EGL, OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string describe() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace vbx
