#pragma once
// An off-screen OpenGL 3.3 core context: the one place that knows how GL gets a framebuffer.
// OSMesa is the back end on Debian 12 (Mesa 22.3); Mesa 25.1 removed OSMesa, and an EGL
// surfaceless back end (EGL_MESA_platform_surfaceless + FBO) can implement this interface.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vbx {

class GlContext {
public:
    virtual ~GlContext() = default;
    int width() const { return width_; }
    int height() const { return height_; }
    /// Finish all GL work and copy the colour buffer out as RGBA8, top row first.
    virtual void read_rgba(std::vector<std::uint8_t>& out) = 0;
    /// "OSMesa 22.3.6, OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe": for logs and reports.
    virtual std::string describe() const = 0;

protected:
    GlContext(int width, int height) : width_(width), height_(height) {}
    int width_, height_;
};

/// An OSMesa context of width × height pixels, made current on this thread. Throws
/// std::runtime_error when OSMesa cannot give a 3.3 core context.
std::unique_ptr<GlContext> make_osmesa_context(int width, int height);

} // namespace vbx
