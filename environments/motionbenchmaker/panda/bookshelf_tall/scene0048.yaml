robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
      primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [0.8806454647461774, -0.8857483995430216, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6619447369943229, -0.849648552266557, 0.6799999999999999]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.61171142234623, -0.5721758195937507, 0.6799999999999999]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
    - primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [1.113360788881082, -0.5523238622540789, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.10034705733632, -0.221524506934277, 0.08000000000000007]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7108301306229522, -0.4301627847121908, 0.08000000000000007]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [1.087627896462655, -0.5891928470517728, 0.3800000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.107930914038862, -0.2106586822563758, 0.3800000000000001]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [0.7383176347829574, -0.3907798674511656, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.098587396987996, -0.7482129805723204, 0]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
    - primitive_poses:
        - position: [1.098587396987996, -0.7482129805723204, 0.3]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.098587396987996, -0.7482129805723204, 0.6000000000000001]
          orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
    - primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [1.098587396987996, -0.7482129805723204, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [0.812419225522657, -1.158222465389665, 0.12]
    - primitive_poses:
        - orientation: [0, 0, -0.2999841915545812, 0.9539441727990923]
          position: [1.384755568453336, -0.3382034957549761, 0.12]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
robot_model_name: panda