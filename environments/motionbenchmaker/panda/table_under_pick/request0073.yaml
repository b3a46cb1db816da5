group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8146698673298071
      - position: 0.8071413430854695
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.7776656945674614
      - position: -1.269846458565397
        joint_name: panda_joint4
      - position: -2.619951781488717
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.576050186864599
      - position: -0.2168268942447859
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0.3871630680414596, 1.7628, 1.083818469423339, -1.550825224310236, 2.606746922880756, 2.12454516984055, -0.2072134587439076, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]