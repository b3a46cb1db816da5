start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.451393024473368, -1.7628, -2.296144841225738, -0.983273222534944, 2.665244105407136, 2.245805731008983, 0.1914649612853757, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.428903735639366
        joint_name: panda_joint1
      - position: -1.721746551372928
        joint_name: panda_joint2
      - position: 1.299601771281469
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.297911116817297
      - position: -0.09698743307841788
        joint_name: panda_joint5
      - position: 3.750893619975983
        joint_name: panda_joint6
      - position: -0.3973040007112282
        joint_name: panda_joint7