arena: &a {size_x: 12, size_y: 6}
swarm: {size: 4, placement: scatter, scatter_min: {x: 1, y: 0}, scatter_max: {x: 10, y: 5}}
render: {frames_at_s: [0, 2.5, 1e1], dir: "a6}
sa &[[[[[[[[[YYYYYYYYYYYYYY: &a [1, 1]
[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[render:
   fra[

_ ]"}
adaptive: {EL_init: 0.2, C_init: 0.6, v_cap: -1}
seed: 184467440709551615
