// The C++ camera core against brute-force geometry: every pixel centre's ray intersected with the
// ground plane (and a box) analytically; a pixel may differ only within one pixel of an edge.
#include "carolo_sim/camera_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>

using carolo_sim::Box;
using carolo_sim::CameraRenderer;
using carolo_sim::GroundTexture;
using carolo_sim::PinholeModel;
using carolo_sim::RendererOptions;

namespace {

constexpr double kStripeHalf = 0.025;  // m, a white stripe along the world x axis at |y| <= this

GroundTexture stripeTexture() {
  GroundTexture t;
  t.resolution = 0.003;
  t.origin_x = -2.0;
  t.origin_y = -3.0;
  t.image = cv::Mat(static_cast<int>(6.0 / t.resolution), static_cast<int>(14.0 / t.resolution), CV_8UC1,
                    cv::Scalar(carolo_sim::kRoadGray));
  for (int i = 0; i < t.image.rows; ++i) {
    // texel i covers y in [origin + i r - r/2, origin + i r + r/2]: white where its centre is on the stripe
    const double y = t.origin_y + i * t.resolution;
    if (std::abs(y) <= kStripeHalf) t.image.row(i).setTo(carolo_sim::kMarkingGray);
  }
  return t;
}

// Optical frame of a camera at (x, y, height) looking along world yaw, pitched down by `pitch`.
cv::Matx44d cameraPose(double x, double y, double yaw, double height, double pitch) {
  const cv::Vec3d f(std::cos(pitch), 0, -std::sin(pitch)), r(0, -1, 0), d(-std::sin(pitch), 0, -std::cos(pitch));
  const cv::Matx33d Rz(std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1);
  const cv::Matx33d R = Rz * cv::Matx33d(r[0], d[0], f[0], r[1], d[1], f[1], r[2], d[2], f[2]);
  return {R(0, 0), R(0, 1), R(0, 2), x, R(1, 0), R(1, 1), R(1, 2), y, R(2, 0), R(2, 1), R(2, 2), height, 0, 0, 0, 1};
}

struct Ray {
  cv::Vec3d origin, dir;
};

Ray pixelRay(const PinholeModel& cam, const cv::Matx44d& T_wc, double u, double v) {
  const cv::Vec3d local((u - cam.cx()) / cam.fx(), (v - cam.cy()) / cam.fx(), 1.0);
  cv::Vec3d dir;
  for (int i = 0; i < 3; ++i) dir[i] = T_wc(i, 0) * local[0] + T_wc(i, 1) * local[1] + T_wc(i, 2) * local[2];
  return {{T_wc(0, 3), T_wc(1, 3), T_wc(2, 3)}, dir};
}

// Slab test of an axis-aligned (yaw 0) box: the entry distance, if the ray hits it.
std::optional<double> hitBox(const Ray& ray, const Box& b) {
  const double lo[3] = {b.x - b.length / 2, b.y - b.width / 2, 0.0};
  const double hi[3] = {b.x + b.length / 2, b.y + b.width / 2, b.height};
  double t0 = 0.0, t1 = 1e9;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(ray.dir[i]) < 1e-12) {
      if (ray.origin[i] < lo[i] || ray.origin[i] > hi[i]) return std::nullopt;
      continue;
    }
    double a = (lo[i] - ray.origin[i]) / ray.dir[i], c = (hi[i] - ray.origin[i]) / ray.dir[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

enum class Seen { kSky, kRoad, kStripe, kBox, kOffTexture };

const GroundTexture& texture() {
  static const GroundTexture t = stripeTexture();
  return t;
}

Seen analytic(const PinholeModel& cam, const cv::Matx44d& T_wc, const std::vector<Box>& boxes, double u, double v) {
  const Ray ray = pixelRay(cam, T_wc, u, v);
  std::optional<double> t_box;
  for (const Box& b : boxes) {
    if (auto t = hitBox(ray, b); t && (!t_box || *t < *t_box)) t_box = t;
  }
  if (ray.dir[2] >= 0) return t_box ? Seen::kBox : Seen::kSky;
  const double t_ground = -ray.origin[2] / ray.dir[2];
  if (t_box && *t_box <= t_ground) return Seen::kBox;
  const double x = ray.origin[0] + t_ground * ray.dir[0], y = ray.origin[1] + t_ground * ray.dir[1];
  const GroundTexture& tex = texture();
  if (x < tex.origin_x || x > tex.origin_x + (tex.image.cols - 1) * tex.resolution || y < tex.origin_y ||
      y > tex.origin_y + (tex.image.rows - 1) * tex.resolution)
    return Seen::kOffTexture;
  return std::abs(y) <= kStripeHalf ? Seen::kStripe : Seen::kRoad;
}

Seen rendered(const cv::Vec3b& px) {
  if (px[0] == carolo_sim::kSkyGray && px[1] == carolo_sim::kSkyGray) return Seen::kSky;
  if (px[0] == carolo_sim::kMarkingGray && px[1] == carolo_sim::kMarkingGray) return Seen::kStripe;
  if (px[0] == carolo_sim::kRoadGray && px[1] == carolo_sim::kRoadGray) return Seen::kRoad;
  if (px[0] == carolo_sim::kOffroadGray && px[1] == carolo_sim::kOffroadGray) return Seen::kOffTexture;
  return Seen::kBox;
}

struct Comparison {
  int compared = 0, wrong = 0;
  std::map<Seen, int> seen;
};

// Pixels whose analytic class is the same at ±1 px in u and v are at least a pixel from every edge:
// those must render as the analytic class.
Comparison compare(const PinholeModel& cam, const cv::Matx44d& T_wc, const std::vector<Box>& boxes,
                   const cv::Mat& img) {
  Comparison c;
  for (int v = 0; v < cam.height; v += 2) {
    for (int u = 0; u < cam.width; u += 2) {
      const Seen a = analytic(cam, T_wc, boxes, u, v);
      bool interior = true;
      for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        interior = interior && analytic(cam, T_wc, boxes, u + du, v + dv) == a;
      }
      if (!interior) continue;
      ++c.compared;
      ++c.seen[a];
      if (rendered(img.at<cv::Vec3b>(v, u)) != a) ++c.wrong;
    }
  }
  return c;
}

PinholeModel arloCamera() {
  return PinholeModel{640, 480, 2.40855};
}

}  // namespace

TEST(CameraRenderer, StripeAndSkyMatchTheAnalyticProjectionWithinOnePixel) {
  const PinholeModel cam = arloCamera();
  CameraRenderer renderer(cam, texture(), {}, RendererOptions{});
  cv::Mat img;
  for (const double pitch : {1.22173, 0.9, 0.4}) {
    for (const double yaw : {0.0, 0.3, -0.5}) {
      const cv::Matx44d T_wc = cameraPose(0.5, 0.2, yaw, 0.6, pitch);
      renderer.render(T_wc, nullptr, img);
      Comparison c = compare(cam, T_wc, {}, img);
      EXPECT_EQ(c.wrong, 0) << "pitch " << pitch << " yaw " << yaw << ": " << c.wrong << " of " << c.compared;
      EXPECT_GT(c.seen[Seen::kStripe], 50) << "the stripe is in view";
      if (pitch < 1.0) EXPECT_GT(c.seen[Seen::kSky], 1000) << "the horizon is in view at pitch " << pitch;
    }
  }
}

TEST(CameraRenderer, BoxHidesTheStripeBehindIt) {
  const PinholeModel cam = arloCamera();
  const std::vector<Box> boxes{{1.6, 0.0, 0.0, 0.4, 0.3, 0.3}};
  CameraRenderer renderer(cam, texture(), boxes, RendererOptions{});
  cv::Mat img;
  for (const double x : {0.0, 0.6, 1.0}) {
    const cv::Matx44d T_wc = cameraPose(x, 0.05, 0.1, 0.6, 1.22173);
    renderer.render(T_wc, nullptr, img);
    Comparison c = compare(cam, T_wc, boxes, img);
    EXPECT_EQ(c.wrong, 0) << "camera at x=" << x << ": " << c.wrong << " of " << c.compared;
    EXPECT_GT(c.seen[Seen::kBox], 200);
    EXPECT_GT(c.seen[Seen::kStripe], 50);
  }
}

// Which box a pixel's ray meets first: -1 none, 0 the first, 1 the second.
int nearestBox(const PinholeModel& cam, const cv::Matx44d& T_wc, const Box& a, const Box& b, double u, double v) {
  const Ray ray = pixelRay(cam, T_wc, u, v);
  const std::optional<double> ta = hitBox(ray, a), tb = hitBox(ray, b);
  if (!ta && !tb) return -1;
  return (ta && (!tb || *ta <= *tb)) ? 0 : 1;
}

// Whether a pixel shows one of the shades (top 1.0, sides 0.7 to 1.0) the renderer gives `rgb`.
bool shadeOf(const cv::Vec3b& px, const cv::Vec3b& rgb) {
  for (int k = 1; k <= 4; ++k) {  // the renderer's own expression, so that the truncation agrees
    const double shade = 0.6 + 0.1 * k;
    bool same = true;
    for (int ch = 0; ch < 3; ++ch) same = same && px[ch] == static_cast<int>(rgb[ch] * shade);
    if (same) return true;
  }
  return false;
}

TEST(CameraRenderer, TheNearerBoxPaintsOverTheFartherWhicheverListItIsIn) {
  // a low box in front of a taller one, both straight ahead: the far one shows above and beside
  const PinholeModel cam = arloCamera();
  const Box near_box{1.6, 0.0, 0.0, 0.4, 0.3, 0.3}, far_box{2.4, 0.15, 0.0, 0.4, 0.5, 0.6};
  const RendererOptions options;
  const cv::Matx44d T_wc = cameraPose(0.0, 0.0, 0.0, 0.6, 1.0);
  // the roadside blocks follow the obstacles in the renderer's list: the far roadside box would
  // cover the near obstacle if the boxes were drawn in list order
  for (const bool near_is_obstacle : {true, false}) {
    const Box& obstacle = near_is_obstacle ? near_box : far_box;
    const Box& roadside = near_is_obstacle ? far_box : near_box;
    CameraRenderer renderer(cam, texture(), {obstacle}, options, {roadside});
    cv::Mat img;
    renderer.render(T_wc, nullptr, img);
    int wrong = 0, obstacle_px = 0, roadside_px = 0;
    for (int v = 1; v < cam.height - 1; v += 2) {
      for (int u = 1; u < cam.width - 1; u += 2) {
        const int k = nearestBox(cam, T_wc, obstacle, roadside, u, v);
        bool interior = k >= 0;
        for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          interior = interior && nearestBox(cam, T_wc, obstacle, roadside, u + du, v + dv) == k;
        }
        if (!interior) continue;
        const cv::Vec3b px = img.at<cv::Vec3b>(v, u);
        (k == 0 ? obstacle_px : roadside_px) += 1;
        if (!shadeOf(px, k == 0 ? options.obstacle_rgb : options.roadside_rgb)) ++wrong;
      }
    }
    EXPECT_EQ(wrong, 0) << "near box an obstacle: " << near_is_obstacle;
    EXPECT_GT(obstacle_px, 200);
    EXPECT_GT(roadside_px, 200);
  }
}

TEST(CameraRenderer, BoxCloserThanTheNearPlaneIsClippedNotWrapped) {
  // the camera above the box's edge: part of the box is behind the camera
  const PinholeModel cam = arloCamera();
  const std::vector<Box> boxes{{0.9, 0.0, 0.0, 0.4, 0.3, 0.3}};
  CameraRenderer renderer(cam, texture(), boxes, RendererOptions{});
  cv::Mat img;
  const cv::Matx44d T_wc = cameraPose(0.75, 0.0, 0.0, 0.6, 0.4);
  renderer.render(T_wc, nullptr, img);
  Comparison c = compare(cam, T_wc, boxes, img);
  EXPECT_EQ(c.wrong, 0) << c.wrong << " of " << c.compared;
  EXPECT_GT(c.seen[Seen::kBox], 1000);
}

TEST(CameraRenderer, TopPlateCoversTheGroundUnderIt) {
  const PinholeModel cam = arloCamera();
  RendererOptions options;
  options.body_radius = 0.2;
  options.body_height = 0.17;
  CameraRenderer renderer(cam, texture(), {}, options);
  cv::Mat img;
  cv::Matx44d base = cv::Matx44d::eye();  // base_footprint at (1, 0), the camera 0.18 m ahead of it
  base(0, 3) = 1.0;
  const cv::Matx44d T_wc = cameraPose(1.18, 0.0, 0.0, 0.6, 1.22173);
  renderer.render(T_wc, &base, img);
  // a point of the plate in front of the camera projects onto plate colour; ground far ahead does not
  auto project = [&](const cv::Vec3d& w) {
    const cv::Matx44d T_cw = carolo_sim::invertRigid(T_wc);
    cv::Vec3d p;
    for (int i = 0; i < 3; ++i) p[i] = T_cw(i, 0) * w[0] + T_cw(i, 1) * w[1] + T_cw(i, 2) * w[2] + T_cw(i, 3);
    return cv::Point(static_cast<int>(std::lround(p[0] / p[2] * cam.fx() + cam.cx())),
                     static_cast<int>(std::lround(p[1] / p[2] * cam.fx() + cam.cy())));
  };
  const cv::Point on_plate = project({1.12, 0.05, 0.17});
  ASSERT_TRUE(cv::Rect(0, 0, cam.width, cam.height).contains(on_plate));
  EXPECT_EQ(img.at<cv::Vec3b>(on_plate), cv::Vec3b(45, 45, 50));
  const cv::Point ahead = project({3.0, 0.0, 0.0});
  EXPECT_EQ(img.at<cv::Vec3b>(ahead)[0], carolo_sim::kMarkingGray);
}

TEST(CameraRenderer, NoiseHasTheConfiguredSigmaAndChangesEveryFrame) {
  const PinholeModel cam = arloCamera();
  RendererOptions options;
  options.noise_sigma = 0.02;
  options.seed = 7;
  CameraRenderer clean(cam, texture(), {}, RendererOptions{});
  CameraRenderer noisy(cam, texture(), {}, options);
  const cv::Matx44d T_wc = cameraPose(0.5, 1.5, 0.0, 0.6, 1.22173);  // road only (stripe off to the side)
  cv::Mat a, b, ref;
  clean.render(T_wc, nullptr, ref);
  noisy.render(T_wc, nullptr, a);
  noisy.render(T_wc, nullptr, b);
  cv::Mat diff;
  cv::Mat(a).convertTo(diff, CV_64FC3);
  cv::Mat ref64;
  ref.convertTo(ref64, CV_64FC3);
  diff -= ref64;
  // road pixels (gray 20) are far from saturation for sigma 0.02 * 255 = 5.1
  const cv::Mat road_mask = ref.reshape(1, ref.rows * ref.cols).col(0) == carolo_sim::kRoadGray;
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1, diff.rows * diff.cols).col(0), mean, stddev, road_mask);
  EXPECT_NEAR(mean[0], 0.0, 0.1);
  EXPECT_NEAR(stddev[0], 0.02 * 255.0, 0.02 * 255.0 * 0.05);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0.0) << "two frames carry the same noise";
}

TEST(CameraRenderer, RejectsBadConfiguration) {
  EXPECT_THROW(CameraRenderer(PinholeModel{0, 480, 2.0}, texture(), {}, RendererOptions{}), std::invalid_argument);
  EXPECT_THROW(CameraRenderer(PinholeModel{640, 480, 3.5}, texture(), {}, RendererOptions{}), std::invalid_argument);
  GroundTexture empty;
  EXPECT_THROW(CameraRenderer(arloCamera(), empty, {}, RendererOptions{}), std::invalid_argument);
  GroundTexture bad = texture();
  bad.resolution = 0.0;
  EXPECT_THROW(CameraRenderer(arloCamera(), bad, {}, RendererOptions{}), std::invalid_argument);
}
