// Packs a recorded run into the viewer page: typed arrays (little-endian, each 8-byte aligned) in
// one base64 blob, a JSON table of them, the state palette from sim/state_palette.h, and the
// bundled script. Layout: docs/view.md, "The data in the page".
#include "viewer/view_page.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "analysis/csv.h"
#include "battswarm_three.h"
#include "battswarm_version.h"
#include "sim/config_yaml.h"
#include "sim/robot_state.h"
#include "sim/state_palette.h"
#include "sim/trajectory.h"

namespace battswarm::viewer {
namespace {

namespace fs = std::filesystem;

// a 14-character field, replaced by the page's own size once it is assembled
constexpr std::string_view kSizeToken = "@@PAGE_BYTES@@";

// Typed arrays appended to one buffer; the table tells the page each one's type, offset, length.
class Blob {
 public:
  template <class T>
  void add(const std::string& name, const char* type, const std::vector<T>& v) {
    while (bytes_.size() % 8) bytes_.push_back(0);
    const size_t off = bytes_.size();
    bytes_.resize(off + v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(bytes_.data() + off, v.data(), v.size() * sizeof(T));
    table_ += (table_.empty() ? "" : ",") + std::string("\"") + name + "\":[\"" + type + "\"," +
              std::to_string(off) + "," + std::to_string(v.size()) + "]";
  }
  const std::string& bytes() const { return bytes_; }
  std::string table() const { return "{" + table_ + "}"; }

 private:
  std::string bytes_;
  std::string table_;
};

std::string base64(const std::string& in) {
  static const char* const k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t n = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
    out += k[n >> 18], out += k[(n >> 12) & 63], out += k[(n >> 6) & 63], out += k[n & 63];
  }
  if (i + 1 == in.size()) {
    const uint32_t n = uint32_t(uint8_t(in[i])) << 16;
    out += k[n >> 18], out += k[(n >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const uint32_t n = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8;
    out += k[n >> 18], out += k[(n >> 12) & 63], out += k[(n >> 6) & 63], out += '=';
  }
  return out;
}

// A JSON string; '<' escaped so that no text closes the <script> that holds the JSON.
std::string json_str(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += char(c);
    else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += char(c);
  }
  return out + "\"";
}

std::string json_num(double v) { return std::isfinite(v) ? format_double(v) : "null"; }

// The samples kept: every k-th recorded one inside the window, and the window's last.
struct Frames {
  std::vector<double> t, used;
  std::vector<int32_t> r, alive;
  std::vector<float> x, y;
  std::vector<int16_t> yaw;     // rad * 32767 / pi
  std::vector<uint8_t> state;   // RobotState | carrying << 4
  std::vector<uint16_t> battery, eu;  // * 65535, as in trajectory.bin
  std::vector<uint32_t> res_off{0};
  std::vector<float> res_x, res_y;
  std::vector<uint8_t> res_carried;
  int recorded = 0;
  void push(const Snapshot& s, const std::vector<int>& ids) {
    t.push_back(s.time_s), used.push_back(s.energy_used);
    r.push_back(s.resources_collected), alive.push_back(s.robots_alive);
    for (int id : ids) {
      const RobotSnapshot& b = s.robots[size_t(id)];
      x.push_back(float(b.position.x())), y.push_back(float(b.position.y()));
      const auto& q = b.orientation;
      const double heading = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
      yaw.push_back(int16_t(std::lround(std::clamp(heading / M_PI, -1.0, 1.0) * 32767.0)));
      state.push_back(uint8_t(uint8_t(b.state) | (b.carrying ? 0x10 : 0)));
      battery.push_back(uint16_t(std::lround(std::clamp(b.battery, 0.0, 1.0) * 65535.0)));
      eu.push_back(uint16_t(std::lround(std::clamp(b.EU, 0.0, 1.0) * 65535.0)));
    }
    for (const ResourceSnapshot& q : s.resources) {
      res_x.push_back(float(q.position.x())), res_y.push_back(float(q.position.y()));
      res_carried.push_back(q.carried ? 1 : 0);
    }
    res_off.push_back(uint32_t(res_x.size()));
  }
};

Frames read_frames(const fs::path& traj, const RunConfig& cfg, const Options& opt, const std::vector<int>& ids, int k) {
  TrajectoryReader reader(traj, cfg);
  Frames f;
  Snapshot snap, last;
  bool pending = false;  // `last` is in the window but not kept yet
  int in_window = 0;
  while (reader.next(snap)) {
    ++f.recorded;
    if (snap.time_s < opt.from_s - 1e-9 || snap.time_s > opt.to_s + 1e-9) continue;
    if (in_window++ % k == 0) f.push(snap, ids), pending = false;
    else last = snap, pending = true;
  }
  if (pending) f.push(last, ids);
  return f;
}

struct Series {
  std::vector<double> t, energy_in, energy_used;
  std::vector<int32_t> r, counts;  // counts: kNumStates per row
};

Series read_timeseries(const fs::path& file) {
  const auto tab = analysis::CsvTable::read(file.string());
  const char* const kStates[kNumStates] = {"searching", "collecting", "retreating", "charging", "resting", "retired", "lost"};
  tab.require({"time_s", "resources_collected", "energy_in", "energy_used", "searching", "collecting",
               "retreating", "charging", "resting", "retired", "lost"});
  tab.require_ascending(tab.col("time_s"));
  Series s;
  size_t cs[kNumStates];
  for (int i = 0; i < kNumStates; ++i) cs[i] = tab.col(kStates[i]);
  const size_t ct = tab.col("time_s"), cr = tab.col("resources_collected"), ci = tab.col("energy_in"), cu = tab.col("energy_used");
  for (size_t row = 0; row < tab.rows(); ++row) {
    s.t.push_back(tab.num(row, ct));
    s.r.push_back(int32_t(tab.id(row, cr)));
    s.energy_in.push_back(tab.num(row, ci));
    s.energy_used.push_back(tab.num(row, cu));
    for (int i = 0; i < kNumStates; ++i) s.counts.push_back(int32_t(tab.id(row, cs[i])));
  }
  return s;
}

struct Rounds {
  std::vector<uint32_t> robot, round;
  std::vector<double> leave, ret;
  std::vector<uint8_t> success;
  std::vector<float> dE, EL_before, C_before, EL_after, C_after;
};

Rounds read_rounds(const fs::path& file, const std::vector<int>& ids, int swarm_size) {
  const auto tab = analysis::CsvTable::read(file.string());
  tab.require({"robot", "round", "t_leave_s", "t_return_s", "f", "dE", "EL_before", "C_before", "EL_after", "C_after"});
  std::vector<char> kept(size_t(swarm_size), 0);
  for (int id : ids) kept[size_t(id)] = 1;
  const size_t c_robot = tab.col("robot"), c_round = tab.col("round"), c_leave = tab.col("t_leave_s"),
               c_ret = tab.col("t_return_s"), c_f = tab.col("f"), c_dE = tab.col("dE"), c_el0 = tab.col("EL_before"),
               c_c0 = tab.col("C_before"), c_el1 = tab.col("EL_after"), c_c1 = tab.col("C_after");
  const auto opt = [&](size_t row, size_t c) { return float(tab.num_opt(row, c).value_or(NAN)); };
  Rounds r;
  for (size_t row = 0; row < tab.rows(); ++row) {
    const uint64_t id = tab.id(row, c_robot);
    if (id >= uint64_t(swarm_size))
      throw analysis::InputError(tab.where(row, c_robot) + ": robot " + std::to_string(id) +
                                 " is not in the run (expected 0 to " + std::to_string(swarm_size - 1) + ")");
    if (!kept[size_t(id)]) continue;
    r.robot.push_back(uint32_t(id));
    r.round.push_back(uint32_t(tab.id(row, c_round)));
    r.leave.push_back(tab.num(row, c_leave));
    r.ret.push_back(tab.num(row, c_ret));
    r.success.push_back(tab.num(row, c_f) > 0.5 ? 1 : 0);
    r.dE.push_back(opt(row, c_dE));
    r.EL_before.push_back(opt(row, c_el0)), r.C_before.push_back(opt(row, c_c0));
    r.EL_after.push_back(opt(row, c_el1)), r.C_after.push_back(opt(row, c_c1));
  }
  return r;
}

std::string mb(size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", double(bytes) / 1e6);
  return buf;
}

// "0-15,40": the kept ids as ranges
std::string id_ranges(const std::vector<int>& ids) {
  std::string s;
  for (size_t i = 0; i < ids.size();) {
    size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!s.empty()) s += ',';
    s += std::to_string(ids[i]);
    if (j > i) s.append("-").append(std::to_string(ids[j]));
    i = j + 1;
  }
  return s;
}

// Splits `tpl` at each of `tokens` in order; each must occur exactly once.
std::vector<std::string_view> split_template(std::string_view tpl, const std::vector<std::string_view>& tokens) {
  std::vector<std::string_view> parts;
  for (std::string_view tok : tokens) {
    const size_t at = tpl.find(tok);
    if (at == std::string_view::npos || tpl.find(tok, at + 1) != std::string_view::npos)
      throw std::logic_error("viewer page template: " + std::string(tok) + " must occur once");
    parts.push_back(tpl.substr(0, at));
    tpl = tpl.substr(at + tok.size());
  }
  parts.push_back(tpl);
  return parts;
}

// The script as inlined: no text in it may end the <script> element.
std::string inline_script(std::string_view js) {
  std::string s(js);
  for (size_t at = 0; (at = s.find("</script", at)) != std::string::npos; at += 2) s.replace(at, 2, "<\\/");
  return s;
}

std::string assemble(const RunConfig& cfg, const Options& opt, const std::vector<int>& ids, int k,
                     double page_stride, const Frames& f, const Series& ts, const Rounds& rd,
                     const std::vector<std::string>& notes, const TrajectoryHeader& header) {
  Blob blob;
  blob.add("t", "f64", f.t), blob.add("used", "f64", f.used);
  blob.add("r", "i32", f.r), blob.add("alive", "i32", f.alive);
  blob.add("x", "f32", f.x), blob.add("y", "f32", f.y), blob.add("yaw", "i16", f.yaw);
  blob.add("state", "u8", f.state), blob.add("battery", "u16", f.battery), blob.add("eu", "u16", f.eu);
  blob.add("res_off", "u32", f.res_off), blob.add("res_x", "f32", f.res_x), blob.add("res_y", "f32", f.res_y);
  blob.add("res_carried", "u8", f.res_carried);
  blob.add("ts_t", "f64", ts.t), blob.add("ts_r", "i32", ts.r), blob.add("ts_counts", "i32", ts.counts);
  blob.add("ts_energy_in", "f64", ts.energy_in), blob.add("ts_energy_used", "f64", ts.energy_used);
  blob.add("rd_robot", "u32", rd.robot), blob.add("rd_round", "u32", rd.round);
  blob.add("rd_leave", "f64", rd.leave), blob.add("rd_return", "f64", rd.ret), blob.add("rd_f", "u8", rd.success);
  blob.add("rd_dE", "f32", rd.dE), blob.add("rd_EL_before", "f32", rd.EL_before), blob.add("rd_C_before", "f32", rd.C_before);
  blob.add("rd_EL_after", "f32", rd.EL_after), blob.add("rd_C_after", "f32", rd.C_after);

  std::string palette, names;
  for (int s = 0; s < kNumStates; ++s) {
    const Srgb8 c = kStateColors[size_t(s)];
    palette += (s ? "," : "") + std::string("[") + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "]";
    names += (s ? "," : "") + json_str(state_name(RobotState(s)));
  }
  std::string id_list;
  for (size_t i = 0; i < ids.size(); ++i) id_list += (i ? "," : "") + std::to_string(ids[i]);
  std::string note_list;
  for (size_t i = 0; i < notes.size(); ++i) note_list += (i ? "," : "") + json_str(notes[i]);
  const auto& a = cfg.arena;
  std::string meta = "{";
  meta += "\"battswarm\":" + json_str(BATTSWARM_VERSION) + ",\"three\":" + json_str(three_version());
  meta += ",\"title\":" + json_str(opt.title) + ",\"method\":" + json_str(header.method);
  meta += ",\"seed\":" + std::to_string(cfg.seed) + ",\"swarm_size\":" + std::to_string(cfg.swarm.size);
  meta += ",\"robots\":[" + id_list + "],\"frames\":" + std::to_string(f.t.size());
  meta += ",\"recorded_samples\":" + std::to_string(f.recorded) + ",\"recorded_stride_s\":" + json_num(header.stride_s);
  meta += ",\"stride_s\":" + json_num(page_stride) + ",\"stride_k\":" + std::to_string(k);
  meta += ",\"arena\":{\"size_x\":" + json_num(a.size_x) + ",\"size_y\":" + json_num(a.size_y) +
          ",\"wall_height\":" + json_num(a.wall_height) + ",\"wall_thickness\":" + json_num(a.wall_thickness) +
          ",\"nest_x\":" + json_num(a.nest_center.x) + ",\"nest_y\":" + json_num(a.nest_center.y) +
          ",\"nest_w\":" + json_num(a.nest_size.x) + ",\"nest_h\":" + json_num(a.nest_size.y) +
          ",\"light_height\":" + json_num(a.light_height) + "}";
  meta += ",\"robot_radius\":" + json_num(cfg.robot.radius) + ",\"robot_height\":" + json_num(cfg.robot.height);
  meta += ",\"resource_size\":" + json_num(cfg.resources.size);
  meta += ",\"EL_init\":" + json_num(cfg.adaptive.EL_init) + ",\"C_init\":" + json_num(cfg.adaptive.C_init);
  meta += ",\"palette\":[" + palette + "],\"state_names\":[" + names + "]";
  meta += ",\"notes\":[" + note_list + "],\"page_bytes\":\"" + std::string(kSizeToken) + "\"";
  meta += ",\"arrays\":" + blob.table() + "}";

  const auto parts = split_template(page_template(), {"@@TITLE@@", "@@META@@", "@@DATA@@", "@@SCRIPT@@"});
  std::string html;
  const std::string data = base64(blob.bytes());
  const std::string script = inline_script(script_bundle());
  html.reserve(parts[0].size() + meta.size() + data.size() + script.size() + 4096);
  std::string title = "battswarm view: " + opt.title;
  std::string esc_title;
  for (char c : title) esc_title += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
  html.append(parts[0]).append(esc_title).append(parts[1]).append(meta).append(parts[2]).append(data);
  html.append(parts[3]).append(script).append(parts[4]);
  // the page states its own size: the digits fill the token's fixed width
  const size_t at = html.find(kSizeToken, parts[0].size() + esc_title.size() + parts[1].size());
  char digits[32];
  std::snprintf(digits, sizeof digits, "%14zu", html.size());
  html.replace(at, kSizeToken.size(), digits);
  return html;
}

}  // namespace

const char* three_version() { return BATTSWARM_THREE_VERSION; }

Page build_page(const fs::path& run_dir, const RunConfig& cfg, const Options& opt) {
  const fs::path traj = run_dir / "trajectory.bin";
  // the header and end record first: a file cut short fails before anything else is read
  TrajectoryHeader header;
  TrajectoryEnd end;
  {
    TrajectoryReader probe(traj, cfg);
    header = probe.header();
    end = probe.end();
  }
  const int n = int(header.robots);
  std::vector<int> ids = opt.robots;
  for (int id : ids)
    if (id >= n)
      throw ViewError("--robots: robot " + std::to_string(id) + " is not in the run (got " + std::to_string(id) +
                      ", expected 0 to " + std::to_string(n - 1) + ")");
  if (ids.empty())
    for (int i = 0; i < n; ++i) ids.push_back(i);
  if (opt.window_given && opt.from_s > end.last_time_s + 1e-9)
    throw ViewError("--window: starts after the end of the recording (got " + format_double(opt.from_s) +
                    " s, expected <= " + format_double(end.last_time_s) + " s, the last sample of " + traj.string() + ")");

  const Series ts = read_timeseries(run_dir / "timeseries.csv");
  const Rounds rd = read_rounds(run_dir / "rounds.csv", ids, n);

  const double s0 = header.stride_s;
  int k = opt.stride_s > 0 ? std::max(1, int(std::lround(opt.stride_s / s0))) : 1;
  const int k_asked = k;
  Page page;
  for (int attempt = 0;; ++attempt) {
    const Frames f = read_frames(traj, cfg, opt, ids, k);
    std::vector<std::string> notes;
    if (opt.window_given)
      notes.push_back("time window " + format_double(f.t.empty() ? opt.from_s : f.t.front()) + " to " +
                      format_double(f.t.empty() ? opt.to_s : f.t.back()) + " s of " + format_double(end.last_time_s) + " s");
    if (int(ids.size()) < n) notes.push_back("robots " + id_ranges(ids) + " of " + std::to_string(n));
    if (k > k_asked)
      notes.push_back("every " + std::to_string(k) + (k == 2 ? "nd" : k == 3 ? "rd" : "th") + " sample (" +
                      format_double(k * s0) + " s apart, of the recorded " + format_double(s0) + " s), to stay under " +
                      mb(opt.max_bytes) + " (--max-mb)");
    else if (k > 1)
      notes.push_back("every " + std::to_string(k) + (k == 2 ? "nd" : k == 3 ? "rd" : "th") + " sample (" +
                      format_double(k * s0) + " s apart, --stride), of the recorded " + format_double(s0) + " s");
    if (f.t.empty()) throw ViewError("--window: no sample of the recording in it (" + traj.string() + " has samples every " + format_double(s0) + " s)");
    std::string html = assemble(cfg, opt, ids, k, k * s0, f, ts, rd, notes, header);
    // a coarser stride until the page fits: what is not per-sample (the script, the series, the
    // rounds) stays, the samples' share shrinks as 1/k
    if (html.size() > opt.max_bytes && f.t.size() > 2 && attempt < 8) {
      const double fixed = double(script_bundle().size()) + 65536.0 +
                           4.0 / 3.0 * double(ts.t.size() * (24 + 4 * kNumStates) + rd.robot.size() * 45);
      if (fixed >= double(opt.max_bytes))
        throw ViewError("--max-mb: the page needs more than " + mb(opt.max_bytes) + " without its samples (" +
                        mb(size_t(fixed)) + " for the script, timeseries.csv and rounds.csv)");
      const double per_k = (double(html.size()) - fixed) * k;
      k = std::max(k + 1, int(std::ceil(per_k / (double(opt.max_bytes) - fixed) * 1.01)));
      continue;
    }
    page.html = std::move(html);
    page.notes = std::move(notes);
    page.robots = int(ids.size());
    page.samples = int(f.t.size());
    page.recorded_samples = f.recorded;
    page.stride_s = k * s0;
    return page;
  }
}

}  // namespace battswarm::viewer
