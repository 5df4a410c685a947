swarm: {size: !!str 4, placement: ! nest}
method: !custom null
render:
  dir: &d !!binary aGk=
  frames_at_s: !!seq [1, !!float 2]
!!str seed: 1
