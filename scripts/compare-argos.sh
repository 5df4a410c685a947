#!/usr/bin/env bash
# battswarm and ARGoS3 side by side on this machine: the speed table of README.md ("Speed") and
# docs/method.md ("What we measured"), measured again from the user's own ARGoS checkouts.
#
#   scripts/compare-argos.sh [--deps] [--out DIR] [--reps N] [--work X] ARGOS_SRC EXAMPLES_SRC
#
# ARGOS_SRC    a local checkout of github.com/ilpincy/argos3 (its root, or its src/ folder)
# EXAMPLES_SRC a local checkout of github.com/ilpincy/argos3-examples
# --out DIR    build folder and results (default build/compare-argos); the script owns it: ARGoS is
#              configured in DIR/argos3-build, installed into the prefix DIR/argos3-prefix (nothing
#              system-wide), the examples built in DIR/examples-build against that prefix
#              (CMAKE_PREFIX_PATH), the experiment files and run folders go to DIR/runs
# --reps N     repetitions, interleaved (ARGoS and battswarm runs alternate), best of N (default 3)
# --work X     run lengths times X (default 1): see "lengths" below
# --deps       first apt-get install ARGoS's build dependencies (root; opt-in, never run by CI)
# JOBS (default 2) is make's -j; builds run under `nice -n 19`. BATTSWARM names the battswarm binary
# (default build/app/battswarm). Nothing is downloaded.
#
# What it runs, per case (the paper's 72 m2 arena at 16, 64 and 256 robots; 0.25 robots/m2 at 16,
# that is 64 m2; both 2:1 like the paper's 12 m x 6 m): ARGoS's foraging example (foraging loop
# functions, footbot_foraging) and diffusion example (footbot_diffusion), dynamics2d, 10 ticks/s,
# one thread, no visualisation, random_seed 1; battswarm `run configs/paper.yaml` at
# swarm.fidelity=planar and =full (the 3D s-bot), seed 1, resources respawning without end (so the run
# lasts its time limit), timeseries and rounds off (no video, no trajectory: the defaults). Each is run for L and 2L ticks, and (CPU time of 2L) - (CPU time of L)
# is the stepping time of L ticks, start-up and loading removed; the table gives N * L / that, the
# best of the repetitions, in robot-ticks/s. Lengths: L = 100000 X / N ticks for ARGoS, 2000000 X / N
# for battswarm planar, 400000 X / N for the 3D s-bot (rounded up to 10), so every pair takes seconds.
#
# Prints the table (and the ratios battswarm / ARGoS diffusion) as markdown and writes it, with the
# machine (nproc, CPU model) and the ARGoS, examples and battswarm commits, to DIR/compare-argos.md;
# every timing is in DIR/times.csv. Exit 2 on bad input (a missing path, a folder that is not the
# checkout it should be), 1 when a build or a run fails (the message names its log).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${BATTSWARM:-$ROOT/build/app/battswarm}
JOBS=${JOBS:-2}
usage() {
  echo "usage: scripts/compare-argos.sh [--deps] [--out DIR] [--reps N] [--work X] ARGOS_SRC EXAMPLES_SRC" >&2
  exit 2
}
bad() { echo "compare-argos: $*" >&2; exit 2; }
fail() { echo "compare-argos: $*" >&2; exit 1; }

out=$ROOT/build/compare-argos reps=3 work=1 deps=0
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --out) [ $# -ge 2 ] || usage; out=$2; shift 2 ;;
    --reps) [ $# -ge 2 ] || usage; reps=$2; shift 2 ;;
    --work) [ $# -ge 2 ] || usage; work=$2; shift 2 ;;
    --deps) deps=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) bad "unknown option '$1'" ;;
    *) args+=("$1"); shift ;;
  esac
done
[ ${#args[@]} -eq 2 ] || usage
[[ $reps =~ ^[1-9][0-9]?$ ]] || bad "--reps: expected an integer in [1, 99] (got '$reps')"
[[ $work =~ ^[0-9]*\.?[0-9]+$ ]] && awk "BEGIN{exit !($work > 0 && $work <= 100)}" ||
  bad "--work: expected a number in (0, 100] (got '$work')"

# the checkouts: present, and what they should be (before anything is built or installed)
asrc=${args[0]} esrc=${args[1]}
[ -e "$asrc" ] || bad "ARGOS_SRC '$asrc': no such folder"
[ -d "$asrc" ] || bad "ARGOS_SRC '$asrc': not a folder"
[ -f "$asrc/src/CMakeLists.txt" ] && asrc=$asrc/src
grep -qs 'project(argos3_' "$asrc/CMakeLists.txt" && [ -f "$asrc/core/simulator/simulator.h" ] ||
  bad "ARGOS_SRC '${args[0]}': not an ARGoS3 checkout (no src/CMakeLists.txt declaring project(argos3_...))"
[ -e "$esrc" ] || bad "EXAMPLES_SRC '$esrc': no such folder"
[ -d "$esrc" ] || bad "EXAMPLES_SRC '$esrc': not a folder"
grep -qs 'project(argos3_examples)' "$esrc/CMakeLists.txt" && [ -d "$esrc/controllers/footbot_foraging" ] &&
  [ -d "$esrc/controllers/footbot_diffusion" ] && [ -d "$esrc/loop_functions/foraging_loop_functions" ] ||
  bad "EXAMPLES_SRC '$esrc': not an argos3-examples checkout (no CMakeLists.txt declaring project(argos3_examples) with the foraging and diffusion examples)"
[ -x "$BIN" ] || bad "no battswarm binary at '$BIN' (build first with scripts/build.sh, or set BATTSWARM)"
asrc=$(realpath "$asrc") aroot=$(realpath "${args[0]}") esrc=$(realpath "$esrc") BIN=$(realpath "$BIN")
mkdir -p "$out" 2>/dev/null || fail "--out '$out': cannot create the folder"
out=$(realpath "$out")

if [ $deps = 1 ]; then
  # what ARGoS's own build checks look for; Qt/OpenGL left out (no visualisation here)
  apt-get install -y cmake make g++ liblua5.3-dev lua5.3 libfreeimage-dev libfreeimageplus-dev \
    >"$out/deps.log" 2>&1 || fail "apt-get install failed (log: $out/deps.log)"
fi

# ---- build: ARGoS (the core, dynamics2d and the foot-bot's plugins only) into the prefix, then the examples
B=$out/argos3-build P=$out/argos3-prefix X=$out/examples-build
echo "compare-argos: building ARGoS from $asrc (log: $out/argos3-build.log)" >&2
{
  cmake -S "$asrc" -B "$B" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$P" \
    -DARGOS_FORCE_NO_QTOPENGL=ON -DARGOS_DOCUMENTATION=OFF -DARGOS_INSTALL_LDSOCONF=OFF &&
    nice -n 19 make -C "$B" -j"$JOBS" argos3 argos3plugin_simulator_dynamics2d argos3plugin_simulator_entities \
      argos3plugin_simulator_media argos3plugin_simulator_genericrobot argos3plugin_simulator_footbot &&
    # install what was built, folder by folder (a full `make install` would build every robot first)
    for d in . core plugins plugins/simulator plugins/simulator/entities plugins/simulator/media \
      plugins/simulator/physics_engines plugins/simulator/physics_engines/dynamics2d \
      plugins/simulator/physics_engines/pointmass3d plugins/robots plugins/robots/generic plugins/robots/foot-bot; do
      cmake -DCMAKE_INSTALL_LOCAL_ONLY=1 -DCMAKE_INSTALL_PREFIX="$P" -P "$B/$d/cmake_install.cmake" || exit 1
    done
} >"$out/argos3-build.log" 2>&1 || fail "building ARGoS from '$asrc' failed (log: $out/argos3-build.log)"
echo "compare-argos: building argos3-examples from $esrc (log: $out/examples-build.log)" >&2
{
  CMAKE_PREFIX_PATH=$P cmake -S "$esrc" -B "$X" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$P" \
    -DARGOS_FORCE_NO_QTOPENGL=ON &&
    nice -n 19 make -C "$X" -j"$JOBS" footbot_foraging footbot_diffusion foraging_loop_functions
} >"$out/examples-build.log" 2>&1 || fail "building argos3-examples from '$esrc' failed (log: $out/examples-build.log)"
ARGOS=$P/bin/argos3
[ -x "$ARGOS" ] || fail "no $ARGOS after the build (log: $out/argos3-build.log)"
export LD_LIBRARY_PATH=$P/lib/argos3${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export ARGOS_PLUGIN_PATH=$P/lib/argos3

# ---- the cases: label, N, area (m2)
cases=("paper area 72 m2|16|72" "|64|72" "|256|72" "0.25 robots/m2|16|64")
sims=(foraging diffusion planar full)
R=$out/runs
rm -rf "$R" && mkdir -p "$R"

ticks() {  # SIM N: L, rounded up to 10
  local per
  case $1 in foraging|diffusion) per=100000 ;; planar) per=2000000 ;; full) per=400000 ;; esac
  awk -v p=$per -v w="$work" -v n="$2" 'BEGIN{t=p*w/n; t=int((t+9)/10)*10; print (t<10?10:t)}'
}

argos_file() {  # SIM N AREA TICKS FILE: one .argos experiment
  local sim=$1 n=$2 area=$3 t=$4 f=$5
  local sx sy
  read -r sx sy < <(awk -v a="$area" 'BEGIN{printf "%.4f %.4f\n", sqrt(2*a), sqrt(a/2)}')
  # the arena spans x in [-2, sx-2] (the foraging loop functions draw the nest at x < -1 and the food
  # in x in [-0.9, 1.7], y in [-1.7, 1.7]), y in [-sy/2, sy/2]; robots uniform over it (nest
  # placement does not fit 256 foot-bots in its 1 m strip)
  awk -v sim="$sim" -v n="$n" -v sx="$sx" -v sy="$sy" -v t="$t" -v ctl="$X/controllers" \
    -v lf="$X/loop_functions" -v dir="$(dirname "$f")" 'BEGIN{
    x0=-2; x1=sx-2; y0=-sy/2; y1=sy/2; cx=(x0+x1)/2
    print "<?xml version=\"1.0\" ?>\n<argos-configuration>\n  <framework>"
    print "    <system threads=\"0\" />"
    printf "    <experiment length=\"%g\" ticks_per_second=\"10\" random_seed=\"1\" />\n  </framework>\n  <controllers>\n", t/10
    if (sim=="foraging") {
      print "    <footbot_foraging_controller id=\"c\" library=\"" ctl "/footbot_foraging/libfootbot_foraging\">"
      print "      <actuators><differential_steering implementation=\"default\" /><leds implementation=\"default\" medium=\"leds\" />"
      print "        <range_and_bearing implementation=\"default\" /></actuators>"
      print "      <sensors><footbot_proximity implementation=\"default\" show_rays=\"false\" />"
      print "        <footbot_light implementation=\"rot_z_only\" show_rays=\"false\" />"
      print "        <footbot_motor_ground implementation=\"rot_z_only\" />"
      print "        <range_and_bearing implementation=\"medium\" medium=\"rab\" /></sensors>"
      print "      <params><diffusion go_straight_angle_range=\"-5:5\" delta=\"0.1\" />"
      print "        <wheel_turning hard_turn_angle_threshold=\"90\" soft_turn_angle_threshold=\"70\" no_turn_angle_threshold=\"10\" max_speed=\"10\" />"
      print "        <state initial_rest_to_explore_prob=\"0.1\" initial_explore_to_rest_prob=\"0.1\""
      print "               food_rule_explore_to_rest_delta_prob=\"0.01\" food_rule_rest_to_explore_delta_prob=\"0.01\""
      print "               collision_rule_explore_to_rest_delta_prob=\"0.01\" social_rule_explore_to_rest_delta_prob=\"0.01\""
      print "               social_rule_rest_to_explore_delta_prob=\"0.01\" minimum_resting_time=\"50\""
      print "               minimum_unsuccessful_explore_time=\"600\" minimum_search_for_place_in_nest_time=\"50\">"
      print "          <food_rule active=\"true\" food_rule_explore_to_rest_delta_prob=\"0.01\" /></state></params>"
      print "    </footbot_foraging_controller>\n  </controllers>"
      print "  <loop_functions library=\"" lf "/foraging_loop_functions/libforaging_loop_functions\" label=\"foraging_loop_functions\">"
      print "    <foraging items=\"15\" radius=\"0.1\" energy_per_item=\"1000\" energy_per_walking_robot=\"1\" output=\"" dir "/foraging.txt\" />"
      print "  </loop_functions>"
    } else {
      print "    <footbot_diffusion_controller id=\"c\" library=\"" ctl "/footbot_diffusion/libfootbot_diffusion\">"
      print "      <actuators><differential_steering implementation=\"default\" /></actuators>"
      print "      <sensors><footbot_proximity implementation=\"default\" show_rays=\"false\" /></sensors>"
      print "      <params alpha=\"7.5\" delta=\"0.1\" velocity=\"5\" />"
      print "    </footbot_diffusion_controller>\n  </controllers>"
    }
    printf "  <arena size=\"%.4f, %.4f, 2\" center=\"%.4f, 0, 1\">\n", sx+1, sy+1, cx
    if (sim=="foraging") print "    <floor id=\"floor\" source=\"loop_functions\" pixels_per_meter=\"50\" />"
    printf "    <box id=\"wn\" size=\"%.4f,0.1,0.5\" movable=\"false\"><body position=\"%.4f,%.4f,0\" orientation=\"0,0,0\" /></box>\n", sx, cx, y1
    printf "    <box id=\"ws\" size=\"%.4f,0.1,0.5\" movable=\"false\"><body position=\"%.4f,%.4f,0\" orientation=\"0,0,0\" /></box>\n", sx, cx, y0
    printf "    <box id=\"we\" size=\"0.1,%.4f,0.5\" movable=\"false\"><body position=\"%.4f,0,0\" orientation=\"0,0,0\" /></box>\n", sy, x1
    printf "    <box id=\"ww\" size=\"0.1,%.4f,0.5\" movable=\"false\"><body position=\"%.4f,0,0\" orientation=\"0,0,0\" /></box>\n", sy, x0
    if (sim=="foraging")
      for (i = 0; i < 4; ++i)
        printf "    <light id=\"l%d\" position=\"-2,%.4f,1.0\" orientation=\"0,0,0\" color=\"yellow\" intensity=\"3.0\" medium=\"leds\" />\n", i, y0+(i+0.5)*(y1-y0)/4
    print "    <distribute>"
    printf "      <position method=\"uniform\" min=\"%.4f,%.4f,0\" max=\"%.4f,%.4f,0\" />\n", x0+0.2, y0+0.2, x1-0.2, y1-0.2
    print "      <orientation method=\"uniform\" min=\"0,0,0\" max=\"360,0,0\" />"
    printf "      <entity quantity=\"%d\" max_trials=\"100\"><foot-bot id=\"fb\"><controller config=\"c\" /></foot-bot></entity>\n", n
    print "    </distribute>\n  </arena>"
    print "  <physics_engines><dynamics2d id=\"dyn2d\" /></physics_engines>"
    if (sim=="foraging") print "  <media><range_and_bearing id=\"rab\" /><led id=\"leds\" /></media>"
    else print "  <media />"
    print "  <visualization />\n</argos-configuration>"
  }' >"$f"
}

battswarm_args() {  # AREA: the arena overrides, one a line (the paper's 12 m x 6 m scaled to AREA, nest and band with it)
  awk -v a="$1" 'BEGIN{s=sqrt(a/72); if (s==1) exit
    printf "arena.size_x=%.4f\narena.size_y=%.4f\narena.nest_center={x: %.4f, y: %.4f}\narena.nest_size={x: %.4f, y: %.4f}\n", 12*s, 6*s, 2*s, 3*s, s, 4*s
    printf "resources.band_x_min=%.4f\nresources.band_x_max=%.4f\n", 9.6*s, 10.8*s}'
}

run_one() {  # SIM N AREA TICKS DIR: CPU seconds (user + sys) and wall seconds of one run
  local sim=$1 n=$2 area=$3 t=$4 d=$5
  mkdir -p "$d"
  local cmd=()
  case $sim in
    foraging|diffusion)
      argos_file "$sim" "$n" "$area" "$t" "$d/exp.argos"
      cmd=("$ARGOS" -n -z -c "$d/exp.argos") ;;
    planar|full)
      local ov=()
      mapfile -t ov < <(battswarm_args "$area")
      cmd=("$BIN" run "$ROOT/configs/paper.yaml" swarm.size="$n" swarm.fidelity="$sim" seed=1
        stop.time_limit_s="$(awk -v t="$t" 'BEGIN{print t/5}')" physics.control_hz=5
        resources.respawn_until=100000000 output.timeseries=false output.rounds=false "${ov[@]}" -o "$d/out" --quiet) ;;
  esac
  (cd "$d" && /usr/bin/time -f "%U %S %e" -o "$d/time" "${cmd[@]}" >"$d/log" 2>&1) ||
    fail "$sim at N=$n, $area m2 failed (log: $d/log)"
  # a run that ends before its time limit (all collected, all dead) would time fewer ticks than asked
  if [ "$sim" = planar ] || [ "$sim" = full ]; then
    grep -q '"stop_reason": "time_limit"' "$d/out/summary.json" ||
      fail "$sim at N=$n, $area m2 stopped before its $t ticks ($d/out/summary.json)"
  fi
  awk '{printf "%.3f %.3f\n", $1+$2, $3}' "$d/time"
}

# ---- interleaved repetitions: every case, every simulator, L then 2L, then the next repetition
echo "sim,N,area_m2,rep,ticks,cpu_s,wall_s" >"$out/times.csv"
declare -A best
for ((r = 1; r <= reps; ++r)); do
  for c in "${cases[@]}"; do
    IFS='|' read -r label n area <<<"$c"
    for s in "${sims[@]}"; do
      L=$(ticks "$s" "$n")
      # not `read < <(...)`: a failed run must stop the script, and it would only end the subshell
      t1=$(run_one "$s" "$n" "$area" "$L" "$R/$s-$n-$area-r$r-L")
      t2=$(run_one "$s" "$n" "$area" $((2 * L)) "$R/$s-$n-$area-r$r-2L")
      read -r c1 w1 <<<"$t1"
      read -r c2 w2 <<<"$t2"
      printf '%s,%s,%s,%s,%s,%s,%s\n%s,%s,%s,%s,%s,%s,%s\n' "$s" "$n" "$area" "$r" "$L" "$c1" "$w1" \
        "$s" "$n" "$area" "$r" $((2 * L)) "$c2" "$w2" >>"$out/times.csv"
      rate=$(awk -v a="$c1" -v b="$c2" -v n="$n" -v l="$L" 'BEGIN{d=b-a; print (d>0 ? n*l/d : 0)}')
      k="$s|$n|$area"
      best[$k]=$(awk -v x="${best[$k]:-0}" -v y="$rate" 'BEGIN{print (y>x ? y : x)}')
      echo "compare-argos: rep $r/$reps, $s, N=$n, $area m2: L=$L ticks, $(awk -v x="$rate" 'BEGIN{printf "%.0f", x}') robot-ticks/s" >&2
    done
  done
done

# ---- the table (the layout of README.md's speed table: ARGoS as 42.6k, battswarm as 1,015k)
fmt() {
  awk -v x="$1" 'BEGIN{ if (x <= 0) { print "n/a"; exit }
    if (x < 100000) { printf "%.1fk", x/1000; exit }
    s=sprintf("%d", x/1000 + 0.5); o=""; while (length(s) > 3) { o="," substr(s, length(s)-2) o; s=substr(s, 1, length(s)-3) }
    print s o "k" }'
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN{ if (a <= 0 || b <= 0) print "n/a"; else printf "%.1fx", a/b }'; }
commit() { git -C "$1" rev-parse HEAD 2>/dev/null || echo "unknown (not a git checkout)"; }
dirty() { [ -z "$(git -C "$1" status --porcelain --untracked-files=no 2>/dev/null)" ] || echo " (dirty)"; }
{
  echo "# battswarm and ARGoS3 on $(hostname)"
  echo
  echo "- machine: $(nproc) CPUs, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
  echo "- date: $(date -u +%Y-%m-%dT%H:%M:%SZ), load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "- ARGoS3: $(commit "$aroot")$(dirty "$aroot") ($aroot), argos3-examples: $(commit "$esrc")$(dirty "$esrc") ($esrc)"
  echo "- battswarm: $(commit "$ROOT")$(dirty "$ROOT") ($BIN)"
  echo "- method: CPU time (user + sys) of a 2L-tick run less that of an L-tick run, best of $reps interleaved repetitions, --work $work (every timing: times.csv)"
  echo
  echo "| arena | N | ARGoS foraging | ARGoS diffusion | battswarm planar | battswarm 3D s-bot |"
  echo "|---|---|---|---|---|---|"
  for c in "${cases[@]}"; do
    IFS='|' read -r label n area <<<"$c"
    echo "| $label | $n | $(fmt "${best[foraging|$n|$area]}") | $(fmt "${best[diffusion|$n|$area]}") | $(fmt "${best[planar|$n|$area]}") | $(fmt "${best[full|$n|$area]}") |"
  done
  echo
  echo "| arena | N | planar / ARGoS diffusion | 3D s-bot / ARGoS diffusion |"
  echo "|---|---|---|---|"
  for c in "${cases[@]}"; do
    IFS='|' read -r label n area <<<"$c"
    echo "| $label | $n | $(ratio "${best[planar|$n|$area]}" "${best[diffusion|$n|$area]}") | $(ratio "${best[full|$n|$area]}" "${best[diffusion|$n|$area]}") |"
  done
} | tee "$out/compare-argos.md"
echo "compare-argos: written to $out/compare-argos.md" >&2
