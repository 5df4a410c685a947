// Panels + chart strip -> one BGR frame.
#include "render/compose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "sim/state_palette.h"

namespace battswarm {
namespace {

const cv::Scalar kBackground{34, 30, 28};  // BGR, the frame around the panels
const cv::Scalar kHeaderText{240, 240, 240};
const cv::Scalar kHeaderDim{185, 185, 185};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(Srgb8 c) { return {double(c.b), double(c.g), double(c.r)}; }
int even(double v) { return std::max(2, int(std::lround(v / 2)) * 2); }

// the followed robot, clamped to the swarm
int followed(const RunConfig& cfg, const Snapshot& snap) {
  return std::clamp(cfg.render.follow_robot, 0, std::max(0, int(snap.robots.size()) - 1));
}

}  // namespace

Layout make_layout(int n, int W, int H, bool strip, bool legend) {
  if (n < 1 || n > 4) throw std::invalid_argument("a video has 1 to 4 panels (got " + std::to_string(n) + ")");
  Layout L;
  const int strip_h = strip ? even(0.30 * H) : 0;
  const int legend_h = !strip && legend ? even(std::max(16.0, 0.045 * H)) : 0;
  const int area_h = H - strip_h - legend_h;
  const int cols = n == 1 ? 1 : 2, rows = n <= 2 ? 1 : 2;
  const int cw = W / cols, ch = area_h / rows;
  const int header_h = even(std::max(18.0, (rows == 1 ? 0.062 : 0.05) * H));
  const int border = n > 1 ? std::max(2, int(std::lround(0.004 * H))) : 0;
  for (int i = 0; i < n; ++i) {
    const int x = (i % cols) * cw, y = (i / cols) * ch;
    L.panel.emplace_back(x, y, cw, ch);
    L.header.emplace_back(x + border, y, cw - 2 * border, header_h);
    L.view.emplace_back(x + border, y + header_h, cw - 2 * border, std::max(8, ch - header_h - border));
  }
  if (strip) L.strip = cv::Rect(0, H - strip_h, W, strip_h);
  if (legend_h > 0) L.legend = cv::Rect(0, H - legend_h, W, legend_h);
  return L;
}

std::string panel_label(const RunConfig& cfg) {
  return cfg.method + ", " + std::to_string(cfg.swarm.size) + " robots, seed " + std::to_string(cfg.seed);
}

double robot_pixels(const RunConfig& cfg, int vw, int vh) {
  Snapshot snap;  // no robots: a follow camera falls back to the overview, the worst case
  const Camera cam = make_camera(cfg, snap, vw, vh);
  const Eigen::Vector3d c(0.5 * cfg.arena.size_x, 0.5 * cfg.arena.size_y, 0.0);
  const Eigen::Vector2d a = project(cam, c, vw, vh), b = project(cam, c + Eigen::Vector3d(2 * cfg.robot.radius, 0, 0), vw, vh);
  return (a - b).norm();
}

Compositor::Compositor(std::vector<PanelSpec> panels, const ComposeOptions& opt, std::unique_ptr<ChartStrip> strip)
    : panels_(std::move(panels)), opt_(opt), strip_(std::move(strip)) {
  for (const PanelSpec& p : panels_) parse_camera(p.cfg.render.camera);  // throws on an unknown name
  layout_ = make_layout(int(panels_.size()), opt.width, opt.height, strip_ != nullptr, opt.legend);
  trails_.resize(panels_.size());
  frozen_.resize(panels_.size());
  kept_.resize(panels_.size());
  will_freeze_.assign(panels_.size(), false);
  will_keep_.assign(panels_.size(), -1e300);
  const cv::Rect& v = layout_.view[0];
  for (PanelSpec& p : panels_) {
    robot_px_.push_back(robot_pixels(p.cfg, v.width, v.height));
    // battery bars only where they can be read
    p.cfg.render.battery_bars = p.cfg.render.battery_bars && robot_px_.back() >= kBatteryBarPixels;
  }
  frame_.create(opt.height, opt.width, CV_8UC3);
}


std::string Compositor::size_warning() const {
  std::string out;
  const cv::Rect& v = layout_.view[0];
  for (size_t i = 0; i < panels_.size(); ++i)
    if (robot_px_[i] < kMinRobotPixels && parse_camera(panels_[i].cfg.render.camera) != CameraKind::Follow) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "robots are %.1f px across in a %dx%d panel (%s camera), below %.0f px their states are hard to "
                    "see: give a larger width/height%s or fewer panels",
                    robot_px_[i], v.width, v.height, panels_[i].cfg.render.camera.c_str(), kMinRobotPixels,
                    panels_[i].cfg.render.camera == "top" ? "" : ", camera=top");
      if (!out.empty()) out += "\n";
      out += buf;
      break;  // the panels share a size: one line says it
    }
  return out;
}

void Compositor::draw_views(Job& job, std::unique_ptr<GlRenderer>& gl, Scene& scene) const {
  for (size_t i = 0; i < panels_.size(); ++i) {
    if (job.views[i] != View::Draw) continue;
    const cv::Rect& v = layout_.view[i];
    if (!gl) gl = std::make_unique<GlRenderer>(v.width, v.height, opt_.msaa);
    build_scene(panels_[i].cfg, job.snaps[i], v.width, v.height, scene);
    scene.overlay.clear();  // the numbers are in the header band, off the arena
    scene.legend = false;
    gl->render(scene, job.images[i]);
    job.cameras[i] = scene.camera;
  }
}

void Compositor::finish_view(size_t i, Job& job) {
  const PanelSpec& p = panels_[i];
  const cv::Rect& v = layout_.view[i];
  const Snapshot& snap = job.snaps[i];
  const bool ended = job.ended[i];
  const Camera& camera = job.cameras[i];
  cv::Mat roi = frame_(v);
  if (job.views[i] == View::Frozen) {
    frozen_[i].copyTo(roi);
    return;
  }
  if (job.views[i] == View::Kept) {
    kept_[i].copyTo(roi);  // the same sample: the same picture (trails included)
    return;
  }
  job.images[i].copyTo(roi);
  // trails: the last trail_s seconds of each robot's path, fading into the floor's grey
  Trail& tr = trails_[i];
  if (opt_.trail_s > 0 && !ended) {
    if (tr.samples.empty() || tr.samples.back().first < snap.time_s - 1e-9) {
      std::vector<Eigen::Vector2f> xy(snap.robots.size());
      std::vector<RobotState> st(snap.robots.size());
      for (size_t r = 0; r < snap.robots.size(); ++r) {
        xy[r] = snap.robots[r].position.head<2>().cast<float>();
        st[r] = snap.robots[r].state;
      }
      tr.samples.emplace_back(snap.time_s, std::move(xy));
      tr.states.push_back(std::move(st));
    }
    while (!tr.samples.empty() && tr.samples.front().first < snap.time_s - opt_.trail_s - 1e-9) {
      tr.samples.pop_front();
      tr.states.pop_front();
    }
    const int thick = std::max(1, int(std::lround(v.height / 360.0)));
    const cv::Scalar floor(140, 140, 140);
    std::vector<cv::Point> px(snap.robots.size()), prev(snap.robots.size());
    for (size_t k = 0; k < tr.samples.size(); ++k) {
      const auto& [t, xy] = tr.samples[k];
      const double fade = std::clamp((snap.time_s - t) / opt_.trail_s, 0.0, 1.0);
      for (size_t r = 0; r < xy.size() && r < px.size(); ++r) {
        const Eigen::Vector2d q = project(camera, Eigen::Vector3d(xy[r].x(), xy[r].y(), 0.004), v.width, v.height);
        px[r] = cv::Point(int(std::lround(q.x())), int(std::lround(q.y())));
        if (k > 0 && tr.states[k][r] != RobotState::Lost) {
          const cv::Scalar c = bgr(state_color(tr.states[k][r]));
          cv::line(roi, prev[r], px[r], c * (1 - fade) + floor * fade, thick, cv::LINE_AA);
        }
      }
      std::swap(px, prev);
    }
  }
  // the followed robot: a ring and its id
  if (opt_.highlight && !snap.robots.empty()) {
    const int k = followed(p.cfg, snap);
    const Eigen::Vector3d& pos = snap.robots[size_t(k)].position;
    const Eigen::Vector2d q = project(camera, Eigen::Vector3d(pos.x(), pos.y(), p.cfg.robot.height), v.width, v.height);
    const cv::Point c(int(std::lround(q.x())), int(std::lround(q.y())));
    const int rad = std::max(7, int(std::lround(0.9 * robot_px_[i])));
    const int th = std::max(1, int(std::lround(v.height / 300.0)));
    cv::circle(roi, c, rad + th, {0, 0, 0}, th, cv::LINE_AA);
    cv::circle(roi, c, rad, {255, 255, 255}, th, cv::LINE_AA);
    const double fs = std::max(0.35, v.height / 900.0);
    char id[24];
    std::snprintf(id, sizeof id, "#%d", k);
    const cv::Point at(c.x + rad + 2, c.y - rad);
    cv::putText(roi, id, at, kFont, fs, {0, 0, 0}, th + 2, cv::LINE_AA);
    cv::putText(roi, id, at, kFont, fs, {255, 255, 255}, th, cv::LINE_AA);
  }
  if (opt_.reuse_views && !ended) {
    roi.copyTo(kept_[i]);
  }
  if (ended) {
    // frozen: the last frame, dimmed, marked; kept so it is drawn once
    roi.convertTo(roi, -1, 0.45, 10);
    char buf[128];
    std::snprintf(buf, sizeof buf, "ended at %.1f s%s%s", snap.time_s, p.ended_note.empty() ? "" : ": ", p.ended_note.c_str());
    const double fs = std::max(0.45, v.height / 520.0);
    const int th = std::max(1, int(std::lround(fs * 2)));
    int base = 0;
    const cv::Size ts = cv::getTextSize(buf, kFont, fs, th, &base);
    const cv::Point at((v.width - ts.width) / 2, (v.height + ts.height) / 2);
    cv::rectangle(roi, {at.x - 10, at.y - ts.height - 10, ts.width + 20, ts.height + base + 20}, {20, 20, 20}, cv::FILLED);
    cv::rectangle(roi, {at.x - 10, at.y - ts.height - 10, ts.width + 20, ts.height + base + 20}, {255, 255, 255}, th);
    cv::putText(roi, buf, at, kFont, fs, {255, 255, 255}, th, cv::LINE_AA);
    roi.copyTo(frozen_[i]);
  }
}

struct Compositor::Drawer {
  std::thread thread;
  std::mutex mutex;
  std::condition_variable cond;
  Job* job = nullptr;  // to draw; nullptr once drawn
  bool stop = false;
};

Compositor::~Compositor() {
  for (std::unique_ptr<Drawer>& d : drawers_) {
    if (!d) continue;
    {
      std::lock_guard<std::mutex> lock(d->mutex);
      d->stop = true;
    }
    d->cond.notify_all();
    d->thread.join();  // after the job it has: jobs_ outlive it
  }
}

const cv::Mat& Compositor::draw(double time_s, const std::vector<const Snapshot*>& snaps, const std::vector<bool>& ended) {
  if (waiting_) throw std::logic_error("Compositor::draw() while a pushed frame waits (flush() it first)");
  push(time_s, snaps, ended);
  return *flush();
}

const cv::Mat* Compositor::push(double time_s, const std::vector<const Snapshot*>& snaps, const std::vector<bool>& ended) {
  if (snaps.size() != panels_.size() || ended.size() != panels_.size())
    throw std::invalid_argument("Compositor: one snapshot and one ended flag per panel");
  const int64_t k = pushed_++;
  Job& job = jobs_[k % 2];  // its frame k - 2 was finished by the push of frame k - 1
  const size_t n = panels_.size();
  job.time_s = time_s;
  job.error = nullptr;
  job.snaps.resize(n);
  job.ended.assign(ended.begin(), ended.end());
  job.views.resize(n);
  job.images.resize(n);
  job.cameras.resize(n);
  bool draws = false;
  for (size_t i = 0; i < n; ++i) {
    job.snaps[i] = *snaps[i];
    // decided here, in frame order, what finish() will find kept by the frames before
    if (ended[i] && will_freeze_[i]) {
      job.views[i] = View::Frozen;
    } else if (opt_.reuse_views && !ended[i] && snaps[i]->time_s == will_keep_[i]) {
      job.views[i] = View::Kept;
    } else {
      job.views[i] = View::Draw;
      draws = true;
      if (ended[i]) will_freeze_[i] = true;
      if (opt_.reuse_views && !ended[i]) will_keep_[i] = snaps[i]->time_s;
    }
  }
  if (drawers_[k % 2]) {
    std::lock_guard<std::mutex> lock(drawers_[k % 2]->mutex);
    job.drawn = !draws;
  } else {
    job.drawn = !draws;
  }
  if (draws) {
    std::unique_ptr<Drawer>& d = drawers_[k % 2];
    if (!d) {
      d = std::make_unique<Drawer>();
      Drawer* dp = d.get();
      dp->thread = std::thread([this, dp] {
        std::unique_ptr<GlRenderer> gl;  // made, used and destroyed on this thread
        Scene scene;
        std::unique_lock<std::mutex> lock(dp->mutex);
        for (;;) {
          dp->cond.wait(lock, [&] { return dp->job || dp->stop; });
          if (!dp->job) break;
          Job* j = dp->job;
          lock.unlock();
          try {
            draw_views(*j, gl, scene);
          } catch (...) {
            j->error = std::current_exception();
          }
          lock.lock();
          j->drawn = true;
          dp->job = nullptr;
          dp->cond.notify_all();
        }
        lock.unlock();
        gl.reset();
      });
    }
    {
      std::lock_guard<std::mutex> lock(d->mutex);
      d->job = &job;
    }
    d->cond.notify_all();
  }
  const cv::Mat* out = waiting_ ? &finish_frame(k - 1) : nullptr;
  waiting_ = true;
  return out;
}

const cv::Mat* Compositor::flush() {
  if (!waiting_) return nullptr;
  waiting_ = false;
  return &finish_frame(pushed_ - 1);
}

const cv::Mat& Compositor::finish_frame(int64_t k) {
  Job& job = jobs_[k % 2];
  if (const std::unique_ptr<Drawer>& d = drawers_[k % 2]) {
    // under its lock: the drawer sets `drawn` (and `error` before it)
    std::unique_lock<std::mutex> lock(d->mutex);
    d->cond.wait(lock, [&] { return job.drawn; });
  }
  if (job.error) {
    waiting_ = false;
    std::rethrow_exception(std::exchange(job.error, nullptr));
  }
  finish(job);
  return frame_;
}

void Compositor::finish(Job& job) {
  const double time_s = job.time_s;
  frame_.setTo(kBackground);
  const bool many = panels_.size() > 1;
  for (size_t i = 0; i < panels_.size(); ++i) {
    const PanelSpec& p = panels_[i];
    const Snapshot& s = job.snaps[i];
    if (many) cv::rectangle(frame_, layout_.panel[i], bgr(p.color), std::max(2, int(std::lround(0.004 * opt_.height))));
    finish_view(i, job);
    // header: the label and the clock on line 1, the numbers on line 2, shrunk to fit
    const cv::Rect& h = layout_.header[i];
    const int pad = int(h.height * 0.22);
    char clock[48], following[32] = "", nums[192];
    std::snprintf(clock, sizeof clock, "t = %.1f s", time_s);
    if (opt_.highlight) std::snprintf(following, sizeof following, "   following #%d", followed(p.cfg, s));
    const double existed = double(s.resources_collected) + double(s.resources.size());
    std::snprintf(nums, sizeof nums, "collected %d (r %.2f)   alive %d/%zu   energy used %.2f%s", s.resources_collected,
                  existed > 0 ? s.resources_collected / existed : 0.0, s.robots_alive, s.robots.size(), s.energy_used,
                  following);
    const int mark = many ? int(h.height * 0.3) : 0;
    double fs = h.height / 62.0;
    const int th = std::max(1, int(std::lround(h.height / 32.0)));
    int base = 0;
    const auto width_at = [&](double f) {
      return std::max(cv::getTextSize(p.label, kFont, f, th, &base).width + cv::getTextSize(clock, kFont, f, th, &base).width +
                          mark + 3 * pad,
                      cv::getTextSize(nums, kFont, 0.85 * f, th, &base).width + 2 * pad);
    };
    if (const int w = width_at(fs); w > h.width) fs *= double(h.width) / w;
    const int y1 = h.y + int(h.height * 0.45), y2 = h.y + int(h.height * 0.90);
    int x = h.x + pad;
    if (many) {
      cv::rectangle(frame_, {x, y1 - mark, mark, mark}, bgr(p.color), cv::FILLED);
      x += mark + pad;
    }
    cv::putText(frame_, p.label, {x, y1}, kFont, fs, kHeaderText, th, cv::LINE_AA);
    const int cw = cv::getTextSize(clock, kFont, fs, th, &base).width;
    cv::putText(frame_, clock, {h.x + h.width - cw - pad, y1}, kFont, fs, kHeaderText, th, cv::LINE_AA);
    cv::putText(frame_, nums, {h.x + pad, y2}, kFont, fs * 0.85, kHeaderDim, th, cv::LINE_AA);
  }
  if (strip_) {
    strip_->draw(time_s, strip_img_);
    strip_img_.copyTo(frame_(layout_.strip));
  }
  if (!layout_.legend.empty()) {
    // the state legend, one row, under the panels
    const cv::Rect& L = layout_.legend;
    const double fs = L.height / 40.0;
    const int th = std::max(1, int(std::lround(L.height / 28.0))), sw = int(L.height * 0.5);
    int x = L.x + int(L.height * 0.4), base = 0;
    const int cy = L.y + L.height / 2;
    for (int s = 0; s < kNumStates; ++s) {
      const cv::Rect sq(x, cy - sw / 2, sw, sw);
      cv::rectangle(frame_, sq, bgr(state_color(RobotState(s))), cv::FILLED);
      cv::rectangle(frame_, sq, {150, 150, 150}, 1);
      x += sw + sw / 3;
      const char* name = state_name(RobotState(s));
      cv::putText(frame_, name, {x, cy + sw / 3}, kFont, fs, kHeaderText, th, cv::LINE_AA);
      x += cv::getTextSize(name, kFont, fs, th, &base).width + sw;
    }
  }
}

}  // namespace battswarm
