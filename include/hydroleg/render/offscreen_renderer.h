// Draws a Scene into an off-screen OSMesa (software OpenGL) context: no display, no GPU.
// Fixed-function OpenGL with two lights; the camera matrices are Scene's own (scene.h), so the
// pixels agree with projectToPixel(). Edges are smoothed by rendering `supersample`× larger and
// averaging down. Every OSMesa or OpenGL failure is a RenderError saying what failed.
#pragma once

#include "hydroleg/render/image.h"
#include "hydroleg/render/scene.h"

#include <memory>
#include <stdexcept>
#include <vector>

namespace hydroleg {

class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class OffscreenRenderer {
public:
    OffscreenRenderer(int width, int height, int supersample = 2);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    RgbImage render(const Scene& scene);

private:
    struct Context;
    int width_, height_, ss_;
    std::unique_ptr<Context> ctx_;
};

}  // namespace hydroleg
