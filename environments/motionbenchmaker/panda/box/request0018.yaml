group_name: panda_arm
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.4440421016915599
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.1901234612361578
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.048141434076578
      - joint_name: panda_joint5
        position: -0.5509629652284416
      - joint_name: panda_joint6
        position: 2.763463770958222
      - joint_name: panda_joint7
        position: -0.6191274190220341
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0