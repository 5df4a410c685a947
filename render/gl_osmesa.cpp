// OSMesa GL backend: fixed-function lighting, unit shapes in display lists, multisample FBO.
#define GL_GLEXT_PROTOTYPES 1
#include "render/gl_osmesa.h"
#include "render/media_module.h"

#include <malloc.h>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace battswarm {
namespace {

// Level of detail: segments around cylinders, discs and spheres, picked per primitive from its
// radius on screen (px); a robot 10 px across needs few, a close-up in the follow view many.
constexpr int kLods = 3;
constexpr int kLodSegments[kLods] = {8, 16, 32};
constexpr double kLodMaxPx[kLods - 1] = {8.0, 24.0};

// A unit shape: positions, normals, a per-vertex alpha factor (soft disc rim) and triangles.
struct Mesh {
  std::vector<Eigen::Vector3f> p, n;
  std::vector<float> a;
  std::vector<uint32_t> idx;
  uint32_t vertex(const Eigen::Vector3f& pos, const Eigen::Vector3f& nrm, float alpha = 1.0f) {
    p.push_back(pos);
    n.push_back(nrm);
    a.push_back(alpha);
    return uint32_t(p.size() - 1);
  }
  // Adds a triangle wound counter-clockwise as seen from the side its normals point to, so
  // back-face culling works whatever order the builder below lists the corners in.
  void tri(uint32_t i, uint32_t j, uint32_t k) {
    const Eigen::Vector3f f = (p[j] - p[i]).cross(p[k] - p[i]);
    if (f.dot(n[i] + n[j] + n[k]) < 0) std::swap(j, k);
    idx.insert(idx.end(), {i, j, k});
  }
};

float ring_c(int i, int n) { return float(std::cos(2.0 * std::numbers::pi * i / n)); }
float ring_s(int i, int n) { return float(std::sin(2.0 * std::numbers::pi * i / n)); }

// `hidden`: Face bits left out.
Mesh unit_box(uint8_t hidden = 0) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {-1.0f, 1.0f}) {
      if (axis == 2 && sign < 0) continue;  // no bottom face: no camera looks from below the floor
      if (hidden & (axis == 2 ? kFaceTop : 1 << (2 * axis + (sign > 0)))) continue;
      Eigen::Vector3f n = Eigen::Vector3f::Zero(), u = n, v = n;
      n[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      uint32_t c[4];
      const float k[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int q = 0; q < 4; ++q) c[q] = m.vertex(0.5f * (n + k[q][0] * u + k[q][1] * v), n);
      m.tri(c[0], c[1], c[2]);
      m.tri(c[0], c[2], c[3]);
    }
  return m;
}

// Side and top cap (unless `open`); no bottom cap: every cylinder in the scene stands on something.
Mesh unit_cylinder(int segments, bool open = false) {
  Mesh m;
  for (int i = 0; i <= segments; ++i) {
    const Eigen::Vector3f n(ring_c(i, segments), ring_s(i, segments), 0);
    m.vertex({n.x(), n.y(), 0.5f}, n);
    m.vertex({n.x(), n.y(), -0.5f}, n);
  }
  for (uint32_t i = 0; i < uint32_t(segments); ++i) {
    m.tri(2 * i, 2 * i + 1, 2 * i + 2);
    m.tri(2 * i + 1, 2 * i + 3, 2 * i + 2);
  }
  if (open) return m;
  const Eigen::Vector3f up(0, 0, 1);
  const uint32_t c = m.vertex({0, 0, 0.5f}, up);
  const uint32_t first = uint32_t(m.p.size());
  for (int i = 0; i < segments; ++i) m.vertex({ring_c(i, segments), ring_s(i, segments), 0.5f}, up);
  for (uint32_t i = 0; i < uint32_t(segments); ++i)
    m.tri(c, first + i, first + (i + 1) % uint32_t(segments));
  return m;
}

// Flat disc facing +z; `soft` fades alpha from the centre to 0 at the rim in rings.
Mesh unit_disc(bool soft, int segments) {
  Mesh m;
  const Eigen::Vector3f up(0, 0, 1);
  const std::vector<float> radius = soft ? std::vector<float>{0.0f, 0.6f, 1.0f}
                                         : std::vector<float>{0.0f, 1.0f};
  const std::vector<float> alpha = soft ? std::vector<float>{1.0f, 0.6f, 0.0f}
                                        : std::vector<float>{1.0f, 1.0f};
  const uint32_t c = m.vertex({0, 0, 0}, up, alpha[0]);
  uint32_t prev = 0;
  for (size_t k = 1; k < radius.size(); ++k) {
    const uint32_t first = uint32_t(m.p.size());
    for (int i = 0; i < segments; ++i)
      m.vertex({radius[k] * ring_c(i, segments), radius[k] * ring_s(i, segments), 0}, up, alpha[k]);
    for (uint32_t i = 0; i < uint32_t(segments); ++i) {
      const uint32_t j = (i + 1) % uint32_t(segments);
      if (k == 1) {
        m.tri(c, first + i, first + j);
      } else {
        m.tri(prev + i, first + i, first + j);
        m.tri(prev + i, first + j, prev + j);
      }
    }
    prev = first;
  }
  return m;
}

Mesh unit_sphere(int segments) {
  Mesh m;
  const int stacks = 10;
  for (int j = 0; j <= stacks; ++j) {
    const double a = std::numbers::pi * (double(j) / stacks - 0.5);
    for (int i = 0; i <= segments; ++i) {
      const Eigen::Vector3f n(float(std::cos(a)) * ring_c(i, segments), float(std::cos(a)) * ring_s(i, segments),
                              float(std::sin(a)));
      m.vertex(n, n);
    }
  }
  const uint32_t row = uint32_t(segments + 1);
  for (uint32_t j = 0; j < uint32_t(stacks); ++j)
    for (uint32_t i = 0; i < uint32_t(segments); ++i) {
      const uint32_t a = j * row + i, b = a + row;
      if (j > 0) m.tri(a, a + 1, b + 1);
      if (j + 1 < uint32_t(stacks)) m.tri(a, b + 1, b);
    }
  return m;
}

// Interleaved vertex as the fixed-function pipeline reads it from client arrays.
struct Vertex {
  float p[3];
  float n[3];
  uint8_t c[4];
};
static_assert(sizeof(Vertex) == 28);

struct Batch {
  std::vector<Vertex> v;
  std::vector<uint32_t> idx;
  void clear() { v.clear(); idx.clear(); }
  void add(const Mesh& m, const Primitive& prim) {
    const Eigen::Matrix3f R = prim.pose.linear().cast<float>();
    const Eigen::Vector3f s = prim.size.cast<float>();
    const bool flat = prim.shape == Shape::Disc || prim.shape == Shape::SoftDisc;
    const Eigen::Matrix3f M = R * Eigen::Vector3f(s.x(), s.y(), flat ? 1.0f : s.z()).asDiagonal();
    const Eigen::Vector3f t = prim.pose.translation().cast<float>();
    uint8_t rgb[3];
    for (int k = 0; k < 3; ++k) rgb[k] = uint8_t(std::lround(255.0f * std::clamp(prim.color[k], 0.0f, 1.0f)));
    const float alpha = std::clamp(prim.color[3], 0.0f, 1.0f);
    const uint8_t opaque = uint8_t(std::lround(255.0f * alpha));  // a vertex whose factor is 1: most
    const uint32_t base = uint32_t(v.size());
    for (size_t i = 0; i < m.p.size(); ++i) {
      // unit shapes scale equally in x and y, or have axis-aligned normals: R n stays a normal
      const Eigen::Vector3f p = M * m.p[i] + t, n = R * m.n[i];
      const uint8_t a = m.a[i] == 1.0f ? opaque : uint8_t(std::lround(255.0f * alpha * m.a[i]));
      v.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {rgb[0], rgb[1], rgb[2], a}});
    }
    for (uint32_t k : m.idx) idx.push_back(base + k);
  }
  // Uploads into buffers that persist across frames (growing when needed): a new client-array
  // upload per frame costs llvmpipe fresh allocations and page faults.
  GLuint vbo = 0, ibo = 0;
  size_t vbo_cap = 0, ibo_cap = 0;  // bytes
  void draw() {
    if (idx.empty()) return;
    if (!vbo) {
      glGenBuffers(1, &vbo);
      glGenBuffers(1, &ibo);
    }
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    const size_t vb = v.size() * sizeof(Vertex), ib = idx.size() * sizeof(uint32_t);
    if (vb > vbo_cap) glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vbo_cap = vb + vb / 2), nullptr, GL_DYNAMIC_DRAW);
    if (ib > ibo_cap) glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(ibo_cap = ib + ib / 2), nullptr, GL_DYNAMIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(vb), v.data());
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, GLsizeiptr(ib), idx.data());
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, p)));
    glNormalPointer(GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, n)));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, c)));
    glDrawRangeElements(GL_TRIANGLES, 0, GLuint(v.size() - 1), GLsizei(idx.size()), GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  }
  void release() {
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
    vbo = ibo = 0;
  }
};

}  // namespace

// The renderer behind GlRenderer (render/gl_osmesa.h documents the calls).
class OsmesaRenderer final : public GlDevice {
 public:
  OsmesaRenderer(int width, int height, int msaa, Antialias aa);
  ~OsmesaRenderer() override;
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  void render(const Scene& scene, cv::Mat& out) override;
  void set_cache_static(bool on) override { cache_static_ = on; }
  bool last_frame_cached() const override { return last_cached_; }
  void set_draw_hidden_faces(bool on) override { draw_hidden_ = on; }
  int samples() const override { return samples_; }
  double supersample() const override { return supersample_; }
  const std::string& gl_renderer() const override { return gl_renderer_; }

 private:
  enum class Part : uint8_t { All, Static, Dynamic };
  struct StaticKey {
    Eigen::Matrix4d view, projection;
    Eigen::Vector3f background;
    std::vector<Light> lights;
    std::vector<Primitive> prims;
    bool operator==(const StaticKey& o) const;
  };
  struct Cached {
    StaticKey key;
    cv::Mat bgr;  // the static part alone, final size, BGR, top row first
  };
  void make_current();
  void draw(const Scene& scene, Part part);
  void read_back();
  // Widens spans_ by the primitive's box on screen; false when part of it is behind the eye.
  bool cover(const Eigen::Matrix4d& pv, const Primitive& p);
  const Cached* cached_for(const Scene& scene);
  // raw_ (as read back) -> out: downsampled, laid over bg when given, BGR, top row first
  void resolve_into(const cv::Mat* bg, cv::Mat& out);

  bool cache_static_ = true, last_cached_ = false, draw_hidden_ = false;
  // Over a cached frame: per band of kBand output rows, the columns [first, second) the moving
  // part can touch; only these are read back and resolved (empty when first >= second).
  static constexpr int kBand = 16;
  std::vector<std::pair<int, int>> spans_;
  bool banded_ = false;  // spans_ hold for the last draw (else: the whole frame)
  StaticKey key_;                  // this frame's, filled in place
  std::vector<StaticKey> seen_;    // static parts seen once, not yet cached (newest last)
  std::vector<Cached> cached_;     // up to 4, one per panel of a comparison

  int width_, height_;
  int samples_ = 0;
  double supersample_ = 1.0;
  int ss_w_, ss_h_;  // px, the drawn (supersampled) frame
  void* ctx_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> osmesa_buffer_;
  unsigned draw_fbo_ = 0, resolve_fbo_ = 0;
  unsigned rb_[3] = {0, 0, 0};  // colour, depth, resolve colour
  struct Batches;
  std::unique_ptr<Batches> batches_;  // per-frame vertex arrays, reused (no per-frame allocation)
  std::string gl_renderer_;
  cv::Mat raw_, small_;  // read-back RGBA (bottom-up, supersampled), downsampled (msaa 2)
};

struct OsmesaRenderer::Batches {
  Mesh box[32];  // by the Face bits left out; built when first wanted
  Mesh cylinder[kLods], open_cylinder[kLods], disc[kLods], soft_disc[kLods], sphere[kLods];
  Batch lit, unlit, translucent, depth;  // depth: static occluders under a cached frame
  Batches() {
    for (int l = 0; l < kLods; ++l) {
      cylinder[l] = unit_cylinder(kLodSegments[l]);
      open_cylinder[l] = unit_cylinder(kLodSegments[l], true);
      disc[l] = unit_disc(false, kLodSegments[l]);
      soft_disc[l] = unit_disc(true, kLodSegments[l]);
      sphere[l] = unit_sphere(kLodSegments[l]);
    }
  }
  const Mesh& mesh(Shape s, int lod, uint8_t hidden) {
    switch (s) {
      case Shape::Box: {
        Mesh& b = box[hidden & 31];
        if (b.p.empty()) b = unit_box(hidden & 31);
        return b;
      }
      case Shape::Cylinder: return hidden & kFaceTop ? open_cylinder[lod] : cylinder[lod];
      case Shape::Disc: return disc[lod];
      case Shape::SoftDisc: return soft_disc[lod];
      case Shape::Sphere: return sphere[lod];
    }
    return cylinder[lod];
  }
};

namespace {
// A primitive's half-extent on screen, px, under the scene's camera.
double screen_radius_px(const Primitive& p, const Camera& cam, int height_px) {
  const double r = p.shape == Shape::Box ? 0.5 * p.size.maxCoeff() : std::max(p.size.x(), p.size.y());
  double px = r * cam.projection(1, 1) * 0.5 * height_px;
  if (cam.projection(3, 2) != 0.0) {  // perspective: divide by the depth
    const double depth = -(cam.view * p.pose.translation().homogeneous()).z();
    px /= std::max(depth, 1e-3);
  }
  return px;
}

int pick_lod(double radius_px) {
  int lod = 0;
  while (lod < kLods - 1 && radius_px > kLodMaxPx[lod]) ++lod;
  return lod;
}
}  // namespace

OsmesaRenderer::OsmesaRenderer(int width, int height, int msaa, Antialias aa)
    : width_(width), height_(height), ss_w_(width), ss_h_(height) {
  if (width < 1 || height < 1) throw std::runtime_error("renderer: bad frame size");
  // llvmpipe and the compositor free and reallocate megabytes every frame; glibc's default hands
  // the heap's top back to the kernel each time, and serves blocks over 4 MB by mmap, both faulted
  // in again page by page (~10 % of the CPU). Take blocks up to 32 MB (glibc's most; a 1080p
  // frame's 2x2 read-back is 31.6 MiB) from the heap, and keep up to 64 MB of it free
  static std::once_flag malloc_tuned;
  std::call_once(malloc_tuned, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
  });
  const int attribs[] = {OSMESA_FORMAT,     OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 0,         OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw std::runtime_error("renderer: OSMesaCreateContextAttribs failed");
  ctx_ = ctx;
  // the default framebuffer is only a place-holder: drawing goes to our own FBOs
  osmesa_buffer_.assign(16 * 16 * 4, 0);
  make_current();
  gl_renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

  GLint max_samples = 0, max_size = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  const auto make_fbo = [&](int samples, int w, int h) {
    glGenFramebuffers(1, &draw_fbo_);
    glGenRenderbuffers(3, rb_);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_[1]);
    bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (samples > 0) {
      glGenFramebuffers(1, &resolve_fbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
      glBindRenderbuffer(GL_RENDERBUFFER, rb_[2]);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[2]);
      ok = ok && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    return ok;
  };
  const auto drop_fbo = [&]() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &draw_fbo_);
    if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
    glDeleteRenderbuffers(3, rb_);
    draw_fbo_ = resolve_fbo_ = 0;
  };
  bool ok = false;
  if (aa == Antialias::MultisampleFbo && msaa > 1 && max_samples >= 2) {
    samples_ = std::min(msaa, int(max_samples));
    ok = make_fbo(samples_, width, height);
    if (ok) {
      GLint got = 0;
      glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
      samples_ = got;
    } else {
      drop_fbo();
    }
  }
  if (!ok) {
    // supersampling: render larger, downsample with INTER_AREA (on llvmpipe this costs less
    // than a 4x multisample buffer, whose resolve blit alone takes longer than the drawing)
    samples_ = 0;
    // msaa samples per pixel: sqrt(msaa) times the pixels per axis (4 -> 2x2, 2 -> 1.41x1.41)
    supersample_ = msaa > 1 ? std::sqrt(double(msaa)) : 1.0;
    supersample_ = std::min(supersample_, double(max_size) / std::max(width, height));
    ss_w_ = std::max(width, int(std::lround(width * supersample_)));
    ss_h_ = std::max(height, int(std::lround(height * supersample_)));
    if (!make_fbo(0, ss_w_, ss_h_)) {
      OSMesaDestroyContext(ctx);
      throw std::runtime_error("renderer: cannot create a framebuffer of " +
                               std::to_string(ss_w_) + "x" + std::to_string(ss_h_) + " px");
    }
  }
  batches_ = std::make_unique<Batches>();
  raw_.create(ss_h_, ss_w_, CV_8UC4);
}

OsmesaRenderer::~OsmesaRenderer() {
  if (!ctx_) return;
  make_current();
  batches_->lit.release();
  batches_->unlit.release();
  batches_->translucent.release();
  batches_->depth.release();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (draw_fbo_) glDeleteFramebuffers(1, &draw_fbo_);
  if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(3, rb_);
  OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void OsmesaRenderer::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), osmesa_buffer_.data(), GL_UNSIGNED_BYTE,
                         16, 16))
    throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
}

namespace {

// Drawn once per camera into the cached image: world primitives other than resources.
bool is_static(const Primitive& p) { return p.robot < 0 && p.role != Role::Resource; }
// Static primitives that can hide a robot (they stand up from the floor): their depth is drawn
// under every frame's moving part. Floor, grid and nest lie below everything that moves.
bool is_occluder(const Primitive& p) {
  return is_static(p) && p.role != Role::Floor && p.role != Role::Grid && p.role != Role::Nest;
}

bool same(const Primitive& a, const Primitive& b) {
  return a.shape == b.shape && a.role == b.role && a.emissive == b.emissive && a.robot == b.robot && a.hidden == b.hidden &&
         a.pose.matrix() == b.pose.matrix() && a.size == b.size && a.color == b.color;
}

// round(v / 255) for v in 0..255*255
inline unsigned div255(unsigned v) { return (v + 128 + ((v + 128) >> 8)) >> 8; }

// One output pixel from the sum of n samples (RGBA, premultiplied when bg): the mean, laid over
// the static image's pixel b (BGR) with what the samples leave uncovered.
inline void put(const unsigned sum[4], unsigned n, const uint8_t* b, uint8_t* o) {
  const unsigned half = n / 2;
  const unsigned r = (sum[0] + half) / n, g = (sum[1] + half) / n, bl = (sum[2] + half) / n;
  if (!b) {
    o[0] = uint8_t(bl), o[1] = uint8_t(g), o[2] = uint8_t(r);
    return;
  }
  const unsigned k = 255 - (sum[3] + half) / n;
  o[0] = uint8_t(std::min(255u, bl + div255(k * b[0])));
  o[1] = uint8_t(std::min(255u, g + div255(k * b[1])));
  o[2] = uint8_t(std::min(255u, r + div255(k * b[2])));
}

// out (BGR, top row first) from src (RGBA as read back, bottom row first, f times out's size per
// axis): an f x f box filter (INTER_AREA's for whole factors), the colour swap, the vertical flip
// and, with bg (BGR, out's size), the premultiplied "over" onto it, in one pass over src.
// With spans (one per band of `band` rows), only the columns [first, second) of a row are read
// from src; the others are bg's.
void resolve(const cv::Mat& src, int f, const cv::Mat* bg, cv::Mat& out,
             const std::vector<std::pair<int, int>>* spans = nullptr, int band = 1) {
  const int H = out.rows, SH = src.rows;
  const unsigned n = unsigned(f * f);
  for (int y = 0; y < H; ++y) {
    const uint8_t* b = bg ? bg->ptr<uint8_t>(y) : nullptr;
    uint8_t* o = out.ptr<uint8_t>(y);
    int x_begin = 0, W = out.cols;
    if (spans) {
      const auto [x0, x1] = (*spans)[size_t(y / band)];
      if (x0 >= x1) {
        std::memcpy(o, b, size_t(3 * out.cols));
        continue;
      }
      std::memcpy(o, b, size_t(3 * x0));
      std::memcpy(o + 3 * x1, b + 3 * x1, size_t(3 * (out.cols - x1)));
      x_begin = x0, W = x1;
    }
    o += 3 * x_begin;
    if (f == 2) {
      // the default (msaa 4): two rows, two pixels each; a block no sample covers is bg's pixel
      const uint8_t* r0 = src.ptr<uint8_t>(SH - 1 - 2 * y) + 8 * x_begin;
      const uint8_t* r1 = src.ptr<uint8_t>(SH - 2 - 2 * y) + 8 * x_begin;
      for (int x = x_begin; x < W; ++x, r0 += 8, r1 += 8, o += 3) {
        const uint8_t* bx = b ? b + 3 * x : nullptr;
        if (bx && (r0[3] | r0[7] | r1[3] | r1[7]) == 0) {
          o[0] = bx[0], o[1] = bx[1], o[2] = bx[2];
          continue;
        }
        unsigned sum[4];
        for (int c = 0; c < 4; ++c) sum[c] = unsigned(r0[c]) + r0[4 + c] + r1[c] + r1[4 + c];
        put(sum, 4, bx, o);
      }
      continue;
    }
    if (f == 1) {
      const uint8_t* r = src.ptr<uint8_t>(SH - 1 - y) + 4 * x_begin;
      for (int x = x_begin; x < W; ++x, r += 4, o += 3) {
        const uint8_t* bx = b ? b + 3 * x : nullptr;
        if (bx && r[3] == 0) {
          o[0] = bx[0], o[1] = bx[1], o[2] = bx[2];
        } else if (!bx || r[3] == 255) {
          o[0] = r[2], o[1] = r[1], o[2] = r[0];
        } else {
          const unsigned sum[4] = {r[0], r[1], r[2], r[3]};
          put(sum, 1, bx, o);
        }
      }
      continue;
    }
    for (int x = x_begin; x < W; ++x, o += 3) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int j = 0; j < f; ++j) {
        const uint8_t* r = src.ptr<uint8_t>(SH - 1 - f * y - j) + 4 * f * x;
        for (int i = 0; i < f; ++i, r += 4)
          for (int c = 0; c < 4; ++c) sum[c] += r[c];
      }
      put(sum, n, b ? b + 3 * x : nullptr, o);
    }
  }
}

}  // namespace

bool OsmesaRenderer::StaticKey::operator==(const StaticKey& o) const {
  if (view != o.view || projection != o.projection || background != o.background) return false;
  if (lights.size() != o.lights.size() || prims.size() != o.prims.size()) return false;
  for (size_t i = 0; i < lights.size(); ++i)
    if (lights[i].position != o.lights[i].position || lights[i].diffuse != o.lights[i].diffuse ||
        lights[i].ambient != o.lights[i].ambient)
      return false;
  for (size_t i = 0; i < prims.size(); ++i)
    if (!same(prims[i], o.prims[i])) return false;
  return true;
}

void OsmesaRenderer::draw(const Scene& scene, Part part) {
  const int w = ss_w_, h = ss_h_;
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  if (samples_ > 0) glEnable(GL_MULTISAMPLE);
  // colour blends as before; alpha accumulates coverage (A = As + Ad (1 - As)) for the overlay
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(scene.camera.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(scene.camera.view.data());

  // lights are given in world coordinates: set them under the view matrix
  const GLfloat zero[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  for (int i = 0; i < 8; ++i) glDisable(GL_LIGHT0 + i);
  for (size_t i = 0; i < scene.lights.size() && i < 8; ++i) {
    const Light& L = scene.lights[i];
    const GLenum id = GLenum(GL_LIGHT0 + i);
    const GLfloat pos[4] = {float(L.position[0]), float(L.position[1]), float(L.position[2]),
                            float(L.position[3])};
    const GLfloat dif[4] = {L.diffuse[0], L.diffuse[1], L.diffuse[2], 1};
    const GLfloat amb[4] = {L.ambient[0], L.ambient[1], L.ambient[2], 1};
    const GLfloat spec[4] = {0.5f * L.diffuse[0], 0.5f * L.diffuse[1], 0.5f * L.diffuse[2], 1};
    glLightfv(id, GL_POSITION, pos);
    glLightfv(id, GL_DIFFUSE, dif);
    glLightfv(id, GL_AMBIENT, amb);
    glLightfv(id, GL_SPECULAR, spec);
    glEnable(id);
  }
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat mspec[4] = {0.25f, 0.25f, 0.25f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 28.0f);

  // sort primitives into batches, then one draw call each: (occluder depth,) lit, unlit, translucent
  Batches& B = *batches_;
  B.lit.clear();
  B.unlit.clear();
  B.translucent.clear();
  B.depth.clear();
  // bands only where the frame is the read-back itself (not through a resize or a resolve blit)
  const int f = ss_w_ / width_;
  banded_ = part == Part::Dynamic && samples_ == 0 && ss_w_ == f * width_ && ss_h_ == f * height_;
  if (banded_) spans_.assign(size_t((height_ + kBand - 1) / kBand), {width_, 0});
  const Eigen::Matrix4d pv = scene.camera.projection * scene.camera.view;
  for (const Primitive& p : scene.primitives) {
    const bool fixed = is_static(p);
    if ((part == Part::Static && !fixed) || (part == Part::Dynamic && fixed && !is_occluder(p))) continue;
    const double radius_px = screen_radius_px(p, scene.camera, h);
    // robot details smaller than a pixel (gripper jaws in a wide view) are not worth drawing
    if (p.robot >= 0 && radius_px < 0.5 * supersample_) continue;
    const bool translucent = p.color[3] < 0.999f || p.shape == Shape::SoftDisc;
    Batch& b = part == Part::Dynamic && fixed ? B.depth : translucent ? B.translucent : p.emissive ? B.unlit : B.lit;
    b.add(B.mesh(p.shape, pick_lod(radius_px / supersample_), draw_hidden_ ? 0 : p.hidden), p);
    if (banded_ && !fixed) banded_ = cover(pv, p);
  }
  // the moving part goes onto transparent black, premultiplied, to be laid over the static image
  if (part == Part::Dynamic) glClearColor(0, 0, 0, 0);
  else glClearColor(scene.background[0], scene.background[1], scene.background[2], 1);
  // the whole buffer: a scissored clear is a drawn quad on llvmpipe, slower than its tile clear
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnable(GL_CULL_FACE);
  if (!B.depth.idx.empty()) {
    // the static occluders' depth only: their colour is in the cached image
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    B.depth.draw();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  glEnable(GL_LIGHTING);
  B.lit.draw();
  glDisable(GL_LIGHTING);
  B.unlit.draw();
  // translucent last (blob shadows on the floor): blended, depth-tested, not depth-written
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  B.translucent.draw();
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

bool OsmesaRenderer::cover(const Eigen::Matrix4d& pv, const Primitive& p) {
  // the primitive's world box (centre +- its bounding radius), its 8 corners projected: under a
  // perspective their screen box holds everything drawn inside, when all are in front
  const double r = p.shape == Shape::Box ? 0.5 * p.size.norm()
                                         : Eigen::Vector3d(p.size.x(), p.size.y(), 0.5 * p.size.z()).norm();
  const Eigen::Vector3d c = p.pose.translation();
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d q(c.x() + (k & 1 ? r : -r), c.y() + (k & 2 ? r : -r), c.z() + (k & 4 ? r : -r));
    const Eigen::Vector4d v = pv * q.homogeneous();
    if (v.w() < 1e-6) return false;  // behind the eye: the whole frame
    const double x = 0.5 * (v.x() / v.w() + 1.0) * width_, y = 0.5 * (1.0 - v.y() / v.w()) * height_;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  // a pixel of margin: a sample at a pixel's edge belongs to the pixel beside it
  const int ix0 = std::max(0, int(std::floor(x0)) - 1), ix1 = std::min(width_, int(std::ceil(x1)) + 1);
  const int iy0 = std::max(0, int(std::floor(y0)) - 1), iy1 = std::min(height_, int(std::ceil(y1)) + 1);
  for (int b = iy0 / kBand; b * kBand < iy1; ++b) {
    spans_[size_t(b)].first = std::min(spans_[size_t(b)].first, ix0);
    spans_[size_t(b)].second = std::max(spans_[size_t(b)].second, ix1);
  }
  return true;
}

void OsmesaRenderer::read_back() {
  const int w = ss_w_, h = ss_h_;
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  }
  // RGBA is the renderbuffer's own layout here (a plain copy, 1.6x faster than BGRA)
  if (!banded_) {
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, raw_.data);
    return;
  }
  // each band's span into its place in raw_ (rows bottom-up, as GL counts them)
  const int f = ss_w_ / width_;
  glPixelStorei(GL_PACK_ROW_LENGTH, w);
  for (size_t k = 0; k < spans_.size(); ++k) {
    const auto [x0, x1] = spans_[k];
    if (x0 >= x1) continue;
    const int y0 = int(k) * kBand, y1 = std::min(height_, y0 + kBand);
    const int gy = h - y1 * f;
    glReadPixels(x0 * f, gy, (x1 - x0) * f, (y1 - y0) * f, GL_RGBA, GL_UNSIGNED_BYTE, raw_.ptr(gy) + 4 * x0 * f);
  }
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

void OsmesaRenderer::resolve_into(const cv::Mat* bg, cv::Mat& out) {
  const int f = ss_w_ / width_;
  if (ss_w_ == f * width_ && ss_h_ == f * height_) {
    resolve(raw_, f, bg, out, bg && banded_ ? &spans_ : nullptr, kBand);
    return;
  }
  // 1.41x (msaa 2): bilinear already averages the 2x2 neighbourhood (INTER_AREA's generic path
  // costs more than the drawing); premultiplied colour and coverage filter alike
  cv::resize(raw_, small_, cv::Size(width_, height_), 0, 0, cv::INTER_LINEAR);
  resolve(small_, 1, bg, out);
}

const OsmesaRenderer::Cached* OsmesaRenderer::cached_for(const Scene& scene) {
  // this frame's static part, into key_ (capacity kept: no allocation per frame)
  key_.view = scene.camera.view;
  key_.projection = scene.camera.projection;
  key_.background = scene.background;
  key_.lights.assign(scene.lights.begin(), scene.lights.end());
  key_.prims.clear();
  for (const Primitive& p : scene.primitives)
    if (is_static(p)) key_.prims.push_back(p);
  for (const Cached& c : cached_)
    if (c.key == key_) return &c;
  const auto seen = std::find(seen_.begin(), seen_.end(), key_);
  if (seen == seen_.end()) {
    // first time: drawn whole; a camera that moves every frame never gets here twice
    constexpr size_t kMaxSeen = 4;
    if (seen_.size() == kMaxSeen) seen_.erase(seen_.begin());
    seen_.push_back(key_);
    return nullptr;
  }
  seen_.erase(seen);
  // second time in a row (or within a comparison's panels): draw the static part once, keep it
  constexpr size_t kMaxCached = 4;  // a comparison's panels at most
  if (cached_.size() == kMaxCached) cached_.erase(cached_.begin());
  Cached& c = cached_.emplace_back();
  c.key = key_;
  draw(scene, Part::Static);
  read_back();
  c.bgr.create(height_, width_, CV_8UC3);
  resolve_into(nullptr, c.bgr);
  return &c;
}

void OsmesaRenderer::render(const Scene& scene, cv::Mat& out) {
  if (out.rows != height_ || out.cols != width_ || out.type() != CV_8UC3) out.create(height_, width_, CV_8UC3);
  make_current();
  const Cached* bg = cache_static_ ? cached_for(scene) : nullptr;
  last_cached_ = bg != nullptr;
  draw(scene, bg ? Part::Dynamic : Part::All);
  read_back();
  // downsample, lay over the static image, swap to BGR and flip, in one pass
  resolve_into(bg ? &bg->bgr : nullptr, out);
}

GlDevice* osmesa_make_renderer(int width, int height, int msaa, Antialias aa) {
  return new OsmesaRenderer(width, height, msaa, aa);
}

}  // namespace battswarm
