max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.582659896283549, -1.7628, 2.047456984134846, -1.094378710770133, -2.048540536701561, 2.591796012611399, 1.1630047921291, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.731833858578616
      - joint_name: panda_joint2
        position: -0.9918832328753511
      - position: 2.163187700702127
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.040319170045287
      - position: -2.705887981934218
        joint_name: panda_joint5
      - position: 3.006926132769971
        joint_name: panda_joint6
      - position: 1.124900525319503
        joint_name: panda_joint7
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood