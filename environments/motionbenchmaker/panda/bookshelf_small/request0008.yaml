max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.885897060356617
        joint_name: panda_joint1
      - position: -1.518485209997766
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.270363172403759
      - position: -1.853687188381343
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897299449931634
      - joint_name: panda_joint6
        position: 1.944457974124049
      - position: -1.071153267326401
        joint_name: panda_joint7
planner_id: BKPIECEGood