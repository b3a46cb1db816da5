workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.262119287623073, 1.762789789043113, -0.03887335472556928, -0.6279367046989038, -2.892401468100288, 2.312245756561963, 0.6573277419580352, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.213203869773567
      - position: 0.8756463270773777
        joint_name: panda_joint2
      - position: -0.002022046155316295
        joint_name: panda_joint3
      - position: -1.117078858714597
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.839520960221569
      - joint_name: panda_joint6
        position: 2.702088521269924
      - joint_name: panda_joint7
        position: 0.5130610540062461
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
num_planning_attempts: 2