start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-1.082567978355744, -1.7628, 2.298065568623657, -1.155313762542042, -2.205451097706558, 2.333401951713836, 1.158073035165189, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.026761285993519
      - joint_name: panda_joint2
        position: -1.196218001215152
      - position: 1.988447069753914
        joint_name: panda_joint3
      - position: -1.162777845071957
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.753206893710245
      - position: 2.884739845352712
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.435003071617989
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]