fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4418913552395938, 1.275260845661343, 0.6799999999999999]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
    - primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.3436621646848558, 1.099965427280206, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.7589560048150347, 0.5675884776007264, 0.6799999999999999]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7988787958177016, 1.027027340406697, 0.08000000000000007]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5752863604202511, 0.9389040579612329, 0.08000000000000007]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.5198701884033076, 0.7338383326893017, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7110160266942548, 1.08812328015621, 0.3800000000000001]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.7463069641135405, 0.819983784864784, 0.3800000000000001]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2841209286065134, 0.8977680917468679, 0.3800000000000001]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.7988081681499545, 1.148876309671362, 0]
    - primitive_poses:
        - position: [0.7988081681499545, 1.148876309671362, 0.3]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.7988081681499545, 1.148876309671362, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7988081681499545, 1.148876309671362, 0.9000000000000001]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
    - primitive_poses:
        - position: [1.209317678400629, 0.8634258901695666, 0.12]
          orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.4631949702859527, 0.8862564073121251]
          position: [0.3882986578992794, 1.434326729173157, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]