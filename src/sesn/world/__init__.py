"""The factory world: scenarios, robot, pedestrians, LiDAR, FCL collisions (no ROS, no Gymnasium).

Modules by role (STYLE.md item 9):

* pure algorithms: ``robot`` (kinematics, footprint), ``geometry`` (ray and distance primitives),
  ``lidar`` (ray casting), ``pedestrians`` (social force), ``planning`` (grid path check);
* world objects: ``scenario`` (the YAML data model), ``collision`` (FCL managers);
* orchestration: ``kernels`` (one fused compiled step over a batch of worlds), ``sim``
  (``BatchWorld``), ``generate`` (the seeded map generators).
"""
