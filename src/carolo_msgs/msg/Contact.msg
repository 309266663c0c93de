# A contact between the robot and another simulated body (ground truth, evaluation only).
string body                    # the other body, e.g. "obstacle_3"
string robot_link              # the robot's link in contact
geometry_msgs/Point position   # contact point in the world frame
float64 normal_force           # [N]
