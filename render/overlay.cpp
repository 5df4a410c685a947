// Overlay drawn into the final (downsampled) frame, so text is crisp at any resolution.
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "render/gl_osmesa.h"

namespace battswarm {
namespace {

cv::Scalar bgr(const Eigen::Vector4f& c) {
  return {255.0 * c[2], 255.0 * c[1], 255.0 * c[0]};
}

// Darkens a rectangle (clipped to the image) so text on it reads on any background.
void backing(cv::Mat& img, cv::Rect r) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.area() <= 0) return;
  cv::Mat roi = img(r);
  roi.convertTo(roi, -1, 0.35, 6);
}

}  // namespace

void draw_overlay(cv::Mat& img, const std::vector<std::string>& lines, bool legend) {
  const double k = img.rows / 720.0;  // 1 at 720p
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = 0.62 * k;
  const int thick = std::max(1, int(std::lround(1.5 * k)));
  const int pad = std::max(2, int(std::lround(10 * k)));
  int base = 0;
  const int line_h = cv::getTextSize("Ag", font, scale, thick, &base).height + base + pad / 2;

  if (!lines.empty()) {
    int w = 0;
    for (const std::string& s : lines) w = std::max(w, cv::getTextSize(s, font, scale, thick, &base).width);
    const int x0 = pad, y0 = pad;
    backing(img, {x0, y0, w + 2 * pad, int(lines.size()) * line_h + pad});
    for (size_t i = 0; i < lines.size(); ++i)
      cv::putText(img, lines[i], {x0 + pad, y0 + pad / 2 + int(i + 1) * line_h - base}, font, scale,
                  {240, 240, 240}, thick, cv::LINE_AA);
  }
  if (legend) {
    // LED legend, one row: a swatch and the state's name per state
    const double ls = 0.5 * k;
    const int lt = std::max(1, int(std::lround(1.2 * k)));
    const int sw = std::max(4, int(std::lround(14 * k)));
    int lb = 0;
    const int th = cv::getTextSize("Ag", font, ls, lt, &lb).height;
    int x = 2 * pad, total = pad;
    for (int s = 0; s < kNumStates; ++s)
      total += sw + pad / 2 + cv::getTextSize(state_name(RobotState(s)), font, ls, lt, &lb).width + pad;
    const int h = std::max(sw, th + lb) + pad;
    const int y0 = img.rows - pad - h;
    backing(img, {pad, y0, total, h});
    for (int s = 0; s < kNumStates; ++s) {
      const RobotState st = RobotState(s);
      const int cy = y0 + h / 2;
      const cv::Rect swatch(x, cy - sw / 2, sw, sw);
      cv::rectangle(img, swatch, bgr(led_color(st)), cv::FILLED);
      cv::rectangle(img, swatch, {150, 150, 150}, 1);
      x += sw + pad / 2;
      cv::putText(img, state_name(st), {x, cy + th / 2}, font, ls, {230, 230, 230}, lt, cv::LINE_AA);
      x += cv::getTextSize(state_name(st), font, ls, lt, &lb).width + pad;
    }
  }
}

}  // namespace battswarm
