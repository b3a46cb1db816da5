robot_model_name: panda
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
          position: [1.015685106617586, 0.6347026902476017, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5434457855031547, 0.8563263530530367, 0.6799999999999999]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
          position: [0.6587082811952417, 0.4326368164721567, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitive_poses:
        - position: [0.9173286074138778, 0.7427376705079015, 0.08000000000000007]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.3885327080354585, 1.026483194764356, 0.08000000000000007]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2892723732787281, 0.8384259747111453, 0.08000000000000007]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8548320422363175, 0.8113840257559716, 0.3800000000000001]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3977996544944013, 1.016304361785646, 0.3800000000000001]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2453752330826621, 0.8866426834488513, 0.3800000000000001]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8848458554853978, 0.9269592793525877, 0]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8848458554853978, 0.9269592793525877, 0.3]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8848458554853978, 0.9269592793525877, 0.6000000000000001]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8848458554853978, 0.9269592793525877, 0.9000000000000001]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.221449885877403, 0.5572327226598638, 0.12]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
    - primitive_poses:
        - position: [0.5482418250933925, 1.296685836045312, 0.12]
          orientation: [0, 0, 0.3609341259943095, 0.9325913127907228]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world