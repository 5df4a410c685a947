// The method registry: the built-in methods' table, plugin methods found by path and name, the
// plugin controller adapter, and the report of a method's faults and crashes.
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "sim/method.h"
#include "sim/methods/builtin.h"
#include "sim/plugin.h"

namespace battswarm {

namespace {

MethodImpl forager(const bsw_policy& p, bool P = false, bool Ts = false) {
  MethodImpl m;
  m.name = p.name;
  m.step = forager_step;
  m.policy = &p;
  m.rounds_P = P;
  m.rounds_Ts = Ts;
  return m;
}

// ---- the crash report: which plugin call was running when a signal killed the worker ----

struct CallSite {
  const char* method = nullptr;
  const char* path = nullptr;
  const char* callback = nullptr;
  int robot = 0;
  int64_t tick = 0;
};
thread_local CallSite t_call;  // static TLS in the executable: safe to read in a signal handler

void put(int fd, const char* s) {
  if (s) (void)!::write(fd, s, std::strlen(s));
}
void put_int(int fd, long long v) {
  char buf[24];
  int i = 23;
  buf[i] = 0;
  const bool neg = v < 0;
  unsigned long long u = neg ? 0ull - static_cast<unsigned long long>(v) : static_cast<unsigned long long>(v);
  do buf[--i] = char('0' + u % 10), u /= 10; while (u && i > 1);
  if (neg) buf[--i] = '-';
  put(fd, buf + i);
}

// One line on stderr (async-signal-safe), then the signal's default action: the batch sees
// the worker killed by the signal and takes this line as the reason.
void crash_handler(int sig) {
  if (t_call.method) {
    put(2, "battswarm run: method ");
    put(2, t_call.method);
    put(2, " (plugin ");
    put(2, t_call.path);
    put(2, ") crashed with ");
    put(2, sig == SIGSEGV ? "SIGSEGV" : sig == SIGBUS ? "SIGBUS" : sig == SIGFPE ? "SIGFPE" : sig == SIGILL ? "SIGILL" : "SIGABRT");
    put(2, " in ");
    put(2, t_call.callback);
    put(2, " for robot ");
    put_int(2, t_call.robot);
    put(2, " at tick ");
    put_int(2, t_call.tick);
    put(2, "\n");
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_crash_report() {
  static std::once_flag once;
  std::call_once(once, [] {
    // an alternate stack: a plugin that overflows its own still gets its line written
    static char stack[1 << 16];
    stack_t ss{};
    ss.ss_sp = stack;
    ss.ss_size = sizeof stack;
    ::sigaltstack(&ss, nullptr);
    struct sigaction sa {};
    sa.sa_handler = crash_handler;
    sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &sa, nullptr);
  });
}

// ---- plugin controllers: the whole step through the C ABI ----

RobotState robot_state(bsw_state s) {
  switch (s) {
    case BSW_SEARCHING: return RobotState::Searching;
    case BSW_COLLECTING: return RobotState::Collecting;
    case BSW_RETREATING: return RobotState::Retreating;
    case BSW_CHARGING: return RobotState::Charging;
    case BSW_RESTING: return RobotState::Resting;
    case BSW_RETIRED: return RobotState::Retired;
  }
  return RobotState::Lost;  // not a state a controller may report (checked before)
}

Action plugin_controller_step(const ControllerParams& p, const Readings& r, ControllerState& s, Rng& rng) {
  Action a;
  if (s.state == RobotState::Lost) return a;  // the world's decision, for good
  const bsw_controller& c = *p.method->controller;
  const bsw_readings in{r.on_nest, r.light_bearing, r.resource_seen, r.resource_bearing,
                        r.resource_distance, r.resource_in_reach, r.proximity_count, r.proximity.data(), p.proximity_range,
                        r.encounters, r.carrying, to_fraction(r.battery)};
  bsw_action out{};
  out.state = static_cast<bsw_state>(int(s.state) <= int(RobotState::Retired) ? int(s.state) : 0);
  char error[256] = "";
  const bsw_context ctx{s.robot, p.config.swarm.size, r.tick, p.dt, p.config.energy.nest_delay_s, p.method_params.data(),
                        nullptr, error, sizeof error};
  bsw_rng abi = abi_rng(rng);
  int rc = 0;
  {
    const PluginCall call(p, s.robot, r.tick, "step");
    try {
      rc = c.step(&ctx, s.method_state, &in, &abi, &out);
    } catch (const std::exception& e) {
      method_fault(p, s.robot, r.tick, std::string("step threw an exception: ") + e.what());
    } catch (...) {
      method_fault(p, s.robot, r.tick, "step threw an exception that is not a std::exception");
    }
  }
  error[sizeof error - 1] = 0;
  if (rc != 0)
    method_fault(p, s.robot, r.tick, "step failed (returned " + std::to_string(rc) + (error[0] ? std::string(": ") + error : "") + ")");
  if (!std::isfinite(out.v_left) || !std::isfinite(out.v_right))
    method_fault(p, s.robot, r.tick, "step returned a wheel speed that is not a number");
  if (out.charge && !(out.charge_to >= 0 && out.charge_to <= 1))
    method_fault(p, s.robot, r.tick, "step returned a charge target above a full battery or below empty (got " +
                                         std::to_string(out.charge_to) + ", expected a battery fraction in [0, 1])");
  if (int(out.state) < BSW_SEARCHING || int(out.state) > BSW_RETIRED)
    method_fault(p, s.robot, r.tick, "step returned an unknown state (got " + std::to_string(int(out.state)) + ")");
  a.v_left = out.v_left;
  a.v_right = out.v_right;
  a.pickup = out.pickup != 0;
  a.drop = out.drop != 0;
  a.charge = out.charge != 0;
  a.charge_to = to_energy(out.charge_to);
  s.state = robot_state(out.state);
  return a;
}

std::mutex g_mutex;
std::deque<MethodImpl> g_plugin_methods;  // a deque: handles keep their address

}  // namespace

PluginCall::PluginCall(const ControllerParams& p, int robot, int64_t tick, const char* callback) {
  if (!p.method->plugin) return;  // built-ins are trusted code: nothing to report
  active_ = true;
  t_call = {p.method->name.c_str(), p.method->plugin->path.c_str(), callback, robot, tick};
}
PluginCall::~PluginCall() {
  if (active_) t_call = {};
}

const std::vector<MethodImpl>& builtin_methods() {
  static const std::vector<MethodImpl> methods = [] {
    std::vector<MethodImpl> m = {forager(kBaselinePolicy), forager(kWellPolicy), forager(kIllPolicy),
                                 forager(kNullPolicy), forager(kLabellaPolicy, true), forager(kLiuPolicy, false, true),
                                 forager(kLabellaNullPolicy, true), forager(kLiuNullPolicy, false, true)};
    MethodImpl rw;
    rw.name = "random_walk";
    rw.step = random_walk_step;
    rw.energy_free = true;
    m.push_back(rw);
    return m;
  }();
  return methods;
}

const MethodImpl& resolve_method(const RunConfig& config) {
  if (!config.method.is_plugin()) {
    for (const MethodImpl& m : builtin_methods())
      if (m.name == config.method) return m;
    std::string known;
    for (const MethodImpl& m : builtin_methods()) known += (known.empty() ? "" : ", ") + m.name;
    throw std::invalid_argument("unknown method '" + config.method + "' (known: " + known + ")");
  }
  const LoadedPlugin& lib = load_plugin(config.method.plugin.path);
  if (!config.method.plugin.sha256.empty() && lib.sha256 != config.method.plugin.sha256)
    throw PluginError("method " + config.method + ": the plugin binary changed since the config was resolved (got " +
                      lib.sha256 + " for " + lib.path + ", expected " + config.method.plugin.sha256 + ")");
  const PluginMethod pm = find_plugin_method(lib, config.method);
  if (!pm.plugin) throw PluginError("method " + config.method + ": no such method in " + lib.path);
  if (size_t(pm.param_count) != config.method.plugin.params.size())
    throw PluginError("method " + config.method + ": the config gives " + std::to_string(config.method.plugin.params.size()) +
                      " parameters, the plugin declares " + std::to_string(pm.param_count));
  install_crash_report();
  std::lock_guard<std::mutex> lock(g_mutex);
  for (const MethodImpl& m : g_plugin_methods)
    if (m.plugin == &lib && m.name == config.method) return m;
  MethodImpl m;
  m.name = config.method;
  m.plugin = &lib;
  if (pm.policy) {
    m.step = forager_step;
    m.policy = pm.policy;
  } else {
    m.step = plugin_controller_step;
    m.controller = pm.controller;
  }
  g_plugin_methods.push_back(m);
  return g_plugin_methods.back();
}

void method_fault(const ControllerParams& p, int robot, int64_t tick, const std::string& what) {
  std::string who = "method " + p.method->name;
  if (p.method->plugin)
    who += " (plugin " + p.method->plugin->path + (p.method->plugin->version.empty() ? "" : ", version " + p.method->plugin->version) + ")";
  std::string line = who + ": robot " + std::to_string(robot) + ", tick " + std::to_string(tick) + ": " + what;
  for (char& ch : line)
    if (ch == '\n' || ch == '\r') ch = ' ';  // one line whatever the plugin wrote
  throw MethodFault(line);
}

void start_controller(const ControllerParams& p, ControllerState& s, Rng& rng) {
  const bsw_controller& c = *p.method->controller;
  char error[256] = "";
  const bsw_context ctx{s.robot, p.config.swarm.size, 0, p.dt, p.config.energy.nest_delay_s, p.method_params.data(),
                        nullptr, error, sizeof error};
  bsw_rng abi = abi_rng(rng);
  int rc = 0;
  {
    const PluginCall call(p, s.robot, 0, "start");
    try {
      rc = c.start(&ctx, s.method_state, &abi);
    } catch (const std::exception& e) {
      method_fault(p, s.robot, 0, std::string("start threw an exception: ") + e.what());
    } catch (...) {
      method_fault(p, s.robot, 0, "start threw an exception that is not a std::exception");
    }
  }
  error[sizeof error - 1] = 0;
  if (rc != 0) method_fault(p, s.robot, 0, "start failed (returned " + std::to_string(rc) + (error[0] ? std::string(": ") + error : "") + ")");
}

}  // namespace battswarm
