#include "render_gl.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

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

GLuint compile(GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("GL shader does not compile: ") + log);
    }
    return s;
}

GLuint program(const char* vs, const char* fs) {
    const GLuint p = glCreateProgram(), v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("GL program does not link");
    return p;
}

void set_view(GLuint prog, double scale, double ox, double oy, int w, int h) {
    glUseProgram(prog);
    glUniform1f(glGetUniformLocation(prog, "scale"), static_cast<float>(scale));
    glUniform2f(glGetUniformLocation(prog, "offset"), static_cast<float>(ox), static_cast<float>(oy));
    glUniform2f(glGetUniformLocation(prog, "viewport"), static_cast<float>(w), static_cast<float>(h));
}

} // namespace

Renderer::Renderer(int width, int height, double world_w, double world_h, std::uint32_t background_rgb)
    : ctx_(make_osmesa_context(width, height)) {
    // Keep the world's aspect ratio: the window fills the image in one direction, centred.
    scale_ = std::min(width / world_w, height / world_h);
    off_x_ = 0.5 * (width - scale_ * world_w);
    off_y_ = 0.5 * (height - scale_ * world_h);
    background_[0] = static_cast<float>((background_rgb >> 16) & 0xff) / 255.0f;
    background_[1] = static_cast<float>((background_rgb >> 8) & 0xff) / 255.0f;
    background_[2] = static_cast<float>(background_rgb & 0xff) / 255.0f;

    circle_prog_ = program(kCircleVs, kCircleFs);
    line_prog_ = program(kLineVs, kLineFs);
    set_view(circle_prog_, scale_, off_x_, off_y_, width, height);
    set_view(line_prog_, scale_, off_x_, off_y_, width, height);

    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1}; // a triangle strip
    glGenVertexArrays(1, &vao_circles_);
    glBindVertexArray(vao_circles_);
    glGenBuffers(1, &quad_vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glGenBuffers(1, &circle_vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, circle_vbo_);
    const auto stride = static_cast<GLsizei>(sizeof(DrawCircle));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DrawCircle, x)));
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(DrawCircle, rgba)));
    glVertexAttribDivisor(2, 1);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DrawCircle, ring)));
    glVertexAttribDivisor(3, 1);

    glGenVertexArrays(1, &vao_lines_);
    glBindVertexArray(vao_lines_);
    glGenBuffers(1, &line_vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    // A DrawLine is two vertices of (x, y) each followed by the same colour: lay them out as
    // x0 y0 x1 y1 rgba, read with a stride per vertex of 8 bytes of position and a shared colour.
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 12, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 12, reinterpret_cast<void*>(8));

    glViewport(0, 0, width, height);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

Renderer::~Renderer() {
    glDeleteBuffers(1, &quad_vbo_);
    glDeleteBuffers(1, &circle_vbo_);
    glDeleteBuffers(1, &line_vbo_);
    glDeleteVertexArrays(1, &vao_circles_);
    glDeleteVertexArrays(1, &vao_lines_);
    glDeleteProgram(circle_prog_);
    glDeleteProgram(line_prog_);
}

void Renderer::draw(const FrameDraw& frame) {
    glClearColor(background_[0], background_[1], background_[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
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
        glUseProgram(line_prog_);
        glBindVertexArray(vao_lines_);
        glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(v.size()));
    }
    if (!frame.circles.empty()) {
        glUseProgram(circle_prog_);
        glBindVertexArray(vao_circles_);
        glBindBuffer(GL_ARRAY_BUFFER, circle_vbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(frame.circles.size() * sizeof(DrawCircle)),
                     frame.circles.data(), GL_STREAM_DRAW);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(frame.circles.size()));
    }
}

} // namespace vbx
