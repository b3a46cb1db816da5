start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [-1.218375777596407, -1.7628, 2.210593927107582, -1.24098488759966, -2.113373411855296, 2.405965556097514, 1.195641121014258, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.564447266838213
      - position: -1.402622971876526
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.6814496329355
      - position: -0.6191567541018304
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.670213624304109
      - joint_name: panda_joint6
        position: 3.215278477353984
      - position: 0.6968605365031504
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0