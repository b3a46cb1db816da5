max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [2.383534024905803, -1.65873076806342, -2.695640684000156, -0.8354586822813529, 2.880110729674791, 2.284879754443047, 0.5082274384785714, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.8320883804031093
      - position: 1.577674329853484
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.614039281378563
      - position: -0.8017723183362628
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.004784440038559521
      - position: 3.69573757351547
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.312546783171254
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm