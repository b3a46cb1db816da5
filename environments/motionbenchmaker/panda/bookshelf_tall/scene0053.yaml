robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.086007430029363, 0.6505095039267051, 0.6799999999999999]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
    - primitive_poses:
        - position: [0.7495556220617385, 0.7949674517290898, 0.6799999999999999]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8916898169987103, 0.2206023212330901, 0.6799999999999999]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - position: [0.817261666998736, 1.054158284895824, 0.08000000000000007]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [0.9397049551768362, 0.5093683574458689, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [0.7529564449496132, 0.4289760491603709, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [0.9070273108798848, 0.9193327445154738, 0.3800000000000001]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.73163938201083, 0.8218771539493074, 0.3800000000000001]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
    - primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [0.6548211578399487, 0.5763725646074118, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [1.121269863337853, 0.7779880240015222, 0]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.121269863337853, 0.7779880240015222, 0.3]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.121269863337853, 0.7779880240015222, 0.6000000000000001]
          orientation: [0, 0, 0.289493939598008, 0.95717984670386]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [1.121269863337853, 0.7779880240015222, 0.9000000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [1.398367628063971, 0.3617947650654973, 0.12]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.289493939598008, 0.95717984670386]
          position: [0.8441720986117347, 1.194181282937547, 0.12]
      id: side_right
name: ""