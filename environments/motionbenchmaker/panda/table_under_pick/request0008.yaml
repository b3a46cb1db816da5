max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.862588927442026
      - position: -1.318894759110752
        joint_name: panda_joint2
      - position: 2.054963852890844
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.5728390082525174
      - position: 2.363527281902174
        joint_name: panda_joint5
      - position: 3.287860695130813
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.599060476336632
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.5150229087495244, 1.7628, -1.173840834473357, -1.03045813350752, -2.013633574970398, 2.666739645177409, 1.15472062978752, 0.065, 0.065]