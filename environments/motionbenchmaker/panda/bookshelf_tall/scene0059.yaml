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
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.051343854167841, 0.5317224843031214, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8589297155139481, 0.4705338704344942, 0.6799999999999999]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7831532814563125, 0.1650944912964966, 0.6799999999999999]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.079590425442386, 0.4725714004068376, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.084817906426986, -0.002498102260837354, 0.08000000000000007]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [0.82033268643299, 0.08723717963859323, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.011687480638883, 0.6147668104563546, 0.3800000000000001]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
    - primitive_poses:
        - position: [0.9948510270503854, 0.1859013455223358, 0.3800000000000001]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7646109209552326, 0.2039240083721834, 0.3800000000000001]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.195376948499917, 0.4621644155735744, 0]
    - primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.195376948499917, 0.4621644155735744, 0.3]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.195376948499917, 0.4621644155735744, 0.6000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.195376948499917, 0.4621644155735744, 0.9000000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
          position: [1.410837238696199, 0.01096948724599008, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9799166583036355, 0.9133593439011589, 0.12]
          orientation: [0, 0, 0.2209186992366551, 0.9752922271440414]
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]