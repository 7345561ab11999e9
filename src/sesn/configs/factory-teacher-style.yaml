# factory-teacher-floor.yaml with a teacher that drives in the style of each episode's w
# (docs/learning.md, What was tried 22). The unstyled teacher drives the same way at every w,
# and imitating it pulled every w of the item 21 runs to the same driving (clearance to people
# 0.27-0.28 m and speed 0.76-0.77 m/s under all four styles). The styled one keeps 0.6-2.2 m
# from where people walk next as safety grows, cruises faster as safety falls, and turns and
# speeds up more gently as smoothness grows (sesn.world.expert.TeacherStyle); its settings were
# chosen on the validation suite's crowd and paper-style worlds only.
extends: factory-teacher-floor
run:
  teacher_style: true              # departure: the teacher's driving depends on w
