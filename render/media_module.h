// The media module: the part of render that needs OSMesa (Mesa's llvmpipe, and through it LLVM)
// and FFmpeg's libraries (libavcodec/libavformat, and through them about 120 codec, network and
// container libraries). It is a shared object of its own, libbattswarm_media.so, loaded with
// dlopen the first time a frame is drawn, a video written or a video checked: every other start
// of the program (run without video, check, batch, merge, plot, report, ...) loads none of those
// libraries, which were most of its start-up time (docs/render.md, "Start-up").
//
// Both sides come from one build: GlRenderer, AvEncoder and probe_video (render/gl_osmesa.h,
// render/av_encoder.h) are handles in the static render library that forward to the devices
// below, made by the module's factories. The module exports one C symbol, battswarm_media_module,
// which returns the table of factories; its build id must be the program's.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "render/av_encoder.h"
#include "render/gl_osmesa.h"
#include "render/scene.h"

namespace battswarm {

// What GlRenderer forwards to (render/gl_osmesa.h documents each call). render() draws the
// scene without its overlay: GlRenderer draws that (render/overlay.cpp, OpenCV alone).
class GlDevice {
 public:
  virtual ~GlDevice() = default;
  virtual void render(const Scene& scene, cv::Mat& out) = 0;
  virtual void set_cache_static(bool on) = 0;
  virtual bool last_frame_cached() const = 0;
  virtual void set_draw_hidden_faces(bool on) = 0;
  virtual int samples() const = 0;
  virtual double supersample() const = 0;
  virtual const std::string& gl_renderer() const = 0;
};

// What AvEncoder forwards to (render/av_encoder.h documents each call).
class EncoderDevice {
 public:
  virtual ~EncoderDevice() = default;
  virtual void write(const cv::Mat& bgr) = 0;
  virtual void close() = 0;
};

// The module's table. The factories throw std::runtime_error as the handles' constructors do.
struct MediaModule {
  const char* build_id;  // BATTSWARM_MEDIA_BUILD_ID of the module's build
  GlDevice* (*make_gl)(int width, int height, int msaa, Antialias aa);
  EncoderDevice* (*make_encoder)(const std::filesystem::path& file, const std::filesystem::path& named, int width,
                                 int height, double fps, const AvEncoderOptions& opt);
  VideoProbe (*probe_video)(const std::filesystem::path& file);
};

// The module's side: its factories (render/gl_osmesa.cpp, render/av_encoder.cpp), returned by
// battswarm_media_module (render/media_entry.cpp).
GlDevice* osmesa_make_renderer(int width, int height, int msaa, Antialias aa);
EncoderDevice* av_make_encoder(const std::filesystem::path& file, const std::filesystem::path& named, int width,
                               int height, double fps, const AvEncoderOptions& opt);
VideoProbe av_probe_video(const std::filesystem::path& file);

// The program's side. The module, loaded on the first call (thread-safe; never unloaded).
// Throws std::runtime_error as load_media_module does.
const MediaModule& media_module();

// Loads `file` as the media module. Throws std::runtime_error of one line naming the file when it
// cannot be loaded, has no entry, or comes from another build (its build id is not ours).
const MediaModule& load_media_module(const std::filesystem::path& file);

// The file media_module() loads: PREFIX/lib/battswarm/libbattswarm_media.so beside an installed
// program (PREFIX/bin/battswarm), else the build tree's.
std::filesystem::path media_module_path();

}  // namespace battswarm

extern "C" const battswarm::MediaModule* battswarm_media_module();
