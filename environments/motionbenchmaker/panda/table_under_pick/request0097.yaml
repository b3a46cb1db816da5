allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.70810573391874, -1.526400280106207, -2.464514356115529, -1.167101073577711, 2.664485961688917, 2.27482114561035, 0.3774698702567643, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.244510090868744
      - position: -1.342098436664493
        joint_name: panda_joint2
      - position: -2.8973
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.05583095336531177
      - joint_name: panda_joint5
        position: 2.616046774187323
      - joint_name: panda_joint6
        position: 3.325094989150613
      - joint_name: panda_joint7
        position: 1.064369097471732
group_name: panda_arm