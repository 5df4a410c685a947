// The video writer and its check through FFmpeg's libraries: H.264 and the MPEG-4 Part 2
// fallback both write what probe_video reads back (frame count, first frame's size), and a
// damaged or missing file reads as such. No OpenCV videoio here: this executable does not load it.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/av_encoder.h"
#include "tests/app/app_test_util.h"

namespace fs = std::filesystem;

namespace battswarm {
namespace {

using testing::TempDir;

// n frames of a moving gradient, w x h, into file
void write_video(const fs::path& file, int n, int w, int h, bool mpeg4) {
  AvEncoderOptions o;
  o.mpeg4 = mpeg4;
  AvEncoder enc(file, file, w, h, 10, o);
  cv::Mat frame(h, w, CV_8UC3);
  for (int k = 0; k < n; ++k) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) frame.at<cv::Vec3b>(y, x) = cv::Vec3b(uint8_t(x + 3 * k), uint8_t(y), uint8_t(128));
    enc.write(frame);
  }
  enc.close();
}

TEST(AvEncoder, H264AndMpeg4AreReadBackWithTheirFrameCountAndSize) {
  TempDir dir;
  for (const bool mpeg4 : {false, true}) {
    const fs::path f = dir / (mpeg4 ? "m.mp4" : "h.mp4");
    write_video(f, 13, 96, 64, mpeg4);
    const VideoProbe p = probe_video(f);
    EXPECT_EQ(p.frames, 13) << f;
    EXPECT_EQ(p.width, 96) << f;
    EXPECT_EQ(p.height, 64) << f;
  }
}

TEST(AvEncoder, ACutShortOrForeignFileIsNotReadAsAWholeVideo) {
  TempDir dir;
  const fs::path f = dir / "v.mp4";
  write_video(f, 20, 64, 48, false);
  const uintmax_t size = fs::file_size(f);
  // the MP4 index is at the end: without it no frame count is read
  fs::resize_file(f, size / 2);
  EXPECT_LT(probe_video(f).frames, 20);
  std::ofstream(dir / "text.mp4") << "not a video\n";
  EXPECT_EQ(probe_video(dir / "text.mp4").frames, -1);
  EXPECT_EQ(probe_video(dir / "missing.mp4").frames, -1);
}

TEST(AvEncoder, AFrameOfAnotherSizeIsRefusedWithTheFilesName) {
  TempDir dir;
  AvEncoder enc(dir / "v.tmp.mp4", dir / "v.mp4", 64, 48, 10, {});
  try {
    enc.write(cv::Mat(40, 64, CV_8UC3, cv::Scalar(0, 0, 0)));
    FAIL() << "a 64x40 frame was taken by a 64x48 video";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "v.mp4").string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace battswarm
