#include "carolo_slam/map_io.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace carolo_slam {
namespace {

std::string tempBase() {
  char pattern[] = "/tmp/carolo_slam_map_XXXXXX";
  const int fd = mkstemp(pattern);
  close(fd);
  std::remove(pattern);
  return pattern;
}

TEST(MapIo, RoundTripKeepsCellsResolutionAndOrigin) {
  OccupancyMap map;
  map.resolution = 0.025;
  map.origin_x = -3.125;
  map.origin_y = 1.5;
  map.origin_yaw = 0.0;
  map.width = 37;
  map.height = 23;
  for (int i = 0; i < map.width * map.height; ++i) map.data.push_back(i % 7 == 0 ? 100 : (i % 5 == 0 ? 0 : -1));
  const std::string base = tempBase();
  std::string error;
  ASSERT_TRUE(saveMap(map, base, &error)) << error;
  std::ifstream yaml(base + ".yaml");
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  for (const char* key :
       {"image:", "resolution:", "origin:", "negate: 0", "occupied_thresh: 0.65", "free_thresh: 0.196"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  OccupancyMap loaded;
  ASSERT_TRUE(loadMap(base + ".yaml", &loaded, &error)) << error;
  EXPECT_EQ(loaded.width, map.width);
  EXPECT_EQ(loaded.height, map.height);
  EXPECT_DOUBLE_EQ(loaded.resolution, map.resolution);
  EXPECT_DOUBLE_EQ(loaded.origin_x, map.origin_x);
  EXPECT_DOUBLE_EQ(loaded.origin_y, map.origin_y);
  EXPECT_EQ(loaded.data, map.data);
  std::remove((base + ".yaml").c_str());
  std::remove((base + ".pgm").c_str());
}

TEST(MapIo, ReadsMapServerFilesWithCommentsAndNegate) {
  const std::string base = tempBase();
  {
    std::ofstream pgm(base + ".pgm", std::ios::binary);
    pgm << "P5\n# a comment\n3 1\n255\n";
    pgm.put(static_cast<char>(0));
    pgm.put(static_cast<char>(255));
    pgm.put(static_cast<char>(205));
    std::ofstream yaml(base + ".yaml");
    yaml << "image: " << base << ".pgm  # absolute\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\nnegate: 1\n"
         << "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  OccupancyMap map;
  std::string error;
  ASSERT_TRUE(loadMap(base + ".yaml", &map, &error)) << error;
  ASSERT_EQ(map.data.size(), 3u);
  EXPECT_EQ(map.data[0], 0);    // negated: black is free
  EXPECT_EQ(map.data[1], 100);  // white is occupied
  EXPECT_EQ(map.data[2], 100);  // 205/255 = 0.80 > 0.65
  std::remove((base + ".yaml").c_str());
  std::remove((base + ".pgm").c_str());
}

TEST(MapIo, ReportsBadFiles) {
  OccupancyMap map;
  std::string error;
  EXPECT_FALSE(loadMap("/nonexistent/map.yaml", &map, &error));
  EXPECT_NE(error.find("/nonexistent/map.yaml"), std::string::npos);
  const std::string base = tempBase();
  {
    std::ofstream yaml(base + ".yaml");
    yaml << "image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  }
  EXPECT_FALSE(loadMap(base + ".yaml", &map, &error));
  EXPECT_NE(error.find("missing.pgm"), std::string::npos);
  {
    std::ofstream yaml(base + ".yaml");
    yaml << "image: missing.pgm\nresolution: fine\norigin: [0, 0, 0]\n";
  }
  EXPECT_FALSE(loadMap(base + ".yaml", &map, &error));
  EXPECT_NE(error.find("resolution"), std::string::npos);
  EXPECT_FALSE(saveMap(OccupancyMap(), base, &error));
  std::remove((base + ".yaml").c_str());
}

}  // namespace
}  // namespace carolo_slam

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
