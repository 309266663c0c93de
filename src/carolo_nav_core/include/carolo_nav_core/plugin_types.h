// The types the plugin interfaces hand to their plugins, declared once for all of them and only declared:
// carolo_nav_core does not depend on carolo_costmap, and a plugin includes the definitions it uses.
#pragma once

namespace tf2_ros {
class Buffer;
}
namespace carolo_costmap {
class Costmap2DROS;
}
