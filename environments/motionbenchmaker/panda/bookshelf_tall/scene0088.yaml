fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
          position: [0.9571648945895357, -0.7727813844640407, 0.6799999999999999]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
          position: [0.788244594144021, -0.661852675359731, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
          position: [0.4198340616422199, -0.7761331895369115, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
          position: [0.8904829675647239, -0.8480601830166119, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8297798425775704, -0.6149625547653347, 0.08000000000000007]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7120613997230815, -0.4462308622277769, 0.08000000000000007]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.125112003643386, -0.5831819359470951, 0.3800000000000001]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8600123461665466, -0.580832369136962, 0.3800000000000001]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6356224781805281, -0.5325245617820289, 0.3800000000000001]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.055356745638924, -0.8127436984118883, 0]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.055356745638924, -0.8127436984118883, 0.3]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.055356745638924, -0.8127436984118883, 0.6000000000000001]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.055356745638924, -0.8127436984118883, 0.9000000000000001]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.7238212368858178, -1.187021945757121, 0.12]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.38689225439203, -0.4384654510666555, 0.12]
          orientation: [0, 0, -0.3545726338210089, 0.9350284740825986]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]