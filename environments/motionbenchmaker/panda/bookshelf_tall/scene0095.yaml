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
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [0.3224826062850019, 1.214374069941535, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7422638976784586, 0.6885890626657892, 0.6799999999999999]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
      id: Can2
    - primitive_poses:
        - position: [0.2307422088948333, 0.7934195844140242, 0.6799999999999999]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [0.6910606196583826, 0.964797912839722, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [0.4464701174489018, 0.8888806489398898, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [0.1818407129653098, 0.8265323773311013, 0.08000000000000007]
    - primitive_poses:
        - position: [0.4013450229266639, 1.160973763436412, 0.3800000000000001]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8261803175218989, 0.6317665262627516, 0.3800000000000001]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [0.158864615452838, 0.8420902400204046, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6303327954866453, 1.126687420021161, 0]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [0.6303327954866453, 1.126687420021161, 0.3]
    - primitive_poses:
        - position: [0.6303327954866453, 1.126687420021161, 0.6000000000000001]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6303327954866453, 1.126687420021161, 0.9000000000000001]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
          position: [1.044347275456006, 0.8463447540288085, 0.12]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [0.2163183155172848, 1.407030086013514, 0.12]
          orientation: [0, 0, 0.468676150457485, 0.8833700617478232]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world