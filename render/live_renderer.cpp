// Snapshots -> frames -> video.mp4 / frame_*.png.
#include "render/live_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

namespace battswarm {

std::filesystem::path render_output_dir(const RunConfig& cfg, const std::filesystem::path& run_dir) {
  if (cfg.render.dir.empty()) return run_dir;
  const std::filesystem::path d(cfg.render.dir);
  return d.is_absolute() ? d : run_dir / d;
}

namespace {

// cv::imwrite does not report a short write (a full disk leaves a truncated PNG): encode in
// memory, write with checks.
void write_png(const std::filesystem::path& file, const std::filesystem::path& named, const cv::Mat& frame) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", frame, png)) throw std::runtime_error(named.string() + ": cannot encode PNG");
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw std::runtime_error(named.string() + ": cannot write PNG");
  const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(named.string() + ": cannot write PNG (disk full?)");
}

}  // namespace

std::string LiveRenderer::still_name(double time_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_%09.2f.png", time_s);
  return buf;
}

std::filesystem::path LiveRenderer::staged(const std::filesystem::path& file) const {
  if (temp_tag_.empty()) return file;
  // the tag goes before the extension: FFmpeg picks the container by it
  return file.parent_path() / (file.stem().string() + temp_tag_ + file.extension().string());
}

LiveRenderer::LiveRenderer(const RunConfig& cfg, const std::filesystem::path& run_dir, const std::string& temp_tag)
    : cfg_(cfg), out_dir_(render_output_dir(cfg, run_dir)), temp_tag_(temp_tag), stills_at_(cfg.render.frames_at_s) {
  parse_camera(cfg.render.camera);  // throws on an unknown camera before any work is done
  std::sort(stills_at_.begin(), stills_at_.end());
  std::error_code ec;
  std::filesystem::create_directories(out_dir_, ec);
  if (ec) throw std::runtime_error(out_dir_.string() + ": cannot create folder: " + ec.message());
  if (cfg.render.video) {
    const cv::Size size(cfg.render.width, cfg.render.height);
    const std::filesystem::path file = staged(video_path());
    for (const char* cc : {"avc1", "mp4v"}) {
      fourcc_ = cv::VideoWriter::fourcc(cc[0], cc[1], cc[2], cc[3]);
      if (video_.open(file.string(), cv::CAP_FFMPEG, fourcc_, cfg.render.fps, size, true))
        break;
      std::fprintf(stderr, "render: %s: codec %s unavailable%s\n", video_path().c_str(), cc,
                   cc[0] == 'a' ? ", trying mp4v" : "");
    }
    if (!video_.isOpened()) {
      std::error_code ec;
      if (!temp_tag_.empty()) std::filesystem::remove(file, ec);
      throw std::runtime_error(video_path().string() + ": cannot open a video writer");
    }
    if (!temp_tag_.empty()) staged_.push_back(video_path());
    for (cv::Mat& m : slots_) m.create(size, CV_8UC3);
    encoder_ = std::thread(&LiveRenderer::encode_loop, this);
  }
}

void LiveRenderer::encode_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cond_.wait(lock, [&] { return queued_ > 0 || closing_; });
    if (queued_ == 0) return;  // closing and drained
    cv::Mat& frame = slots_[head_];
    lock.unlock();
    try {
      video_.write(frame);
    } catch (...) {
      lock.lock();
      encode_error_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    head_ = (head_ + 1) % kSlots;
    --queued_;
    cond_.notify_all();
  }
}

LiveRenderer::~LiveRenderer() {
  try {
    finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render: %s: %s\n", video_path().c_str(), e.what());
  }
  // not committed: the earlier files stay, the unfinished ones go
  std::error_code ec;
  for (const std::filesystem::path& f : staged_) std::filesystem::remove(staged(f), ec);
}

bool LiveRenderer::video_due(double t) const {
  return cfg_.render.video && t >= double(next_k_) * cfg_.render.stride_s - 1e-9;
}

bool LiveRenderer::still_due(double t) const {
  return next_still_ < stills_at_.size() && t >= stills_at_[next_still_] - 1e-9;
}

bool LiveRenderer::due(double t) const { return video_due(t) || still_due(t); }

void LiveRenderer::add(const Snapshot& snap) {
  const double t = snap.time_s;
  const bool vid = video_due(t), still = still_due(t);
  if (!vid && !still) return;
  if (!gl_) gl_ = std::make_unique<GlRenderer>(cfg_.render.width, cfg_.render.height, cfg_.render.msaa);
  build_scene(cfg_, snap, cfg_.render.width, cfg_.render.height, scene_);
  const cv::Mat& frame = gl_->render(scene_);
  if (vid) {
    std::unique_lock<std::mutex> lock(mutex_);
    cond_.wait(lock, [&] { return queued_ < kSlots; });
    if (encode_error_) std::rethrow_exception(encode_error_);
    frame.copyTo(slots_[(head_ + queued_) % kSlots]);
    ++queued_;
    cond_.notify_all();
    lock.unlock();
    ++frames_;
    next_k_ = std::max(next_k_ + 1, int64_t(std::floor(t / cfg_.render.stride_s + 1e-9)) + 1);
  }
  while (still_due(t)) {
    const std::filesystem::path png = out_dir_ / still_name(stills_at_[next_still_]);
    if (!temp_tag_.empty()) staged_.push_back(png);  // before writing: a partial file goes too
    write_png(staged(png), png, frame);
    ++stills_;
    ++next_still_;
  }
}

void LiveRenderer::finish() {
  if (encoder_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
    }
    cond_.notify_all();
    encoder_.join();
  }
  if (video_.isOpened()) video_.release();
  if (encode_error_) std::rethrow_exception(std::exchange(encode_error_, nullptr));
}

void LiveRenderer::verify_video() const {
  const std::filesystem::path file = staged(video_path());
  // FFmpeg logs a broken file to stderr itself; our one line says it better
  std::fflush(stderr);
  const int saved = ::dup(2), null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null_fd >= 0) ::dup2(null_fd, 2);
  int frames = -1;
  {
    cv::VideoCapture check(file.string(), cv::CAP_FFMPEG);
    if (check.isOpened()) frames = int(check.get(cv::CAP_PROP_FRAME_COUNT));
  }
  if (saved >= 0) ::dup2(saved, 2);
  for (int fd : {saved, null_fd})
    if (fd >= 0) ::close(fd);
  if (frames != frames_)
    throw std::runtime_error(video_path().string() + ": the video is incomplete (" + std::to_string(frames_) +
                             " frames written, " + (frames < 0 ? std::string("unreadable") : std::to_string(frames) + " readable") +
                             "; disk full?)");
}

void LiveRenderer::commit() {
  // newest first, so the video (staged at construction) moves last; a rename needs no room
  while (!staged_.empty()) {
    const std::filesystem::path f = staged_.back();
    std::error_code ec;
    std::filesystem::rename(staged(f), f, ec);
    if (ec) throw std::runtime_error(f.string() + ": cannot move " + staged(f).filename().string() + " into place: " + ec.message());
    staged_.pop_back();
  }
}

}  // namespace battswarm
