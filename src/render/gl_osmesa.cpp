// The OSMesa back end. libOSMesa is loaded when the first context is made.
#include <cstring>
#include <stdexcept>

#include "gl_context.h" // first: GL's headers with their prototypes (gl_api.h)

#include <GL/osmesa.h>

namespace vbx {

namespace {

// The entry points used, loaded from libOSMesa.so.8 once per process (never unloaded: Mesa's
// threads may outlive a context).
struct OsMesa {
    decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs;
    decltype(&::OSMesaMakeCurrent) MakeCurrent;
    decltype(&::OSMesaPixelStore) PixelStore;
    decltype(&::OSMesaDestroyContext) DestroyContext;
    decltype(&::OSMesaGetProcAddress) GetProcAddress;

    static const OsMesa& get() {
        static const OsMesa api = [] {
            static const char* const names[] = {"libOSMesa.so.8", "libOSMesa.so"};
            static const SharedLibrary& lib = *new SharedLibrary(names); // kept to the end of the process
            return OsMesa{lib.symbol<decltype(&::OSMesaCreateContextAttribs)>("OSMesaCreateContextAttribs"),
                          lib.symbol<decltype(&::OSMesaMakeCurrent)>("OSMesaMakeCurrent"),
                          lib.symbol<decltype(&::OSMesaPixelStore)>("OSMesaPixelStore"),
                          lib.symbol<decltype(&::OSMesaDestroyContext)>("OSMesaDestroyContext"),
                          lib.symbol<decltype(&::OSMesaGetProcAddress)>("OSMesaGetProcAddress")};
        }();
        return api;
    }
};

GlProc osmesa_proc(const char* name) { return reinterpret_cast<GlProc>(OsMesa::get().GetProcAddress(name)); }

class OsMesaContext final : public GlContext {
public:
    // OSMesa needs a buffer of its own to make the context current; frames are drawn into the
    // shared framebuffer object instead (GlContext::init), so it is 1 × 1.
    OsMesaContext(int width, int height) : GlContext(width, height, "OSMesa"), buffer_(4) {
        const OsMesa& os = OsMesa::get();
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_STENCIL_BITS,
                               0,
                               OSMESA_ACCUM_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        ctx_ = os.CreateContextAttribs(attribs, nullptr);
        if (!ctx_) throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core context");
        if (!os.MakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
            os.DestroyContext(ctx_);
            throw std::runtime_error("OSMesa could not make its context current");
        }
        init(&osmesa_proc);
    }
    ~OsMesaContext() override {
        release();
        OsMesa::get().DestroyContext(ctx_);
    }

private:
    std::vector<std::uint8_t> buffer_;
    OSMesaContext ctx_ = nullptr;
};

} // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width, int height) {
    return std::make_unique<OsMesaContext>(width, height);
}

} // namespace vbx
