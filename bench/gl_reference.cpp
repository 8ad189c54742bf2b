// shadelab_gl_reference: a yardstick for `shadelab bench`. Draws the same view of a scene with
// OpenGL 3.3 core (Mesa's llvmpipe when software rendering is forced) in the lecture's two
// smooth modes: Gouraud (the local model per vertex, colours interpolated) and Phong (normal
// and point interpolated, the local model per fragment). Each frame is timed as `shadelab
// bench` times one: the scene loaded once, one warm-up frame not counted, then draw + glFinish
// per frame, reported as median / min / max ms. Run it on one core, beside the rasterizer
// (one command line; LP_NUM_THREADS=0 makes llvmpipe draw on the calling thread, while =1 still
// hands each frame to one rasterizer thread and back):
//     LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0
//         xvfb-run -a -s "-screen 0 1024x1024x24"
//         build/default/bench/shadelab_gl_reference lessons/scenes/african_head.json
// Options: --mode gouraud|phong|both (default both), --frames N (default 60),
//          --screenshot FILE.png (the last frame; with both modes FILE_gouraud.png, ...).
// Left out, and said so when a scene has them: shadows, transparency, flat shading.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <SDL.h>
#include <SDL_opengl.h>
#include <CLI/CLI.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/image_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/normals.h"
#include "shadelab/raster.h"

using namespace shadelab;

namespace {

// --- OpenGL entry points beyond 1.1 -----------------------------------------------------------
// The 1.1 functions come from libOpenGL directly; everything newer is looked up through SDL
// once the context exists, so no loader library is needed (the app's ImGui backend carries
// its own, which is not ours to use).
#define SHADELAB_GL_FUNCTIONS(X)                                 \
    X(PFNGLCREATESHADERPROC, CreateShader)                       \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
    X(PFNGLDELETESHADERPROC, DeleteShader)                       \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
    X(PFNGLATTACHSHADERPROC, AttachShader)                       \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                             \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                           \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)               \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                           \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                           \
    X(PFNGLBUFFERDATAPROC, BufferData)                           \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)         \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)               \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)         \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)               \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)         \
    X(PFNGLGENQUERIESPROC, GenQueries)                           \
    X(PFNGLDELETEQUERIESPROC, DeleteQueries)                     \
    X(PFNGLBEGINQUERYPROC, BeginQuery)                           \
    X(PFNGLENDQUERYPROC, EndQuery)                               \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

struct Gl {
#define SHADELAB_GL_MEMBER(type, name) type name = nullptr;
    SHADELAB_GL_FUNCTIONS(SHADELAB_GL_MEMBER)
#undef SHADELAB_GL_MEMBER
};
Gl gl;

void load_gl() {
#define SHADELAB_GL_LOAD(type, name)                                     \
    gl.name = reinterpret_cast<type>(SDL_GL_GetProcAddress("gl" #name)); \
    if (!gl.name) throw std::runtime_error("OpenGL function gl" #name " is missing");
    SHADELAB_GL_FUNCTIONS(SHADELAB_GL_LOAD)
#undef SHADELAB_GL_LOAD
}

void check_gl(const char* where) {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        throw std::runtime_error(std::string(where) + ": OpenGL error " + std::to_string(e));
}

// --- The window and its context ---------------------------------------------------------------

// SDL, one hidden window and its GL 3.3 core context, released in reverse order.
class GlSession {
public:
    GlSession(int width, int height) {
        if (SDL_Init(SDL_INIT_VIDEO) != 0)
            throw std::runtime_error(std::string("SDL_Init: ") + SDL_GetError());
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
        // Hidden: nothing is ever shown; the frames go into a framebuffer object (below).
        window_ = SDL_CreateWindow("shadelab_gl_reference", SDL_WINDOWPOS_UNDEFINED,
                                   SDL_WINDOWPOS_UNDEFINED, width, height,
                                   SDL_WINDOW_OPENGL | SDL_WINDOW_HIDDEN);
        if (!window_) fail("SDL_CreateWindow");
        context_ = SDL_GL_CreateContext(window_);
        if (!context_) fail("SDL_GL_CreateContext (OpenGL 3.3 core)");
        load_gl();
    }
    ~GlSession() {
        if (context_) SDL_GL_DeleteContext(context_);
        if (window_) SDL_DestroyWindow(window_);
        SDL_Quit();
    }
    GlSession(const GlSession&) = delete;
    GlSession& operator=(const GlSession&) = delete;

private:
    [[noreturn]] void fail(const char* what) {
        const std::string message = std::string(what) + ": " + SDL_GetError();
        if (window_) SDL_DestroyWindow(window_);
        SDL_Quit();
        throw std::runtime_error(message);
    }
    SDL_Window* window_ = nullptr;
    SDL_GLContext context_ = nullptr;
};

// The frames are drawn into an RGBA8 + 24-bit depth framebuffer object of the image's size,
// never presented: `shadelab bench` does not display its image either, and a swap would add
// llvmpipe's copy to the X server to every frame.
struct Target {
    GLuint fbo = 0, color = 0, depth = 0;

    Target(int width, int height) {
        gl.GenRenderbuffers(1, &color);
        gl.BindRenderbuffer(GL_RENDERBUFFER, color);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        gl.GenRenderbuffers(1, &depth);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        gl.GenFramebuffers(1, &fbo);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("the RGBA8 + depth framebuffer is incomplete");
    }
    ~Target() {
        gl.DeleteFramebuffers(1, &fbo);
        gl.DeleteRenderbuffers(1, &color);
        gl.DeleteRenderbuffers(1, &depth);
    }
    Target(const Target&) = delete;
    Target& operator=(const Target&) = delete;
};

// --- Shaders ----------------------------------------------------------------------------------
// The local model of lighting.cpp in GLSL, per channel, for opaque materials:
//     L_d = K_d · L_p · max(cos θ, 0)       L_r = K_r · L_p · cos^n α (0 if cos α <= 0 or
//     L_c = fraction · (L_d + L_r) or a constant                    cos θ <= 0)
// The scene's lights are written into the source, one call per light, so a directional
// light costs no normalize per point, as in the rasterizer; their values stay uniforms.

// Does lighting depend on the surface point P? (The rasterizer's needs_surface_point, less
// the shadow maps this program does not draw.)
bool needs_surface_point(const Scene& scene) {
    if (scene.camera.projection == Projection::Perspective) return true;
    return std::any_of(scene.lights.begin(), scene.lights.end(),
                       [](const Light& l) { return l.type == LightType::Point; });
}

std::string lighting_source(const Scene& scene) {
    const std::size_t n = scene.lights.size();
    const bool schlick = std::any_of(scene.materials.begin(), scene.materials.end(),
                                     [](auto& m) { return m.specular == SpecularModel::Schlick; });
    std::string s;
    if (n > 0) {  // GLSL has no arrays of size 0
        const std::string size = "[" + std::to_string(n) + "]";
        s += "uniform vec3 u_light" + size + ";  // directional: L; point: its position\n";
        s += "uniform vec3 u_L_p" + size + ";\n";
    }
    s += R"(uniform vec3 u_eye;         // perspective: V = normalize(u_eye - P)
uniform vec3 u_toward_eye;  // orthographic: V, the same everywhere
uniform vec3 u_K_d;
uniform vec3 u_K_r;
uniform float u_n;
uniform float u_schlick;            // 1: Schlick's K_r(theta), 0: constant K_r
uniform float u_ambient_fraction;   // fraction mode: the fraction, else 0
uniform vec3 u_ambient_constant;    // constant mode: L_c, else 0

// One light's L_d and L_r added to the sums (lighting.cpp: light_terms).
void add_light(vec3 N, vec3 V, vec3 L, vec3 L_p, inout vec3 L_d, inout vec3 L_r) {
    float cos_theta = dot(N, L);
    vec3 R = 2.0 * cos_theta * N - L;
    float cos_alpha = dot(R, V);
    // pow is undefined for a negative base: the test comes first, as in specular_power.
    float cos_n_alpha = (cos_theta > 0.0 && cos_alpha > 0.0) ? pow(cos_alpha, u_n) : 0.0;
)";
    if (schlick)
        s += R"(    float c = 1.0 - clamp(cos_theta, 0.0, 1.0);
    vec3 K_r = u_K_r + (vec3(1.0) - u_K_r) * (u_schlick * c * c * c * c * c);
)";
    else
        s += "    vec3 K_r = u_K_r;\n";
    s += R"(    L_d += u_K_d * L_p * max(cos_theta, 0.0);
    L_r += K_r * L_p * cos_n_alpha;
}

// L_p' = L_d + L_r + L_c at point P with unit normal N.
vec3 surface_light(vec3 P, vec3 N) {
)";
    s += scene.camera.projection == Projection::Orthographic
             ? "    vec3 V = u_toward_eye;\n"
             : "    vec3 V = normalize(u_eye - P);\n";
    s += "    vec3 L_d = vec3(0.0), L_r = vec3(0.0);\n";
    for (std::size_t i = 0; i < n; ++i) {
        const std::string k = std::to_string(i);
        const std::string L = scene.lights[i].type == LightType::Directional
                                  ? "u_light[" + k + "]"
                                  : "normalize(u_light[" + k + "] - P)";
        s += "    add_light(N, V, " + L + ", u_L_p[" + k + "], L_d, L_r);\n";
    }
    // Of the two ambient terms one is zero (set_material): no branch per point.
    s += "    return L_d + L_r + (u_ambient_fraction * (L_d + L_r) + u_ambient_constant);\n}\n";
    return s;
}

// Every varying is `noperspective`: the rasterizer interpolates linearly in screen space, as
// the lecture's scanline formulas do (with an orthographic camera the two are the same).
std::string gouraud_vertex(const Scene& scene) {
    return "#version 330 core\n" + lighting_source(scene) + R"(
layout(location = 0) in vec3 a_P;
layout(location = 1) in vec3 a_N;
uniform mat4 u_view_proj;
noperspective out vec3 v_I;
void main() {
    gl_Position = u_view_proj * vec4(a_P, 1.0);
    v_I = surface_light(a_P, a_N);  // I_1, I_2, I_3: lit at the vertices
}
)";
}

const char* const kGouraudFragment = R"(#version 330 core
noperspective in vec3 v_I;
out vec4 o_color;
void main() {
    o_color = vec4(v_I, 1.0);  // RGBA8 clamps to [0, 1], as to_rgb8 does
}
)";

std::string phong_vertex(const Scene& scene) {
    std::string s = R"(#version 330 core
layout(location = 0) in vec3 a_P;
layout(location = 1) in vec3 a_N;
uniform mat4 u_view_proj;
noperspective out vec3 v_N;
)";
    if (needs_surface_point(scene)) s += "noperspective out vec3 v_P;\n";
    s += "void main() {\n    gl_Position = u_view_proj * vec4(a_P, 1.0);\n    v_N = a_N;\n";
    if (needs_surface_point(scene)) s += "    v_P = a_P;\n";
    return s + "}\n";
}

std::string phong_fragment(const Scene& scene) {
    const bool point = needs_surface_point(scene);
    std::string s = "#version 330 core\n" + lighting_source(scene) + R"(
noperspective in vec3 v_N;
)";
    if (point) s += "noperspective in vec3 v_P;\n";
    // The rasterizer falls back to the face normal where the interpolated normals cancel;
    // with no face normal at hand here, such a (measure-zero) pixel is left as it comes.
    s += R"(out vec4 o_color;
void main() {
    vec3 N = normalize(v_N);  // N_p, renormalised
)";
    s += point ? "    o_color = vec4(surface_light(v_P, N), 1.0);\n"
               : "    o_color = vec4(surface_light(vec3(0.0), N), 1.0);\n";
    return s + "}\n";
}

GLuint compile(GLenum stage, const std::string& source, const char* name) {
    const GLuint shader = gl.CreateShader(stage);
    const char* text = source.c_str();
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        gl.DeleteShader(shader);
        throw std::runtime_error(std::string(name) + " does not compile:\n" + log + "\n" + source);
    }
    return shader;
}

// A linked program and the locations of its uniforms (-1 for those the compiler dropped,
// which glUniform* ignores).
struct Program {
    GLuint id = 0;
    GLint view_proj = -1, eye = -1, toward_eye = -1, light = -1, L_p = -1;
    GLint K_d = -1, K_r = -1, n = -1, schlick = -1, ambient_fraction = -1, ambient_constant = -1;
};

Program link(const std::string& vertex, const std::string& fragment, const char* name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name);
    Program p;
    p.id = gl.CreateProgram();
    gl.AttachShader(p.id, vs);
    gl.AttachShader(p.id, fs);
    gl.LinkProgram(p.id);
    gl.DeleteShader(vs);  // flagged only: they live on while attached
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(p.id, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        gl.GetProgramInfoLog(p.id, sizeof log, nullptr, log);
        throw std::runtime_error(std::string(name) + " does not link:\n" + log);
    }
    auto at = [&](const char* u) { return gl.GetUniformLocation(p.id, u); };
    p.view_proj = at("u_view_proj");
    p.eye = at("u_eye");
    p.toward_eye = at("u_toward_eye");
    p.light = at("u_light");
    p.L_p = at("u_L_p");
    p.K_d = at("u_K_d");
    p.K_r = at("u_K_r");
    p.n = at("u_n");
    p.schlick = at("u_schlick");
    p.ambient_fraction = at("u_ambient_fraction");
    p.ambient_constant = at("u_ambient_constant");
    return p;
}

// --- The scene on the GPU side ----------------------------------------------------------------

// The camera exactly as raster.cpp's make_frame builds it: glm's lookAt and ortho or
// perspective, aspect from the image size, OpenGL's −1..1 depth range.
glm::mat4 view_projection(const Camera& c, int width, int height) {
    const float aspect = float(width) / float(height);
    glm::mat4 proj;
    if (c.projection == Projection::Orthographic) {
        const float h = c.ortho_height / 2.0f;
        proj = glm::ortho(-h * aspect, h * aspect, -h, h, c.near, c.far);
    } else {
        proj = glm::perspective(glm::radians(c.fov_y_degrees), aspect, c.near, c.far);
    }
    return proj * glm::lookAt(c.eye, c.target, c.up);
}

// The per-scene uniforms: camera and lights. Set once per program; they never change.
void set_scene_uniforms(const Program& p, const Scene& scene) {
    gl.UseProgram(p.id);
    const glm::mat4 vp = view_projection(scene.camera, scene.width, scene.height);
    gl.UniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(vp));
    gl.Uniform3fv(p.eye, 1, glm::value_ptr(scene.camera.eye));
    const glm::vec3 toward_eye = -glm::normalize(scene.camera.target - scene.camera.eye);
    gl.Uniform3fv(p.toward_eye, 1, glm::value_ptr(toward_eye));
    std::vector<glm::vec3> light, L_p;
    for (const Light& l : scene.lights) {
        // A directional light's L is the same at every point: the opposite of its travel.
        light.push_back(l.type == LightType::Directional ? -glm::normalize(l.direction)
                                                         : l.position);
        L_p.push_back(l.L_p);
    }
    if (!light.empty()) {
        gl.Uniform3fv(p.light, GLsizei(light.size()), glm::value_ptr(light[0]));
        gl.Uniform3fv(p.L_p, GLsizei(L_p.size()), glm::value_ptr(L_p[0]));
    }
}

void set_material(const Program& p, const Material& m) {
    gl.Uniform3fv(p.K_d, 1, glm::value_ptr(m.K_d));
    gl.Uniform3fv(p.K_r, 1, glm::value_ptr(m.K_r));
    gl.Uniform1f(p.n, m.n);
    gl.Uniform1f(p.schlick, m.specular == SpecularModel::Schlick ? 1.0f : 0.0f);
    const bool fraction = m.ambient == AmbientMode::Fraction;
    gl.Uniform1f(p.ambient_fraction, fraction ? m.ambient_fraction : 0.0f);
    const glm::vec3 constant = fraction ? glm::vec3(0.0f) : m.ambient_constant;
    gl.Uniform3fv(p.ambient_constant, 1, glm::value_ptr(constant));
}

// One object's mesh: interleaved position + unit vertex normal, and its triangles.
struct GpuMesh {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei index_count = 0;
    const Material* material = nullptr;
};

// Vertex normals are the project's own (average_vertex_normals, with the scene's weighting;
// explicit mesh normals pass through it normalised), computed once here. The rasterizer
// averages them again every frame, a small part of its time (see the report's note).
std::vector<GpuMesh> upload(const Scene& scene) {
    std::vector<GpuMesh> meshes;
    for (const Object& o : scene.objects) {
        if (o.mesh.triangles.empty()) continue;
        const NormalAveraging normals = average_vertex_normals(o.mesh, scene.normal_weighting);
        std::vector<float> vertices;
        vertices.reserve(o.mesh.positions.size() * 6);
        for (std::size_t i = 0; i < o.mesh.positions.size(); ++i) {
            const glm::vec3 P = o.mesh.positions[i], N = normals.vertices[i].unit;
            vertices.insert(vertices.end(), {P.x, P.y, P.z, N.x, N.y, N.z});
        }
        GpuMesh m;
        m.index_count = GLsizei(o.mesh.triangles.size() * 3);
        m.material = &scene.materials[o.material];
        gl.GenVertexArrays(1, &m.vao);
        gl.BindVertexArray(m.vao);
        gl.GenBuffers(1, &m.vbo);
        gl.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                      GL_STATIC_DRAW);
        gl.GenBuffers(1, &m.ebo);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);  // recorded in the VAO
        static_assert(sizeof(Triangle) == 3 * sizeof(std::uint32_t), "tightly packed indices");
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                      GLsizeiptr(o.mesh.triangles.size() * sizeof(Triangle)),
                      o.mesh.triangles.data(), GL_STATIC_DRAW);
        const GLsizei stride = 6 * sizeof(float);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                               reinterpret_cast<const void*>(3 * sizeof(float)));
        gl.EnableVertexAttribArray(1);
        meshes.push_back(m);
    }
    gl.BindVertexArray(0);
    check_gl("uploading the meshes");
    return meshes;
}

// --- Frames -----------------------------------------------------------------------------------

// One frame as `render` makes one: clear colour to the background and depth to far, then
// every object with the depth test (less, as the rasterizer's z_p < depth) and no culling
// (the rasterizer draws back faces too).
void draw_frame(const Scene& scene, const Program& p, const std::vector<GpuMesh>& meshes) {
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(p.id);
    for (const GpuMesh& m : meshes) {
        set_material(p, *m.material);
        gl.BindVertexArray(m.vao);
        glDrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
    }
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

// The framebuffer as a project Image (top row first) and so as the same PNG `shadelab render`
// writes: 8-bit values b become b/255, which to_rgb8 rounds back to b exactly.
void write_screenshot(const std::filesystem::path& file, int width, int height) {
    std::vector<std::uint8_t> rgb(std::size_t(width) * std::size_t(height) * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    check_gl("glReadPixels");
    Image image;
    image.width = width;
    image.height = height;
    image.color.resize(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = rgb.data() + std::size_t(height - 1 - y) * std::size_t(width) * 3;
        for (int x = 0; x < width; ++x)
            image.color[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
                glm::vec3(row[3 * x], row[3 * x + 1], row[3 * x + 2]) / 255.0f;
    }
    formats::write_png(file, image);
}

struct Args {
    std::string scene, mode = "both", screenshot;
    int frames = 60;
};

// The screenshot's name for one mode: as given, or with the mode before the extension when
// both modes run ("x.png" → "x_gouraud.png", "x_phong.png").
std::filesystem::path screenshot_name(const Args& a, const char* mode) {
    std::filesystem::path p(a.screenshot);
    if (a.mode != "both") return p;
    return p.parent_path() / (p.stem().string() + "_" + mode + p.extension().string());
}

void run(const Args& a) {
    const Scene scene = load_scene(a.scene);
    const bool shadows = std::any_of(scene.lights.begin(), scene.lights.end(),
                                     [](const Light& l) { return l.shadows; });
    const bool transparent =
        std::any_of(scene.objects.begin(), scene.objects.end(),
                    [&](const Object& o) { return scene.materials[o.material].transparent; });
    if (shadows)
        std::fprintf(stderr,
                     "note: shadows are not drawn here; compare with `shadelab bench "
                     "--no-shadows`\n");
    if (transparent) std::fprintf(stderr, "note: transparent materials are drawn opaque here\n");

    GlSession session(scene.width, scene.height);
    const char* threads = std::getenv("LP_NUM_THREADS");
    // The renderer string says whether this is llvmpipe at all; the video driver, whether SDL
    // found the X server or (with no display) fell back to its offscreen EGL driver.
    std::printf("OpenGL: %s, %s (LP_NUM_THREADS=%s; SDL video driver %s)\n",
                reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
                reinterpret_cast<const char*>(glGetString(GL_VERSION)),
                threads ? threads : "unset: llvmpipe uses every core", SDL_GetCurrentVideoDriver());
    const Target target(scene.width, scene.height);
    glViewport(0, 0, scene.width, scene.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const std::vector<GpuMesh> meshes = upload(scene);
    std::size_t triangles = 0;
    for (const GpuMesh& m : meshes) triangles += std::size_t(m.index_count / 3);

    struct Mode {
        const char* name;
        Program program;
    };
    std::vector<Mode> modes;
    if (a.mode != "phong")
        modes.push_back({"gouraud", link(gouraud_vertex(scene), kGouraudFragment, "gouraud")});
    if (a.mode != "gouraud")
        modes.push_back({"phong", link(phong_vertex(scene), phong_fragment(scene), "phong")});
    GLuint query = 0;
    gl.GenQueries(1, &query);

    using clock = std::chrono::steady_clock;
    for (const Mode& mode : modes) {
        set_scene_uniforms(mode.program, scene);
        check_gl("setting the uniforms");
        std::vector<double> ms;
        for (int f = -1; f < a.frames; ++f) {
            // Frame −1 is not timed: llvmpipe compiles its shader variants at the first draw.
            const auto start = clock::now();
            draw_frame(scene, mode.program, meshes);
            glFinish();  // the work is done, not just queued
            const double t =
                std::chrono::duration<double, std::milli>(clock::now() - start).count();
            if (f >= 0) ms.push_back(t);
        }
        // One more frame, untimed, counts the fragments that pass the depth test: the
        // rasterizer's "pixels written", a check that both draw the same view. (Kept out of
        // the timed frames, as an active query may select another llvmpipe shader variant.)
        GLuint64 samples = 0;
        gl.BeginQuery(GL_SAMPLES_PASSED, query);
        draw_frame(scene, mode.program, meshes);
        gl.EndQuery(GL_SAMPLES_PASSED);
        gl.GetQueryObjectui64v(query, GL_QUERY_RESULT, &samples);
        check_gl(mode.name);
        const double med = median(ms);
        std::printf("%s: %dx%d, %s shading, OpenGL, %d frames\n", a.scene.c_str(), scene.width,
                    scene.height, mode.name, a.frames);
        std::printf("  ms per frame: median %.3f  min %.3f  max %.3f\n", med,
                    *std::min_element(ms.begin(), ms.end()),
                    *std::max_element(ms.begin(), ms.end()));
        std::printf("  %zu triangles in; %llu fragments passed the depth test\n", triangles,
                    static_cast<unsigned long long>(samples));
        std::printf("  %.2f M triangles/s (median frame)\n", double(triangles) / med / 1e3);
        if (!a.screenshot.empty()) {
            const std::filesystem::path file = screenshot_name(a, mode.name);
            write_screenshot(file, scene.width, scene.height);
            std::printf("  last frame written to %s\n", file.string().c_str());
        }
    }
    gl.DeleteQueries(1, &query);
    for (const Mode& mode : modes) gl.DeleteProgram(mode.program.id);
    for (const GpuMesh& m : meshes) {
        gl.DeleteBuffers(1, &m.vbo);
        gl.DeleteBuffers(1, &m.ebo);
        gl.DeleteVertexArrays(1, &m.vao);
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"OpenGL reference timings beside `shadelab bench` (Mesa llvmpipe when forced)"};
    Args args;
    app.add_option("scene", args.scene, "Scene file (JSON)")->required();
    app.add_option("--mode", args.mode, "gouraud | phong | both (default both)")
        ->check(CLI::IsMember({"gouraud", "phong", "both"}));
    app.add_option("--frames", args.frames, "Frames to time per mode (default 60)")
        ->check(CLI::Range(1, 100000));
    app.add_option("--screenshot", args.screenshot, "Write the last frame as PNG");
    try {
        app.parse(argc, argv);
        run(args);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const InputError& e) {
        std::fprintf(stderr, "shadelab_gl_reference: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab_gl_reference: %s\n", e.what());
        return 2;
    }
    return 0;
}
