planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.236149776293219
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.09501886697248947
      - position: -1.10797586049299
        joint_name: panda_joint4
      - position: -0.3453638019302855
        joint_name: panda_joint5
      - position: 2.852310044129646
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.3166001428463718
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]