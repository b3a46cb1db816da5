allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.1751179078894305
        joint_name: panda_joint1
      - position: 1.466721299764333
        joint_name: panda_joint2
      - position: -2.146167020157991
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: 0.01662788106048163
      - joint_name: panda_joint5
        position: -2.257299650047816
      - joint_name: panda_joint6
        position: 3.440498591960709
      - joint_name: panda_joint7
        position: 2.034975574109513
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""