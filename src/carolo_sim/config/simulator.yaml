# Simulator parameters (the robot's sensors and drive come from the robot config file).
physics_dt: 0.005          # s, Bullet step
clock_rate: 100.0          # Hz of /clock in sim time
ground_truth_rate: 50.0    # Hz of ground_truth/odom
odom_frame: odom
base_frame: base_footprint
# config_overrides: {camera: {noise_sigma: 0.0}}   # per-run overrides of the robot config
