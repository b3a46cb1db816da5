goal_constraints:
  - joint_constraints:
      - position: -0.6861039922696118
        joint_name: panda_joint1
      - position: 0.9010948719132115
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.795768573188711
      - position: -1.408723890487539
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.645949957433344
      - position: 1.171870328334235
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    position: [-0.8338423567675536, 1.7628, -0.7206366530996619, -1.041094525241064, -2.450956464736032, 2.235293408885205, 1.162624117541639, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
planner_id: BKPIECEGood