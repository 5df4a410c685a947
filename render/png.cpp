// BGR -> Cairo RGB24 surface -> PNG stream into memory.
#include "render/png.h"

#include <cairo.h>
#include <opencv2/imgproc.hpp>

namespace battswarm {

bool encode_png(const cv::Mat& bgr, std::vector<unsigned char>& png) {
  if (bgr.type() != CV_8UC3 || bgr.empty()) return false;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, bgr.cols, bgr.rows);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return false;
  }
  cairo_surface_flush(surface);
  // RGB24 is a native-endian 0xXXRRGGBB word a pixel: bytes B, G, R, X here (little-endian)
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "RGB24's byte order is assumed little-endian");
  cv::Mat bgrx(bgr.rows, bgr.cols, CV_8UC4, cairo_image_surface_get_data(surface),
               size_t(cairo_image_surface_get_stride(surface)));
  cv::cvtColor(bgr, bgrx, cv::COLOR_BGR2BGRA);
  cairo_surface_mark_dirty(surface);
  png.clear();
  const auto append = [](void* to, const unsigned char* data, unsigned int n) {
    auto* v = static_cast<std::vector<unsigned char>*>(to);
    v->insert(v->end(), data, data + n);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, append, &png);
  cairo_surface_destroy(surface);
  return st == CAIRO_STATUS_SUCCESS && !png.empty();
}

}  // namespace battswarm
