goal_constraints:
  - joint_constraints:
      - position: 1.39204270991582
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.318770705256293
      - joint_name: panda_joint3
        position: -1.284334873956308
      - joint_name: panda_joint4
        position: -0.8582544970343537
      - position: -2.601817575503321
        joint_name: panda_joint5
      - position: 3.085415958211383
        joint_name: panda_joint6
      - position: 1.441815277797143
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.608015415522613, 1.7628, -0.936291533740148, -1.310476276751939, -2.12401387814467, 2.39408205815882, 1.24986066064745, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""