// The method registry: every method, built in or from a plugin, is one MethodImpl, resolved from
// the config's name once per run (make_controller_params). The tick calls through it, never
// through a string: one indirect call per robot and tick (MethodImpl::step).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <battswarm/plugin.h>

#include "sim/controller.h"

namespace battswarm {

struct LoadedPlugin;

struct MethodImpl {
  std::string name;
  // one control step: forager_step for every battery policy, or a whole controller
  Action (*step)(const ControllerParams&, const Readings&, ControllerState&, Rng&) = nullptr;
  const bsw_policy* policy = nullptr;          // the forager's battery policy
  const bsw_controller* controller = nullptr;  // a plugin's whole controller
  bool energy_free = false;                    // random_walk: no energy is used
  bool rounds_P = false, rounds_Ts = false;    // rounds.csv carries Labella's P / Liu's T_s
  const LoadedPlugin* plugin = nullptr;        // where a plugin method came from; null if built in
};

// The built-in methods, in the paper's order (config.h's method_names() lists the same names).
const std::vector<MethodImpl>& builtin_methods();
// The method a config names: a built-in by name, or its plugin's method (loaded, checked).
// Throws std::invalid_argument for an unknown name and PluginError for a plugin gone bad.
const MethodImpl& resolve_method(const RunConfig& config);

// The shipped forager, driven by params.method->policy (sim/controller.cpp).
Action forager_step(const ControllerParams& params, const Readings& readings, ControllerState& state, Rng& rng);

// A method's fault (a callback failed, threw, or returned a value out of bounds): what() is one
// line naming the method, its plugin, the robot and the tick; the run fails with it.
struct MethodFault : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void method_fault(const ControllerParams& params, int robot, int64_t tick, const std::string& what);

// Marks a call into a plugin while it runs, so that a crash in it (SIGSEGV, SIGBUS, SIGFPE,
// SIGILL, SIGABRT) writes one line naming the method, the callback, the robot and the tick
// before the process dies. A no-op for built-ins.
class PluginCall {
 public:
  PluginCall(const ControllerParams& p, int robot, int64_t tick, const char* callback);
  ~PluginCall();
  PluginCall(const PluginCall&) = delete;
  PluginCall& operator=(const PluginCall&) = delete;

 private:
  bool active_ = false;
};

// A plugin controller's start, for initial_controller_state.
void start_controller(const ControllerParams& p, ControllerState& s, Rng& rng);

// A policy's start draws from stream kMethodStartStream + robot: the robot's own, apart from
// the stream its steps draw from (sim/rng.h lists the others).
inline constexpr uint64_t kMethodStartStream = 1ull << 41;

// The robot's own stream as the plugin ABI sees it.
inline double rng_uniform_thunk(void* self) { return static_cast<Rng*>(self)->uniform(); }
inline bsw_rng abi_rng(Rng& rng) { return bsw_rng{&rng, &rng_uniform_thunk}; }

}  // namespace battswarm
