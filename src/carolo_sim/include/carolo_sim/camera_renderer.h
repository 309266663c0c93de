// The simulated camera's frame: the flat road by a ground-plane homography of a top-down texture,
// the sky above the horizon, the robot's own top plate and the obstacle and roadside boxes drawn on top.
// The same algorithm as carolo_sim/camera.py (the reference the tests compare against), without
// ROS, so the node that publishes frames stays thin.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace carolo_sim {

constexpr int kRoadGray = 20;
constexpr int kMarkingGray = 235;
constexpr int kOffroadGray = 70;
constexpr int kSkyGray = 150;

// Pinhole with square pixels, principal point at the image centre; pixel centres at integer
// coordinates (the OpenCV/ROS convention).
struct PinholeModel {
  int width = 640;
  int height = 480;
  double hfov = 2.40855;  // rad

  double fx() const;
  double cx() const { return (width - 1) / 2.0; }
  double cy() const { return (height - 1) / 2.0; }
  cv::Matx33d K() const;
};

// A top-down grayscale image of the course; texel (i, j) covers world
// (origin_x + j * resolution, origin_y + i * resolution).
struct GroundTexture {
  cv::Mat image;  // CV_8UC1
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.003;  // m per texel
};

// A static box standing on the ground.
struct Box {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double length = 0.4, width = 0.3, height = 0.3;
};

struct RendererOptions {
  double noise_sigma = 0.0;  // of the full intensity range
  std::uint32_t seed = 0;
  double body_radius = 0.0;  // m, the top plate seen at the bottom of the image (0 = none)
  double body_height = 0.0;  // m above the ground
  cv::Vec3b obstacle_rgb{190, 120, 60};
  cv::Vec3b roadside_rgb{110, 140, 170};
  double max_view_distance = 12.0;  // m, boxes farther than this are not drawn
};

class CameraRenderer {
 public:
  // `obstacles` and `roadside` (the blocks of the roadside objects) differ only in their colour.
  // Throws std::invalid_argument on an empty texture, a non-positive resolution or image size.
  CameraRenderer(const PinholeModel& camera, GroundTexture texture, std::vector<Box> obstacles,
                 const RendererOptions& options, std::vector<Box> roadside = {});

  // Renders into `rgb` (CV_8UC3, R first; reallocated only if its size or type differ).
  // T_world_cam: pose of the optical frame; T_world_base: pose of base_footprint, or nullptr.
  void render(const cv::Matx44d& T_world_cam, const cv::Matx44d* T_world_base, cv::Mat& rgb);

  // Homography from texel coordinates to image pixels for the z = 0 plane.
  cv::Matx33d groundHomography(const cv::Matx44d& T_cam_world) const;

  const PinholeModel& camera() const { return camera_; }

 private:
  void maskSky(cv::Mat& gray, const cv::Matx44d& T_world_cam) const;
  void fillWorldPolygon(cv::Mat& rgb, const cv::Matx44d& T_cam_world, const std::vector<cv::Vec3d>& poly,
                        const cv::Scalar& color) const;
  bool mayBeVisible(const cv::Matx44d& T_cam_world, const Box& box) const;
  void drawBox(cv::Mat& rgb, const cv::Matx44d& T_cam_world, const cv::Vec3d& cam_pos, const Box& box,
               const cv::Vec3b& rgb_colour) const;
  void drawBody(cv::Mat& rgb, const cv::Matx44d& T_cam_world, const cv::Matx44d& T_world_base) const;
  void addNoise(cv::Mat& rgb);

  PinholeModel camera_;
  GroundTexture texture_;
  struct ColouredBox {
    Box box;
    cv::Vec3b rgb;
  };
  std::vector<ColouredBox> boxes_;  // the obstacles, then the roadside blocks
  RendererOptions options_;
  cv::Mat gray_;
  std::mt19937 rng_;
  std::vector<std::pair<cv::Mat, cv::Mat>> noise_bank_;  // (positive part, negative part)
};

// 4x4 rigid transform from a position and a unit quaternion (x, y, z, w).
cv::Matx44d poseMatrix(double px, double py, double pz, double qx, double qy, double qz, double qw);
cv::Matx44d invertRigid(const cv::Matx44d& T);

}  // namespace carolo_sim
