robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.129947810312344, 0.2822854393426433, 0.6799999999999999]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.000394282083096, -0.1315632898087208, 0.6799999999999999]
    - primitive_poses:
        - position: [0.7499824211432223, 0.1343225093160321, 0.6799999999999999]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.112850052513966, 0.3784470863801431, 0.08000000000000007]
    - primitive_poses:
        - position: [0.9766430951307248, 0.002018743775370424, 0.08000000000000007]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7595145720356861, 0.08071154228524169, 0.08000000000000007]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.11183897719245, 0.3841336020825233, 0.3800000000000001]
    - primitive_poses:
        - position: [1.014109486294815, -0.2087006923855493, 0.3800000000000001]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.736097494262159, 0.2124144704739426, 0.3800000000000001]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
      id: Can9
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.255328907991944, 0.1483573598761654, 0]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.255328907991944, 0.1483573598761654, 0.3]
    - primitive_poses:
        - position: [1.255328907991944, 0.1483573598761654, 0.6000000000000001]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.255328907991944, 0.1483573598761654, 0.9000000000000001]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.342857256341279, -0.3439218172532736, 0.12]
          orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.08786821308391914, 0.9961321082715079]
          position: [1.16780055964261, 0.6406365370056043, 0.12]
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