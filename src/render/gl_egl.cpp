// The EGL back end: Mesa's surfaceless platform (no window system, no GPU needed: llvmpipe),
// drawing into the framebuffer object every back end draws into (GlContext::init). libEGL is loaded when
// the first context is made. Needs EGL_MESA_platform_surfaceless and EGL_KHR_surfaceless_context.
#include <cstring>
#include <stdexcept>
#include <string>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "gl_context.h"

namespace vbx {

namespace {

struct Egl {
    PFNEGLGETPROCADDRESSPROC GetProcAddress;
    PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT;
    decltype(&::eglInitialize) Initialize;
    decltype(&::eglBindAPI) BindAPI;
    decltype(&::eglChooseConfig) ChooseConfig;
    decltype(&::eglCreateContext) CreateContext;
    decltype(&::eglMakeCurrent) MakeCurrent;
    decltype(&::eglDestroyContext) DestroyContext;
    decltype(&::eglGetError) GetError;
    EGLDisplay display = EGL_NO_DISPLAY;

    // Loaded and initialised once per process; the display stays up to the end (Mesa's threads).
    static const Egl& get() {
        static const Egl api = [] {
            static const char* const names[] = {"libEGL.so.1", "libEGL.so"};
            static const SharedLibrary& lib = *new SharedLibrary(names);
            Egl e{};
            e.GetProcAddress = lib.symbol<PFNEGLGETPROCADDRESSPROC>("eglGetProcAddress");
            e.Initialize = lib.symbol<decltype(&::eglInitialize)>("eglInitialize");
            e.BindAPI = lib.symbol<decltype(&::eglBindAPI)>("eglBindAPI");
            e.ChooseConfig = lib.symbol<decltype(&::eglChooseConfig)>("eglChooseConfig");
            e.CreateContext = lib.symbol<decltype(&::eglCreateContext)>("eglCreateContext");
            e.MakeCurrent = lib.symbol<decltype(&::eglMakeCurrent)>("eglMakeCurrent");
            e.DestroyContext = lib.symbol<decltype(&::eglDestroyContext)>("eglDestroyContext");
            e.GetError = lib.symbol<decltype(&::eglGetError)>("eglGetError");
            e.GetPlatformDisplayEXT =
                reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(e.GetProcAddress("eglGetPlatformDisplayEXT"));
            if (!e.GetPlatformDisplayEXT) throw std::runtime_error("EGL has no eglGetPlatformDisplayEXT");
            e.display = e.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            EGLint major = 0, minor = 0;
            if (e.display == EGL_NO_DISPLAY || !e.Initialize(e.display, &major, &minor))
                throw std::runtime_error("EGL: no surfaceless display (EGL_MESA_platform_surfaceless)");
            if (!e.BindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL cannot bind desktop OpenGL");
            return e;
        }();
        return api;
    }
    std::string error(const char* what) const {
        return std::string("EGL: ") + what + " (error 0x" + hex(static_cast<unsigned>(GetError())) + ")";
    }
    static std::string hex(unsigned v) {
        char b[16];
        std::snprintf(b, sizeof b, "%04x", v);
        return b;
    }
};

GlProc egl_proc(const char* name) { return reinterpret_cast<GlProc>(Egl::get().GetProcAddress(name)); }

class EglContext final : public GlContext {
public:
    EglContext(int width, int height) : GlContext(width, height, "EGL") {
        const Egl& egl = Egl::get();
        const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                         EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!egl.ChooseConfig(egl.display, config_attribs, &config, 1, &count) || count < 1)
            throw std::runtime_error(egl.error("no config for desktop OpenGL"));
        const EGLint context_attribs[] = {
            EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        ctx_ = egl.CreateContext(egl.display, config, EGL_NO_CONTEXT, context_attribs);
        if (ctx_ == EGL_NO_CONTEXT) throw std::runtime_error(egl.error("could not create an OpenGL 3.3 core context"));
        if (!egl.MakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) {
            egl.DestroyContext(egl.display, ctx_);
            throw std::runtime_error(egl.error("could not make its context current without a surface"));
        }
        init(&egl_proc);
    }
    ~EglContext() override {
        release();
        const Egl& egl = Egl::get();
        egl.MakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        egl.DestroyContext(egl.display, ctx_);
    }

private:
    EGLContext ctx_ = EGL_NO_CONTEXT;
};

} // namespace

std::unique_ptr<GlContext> make_egl_context(int width, int height) {
    return std::make_unique<EglContext>(width, height);
}

} // namespace vbx
