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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
          position: [0.6102525506481735, -1.005279891135669, 0.6799999999999999]
    - primitive_poses:
        - position: [0.3456552460210748, -0.9195851690326527, 0.6799999999999999]
          orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.06142403775335342, -0.9097583392460478, 0.6799999999999999]
          orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
          position: [0.4293159194016031, -1.101623870477187, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
          position: [0.3729132617012899, -0.9050709953051301, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
          position: [0.354921638669739, -0.6880652582381777, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
          position: [0.1394938942775537, -1.255946447441811, 0.3800000000000001]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2028077058958739, -0.9956477129188289, 0.3800000000000001]
          orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
    - primitive_poses:
        - orientation: [0, 0, -0.514782807413408, 0.8573206291648242]
          position: [0.2440467225601005, -0.7471032239257482, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5214873728588975, -1.16583790554603, 0]
          orientation: [0, 0, -0.5147828074134081, 0.8573206291648242]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.5147828074134081, 0.8573206291648242]
          position: [0.5214873728588975, -1.16583790554603, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5214873728588975, -1.16583790554603, 0.6000000000000001]
          orientation: [0, 0, -0.5147828074134081, 0.8573206291648242]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.5147828074134081, 0.8573206291648242]
          position: [0.5214873728588975, -1.16583790554603, 0.9000000000000001]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.5147828074134081, 0.8573206291648242]
          position: [0.08015345252399994, -1.4008365667376, 0.12]
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9628212931937951, -0.9308392443544602, 0.12]
          orientation: [0, 0, -0.5147828074134081, 0.8573206291648242]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]