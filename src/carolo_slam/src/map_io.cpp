#include "carolo_slam/map_io.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace carolo_slam {

namespace {

constexpr double kOccupiedThreshold = 0.65;
constexpr double kFreeThreshold = 0.196;

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\"'");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\"'");
  return text.substr(begin, end - begin + 1);
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Reads the next PGM header token, skipping comments.
bool nextToken(std::istream& in, std::string* token) {
  while (in >> *token) {
    if ((*token)[0] != '#') return true;
    std::string rest;
    std::getline(in, rest);
  }
  return false;
}

}  // namespace

bool saveMap(const OccupancyMap& map, const std::string& base_path, std::string* error) {
  if (map.width <= 0 || map.height <= 0 || map.data.size() != static_cast<size_t>(map.width) * map.height) {
    *error = "the map is empty";
    return false;
  }
  const std::string pgm_path = base_path + ".pgm", yaml_path = base_path + ".yaml";
  std::ofstream pgm(pgm_path, std::ios::binary);
  if (!pgm) {
    *error = "cannot write " + pgm_path;
    return false;
  }
  pgm << "P5\n# CREATOR: carolo_slam " << map.resolution << " m/pix\n" << map.width << " " << map.height << "\n255\n";
  // The image's first row is the map's top row (largest y).
  for (int iy = map.height - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      const int8_t value = map.data[static_cast<size_t>(iy) * map.width + ix];
      const unsigned char pixel =
          value < 0 ? 205 : (value >= kOccupiedThreshold * 100 ? 0 : (value <= kFreeThreshold * 100 ? 254 : 205));
      pgm.put(static_cast<char>(pixel));
    }
  }
  if (!pgm) {
    *error = "cannot write " + pgm_path;
    return false;
  }
  std::ofstream yaml(yaml_path);
  if (!yaml) {
    *error = "cannot write " + yaml_path;
    return false;
  }
  yaml.precision(10);
  yaml << "image: " << baseName(pgm_path) << "\nresolution: " << map.resolution << "\norigin: [" << map.origin_x << ", "
       << map.origin_y << ", " << map.origin_yaw << "]\nnegate: 0\noccupied_thresh: " << kOccupiedThreshold
       << "\nfree_thresh: " << kFreeThreshold << "\n";
  if (!yaml) {
    *error = "cannot write " + yaml_path;
    return false;
  }
  return true;
}

bool loadMap(const std::string& yaml_path, OccupancyMap* map, std::string* error) {
  std::ifstream yaml(yaml_path);
  if (!yaml) {
    *error = "cannot read " + yaml_path;
    return false;
  }
  std::string image;
  double resolution = 0.0, occupied_thresh = kOccupiedThreshold, free_thresh = kFreeThreshold;
  double origin[3] = {0.0, 0.0, 0.0};
  int negate = 0;
  bool have_origin = false;
  std::string line;
  while (std::getline(yaml, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
    try {
      if (key == "image") {
        image = value;
      } else if (key == "resolution") {
        resolution = std::stod(value);
      } else if (key == "negate") {
        negate = std::stoi(value);
      } else if (key == "occupied_thresh") {
        occupied_thresh = std::stod(value);
      } else if (key == "free_thresh") {
        free_thresh = std::stod(value);
      } else if (key == "origin") {
        std::string list = value;
        for (char& c : list)
          if (c == '[' || c == ']' || c == ',') c = ' ';
        std::istringstream in(list);
        have_origin = static_cast<bool>(in >> origin[0] >> origin[1] >> origin[2]);
      }
    } catch (const std::exception&) {
      *error = yaml_path + ": '" + key + "' has the unreadable value '" + value + "'";
      return false;
    }
  }
  if (image.empty() || !(resolution > 0.0) || !have_origin) {
    *error = yaml_path + ": needs image, resolution > 0 and origin [x, y, yaw]";
    return false;
  }
  const std::string image_path = image[0] == '/' ? image : directoryOf(yaml_path) + image;
  std::ifstream pgm(image_path, std::ios::binary);
  std::string magic, width_text, height_text, max_text;
  if (!pgm || !nextToken(pgm, &magic) || magic != "P5" || !nextToken(pgm, &width_text) ||
      !nextToken(pgm, &height_text) || !nextToken(pgm, &max_text)) {
    *error = image_path + ": not a binary PGM (P5)";
    return false;
  }
  pgm.get();  // the single whitespace after the header
  const int width = std::stoi(width_text), height = std::stoi(height_text), max_value = std::stoi(max_text);
  if (width <= 0 || height <= 0 || max_value != 255) {
    *error = image_path + ": needs a positive size and 8-bit pixels";
    return false;
  }
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height);
  if (!pgm.read(reinterpret_cast<char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()))) {
    *error = image_path + ": fewer pixels than its size";
    return false;
  }
  map->resolution = resolution;
  map->origin_x = origin[0];
  map->origin_y = origin[1];
  map->origin_yaw = origin[2];
  map->width = width;
  map->height = height;
  map->data.assign(pixels.size(), -1);
  for (int row = 0; row < height; ++row) {
    for (int ix = 0; ix < width; ++ix) {
      const unsigned char pixel = pixels[static_cast<size_t>(row) * width + ix];
      // map_server: occupancy probability from the darkness (or brightness when negated)
      const double p = negate ? pixel / 255.0 : (255.0 - pixel) / 255.0;
      int8_t value = -1;
      if (p > occupied_thresh) {
        value = 100;
      } else if (p < free_thresh) {
        value = 0;
      }
      map->data[static_cast<size_t>(height - 1 - row) * width + ix] = value;
    }
  }
  return true;
}

}  // namespace carolo_slam
