workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.011638157325401
      - position: 1.123079837611602
        joint_name: panda_joint2
      - position: -1.216056976402236
        joint_name: panda_joint3
      - position: -1.527718960237688
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.85641799791662
      - position: 2.724975945033097
        joint_name: panda_joint6
      - position: 1.540158115686925
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.7746967113479982, 1.7628, -0.8325544472992877, -1.211594737323597, -2.219211263340131, 2.296585042593165, 1.195119095715844, 0.065, 0.065]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm