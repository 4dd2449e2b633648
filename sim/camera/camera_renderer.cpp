// OSMesa context, scene upload as a vertex buffer, per-frame culling to draw ranges, and the
// pinhole projection in GL terms; see camera_renderer.hpp.
#include "sim/camera/camera_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1  // buffer objects (GL 1.5) are exported by libOSMesa
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "sim/camera/llvmpipe_settings.hpp"

namespace ab {
namespace {

constexpr double kNear_m = 0.05;
constexpr double kFar_m = 40.0;
// Background where nothing is drawn (the store has no ceiling): dark grey.
constexpr float kClearRgb[3] = {0.2f, 0.2f, 0.25f};

OSMesaContext ctx(void* p) { return static_cast<OSMesaContext>(p); }

// Fills `vbo` with the vertices' positions, then their colours (the layout bindArrays expects).
void upload(unsigned vbo, const std::vector<float>& xyz, const std::vector<std::uint8_t>& rgba,
            GLenum usage) {
  const auto xyz_bytes = static_cast<GLsizeiptr>(xyz.size() * sizeof(float));
  const auto rgba_bytes = static_cast<GLsizeiptr>(rgba.size());
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, xyz_bytes + rgba_bytes, nullptr, usage);
  glBufferSubData(GL_ARRAY_BUFFER, 0, xyz_bytes, xyz.data());
  glBufferSubData(GL_ARRAY_BUFFER, xyz_bytes, rgba_bytes, rgba.data());
}

// Points GL's vertex and colour arrays at `vertices` vertices laid out as upload() lays them.
void bindArrays(unsigned vbo, std::size_t vertices) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0,
                 reinterpret_cast<const void*>(vertices * 3 * sizeof(float)));
}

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
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (stream_) glDeleteBuffers(1, &stream_);
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(ctx(context_));
}

void CameraRenderer::makeCurrent() {
  // A thread may hold several renderers (tests do); binding is skipped when this context is
  // current and already writes into buffer_ (render() hands buffers over, so the storage moves).
  if (OSMesaGetCurrentContext() == ctx(context_) && bound_ == buffer_.data()) return;
  if (!OSMesaMakeCurrent(ctx(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_))
    throw std::runtime_error("CameraRenderer: OSMesaMakeCurrent failed");
  bound_ = buffer_.data();
}

void CameraRenderer::release() {
  if (context_ && OSMesaGetCurrentContext() == ctx(context_))
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  bound_ = nullptr;
}

void CameraRenderer::loadScene(const World& world, const std::vector<Block>& blocks) {
  mesh_ = buildStoreMesh(world, blocks);
  makeCurrent();
  if (!vbo_) glGenBuffers(1, &vbo_);
  if (!stream_) glGenBuffers(1, &stream_);
  upload(vbo_, mesh_.xyz, mesh_.rgba, GL_STATIC_DRAW);  // GL copies the data
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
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
  drawParts(k, world_camera, proj * view);
  glFinish();  // OSMesa writes the whole finished image into buffer_ here
  out.width_px = width_px_;
  out.height_px = height_px_;
  // The frame takes the image's storage instead of a copy of it; the renderer keeps the frame's
  // old storage (sized on first use) and rebinds the context to it, so GL only ever writes into
  // memory the renderer owns. Every byte is overwritten by the next glFinish.
  out.rgba.swap(buffer_);
  buffer_.resize(out.rgba.size());
  makeCurrent();
}

void CameraRenderer::drawParts(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
                               const Eigen::Matrix4d& clip_from_world) {
  const std::size_t n = mesh_.vertices();
  parts_drawn_ = 0;
  if (n == 0) return;
  if (!culling_) {
    parts_drawn_ = mesh_.parts.size();
    bindArrays(vbo_, n);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(n));
    return;
  }
  parts_drawn_ = cullParts(mesh_.parts, k, world_camera, kNear_m, kFar_m, faces_, visible_);
  buildRunDraws(mesh_, visible_, clip_from_world, stream_xyz_, stream_rgba_, draws_);
  const std::size_t streamed = stream_xyz_.size() / 3;
  if (streamed > 0) upload(stream_, stream_xyz_, stream_rgba_, GL_STREAM_DRAW);
  unsigned bound = 0;
  for (const RunDraw& d : draws_) {
    const unsigned vbo = d.from_mesh ? vbo_ : stream_;
    if (vbo != bound) {
      bindArrays(vbo, d.from_mesh ? n : streamed);
      bound = vbo;
    }
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(d.first), static_cast<GLsizei>(d.count));
  }
}

}  // namespace ab
