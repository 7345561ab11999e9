cmake_minimum_required(VERSION 3.8)
project(sesn_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Preference.msg"
  "msg/EpisodeOutcome.msg"
  "msg/Person.msg"
  "msg/People.msg"
  "srv/ResetEpisode.srv"
  "srv/NextGoal.srv"
  "srv/SetGoal.srv"
  "action/NavigateToGoal.action"
  DEPENDENCIES std_msgs geometry_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
