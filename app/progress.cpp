// Progress lines: rate and ETA from the wall time since the start.
#include "app/progress.h"

#include <cmath>
#include <unistd.h>

namespace battswarm {

namespace {
// main() swaps stderr for a filtering stream without a descriptor (fileno -1): its terminal is fd 2's
bool is_terminal(FILE* out) {
  const int fd = ::fileno(out);
  return ::isatty(fd >= 0 ? fd : out == stderr ? STDERR_FILENO : -1) != 0;
}
}  // namespace

Progress::Progress(std::string label, double total, std::string unit, FILE* out)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), out_(out),
      tty_(is_terminal(out)), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (live_line_) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

namespace {
std::string duration_text(double s) {
  char buf[64];
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}
}  // namespace

std::string Progress::format(const std::string& label, double done, double total,
                             const std::string& unit, int failed, double elapsed_s) {
  char buf[256];
  std::string text = label + ": ";
  std::snprintf(buf, sizeof buf, "%.0f/%.0f %s", done, total, unit.c_str());
  text += buf;
  if (failed > 0) text += ", " + std::to_string(failed) + " failed";
  if (done > 0 && elapsed_s > 0) {
    std::snprintf(buf, sizeof buf, ", %.1f %s/min", done / elapsed_s * 60.0, unit.c_str());
    text += buf;
    text += done < total ? ", ETA " + duration_text((total - done) * elapsed_s / done)
                         : ", took " + duration_text(elapsed_s);
  } else {
    text += ", ETA --";
  }
  return text;
}

std::string Progress::format_early(const std::string& label, double done, double total, const std::string& unit,
                                  const std::string& why, double elapsed_s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: stopped early at %.0f/%.0f %s (%s), took %s", label.c_str(), done, total,
                unit.c_str(), why.c_str(), duration_text(elapsed_s).c_str());
  return buf;
}

bool Progress::plain_due(double now_s, double last_s, double done, double last_done, double total) {
  if (now_s - last_s >= 10.0) return true;
  return total > 0 && std::floor(done * 10 / total) > std::floor(last_done * 10 / total);
}

void Progress::update(double done, int failed) {
  const double now = elapsed();
  if (tty_) {
    // at most 10 redraws a second, so a fast loop does not flood the terminal
    if (now - last_s_ < 0.1 && done < total_) return;
    std::fprintf(out_, "\r%s\033[K", format(label_, done, total_, unit_, failed, now).c_str());
    live_line_ = true;
  } else {
    if (!plain_due(now, last_s_, done, last_done_, total_)) return;
    std::fprintf(out_, "%s\n", format(label_, done, total_, unit_, failed, now).c_str());
  }
  std::fflush(out_);
  last_s_ = now;
  last_done_ = done;
}

void Progress::note(const std::string& line) {
  std::fprintf(out_, live_line_ ? "\r\033[K%s\n" : "%s\n", line.c_str());
  std::fflush(out_);
  live_line_ = false;
  last_s_ = -1e9;  // redraw at the next update
}

void Progress::finish(double done, int failed) {
  if (!tty_ && last_done_ == done && last_s_ > -1e8) return;  // the last plain line said it all
  const std::string line = format(label_, done, total_, unit_, failed, elapsed());
  std::fprintf(out_, tty_ ? "\r%s\033[K\n" : "%s\n", line.c_str());
  std::fflush(out_);
  live_line_ = false;
}

void Progress::finish_early(double done, const std::string& why) {
  // always printed: the last plain line said where the job was, not that it ended
  const std::string line = format_early(label_, done, total_, unit_, why, elapsed());
  std::fprintf(out_, tty_ ? "\r%s\033[K\n" : "%s\n", line.c_str());
  std::fflush(out_);
  live_line_ = false;
}

}  // namespace battswarm
