world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [1.188967168583627, 0.1551401983345331, 0.6799999999999999]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
          position: [0.9644290347918165, 0.21838615813975, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - position: [0.7786657449184957, 0.1393884216254248, 0.6799999999999999]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
          position: [1.085972975491027, 0.5329695651203028, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitive_poses:
        - position: [0.9363454347348497, 0.3214095277878674, 0.08000000000000007]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7040240565203606, 0.4132079547124237, 0.08000000000000007]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.172833227397076, 0.2143268048725629, 0.3800000000000001]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9896921130826396, 0.1257097403042404, 0.3800000000000001]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8181403966470904, -0.005422486823502132, 0.3800000000000001]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.251770872236901, 0.3049785834914882, 0]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.251770872236901, 0.3049785834914882, 0.3]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.251770872236901, 0.3049785834914882, 0.6000000000000001]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.251770872236901, 0.3049785834914882, 0.9000000000000001]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.383269942078255, -0.1774195867277393, 0.12]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.120271802395548, 0.7873767537107157, 0.12]
          orientation: [0, 0, 0.1326718876807461, 0.9911600124194012]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
robot_model_name: panda