workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 1.241951011210438
        joint_name: panda_joint1
      - position: 1.089930068011439
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.081451694068608
      - joint_name: panda_joint4
        position: -1.05857770933233
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.969147815726132
        joint_name: panda_joint6
      - position: 1.446854238195144
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.200722559912929, 1.7628, 0.9917077046560926, -1.457259085340691, 2.570587239055276, 2.109100175498572, -0.0782873033339999, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
max_acceleration_scaling_factor: 0