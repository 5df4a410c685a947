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

#include "render/av_encoder.h"
#include "render/compose.h"
#include "render/gl_osmesa.h"
#include "render/outputs.h"
#include "render/scene.h"
#include "sim/config.h"
#include "sim/snapshot.h"

namespace battswarm {

// Where the video goes and whether it may replace a file already there.
struct VideoOutput {
  std::filesystem::path file;  // "" = render.dir (or the run folder) / video.mp4
  bool replace = true;         // false: refuse (OutputExists) when the video or a still exists, also at commit()
  int crf = -1;                // H.264 constant rate factor (0-51, lower = better); -1 = the encoder's default
  std::filesystem::path stills_dir;  // "" = render.dir (or the run folder)
  std::string stills_prefix;         // put before each still's name, e.g. "cmp_"
};

// A video or still the render would write exists and may not be replaced (bad input: exit 2).
struct OutputExists : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LiveRenderer {
 public:
  // Checks the camera name, creates the output folder, checks that it can write there and
  // opens the video (H.264 "avc1", falling back to "mp4v"). Throws std::runtime_error with one
  // line naming the folder or file on failure (OpenCV's and FFmpeg's own logging is silenced).
  // Every file is written under a temporary name (video.tmp-PID.mp4, frame_....tmp-PID.png)
  // until commit(), created by this process only (never through a symlink); the destructor removes
  // the temporaries commit() did not move, and the constructor those a render killed outright
  // staged for exactly these outputs (a PID that no longer runs on this host), nothing else.
  LiveRenderer(const RunConfig& cfg, const std::filesystem::path& run_dir, VideoOutput out = {});
  ~LiveRenderer();
  LiveRenderer(const LiveRenderer&) = delete;
  LiveRenderer& operator=(const LiveRenderer&) = delete;

  // A video frame or a still is wanted at this simulated time: the first time at or after
  // k * stride_s (video), or at or after the next still time.
  bool due(double time_s) const;
  // Renders the snapshot once (one panel, its numbers in a band above the arena) and writes
  // whatever is due (a video frame, stills). Frames are pipelined: a frame is written by the
  // next add() or by finish(), while the one after it is being drawn.
  void add(const Snapshot& snap);
  // Writes a frame drawn elsewhere (a comparison, a chart strip: render/compose.h) at simulated
  // time_s: a video frame when `video_frame` (the caller keeps the clock), and the stills due.
  // The frame is render.width x render.height, BGR.
  void add_frame(const cv::Mat& frame, double time_s, bool video_frame = true);
  // Waits for the encoder, closes the video. Called by the destructor too. Throws if encoding
  // failed.
  void finish();
  // After finish(): reads the video back and throws std::runtime_error ("<video>: the video is
  // incomplete (...; disk full?)") unless it holds every frame written, since OpenCV's writer
  // reports no write errors (a full disk leaves a video without its index).
  void verify_video() const;
  // After finish() (and verify_video()): moves the temporary files onto their final names; without
  // replace, all or none (OutputExists when a name appeared meanwhile). Throws std::runtime_error
  // on a failed move.
  void commit();
  // The still times (sorted) not reached by any add() so far.
  std::vector<double> stills_missed() const;

  const std::filesystem::path& out_dir() const { return out_dir_; }
  const std::filesystem::path& stills_dir() const { return stills_dir_; }
  const std::filesystem::path& video_path() const { return video_file_; }
  int frames_written() const { return frames_; }
  int stills_written() const { return stills_; }

 private:
  // Where a file with final name `file` is written until commit().
  std::filesystem::path staged(const std::filesystem::path& file) const;
  bool video_due(double t) const;
  bool still_due(double t) const;
  void encode_loop();
  // What a frame at time t is due for, taken from the clock in frame order (the video frame,
  // the stills), and the writing of it once drawn.
  struct Claim {
    bool video = false;
    std::vector<double> stills;
  };
  Claim claim(double t, bool video);
  void emit(const cv::Mat& frame, const Claim& c);
  Claim pending_;  // the frame add() pushed last, until the compositor gives it back

  RunConfig cfg_;
  std::filesystem::path out_dir_;
  std::string temp_tag_;
  std::vector<std::filesystem::path> staged_;  // final names of the files still under temporary ones
  std::filesystem::path video_file_;
  bool replace_ = true;
  std::filesystem::path stills_dir_;
  std::string stills_prefix_;
  std::unique_ptr<Compositor> compositor_;  // created at the first add() (a run may never need one)
  std::unique_ptr<AvEncoder> av_;  // H.264 through libavcodec; MPEG-4 Part 2 where x264 cannot open
  bool h264_ = false;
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
