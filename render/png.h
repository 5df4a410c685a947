// A BGR image as PNG bytes (8-bit RGB), by Cairo's PNG writer: OpenCV's imgcodecs would load GDAL
// and about 130 more shared libraries into every start of the program for it (docs/render.md).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace battswarm {

// The PNG of `bgr` (CV_8UC3) into `png`; false when it cannot be encoded (another type, a size
// Cairo refuses, out of memory).
bool encode_png(const cv::Mat& bgr, std::vector<unsigned char>& png);

}  // namespace battswarm
