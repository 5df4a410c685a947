// Snapshots -> frames -> video.mp4 / frame_*.png.
#include "render/live_renderer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <opencv2/core/utils/logger.hpp>

#include "render/av_encoder.h"
#include "render/media_module.h"
#include "render/png.h"
#include "sim/temp_name.h"

namespace battswarm {

namespace {

// A still: encoded in memory, then written with checks into `fd` (closed here), so that a short
// write (a full disk) fails the render instead of leaving a truncated PNG.
void write_png(int fd, const std::filesystem::path& named, const cv::Mat& frame) {
  std::vector<unsigned char> png;
  if (!encode_png(frame, png)) {
    ::close(fd);
    throw std::runtime_error(named.string() + ": cannot encode PNG");
  }
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    ::close(fd);
    throw std::runtime_error(named.string() + ": cannot write PNG");
  }
  const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(named.string() + ": cannot write PNG (disk full?)");
}

// Creates `file` for this process alone: never opens a file already there, nor through a symlink
// (a temporary name is ours only if we made it). -1 with errno on failure.
int create_new(const std::filesystem::path& file) {
  return ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
}

// Whether a file can be created in dir, by creating (and removing) one: as root, or on a
// read-only mount, the mode bits do not tell.
void check_writable(const std::filesystem::path& dir, const std::string& tag) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(dir, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_directory(st))
    throw std::runtime_error(dir.string() + ": exists and is not a folder (render.dir)");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the render folder: " + ec.message());
  const std::filesystem::path probe = dir / (".write-check" + tag);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(dir.string() + ": cannot write into the render folder: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

// What in a render.dir other than the run's own folder a render does not write ("" when nothing):
// such a folder must hold videos and stills only, so a render never replaces a user's video.mp4
// among their files, nor another run's (a run's folder has its provenance.json).
std::string foreign_in_render_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const auto staged_video = split_staged_name(n, ".mp4");
    const auto probe = split_temp_name(n);
    const bool render_file = n == "video.mp4" || (staged_video && staged_video->base == "video") ||
                             (probe && probe->base == ".write-check") ||
                             (n.rfind("render_", 0) == 0 && n.size() > 11 && n.compare(n.size() - 4, 4, ".mp4") == 0) ||
                             (n.rfind("frame_", 0) == 0 && n.size() > 10 && n.compare(n.size() - 4, 4, ".png") == 0);
    if (!render_file || !e.is_regular_file(ec) || e.is_symlink(ec)) return e.path().string();
  }
  return "";
}

// Removes what a render killed outright (SIGKILL, a crash) left in dir: the staged files of
// exactly the outputs `names` (<stem>.tmp-PID<ext>, regular files, not symlinks) of a process
// that no longer exists here. A live one's are kept, and so is every other file.
void remove_orphans(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& names) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    for (const std::filesystem::path& out : names) {
      const std::optional<TempName> t = split_staged_name(name, out.extension().string());
      if (!t || t->base != out.stem().string()) continue;
      if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(e.path(), ec))) continue;
      if (::kill(pid_t(t->pid), 0) != 0 && errno == ESRCH) std::filesystem::remove(e.path(), ec);
      break;
    }
  }
}

}  // namespace

std::filesystem::path LiveRenderer::staged(const std::filesystem::path& file) const {
  // the tag goes before the extension: FFmpeg picks the container by it
  return file.parent_path() / (file.stem().string() + temp_tag_ + file.extension().string());
}

LiveRenderer::LiveRenderer(const RunConfig& cfg, const std::filesystem::path& run_dir, VideoOutput out)
    : cfg_(cfg),
      out_dir_(render_output_dir(cfg, run_dir)),
      temp_tag_(".tmp-" + std::to_string(::getpid())),
      video_file_(out.file.empty() ? out_dir_ / "video.mp4" : out.file),
      replace_(out.replace),
      stills_dir_(out.stills_dir.empty() ? out_dir_ : out.stills_dir),
      stills_prefix_(out.stills_prefix),
      stills_at_(still_times(cfg)) {
  parse_camera(cfg.render.camera);  // throws on an unknown camera before any work is done
  // so does a media module that cannot be loaded (its own line, not "no video writer" below,
  // and not at a run's first still)
  media_module();
  // OpenCV's own warnings would come as extra lines; the errors thrown here name the file
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  // every output is checked before anything is created: without replace_ none may exist yet
  std::vector<std::filesystem::path> stills;
  for (double at : stills_at_) stills.push_back(stills_dir_ / (stills_prefix_ + still_name(at)));
  std::error_code ec;
  if (!replace_) {
    if (cfg.render.video && std::filesystem::exists(std::filesystem::symlink_status(video_file_, ec)))
      throw OutputExists(video_file_.string() + ": exists; a render does not replace a video (give -o another file, or --force)");
    for (const std::filesystem::path& f : stills)
      if (std::filesystem::exists(std::filesystem::symlink_status(f, ec)))
        throw OutputExists(f.string() + ": exists; a render does not replace a still (give another -o or render.dir, or --force)");
  }
  check_writable(out_dir_, temp_tag_);
  std::error_code same_ec;
  if (!std::filesystem::equivalent(out_dir_, run_dir, same_ec))
    if (const std::string foreign = foreign_in_render_dir(out_dir_); !foreign.empty())
      throw std::runtime_error(out_dir_.string() + ": render.dir holds " + foreign +
                               ", which a render does not write; give render.dir a new folder or one of videos and stills only");
  if (!std::filesystem::equivalent(stills_dir_, out_dir_, same_ec)) check_writable(stills_dir_, temp_tag_);
  std::vector<std::filesystem::path> still_names;
  for (const std::filesystem::path& f : stills) still_names.push_back(f.filename());
  remove_orphans(stills_dir_, still_names);
  if (cfg.render.video) {
    const std::filesystem::path vdir = video_file_.parent_path().empty() ? "." : video_file_.parent_path();
    if (!std::filesystem::equivalent(vdir, out_dir_, same_ec)) check_writable(vdir, temp_tag_);
    remove_orphans(vdir, {video_file_.filename()});
    const cv::Size size(cfg.render.width, cfg.render.height);
    const std::filesystem::path file = staged(video_path());
    // the temporary name is made ours before any writer opens it (they would write through a symlink)
    if (const int fd = create_new(file); fd >= 0) ::close(fd);
    else throw std::runtime_error(file.string() + ": cannot create the video's temporary file: " + std::strerror(errno));
    // libx264 through FFmpeg's libraries (CRF and preset reach x264); FFmpeg's own MPEG-4
    // Part 2 only where that cannot open (what OpenCV's "mp4v" writer was)
    std::string why;  // the last writer's failure
    for (const bool mpeg4 : {false, true}) {
      try {
        AvEncoderOptions o;
        if (out.crf >= 0) o.crf = out.crf;
        o.mpeg4 = mpeg4;
        av_ = std::make_unique<AvEncoder>(file, video_file_, cfg.render.width, cfg.render.height, cfg.render.fps, o);
        h264_ = !mpeg4;
        break;
      } catch (const std::runtime_error& e) {
        why = e.what();
        av_.reset();
        // what the failed attempt may have left goes, and the name is made ours again before
        // the next writer opens it (it would follow a link put there meanwhile)
        std::error_code rm;
        std::filesystem::remove(file, rm);
        if (mpeg4) break;  // the last writer failed: no name to hold for another
        if (const int fd = create_new(file); fd >= 0) ::close(fd);
        else throw std::runtime_error(file.string() + ": cannot create the video's temporary file: " + std::strerror(errno));
      }
    }
    if (!av_)
      throw std::runtime_error(video_file_.string() + ": cannot open a video writer (neither H.264 avc1 nor mp4v, " +
                               std::to_string(cfg.render.width) + "x" + std::to_string(cfg.render.height) +
                               "; the last: " + why + ")");
    if (!h264_)
      std::fprintf(stderr, "render: %s: H.264 (avc1) unavailable, writing MPEG-4 (mp4v) instead\n", video_path().c_str());
    staged_.push_back(video_path());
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
      av_->write(frame);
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
  } catch (const std::exception&) {
    // nothing is committed then, and the caller reports its own failure in its one line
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
  if (!compositor_) {
    PanelSpec p;
    p.cfg = cfg_;
    p.label = panel_label(cfg_);
    ComposeOptions o;
    o.width = cfg_.render.width;
    o.height = cfg_.render.height;
    o.msaa = cfg_.render.msaa;
    compositor_ = std::make_unique<Compositor>(std::vector<PanelSpec>{p}, o);
  }
  // the frame is drawn on the compositor's drawing threads while the one before it is finished
  // and encoded: what it is due for is claimed now, in order, and written when it comes back
  Claim c = claim(t, vid);
  if (const cv::Mat* done = compositor_->push(t, {&snap}, {false})) emit(*done, pending_);
  pending_ = std::move(c);
}

void LiveRenderer::add_frame(const cv::Mat& frame, double t, bool video_frame) {
  emit(frame, claim(t, video_frame && cfg_.render.video));
}

LiveRenderer::Claim LiveRenderer::claim(double t, bool vid) {
  Claim c;
  c.video = vid;
  if (vid) next_k_ = std::max(next_k_ + 1, int64_t(std::floor(t / cfg_.render.stride_s + 1e-9)) + 1);
  while (still_due(t)) c.stills.push_back(stills_at_[next_still_++]);
  return c;
}

void LiveRenderer::emit(const cv::Mat& frame, const Claim& c) {
  if (c.video) {
    std::unique_lock<std::mutex> lock(mutex_);
    cond_.wait(lock, [&] { return queued_ < kSlots; });
    if (encode_error_) std::rethrow_exception(encode_error_);
    frame.copyTo(slots_[(head_ + queued_) % kSlots]);
    ++queued_;
    cond_.notify_all();
    lock.unlock();
    ++frames_;
  }
  for (double at : c.stills) {
    const std::filesystem::path png = stills_dir_ / (stills_prefix_ + still_name(at));
    const int fd = create_new(staged(png));
    if (fd < 0) throw std::runtime_error(staged(png).string() + ": cannot create the still's temporary file: " + std::strerror(errno));
    staged_.push_back(png);  // before writing: a partial file goes too
    write_png(fd, png, frame);
    ++stills_;
  }
}

void LiveRenderer::finish() {
  // the last frame add() pushed
  if (compositor_)
    if (const cv::Mat* done = compositor_->flush()) emit(*done, std::exchange(pending_, {}));
  if (encoder_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
    }
    cond_.notify_all();
    encoder_.join();
  }
  if (av_) {
    // the index is written here; a failure (a full disk) is the encoder's error
    try {
      av_->close();
    } catch (...) {
      if (!encode_error_) encode_error_ = std::current_exception();
    }
    av_.reset();
  }
  if (encode_error_) std::rethrow_exception(std::exchange(encode_error_, nullptr));
}

void LiveRenderer::verify_video() const {
  const std::filesystem::path file = staged(video_path());
  // the container's frame count and one decoded frame, not a decode of the whole video
  const VideoProbe probe = probe_video(file);
  int frames = probe.frames;
  if (frames > 0 && !(probe.width == cfg_.render.width && probe.height == cfg_.render.height)) frames = -1;
  if (frames != frames_)
    throw std::runtime_error(video_path().string() + ": the video is incomplete (" + std::to_string(frames_) +
                             " frames written, " + (frames < 0 ? std::string("unreadable") : std::to_string(frames) + " readable") +
                             "; disk full?)");
}

std::vector<double> LiveRenderer::stills_missed() const {
  return std::vector<double>(stills_at_.begin() + std::ptrdiff_t(next_still_), stills_at_.end());
}

void LiveRenderer::commit() {
  if (replace_) {
    // newest first, so the video (staged at construction) moves last; a rename needs no room
    while (!staged_.empty()) {
      const std::filesystem::path f = staged_.back();
      std::error_code ec;
      std::filesystem::rename(staged(f), f, ec);
      if (ec) throw std::runtime_error(f.string() + ": cannot move " + staged(f).filename().string() + " into place: " + ec.message());
      staged_.pop_back();
    }
    return;
  }
  // no replacing, even of a file that appeared while rendering: every file is hard-linked into
  // place (link fails if the name exists), and one refusal takes back the links already made
  std::vector<std::filesystem::path> linked;
  const auto undo = [&] {
    for (const std::filesystem::path& l : linked) ::unlink(l.c_str());
  };
  for (const std::filesystem::path& f : staged_) {
    if (::link(staged(f).c_str(), f.c_str()) == 0) {
      linked.push_back(f);
      continue;
    }
    const int err = errno;
    std::error_code ec;
    if (err == EEXIST || std::filesystem::exists(std::filesystem::symlink_status(f, ec))) {
      undo();
      throw OutputExists(f.string() + ": appeared while rendering; not replaced (give another -o or render.dir, or --force)");
    }
    if (err != EPERM && err != ENOTSUP && err != EOPNOTSUPP && err != EMLINK) {
      undo();
      throw std::runtime_error(f.string() + ": cannot move " + staged(f).filename().string() + " into place: " + std::strerror(err));
    }
  }
  // a file system without hard links: renamed, the name checked just before
  while (!staged_.empty()) {
    const std::filesystem::path f = staged_.back();
    std::error_code ec;
    if (std::find(linked.begin(), linked.end(), f) != linked.end()) {
      ::unlink(staged(f).c_str());
    } else {
      if (std::filesystem::exists(std::filesystem::symlink_status(f, ec))) {
        undo();
        throw OutputExists(f.string() + ": appeared while rendering; not replaced (give another -o or render.dir, or --force)");
      }
      std::filesystem::rename(staged(f), f, ec);
      if (ec) throw std::runtime_error(f.string() + ": cannot move " + staged(f).filename().string() + " into place: " + ec.message());
    }
    staged_.pop_back();
  }
}

}  // namespace battswarm
