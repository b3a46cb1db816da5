start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.247113259363133
      - position: 0.3687778044115501
        joint_name: panda_joint2
      - position: 1.355878823625787
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.435816829156142
      - position: -1.830550358888813
        joint_name: panda_joint5
      - position: 2.592706184876587
        joint_name: panda_joint6
      - position: -0.8975365724832958
        joint_name: panda_joint7