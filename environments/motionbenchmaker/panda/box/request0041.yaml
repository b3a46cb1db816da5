allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.193105742705161
      - joint_name: panda_joint2
        position: -1.7628
      - position: -2.558935768332973
        joint_name: panda_joint3
      - position: -1.164753692790242
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.294777169720624
      - position: 2.544560562387686
        joint_name: panda_joint6
      - position: -0.07146271718284486
        joint_name: panda_joint7