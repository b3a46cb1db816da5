allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: -0.2421303930292643
        joint_name: panda_joint1
      - position: 1.099529214359202
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8256245409741032
      - position: -0.6822605101932182
        joint_name: panda_joint4
      - position: -1.214361756416164
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.081995437525797
      - position: -0.4197043032947005
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0