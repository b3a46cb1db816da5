start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.811556862982013, -1.7628, 2.061943540171584, -1.091491055741945, -2.285582616460029, 2.509604100869152, 1.347294226360676, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
group_name: panda_arm
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.124066633198816
        joint_name: panda_joint1
      - position: -0.8305851543655091
        joint_name: panda_joint2
      - position: 2.602120107916154
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.054565122173416
      - joint_name: panda_joint5
        position: -2.897297859258348
      - position: 2.919611899038506
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.9375124395548116
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]