robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.164733415646854, 0.1458691079600161, 0.6799999999999999]
          orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
    - id: Can2
      primitive_poses:
        - position: [0.952622819711205, 0.3082836719186769, 0.6799999999999999]
          orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.8013389274878553, -0.3808755697390513, 0.6799999999999999]
          orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
          position: [1.191827788067155, -0.2334520852756814, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
          position: [0.9758950274370298, -0.01752721850721136, 0.08000000000000007]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
          position: [0.7433254150580091, 0.4313135600669208, 0.08000000000000007]
    - primitive_poses:
        - position: [1.181289077013549, -0.08591013855671617, 0.3800000000000001]
          orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9947419662909686, -0.281384348099173, 0.3800000000000001]
          orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03564618103587557, 0.9993644729414577]
          position: [0.7737058958410292, 0.005986852257486481, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03564618103587558, 0.9993644729414577]
          position: [1.271290430167003, 0.05763779463049457, 0]
    - primitive_poses:
        - position: [1.271290430167003, 0.05763779463049457, 0.3]
          orientation: [0, 0, 0.03564618103587558, 0.9993644729414577]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.271290430167003, 0.05763779463049457, 0.6000000000000001]
          orientation: [0, 0, 0.03564618103587558, 0.9993644729414577]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03564618103587558, 0.9993644729414577]
          position: [1.271290430167003, 0.05763779463049457, 0.9000000000000001]
    - primitive_poses:
        - position: [1.306913957090297, -0.441091555147063, 0.12]
          orientation: [0, 0, 0.03564618103587558, 0.9993644729414577]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [1.235666903243709, 0.5563671444080521, 0.12]
          orientation: [0, 0, 0.03564618103587558, 0.9993644729414577]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_model_name: panda