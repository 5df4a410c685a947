// H.264 (libx264) into MP4 through FFmpeg's libraries directly: OpenCV's VideoWriter cannot pass
// x264 its options (CRF, preset), so the quality setting would never reach the encoder. Where
// libx264 is missing, FFmpeg's own MPEG-4 Part 2 encoder ("mp4v"). And the check of a written
// video (its frame count and one decoded frame), through the same libraries: the program does not
// load OpenCV's videoio (and its 240 shared libraries, 0.2 s of every start) for it. AvEncoder and
// probe_video are handles: FFmpeg's libraries are loaded with the media module, on the first use
// (render/media_module.h).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace battswarm {

class EncoderDevice;

struct AvEncoderOptions {
  int crf = 23;                       // x264 constant rate factor, 0 (lossless) - 51; 23 is x264's own default
  std::string preset = "veryfast";    // x264 preset: encoding speed against file size at one quality
  bool mpeg4 = false;                 // FFmpeg's MPEG-4 Part 2 ("mp4v", fixed quantiser) instead of H.264
};

class AvEncoder {
 public:
  // Opens `file` (MP4, by its name) for width x height BGR frames at fps. Errors are
  // std::runtime_error of one line naming `named` (the file's final name; `file` may be a
  // temporary one), when the encoder or the file cannot be opened, or later a write fails.
  AvEncoder(const std::filesystem::path& file, const std::filesystem::path& named, int width, int height, double fps,
            const AvEncoderOptions& opt);
  ~AvEncoder();
  AvEncoder(const AvEncoder&) = delete;
  AvEncoder& operator=(const AvEncoder&) = delete;

  // Encodes one frame (BGR, width x height). Throws std::runtime_error on a failed write.
  void write(const cv::Mat& bgr);
  // Flushes the encoder and writes the MP4 index. Throws std::runtime_error on a failed write
  // (a full disk). Later calls do nothing.
  void close();

 private:
  std::unique_ptr<EncoderDevice> dev_;  // the encoder, in the media module (render/media_module.h)
};

// What a video file holds, as its container says: the video stream's frame count (-1 when the
// file cannot be opened or has no video stream) and the size of its first frame, decoded
// (0 x 0 when none decodes). Logs nothing.
struct VideoProbe {
  int frames = -1;
  int width = 0, height = 0;
};
VideoProbe probe_video(const std::filesystem::path& file);

}  // namespace battswarm
