// OSMesa context, scene upload as a display list, and the pinhole projection in GL terms; see
// camera_renderer.hpp.
#include "core/camera/camera_renderer.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "core/camera/llvmpipe_settings.hpp"
#include "core/camera/scene_mesh.hpp"

namespace ab {
namespace {

constexpr double kNear_m = 0.05;
constexpr double kFar_m = 40.0;
// Background where nothing is drawn (the store has no ceiling): dark grey.
constexpr float kClearRgb[3] = {0.2f, 0.2f, 0.25f};

OSMesaContext ctx(void* p) { return static_cast<OSMesaContext>(p); }

}  // namespace

CameraRenderer::CameraRenderer(int width_px, int height_px)
    : width_px_(width_px), height_px_(height_px) {
  if (const std::string problem = llvmpipeSettingsProblem(); !problem.empty())
    throw std::runtime_error("CameraRenderer: " + problem +
                             " (call ab::applyLlvmpipeSettings() at program start)");
  if (width_px <= 0 || height_px <= 0)
    throw std::invalid_argument("CameraRenderer: image size must be positive");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_) throw std::runtime_error("CameraRenderer: OSMesaCreateContextAttribs failed");
  buffer_.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  makeCurrent();
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top image row
  glViewport(0, 0, width_px, height_px);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);  // every solid is closed, so back faces never show
  glCullFace(GL_BACK);
  glShadeModel(GL_FLAT);  // one exact colour per face (lighting is baked into the mesh)
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);  // alpha carries block ids and must be written as is
  glClearColor(kClearRgb[0], kClearRgb[1], kClearRgb[2], 0.0f);
}

CameraRenderer::~CameraRenderer() {
  if (!context_) return;
  makeCurrent();
  if (list_) glDeleteLists(list_, 1);
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(ctx(context_));
}

void CameraRenderer::makeCurrent() {
  // A thread may hold several renderers (tests do); binding is cheap when already current.
  if (OSMesaGetCurrentContext() == ctx(context_)) return;
  if (!OSMesaMakeCurrent(ctx(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_))
    throw std::runtime_error("CameraRenderer: OSMesaMakeCurrent failed");
}

void CameraRenderer::loadScene(const World& world, const std::vector<Block>& blocks) {
  const SceneMesh mesh = buildStoreMesh(world, blocks);
  makeCurrent();
  if (list_) glDeleteLists(list_, 1);
  list_ = glGenLists(1);
  // The arrays are read when the list is compiled: the mesh may go away afterwards.
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.xyz.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, mesh.rgba.data());
  glNewList(list_, GL_COMPILE);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.vertices()));
  glEndList();
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void CameraRenderer::render(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
                            RenderedFrame& out) {
  if (k.width_px != width_px_ || k.height_px != height_px_)
    throw std::invalid_argument("CameraRenderer::render: intrinsics do not match the size");
  makeCurrent();
  // The pinhole model as a GL projection. GL's eye frame is the optical frame with y and z
  // flipped; window x = u, window y = height - v (OSMESA_Y_UP = 0 stores the top row first).
  const double w = width_px_, h = height_px_, n = kNear_m, f = kFar_m;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 2.0 * k.f_px / w;
  proj(0, 2) = 1.0 - 2.0 * k.cx_px / w;
  proj(1, 1) = 2.0 * k.f_px / h;
  proj(1, 2) = 2.0 * k.cy_px / h - 1.0;
  proj(2, 2) = -(f + n) / (f - n);
  proj(2, 3) = -2.0 * f * n / (f - n);
  proj(3, 2) = -1.0;
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1.0;
  flip(2, 2) = -1.0;
  const Eigen::Matrix4d view = flip * world_camera.inverse().matrix();
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(proj.data());  // Eigen is column-major, as GL expects
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (list_) glCallList(list_);
  glFinish();
  out.width_px = width_px_;
  out.height_px = height_px_;
  out.rgba = buffer_;
}

}  // namespace ab
