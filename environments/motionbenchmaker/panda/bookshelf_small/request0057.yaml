allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: -0.8953964557047354
        joint_name: panda_joint1
      - position: -1.268785315869006
        joint_name: panda_joint2
      - position: 1.156525770159402
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.361983160455608
      - position: 1.360033847086974
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.69529780366411
      - joint_name: panda_joint7
        position: -2.379931605635719
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
group_name: panda_arm