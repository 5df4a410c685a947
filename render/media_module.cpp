// The program's side of the media module (render/media_module.h): finding and loading
// libbattswarm_media.so once, and the handles GlRenderer, AvEncoder and probe_video, which
// forward to what its factories make.
#include "render/media_module.h"

#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <system_error>

namespace battswarm {

namespace fs = std::filesystem;

fs::path media_module_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "lib" / "battswarm" / "libbattswarm_media.so";
    if (fs::exists(installed, ec)) return installed;
  }
  return BATTSWARM_MEDIA_BUILD_PATH;
}

const MediaModule& load_media_module(const fs::path& file) {
  void* lib = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    const char* why = ::dlerror();
    throw std::runtime_error("cannot load the media module " + file.string() + " (" +
                             (why ? why : "unknown error") + ")");
  }
  // never closed: its code stays for the process's life (and for sanitizer reports)
  using Entry = const MediaModule* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(lib, "battswarm_media_module"));
  const MediaModule* m = entry ? entry() : nullptr;
  if (!m || !m->build_id) throw std::runtime_error(file.string() + ": not a battswarm media module");
  if (std::strcmp(m->build_id, BATTSWARM_MEDIA_BUILD_ID) != 0)
    throw std::runtime_error(file.string() + ": from another build of battswarm (build " + m->build_id +
                             ", this program's " + BATTSWARM_MEDIA_BUILD_ID + "); build or install both again");
  return *m;
}

const MediaModule& media_module() {
  // a throw leaves it unset: the next call tries again, and fails with the same line
  static const MediaModule& module = load_media_module(media_module_path());
  return module;
}

GlRenderer::GlRenderer(int width, int height, int msaa, Antialias aa)
    : dev_(media_module().make_gl(width, height, msaa, aa)), width_(width), height_(height) {}
GlRenderer::~GlRenderer() = default;

const cv::Mat& GlRenderer::render(const Scene& scene) {
  render(scene, frame_);
  return frame_;
}

void GlRenderer::render(const Scene& scene, cv::Mat& out) {
  dev_->render(scene, out);
  draw_overlay(out, scene.overlay, scene.legend);
}

void GlRenderer::set_cache_static(bool on) { dev_->set_cache_static(on); }
bool GlRenderer::last_frame_cached() const { return dev_->last_frame_cached(); }
void GlRenderer::set_draw_hidden_faces(bool on) { dev_->set_draw_hidden_faces(on); }
int GlRenderer::samples() const { return dev_->samples(); }
double GlRenderer::supersample() const { return dev_->supersample(); }
const std::string& GlRenderer::gl_renderer() const { return dev_->gl_renderer(); }

AvEncoder::AvEncoder(const fs::path& file, const fs::path& named, int width, int height, double fps,
                     const AvEncoderOptions& opt)
    : dev_(media_module().make_encoder(file, named, width, height, fps, opt)) {}
AvEncoder::~AvEncoder() = default;
void AvEncoder::write(const cv::Mat& bgr) { dev_->write(bgr); }
void AvEncoder::close() { dev_->close(); }

VideoProbe probe_video(const fs::path& file) { return media_module().probe_video(file); }

}  // namespace battswarm
