max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.450375934231314
      - position: -1.114130109076675
        joint_name: panda_joint2
      - position: 2.124910560524257
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.187329191104999
      - joint_name: panda_joint5
        position: -2.875652793470877
      - position: 2.800389867685628
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.409734606855051
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_velocity_scaling_factor: 0