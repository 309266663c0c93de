// ROS glue of the simulated camera (C++): renders a frame for every camera trigger of the simulator.
//
// The simulator publishes `~camera_scene` (the road texture file, the camera model, the boxes, the
// dark-camera fault windows) and, at the camera rate, the true world poses of the optical frame and
// of base_footprint (`simulator/camera_trigger`, a PoseArray stamped with the exposure time). This
// node renders and publishes `camera/image_raw` + `camera/camera_info` with the trigger's stamp; the
// simulator counts the camera_info as the frame's acknowledgement.
#include "carolo_sim/camera_renderer.h"

#include <geometry_msgs/PoseArray.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <malloc.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr int kStatsEvery = 300;  // frames between ~stats messages

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double number(const XmlRpc::XmlRpcValue& v, const std::string& where) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  throw SceneError(where + ": expected a number");
}

std::vector<double> numbersOf(XmlRpc::XmlRpcValue& v, const std::string& where, std::size_t n) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || static_cast<std::size_t>(v.size()) != n)
    throw SceneError(where + ": expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (int i = 0; i < v.size(); ++i) out.push_back(number(v[i], where));
  return out;
}

class Scene {
 public:
  Scene(XmlRpc::XmlRpcValue& scene, std::string name) : scene_(scene), name_(std::move(name)) {
    if (scene_.getType() != XmlRpc::XmlRpcValue::TypeStruct) throw SceneError(name_ + ": expected a dictionary");
  }
  XmlRpc::XmlRpcValue& field(const std::string& key) {
    if (!scene_.hasMember(key)) throw SceneError(name_ + "/" + key + ": missing");
    return scene_[key];
  }
  double num(const std::string& key) { return number(field(key), name_ + "/" + key); }
  std::vector<double> numbers(const std::string& key, std::size_t n) {
    return numbersOf(field(key), name_ + "/" + key, n);
  }
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t width) {
    XmlRpc::XmlRpcValue& list = field(key);
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) throw SceneError(name_ + "/" + key + ": expected a list");
    std::vector<std::vector<double>> out;
    for (int i = 0; i < list.size(); ++i)
      out.push_back(numbersOf(list[i], name_ + "/" + key + "[" + std::to_string(i) + "]", width));
    return out;
  }
  const std::string& name() const { return name_; }

 private:
  XmlRpc::XmlRpcValue& scene_;
  std::string name_;
};

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

cv::Matx44d poseOf(const geometry_msgs::Pose& p) {
  return carolo_sim::poseMatrix(p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                                p.orientation.z, p.orientation.w);
}

class CameraNode {
 public:
  CameraNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const std::string sim = pnh.param<std::string>("simulator", "simulator");
    const double timeout = pnh.param("scene_timeout", 60.0);
    const std::string scene_param = ros::names::resolve(sim + "/camera_scene");
    XmlRpc::XmlRpcValue raw;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (!nh.getParam(scene_param, raw)) {
      if (!ros::ok() || std::chrono::steady_clock::now() > deadline)
        throw SceneError(scene_param + ": not set within " + std::to_string(timeout) +
                         " s (is the simulator running?)");
      ros::WallDuration(0.05).sleep();
    }
    Scene scene(raw, scene_param);
    renderer_ = std::make_unique<carolo_sim::CameraRenderer>(loadRenderer(scene));
    for (const auto& w : scene.rows("dark_windows", 2)) dark_windows_.emplace_back(w[0], w[1]);
    const carolo_sim::PinholeModel& cam = renderer_->camera();
    info_.header.frame_id = "camera_optical_frame";
    info_.width = cam.width;
    info_.height = cam.height;
    info_.distortion_model = "plumb_bob";
    info_.D.assign(5, 0.0);
    info_.K = {cam.fx(), 0.0, cam.cx(), 0.0, cam.fx(), cam.cy(), 0.0, 0.0, 1.0};
    info_.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    info_.P = {cam.fx(), 0.0, cam.cx(), 0.0, 0.0, cam.fx(), cam.cy(), 0.0, 0.0, 0.0, 1.0, 0.0};
    // a second of frames may wait for a slow reader before the oldest is dropped
    pub_image_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 30);
    pub_info_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 30);
    pub_stats_ = pnh.advertise<std_msgs::String>("stats", 1, true);
    trigger_topic_ = ros::names::resolve(sim + "/camera_trigger");
    sub_trigger_ = nh.subscribe(trigger_topic_, 10, &CameraNode::onTrigger, this, ros::TransportHints().tcpNoDelay());
    ROS_INFO_STREAM("camera_renderer: " << cam.width << "x" << cam.height << " frames for " << trigger_topic_);
  }

 private:
  static carolo_sim::CameraRenderer loadRenderer(Scene& scene) {
    XmlRpc::XmlRpcValue& path_value = scene.field("texture");
    if (path_value.getType() != XmlRpc::XmlRpcValue::TypeString)
      throw SceneError(scene.name() + "/texture: expected a path");
    const std::string path = static_cast<std::string>(path_value);
    carolo_sim::GroundTexture texture;
    texture.image = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (texture.image.empty()) throw SceneError(scene.name() + "/texture: cannot read an image from " + path);
    const std::vector<double> origin = scene.numbers("texture_origin", 2);
    texture.origin_x = origin[0];
    texture.origin_y = origin[1];
    texture.resolution = scene.num("texture_resolution");
    carolo_sim::PinholeModel cam;
    cam.width = static_cast<int>(scene.num("width"));
    cam.height = static_cast<int>(scene.num("height"));
    cam.hfov = scene.num("hfov");
    carolo_sim::RendererOptions options;
    options.noise_sigma = scene.num("noise_sigma");
    options.seed = static_cast<std::uint32_t>(scene.num("seed"));
    options.body_radius = scene.num("body_radius");
    options.body_height = scene.num("body_height");
    options.max_view_distance = scene.num("max_view_distance");
    std::vector<carolo_sim::Box> obstacles, roadside;
    for (const auto& b : scene.rows("obstacles", 6)) obstacles.push_back({b[0], b[1], b[2], b[3], b[4], b[5]});
    for (const auto& b : scene.rows("roadside", 6)) roadside.push_back({b[0], b[1], b[2], b[3], b[4], b[5]});
    try {
      return carolo_sim::CameraRenderer(cam, std::move(texture), std::move(obstacles), options, std::move(roadside));
    } catch (const std::invalid_argument& e) {
      throw SceneError(scene.name() + ": " + e.what());
    }
  }

  bool dark(double t) const {
    for (const auto& [start, end] : dark_windows_) {
      if (start <= t && t < end) return true;
    }
    return false;
  }

  void onTrigger(const geometry_msgs::PoseArray::ConstPtr& msg) {
    if (msg->poses.size() != 2) {
      ROS_WARN_STREAM_THROTTLE(5.0, "camera: " << trigger_topic_ << " needs 2 poses (camera, base_footprint), got "
                                               << msg->poses.size() << "; frame dropped");
      return;
    }
    const auto c0 = std::chrono::steady_clock::now();
    const carolo_sim::PinholeModel& cam = renderer_->camera();
    sensor_msgs::ImagePtr image(new sensor_msgs::Image);
    image->header.stamp = msg->header.stamp;
    image->header.frame_id = "camera_optical_frame";
    image->height = cam.height;
    image->width = cam.width;
    image->encoding = "rgb8";
    image->step = cam.width * 3;
    image->data.resize(static_cast<std::size_t>(image->step) * cam.height);
    cv::Mat rgb(cam.height, cam.width, CV_8UC3, image->data.data());  // renders straight into the message
    // this node's time is the exposure stamp (it does not receive /clock, see sim.launch)
    ros::Time::setNow(msg->header.stamp);
    const double t = msg->header.stamp.toSec();
    if (dark(t)) {
      rgb.setTo(cv::Scalar::all(0));
    } else {
      const cv::Matx44d T_world_base = poseOf(msg->poses[1]);
      renderer_->render(poseOf(msg->poses[0]), &T_world_base, rgb);
    }
    pub_image_.publish(image);
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo(info_));
    info->header.stamp = msg->header.stamp;
    pub_info_.publish(info);
    ++frames_;
    busy_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    if (frames_ % kStatsEvery == 0) {
      std::ostringstream json;
      json.precision(9);
      json << "{\"frames\": " << frames_ << ", \"ms_per_frame\": " << 1000.0 * busy_s_ / frames_
           << ", \"cpu_seconds\": " << processCpuSeconds() << ", \"sim_time\": " << t << "}";
      std_msgs::String s;
      s.data = json.str();
      pub_stats_.publish(s);
    }
  }

  std::unique_ptr<carolo_sim::CameraRenderer> renderer_;
  std::vector<std::pair<double, double>> dark_windows_;
  sensor_msgs::CameraInfo info_;
  ros::Publisher pub_image_, pub_info_, pub_stats_;
  ros::Subscriber sub_trigger_;
  std::string trigger_topic_;
  long frames_ = 0;
  double busy_s_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  // Frames are 0.9 MB: glibc would mmap and unmap every message buffer of that size, a page fault
  // per 4 kB on each frame. From the heap they are reused.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  ros::init(argc, argv, "camera_renderer");
  ros::NodeHandle nh, pnh("~");
  // one frame at a time on one core: the simulator and the frame's readers use the other, and
  // OpenCV's worker threads would only add hand-offs
  cv::setNumThreads(pnh.param("opencv_threads", 1));
  try {
    CameraNode node(nh, pnh);
    ros::spin();
  } catch (const SceneError& e) {
    ROS_FATAL_STREAM("camera_renderer: " << e.what());
    return 1;
  }
  return 0;
}
