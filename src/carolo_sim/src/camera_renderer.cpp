#include "carolo_sim/camera_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace carolo_sim {
namespace {

constexpr int kFillShift = 4;       // cv fixed-point bits: polygons are drawn with 1/16-pixel precision
constexpr double kNearClip = 0.02;  // m in front of the optical centre
constexpr int kNoiseBankSize = 6;

cv::Point toFixed(double u, double v) {
  // nearbyint rounds half to even, as numpy's round does in the Python reference
  return {static_cast<int>(std::nearbyint(u * (1 << kFillShift))),
          static_cast<int>(std::nearbyint(v * (1 << kFillShift)))};
}

cv::Vec3d apply(const cv::Matx44d& T, const cv::Vec3d& p) {
  return {T(0, 0) * p[0] + T(0, 1) * p[1] + T(0, 2) * p[2] + T(0, 3),
          T(1, 0) * p[0] + T(1, 1) * p[1] + T(1, 2) * p[2] + T(1, 3),
          T(2, 0) * p[0] + T(2, 1) * p[1] + T(2, 2) * p[2] + T(2, 3)};
}

// Sutherland–Hodgman clip against z >= z_near (camera coordinates).
std::vector<cv::Vec3d> clipNear(const std::vector<cv::Vec3d>& poly, double z_near) {
  std::vector<cv::Vec3d> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Vec3d& a = poly[i];
    const cv::Vec3d& b = poly[(i + 1) % n];
    const bool in_a = a[2] >= z_near, in_b = b[2] >= z_near;
    if (in_a) out.push_back(a);
    if (in_a != in_b) {
      const double t = (z_near - a[2]) / (b[2] - a[2]);
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

// Sutherland–Hodgman clip of a 2-D polygon against a·u + b·v + c >= 0.
std::vector<cv::Vec2d> clipHalfPlane(const std::vector<cv::Vec2d>& poly, double a, double b, double c) {
  std::vector<cv::Vec2d> out;
  const std::size_t n = poly.size();
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = poly[i][0] * a + poly[i][1] * b + c;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (f[i] >= 0) out.push_back(poly[i]);
    if ((f[i] >= 0) != (f[j] >= 0)) out.push_back(poly[i] + f[i] / (f[i] - f[j]) * (poly[j] - poly[i]));
  }
  return out;
}

}  // namespace

double PinholeModel::fx() const {
  return (width / 2.0) / std::tan(hfov / 2.0);
}

cv::Matx33d PinholeModel::K() const {
  return {fx(), 0.0, cx(), 0.0, fx(), cy(), 0.0, 0.0, 1.0};
}

cv::Matx44d poseMatrix(double px, double py, double pz, double x, double y, double z, double w) {
  return {1 - 2 * (y * y + z * z),
          2 * (x * y - z * w),
          2 * (x * z + y * w),
          px,
          2 * (x * y + z * w),
          1 - 2 * (x * x + z * z),
          2 * (y * z - x * w),
          py,
          2 * (x * z - y * w),
          2 * (y * z + x * w),
          1 - 2 * (x * x + y * y),
          pz,
          0,
          0,
          0,
          1};
}

cv::Matx44d invertRigid(const cv::Matx44d& T) {
  cv::Matx44d inv = cv::Matx44d::eye();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) inv(r, c) = T(c, r);
  }
  for (int r = 0; r < 3; ++r) inv(r, 3) = -(inv(r, 0) * T(0, 3) + inv(r, 1) * T(1, 3) + inv(r, 2) * T(2, 3));
  return inv;
}

CameraRenderer::CameraRenderer(const PinholeModel& camera, GroundTexture texture, std::vector<Box> obstacles,
                               const RendererOptions& options, std::vector<Box> roadside)
    : camera_(camera), texture_(std::move(texture)), options_(options), rng_(options.seed) {
  for (const Box& box : obstacles) boxes_.push_back({box, options_.obstacle_rgb});
  for (const Box& box : roadside) boxes_.push_back({box, options_.roadside_rgb});
  if (camera_.width <= 0 || camera_.height <= 0) throw std::invalid_argument("camera: width and height must be > 0");
  if (!(camera_.hfov > 0.0 && camera_.hfov < M_PI)) throw std::invalid_argument("camera: hfov must be in (0, pi)");
  if (texture_.image.empty() || texture_.image.type() != CV_8UC1)
    throw std::invalid_argument("camera: the road texture must be a non-empty 8-bit grayscale image");
  if (!(texture_.resolution > 0.0)) throw std::invalid_argument("camera: texture resolution must be > 0");
  if (options_.noise_sigma > 0.0) {
    std::normal_distribution<double> normal(0.0, options_.noise_sigma * 255.0);
    for (int k = 0; k < kNoiseBankSize; ++k) {
      cv::Mat pos(camera_.height * 2, camera_.width, CV_8UC3), neg(camera_.height * 2, camera_.width, CV_8UC3);
      auto* p = pos.ptr<std::uint8_t>();
      auto* q = neg.ptr<std::uint8_t>();
      const std::size_t n = pos.total() * 3;
      for (std::size_t i = 0; i < n; ++i) {
        const double v = std::clamp(std::nearbyint(normal(rng_)), -255.0, 255.0);
        p[i] = static_cast<std::uint8_t>(std::max(v, 0.0));
        q[i] = static_cast<std::uint8_t>(std::max(-v, 0.0));
      }
      noise_bank_.emplace_back(pos, neg);
    }
  }
}

cv::Matx33d CameraRenderer::groundHomography(const cv::Matx44d& T_cam_world) const {
  const cv::Matx33d Rt(T_cam_world(0, 0), T_cam_world(0, 1), T_cam_world(0, 3), T_cam_world(1, 0), T_cam_world(1, 1),
                       T_cam_world(1, 3), T_cam_world(2, 0), T_cam_world(2, 1), T_cam_world(2, 3));
  const double r = texture_.resolution;
  const cv::Matx33d texel_to_world(r, 0, texture_.origin_x, 0, r, texture_.origin_y, 0, 0, 1);
  return camera_.K() * Rt * texel_to_world;
}

void CameraRenderer::render(const cv::Matx44d& T_world_cam, const cv::Matx44d* T_world_base, cv::Mat& rgb) {
  const cv::Matx44d T_cam_world = invertRigid(T_world_cam);
  const cv::Size size(camera_.width, camera_.height);
  // nearest texel: the texture is finer than a third of a pixel's ground footprint, so this stays
  // within the 1 px geometric bound at half the cost of bilinear sampling
  cv::warpPerspective(texture_.image, gray_, cv::Mat(groundHomography(T_cam_world)), size, cv::INTER_NEAREST,
                      cv::BORDER_CONSTANT, cv::Scalar(kOffroadGray));
  maskSky(gray_, T_world_cam);
  rgb.create(size, CV_8UC3);
  cv::cvtColor(gray_, rgb, cv::COLOR_GRAY2RGB);
  if (T_world_base != nullptr && options_.body_radius > 0.0) drawBody(rgb, T_cam_world, *T_world_base);
  const cv::Vec3d cam_pos(T_world_cam(0, 3), T_world_cam(1, 3), T_world_cam(2, 3));
  // the farthest box first: without a depth buffer, nearer boxes (the blocks of a wall along a
  // curve) must paint over farther ones
  std::vector<std::pair<double, std::size_t>> visible;
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    const Box& box = boxes_[k].box;
    if (mayBeVisible(T_cam_world, box))
      visible.emplace_back(cv::norm(cv::Vec3d(box.x, box.y, box.height / 2) - cam_pos), k);
  }
  std::stable_sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [distance, k] : visible) drawBox(rgb, T_cam_world, cam_pos, boxes_[k].box, boxes_[k].rgb);
  addNoise(rgb);
}

void CameraRenderer::maskSky(cv::Mat& gray, const cv::Matx44d& T_world_cam) const {
  // The ray of pixel (u, v) descends where a·u + b·v + c < 0 (linear in u, v), so the sky is the
  // image rectangle clipped to a half-plane: one polygon fill instead of a test per pixel.
  const double f = camera_.fx();
  const double r0 = T_world_cam(2, 0), r1 = T_world_cam(2, 1), r2 = T_world_cam(2, 2);
  const double a = r0 / f, b = r1 / f, c = -camera_.cx() / f * r0 - camera_.cy() / f * r1 + r2;
  const double w = gray.cols, h = gray.rows;
  const std::vector<cv::Vec2d> rect{{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
  const std::vector<cv::Vec2d> sky = clipHalfPlane(rect, a, b, c + 1e-6);
  if (sky.size() < 3) return;
  std::vector<cv::Point> pts;
  for (const auto& p : sky) pts.push_back(toFixed(p[0], p[1]));
  cv::fillPoly(gray, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(kSkyGray), cv::LINE_8, kFillShift);
}

void CameraRenderer::fillWorldPolygon(cv::Mat& rgb, const cv::Matx44d& T_cam_world, const std::vector<cv::Vec3d>& poly,
                                      const cv::Scalar& color) const {
  std::vector<cv::Vec3d> pc;
  pc.reserve(poly.size());
  for (const auto& p : poly) pc.push_back(apply(T_cam_world, p));
  pc = clipNear(pc, kNearClip);
  if (pc.size() < 3) return;
  const double f = camera_.fx();
  constexpr double lim = 1e5;  // keeps the fixed-point coordinates inside int range
  std::vector<cv::Point> pts;
  pts.reserve(pc.size());
  for (const auto& p : pc) {
    const double u = std::clamp(p[0] / p[2] * f + camera_.cx(), -lim, lim);
    const double v = std::clamp(p[1] / p[2] * f + camera_.cy(), -lim, lim);
    pts.push_back(toFixed(u, v));
  }
  cv::fillPoly(rgb, std::vector<std::vector<cv::Point>>{pts}, color, cv::LINE_8, kFillShift);
}

bool CameraRenderer::mayBeVisible(const cv::Matx44d& T_cam_world, const Box& box) const {
  // the box's bounding sphere lies at least partly in front of the camera and within the distance
  // where the ground is still in view
  const cv::Vec3d centre = apply(T_cam_world, {box.x, box.y, box.height / 2});
  const double radius = 0.5 * std::sqrt(box.length * box.length + box.width * box.width + box.height * box.height);
  return centre[2] > -radius && cv::norm(centre) < options_.max_view_distance + radius;
}

void CameraRenderer::drawBox(cv::Mat& rgb, const cv::Matx44d& T_cam_world, const cv::Vec3d& cam_pos, const Box& box,
                             const cv::Vec3b& rgb_colour) const {
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const double hl = box.length / 2, hw = box.width / 2;
  const double local[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  std::vector<cv::Vec3d> bottom, top;
  for (const auto& l : local) {
    const double x = l[0] * c - l[1] * s + box.x, y = l[0] * s + l[1] * c + box.y;
    bottom.emplace_back(x, y, 0.0);
    top.emplace_back(x, y, box.height);
  }
  std::vector<std::vector<cv::Vec3d>> faces{top};
  for (int i = 0; i < 4; ++i) faces.push_back({bottom[i], bottom[(i + 1) % 4], top[(i + 1) % 4], top[i]});
  const cv::Vec3d centre(box.x, box.y, box.height / 2);
  struct Visible {
    double distance;
    std::size_t face;
    double shade;
  };
  std::vector<Visible> visible;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    cv::Vec3d fc(0, 0, 0);
    for (const auto& p : faces[k]) fc += p;
    fc *= 1.0 / static_cast<double>(faces[k].size());
    if ((fc - centre).dot(cam_pos - fc) > 0) {
      visible.push_back({cv::norm(cam_pos - fc), k, k == 0 ? 1.0 : 0.6 + 0.1 * static_cast<double>(k)});
    }
  }
  // far faces first, so nearer ones paint over them
  std::stable_sort(visible.begin(), visible.end(),
                   [](const Visible& a, const Visible& b) { return a.distance > b.distance; });
  for (const Visible& v : visible) {
    cv::Scalar color;
    for (int ch = 0; ch < 3; ++ch) {
      color[ch] = static_cast<int>(std::clamp(static_cast<double>(rgb_colour[ch]) * v.shade, 0.0, 255.0));
    }
    fillWorldPolygon(rgb, T_cam_world, faces[v.face], color);
  }
}

void CameraRenderer::drawBody(cv::Mat& rgb, const cv::Matx44d& T_cam_world, const cv::Matx44d& T_world_base) const {
  constexpr int kSides = 48;
  std::vector<cv::Vec3d> world;
  for (int i = 0; i < kSides; ++i) {
    const double a = i * (2.0 * M_PI / kSides);  // as numpy's linspace(0, 2π, n, endpoint=False)
    world.push_back(apply(
        T_world_base, {options_.body_radius * std::cos(a), options_.body_radius * std::sin(a), options_.body_height}));
  }
  fillWorldPolygon(rgb, T_cam_world, world, cv::Scalar(45, 45, 50));
}

void CameraRenderer::addNoise(cv::Mat& rgb) {
  if (noise_bank_.empty()) return;
  // a random window of a random bank image: fresh-looking noise without drawing 0.9 M normals a frame
  const auto& [pos, neg] = noise_bank_[std::uniform_int_distribution<std::size_t>(0, noise_bank_.size() - 1)(rng_)];
  const int row = std::uniform_int_distribution<int>(0, camera_.height - 1)(rng_);
  const cv::Range rows(row, row + camera_.height);
  cv::add(rgb, pos.rowRange(rows), rgb);
  cv::subtract(rgb, neg.rowRange(rows), rgb);
}

}  // namespace carolo_sim
