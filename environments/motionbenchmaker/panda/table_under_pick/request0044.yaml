planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
start_state:
  joint_state:
    position: [-2.160017069813111, -1.58730974976976, 2.537845495584791, -0.9341358085431292, -2.320552171900914, 2.408337524547473, 0.8222183640253495, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -2.32135388833272
        joint_name: panda_joint1
      - position: -1.182749657657578
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.224145368140829
      - position: -0.5982671850940731
        joint_name: panda_joint4
      - position: -1.962825982601738
        joint_name: panda_joint5
      - position: 3.136745507385127
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4325791405823297
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0