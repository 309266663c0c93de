# laser_filters ScanShadowsFilter values of the original stack (degrees, beams).
min_angle: 10.0
max_angle: 170.0
neighbors: 20
window: 1
remove_shadow_start_point: false
