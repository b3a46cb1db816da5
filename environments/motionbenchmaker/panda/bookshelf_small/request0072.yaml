workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.781757963335858
      - joint_name: panda_joint2
        position: 0.4666749779378219
      - position: 2.716292173936584
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.192015063431244
      - joint_name: panda_joint5
        position: 0.9401189878302714
      - joint_name: panda_joint6
        position: 3.552617417813109
      - joint_name: panda_joint7
        position: 2.835178353816831
max_acceleration_scaling_factor: 0
allowed_planning_time: 60