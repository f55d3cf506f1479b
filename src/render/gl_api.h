#pragma once
// The OpenGL functions the renderer calls, as one table filled from the current context's
// GetProcAddress. No library is linked for GL: the back end loads its own (libOSMesa, libEGL)
// when the first context is made, so commands that draw nothing never load Mesa
// (docs/architecture.md, start-up).
#define GL_GLEXT_PROTOTYPES // declarations only, for the types of the pointers below
#include <GL/gl.h>
#include <GL/glext.h>

namespace vbx {

// Every GL entry point used anywhere in src/render, without its "gl" prefix.
// clang-format off
#define VBX_GL_FUNCTIONS(X) \
    X(AttachShader) X(BindBuffer) X(BindFramebuffer) X(BindRenderbuffer) X(BindVertexArray) X(BlendFuncSeparate)     \
    X(BufferData) X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(CompileShader) X(CreateProgram)                 \
    X(CreateShader) X(DeleteBuffers) X(DeleteFramebuffers) X(DeleteProgram) X(DeleteRenderbuffers)                   \
    X(DeleteShader) X(DeleteVertexArrays) X(DrawArrays) X(DrawArraysInstanced) X(Enable)                             \
    X(EnableVertexAttribArray) X(Finish) X(FramebufferRenderbuffer) X(GenBuffers) X(GenFramebuffers)                 \
    X(GenRenderbuffers) X(GenVertexArrays) X(GetProgramiv) X(GetShaderInfoLog) X(GetShaderiv) X(GetString)           \
    X(GetUniformLocation) X(LinkProgram) X(PixelStorei) X(ReadPixels) X(RenderbufferStorage) X(ShaderSource)         \
    X(Uniform1f) X(Uniform2f) X(UseProgram) X(VertexAttribDivisor) X(VertexAttribPointer) X(Viewport)
// clang-format on

struct GlApi {
#define VBX_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
    VBX_GL_FUNCTIONS(VBX_GL_MEMBER)
#undef VBX_GL_MEMBER
};

using GlProc = void (*)();
using GetGlProc = GlProc (*)(const char* name);

/// Every entry of the table from `get`; throws std::runtime_error naming the first missing one.
GlApi load_gl_api(GetGlProc get, const char* backend);

} // namespace vbx
