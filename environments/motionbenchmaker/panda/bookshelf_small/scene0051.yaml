allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
          position: [1.048943208562854, -0.08705128944656521, 0.03273006784799826]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
          position: [0.8502292730199706, -0.06355107200631621, 0.03273006784799826]
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
          position: [0.6020737231815191, -0.3691357384164178, 0.03273006784799826]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.128028513245082, -0.2337302023373342, -0.04726993215200181]
          orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
          position: [1.128028513245082, -0.2337302023373342, 0.2527300678479982]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
      primitive_poses:
        - position: [1.05374237687825, -0.7281809783946566, 0.1027300678479981]
          orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
    - primitive_poses:
        - position: [1.202314649611915, 0.2607205737199881, 0.1027300678479981]
          orientation: [0, 0, -0.07449311339095484, 0.9972215280755437]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]