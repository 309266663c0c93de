# A tight course (60.7 m, counter-clockwise): three left curves of 1.5 m centre-line radius (the
# right lane 1.95 m, the left lane 1.05 m), the last of them followed directly by a right curve
# (an S-bend without a straight). Made by
#   random_scenario --seed 34 --obstacles 5 --lane mixed --min-radius 1.5 --s-bends tight
#                   --obstacles-in-curves
name: tight
lane_width: 0.9
marking_width: 0.05
middle_dash: [0.4, 0.4]
closed: true
segments:
  - straight: 9.5
  - arc: {radius: 1.5, angle: 90}
  - straight: 7.876903852480572
  - arc: {radius: 6.75, angle: 60}
  - straight: 7.142156039843572
  - arc: {radius: 1.5, angle: 60}
  - straight: 4.7
  - arc: {radius: 1.5, angle: 90}
  - arc: {radius: 5.25, angle: -60}
  - straight: 0.6
  - arc: {radius: 5.75, angle: 120}
