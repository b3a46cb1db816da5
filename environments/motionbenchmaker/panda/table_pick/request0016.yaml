num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.567404380702543
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.239834081653709
      - joint_name: panda_joint3
        position: 0.3996612378996897
      - position: -0.379649657647386
        joint_name: panda_joint4
      - position: -2.35647271328625
        joint_name: panda_joint5
      - position: 3.085080252990841
        joint_name: panda_joint6
      - position: -0.3746714123912041
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
group_name: panda_arm
planner_id: BKPIECEGood