// OSMesa (Mesa llvmpipe, no X server, no GPU) backend: draws a Scene into a BGR cv::Mat.
// Unit shape meshes are built once; each frame every primitive's mesh is placed by its pose
// into one of three vertex batches (lit, unlit, translucent), so a frame of 256 robots is three
// draw calls rather than thousands. Anti-aliasing by supersampling (render sqrt(msaa) times
// larger per axis, then one pass does the box filter, the colour swap and the flip) or by a
// multisample FBO.
// What does not move (floor, grid, nest, walls, nest light) is drawn once per camera and kept as
// a finished image; each frame draws only robots, resources and shadows over a transparent
// buffer (premultiplied alpha) and lays the result over that image.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/scene.h"

namespace battswarm {

enum class Antialias : uint8_t {
  Supersample,     // the default: cheaper than a multisample resolve on llvmpipe
  MultisampleFbo,  // GL multisample renderbuffer + blit; falls back to Supersample
};

class GlRenderer {
 public:
  // A private OSMesa context with a width x height frame; msaa = samples per pixel (1 = off).
  // Throws std::runtime_error when OSMesa or the framebuffer cannot be set up.
  GlRenderer(int width, int height, int msaa, Antialias aa = Antialias::Supersample);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Draws the scene (overlay included) and returns the frame: BGR, top row first. The
  // returned Mat is reused by the next call.
  const cv::Mat& render(const Scene& scene);
  // The same into `out` (BGR, width x height, e.g. a panel's region of a larger frame).
  void render(const Scene& scene, cv::Mat& out);

  // The static part of a scene (world primitives other than resources: floor, grid, nest,
  // walls, nest light) is cached when the same static part, camera and lights come a second
  // time; a moving camera (follow) is drawn whole every frame. false: always draw whole (tests).
  void set_cache_static(bool on) { cache_static_ = on; }
  bool last_frame_cached() const { return last_cached_; }  // the last render() used the cache
  // true: draw the faces primitives mark hidden too (for tests: the picture must not change).
  void set_draw_hidden_faces(bool on) { draw_hidden_ = on; }

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }        // multisample FBO samples, 0 = none
  double supersample() const { return supersample_; }  // render scale factor per axis
  const std::string& gl_renderer() const { return gl_renderer_; }  // e.g. "llvmpipe (...)"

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
  cv::Mat raw_, small_, frame_;  // read-back RGBA (bottom-up, supersampled), downsampled (msaa 2), final BGR
};

// Overlay: text lines top-left on a dark translucent box and the LED legend bottom-left,
// sized in proportion to the image height so it stays sharp at any resolution.
void draw_overlay(cv::Mat& bgr, const std::vector<std::string>& lines, bool legend);

}  // namespace battswarm
