// The choice of GL back end (the one table of them), and what every back end shares: loading
// its library at run time and the GL function table.
#include "gl_context.h"

#include <dlfcn.h>

#include <array>
#include <cstring>
#include <stdexcept>

namespace vbx {

namespace {
struct BackendRow {
    GlBackend backend;
    std::string_view name;
    std::unique_ptr<GlContext> (*make)(int width, int height); // null: not built
};

constexpr std::array<BackendRow, 2> kBackends{{
#ifdef VERLETBOX_HAVE_OSMESA
    {GlBackend::osmesa, "osmesa", &make_osmesa_context},
#else
    {GlBackend::osmesa, "osmesa", nullptr},
#endif
#ifdef VERLETBOX_HAVE_EGL
    {GlBackend::egl, "egl", &make_egl_context},
#else
    {GlBackend::egl, "egl", nullptr},
#endif
}};

const BackendRow& row(GlBackend b) {
    for (const BackendRow& r : kBackends)
        if (r.backend == b) return r;
    return kBackends[0];
}
} // namespace

std::string_view gl_backend_name(GlBackend b) { return row(b).name; }

std::optional<GlBackend> gl_backend_from_name(std::string_view name) {
    for (const BackendRow& r : kBackends)
        if (r.name == name) return r.backend;
    return std::nullopt;
}

bool gl_backend_built(GlBackend b) { return row(b).make != nullptr; }

GlBackend default_gl_backend() { return gl_backend_built(GlBackend::osmesa) ? GlBackend::osmesa : GlBackend::egl; }

std::unique_ptr<GlContext> make_gl_context(GlBackend backend, int width, int height) {
    const BackendRow& r = row(backend);
    if (!r.make) throw std::runtime_error("this build of verletbox has no " + std::string(r.name) + " back end");
    return r.make(width, height);
}

std::string GlContext::describe() const {
    const auto* version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    return std::string(name_) + ", OpenGL " + (version ? version : "?") + ", " + (renderer ? renderer : "?");
}

void GlContext::init(GetGlProc get) {
    gl_ = load_gl_api(get, std::string(name_).c_str());
    gl_.GenFramebuffers(1, &fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.GenRenderbuffers(1, &colour_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, colour_);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error(std::string(name_) + ": the RGBA8 framebuffer object is not complete");
}

void GlContext::release() {
    if (!gl_.DeleteFramebuffers) return;
    gl_.DeleteRenderbuffers(1, &colour_);
    gl_.DeleteFramebuffers(1, &fbo_);
}

void GlContext::read_rgba(std::vector<std::uint8_t>& out) {
    const auto row = static_cast<std::size_t>(4 * width_);
    rows_.resize(row * static_cast<std::size_t>(height_));
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows_.data()); // waits for the GL work
    // GL's row 0 is the bottom of the image; a PNG's is the top.
    out.resize(rows_.size());
    for (int y = 0; y < height_; ++y)
        std::memcpy(out.data() + row * static_cast<std::size_t>(y),
                    rows_.data() + row * static_cast<std::size_t>(height_ - 1 - y), row);
}

GlApi load_gl_api(GetGlProc get, const char* backend) {
    GlApi api;
#define VBX_GL_LOAD(name)                                                                                              \
    api.name = reinterpret_cast<decltype(api.name)>(get("gl" #name));                                                  \
    if (!api.name) throw std::runtime_error(std::string(backend) + " has no gl" #name);
    VBX_GL_FUNCTIONS(VBX_GL_LOAD)
#undef VBX_GL_LOAD
    return api;
}

SharedLibrary::SharedLibrary(std::span<const char* const> names) {
    std::string errors;
    for (const char* n : names) {
        if ((handle_ = dlopen(n, RTLD_NOW | RTLD_LOCAL))) {
            name_ = n;
            return;
        }
        errors += std::string(errors.empty() ? "" : "; ") + dlerror();
    }
    throw std::runtime_error("cannot load " + std::string(names.empty() ? "?" : names[0]) + ": " + errors);
}

SharedLibrary::~SharedLibrary() {
    if (handle_) dlclose(handle_);
}

void* SharedLibrary::raw_symbol(const char* name) const {
    void* p = dlsym(handle_, name);
    if (!p) throw std::runtime_error(name_ + " has no " + name);
    return p;
}

} // namespace vbx
