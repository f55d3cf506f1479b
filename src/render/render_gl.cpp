#include "render_gl.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gl_api.h"
#include "gl_context.h"

namespace vbx {

namespace {

// Vertex: a unit quad corner, grown to the circle's radius plus one pixel of margin, in pixels.
constexpr const char* kCircleVs = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec3 circle;   // centre (world), radius (world)
layout(location = 2) in vec4 color;
layout(location = 3) in float ring;
uniform float scale;                   // pixels per metre
uniform vec2 offset;                   // world origin, pixels
uniform vec2 viewport;                 // pixels
out vec2 local;                        // pixels from the centre
flat out float radius_px;
flat out vec4 fill;
flat out float is_ring;
void main() {
    radius_px = circle.z * scale;
    local = corner * (radius_px + 1.0);
    vec2 p = circle.xy * scale + offset + local;
    gl_Position = vec4(p / viewport * 2.0 - 1.0, 0.0, 1.0);
    fill = color;
    is_ring = ring;
}
)";

// Fragment: coverage from the signed distance to the edge, over one pixel.
constexpr const char* kCircleFs = R"(#version 330 core
in vec2 local;
flat in float radius_px;
flat in vec4 fill;
flat in float is_ring;
out vec4 frag;
void main() {
    float d = length(local);
    float cover = clamp(radius_px - d + 0.5, 0.0, 1.0);
    if (cover <= 0.0) discard;
    vec3 c = fill.rgb;
    if (is_ring > 0.0) {
        float rim = clamp(1.25 - abs(d - max(radius_px - 1.25, 0.0)), 0.0, 1.0);
        c = mix(0.45 * c, vec3(0.9), rim);
    }
    frag = vec4(c, fill.a * cover);
}
)";

constexpr const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec2 pos;
layout(location = 1) in vec4 color;
uniform float scale;
uniform vec2 offset;
uniform vec2 viewport;
out vec4 vcolor;
void main() {
    gl_Position = vec4((pos * scale + offset) / viewport * 2.0 - 1.0, 0.0, 1.0);
    vcolor = color;
}
)";

constexpr const char* kLineFs = R"(#version 330 core
in vec4 vcolor;
out vec4 frag;
void main() { frag = vcolor; }
)";

GLuint compile(const GlApi& gl, GLenum type, const char* src) {
    const GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("GL shader does not compile: ") + log);
    }
    return s;
}

GLuint program(const GlApi& gl, const char* vs, const char* fs) {
    const GLuint p = gl.CreateProgram(), v = compile(gl, GL_VERTEX_SHADER, vs), f = compile(gl, GL_FRAGMENT_SHADER, fs);
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("GL program does not link");
    return p;
}

void set_view(const GlApi& gl, GLuint prog, double scale, double ox, double oy, int w, int h) {
    gl.UseProgram(prog);
    gl.Uniform1f(gl.GetUniformLocation(prog, "scale"), static_cast<float>(scale));
    gl.Uniform2f(gl.GetUniformLocation(prog, "offset"), static_cast<float>(ox), static_cast<float>(oy));
    gl.Uniform2f(gl.GetUniformLocation(prog, "viewport"), static_cast<float>(w), static_cast<float>(h));
}

} // namespace

Renderer::Renderer(int width, int height, double world_w, double world_h, std::uint32_t background_rgb,
                   GlBackend backend)
    : ctx_(make_gl_context(backend, width, height)) {
    const GlApi& gl = ctx_->gl();
    // Keep the world's aspect ratio: the window fills the image in one direction, centred.
    scale_ = std::min(width / world_w, height / world_h);
    off_x_ = 0.5 * (width - scale_ * world_w);
    off_y_ = 0.5 * (height - scale_ * world_h);
    background_[0] = static_cast<float>((background_rgb >> 16) & 0xff) / 255.0f;
    background_[1] = static_cast<float>((background_rgb >> 8) & 0xff) / 255.0f;
    background_[2] = static_cast<float>(background_rgb & 0xff) / 255.0f;

    circle_prog_ = program(gl, kCircleVs, kCircleFs);
    line_prog_ = program(gl, kLineVs, kLineFs);
    set_view(gl, circle_prog_, scale_, off_x_, off_y_, width, height);
    set_view(gl, line_prog_, scale_, off_x_, off_y_, width, height);

    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1}; // a triangle strip
    gl.GenVertexArrays(1, &vao_circles_);
    gl.BindVertexArray(vao_circles_);
    gl.GenBuffers(1, &quad_vbo_);
    gl.BindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl.GenBuffers(1, &circle_vbo_);
    gl.BindBuffer(GL_ARRAY_BUFFER, circle_vbo_);
    const auto stride = static_cast<GLsizei>(sizeof(DrawCircle));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DrawCircle, x)));
    gl.VertexAttribDivisor(1, 1);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                           reinterpret_cast<void*>(offsetof(DrawCircle, rgba)));
    gl.VertexAttribDivisor(2, 1);
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DrawCircle, ring)));
    gl.VertexAttribDivisor(3, 1);

    gl.GenVertexArrays(1, &vao_lines_);
    gl.BindVertexArray(vao_lines_);
    gl.GenBuffers(1, &line_vbo_);
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    // A DrawLine is two vertices of (x, y) each followed by the same colour: lay them out as
    // x0 y0 x1 y1 rgba, read with a stride per vertex of 8 bytes of position and a shared colour.
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 12, nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 12, reinterpret_cast<void*>(8));

    gl.Viewport(0, 0, width, height);
    gl.Enable(GL_BLEND);
    // Colour: "over" (an edge pixel is the circle's colour mixed with what is under it). Alpha:
    // kept at the background's 1, so every frame is opaque and looks the same over any backdrop.
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

Renderer::~Renderer() {
    const GlApi& gl = ctx_->gl();
    gl.DeleteBuffers(1, &quad_vbo_);
    gl.DeleteBuffers(1, &circle_vbo_);
    gl.DeleteBuffers(1, &line_vbo_);
    gl.DeleteVertexArrays(1, &vao_circles_);
    gl.DeleteVertexArrays(1, &vao_lines_);
    gl.DeleteProgram(circle_prog_);
    gl.DeleteProgram(line_prog_);
}

void Renderer::draw(const FrameDraw& frame) {
    const GlApi& gl = ctx_->gl();
    gl.ClearColor(background_[0], background_[1], background_[2], 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    if (!frame.lines.empty()) {
        // Two vertices per line, each (x, y, rgba): 12 bytes.
        struct Vertex {
            float x, y;
            std::uint8_t rgba[4];
        };
        std::vector<Vertex> v;
        v.reserve(2 * frame.lines.size());
        for (const DrawLine& l : frame.lines) {
            v.push_back({l.x0, l.y0, {l.rgba[0], l.rgba[1], l.rgba[2], l.rgba[3]}});
            v.push_back({l.x1, l.y1, {l.rgba[0], l.rgba[1], l.rgba[2], l.rgba[3]}});
        }
        gl.UseProgram(line_prog_);
        gl.BindVertexArray(vao_lines_);
        gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo_);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
        gl.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(v.size()));
    }
    if (!frame.circles.empty()) {
        gl.UseProgram(circle_prog_);
        gl.BindVertexArray(vao_circles_);
        gl.BindBuffer(GL_ARRAY_BUFFER, circle_vbo_);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(frame.circles.size() * sizeof(DrawCircle)),
                      frame.circles.data(), GL_STREAM_DRAW);
        gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(frame.circles.size()));
    }
}

} // namespace vbx
