planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.004301861860200137
      - joint_name: panda_joint2
        position: 1.17276823519977
      - position: -0.6307743157218333
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.4428319859360598
      - joint_name: panda_joint5
        position: -2.235942810202074
      - joint_name: panda_joint6
        position: 3.177003023238444
      - joint_name: panda_joint7
        position: 0.4557136420805196
start_state:
  joint_state:
    position: [0.6763674844549092, 1.7628, -1.080835667231486, -1.257807789719155, -2.215891525547795, 2.499406965677239, 1.371583707523951, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60