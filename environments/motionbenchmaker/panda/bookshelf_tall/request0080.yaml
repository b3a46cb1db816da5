workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.3098414639266129
      - position: 1.045477464203599
        joint_name: panda_joint2
      - position: 0.6314652677537695
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.589399315837821
      - position: -2.897299124577077
        joint_name: panda_joint5
      - position: 2.039139791775215
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.129715858881349
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
group_name: panda_arm