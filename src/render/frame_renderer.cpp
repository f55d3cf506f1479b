// vbx::FrameRenderer (verletbox/render.h): a scene's Renderer and its frame description.
#include <verletbox/render.h>

#include "frame_draw.h"
#include "render_gl.h"

namespace vbx {

struct FrameRenderer::Impl {
    Scene scene;
    Renderer renderer;
    Impl(const Scene& s, GlBackend backend, int w, int h)
        : scene(s), renderer(w, h, s.width, s.height, s.render.value_or(RenderDef{}).background, backend) {}
};

namespace {
int pick(int asked, int from_scene) { return asked > 0 ? asked : from_scene; }
} // namespace

FrameRenderer::FrameRenderer(const Scene& scene, GlBackend backend, int width, int height) {
    const RenderDef rd = scene.render.value_or(RenderDef{});
    impl_ = std::make_unique<Impl>(scene, backend, pick(width, rd.width), pick(height, rd.height));
}

FrameRenderer::~FrameRenderer() = default;

Rgba8Image FrameRenderer::draw(const World& world) {
    Renderer& r = impl_->renderer;
    r.draw(frame_for_world(impl_->scene, world, 1.0 / r.scale()));
    Rgba8Image image{r.context().width(), r.context().height(), {}};
    r.read_rgba(image.rgba);
    return image;
}

std::string FrameRenderer::describe() const { return impl_->renderer.context().describe(); }

} // namespace vbx
