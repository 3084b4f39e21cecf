#include "hydroleg/render/offscreen_renderer.h"

#include <GL/osmesa.h>  // declarations and constants only: the library is opened on first use
#include <GL/gl.h>
#include <dlfcn.h>

#include <cmath>
#include <string>
#include <type_traits>

namespace hydroleg {

struct OffscreenRenderer::Context {
    OSMesaContext gl = nullptr;
    std::vector<unsigned char> rgba;  ///< the colour buffer OSMesa renders into
};

namespace {

/// The OpenGL and OSMesa functions the renderer calls, from libOSMesa opened on first use: Mesa
/// links LLVM, whose loading costs ~60 ms at every process start (a bare program linked with
/// -lOSMesa: 0.06 s against 0.00 s), a cost every run without frames — sweeps, plans, tuning —
/// used to pay. Only the headers' declarations are used here; nothing links against Mesa.
struct GlApi {
    decltype(&::glBegin) Begin = nullptr;
    decltype(&::glBlendFunc) BlendFunc = nullptr;
    decltype(&::glClear) Clear = nullptr;
    decltype(&::glClearColor) ClearColor = nullptr;
    decltype(&::glColor4f) Color4f = nullptr;
    decltype(&::glColorMaterial) ColorMaterial = nullptr;
    decltype(&::glDepthMask) DepthMask = nullptr;
    decltype(&::glDisable) Disable = nullptr;
    decltype(&::glEnable) Enable = nullptr;
    decltype(&::glEnd) End = nullptr;
    decltype(&::glFinish) Finish = nullptr;
    decltype(&::glGetError) GetError = nullptr;
    decltype(&::glLightModelfv) LightModelfv = nullptr;
    decltype(&::glLightModeli) LightModeli = nullptr;
    decltype(&::glLightfv) Lightfv = nullptr;
    decltype(&::glLineWidth) LineWidth = nullptr;
    decltype(&::glLoadMatrixd) LoadMatrixd = nullptr;
    decltype(&::glMatrixMode) MatrixMode = nullptr;
    decltype(&::glMultMatrixd) MultMatrixd = nullptr;
    decltype(&::glNormal3d) Normal3d = nullptr;
    decltype(&::glPolygonOffset) PolygonOffset = nullptr;
    decltype(&::glPopMatrix) PopMatrix = nullptr;
    decltype(&::glPushMatrix) PushMatrix = nullptr;
    decltype(&::glScaled) Scaled = nullptr;
    decltype(&::glShadeModel) ShadeModel = nullptr;
    decltype(&::glTranslated) Translated = nullptr;
    decltype(&::glVertex3d) Vertex3d = nullptr;
    decltype(&::glViewport) Viewport = nullptr;
    decltype(&::OSMesaCreateContextExt) OSMesaCreateContextExt = nullptr;
    decltype(&::OSMesaDestroyContext) OSMesaDestroyContext = nullptr;
    decltype(&::OSMesaMakeCurrent) OSMesaMakeCurrent = nullptr;
    decltype(&::OSMesaPixelStore) OSMesaPixelStore = nullptr;
};

const GlApi& api() {
    static const GlApi table = [] {
        void* lib = nullptr;
        for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
            if ((lib = ::dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
        if (!lib)
            throw RenderError("OSMesa: cannot load libOSMesa.so.8 (" + std::string(::dlerror()) +
                              "); install libosmesa6, or run without frames (--no-render)");
        GlApi a;
        auto load = [lib](auto& fn, const char* symbol) {
            fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(::dlsym(lib, symbol));
            if (!fn) throw RenderError(std::string("OSMesa: libOSMesa has no ") + symbol);
        };
    load(a.Begin, "glBegin");
    load(a.BlendFunc, "glBlendFunc");
    load(a.Clear, "glClear");
    load(a.ClearColor, "glClearColor");
    load(a.Color4f, "glColor4f");
    load(a.ColorMaterial, "glColorMaterial");
    load(a.DepthMask, "glDepthMask");
    load(a.Disable, "glDisable");
    load(a.Enable, "glEnable");
    load(a.End, "glEnd");
    load(a.Finish, "glFinish");
    load(a.GetError, "glGetError");
    load(a.LightModelfv, "glLightModelfv");
    load(a.LightModeli, "glLightModeli");
    load(a.Lightfv, "glLightfv");
    load(a.LineWidth, "glLineWidth");
    load(a.LoadMatrixd, "glLoadMatrixd");
    load(a.MatrixMode, "glMatrixMode");
    load(a.MultMatrixd, "glMultMatrixd");
    load(a.Normal3d, "glNormal3d");
    load(a.PolygonOffset, "glPolygonOffset");
    load(a.PopMatrix, "glPopMatrix");
    load(a.PushMatrix, "glPushMatrix");
    load(a.Scaled, "glScaled");
    load(a.ShadeModel, "glShadeModel");
    load(a.Translated, "glTranslated");
    load(a.Vertex3d, "glVertex3d");
    load(a.Viewport, "glViewport");
    load(a.OSMesaCreateContextExt, "OSMesaCreateContextExt");
    load(a.OSMesaDestroyContext, "OSMesaDestroyContext");
    load(a.OSMesaMakeCurrent, "OSMesaMakeCurrent");
    load(a.OSMesaPixelStore, "OSMesaPixelStore");
        return a;  // the library stays loaded for the process
    }();
    return table;
}

constexpr int kSegments = 24;  // cylinder, cone and sphere tessellation

void color(const Rgb& c, float alpha = 1.0f) { api().Color4f(c.r, c.g, c.b, alpha); }
void vertex(const Eigen::Vector3d& p) { api().Vertex3d(p.x(), p.y(), p.z()); }
void normal(const Eigen::Vector3d& n) { api().Normal3d(n.x(), n.y(), n.z()); }

void pushPose(const Eigen::Isometry3d& pose) {
    api().PushMatrix();
    const Eigen::Matrix4d m = pose.matrix();
    api().MultMatrixd(m.data());  // Eigen is column-major, as OpenGL expects
}

void drawBox(const SceneBox& b) {
    pushPose(b.pose);
    api().Scaled(b.half.x(), b.half.y(), b.half.z());
    color(b.color);
    api().Begin(GL_QUADS);
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign = -1; sign <= 1; sign += 2) {
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[axis] = sign;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            normal(n);
            const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            for (int k = 0; k < 4; ++k) {
                const int kk = sign > 0 ? k : 3 - k;  // counter-clockwise seen from outside
                Eigen::Vector3d p = n;
                p[u] = corners[kk][0];
                p[v] = corners[kk][1];
                vertex(p);
            }
        }
    }
    api().End();
    api().PopMatrix();
}

/// Side and caps of a cylinder (radius r0 at z = 0 narrowing to r1 at z = h) in local z.
void drawFrustum(double r0, double r1, double h, bool cap0, bool cap1) {
    const double slope = (r0 - r1) / h;
    api().Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= kSegments; ++i) {
        const double a = 2 * M_PI * i / kSegments, c = std::cos(a), s = std::sin(a);
        normal(Eigen::Vector3d(c, s, slope).normalized());
        api().Vertex3d(r1 * c, r1 * s, h);
        api().Vertex3d(r0 * c, r0 * s, 0);
    }
    api().End();
    for (int end = 0; end < 2; ++end) {
        const bool top = end == 1;
        if ((top && !cap1) || (!top && !cap0)) continue;
        const double r = top ? r1 : r0;
        if (r <= 0) continue;
        api().Begin(GL_TRIANGLE_FAN);
        normal(Eigen::Vector3d(0, 0, top ? 1 : -1));
        api().Vertex3d(0, 0, top ? h : 0);
        for (int i = 0; i <= kSegments; ++i) {
            const double a = 2 * M_PI * (top ? i : kSegments - i) / kSegments;
            api().Vertex3d(r * std::cos(a), r * std::sin(a), top ? h : 0);
        }
        api().End();
    }
}

void drawCylinder(const SceneCylinder& c) {
    pushPose(c.pose);
    api().Translated(0, 0, -c.half_length);
    color(c.color);
    drawFrustum(c.radius, c.radius, 2 * c.half_length, true, true);
    api().PopMatrix();
}

void drawSphere(const SceneSphere& s) {
    api().PushMatrix();
    api().Translated(s.center.x(), s.center.y(), s.center.z());
    api().Scaled(s.radius, s.radius, s.radius);
    color(s.color);
    const int stacks = kSegments / 2;
    for (int i = 0; i < stacks; ++i) {
        const double p0 = M_PI * (double(i) / stacks - 0.5), p1 = M_PI * (double(i + 1) / stacks - 0.5);
        api().Begin(GL_QUAD_STRIP);
        for (int j = 0; j <= kSegments; ++j) {
            const double a = 2 * M_PI * j / kSegments;
            for (double p : {p1, p0}) {
                const Eigen::Vector3d n(std::cos(p) * std::cos(a), std::cos(p) * std::sin(a), std::sin(p));
                normal(n);
                vertex(n);
            }
        }
        api().End();
    }
    api().PopMatrix();
}

void drawArrow(const SceneArrow& a) {
    const Eigen::Vector3d d = a.head - a.tail;
    const double len = d.norm();
    if (len < 1e-6) return;
    const Eigen::Vector3d z = d / len;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
    pose.translation() = a.tail;
    const double head = std::min(0.35 * len, 6.0 * a.radius);
    pushPose(pose);
    color(a.color);
    drawFrustum(a.radius, a.radius, len - head, true, false);
    api().Translated(0, 0, len - head);
    drawFrustum(2.2 * a.radius, 0.0, head, true, false);
    api().PopMatrix();
}

void drawGround(const Scene& sc) {
    const double h = sc.ground_half_size_m, step = sc.grid_spacing_m;
    const double cx = step * std::round(sc.ground_center.x() / step);
    const double cy = step * std::round(sc.ground_center.y() / step);
    api().Enable(GL_POLYGON_OFFSET_FILL);
    api().PolygonOffset(1.0f, 1.0f);  // the grid and overlays drawn on the plane stay in front
    color({0.80f, 0.79f, 0.75f});
    api().Begin(GL_QUADS);
    normal(Eigen::Vector3d::UnitZ());
    api().Vertex3d(cx - h, cy - h, 0);
    api().Vertex3d(cx + h, cy - h, 0);
    api().Vertex3d(cx + h, cy + h, 0);
    api().Vertex3d(cx - h, cy + h, 0);
    api().End();
    api().Disable(GL_POLYGON_OFFSET_FILL);
    api().Disable(GL_LIGHTING);
    api().Begin(GL_LINES);
    const int n = static_cast<int>(std::floor(h / step));
    for (int i = -n; i <= n; ++i) {
        const bool major = i % 5 == 0;
        color(major ? Rgb{0.55f, 0.55f, 0.52f} : Rgb{0.68f, 0.68f, 0.65f});
        const double x = cx + i * step, y = cy + i * step;
        api().Vertex3d(x, cy - h, 0);
        api().Vertex3d(x, cy + h, 0);
        api().Vertex3d(cx - h, y, 0);
        api().Vertex3d(cx + h, y, 0);
    }
    api().End();
    api().Enable(GL_LIGHTING);
}

void drawPolygons(const SceneLayer& sc) {
    if (sc.polygons.empty()) return;
    api().Disable(GL_LIGHTING);
    api().Enable(GL_BLEND);
    api().BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    api().DepthMask(GL_FALSE);
    for (const auto& p : sc.polygons) {
        color(p.color, p.opacity);
        api().Begin(GL_POLYGON);
        for (const auto& v : p.points) vertex(v);
        api().End();
        color(p.color, 1.0f);
        api().Begin(GL_LINE_LOOP);
        for (const auto& v : p.points) vertex(v);
        api().End();
    }
    api().DepthMask(GL_TRUE);
    api().Disable(GL_BLEND);
    api().Enable(GL_LIGHTING);
}

void drawLayer(const SceneLayer& layer) {
    drawPolygons(layer);  // translucent and without depth writes: what follows draws over it
    for (const auto& b : layer.boxes) drawBox(b);
    for (const auto& c : layer.cylinders) drawCylinder(c);
    for (const auto& s : layer.spheres) drawSphere(s);
    for (const auto& a : layer.arrows) drawArrow(a);
    api().Disable(GL_LIGHTING);
    api().Begin(GL_LINES);
    for (const auto& l : layer.lines) {
        color(l.color);
        vertex(l.a);
        vertex(l.b);
    }
    api().End();
    api().Enable(GL_LIGHTING);
}

std::string glErrorName(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "GL error " + std::to_string(e);
    }
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(int width, int height, int supersample)
    : width_(width), height_(height), ss_(supersample), ctx_(std::make_unique<Context>()) {
    if (width <= 0 || height <= 0 || supersample < 1 || supersample > 4)
        throw RenderError("renderer: bad image size " + std::to_string(width) + " x " +
                          std::to_string(height) + " (supersample " + std::to_string(supersample) + ")");
    ctx_->gl = api().OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx_->gl)
        throw RenderError("OSMesa: cannot create an off-screen OpenGL context (is libosmesa6 installed?)");
    ctx_->rgba.assign(static_cast<size_t>(width * ss_) * height * ss_ * 4, 0);
}

OffscreenRenderer::~OffscreenRenderer() {
    if (ctx_ && ctx_->gl) api().OSMesaDestroyContext(ctx_->gl);
}

RgbImage OffscreenRenderer::render(const Scene& sc) {
    const int W = width_ * ss_, H = height_ * ss_;
    if (!api().OSMesaMakeCurrent(ctx_->gl, ctx_->rgba.data(), GL_UNSIGNED_BYTE, W, H))
        throw RenderError("OSMesa: cannot bind the " + std::to_string(W) + " x " +
                          std::to_string(H) + " frame buffer");
    api().OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 is the top row, as in PNG
    api().Viewport(0, 0, W, H);
    api().ClearColor(sc.background.r, sc.background.g, sc.background.b, 1);
    api().Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    api().Enable(GL_DEPTH_TEST);
    api().Enable(GL_CULL_FACE);
    api().Enable(GL_NORMALIZE);
    api().ShadeModel(GL_SMOOTH);
    api().LineWidth(static_cast<float>(ss_));

    api().MatrixMode(GL_PROJECTION);
    const Eigen::Matrix4d P = sc.camera.projection(double(width_) / height_);
    api().LoadMatrixd(P.data());
    api().MatrixMode(GL_MODELVIEW);
    const Eigen::Matrix4d V = sc.camera.view();
    api().LoadMatrixd(V.data());

    // A key light from above and behind the camera's right, a dim fill from the other side;
    // positions set under the view matrix, so they are fixed in the world.
    api().Enable(GL_LIGHTING);
    api().LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    const GLfloat ambient[] = {0.30f, 0.30f, 0.32f, 1}, key[] = {0.75f, 0.74f, 0.70f, 1},
                  fill[] = {0.25f, 0.27f, 0.32f, 1};
    const GLfloat key_dir[] = {0.35f, -0.45f, 1.0f, 0}, fill_dir[] = {-0.6f, 0.5f, 0.4f, 0};
    api().LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    api().Enable(GL_LIGHT0);
    api().Lightfv(GL_LIGHT0, GL_DIFFUSE, key);
    api().Lightfv(GL_LIGHT0, GL_POSITION, key_dir);
    api().Enable(GL_LIGHT1);
    api().Lightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    api().Lightfv(GL_LIGHT1, GL_POSITION, fill_dir);
    api().Enable(GL_COLOR_MATERIAL);
    api().ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

    if (sc.ground) drawGround(sc);
    drawLayer(sc.world);
    api().Clear(GL_DEPTH_BUFFER_BIT);  // the overlay is drawn over everything, still shaded
    drawLayer(sc.overlay);
    api().Finish();
    if (const GLenum e = api().GetError(); e != GL_NO_ERROR)
        throw RenderError("OpenGL: " + glErrorName(e) + " while drawing the frame");

    // Average each ss × ss block of the RGBA buffer into one RGB pixel.
    RgbImage img(width_, height_);
    const int n = ss_ * ss_;
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            int sum[3] = {0, 0, 0};
            for (int dy = 0; dy < ss_; ++dy)
                for (int dx = 0; dx < ss_; ++dx) {
                    const unsigned char* p =
                        &ctx_->rgba[(static_cast<size_t>(y * ss_ + dy) * W + x * ss_ + dx) * 4];
                    sum[0] += p[0];
                    sum[1] += p[1];
                    sum[2] += p[2];
                }
            unsigned char* q = img.at(x, y);
            for (int c = 0; c < 3; ++c) q[c] = static_cast<unsigned char>((sum[c] + n / 2) / n);
        }
    return img;
}

}  // namespace hydroleg
