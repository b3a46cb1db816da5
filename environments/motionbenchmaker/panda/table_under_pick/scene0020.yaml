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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.8942795091083978, 0.1925219971119335, 0.3879841315811329]
          orientation: [0, 0, 0.02961299833862247, 0.9995614389968216]
      id: Can1
    - primitive_poses:
        - position: [0.8237889244020326, 0.6566511024152984, 0.4379841315811329]
          orientation: [0, 0, -0.002451781518999012, 0.9999969943791747]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.458444760088853, 0.2482807831003047, 0.4379841315811329]
          orientation: [0, 0, -0.3348048161543908, 0.9422875012860059]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.3189257385800148, 0.9477797071425365]
          position: [1.224085121402524, -0.08393370787010357, 0.4879841315811329]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6783501728443829, 0.289852549922673, 0.4879841315811329]
          orientation: [0, 0, -0.5048086860446971, 0.8632312497203901]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitive_poses:
        - position: [0.8031498576771244, -0.08803757879818325, 0.4879841315811329]
          orientation: [0, 0, -0.2207869817088774, 0.9753220538406192]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.165618212134494, 0.3688681632817172, 0.4879841315811329]
          orientation: [0, 0, -0.5426129932516824, 0.8399828209876971]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.53447874449684, 1.0577228322908, -0.06201586841886714]
          orientation: [0, 0, 0.02961299833862247, 0.9995614389968216]
      id: table_leg_left_back
    - primitive_poses:
        - position: [0.6360572179039259, 1.004442812072544, -0.06201586841886714]
          orientation: [0, 0, 0.02961299833862247, 0.9995614389968216]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.635118782686878, -0.6392956068291493, -0.06201586841886714]
          orientation: [0, 0, 0.02961299833862247, 0.9995614389968216]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.7366972560939634, -0.6925756270474045, -0.06201586841886714]
          orientation: [0, 0, 0.02961299833862247, 0.9995614389968216]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.02961299833862247, 0.9995614389968216]
          position: [1.135588000295402, 0.1825736026216976, 0.2879841315811328]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []