workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.857590216174777
      - position: -0.8983699601903661
        joint_name: panda_joint2
      - position: 2.337177480741334
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.006475010437417
      - position: -2.896671074452972
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.008357975347305
      - position: 1.143451661175489
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.507754402353358, -1.475760117514243, 2.287656782571523, -1.464436051441389, -2.357247565911118, 2.3587730876772, 1.214876580370347, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
num_planning_attempts: 2