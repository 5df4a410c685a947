# One short run: 16 s-bots, the Null-informed adaptive method, planar fidelity, with a video.
seed: 1
method: "null"
swarm:
  size: 16
stop:
  time_limit_s: 600
output:
  trajectory: true
render:
  video: true
  camera: overview
  width: 1280
  height: 720
  stride_s: 1.0
  frames_at_s: [60]
