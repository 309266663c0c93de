# The default Carolo-style course (55.5 m, counter-clockwise): a long straight, a wide left curve
# (r 5 m), a tight left hairpin (r 2 m), an S-bend with a right curve and two left curves.
name: default
lane_width: 0.9
marking_width: 0.05
middle_dash: [0.4, 0.4]
closed: true
segments:
  - straight: 10.0
  - arc: {radius: 5.0, angle: 90}
  - straight: 6.5
  - arc: {radius: 2.0, angle: 90}
  - straight: 6.5
  - arc: {radius: 2.5, angle: 90}
  - arc: {radius: 2.5, angle: -90}
  - straight: 2.0
  - arc: {radius: 2.5, angle: 90}
  - straight: 3.0
  - arc: {radius: 3.0, angle: 90}
