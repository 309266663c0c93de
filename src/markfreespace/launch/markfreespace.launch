<launch>
  <node pkg="markfreespace" type="markfreespace" name="markfreespace" output="screen">
    <rosparam command="load" file="$(find markfreespace)/config/markfreespace.yaml"/>
  </node>
</launch>
