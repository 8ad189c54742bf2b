// The window's Gpu in OpenGL, and the frame's clear, read-back and finish (gpu_opengl.h).
#include "gpu_opengl.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>  // WebGL 2 (app_web.cpp)
#else
#include <SDL_opengl.h>
#endif

namespace shadelab::app::gl {

TextureId OpenGlGpu::create_texture(int w, int h, const std::uint8_t* rgb) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // pixels stay pixels
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    resize_texture(t, w, h, rgb);
    return t;
}

void OpenGlGpu::resize_texture(TextureId t, int w, int h, const std::uint8_t* rgb) {
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
}

void OpenGlGpu::update_texture(TextureId t, int y0, int w, int rows, const std::uint8_t* rgb) {
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, w, rows, GL_RGB, GL_UNSIGNED_BYTE, rgb);
}

void clear_frame(int w, int h, bool player) {
    glViewport(0, 0, w, h);
    // ImGui's dark WindowBg (15, 15, 15) at alpha 240/255 over (20, 20, 26): (15, 15, 16).
    if (player)
        glClearColor(15.0f / 255.0f, 15.0f / 255.0f, 16.0f / 255.0f, 1.0f);
    else
        glClearColor(0.08f, 0.08f, 0.10f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

std::vector<std::uint8_t> read_frame(int w, int h) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return rgba;
}

void finish() {
    glFinish();
}

}  // namespace shadelab::app::gl
