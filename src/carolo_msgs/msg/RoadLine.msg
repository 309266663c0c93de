# One road line (a marking or a lane centre line) in the frame of the enclosing Road's header
# (base_footprint: x forward, y left).
geometry_msgs/Point[] points   # measured points supporting the line, ordered by x
float64[] coefficients         # polynomial y = sum_i coefficients[i] * x^i
float64 x_min                  # valid domain of the polynomial [m]
float64 x_max                  # the farthest supported point marks the end of validity
float32 confidence             # 0 (guessed) .. 1 (well supported by measurements)
bool valid                     # false: this line was not found (coefficients empty)
