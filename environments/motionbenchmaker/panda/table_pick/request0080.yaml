goal_constraints:
  - joint_constraints:
      - position: 1.813164558084851
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.272745978920177
      - joint_name: panda_joint3
        position: -2.615212490690242
      - position: -0.4199872955581195
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.583952465948808
      - position: 3.00466064622992
        joint_name: panda_joint6
      - position: -0.2681457336226886
        joint_name: panda_joint7
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]