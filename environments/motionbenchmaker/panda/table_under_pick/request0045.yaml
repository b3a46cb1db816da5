max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.988930657828046
      - position: -0.7243721209560415
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.890791902691356
      - position: -1.217406098222575
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.894926275383747
      - joint_name: panda_joint6
        position: 2.759492880846989
      - joint_name: panda_joint7
        position: 0.3928985625170707
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0.4798445819411413, 1.678674808441222, 0.9417336586704987, -1.506492237526957, 2.534760120397179, 2.168761847665591, 0.01285898366793553, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]