max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [-2.787930729067649, -1.7628, 2.153721788789224, -1.605516194272269, -2.190366497439888, 2.369052387203171, 1.487170218855261, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.6058734091492975
      - joint_name: panda_joint2
        position: 0.552317273308526
      - joint_name: panda_joint3
        position: -0.09968864043682368
      - position: -1.513004890523457
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.876273051608677
      - position: 2.641071041498709
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.6042646603974753