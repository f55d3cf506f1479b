#pragma once
// An off-screen OpenGL 3.3 core context: the one place that knows how GL gets a framebuffer.
// Back ends, one file each: OSMesa (gl_osmesa.cpp; Debian 12's Mesa 22.3 has it, Mesa 25.1
// removed it) and EGL surfaceless with a framebuffer object (gl_egl.cpp). Adding one: its file,
// its line in the build and its row in gl_context.cpp's table.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <verletbox/render.h> // GlBackend

#include "gl_api.h"

namespace vbx {

class GlContext {
public:
    virtual ~GlContext() = default;
    int width() const { return width_; }
    int height() const { return height_; }
    /// The GL functions of this context.
    const GlApi& gl() const { return gl_; }
    /// Finish all GL work and copy the colour buffer out as RGBA8, top row first.
    void read_rgba(std::vector<std::uint8_t>& out);
    /// "OSMesa, OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe": for logs and reports.
    std::string describe() const;

protected:
    GlContext(int width, int height, std::string_view name) : width_(width), height_(height), name_(name) {}
    /// Called by the back end once its context is current: loads the GL functions and makes the
    /// framebuffer every back end draws into, an RGBA8 renderbuffer. One render target for all
    /// back ends is what makes their frames byte-identical (a back end's own buffer may blend
    /// edge pixels 1/255 differently).
    void init(GetGlProc get);
    /// Called by the back end's destructor while its context is still current.
    void release();
    int width_, height_;
    std::string_view name_;
    GlApi gl_;

private:
    unsigned fbo_ = 0, colour_ = 0;
    std::vector<std::uint8_t> rows_;
};

/// A context of width × height pixels, made current on this thread. Throws
/// std::runtime_error when the back end is not built, its library cannot be loaded, or it
/// cannot give a 3.3 core context.
std::unique_ptr<GlContext> make_gl_context(GlBackend backend, int width, int height);

// The back ends (each defined in its own file, and only when built).
std::unique_ptr<GlContext> make_osmesa_context(int width, int height);
std::unique_ptr<GlContext> make_egl_context(int width, int height);

/// A shared library opened at run time (dlopen), closed with the object.
class SharedLibrary {
public:
    /// Tries each name in turn; throws std::runtime_error with dlerror()'s message if none opens.
    explicit SharedLibrary(std::span<const char* const> names);
    ~SharedLibrary();
    SharedLibrary(const SharedLibrary&) = delete;
    SharedLibrary& operator=(const SharedLibrary&) = delete;
    /// The symbol's address; throws when it is missing.
    template <class F>
    F symbol(const char* name) const {
        return reinterpret_cast<F>(raw_symbol(name));
    }

private:
    void* raw_symbol(const char* name) const;
    void* handle_ = nullptr;
    std::string name_;
};

} // namespace vbx
