allowed_planning_time: 60
start_state:
  joint_state:
    position: [-1.530055962418679, 1.7628, 0.9935289747072976, -1.650732983552844, 2.504102834274531, 2.096629600872994, -0.1411098826432529, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
group_name: panda_arm
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 1.660930988723912
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.6991979709119249
      - position: -2.0482411513255
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.753040453907535
      - joint_name: panda_joint5
        position: -2.897290919551979
      - joint_name: panda_joint6
        position: 2.470129263278441
      - joint_name: panda_joint7
        position: -0.02146448313297272
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood