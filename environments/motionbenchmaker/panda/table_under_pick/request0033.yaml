num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.492712793140097
      - position: 0.7991248320180329
        joint_name: panda_joint2
      - position: -0.3792456889247767
        joint_name: panda_joint3
      - position: -1.250156111122629
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.84696736353044
      - position: 2.715829541014152
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.7849256631229726
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [1.689002056560315, 1.7628, -0.7561460053599118, -0.8543859811328207, -2.278347275917737, 2.399290079911073, 0.9783014377793852, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]