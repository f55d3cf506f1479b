#pragma once
// Drawing a frame with OpenGL 3.3 core: circles as instanced quads whose fragment shader
// measures the distance to the centre (a one-pixel anti-aliased edge), lines for springs, rods
// and anchors. The world window keeps its aspect ratio in the image, y up.
#include <cstdint>
#include <memory>
#include <vector>

#include "gl_context.h"

namespace vbx {

/// A circle to draw, in world units. `ring` marks static circles: dark fill, light rim.
struct DrawCircle {
    float x, y, r;
    std::uint8_t rgba[4];
    float ring;
};

struct DrawLine {
    float x0, y0, x1, y1;
    std::uint8_t rgba[4];
};

struct FrameDraw {
    std::vector<DrawLine> lines;
    std::vector<DrawCircle> circles;
};

class Renderer {
public:
    /// An image of width × height pixels showing the world window [0, world_w] × [0, world_h].
    Renderer(int width, int height, double world_w, double world_h, std::uint32_t background_rgb,
             GlBackend backend = default_gl_backend());
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Draw the frame (GL work is queued; read_rgba waits for it).
    void draw(const FrameDraw& frame);
    /// RGBA8, top row first.
    void read_rgba(std::vector<std::uint8_t>& out) { ctx_->read_rgba(out); }
    const GlContext& context() const { return *ctx_; }
    /// Pixels per metre, and where the world's origin lands (pixels from the bottom left).
    double scale() const { return scale_; }
    double offset_x() const { return off_x_; }
    double offset_y() const { return off_y_; }

private:
    std::unique_ptr<GlContext> ctx_;
    double scale_, off_x_, off_y_;
    float background_[3];
    unsigned circle_prog_ = 0, line_prog_ = 0, vao_circles_ = 0, vao_lines_ = 0;
    unsigned quad_vbo_ = 0, circle_vbo_ = 0, line_vbo_ = 0;
};

} // namespace vbx
