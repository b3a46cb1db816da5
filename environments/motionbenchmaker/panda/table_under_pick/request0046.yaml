start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [1.632685642345505, 1.7628, -0.9922742646256553, -1.107031479757776, -2.341498467449579, 2.413940406834775, 1.338844023255908, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.126832775178919
      - position: -1.307291985129782
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.673022743350767
      - joint_name: panda_joint4
        position: -0.1856600840343854
      - joint_name: panda_joint5
        position: -2.705239857549272
      - joint_name: panda_joint6
        position: 3.239763707940846
      - joint_name: panda_joint7
        position: 0.8012551867306422
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood