<!-- The deformation-aware planner node: roslaunch ompl_deform_plugins ompl_deform_planner.launch scene:=FILE -->
<launch>
  <arg name="scene"/>
  <arg name="alpha" default="0.5"/>
  <arg name="risk_factor" default="0.0"/>
  <arg name="milestones" default="1500"/>
  <arg name="frame_id" default="map"/>
  <!-- seed of OMPL's random numbers (the roadmap); 0: a new seed at every start -->
  <arg name="seed" default="0"/>
  <node pkg="ompl_deform_plugins" type="ompl_deform_planner" name="ompl_deform_planner"
        output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="alpha" value="$(arg alpha)"/>
    <param name="risk_factor" value="$(arg risk_factor)"/>
    <param name="milestones" value="$(arg milestones)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
