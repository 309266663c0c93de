// The benchmark's subscriber: takes (and deserialises) every message of the simulator's sensor
// topics and /clock, and reports its counts as JSON on ~counts (5 Hz wall time).
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>

#include <malloc.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

class Sink {
 public:
  explicit Sink(ros::NodeHandle& nh) {
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    add<sensor_msgs::LaserScan>(nh, "scan", hints);
    add<sensor_msgs::Image>(nh, "camera/image_raw", hints);
    add<sensor_msgs::CameraInfo>(nh, "camera/camera_info", hints);
    add<sensor_msgs::Imu>(nh, "imu/data", hints);
    add<nav_msgs::Odometry>(nh, "encoder_odom", hints);
    add<sensor_msgs::JointState>(nh, "joint_states", hints);
    add<nav_msgs::Odometry>(nh, "ground_truth/odom", hints);
    ros::NodeHandle pnh("~");
    pub_ = pnh.advertise<std_msgs::String>("counts", 1, true);
    timer_ = nh.createWallTimer(ros::WallDuration(0.2), [this](const ros::WallTimerEvent&) { report(); });
  }

 private:
  template <class M>
  void add(ros::NodeHandle& nh, const std::string& topic, const ros::TransportHints& hints) {
    counts_[topic] = 0;
    subs_.push_back(nh.subscribe<M>(
        topic, 100,
        [this, topic](const typename M::ConstPtr& m) {
          ++counts_[topic];
          last_stamp_[topic] = m->header.stamp.toSec();
        },
        ros::VoidConstPtr(), hints));
  }

  template <class V>
  static void writeObject(std::ostringstream& json, const std::map<std::string, V>& values) {
    json << "{";
    const char* sep = "";
    for (const auto& [key, value] : values) {
      json << sep << "\"" << key << "\": " << value;
      sep = ", ";
    }
    json << "}";
  }

  void report() {
    std::ostringstream json;
    json.precision(12);
    json << "{\"counts\": ";
    writeObject(json, counts_);
    json << ", \"last_stamp\": ";
    writeObject(json, last_stamp_);
    json << "}";
    std_msgs::String s;
    s.data = json.str();
    pub_.publish(s);
  }

  std::map<std::string, long> counts_;
  std::map<std::string, double> last_stamp_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher pub_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  // Frames are 0.9 MB: glibc would mmap and unmap every message buffer of that size, a page fault
  // per 4 kB on each frame. From the heap they are reused.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  ros::init(argc, argv, "bench_topic_sink");
  ros::NodeHandle nh;
  Sink sink(nh);
  ros::spin();
  return 0;
}
