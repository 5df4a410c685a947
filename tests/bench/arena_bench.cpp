// Arena speed: control ticks per second and robot-ticks per second for both fidelities, and
// how cost grows with the swarm at constant density. Run through scripts/bench.sh, which writes
// the JSON under bench-results/. Compare counters within one run: the machine is shared.
#include <benchmark/benchmark.h>

#include "sim/scenarios.h"
#include "sim/world.h"

namespace battswarm {
namespace {

// Times `step` on a world that has already run `warmup` ticks (so the swarm has spread out).
void time_ticks(benchmark::State& state, const RunConfig& config, int warmup) {
  const Model model = make_model(config);
  World world = make_world(model);
  for (int t = 0; t < warmup; ++t) step(model, world);
  const PhysicsStats before = world.physics->stats();
  for (auto _ : state) step(model, world);
  const PhysicsStats after = world.physics->stats();
  state.counters["robots"] = model.robots;
  // contact points per robot and physics substep (the full fidelity's solver load; planar: 0)
  if (after.solves > before.solves)
    state.counters["contacts_per_robot_substep"] =
        double(after.contacts - before.contacts) / double(after.solves - before.solves) / model.robots;
  state.counters["ticks_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["robot_ticks_per_s"] =
      benchmark::Counter(double(state.iterations()) * model.robots, benchmark::Counter::kIsRate);
}

// The paper's foraging task (baseline method), as the batches run it.
void BM_ForagingPlanar(benchmark::State& state) {
  time_ticks(state, scenario_foraging("baseline", int(state.range(0)), Fidelity::Planar, 1, 1e9), 250);
}
BENCHMARK(BM_ForagingPlanar)->Arg(16)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

// Each method on the planar task at 64 robots: the controller's and battery policy's share of a
// tick, so a change in how methods are dispatched shows against the same physics.
void BM_MethodPlanar(benchmark::State& state, const char* method) {
  time_ticks(state, scenario_foraging(method, 64, Fidelity::Planar, 1, 1e9), 250);
}
BENCHMARK_CAPTURE(BM_MethodPlanar, baseline, "baseline")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MethodPlanar, null, "null")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MethodPlanar, well, "well")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MethodPlanar, labella, "labella")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MethodPlanar, liu_null, "liu+null")->Unit(benchmark::kMicrosecond);

void BM_ForagingFull(benchmark::State& state) {
  time_ticks(state, scenario_foraging("baseline", int(state.range(0)), Fidelity::Full, 1, 1e9), 50);
}
BENCHMARK(BM_ForagingFull)->Arg(16)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The 3D s-bot's slowest corner (issue 23): 256 Null-informed robots after 2500 ticks (500 s), when
// most have retired and wait packed in the nest, wandering on its floor, as the last minutes of a
// paper batch's Null runs spend them. The stop rule is not applied: the packed nest goes on.
void BM_PackedNestFull(benchmark::State& state) {
  time_ticks(state, scenario_foraging("null", int(state.range(0)), Fidelity::Full, 1, 1e9), 2500);
}
BENCHMARK(BM_PackedNestFull)->Arg(256)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Arena only (random walk): physics and sensing without the foragers' nest crowding.
void BM_ArenaPlanar(benchmark::State& state) {
  time_ticks(state, scenario_arena(int(state.range(0)), Fidelity::Planar, 1), 100);
}
BENCHMARK(BM_ArenaPlanar)->Arg(16)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

void BM_ArenaFull(benchmark::State& state) {
  time_ticks(state, scenario_arena(int(state.range(0)), Fidelity::Full, 1), 20);
}
BENCHMARK(BM_ArenaFull)->Arg(16)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// Cost against N at constant density: linear cost shows as a flat robot_ticks_per_s.
void BM_ScalingPlanar(benchmark::State& state) {
  time_ticks(state, scenario_constant_density(int(state.range(0)), Fidelity::Planar, 1), 20);
}
BENCHMARK(BM_ScalingPlanar)->Arg(64)->Arg(256)->Arg(1024)->Arg(4096)->Arg(10000)
    ->Unit(benchmark::kMillisecond);

// Issue 9's scaling measure for the 3D s-bot: random walkers at 0.25 robots/m2; the cost per robot
// at 1024 (robot_ticks_per_s at 256 over that at 1024) should be at most 1.3 times that at 256.
void BM_ScalingFull(benchmark::State& state) {
  time_ticks(state, scenario_density(int(state.range(0)), Fidelity::Full, 1, 0.25), 20);
}
BENCHMARK(BM_ScalingFull)->Arg(256)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace battswarm
