#include "sim/recorder.h"

#include <array>
#include <vector>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <stdexcept>

#include "sim/formats.h"
#include "sim/method.h"

namespace battswarm {

using formats::number;
using formats::time_number;

namespace {
// One more cell of a CSV row (appended in place: `"," + text` trips GCC 12's -Wrestrict).
void cell(std::string& row, const std::string& text) {
  row += ',';
  row += text;
}
}  // namespace

CsvFile::CsvFile(const std::filesystem::path& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path.string() + ": cannot open for writing");
}
CsvFile::~CsvFile() {
  if (f_) std::fclose(f_);
}
void CsvFile::close() {
  if (!f_) return;
  const bool bad = std::ferror(f_) != 0;
  const bool close_failed = std::fclose(f_) != 0;
  f_ = nullptr;
  // errno still holds the failed write's reason (no space left, file too large)
  if (bad || close_failed) throw std::runtime_error(path_.string() + ": write failed: " + std::strerror(errno));
}

RunSummary summarize(const Model& model, const World& w, int rounds, const EqualWork& equal_work) {
  RunSummary s;
  s.method = model.config.method;
  s.swarm_size = model.robots;
  s.seed = model.config.seed;
  s.ticks = w.tick;
  s.sim_seconds = double(w.tick) * model.dt;
  s.stop_reason = stop_reason_name(w.stop);
  s.resources_collected = w.collected;
  s.resources_existed = w.spawned;
  const EnergyTotals t = energy_totals(w);
  s.energy_used = to_fraction(t.used);
  s.energy_left = to_fraction(t.left);
  s.energy_in = to_fraction(t.in);
  s.eta = s.sim_seconds > 0 ? s.resources_collected / s.sim_seconds : 0.0;
  // eta' = r / sum(E_d + E_b); E_d + E_b == E_in exactly in energy units
  s.eta_prime = t.used + t.left > 0 ? s.resources_collected / to_fraction(t.used + t.left) : 0.0;
  for (int i = 0; i < model.robots; ++i) {
    s.robots_lost += w.lost[i] ? 1 : 0;
    s.robots_retired += (!w.lost[i] && w.ctrl[i].state == RobotState::Retired) ? 1 : 0;
  }
  s.rounds = rounds;
  s.energy_start = to_fraction(w.energy_start);
  s.energy_charged = to_fraction(t.in - w.energy_start);
  if (equal_work.reached) {
    s.equal_work_seconds = double(equal_work.tick) * model.dt;
    s.equal_work_energy_in = to_fraction(equal_work.energy_in);
    s.eta_prime_equal_work = model.config.output.equal_work_resources / *s.equal_work_energy_in;
  }
  s.numerical_faults = w.physics->numerical_faults();
  return s;
}

Recorder::Recorder(const Model& model, const std::filesystem::path& dir)
    : model_(model), dir_(dir) {
  with_P_ = model.controller.method->rounds_P;
  with_Ts_ = model.controller.method->rounds_Ts;
  if (model.config.output.timeseries) {
    timeseries_.emplace(dir / "timeseries.csv");
    std::fprintf(timeseries_->get(),
                 "tick,time_s,searching,collecting,retreating,charging,resting,retired,lost,"
                 "resources_collected,energy_in,energy_used,energy_left\n");
  }
  if (model.config.output.rounds) {
    rounds_.emplace(dir / "rounds.csv");
    std::fprintf(rounds_->get(),
                 "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,"
                 "EU_after,eee,nest_delay_s%s%s\n",
                 with_P_ ? ",P" : "", with_Ts_ ? ",Ts_s" : "");
  }
}

void Recorder::begin(const World& w) {
  if (timeseries_) timeseries_row(w);
}

void Recorder::timeseries_row(const World& w) {
  std::array<int, kNumStates> counts{};
  for (int i = 0; i < model_.robots; ++i)
    ++counts[size_t(w.lost[i] ? RobotState::Lost : w.ctrl[i].state)];
  const EnergyTotals t = energy_totals(w);
  std::string row = std::to_string(w.tick);
  cell(row, time_number(double(w.tick) * model_.dt));
  for (int c : counts) cell(row, std::to_string(c));
  cell(row, std::to_string(w.collected));
  for (double x : {to_fraction(t.in), to_fraction(t.used), to_fraction(t.left)}) cell(row, number(x));
  row += '\n';
  std::fputs(row.c_str(), timeseries_->get());
  last_row_tick_ = w.tick;
}

void Recorder::after_tick(const World& w) {
  rounds_count_ += int(w.events.rounds.size());
  if (!equal_work_.reached && w.collected >= model_.config.output.equal_work_resources)
    equal_work_ = {true, w.tick, energy_totals(w).in};
  if (rounds_)
    for (const RoundRecord& r : w.events.rounds) write_round(r);
  if (timeseries_ && w.tick % model_.ticks_per_second == 0) timeseries_row(w);
}

void Recorder::write_round(const RoundRecord& r) {
  std::string row = std::to_string(r.robot);
  cell(row, std::to_string(r.round));
  cell(row, time_number(r.t_leave_s));
  cell(row, time_number(r.t_return_s));
  cell(row, std::to_string(r.f));
  cell(row, std::to_string(r.v));
  for (double x : {r.dE, r.EL_before, r.C_before, r.EL_after, r.C_after, r.EU_after}) cell(row, number(x));
  cell(row, std::to_string(r.eee));
  cell(row, time_number(r.nest_delay_s));
  if (with_P_) cell(row, number(r.P));
  if (with_Ts_) cell(row, number(r.Ts_s));
  row += '\n';
  std::fputs(row.c_str(), rounds_->get());
}

RunSummary Recorder::finish(const World& w) {
  if (timeseries_) {
    if (last_row_tick_ != w.tick) timeseries_row(w);
    timeseries_->close();
  }
  if (rounds_) rounds_->close();
  {
    CsvFile robots(dir_ / "robots.csv");
    std::fprintf(robots.get(),
                 "robot,state,x,y,yaw,battery,EL,C,EU,eee,rounds,resources,energy_in,energy_used,"
                 "energy_left\n");
    for (int i = 0; i < model_.robots; ++i) {
      const ControllerState& c = w.ctrl[i];
      const Pose2 p = w.physics->pose(i);  // where the last tick's physics left it
      std::string row = std::to_string(i);
      cell(row, state_name(w.lost[i] ? RobotState::Lost : c.state));
      for (double x : {p.x, p.y, p.yaw, to_fraction(w.battery[i]), c.EL, c.C, c.EU}) cell(row, number(x));
      cell(row, std::to_string(c.eee ? 1 : 0));
      cell(row, std::to_string(c.round));
      cell(row, std::to_string(w.delivered[i]));
      for (double x : {to_fraction(w.energy_in[i]), to_fraction(w.energy_used[i]), to_fraction(w.battery[i])})
        cell(row, number(x));
      row += '\n';
      std::fputs(row.c_str(), robots.get());
    }
    robots.close();
  }
  RunSummary s = summarize(model_, w, rounds_count_, equal_work_);
  write_summary(s, dir_);
  return s;
}

namespace {

// An optional summary value: its number(), or `missing` ("" in CSV, null in JSON) when unset.
std::string optional_number(const std::optional<double>& v, bool time, const char* missing) {
  if (!v) return missing;
  return time ? time_number(*v) : number(*v);
}

}  // namespace

void write_summary(const RunSummary& s, const std::filesystem::path& dir) {
  // the values in summary_columns() order, as text: the CSV row and the JSON object share them
  const std::vector<std::string> v = {s.method,
                                      std::to_string(s.swarm_size),
                                      std::to_string(s.seed),
                                      std::to_string(s.ticks),
                                      time_number(s.sim_seconds),
                                      s.stop_reason,
                                      std::to_string(s.resources_collected),
                                      number(s.energy_used),
                                      number(s.energy_left),
                                      number(s.energy_in),
                                      number(s.eta),
                                      number(s.eta_prime),
                                      std::to_string(s.robots_lost),
                                      std::to_string(s.robots_retired),
                                      std::to_string(s.rounds),
                                      number(s.energy_start),
                                      number(s.energy_charged),
                                      optional_number(s.equal_work_seconds, true, ""),
                                      optional_number(s.equal_work_energy_in, false, ""),
                                      optional_number(s.eta_prime_equal_work, false, ""),
                                      std::to_string(s.resources_existed)};
  const std::vector<std::string>& cols = formats::summary_columns();
  {
    CsvFile f(dir / "summary.csv");
    std::string row = v[0];
    for (size_t i = 1; i < v.size(); ++i) cell(row, v[i]);
    std::fprintf(f.get(), "%s\n%s\n", formats::header_row(cols).c_str(), row.c_str());
    f.close();
  }
  CsvFile f(dir / "summary.json");
  std::string j = "{\n";
  for (size_t i = 0; i < cols.size(); ++i) {
    const bool text = cols[i] == "method" || cols[i] == "stop_reason";
    j += "  \"";
    j += cols[i];
    j += "\": ";
    if (text) j += '"';
    j += text || !v[i].empty() ? v[i] : std::string("null");
    if (text) j += '"';
    j += i + 1 < cols.size() ? ",\n" : "\n";
  }
  std::fputs((j + "}\n").c_str(), f.get());
  f.close();
}

}  // namespace battswarm
