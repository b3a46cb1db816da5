workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.288844534406657
      - joint_name: panda_joint2
        position: 1.498198133041027
      - position: -1.380406183543746
        joint_name: panda_joint3
      - position: -0.5551796593285369
        joint_name: panda_joint4
      - position: -1.306144548167625
        joint_name: panda_joint5
      - position: 3.099127475998975
        joint_name: panda_joint6
      - position: 0.3209294250570984
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm