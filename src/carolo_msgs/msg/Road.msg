# The detected road: three markings and the two lane centre lines.
Header header                  # frame_id base_footprint, stamp of the camera image
bool found                     # false: no road visible; the lines carry no data then
RoadLine lineLeft              # solid left border
RoadLine lineMiddle            # dashed middle line
RoadLine lineRight             # solid right border
RoadLine laneLeft              # centre line of the left lane
RoadLine laneRight             # centre line of the right lane
float32 laneWidthLeft          # [m], between the left border and the middle line
float32 laneWidthRight         # [m], between the middle line and the right border
