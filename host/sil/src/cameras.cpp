#include "turner/sil/cameras.hpp"

#include <EGL/egl.h>
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "turner/sil/mjcf.hpp"
#include "turner/sil/scene.hpp"

namespace turner::sil {
namespace {

constexpr const char* kEglHelp =
    ": offscreen rendering needs EGL with Mesa's software renderer; install the Debian packages "
    "libegl1 libegl-mesa0 libgl1-mesa-dri (./run does)";

[[noreturn]] void egl_failure(const char* step) {
  throw std::runtime_error(fmt::format("EGL: {} failed (error {:#x}){}", step, eglGetError(), kEglHelp));
}

const char* camera_name(CameraView view) {
  return view == CameraView::plate ? mjcf_names::kPlateCamera : mjcf_names::kTrayCamera;
}

}  // namespace

struct Cameras::Context {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext egl = EGL_NO_CONTEXT;
  mjvScene scene{};
  mjrContext render{};
  mjvOption options{};

  void make_current() const {
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl) != EGL_TRUE) egl_failure("eglMakeCurrent");
  }
};

Cameras::Cameras(const World& world) : context_(std::make_unique<Context>()) {
  // Without a window system, Mesa renders through its surfaceless platform.
  setenv("EGL_PLATFORM", "surfaceless", 0);
  Context& c = *context_;
  c.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (c.display == EGL_NO_DISPLAY) egl_failure("eglGetDisplay");
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(c.display, &major, &minor) != EGL_TRUE) egl_failure("eglInitialize");
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_STENCIL_SIZE,
                               8,
                               EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config{};
  EGLint configs = 0;
  if (eglChooseConfig(c.display, attributes, &config, 1, &configs) != EGL_TRUE || configs < 1) {
    egl_failure("eglChooseConfig (no 8-bit RGBA OpenGL configuration)");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) egl_failure("eglBindAPI(OpenGL)");
  c.egl = eglCreateContext(c.display, config, EGL_NO_CONTEXT, nullptr);
  if (c.egl == EGL_NO_CONTEXT) egl_failure("eglCreateContext");
  c.make_current();
  mjv_defaultScene(&c.scene);
  mjv_makeScene(world.model(), &c.scene, 2000);
  mjr_defaultContext(&c.render);
  mjr_makeContext(world.model(), &c.render, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &c.render);
  if (c.render.offWidth < kWidth || c.render.offHeight < kHeight) {
    throw std::runtime_error("MuJoCo's offscreen buffer is smaller than 640×480");
  }
  mjv_defaultOption(&c.options);
  for (mjtByte& group : c.options.sitegroup) group = 0;  // sites are markers, not things
}

Cameras::~Cameras() {
  Context& c = *context_;
  if (c.egl != EGL_NO_CONTEXT) {
    c.make_current();
    mjr_freeContext(&c.render);
    mjv_freeScene(&c.scene);
    eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(c.display, c.egl);
  }
}

vision::Image Cameras::capture(const World& world, CameraView view) { return render(world, view, nullptr); }

Cameras::Rgbd Cameras::capture_rgbd(const World& world, CameraView view) {
  Rgbd out;
  out.image = render(world, view, &out.depth_m);
  return out;
}

// The colour image; the depth too when asked for (reading and linearising it costs a pass
// over every pixel, which the plate camera's images do not need).
vision::Image Cameras::render(const World& world, CameraView view, std::vector<float>* depth_m) {
  Context& c = *context_;
  c.make_current();
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = mj_name2id(world.model(), mjOBJ_CAMERA, camera_name(view));
  mjv_updateScene(world.model(), world.data(), &c.options, nullptr, &camera, mjCAT_ALL, &c.scene);
  const mjrRect viewport{0, 0, kWidth, kHeight};
  mjr_render(viewport, &c.scene, &c.render);
  const auto pixels = static_cast<std::size_t>(kWidth) * kHeight;
  vision::Image image{kWidth, kHeight, std::vector<std::uint8_t>(pixels * 3)};
  std::vector<std::uint8_t> bottom_up(image.rgb.size());
  std::vector<float> z_buffer(depth_m != nullptr ? pixels : 0);
  mjr_readPixels(bottom_up.data(), depth_m != nullptr ? z_buffer.data() : nullptr, viewport, &c.render);
  if (depth_m != nullptr) depth_m->assign(pixels, 0.0f);
  // OpenGL's first row is the bottom one; its depth buffer holds 1/z mapped to [0, 1]
  // between MuJoCo's near and far planes.
  const mjModel* m = world.model();
  const double near = m->vis.map.znear * m->stat.extent;
  const double far = m->vis.map.zfar * m->stat.extent;
  const std::size_t row = static_cast<std::size_t>(kWidth) * 3;
  for (int y = 0; y < kHeight; ++y) {
    const auto from = static_cast<std::size_t>(kHeight - 1 - y);
    const auto to = static_cast<std::size_t>(y);
    std::copy_n(&bottom_up[from * row], row, &image.rgb[to * row]);
    if (depth_m == nullptr) continue;
    for (std::size_t x = 0; x < static_cast<std::size_t>(kWidth); ++x) {
      const double d = z_buffer[from * static_cast<std::size_t>(kWidth) + x];
      (*depth_m)[to * static_cast<std::size_t>(kWidth) + x] = static_cast<float>(near / (1.0 - d * (1.0 - near / far)));
    }
  }
  return image;
}

std::vector<Cameras::Point> Cameras::points(const World& world, CameraView view,
                                            const std::vector<float>& depth_m) const {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int id = mj_name2id(m, mjOBJ_CAMERA, camera_name(view));
  const double* p = d->cam_xpos + 3 * id;
  const double* r = d->cam_xmat + 9 * id;
  const double focal = 0.5 * kHeight / std::tan(0.5 * m->cam_fovy[id] * M_PI / 180.0);
  std::vector<Point> out(depth_m.size());
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      // The pixel's ray in camera coordinates at unit axial depth (the camera looks along −z),
      // turned into the world by the camera's axes (the columns of cam_xmat).
      const double cx = (u + 0.5 - 0.5 * kWidth) / focal;
      const double cy = -(v + 0.5 - 0.5 * kHeight) / focal;
      const std::size_t i = static_cast<std::size_t>(v) * kWidth + static_cast<std::size_t>(u);
      const double t = depth_m[i];
      out[i] = {static_cast<float>(p[0] + t * (r[0] * cx + r[1] * cy - r[2])),
                static_cast<float>(p[1] + t * (r[3] * cx + r[4] * cy - r[5])),
                static_cast<float>(p[2] + t * (r[6] * cx + r[7] * cy - r[8]))};
    }
  }
  return out;
}

vision::PixelPoint Cameras::project(const World& world, CameraView view, double x, double y, double z) const {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int id = mj_name2id(m, mjOBJ_CAMERA, camera_name(view));
  const double* p = d->cam_xpos + 3 * id;
  const double* r = d->cam_xmat + 9 * id;  // columns: camera x (right), y (up), z (backward)
  const double dx = x - p[0];
  const double dy = y - p[1];
  const double dz = z - p[2];
  const double cx = r[0] * dx + r[3] * dy + r[6] * dz;
  const double cy = r[1] * dx + r[4] * dy + r[7] * dz;
  const double cz = r[2] * dx + r[5] * dy + r[8] * dz;
  const double focal = 0.5 * kHeight / std::tan(0.5 * m->cam_fovy[id] * M_PI / 180.0);
  return {0.5 * kWidth + focal * cx / -cz, 0.5 * kHeight - focal * cy / -cz};
}

vision::Region Cameras::tray_region(const World& world) const {
  const double z = Tray::kSurfaceZ_m;
  const auto a =
      project(world, CameraView::tray, Tray::kCenterX_m + Tray::kHalfX_m, Tray::kCenterY_m + Tray::kHalfY_m, z);
  const auto b =
      project(world, CameraView::tray, Tray::kCenterX_m - Tray::kHalfX_m, Tray::kCenterY_m - Tray::kHalfY_m, z);
  return {static_cast<int>(std::ceil(std::min(a.u, b.u))), static_cast<int>(std::ceil(std::min(a.v, b.v))),
          static_cast<int>(std::floor(std::max(a.u, b.u))), static_cast<int>(std::floor(std::max(a.v, b.v)))};
}

}  // namespace turner::sil
