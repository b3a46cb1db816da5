workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 1.744853759461134
        joint_name: panda_joint1
      - position: 1.603520359811876
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.901901737718595
      - position: -0.2894082715277677
        joint_name: panda_joint4
      - position: -2.597743413456583
        joint_name: panda_joint5
      - position: 3.422355869096732
        joint_name: panda_joint6
      - position: 2.131766306864919
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]