// What the run loop (and `battswarm render`) calls: renders snapshots to video.mp4 at
// render.stride_s and to PNG stills at render.frames_at_s, straight from memory (no frame
// folder, never /tmp). Output folder: render.dir relative to the run folder, or the run folder.
// The folder may hold an earlier render (or, for an absolute render.dir, another run's), so
// every file is staged under a temporary name and moved into place by commit() only once all
// of them are whole: a failed or stopped render never replaces a complete earlier one.
#pragma once

#include <condition_variable>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/videoio.hpp>

#include "render/gl_osmesa.h"
#include "render/outputs.h"
#include "render/scene.h"
#include "sim/config.h"
#include "sim/snapshot.h"

namespace battswarm {

class LiveRenderer {
 public:
  // Checks the camera name, creates the output folder, checks that it can write there and
  // opens the video (H.264 "avc1", falling back to "mp4v"). Throws std::runtime_error with one
  // line naming the folder or file on failure (OpenCV's and FFmpeg's own logging is silenced).
  // Every file is written under a temporary name (video.tmp-PID.mp4, frame_....tmp-PID.png)
  // until commit(); the destructor removes the temporaries commit() did not move, and the
  // constructor those of a render killed outright (a PID that no longer runs on this host).
  LiveRenderer(const RunConfig& cfg, const std::filesystem::path& run_dir);
  ~LiveRenderer();
  LiveRenderer(const LiveRenderer&) = delete;
  LiveRenderer& operator=(const LiveRenderer&) = delete;

  // A video frame or a still is wanted at this simulated time: the first time at or after
  // k * stride_s (video), or at or after the next still time.
  bool due(double time_s) const;
  // Renders the snapshot once and writes whatever is due (a video frame, stills).
  void add(const Snapshot& snap);
  // Waits for the encoder, closes the video. Called by the destructor too. Throws if encoding
  // failed.
  void finish();
  // After finish(): reads the video back and throws std::runtime_error ("<video>: the video is
  // incomplete (...; disk full?)") unless it holds every frame written, since OpenCV's writer
  // reports no write errors (a full disk leaves a video without its index).
  void verify_video() const;
  // After finish() (and verify_video()): renames the temporary files onto their final names.
  // Throws std::runtime_error on a failed rename.
  void commit();
  // The still times (sorted) not reached by any add() so far.
  std::vector<double> stills_missed() const;

  const std::filesystem::path& out_dir() const { return out_dir_; }
  std::filesystem::path video_path() const { return out_dir_ / "video.mp4"; }
  int frames_written() const { return frames_; }
  int stills_written() const { return stills_; }
  int fourcc() const { return fourcc_; }  // the codec the video was opened with

 private:
  // Where a file with final name `file` is written until commit().
  std::filesystem::path staged(const std::filesystem::path& file) const;
  bool video_due(double t) const;
  bool still_due(double t) const;
  void encode_loop();

  RunConfig cfg_;
  std::filesystem::path out_dir_;
  std::string temp_tag_;
  std::vector<std::filesystem::path> staged_;  // final names of the files still under temporary ones
  std::unique_ptr<GlRenderer> gl_;  // created at the first frame (a run may never need one)
  Scene scene_;
  cv::VideoWriter video_;
  int fourcc_ = 0;
  // H.264 encoding runs on its own thread, overlapping the next frame's rendering; frames pass
  // through kSlots preallocated images (copy, no allocation per frame).
  static constexpr int kSlots = 2;
  cv::Mat slots_[kSlots];
  int queued_ = 0, head_ = 0;  // frames waiting, index of the oldest
  bool closing_ = false;
  std::exception_ptr encode_error_;
  std::mutex mutex_;
  std::condition_variable cond_;
  std::thread encoder_;
  std::vector<double> stills_at_;  // sorted, distinct
  size_t next_still_ = 0;
  int64_t next_k_ = 0;  // the next video frame is due at next_k_ * stride_s
  int frames_ = 0, stills_ = 0;
};

}  // namespace battswarm
