# Link offsets in metres, as UR's default_kinematics.yaml lays them out.
kinematics:
  shoulder:
    x: 0
    y: 0
    z: 0.1625
    roll: 0
  upper_arm: {x: -0.425, z: 0.0, pitch: 0.0}
  forearm:
    x: -0.3922
    yaw: !degrees 0
joints: [shoulder_pan, shoulder_lift, elbow]
limits:
  - {lower: -6.283185307179586, upper: 6.283185307179586, effort: 150.0, velocity: 3.14}
  - lower: -3.14
    upper: 3.14
    effort: 150.0
    velocity: 3.14
  - {lower: -3.14, upper: 3.14, effort: 28.0, velocity: 3.14}
