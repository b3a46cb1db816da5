robot_model_name: panda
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
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
          position: [1.200238326581664, 0.2272484448822777, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
          position: [0.9901632768372388, 0.2502795909958659, 0.6799999999999999]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8622031389489988, -0.09426077403115424, 0.6799999999999999]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [1.158621519881169, 0.4135380259335071, 0.08000000000000007]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitive_poses:
        - position: [1.027024505078814, 0.08527743656398587, 0.08000000000000007]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7417551204055239, 0.4449014705494203, 0.08000000000000007]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.160812078075096, 0.4037324161193816, 0.3800000000000001]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.050912096748162, -0.02165074455359278, 0.3800000000000001]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8327930789368434, 0.03738766785400358, 0.3800000000000001]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.279593739542527, 0.3306938755110319, 0]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.279593739542527, 0.3306938755110319, 0.3]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.279593739542527, 0.3306938755110319, 0.6000000000000001]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.279593739542527, 0.3306938755110319, 0.9000000000000001]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.388605863625844, -0.1572778007190988, 0.12]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.170581615459209, 0.8186655517411627, 0.12]
          orientation: [0, 0, 0.1096737150363263, 0.9939676434523061]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]