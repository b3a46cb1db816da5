max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.01677390269142516, 1.682100502736712, 0.9618557014004785, -1.327031182496389, 2.703942296338928, 2.139323053960762, -0.02636624257260569, 0.065, 0.065]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.9505149023572355
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.8409085673838382
      - position: -0.4916566436549471
        joint_name: panda_joint3
      - position: -1.01993106248436
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.748395644972422
      - position: 2.927421372233688
        joint_name: panda_joint6
      - position: 0.7615121778236907
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60