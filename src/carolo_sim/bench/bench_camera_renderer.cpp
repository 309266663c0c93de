// Time per frame of the C++ camera core on a course texture: bench_camera_renderer TEXTURE.png
// ORIGIN_X ORIGIN_Y RESOLUTION [FRAMES] [NOISE_SIGMA] [THREADS]. Prints one JSON object.
#include "carolo_sim/camera_renderer.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: bench_camera_renderer TEXTURE ORIGIN_X ORIGIN_Y RESOLUTION [FRAMES] [NOISE] [THREADS]\n";
    return 2;
  }
  carolo_sim::GroundTexture texture;
  texture.image = cv::imread(argv[1], cv::IMREAD_GRAYSCALE);
  if (texture.image.empty()) {
    std::cerr << "bench_camera_renderer: cannot read " << argv[1] << "\n";
    return 1;
  }
  texture.origin_x = std::stod(argv[2]);
  texture.origin_y = std::stod(argv[3]);
  texture.resolution = std::stod(argv[4]);
  const int frames = argc > 5 ? std::stoi(argv[5]) : 300;
  carolo_sim::RendererOptions options;
  options.noise_sigma = argc > 6 ? std::stod(argv[6]) : 0.007;
  options.body_radius = 0.2;
  options.body_height = 0.17;
  const int threads = argc > 7 ? std::stoi(argv[7]) : 1;
  cv::setNumThreads(threads);
  carolo_sim::CameraRenderer renderer(carolo_sim::PinholeModel{}, texture, {{2.0, -0.45, 0.0, 0.4, 0.3, 0.3}}, options);
  cv::Mat img;
  std::vector<double> ms;
  // the robot drives along the world x axis from the origin, the camera mounted as on the ArloBot
  const double pitch = 1.22173;
  for (int i = 0; i < frames; ++i) {
    const double x = 0.01 * i;
    cv::Matx44d base = cv::Matx44d::eye();
    base(0, 3) = x;
    base(1, 3) = -0.45;
    const cv::Matx44d cam(0, -std::sin(pitch), std::cos(pitch), x + 0.18, -1, 0, 0, -0.45, 0, -std::cos(pitch),
                          -std::sin(pitch), 0.6, 0, 0, 0, 1);
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(cam, &base, img);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::cout << "{\"frames\": " << frames << ", \"threads\": " << threads << ", \"median_ms\": " << ms[ms.size() / 2]
            << ", \"p95_ms\": " << ms[ms.size() * 95 / 100] << "}" << std::endl;
  return 0;
}
