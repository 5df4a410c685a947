#include "sim/recorder.h"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <stdexcept>

#include "sim/formats.h"
#include "sim/method.h"

namespace battswarm {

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
  std::fprintf(timeseries_->get(), "%lld,%.6f,%d,%d,%d,%d,%d,%d,%d,%d,%.17g,%.17g,%.17g\n",
               (long long)w.tick, double(w.tick) * model_.dt, counts[0], counts[1], counts[2],
               counts[3], counts[4], counts[5], counts[6], w.collected, to_fraction(t.in),
               to_fraction(t.used), to_fraction(t.left));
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
  std::fprintf(rounds_->get(),
               "%d,%d,%.6f,%.6f,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.6f", r.robot, r.round,
               r.t_leave_s, r.t_return_s, r.f, r.v, r.dE, r.EL_before, r.C_before, r.EL_after,
               r.C_after, r.EU_after, r.eee, r.nest_delay_s);
  if (with_P_) std::fprintf(rounds_->get(), ",%.17g", r.P);
  if (with_Ts_) std::fprintf(rounds_->get(), ",%.6f", r.Ts_s);
  std::fputc('\n', rounds_->get());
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
      std::fprintf(robots.get(),
                   "%d,%s,%.6f,%.6f,%.6f,%.17g,%.17g,%.17g,%.17g,%d,%d,%d,%.17g,%.17g,%.17g\n", i,
                   state_name(w.lost[i] ? RobotState::Lost : c.state), p.x, p.y, p.yaw, to_fraction(w.battery[i]), c.EL, c.C, c.EU, c.eee ? 1 : 0,
                   c.round, w.delivered[i], to_fraction(w.energy_in[i]),
                   to_fraction(w.energy_used[i]), to_fraction(w.battery[i]));
    }
    robots.close();
  }
  RunSummary s = summarize(model_, w, rounds_count_, equal_work_);
  write_summary(s, dir_);
  return s;
}

namespace {

// A summary value printed as `fmt`, or `missing` ("" in CSV, null in JSON) when unset.
std::string optional_number(const std::optional<double>& v, const char* fmt, const char* missing) {
  if (!v) return missing;
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, *v);
  return buf;
}

}  // namespace

void write_summary(const RunSummary& s, const std::filesystem::path& dir) {
  {
    CsvFile f(dir / "summary.csv");
    std::fprintf(f.get(), "%s\n", formats::header_row(formats::summary_columns()).c_str());
    std::fprintf(f.get(), "%s,%d,%llu,%lld,%.6f,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d,%.17g,%.17g,%s,%s,%s,%d\n",
                 s.method.c_str(), s.swarm_size, (unsigned long long)s.seed, (long long)s.ticks,
                 s.sim_seconds, s.stop_reason.c_str(), s.resources_collected, s.energy_used,
                 s.energy_left, s.energy_in, s.eta, s.eta_prime, s.robots_lost, s.robots_retired,
                 s.rounds, s.energy_start, s.energy_charged,
                 optional_number(s.equal_work_seconds, "%.6f", "").c_str(),
                 optional_number(s.equal_work_energy_in, "%.17g", "").c_str(),
                 optional_number(s.eta_prime_equal_work, "%.17g", "").c_str(), s.resources_existed);
    f.close();
  }
  CsvFile f(dir / "summary.json");
  std::fprintf(f.get(),
               "{\n  \"method\": \"%s\",\n  \"swarm_size\": %d,\n  \"seed\": %llu,\n  \"ticks\": %lld,\n"
               "  \"sim_seconds\": %.6f,\n  \"stop_reason\": \"%s\",\n  \"resources_collected\": %d,\n"
               "  \"energy_used\": %.17g,\n  \"energy_left\": %.17g,\n  \"energy_in\": %.17g,\n"
               "  \"eta\": %.17g,\n  \"eta_prime\": %.17g,\n  \"robots_lost\": %d,\n"
               "  \"robots_retired\": %d,\n  \"rounds\": %d,\n  \"energy_start\": %.17g,\n"
               "  \"energy_charged\": %.17g,\n  \"equal_work_seconds\": %s,\n"
               "  \"equal_work_energy_in\": %s,\n  \"eta_prime_equal_work\": %s,\n"
               "  \"resources_existed\": %d\n}\n",
               s.method.c_str(), s.swarm_size, (unsigned long long)s.seed, (long long)s.ticks,
               s.sim_seconds, s.stop_reason.c_str(), s.resources_collected, s.energy_used,
               s.energy_left, s.energy_in, s.eta, s.eta_prime, s.robots_lost, s.robots_retired,
               s.rounds, s.energy_start, s.energy_charged,
               optional_number(s.equal_work_seconds, "%.6f", "null").c_str(),
               optional_number(s.equal_work_energy_in, "%.17g", "null").c_str(),
               optional_number(s.eta_prime_equal_work, "%.17g", "null").c_str(), s.resources_existed);
  f.close();
}

}  // namespace battswarm
