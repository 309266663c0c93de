"""MarkFreeSpace: road-marking and lidar points for the costmaps and SLAM."""
