fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [0.4468576765910269, -1.203468767621136, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [-0.00641633002605814, -1.060340075596104, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.3195035220283793, -0.8165929919155044, 0.6799999999999999]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [-0.03065742640767762, -1.265130960052797, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4286559120137032, -1.004158589100999, 0.08000000000000007]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
      id: Can5
    - id: Can6
      primitive_poses:
        - position: [-0.2605667890026533, -0.8914982816499452, 0.08000000000000007]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [0.2486747421808224, -1.229060406841616, 0.3800000000000001]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - position: [0.5293074532285901, -0.9911613149541489, 0.3800000000000001]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [0.1081565276680102, -0.8438845245901007, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.137310384164927, -1.344271340895574, 0]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
    - primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [0.137310384164927, -1.344271340895574, 0.3]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitive_poses:
        - position: [0.137310384164927, -1.344271340895574, 0.6000000000000001]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - position: [0.137310384164927, -1.344271340895574, 0.9000000000000001]
          orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [-0.3585723072744706, -1.408305365685674, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.6602771957366843, 0.7510219868885999]
          position: [0.6331930756043246, -1.280237316105473, 0.12]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]