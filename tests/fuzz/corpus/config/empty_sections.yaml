swarm:
robot: {}
arena:
  nest_center:
  nest_size: ~
render: ""
