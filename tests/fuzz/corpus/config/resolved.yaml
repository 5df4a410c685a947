seed: 1
method: "null"
arena:
  size_x: 12
  size_y: 6
  wall_height: 0.2
  wall_thickness: 0.05
  nest_center: {x: 2, y: 3}
  nest_size: {x: 1, y: 4}
  light_height: 1
resources:
  distribution: single_source
  on_field: 25
  respawn_until: 100
  size: 0.1
  band_x_min: 9.6
  band_x_max: 10.8
  wall_margin: 0.2
  clusters: 3
  cluster_sigma: 0.4
  powerlaw_exponent: 2
swarm:
  size: 16
  placement: nest
  scatter_min: {x: 1, y: 1}
  scatter_max: {x: 10, y: 5}
  fidelity: planar
robot:
  radius: 0.058
  height: 0.1
  mass: 0.7
  speed: 0.15
  max_wheel_speed: 0.3
  max_wheel_torque: 0.5
  proximity_range: 0.15
  proximity_sensors: 8
  pickup_range: 0.1
  resource_sensor_range: 0.5
  heading_noise: 0.1
  encounter_reset: 0.4
  avoid_gain: 1
energy:
  alpha_s: 0.00125
  alpha_r: 0.001
  p: 0.005
  nest_delay_s: 20
adaptive:
  EL_init: 0.3
  C_init: 0.5
  w1: 0.3
  w2: 0.1
  w3: 0.005
  w1C: 0.2
  w2C: 0.1
  w3C: 0.005
  tau_s: 10
  EL_min: 0.1
  C_min: 0.05
  v_cap: -1
  collect_s: 1
  collect_success: 1
baseline:
  retreat_below: 0.3
labella:
  P_min: 0.0015
  P_max: 0.05
  P_init: 0.033
  delta: 0.005
liu:
  Ts_init_s: 800
  Ts_min_s: 100
  Ts_max_s: 800
  step_v_s: 20
  step_f_s: 40
  step_nf_s: 80
stop:
  time_limit_s: 600
physics:
  control_hz: 5
  substeps: 2
  full_substeps: 10
  friction: 0.8
  quickstep_iterations: 10
output:
  timeseries: true
  rounds: true
  trajectory: true
render:
  video: true
  camera: overview
  follow_robot: 0
  width: 1280
  height: 720
  fps: 30
  stride_s: 1
  frames_at_s: [60]
  battery_bars: true
  msaa: 4
  dir: ""
