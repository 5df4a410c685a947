// H.264 (libx264) into MP4 through FFmpeg's libraries directly: OpenCV's VideoWriter cannot pass
// x264 its options (CRF, preset), so the quality setting would never reach the encoder.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace battswarm {

struct AvEncoderOptions {
  int crf = 23;                       // x264 constant rate factor, 0 (lossless) - 51; 23 is x264's own default
  std::string preset = "veryfast";    // x264 preset: encoding speed against file size at one quality
};

class AvEncoder {
 public:
  // Opens `file` (MP4, by its name) for width x height BGR frames at fps. Errors are
  // std::runtime_error of one line naming `named` (the file's final name; `file` may be a
  // temporary one), when libx264 or the file cannot be opened, or later a write fails.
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
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace battswarm
