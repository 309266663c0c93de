# The Parallax ArloBot as the thesis simulated it. One file per robot: geometry (read by the xacro
# URDF) and sensors/drive (read by the simulator). Copy and edit it to describe another robot.
geometry:
  base_radius: 0.2245          # m, cylinder of base_link
  base_height: 0.10            # m, visual/collision height of the base cylinder
  base_z: 0.10125              # m, base_link above base_footprint
  base_mass: 2.0               # kg
  wheel_radius: 0.0762         # m
  wheel_width: 0.03            # m
  wheel_separation: 0.38105    # m, between the wheel contact points
  wheel_mass: 0.2              # kg
  wheel_mu: 1.0                # Coulomb friction of the driven wheels
  wheel_mu2: 0.8
  caster_radius: 0.050625      # m
  caster_x: 0.18745            # m, casters at x = +/- this value
  lidar_x: 0.175               # m, hokuyo_link in base_link
  lidar_z: 0.035
  camera_x: 0.18               # m, camera_link in base_link
  camera_height: 0.6           # m above the ground
  camera_pitch: 1.22173        # rad (70 deg) pitched down
  imu_x: 0.0                   # m, imu_link at the base_link origin
  imu_z: 0.0

drive:
  rate: 100.0                  # Hz, diff-drive controller
  max_linear_acceleration: 1.0     # m/s^2
  max_angular_acceleration: 3.0    # rad/s^2
  max_linear_velocity: 1.2         # m/s
  max_angular_velocity: 3.0        # rad/s
  cmd_timeout: 0.5             # s without cmd_vel -> brake to a stop within the limits
  max_wheel_torque: 5.0        # Nm

encoder:
  rate: 50.0                   # Hz, encoder_odom and joint_states
  ticks_per_revolution: 2048
  # Systematic odometry errors (UMBmark): the odometry model assumes the nominal geometry while the
  # real wheels differ. separation_factor: effective / nominal wheel separation (scrub of the wide
  # tyres in turns); diameter_ratio: right / left effective wheel diameter.
  separation_factor: 1.04
  diameter_ratio: 1.0

lidar:
  rate: 10.0
  samples: 683
  angle_min: -2.0944
  angle_max: 2.0944
  range_min: 0.09
  range_max: 4.0
  resolution: 0.001            # m, ranges are rounded to this
  noise_sigma: 0.01            # m
  # mixed-pixel (edge) effect at depth discontinuities
  edge_min_jump: 0.05          # m, depth step between neighbouring beams that makes an edge
  edge_probability: 0.8        # chance that the beam next to an edge returns a mixed range
  edge_max_points: 3           # beams behind an edge that may return mixed ranges

camera:
  rate: 30.0
  width: 640
  height: 480
  hfov: 2.40855                # rad
  noise_sigma: 0.007           # of the full intensity range
  texture_resolution: 0.003    # m per texel of the road texture (exact ground to < 1 px)

imu:
  rate: 100.0
  angular_velocity_noise: 0.01     # rad/s
  linear_acceleration_noise: 0.01  # m/s^2
  orientation_noise: 0.01          # rad
  gyro_bias_sigma: 0.0005          # rad/s, bias drawn at start
  gyro_bias_walk: 0.00002          # rad/s/sqrt(s)
