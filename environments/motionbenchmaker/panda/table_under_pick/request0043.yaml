allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.9195040763698813
      - joint_name: panda_joint2
        position: 1.154103189229798
      - joint_name: panda_joint3
        position: -1.004426187557651
      - position: -1.047125625714101
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.561276130761339
      - position: 2.906783632406401
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.109303997715889
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.8429062243491378, 1.758521761982854, -0.6969242007393497, -0.923466958555017, -2.19725994453698, 2.340999836514333, 0.9087621338106061, 0.065, 0.065]