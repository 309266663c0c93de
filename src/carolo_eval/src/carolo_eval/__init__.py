"""carolo_eval: ground-truth metrics of a run (the thesis's tester node), a scenario runner and
the offline rosbag analysis."""
