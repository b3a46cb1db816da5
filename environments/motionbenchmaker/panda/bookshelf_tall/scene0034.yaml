name: ""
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.147337397373109, -0.3120331014432381, 0.6799999999999999]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [0.9505224426666325, -0.2670322096905645, 0.6799999999999999]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6823279831971466, -0.4105990066809666, 0.6799999999999999]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [0.9925169690384128, -0.72103188110997, 0.08000000000000007]
    - primitive_poses:
        - position: [0.8386062302764559, -0.5626882467191541, 0.08000000000000007]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [0.6896162320452321, -0.3913451852257627, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [0.9850637825628518, -0.7407214285806889, 0.3800000000000001]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9496833001132841, -0.2692490249001439, 0.3800000000000001]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [0.8481313312220812, 0.02741403679321502, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.189632388030431, -0.4827694024296069, 0]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
    - primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [1.189632388030431, -0.4827694024296069, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [1.189632388030431, -0.4827694024296069, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
          position: [1.189632388030431, -0.4827694024296069, 0.9000000000000001]
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.0126221989321, -0.9503882567921883, 0.12]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
    - primitive_poses:
        - position: [1.366642577128762, -0.01515054806702545, 0.12]
          orientation: [0, 0, -0.1799476191490694, 0.9836761938578068]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]