robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
          position: [0.7141697278635051, 0.9076315655282672, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4019689115816464, 0.8250349324209268, 0.6799999999999999]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6363308425026927, 0.5053905644568161, 0.6799999999999999]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
    - primitive_poses:
        - orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
          position: [0.5747014482763215, 0.9681198441928927, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
          position: [0.6130978499563224, 0.7334669709003956, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
          position: [0.07887079864941643, 0.7471645260830692, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [0.1235719456333388, 1.163777574756956, 0.3800000000000001]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
    - id: Can8
      primitive_poses:
        - position: [0.3162894840070758, 0.8621946443374742, 0.3800000000000001]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
          position: [0.08531670803199953, 0.7443688942438101, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.4287124846340292, 1.140436239955195, 0]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
    - primitive_poses:
        - position: [0.4287124846340292, 1.140436239955195, 0.3]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitive_poses:
        - position: [0.4287124846340292, 1.140436239955195, 0.6000000000000001]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.4287124846340292, 1.140436239955195, 0.9000000000000001]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
          position: [0.8874278494686508, 0.9414884727783801, 0.12]
    - primitive_poses:
        - position: [-0.03000288020059236, 1.339384007132009, 0.12]
          orientation: [0, 0, 0.5486822694631068, 0.8360309606568495]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]