#include <cstring>
#include <stdexcept>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "gl_context.h"

namespace vbx {

namespace {

class OsMesaContext final : public GlContext {
public:
    OsMesaContext(int width, int height) : GlContext(width, height), buffer_(4u * width * height) {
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
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx_) throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core context");
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
            OSMesaDestroyContext(ctx_);
            throw std::runtime_error("OSMesa could not make its context current");
        }
        // Row 0 of the buffer is the top of the image, as in a PNG (OSMesa's default is y up).
        OSMesaPixelStore(OSMESA_Y_UP, 0);
    }
    ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

    void read_rgba(std::vector<std::uint8_t>& out) override {
        glFinish(); // llvmpipe renders in threads: wait for them before reading the buffer
        out.resize(buffer_.size());
        std::memcpy(out.data(), buffer_.data(), buffer_.size());
    }

    std::string describe() const override {
        const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        return std::string("OSMesa, OpenGL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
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
