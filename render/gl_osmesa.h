// OSMesa (Mesa llvmpipe, no X server, no GPU) backend: draws a Scene into a BGR cv::Mat.
// Unit shape meshes are built once; each frame every primitive's mesh is placed by its pose
// into one of three vertex batches (lit, unlit, translucent), so a frame of 256 robots is three
// draw calls rather than thousands. Anti-aliasing by supersampling (render sqrt(msaa) times
// larger per axis, then one pass does the box filter, the colour swap and the flip) or by a
// multisample FBO.
// What does not move (floor, grid, nest, walls, nest light) is drawn once per camera and kept as
// a finished image; each frame draws only robots, resources and shadows over a transparent
// buffer (premultiplied alpha) and lays the result over that image.
// GlRenderer is a handle: the renderer itself (render/gl_osmesa.cpp) is in the media module,
// loaded when the first GlRenderer is made (render/media_module.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/scene.h"

namespace battswarm {

class GlDevice;

enum class Antialias : uint8_t {
  Supersample,     // the default: cheaper than a multisample resolve on llvmpipe
  MultisampleFbo,  // GL multisample renderbuffer + blit; falls back to Supersample
};

class GlRenderer {
 public:
  // A private OSMesa context with a width x height frame; msaa = samples per pixel (1 = off).
  // Throws std::runtime_error when OSMesa or the framebuffer cannot be set up, or the media
  // module that holds OSMesa cannot be loaded (render/media_module.h).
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
  void set_cache_static(bool on);
  bool last_frame_cached() const;  // the last render() used the cache
  // true: draw the faces primitives mark hidden too (for tests: the picture must not change).
  void set_draw_hidden_faces(bool on);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const;              // multisample FBO samples, 0 = none
  double supersample() const;       // render scale factor per axis
  const std::string& gl_renderer() const;  // e.g. "llvmpipe (...)"

 private:
  std::unique_ptr<GlDevice> dev_;  // the OSMesa renderer, in the media module (render/media_module.h)
  int width_, height_;
  cv::Mat frame_;  // render(scene)'s frame, reused
};

// Overlay: text lines top-left on a dark translucent box and the LED legend bottom-left,
// sized in proportion to the image height so it stays sharp at any resolution.
void draw_overlay(cv::Mat& bgr, const std::vector<std::string>& lines, bool legend);

}  // namespace battswarm
