# laser_filters ScanShadowsFilter values of the original stack (degrees, beams).
min_angle: 10.0
max_angle: 170.0
neighbors: 3            # the original 20 removes most of a box outline under 1 cm range noise (carolo_filters README)
window: 1
remove_shadow_start_point: false
