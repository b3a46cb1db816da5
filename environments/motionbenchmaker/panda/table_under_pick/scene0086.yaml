robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.4650527624874748, -0.7115670280217634, 0.3800427641747051]
          orientation: [0, 0, -0.5586144275463041, 0.8294274659891092]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [-0, -0, -0.9699590370201967, 0.2432683014756603]
          position: [0.8653249353276049, -0.5021656254514629, 0.430042764174705]
    - primitive_poses:
        - position: [0.7712751015016917, -1.22828498033746, 0.430042764174705]
          orientation: [0, 0, 0.1756849794092501, 0.9844464373494229]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.4019149902126198, -0.9390674659802196, 0.480042764174705]
          orientation: [0, 0, -0.8649844623204861, 0.5017986448209473]
      id: Object2
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.611870950381358, -0.4478216803292527, 0.480042764174705]
          orientation: [0, 0, -0.1595201037843119, 0.9871946801359103]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [-0, -0, -0.9736369285934644, 0.2281033346513925]
          position: [0.1460910781584588, -0.6058429892484356, 0.480042764174705]
    - primitive_poses:
        - orientation: [0, 0, -0.5536366455002698, 0.8327583471567297]
          position: [0.8105194710937548, -0.8038937566461557, 0.480042764174705]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.5586144275463041, 0.8294274659891092]
          position: [1.517366684932233, -1.031708004214922, -0.06995723582529501]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.179056826525426, -0.1977137358264836, -0.06995723582529501]
          orientation: [0, 0, -0.5586144275463041, 0.8294274659891092]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.5586144275463041, 0.8294274659891092]
          position: [-0.0579558220237055, -1.670737736761113, -0.06995723582529501]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.3962656804305125, -0.8367434683726744, -0.06995723582529501]
          orientation: [0, 0, -0.5586144275463041, 0.8294274659891092]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.5605505022508604, -0.9342257362937982, 0.280042764174705]
          orientation: [0, 0, -0.5586144275463041, 0.8294274659891092]
      id: table_top