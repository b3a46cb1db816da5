name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.5287487120215777, 0.7283229087577608, 0.3883908968253857]
          orientation: [0, 0, 0.4344897458371405, 0.9006767792956456]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.8615886975743787, 0.5076070490173336]
          position: [0.08779033409339709, 0.803146484158849, 0.4383908968253856]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.7244270983514439, 1.163745247086224, 0.4383908968253856]
          orientation: [0, 0, 0.7765381831415308, 0.6300701945999752]
    - primitive_poses:
        - position: [0.7873930577134247, 0.7771383829781228, 0.4883908968253857]
          orientation: [0, 0, 0.9086219816197295, 0.4176195571539198]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, -0.03419047160131038, 0.9994153349092058]
          position: [0.2812105478206602, 0.6706210273637147, 0.4883908968253857]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.6456863144746806, 0.4464779947038423, 0.4883908968253857]
          orientation: [0, 0, -0.03779274495584448, 0.9992855990299783]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.3491104999593417, 1.003901555166488, 0.4883908968253857]
          orientation: [0, 0, 0.02456109505036261, 0.9996983308028113]
    - primitive_poses:
        - position: [0.2296328280963939, 1.76158062140225, -0.06160910317461438]
          orientation: [0, 0, 0.4344897458371405, 0.9006767792956456]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3305607612758849, 1.057177936550607, -0.06160910317461438]
          orientation: [0, 0, 0.4344897458371405, 0.9006767792956456]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.560171232816164, 0.7034371748101675, -0.06160910317461438]
          orientation: [0, 0, 0.4344897458371405, 0.9006767792956456]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.999977643443885, -0.0009655100414754231, -0.06160910317461438]
          orientation: [0, 0, 0.4344897458371405, 0.9006767792956456]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4344897458371405, 0.9006767792956456]
          position: [0.6148052357701395, 0.8803075556803871, 0.2883908968253856]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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