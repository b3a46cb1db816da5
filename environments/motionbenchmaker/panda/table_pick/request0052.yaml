allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.072999989053168
      - joint_name: panda_joint2
        position: 0.8423249012648122
      - position: -0.07383796010693584
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.242895033048025
      - joint_name: panda_joint5
        position: -2.703265332199809
      - position: 2.595417506498901
        joint_name: panda_joint6
      - position: 0.4619052863966108
        joint_name: panda_joint7