robot_model_name: panda
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [-0.1248591486562261, 0.8985701913878201, 0.3297673904368378]
          orientation: [0, 0, 0.7054716152826546, 0.7087381745260248]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [-0.5147884784096819, 0.8258201746784237, 0.3797673904368377]
          orientation: [0, 0, 0.9978556891750676, 0.06545245282608492]
    - primitive_poses:
        - position: [-0.1345789646176121, 1.49698797015665, 0.3797673904368377]
          orientation: [0, 0, 0.496003520063126, 0.8683205099990372]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, 0.09596342637866491, 0.9953848606431919]
          position: [0.1016954363077749, 1.115442572421835, 0.4297673904368378]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9778029982311019, 0.2095263626617605]
          position: [-0.2942265503142316, 0.6693301280472621, 0.4297673904368378]
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.1289844069385499, 0.7410730227469647, 0.4297673904368378]
          orientation: [0, 0, 0.5695592159340999, 0.82195030235686]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.2496753086591829, 1.135604396584998, 0.4297673904368378]
          orientation: [0, 0, 0.558034247295631, 0.8298179190914103]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7054716152826547, 0.7087381745260248]
          position: [-0.9427906682904569, 1.590460894725017, -0.1202326095631623]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - position: [-0.9469483083453246, 0.6904704980933787, -0.1202326095631623]
          orientation: [0, 0, 0.7054716152826547, 0.7087381745260248]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.7571911920137492, 1.582607574621378, -0.1202326095631623]
          orientation: [0, 0, 0.7054716152826547, 0.7087381745260248]
    - primitive_poses:
        - orientation: [0, 0, 0.7054716152826547, 0.7087381745260248]
          position: [0.7530335519588814, 0.6826171779897396, -0.1202326095631623]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7054716152826547, 0.7087381745260248]
          position: [-0.09487855816578776, 1.136539036357379, 0.2297673904368377]
      id: table_top
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world