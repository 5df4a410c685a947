# The paper's experiment (Chen, Harwell, Gini, "Maximizing Energy Battery Efficiency in Swarm
# Robotics") as read in docs/paper-reading.md: the base of the Fig. 1 and Fig. 2 batches.
# Keys not listed keep their defaults; `battswarm show configs/paper.yaml` prints them all.
seed: 0
method: baseline
arena:                 # 12 m x 6 m, nest patch 1 m x 4 m centred at (2, 3)
  size_x: 12
  size_y: 6
  nest_center: {x: 2, y: 3}
  nest_size: {x: 1, y: 4}
resources:             # single source band x in [9.6, 10.8] m; 25 on the field, 125 in all
  distribution: single_source
  on_field: 25
  respawn_until: 100
  band_x_min: 9.6
  band_x_max: 10.8
swarm:
  size: 16
  placement: nest
  fidelity: planar
energy:                # battery fractions per second; p per collection
  alpha_s: 0.00125
  alpha_r: 0.001
  p: 0.005
  nest_delay_s: 20
adaptive:              # Table 2 weights, tau 10 s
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
baseline:
  retreat_below: 0.3
labella:               # paper Sec. 4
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
  time_limit_s: 20000  # authors' code: 100000 ticks at 5 ticks/s
physics:
  control_hz: 5
